//! The benchmark's correctness: its outputs and schema, the reference against the exact oracle,
//! and the ordering of the techniques' errors. No test here asserts a time.

use crate::common;

use common::Gpu;
use std::path::PathBuf;
use tmtechs::bench::benchmark as run;
use tmtechs::bench::report::BenchReport;
use tmtechs::bench::run::BenchConfig;
use tmtechs::permutation::Technique;

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// A small, fast configuration: correctness does not need many frames.
fn small(name: &str, techniques: &[Technique], views: &[f64]) -> BenchConfig {
    BenchConfig {
        techniques: techniques.to_vec(),
        views_deg: views.to_vec(),
        width: 96,
        height: 72,
        frames: 1,
        warmup: 0,
        // Correctness needs one round of timing, not converged medians.
        max_seconds: 0.0,
        ..BenchConfig::quick(out_dir(name))
    }
}

/// Techniques at one view on a generated set, at the bench size 160x120 the docs' Pareto table
/// was measured at.
fn at_bench_size_on(set: &str, name: &str, techniques: &[Technique], view: f64) -> BenchConfig {
    let mut config = small(name, techniques, &[view]);
    (config.width, config.height) = (160, 120);
    config.scene.materials[0].textures = tmtechs::model::material::TextureSource::Generated {
        name: set.to_string(),
        size: tmtechs::model::material::GENERATED_SIZE,
    };
    config
}

fn mean_error(report: &BenchReport, technique: &str, view: f64, max_layers: Option<f64>) -> f64 {
    report
        .results
        .iter()
        .find(|r| {
            r.technique == technique
                && r.view_deg == view
                && max_layers.is_none_or(|l| r.settings.get("max_layers") == Some(&l))
        })
        .unwrap_or_else(|| panic!("no result for {technique} at {view}"))
        .uv_error_texels
        .mean
}

#[test]
fn quick_run_writes_every_output_and_the_schema() {
    let gpu = Gpu::open();
    let dir = out_dir("bench-quick");
    let config = BenchConfig {
        frames: 2,
        warmup: 1,
        frames_per_visit: 1,
        max_seconds: 0.0,
        ..BenchConfig::quick(dir.clone())
    };
    let report = run(&gpu.device, &config).unwrap();
    common::assert_bench_outputs(&dir);
    // Every technique (the new ones and the reference too, not auto, which needs a tuning) at both
    // quick views, each with its picture and heat map.
    assert_eq!(report.results.len(), (Technique::COMPILED.len() - 1) * 2);
    assert!(report.results.iter().all(|r| r.technique != "auto"));
    for r in &report.results {
        assert!(dir.join(&r.picture).exists() && dir.join(&r.error_map).exists());
        assert!(dir.join(&r.cost_map).exists(), "{}", r.cost_map);
    }
    // The schema of docs/bench-format.md.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    for key in ["device", "driver", "api"] {
        assert!(json[key].is_string(), "{key}");
    }
    assert_eq!(json["size"], serde_json::json!([128, 96]));
    let results = json["results"].as_array().unwrap();
    for r in results {
        assert!(r["technique"].is_string() && r["view_deg"].is_number());
        assert!(r["settings"].is_object());
        for k in ["median", "min", "p90", "max"] {
            assert!(r["gpu_ms"][k].as_f64().unwrap() >= 0.0, "gpu_ms.{k}");
        }
        for k in ["mean", "p95", "max"] {
            assert!(r["uv_error_texels"][k].as_f64().unwrap() >= 0.0);
        }
        for k in [
            "over_1_texel",
            "coverage_mismatch",
            "image_rmse",
            "image_flip",
        ] {
            let v = r[k].as_f64().unwrap();
            assert!((0.0..=1.0).contains(&v), "{k} = {v}");
        }
        assert!(r["ns_per_fragment"].is_number() || r["ns_per_fragment"].is_null());
        // A pixel waits at least for its own reads, and an 8x4 block holds its two 4x2 blocks.
        let cost = |k: &str| r["samples_per_pixel"][k].as_f64().unwrap();
        assert!(
            cost("mean") <= cost("lockstep_8")
                && cost("lockstep_8") <= cost("lockstep_32")
                && cost("lockstep_32") <= cost("max"),
            "{}",
            r["samples_per_pixel"]
        );
    }
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + report.results.len());
    // A time cap of 0 s stops after one round of 1 frame per row, next to 1 frame of normal
    // mapping at its view: under the 2 samples every row needs, so every row but the baseline is
    // marked not converged, and the report says why it stopped. The baseline has a frame for each
    // other row at its view, and its ratio to itself is 1 by definition: it converged.
    assert_eq!(json["rounds"]["rounds"], 1);
    assert_eq!(json["rounds"]["stop"], "time_cap");
    let others_at_view = report.results.len() / 2 - 1;
    for r in results {
        let baseline = r["technique"] == "normal";
        assert_eq!(r["converged"], baseline);
        assert_eq!(
            (&r["converged_on"], &r["ratio_baseline"]),
            (&"ratio".into(), &"normal".into())
        );
        let samples = if baseline { others_at_view } else { 1 };
        assert_eq!(r["gpu_ms"]["samples"], samples);
        assert_eq!(r["gpu_ratio"]["samples"], samples);
        assert_eq!(r["gpu_ms_over_normal"], r["gpu_ratio"]["median"]);
    }
    assert_eq!(json["rounds"]["converged_rows"], 2);
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("1 interleaved rounds") && md.contains("not converged"));
    // report.html: well-formed, every image it names exists, every table row has every column.
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    let (images, rows) = tmtechs::bench::report::html::page_contents(&html).unwrap();
    // Picture, error map, FLIP map (the reference ran) and cost map per row.
    assert_eq!(images.len(), 1 + 4 * report.results.len());
    for image in &images {
        assert!(
            dir.join(image).is_file(),
            "report.html names {image}, which is missing"
        );
    }
    assert_eq!(rows.len(), 1 + report.results.len());
    assert!(
        rows.iter().all(|n| *n == BenchReport::TABLE_COLUMNS.len()),
        "{rows:?}"
    );
    gpu.finish();
}

