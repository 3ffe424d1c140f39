//! The benchmark on whole scenes (`bench --scene`, src/bench/scene_bench.rs): every output
//! written, per-material rows through the material-id output, the reference's zero error against
//! itself. No test here asserts a time.

use crate::common;

use common::Gpu;
use std::path::{Path, PathBuf};
use tmtechs::bench::benchmark as run;
use tmtechs::bench::report::{BenchReport, ErrorKind};
use tmtechs::bench::run::BenchConfig;
use tmtechs::bench::scene_bench::OTHERS;
use tmtechs::formats::{shared_data, xml};
use tmtechs::permutation::Technique;

fn out_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

/// `bench --quick --scene FILE` at a small size, one frame per row: correctness, not times.
fn quick(scene: &str, name: &str, techniques: Option<&[Technique]>) -> BenchConfig {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(scene);
    let mut config = BenchConfig::quick(out_dir(name));
    config.scene = xml::load_scene(&path).unwrap();
    if let Some(t) = techniques {
        config.techniques = t.to_vec();
    }
    common::one_frame_rows(config, (64, 48))
}

/// What every scene run must have: its files, image-error rows with FLIP maps, per-material rows
/// (each height-mapped material, then the others), zero error of the reference against itself.
fn check_outputs(report: &BenchReport, dir: &Path, mapped: &[&str], views: usize) {
    common::assert_bench_outputs(dir);
    assert_eq!(report.views().len(), views);
    let pixels = (report.size[0] * report.size[1]) as usize;
    for r in &report.results {
        assert_eq!(r.error, ErrorKind::ImageVsReference);
        let flip = r.flip_map.as_ref().expect("a FLIP map");
        for image in [&r.picture, flip, &r.cost_map] {
            assert!(dir.join(image).is_file(), "{image} missing");
        }
        let names: Vec<&str> = r.materials.iter().map(|m| m.material.as_str()).collect();
        assert_eq!(names[..names.len() - 1], *mapped);
        assert_eq!(names.last(), Some(&OTHERS));
        let (others, own) = r.materials.split_last().unwrap();
        assert!(own.iter().all(|m| m.shading.is_some()) && others.shading.is_none());
        assert!(r.materials.iter().map(|m| m.pixels).sum::<usize>() <= pixels);
        // Timestamps around each material's draws, on a device with timestamps.
        assert!(r.materials.iter().all(|m| m.gpu_ms.is_some()), "{names:?}");
        let (rmse, flip) = (r.image_rmse.unwrap(), r.image_flip.unwrap());
        assert!((0.0..=1.0).contains(&rmse) && (0.0..=1.0).contains(&flip));
        if r.technique == "reference" {
            assert_eq!((rmse, flip), (0.0, 0.0), "reference at {}", r.view);
            for m in r.materials.iter().filter(|m| m.pixels > 0) {
                assert_eq!((m.image_rmse, m.image_flip), (Some(0.0), Some(0.0)));
            }
        }
    }
    // Some height-mapped material is on screen in every view.
    for view in report.views() {
        let reference = report
            .results
            .iter()
            .find(|r| r.technique == "reference" && r.view == view)
            .unwrap();
        let on_screen: usize = reference
            .materials
            .iter()
            .rev()
            .skip(1)
            .map(|m| m.pixels)
            .sum();
        assert!(on_screen > 0, "no height-mapped material in view {view}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    for r in json["results"].as_array().unwrap() {
        assert_eq!(r["error"], "image_vs_reference");
        assert!(r["view"].is_string() && r["view_deg"].is_null());
        assert!(r["materials"][0]["gpu_ms"]["median"].is_number());
        assert!(r["materials"][0]["shading"].is_string());
    }
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("## Per material") && md.contains(mapped[0]));
    let html = std::fs::read_to_string(dir.join("report.html")).unwrap();
    let (images, rows) = tmtechs::bench::report::html::page_contents(&html).unwrap();
    for image in &images {
        assert!(
            dir.join(image).is_file(),
            "report.html names {image}, which is missing"
        );
    }
    let materials: usize = report.results.iter().map(|r| r.materials.len()).sum();
    assert_eq!(rows.len(), 2 + report.results.len() + materials);
}

#[test]
fn quick_sponza_run_has_per_material_rows() {
    if shared_data::sponza_for_test("quick_sponza_run_has_per_material_rows").is_none() {
        return;
    }
    let gpu = Gpu::open();
    let config = quick("scenes/sponza.xml", "scene-bench-sponza", None);
    let report = run(&gpu.device, &config).unwrap();
    let mapped =
        ["Bricks", "Arches", "ColumnA", "Lion", "VaseRound"].map(|m| format!("sponza.obj/{m}"));
    let mapped: Vec<&str> = mapped.iter().map(String::as_str).collect();
    // The camera and Sponza's three <view>s; every technique, the reference first.
    check_outputs(&report, &config.out_dir, &mapped, 4);
    assert_eq!(report.results.len(), config.techniques.len() * 4);
    assert_eq!(report.results[0].technique, "reference");
    gpu.finish();
}

#[test]
fn a_scene_of_shapes_with_command_line_views() {
    let gpu = Gpu::open();
    let mut config = quick(
        "scenes/geometry-pack.xml",
        "scene-bench-shapes",
        Some(&[Technique::Pom, Technique::Normal]),
    );
    config.views = vec!["camera".into(), "above=0,6,1/0,0,0".into()];
    let report = run(&gpu.device, &config).unwrap();
    let mapped: Vec<&str> = config
        .scene
        .materials
        .iter()
        .filter(|m| m.has_height_map())
        .map(|m| m.name.as_str())
        .collect();
    check_outputs(&report, &config.out_dir, &mapped, 2);
    // The reference was added, first; normal mapping differs from it somewhere.
    let techniques: Vec<&str> = report
        .results
        .iter()
        .map(|r| r.technique.as_str())
        .collect();
    assert_eq!(
        techniques,
        ["reference", "reference", "pom", "pom", "normal", "normal"]
    );
    assert!(report.results[4].image_flip.unwrap() > 0.0);
    gpu.finish();
}

#[test]
fn a_compressed_scene_run_compares_each_material_with_its_uncompressed_picture() {
    common::cold_cone_cache();
    let gpu = Gpu::open();
    let mut config = quick(
        "scenes/geometry-pack.xml",
        "scene-bench-compressed",
        Some(&[Technique::Pom]),
    );
    tmtechs::formats::overrides::apply(&mut config.scene, "material.texture_compression=bc")
        .unwrap();
    let report = run(&gpu.device, &config).unwrap();
    for r in &report.results {
        let c = r.compression.as_ref().expect("every row is compressed");
        assert!(c.flip.is_some_and(|f| f > 0.0 && f < 0.2), "{:?}", c.flip);
        let (bytes, plain) = (
            c.texture_bytes.unwrap(),
            c.uncompressed_texture_bytes.unwrap(),
        );
        assert!(bytes * 2 < plain, "{bytes} of {plain}");
        for m in r.materials.iter().filter(|m| m.pixels > 0) {
            let mc = m.compression.as_ref().expect("per material");
            assert!(mc.flip.is_some(), "{}", m.material);
            assert!(
                mc.texture_bytes.unwrap() < mc.uncompressed_texture_bytes.unwrap(),
                "{}",
                m.material
            );
        }
    }
    let md = std::fs::read_to_string(config.out_dir.join("report.md")).unwrap();
    assert!(md.contains("## Block compression"), "{md}");
    gpu.finish();
}
