//! The quick stability suite with validation on: every case passes its rules (no NaN or
//! Inf, a picture at 89.9 degrees, finite errors, tessellation within its triangle budget).

use crate::common;

use common::Gpu;
use tmtechs::bench::metrics::uv_errors;
use tmtechs::bench::stability;
use tmtechs::bench::truth::ground_truth::MeasuredPlane;
use tmtechs::formats::{overrides, presets};
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

#[test]
fn the_quick_stability_suite_passes() {
    let gpu = Gpu::open();
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("stability-quick");
    let results = stability::run(&gpu.device, true, 128, 96, &out).expect("the suite runs");
    assert!(results.len() >= 20, "{} cases", results.len());
    let failed: Vec<_> = results.iter().filter(|r| !r.pass).collect();
    assert!(failed.is_empty(), "{}", stability::summary(&results));
    // The grazing views drew something and measured a finite error.
    for r in results.iter().filter(|r| r.case.view_deg == 89.9) {
        assert!(r.covered > 0, "{}", r.case.name);
    }
    // Loop caps are a guard, not a limit normal cases reach: at most 1% of any case's pixels.
    for r in &results {
        let caps = r.samples.map_or(0.0, |c| c.cap_hits);
        assert!(
            caps <= 0.01,
            "{}: {:.1}% of pixels hit a loop cap",
            r.case.name,
            100.0 * caps
        );
    }
    assert!(out.join("stability.json").exists() && out.join("stability.md").exists());
    gpu.finish();
}

// A case built to produce NaN is reported as failing. No input the scene checks accept makes one
// (non-finite numbers and out-of-range parameters are refused before they reach a shader), so the
// case has the renderer add NaN to every surface colour (`Renderer::inject_nan`).
#[test]
fn a_case_that_draws_nan_fails() {
    let gpu = Gpu::open();
    let mut case = stability::Case {
        name: "pom, NaN injected".into(),
        technique: "pom",
        view_deg: 60.0,
        set: vec![],
        scene: None,
        inject_nan: false,
        limitation: None,
    };
    let clean = stability::run_case(&gpu.device, &case, 64, 48, None).unwrap();
    assert!(clean.pass, "without the fault: {}", clean.rule);
    case.inject_nan = true;
    // A failing case leaves its picture and, on the plane, its error map.
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("stability-nan");
    std::fs::create_dir_all(out.join("images")).unwrap();
    let r = stability::run_case(&gpu.device, &case, 64, 48, Some(&out.join("images"))).unwrap();
    assert!(!r.pass, "a NaN picture passed");
    assert_eq!(r.rule, "NaN or Inf pixels");
    let map = r.map.as_deref().expect("a failing case's map");
    assert!(
        map.ends_with("-error.png") && out.join(map).exists(),
        "{map}"
    );
    assert!(out.join("images/pom-NaN-injected.png").exists());
    // Every pixel the clean case covers, in all three colour components.
    assert!(
        r.hdr_nan >= 3 * clean.covered,
        "{} NaN components, {} pixels",
        r.hdr_nan,
        clean.covered
    );
    gpu.finish();
}

#[test]
fn more_layers_never_make_the_error_larger_at_any_view() {
    // Within 10% + 0.02 texel, as tests/techniques.rs allows at the benchmark's views.
    let gpu = Gpu::open();
    for technique in ["relief", "pom"] {
        for view_deg in [0.0, 60.0, 85.0, 89.9] {
            let mut previous: Option<(u32, f64)> = None;
            for layers in [8, 32, 128] {
                let case = stability::Case {
                    name: format!("{technique} {layers} layers {view_deg} deg"),
                    technique,
                    view_deg,
                    set: vec![
                        format!("material.min_layers={layers}"),
                        format!("material.max_layers={layers}"),
                    ],
                    scene: None,
                    inject_nan: false,
                    limitation: None,
                };
                let r = stability::run_case(&gpu.device, &case, 128, 96, None).unwrap();
                let mean = r.error.expect("a plane case")[0];
                eprintln!("{}: {mean:.3}", case.name);
                if let Some((fewer, before)) = previous {
                    assert!(
                        mean <= before * 1.1 + 0.02,
                        "{technique} at {view_deg} deg: {layers} layers {mean:.3} texels, {fewer} layers {before:.3}"
                    );
                }
                previous = Some((layers, mean));
            }
        }
    }
    gpu.finish();
}

/// The large-tiling view: the generated set at 2048 seen from here, 320x240 (the numbers of
/// docs/techniques.md, "Precision at large tilings", come from this view). From -Z the nearest
/// pixels, most of the picture, see the plane's small coordinates (v = k (z + 1) / 2 near 0): the
/// precision held here is the tiling's, apart from the magnitude of the coordinates near the
/// camera, which adds to the floor on its own (docs/techniques.md).
const LARGE_TILING_EYE: &str = "0,0.8,-1.6";

