//! Shimmer along camera paths (`bench --path`, src/bench/temporal/): a still camera has no
//! temporal residual, an exact technique moved by whole pixels next to none, and the orderings
//! the measure exists to show (a coarse layered search shimmers more than the exact traversal;
//! mip-aware height sampling shimmers less than plain sampling). No test here asserts a time.

use crate::common;

use common::Gpu;
use glam::Vec3;
use image::AnimationDecoder;
use std::path::PathBuf;
use tmtechs::bench::benchmark;
use tmtechs::bench::report::BenchReport;
use tmtechs::bench::run::BenchConfig;
use tmtechs::bench::temporal::TemporalResult;
use tmtechs::formats::scene_source;
use tmtechs::model::camera_path::{built_in, CameraPath, PathKey};
use tmtechs::permutation::Technique;

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// A plane run of `techniques` along `path` at `size`, one timing frame per row, with `sets`
/// applied as `--set` does.
fn along(
    gpu: &Gpu,
    name: &str,
    path: CameraPath,
    techniques: &[Technique],
    sets: &[&str],
    size: (u32, u32),
) -> BenchReport {
    let mut config = BenchConfig::quick(out_dir(name));
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    scene_source::assign(&mut config.scene, None, &sets).unwrap();
    let config = BenchConfig {
        techniques: techniques.to_vec(),
        views_deg: vec![85.0],
        sets,
        path: Some(path),
        ..common::one_frame_rows(config, size)
    };
    benchmark(&gpu.device, &config).unwrap()
}

fn row<'a>(report: &'a BenchReport, technique: &str) -> &'a TemporalResult {
    report
        .temporal
        .iter()
        .find(|t| t.technique == technique)
        .unwrap_or_else(|| panic!("no {technique} row"))
}

/// Frames of the flipbook at `path`.
fn flipbook_frames(path: &std::path::Path) -> usize {
    let file = std::io::BufReader::new(std::fs::File::open(path).unwrap());
    let decoder = image::codecs::png::PngDecoder::new(file).unwrap();
    let frames = decoder.apng().unwrap().into_frames();
    frames.collect_frames().unwrap().len()
}

#[test]
fn a_still_camera_has_no_residual_for_any_technique() {
    let gpu = Gpu::open();
    let mut techniques = Technique::ALL.to_vec();
    techniques.extend(Technique::NEW);
    techniques.push(Technique::Reference);
    let report = along(
        &gpu,
        "temporal-static",
        built_in("static", 4).unwrap(),
        &techniques,
        &[],
        (64, 48),
    );
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("temporal-static");
    assert_eq!(report.temporal.len(), techniques.len());
    for t in &report.temporal {
        let m = &t.measures;
        assert_eq!(m.frames, 4, "{}", t.technique);
        assert_eq!(
            (m.residual_mean, m.residual_p99, m.residual_visible),
            (0.0, 0.0, 0.0),
            "{}",
            t.technique
        );
        assert!(m.rmse > 0.0 && m.flip.is_some(), "{}: {m:?}", t.technique);
        assert_eq!(flipbook_frames(&dir.join(&t.flipbook)), 4, "{}", t.flipbook);
    }
    // Texture mapping has no relief: its still error against the exact surface is the largest.
    let texture = row(&report, "texture").measures.rmse;
    assert!(texture > row(&report, "maxmip").measures.rmse);
    let csv = std::fs::read_to_string(dir.join("temporal.csv")).unwrap();
    assert_eq!(csv.lines().count(), techniques.len() + 1);
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    assert!(html.contains("Shimmer along the camera path") && html.contains("flipbooks/"));
    assert!(std::fs::read_to_string(dir.join("report.md"))
        .unwrap()
        .contains("shimmer_vs_time.png"));
    for chart in ["shimmer_vs_time.png", "shimmer_vs_time.svg"] {
        assert!(dir.join(chart).is_file(), "{chart}");
    }
    gpu.finish();
}

/// Looking straight down from 2 units, the eye moving `step` pixels' worth of the plane each
/// frame (the plane's pixel at that distance, 64 x 48 with a 60-degree field of view).
fn shift_path(step_pixels: f32, frames: u32, height: f32) -> CameraPath {
    let pixel = 2.0 * height * (30f32).to_radians().tan() / 48.0;
    let keys = (0..frames)
        .map(|i| {
            let x = i as f32 * step_pixels * pixel;
            PathKey {
                eye: Vec3::new(x, height, 0.0),
                target: Vec3::new(x, 0.0, 0.0),
            }
        })
        .collect();
    CameraPath {
        name: format!("shift{step_pixels}"),
        keys,
        frames,
    }
}

#[test]
fn a_whole_pixel_shift_is_next_to_no_residual_for_the_exact_technique() {
    // Close over the plane, where a pixel covers a fraction of a texel: the still error of the
    // exact traversal (one sample against sixteen) is small, so moving its pattern by a pixel
    // changes little. Texture mapping's large still error (no relief) moves with it.
    let gpu = Gpu::open();
    let techniques = [Technique::MaxMip, Technique::Texture];
    let path = shift_path(1.0, 6, 0.1);
    let report = along(&gpu, "temporal-shift", path, &techniques, &[], (64, 48));
    let (exact, texture) = (row(&report, "maxmip"), row(&report, "texture"));
    let m = &exact.measures;
    assert!(m.residual_mean < 1.0 / 255.0, "{m:?}");
    assert!(
        m.residual_mean < 0.5 * texture.measures.residual_mean,
        "{m:?} {:?}",
        texture.measures
    );
    gpu.finish();
}

