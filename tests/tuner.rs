//! The tuner on the generated sets: at views outside its grid, `auto` meets its budget; a
//! tighter budget never chooses a cheaper configuration; a budget nothing meets says so with the
//! best error reachable; a tuning is measured again when its key changes. Validation on.

use crate::common;

use common::Gpu;
use std::path::PathBuf;
use tmtechs::bench::metrics::uv_errors;
use tmtechs::bench::run::view_camera;
use tmtechs::bench::timing::stats::SplitMix64;
use tmtechs::bench::truth::ground_truth::MeasuredPlane;
use tmtechs::bench::tune::resolve::{resolve, MaterialTuning, Which};
use tmtechs::bench::tune::TuneConfig;
use tmtechs::model::tuning::Budget;
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

/// The standard tuning (9 views, 8 bands, 160x120) with short timing. Not smaller: at 96x72 a
/// view's mean error on the bricks is a handful of wall pixels, and it swings several times over
/// between views a few degrees apart, which no grid of views can bound.
fn config() -> TuneConfig {
    let mut config = TuneConfig::standard();
    config.max_seconds = 1.0;
    config.frames = 3;
    config
}

fn tuning_file(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("tuner");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

fn plane(set: &str, budget: f32) -> Scene {
    let mut scene = tmtechs::bench::config::default_scene();
    tmtechs::formats::overrides::apply(&mut scene, &format!("material.textures={set}")).unwrap();
    scene.set_technique(Technique::Auto);
    scene.materials[0].params.error_budget = budget;
    scene
}

fn tune(gpu: &Gpu, scene: &mut Scene, file: &std::path::Path) -> MaterialTuning {
    let mut tuned = resolve(&gpu.device, scene, file, &config(), Which::Auto).unwrap();
    assert_eq!(tuned.len(), 1);
    tuned.remove(0)
}

/// The tuning with each candidate's time replaced by its place in the candidate list (cheapest
/// kinds first), so that what is chosen, and so this test's outcome, depends on the measured
/// errors alone, not on this machine's timing noise.
fn without_times(mut tuned: MaterialTuning) -> MaterialTuning {
    let mut tuning = (*tuned.tuning).clone();
    for (place, c) in tuning.candidates.iter_mut().enumerate() {
        for band in &mut c.bands {
            band.gpu_ms = place as f64;
        }
    }
    tuned.tuning = std::sync::Arc::new(tuning);
    tuned
}

/// `auto`'s mean texel error at `view_deg`.
fn auto_error(gpu: &Gpu, scene: &Scene, view_deg: f64) -> f64 {
    let (w, h) = (config().width, config().height);
    let mut scene = scene.clone();
    scene.camera = view_camera(&scene.camera, view_deg);
    let plane = MeasuredPlane::of_scene(&scene, 8192).unwrap();
    let mut headless = Headless::new(&gpu.device, &scene, w, h, true).unwrap();
    headless.render(&scene).unwrap();
    let uv: Vec<[f32; 2]> = headless
        .read_measure()
        .unwrap()
        .unwrap()
        .iter()
        .map(|m| m.uv)
        .collect();
    let exact = plane.exact(&scene.camera, w, h);
    uv_errors(&uv, &exact, plane.texture_size).1.texels.mean
}

#[test]
fn auto_meets_its_budget_at_views_outside_the_grid() {
    let gpu = Gpu::open();
    let grid = config().views_deg;
    let mut rng = SplitMix64(29);
    let mut report = Vec::new();
    for set in ["bricks", "spikes", "terraces", "noise"] {
        let file = tuning_file(&format!("{set}.json"));
        for budget in [0.5, 0.1] {
            let mut scene = plane(set, budget);
            let tuned = without_times(tune(&gpu, &mut scene, &file));
            scene.materials[0].auto = Some(tuned.tuning.auto_bands(&tuned.budget));
            let mut met = 0;
            for _ in 0..12 {
                let view = loop {
                    let v = 85.0 * rng.next_f64();
                    if grid.iter().all(|g| (g - v).abs() > 1.0) {
                        break v;
                    }
                };
                let error = auto_error(&gpu, &scene, view);
                met += usize::from(error <= budget as f64);
                report.push(format!("{set} {budget} {view:.1}: {error:.4}"));
            }
            // maxmip is exact, so every band has a configuration within these budgets.
            assert!(tuned.tuning.choose(&tuned.budget).iter().all(|c| c.met));
            assert!(
                met >= 11,
                "{set} at {budget}: {met} of 12 met\n{}",
                report.join("\n")
            );
        }
    }
    gpu.finish();
}

/// A budget on the mean error alone.
fn mean_only(mean_texels: f64) -> Budget {
    Budget {
        mean_texels,
        max_over: None,
    }
}

#[test]
fn a_tighter_budget_never_costs_less_and_an_unreachable_one_says_so() {
    let gpu = Gpu::open();
    let file = tuning_file("spikes-budgets.json");
    let tuned = tune(&gpu, &mut plane("spikes", 0.1), &file);
    let t = &tuned.tuning;
    let mut last = vec![0.0; t.bands];
    for budget in [2.0, 0.5, 0.1, 0.05, 0.02] {
        for (band, c) in t.choose(&mean_only(budget)).iter().enumerate() {
            assert!(c.measure.gpu_ms >= last[band], "band {band} at {budget}");
            last[band] = c.measure.gpu_ms;
        }
    }
    let impossible = mean_only(1e-9);
    for (band, c) in t.choose(&impossible).iter().enumerate() {
        assert!(!c.met);
        let best = t
            .candidates
            .iter()
            .map(|k| k.bands[band].mean_texels)
            .fold(f64::INFINITY, f64::min);
        assert_eq!(c.measure.mean_texels, best, "band {band}");
    }
    let text = tmtechs::bench::tune::table::text(&MaterialTuning {
        budget: impossible,
        ..tuned
    });
    assert!(text.contains("NOT MET: the best reachable is"), "{text}");
    gpu.finish();
}

#[test]
fn a_changed_key_is_measured_again() {
    let gpu = Gpu::open();
    let file = tuning_file("keys.json");
    let first = tune(&gpu, &mut plane("terraces", 0.1), &file);
    assert!(first.measured);
    assert!(!tune(&gpu, &mut plane("terraces", 0.1), &file).measured);
    // Another budget is a choice from the same measurements, not a new one.
    assert!(!tune(&gpu, &mut plane("terraces", 0.02), &file).measured);
    let mut scaled = plane("terraces", 0.1);
    scaled.materials[0].params.height_scale *= 0.5;
    assert!(tune(&gpu, &mut scaled, &file).measured);
    assert!(tune(&gpu, &mut plane("noise", 0.1), &file).measured);
    // A tuning from another device is not used.
    let text = std::fs::read_to_string(&file).unwrap();
    let device = &first.tuning.key.device;
    std::fs::write(
        &file,
        text.replace(&format!("\"{device}\""), "\"another GPU\""),
    )
    .unwrap();
    assert!(tune(&gpu, &mut plane("terraces", 0.1), &file).measured);
    gpu.finish();
}