/// The large-tiling view and five eyes within 13 cm of it, fixed in advance rather than picked by
/// their results. At tiling 1 the view holds about fifteen bricks and its mean error is a few wall
/// pixels 100 to 300 texels off, so moving the eye 5 cm can double it. Its mean over these eyes is
/// the tiling-1 error a view over a thousand tiles, which averages every placement of the tile
/// already, is compared with.
const LARGE_TILING_EYES: [&str; 6] = [
    LARGE_TILING_EYE,
    "0.05,0.8,-1.6",
    "0.1,0.8,-1.55",
    "-0.07,0.8,-1.62",
    "0.13,0.8,-1.5",
    "-0.11,0.8,-1.57",
];

/// The large-tiling case from `LARGE_TILING_EYE`.
fn large_tiling_scene(technique: &str, tiling: u32, height_scale: Option<f32>) -> Scene {
    large_tiling_scene_from(LARGE_TILING_EYE, technique, tiling, height_scale)
}

fn large_tiling_scene_from(
    eye: &str,
    technique: &str,
    tiling: u32,
    height_scale: Option<f32>,
) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    let technique = Technique::COMPILED
        .into_iter()
        .find(|t| t.name() == technique)
        .unwrap();
    scene.set_technique(technique);
    let mut sets = vec![
        "material.texture_size=2048".to_string(),
        format!("camera.eye={eye}"),
        format!("model.tiling={tiling}"),
    ];
    sets.extend(height_scale.map(|s| format!("material.height_scale={s}")));
    for s in &sets {
        overrides::apply(&mut scene, s).unwrap();
    }
    scene
}

const LARGE_TILING_SIZE: (u32, u32) = (320, 240);

/// The measured uv of every pixel of `scene`, and the measured plane.
fn measure_uv(gpu: &Gpu, scene: &Scene) -> (Vec<[f32; 2]>, MeasuredPlane) {
    let (w, h) = LARGE_TILING_SIZE;
    let mut headless = Headless::new(&gpu.device, scene, w, h, true).unwrap();
    headless.render(scene).unwrap();
    let uv = headless.read_uv().unwrap().unwrap();
    let max_size = gpu.device.physical.limits.max_image_dimension2_d;
    (uv, MeasuredPlane::of_scene(scene, max_size).unwrap())
}

/// Mean texel error of `measured` against `exact`.
fn mean_error(measured: &[[f32; 2]], exact: &[Option<[f64; 2]>], plane: &MeasuredPlane) -> f64 {
    uv_errors(measured, exact, plane.texture_size).1.texels.mean
}

/// The floor at `tiling`: texture mapping's error at height 0, and its uv, the start of every ray.
fn floor_and_starts(gpu: &Gpu, tiling: u32) -> (f64, Vec<[f32; 2]>) {
    let (w, h) = LARGE_TILING_SIZE;
    let scene = large_tiling_scene("texture", tiling, Some(0.0));
    let (uv, plane) = measure_uv(gpu, &scene);
    (
        mean_error(&uv, &plane.exact(&scene.camera, w, h), &plane),
        uv,
    )
}

/// A search's error at `tiling` split at the renderer's own start of each ray (`starts`).
struct Split {
    /// Against the exact hit, as `render --error-out` measures it.
    total: f64,
    /// Against the exact search from the same start: what the search itself loses.
    lost: f64,
    /// The exact search from that start against the exact hit: what the start carries.
    carried: f64,
}

fn split_at_start(gpu: &Gpu, technique: &str, tiling: u32, starts: &[[f32; 2]]) -> Split {
    let (w, h) = LARGE_TILING_SIZE;
    let scene = large_tiling_scene(technique, tiling, None);
    let (uv, plane) = measure_uv(gpu, &scene);
    let exact = plane.exact(&scene.camera, w, h);
    let from_start = plane.exact_from(&scene.camera, w, h, starts);
    let from_start_f32: Vec<[f32; 2]> = from_start
        .iter()
        .map(|e| e.map_or([f32::NAN; 2], |e| [e[0] as f32, e[1] as f32]))
        .collect();
    Split {
        total: mean_error(&uv, &exact, &plane),
        lost: mean_error(&uv, &from_start, &plane),
        carried: mean_error(&from_start_f32, &exact, &plane),
    }
}