#[test]
fn reference_matches_the_oracle() {
    let gpu = Gpu::open();
    let report = run(
        &gpu.device,
        &small(
            "bench-reference",
            &[Technique::Reference],
            &[0.0, 45.0, 70.0],
        ),
    )
    .unwrap();
    for view in [0.0, 45.0, 70.0] {
        let e = mean_error(&report, "reference", view, None);
        assert!(
            e < 0.05,
            "reference at {view} degrees: mean texel error {e}"
        );
    }
    gpu.finish();
}

#[test]
fn reference_matches_the_oracle_on_a_real_texture_set() {
    use tmtechs::model::material::{HeightKind, NormalY, TextureFiles, TextureSource};
    let gpu = Gpu::open();
    let dir = tmtechs::formats::texture_set::real_sets_dir().join("ambientcg-ground054");
    let file = |name: &str| Some(dir.join(format!("Ground054_1K-JPG_{name}.jpg")));
    let mut config = small(
        "bench-reference-real",
        &[Technique::Reference],
        &[0.0, 45.0, 70.0],
    );
    let material = &mut config.scene.materials[0];
    material.textures = TextureSource::Files(TextureFiles {
        colour: file("Color"),
        normal: file("NormalGL"),
        height: file("Displacement"),
        height_kind: HeightKind::Height,
        specular: None,
        ao: file("AmbientOcclusion"),
        ..TextureFiles::default()
    });
    material.normal_y = NormalY::Gl;
    let report = run(&gpu.device, &config).unwrap();
    assert_eq!(report.texture_size, [1024, 1024]);
    for view in [0.0, 45.0, 70.0] {
        let e = mean_error(&report, "reference", view, None);
        eprintln!("reference on Ground054 at {view} degrees: mean texel error {e:.4}");
        assert!(
            e < 0.05,
            "reference at {view} degrees: mean texel error {e}"
        );
    }
    gpu.finish();
}