const EIGHT_LAYERS: [&str; 2] = ["material.max_layers=8", "material.min_layers=8"];

#[test]
fn on_the_strafe_path_eight_layers_shimmer_more_than_the_exact_traversal() {
    let gpu = Gpu::open();
    let techniques = [Technique::MaxMip, Technique::SteepParallax];
    let path = built_in("strafe", 30).unwrap();
    let report = along(
        &gpu,
        "temporal-strafe",
        path,
        &techniques,
        &EIGHT_LAYERS,
        (160, 120),
    );
    let (exact, steep) = (row(&report, "maxmip"), row(&report, "steep-parallax"));
    assert!(
        steep.measures.residual_mean > exact.measures.residual_mean,
        "{:?} {:?}",
        steep.measures,
        exact.measures
    );
    gpu.finish();
}

#[test]
fn mip_aware_height_sampling_shimmers_less_along_the_orbit() {
    let gpu = Gpu::open();
    let techniques = [Technique::Pom, Technique::SteepParallax];
    let run = |name: &str, mip: &str| {
        let mip = format!("material.mip_lod={mip}");
        let sets = [EIGHT_LAYERS[0], EIGHT_LAYERS[1], &mip];
        let path = built_in("orbit", 60).unwrap();
        along(&gpu, name, path, &techniques, &sets, (160, 120))
    };
    let (plain, mip) = (run("temporal-plain", "false"), run("temporal-mip", "true"));
    let (p, m) = (&row(&plain, "pom").measures, &row(&mip, "pom").measures);
    assert!(m.residual_mean < p.residual_mean, "{m:?} {p:?}");
    assert!(m.residual_p99 < p.residual_p99, "{m:?} {p:?}");
    let (p, m) = (
        &row(&plain, "steep-parallax").measures,
        &row(&mip, "steep-parallax").measures,
    );
    assert!(m.residual_p99 < p.residual_p99, "{m:?} {p:?}");
    gpu.finish();
}

#[test]
fn a_path_that_is_not_there_is_refused_by_name() {
    let out = common::tmtechs(&["bench", "--quick", "--path", "spiral", "--out", "target/x"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("`spiral` is not a built-in path (orbit, dolly, strafe, static)"),
        "{stderr}"
    );
    let out = common::tmtechs(&["bench", "--path", "orbit", "--path-frames", "0"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && stderr.contains("--path-frames"),
        "{stderr}"
    );
    let scene = "tests/scenes/bad/path-no-key.xml";
    let out = common::tmtechs(&["bench", "--quick", "--path", scene]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains(&format!("{scene}:3:")), "{stderr}");
}

#[test]
fn layer_jitter_breaks_poms_bands_along_the_strafe() {
    let gpu = Gpu::open();
    let run = |name: &str, jitter: &str| {
        let jitter = format!("material.layer_jitter={jitter}");
        let sets = [EIGHT_LAYERS[0], EIGHT_LAYERS[1], &jitter];
        let path = built_in("strafe", 60).unwrap();
        along(&gpu, name, path, &[Technique::Pom], &sets, (160, 120))
    };
    let (banded, jittered) = (
        run("temporal-bands", "false"),
        run("temporal-jitter", "true"),
    );
    let (b, j) = (
        &row(&banded, "pom").measures,
        &row(&jittered, "pom").measures,
    );
    // The largest frame-to-frame jumps (bands sliding over the surface) shrink.
    assert!(j.residual_p99 < b.residual_p99, "{j:?} {b:?}");
    // And the still frame at 85 degrees is nearer the exact surface.
    let error = |r: &BenchReport| r.results[0].uv_error_texels.mean;
    assert!(error(&jittered) < error(&banded));
    gpu.finish();
}

#[test]
fn a_scene_runs_along_its_own_path() {
    let gpu = Gpu::open();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/geometry-pack.xml");
    let scene = tmtechs::formats::xml::load_scene(&path).unwrap();
    let mut pass = scene
        .paths
        .iter()
        .find(|p| p.name == "pass")
        .unwrap()
        .clone();
    pass.frames = 3;
    let config = BenchConfig {
        scene,
        techniques: vec![Technique::Pom],
        path: Some(pass),
        ..common::one_frame_rows(BenchConfig::quick(out_dir("temporal-scene")), (64, 48))
    };
    let report = benchmark(&gpu.device, &config).unwrap();
    // The scene run adds its reference technique; both are measured along the path.
    let names: Vec<&str> = report
        .temporal
        .iter()
        .map(|t| t.technique.as_str())
        .collect();
    assert_eq!(names, ["reference", "pom"]);
    for t in &report.temporal {
        assert_eq!((t.path.as_str(), t.measures.frames), ("pass", 3));
        assert!(
            t.measures.residual_mean > 0.0,
            "{}: the camera moves",
            t.technique
        );
        let book = config.out_dir.join(&t.flipbook);
        assert_eq!(flipbook_frames(&book), 3);
    }
    gpu.finish();
}

#[test]
fn a_path_too_long_for_its_references_is_refused_before_drawing() {
    let out = common::tmtechs(&[
        "bench",
        "--quick",
        "--path",
        "orbit",
        "--path-frames",
        "10000",
        "--size",
        "320x240",
        "--techniques",
        "normal",
        "--out",
        "target/tmtechs-temporal-long",
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains("10000 frames at 320x240 would keep 2.9 GiB of reference pictures"),
        "{stderr}"
    );
}