// What the searches lose at large tilings, split from what their start carries (docs/techniques.md,
// "Precision at large tilings"): from tiling 10 on, where the floor is 0.002 texel, every pixel's
// ray starts somewhere else in the tile than at tiling 1, and the searches lose some tenths of a
// texel there from an exact start already (tilings 10, 100, 300; `large_tiling_table` below). So
// the error is split at the renderer's own interpolated start (texture mapping's uv at height 0,
// whose error is the floor): what that start carries through an exact search, and what the search
// loses from it. Both are held here; the second is the searches' precision, and catches searches
// run in the surface's frame instead of the tile's. The target in its own terms is the next test.
#[test]
fn large_tilings_lose_no_more_than_their_start_point() {
    let gpu = Gpu::open();
    // A tiling where precision does not matter (floor 0.002 texel) but the rays sample the tile
    // the same way, and the target's (1000).
    let floors = [10, 1000].map(|tiling| (tiling, floor_and_starts(&gpu, tiling)));
    for technique in ["pom", "relief"] {
        let mut lost = Vec::new();
        for (tiling, (floor, starts)) in &floors {
            let s = split_at_start(&gpu, technique, *tiling, starts);
            eprintln!(
                "{technique} at tiling {tiling}: {:.3} texels; from its own start {:.3}, the start \
                 through an exact search {:.3}, floor {floor:.3}",
                s.total, s.lost, s.carried
            );
            // The floor is not amplified on average by the other faces a shifted ray meets.
            assert!(
                s.carried <= floor + 0.05,
                "{technique} at tiling {tiling}: the start carries {:.3} texels through an exact \
                 search, the floor is {floor:.3}",
                s.carried
            );
            lost.push(s.lost);
        }
        assert!(
            lost[1] <= lost[0] + 0.05,
            "{technique}: from its own start the search loses {:.3} texels at tiling 1000, {:.3} at \
             tiling 10",
            lost[1],
            lost[0]
        );
    }
    gpu.finish();
}

/// Mean texel error of `technique` over the eyes of `LARGE_TILING_EYES` (`height_scale` as there).
fn mean_over_eyes(gpu: &Gpu, technique: &str, tiling: u32, height_scale: Option<f32>) -> f64 {
    let (w, h) = LARGE_TILING_SIZE;
    let errors: Vec<f64> = LARGE_TILING_EYES
        .iter()
        .map(|eye| {
            let scene = large_tiling_scene_from(eye, technique, tiling, height_scale);
            let (uv, plane) = measure_uv(gpu, &scene);
            mean_error(&uv, &plane.exact(&scene.camera, w, h), &plane)
        })
        .collect();
    eprintln!("{technique} at tiling {tiling}, per eye: {errors:.3?}");
    errors.iter().sum::<f64>() / errors.len() as f64
}

// The precision target at large tilings: at tiling 1000 on the 2048 map, pom and relief within
// 0.05 texel of their tiling-1 error plus the interpolation floor (texture mapping at height 0).
// Each error is the mean over the same six eyes (`LARGE_TILING_EYES`): from one eye alone the
// tiling-1 error is a matter of luck.
#[test]
fn large_tilings_stay_within_the_floor_of_tiling_one() {
    let gpu = Gpu::open();
    let floor = mean_over_eyes(&gpu, "texture", 1000, Some(0.0));
    for technique in ["pom", "relief"] {
        let one = mean_over_eyes(&gpu, technique, 1, None);
        let thousand = mean_over_eyes(&gpu, technique, 1000, None);
        eprintln!("{technique}: tiling 1 {one:.3}, tiling 1000 {thousand:.3}, floor {floor:.3}");
        assert!(
            thousand <= one + floor + 0.05,
            "{technique}: {thousand:.3} texels at tiling 1000, against {one:.3} at tiling 1 and a \
             floor of {floor:.3}"
        );
    }
    gpu.finish();
}

/// The table of docs/techniques.md, "Precision at large tilings" (about 30 s):
/// `cargo test --test stability large_tiling_table -- --ignored --nocapture`.
#[test]
#[ignore = "prints the docs' table; the test above holds what matters"]
fn large_tiling_table() {
    let gpu = Gpu::open();
    println!("| tiling | floor | technique | error | from its own start | the start through an exact search |");
    println!("|---|---|---|---|---|---|");
    for tiling in [1, 10, 100, 300, 1000] {
        let (floor, starts) = floor_and_starts(&gpu, tiling);
        for technique in ["pom", "relief"] {
            let s = split_at_start(&gpu, technique, tiling, &starts);
            println!(
                "| {tiling} | {floor:.3} | {technique} | {:.3} | {:.3} | {:.3} |",
                s.total, s.lost, s.carried
            );
        }
    }
    gpu.finish();
}