#[test]
fn refinement_beats_steep_and_more_layers_never_hurt() {
    let gpu = Gpu::open();
    let views = [45.0, 70.0, 80.0];
    let mut config = small(
        "bench-layers",
        &[Technique::SteepParallax, Technique::Relief, Technique::Pom],
        &views,
    );
    config.sweep = true;
    let report = run(&gpu.device, &config).unwrap();
    for view in views {
        let steep = mean_error(&report, "steep-parallax", view, Some(32.0));
        for refined in ["relief", "pom"] {
            let e = mean_error(&report, refined, view, Some(32.0));
            assert!(
                e < steep,
                "{refined} at {view}: {e} is not below steep's {steep}"
            );
        }
        // Doubling the layers may not make the error larger, beyond 10% and 0.02 texel of noise.
        for technique in ["steep-parallax", "relief", "pom"] {
            let errors: Vec<f64> = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0]
                .iter()
                .map(|l| mean_error(&report, technique, view, Some(*l)))
                .collect();
            for pair in errors.windows(2) {
                assert!(
                    pair[1] <= pair[0] * 1.1 + 0.02,
                    "{technique} at {view}: error grew with layers: {errors:?}"
                );
            }
        }
    }
    gpu.finish();
}

#[test]
fn secant_steps_refine_pom() {
    let gpu = Gpu::open();
    let views = [70.0, 85.0];
    let error_with = |steps: u32| {
        let mut config = small(&format!("bench-secant{steps}"), &[Technique::Pom], &views);
        config.scene.materials[0].params.secant_steps = steps;
        let report = run(&gpu.device, &config).unwrap();
        views.map(|v| mean_error(&report, "pom", v, None))
    };
    let (plain, refined) = (error_with(0), error_with(3));
    eprintln!("pom 8-32 mean texel error at {views:?}: {plain:?}, with 3 secant steps {refined:?}");
    for i in 0..views.len() {
        assert!(
            refined[i] < plain[i],
            "at {} degrees: {} with 3 secant steps, {} without",
            views[i],
            refined[i],
            plain[i]
        );
    }
    gpu.finish();
}

#[test]
fn several_texture_sets_in_one_run() {
    let gpu = Gpu::open();
    let dir = out_dir("bench-sets");
    let mut config = small("bench-sets", &[Technique::Pom, Technique::MaxMip], &[70.0]);
    config.out_dir = dir.clone();
    let sets = ["spikes".to_string(), "noise".to_string()];
    let report = tmtechs::bench::sets::run_sets(&gpu.device, &config, &sets).unwrap();
    assert_eq!(report.results.len(), 2 * 2);
    for set in &sets {
        let rows: Vec<_> = report
            .results
            .iter()
            .filter(|r| &r.textures == set)
            .collect();
        assert_eq!(rows.len(), 2, "{set}");
        for r in rows {
            assert!(r.picture.starts_with(&format!("{set}/")), "{}", r.picture);
            assert!(dir.join(&r.picture).exists() && dir.join(&r.cost_map).exists());
        }
        assert!(dir.join(set).join("results.json").exists());
    }
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert!(csv.starts_with("technique,textures,"));
    assert!(csv
        .lines()
        .skip(1)
        .all(|l| l.contains(",spikes,") || l.contains(",noise,")));
    assert!(dir.join("error_vs_time.png").exists() && dir.join("report.md").exists());
    // maxmip is exact on both stiff fields; POM is not.
    let error = |t: &str, set: &str| {
        report
            .results
            .iter()
            .find(|r| r.technique == t && r.textures == set)
            .unwrap()
            .uv_error_texels
            .mean
    };
    for set in &sets {
        assert!(
            error("maxmip", set) < 0.02 && error("pom", set) > 0.1,
            "{set}"
        );
    }
    gpu.finish();
}

#[test]
fn a_scene_file_names_a_file_set() {
    let gpu = Gpu::open();
    let dir = out_dir("bench-file-set");
    let mut config = small("bench-file-set", &[Technique::MaxMip], &[45.0]);
    config.out_dir = dir.clone();
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/scenes/good/files.xml").to_string();
    let sets = ["terraces".to_string(), file];
    let report = tmtechs::bench::sets::run_sets(&gpu.device, &config, &sets).unwrap();
    let names: Vec<&str> = report.results.iter().map(|r| r.textures.as_str()).collect();
    // The file set is named by its maps' folder, and measured as its scene states it (a depth map).
    assert_eq!(names, ["terraces", "good"]);
    assert!(report.results[1].uv_error_texels.mean < 0.02);
    assert!(dir.join("good").join("results.json").exists());
    gpu.finish();
}

#[test]
fn more_cone_steps_bring_cone_closer_and_it_beats_pom_on_bricks() {
    let gpu = Gpu::open();
    let views = [45.0, 80.0];
    let error_with = |steps: u32| {
        let mut config = small(
            &format!("bench-cone{steps}"),
            &[Technique::Cone, Technique::Pom],
            &views,
        );
        config.scene.materials[0].params.cone_steps = steps;
        let report = run(&gpu.device, &config).unwrap();
        let cone = views.map(|v| mean_error(&report, "cone", v, None));
        let pom = views.map(|v| mean_error(&report, "pom", v, None));
        (cone, pom)
    };
    let ((few, _), (many, pom)) = (error_with(4), error_with(48));
    eprintln!(
        "cone mean texel error at {views:?}: 4 steps {few:?}, 48 steps {many:?}, pom {pom:?}"
    );
    for i in 0..views.len() {
        assert!(many[i] < few[i], "at {} degrees", views[i]);
        assert!(many[i] < pom[i], "at {} degrees", views[i]);
    }
    gpu.finish();
}

// The error half of the Pareto target for cone: the cone configurations near POM 8-32's time on
// the generated sets (docs/techniques.md, "The new techniques against POM 8-32 at its time"), met
// on time or not, have at most a quarter of POM 8-32's mean texel error.
// The time half is the benchmark's to show (timings are never a test's), at the bench size 160x120
// as the docs measure it.
#[test]
fn the_fast_cone_configurations_have_a_quarter_of_poms_error() {
    let gpu = Gpu::open();
    // Set, view, cone steps, cone layers (the step's floor, 0 = none), binary steps, secant steps.
    let configurations = [
        ("bricks", 80.0, 12, 0, 6, 0),
        ("bricks", 85.0, 12, 0, 6, 0),
        ("terraces", 45.0, 12, 0, 5, 2),
        ("terraces", 70.0, 16, 0, 5, 0),
        ("terraces", 70.0, 20, 0, 5, 1),
        ("terraces", 80.0, 24, 0, 5, 2),
        // With the step floored (cone_layers).
        ("bricks", 80.0, 64, 96, 5, 0),
        ("bricks", 85.0, 64, 96, 5, 0),
        ("bricks", 85.0, 24, 96, 4, 0),
        ("terraces", 0.0, 64, 128, 5, 1),
        ("terraces", 45.0, 64, 192, 5, 1),
        ("terraces", 45.0, 64, 96, 5, 2),
        ("terraces", 45.0, 24, 128, 5, 1),
        ("terraces", 70.0, 64, 192, 5, 1),
        ("terraces", 70.0, 64, 96, 5, 2),
        ("terraces", 70.0, 24, 128, 5, 1),
        ("terraces", 80.0, 64, 96, 5, 2),
        ("terraces", 85.0, 64, 192, 5, 1),
    ];
    for (set, view, cone_steps, cone_layers, binary_steps, secant_steps) in configurations {
        // Two runs: `secant_steps` is POM's parameter too, and POM runs at its defaults.
        let error_of = |technique: Technique, tune: bool| {
            let name = format!("bench-fast-cone-{set}-{view}-{}", technique.name());
            let mut config = at_bench_size_on(set, &name, &[technique], view);
            if tune {
                let params = &mut config.scene.materials[0].params;
                params.cone_steps = cone_steps;
                params.cone_layers = cone_layers;
                params.binary_steps = binary_steps;
                params.secant_steps = secant_steps;
            }
            let report = run(&gpu.device, &config).unwrap();
            mean_error(&report, technique.name(), view, None)
        };
        let cone = error_of(Technique::Cone, true);
        let pom = error_of(Technique::Pom, false);
        eprintln!(
            "{set} at {view} deg: cone {cone_steps} (floor {cone_layers} layers) + {binary_steps} binary, {secant_steps} secant: {cone:.4}, pom {pom:.4}"
        );
        assert!(
            cone <= pom / 4.0,
            "{set} at {view} degrees: cone {cone:.4}, pom {pom:.4}"
        );
    }
    gpu.finish();
}

// The error half of the Pareto target for maxmip, its cell walk (maxmip_levels = 1) and its
// level cut: every maxmip configuration of docs/techniques.md's table ("The new techniques against
// POM 8-32 at its time") on the generated sets, met on time or not, has at most a quarter of POM
// 8-32's mean texel error. Timings are the benchmark's.
#[test]
fn the_fast_maxmip_configurations_have_a_quarter_of_poms_error() {
    let gpu = Gpu::open();
    // Set, view, levels, iterations (cells for the cell walk).
    let configurations = [
        ("bricks", 0.0, 1, 20),
        ("bricks", 0.0, 1, 24),
        ("bricks", 45.0, 1, 48),
        ("bricks", 45.0, 16, 256),
        ("bricks", 70.0, 1, 64),
        ("bricks", 80.0, 3, 24),
        ("terraces", 0.0, 1, 24),
        ("terraces", 45.0, 1, 48),
        ("terraces", 45.0, 4, 24),
        ("spikes", 0.0, 1, 28),
        ("spikes", 45.0, 4, 32),
        ("spikes", 70.0, 4, 32),
        ("spikes", 80.0, 8, 48),
        ("spikes", 85.0, 16, 64),
        ("noise", 0.0, 1, 8),
        ("noise", 45.0, 1, 12),
        ("noise", 70.0, 1, 16),
        ("noise", 80.0, 1, 24),
        ("noise", 85.0, 1, 28),
    ];
    for (set, view, levels, iterations) in configurations {
        // One run of both: the two parameters are maxmip's alone, so POM runs at its defaults.
        let name = format!("bench-maxmip-walk-{set}-{view}");
        let mut config = at_bench_size_on(set, &name, &[Technique::MaxMip, Technique::Pom], view);
        let material = &mut config.scene.materials[0];
        material.params.maxmip_levels = levels;
        material.params.maxmip_iterations = iterations;
        let report = run(&gpu.device, &config).unwrap();
        let walk = mean_error(&report, Technique::MaxMip.name(), view, None);
        let pom = mean_error(&report, Technique::Pom.name(), view, None);
        eprintln!("{set} at {view} deg: maxmip {levels} levels, {iterations} visits: {walk:.4}, pom {pom:.4}");
        assert!(
            walk <= pom / 4.0,
            "{set} at {view} degrees: maxmip {levels} levels {iterations}: {walk:.4}, pom {pom:.4}"
        );
    }
    gpu.finish();
}

#[test]
fn every_round_draws_with_renderers_made_for_it_unless_they_are_kept() {
    // Two settings at one view, 2 frames a visit and 6 needed: at least three rounds. A round
    // visits the one row (POM) next to its baseline (normal mapping), so each round after the
    // first makes both renderers again.
    let gpu = Gpu::open();
    for fresh in [true, false] {
        let mut config = small(
            &format!("renderers-{fresh}"),
            &[Technique::Normal, Technique::Pom],
            &[0.0],
        );
        (config.frames, config.frames_per_visit, config.max_seconds) = (6, 2, 2.0);
        config.fresh_renderers = fresh;
        let report = run(&gpu.device, &config).unwrap();
        let rounds = &report.rounds;
        assert!(rounds.rounds >= 3, "{rounds:?}");
        assert_eq!(rounds.fresh_renderers, fresh);
        let made = if fresh { 2 * rounds.rounds as usize } else { 2 };
        assert_eq!(rounds.renderers_made, made, "{rounds:?}");
    }
    gpu.finish();
}
