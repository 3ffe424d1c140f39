//! Scene files end to end: every preset, the file-map scenes and every shipped scene in `scenes/`
//! (Sponza apart, skipped where it is absent) render headless with the validation layer on, and the layer says nothing
//! (errors and warnings, leak reports at teardown included). Small images keep it to seconds on
//! lavapipe.

use crate::common;

use common::{tmtechs, xml_files, Gpu};
use std::path::{Path, PathBuf};
use std::time::Instant;
use tmtechs::formats::{presets, shared_data, texture_set, xml};
use tmtechs::model::Scene;
use tmtechs::render::headless::Headless;

/// Renders each scene once on one validated device at `width` x `height`, then tears everything
/// down and asserts the validation layer reported nothing (`Gpu::finish`). Returns each frame's
/// HDR pixels.
fn render_validated(scenes: &[Scene], width: u32, height: u32) -> Vec<Vec<f32>> {
    let gpu = Gpu::open();
    let mut frames = Vec::new();
    for scene in scenes {
        // Not common::render: a failure here must say which scene.
        let start = Instant::now();
        let mut headless = Headless::new(&gpu.device, scene, width, height, false)
            .unwrap_or_else(|e| panic!("{}: {e}", scene.source));
        headless
            .render(scene)
            .unwrap_or_else(|e| panic!("{}: {e}", scene.source));
        frames.push(headless.read_hdr().expect("hdr readback"));
        let seconds = start.elapsed().as_secs_f64();
        eprintln!("{}: built and drawn in {seconds:.2} s", scene.source);
    }
    gpu.finish();
    frames
}

/// Whether the picture shows more than the background, and nothing that is not a number.
fn shows_something(hdr: &[f32], background: [f32; 3]) -> bool {
    let finite = hdr.iter().all(|v| v.is_finite());
    let covered = hdr
        .chunks_exact(4)
        .any(|p| (0..3).any(|c| (p[c] - background[c]).abs() > 1e-3));
    finite && covered
}

#[test]
fn every_preset_renders_validation_clean() {
    let list = presets::list();
    let scenes: Vec<Scene> = list
        .iter()
        .map(|p| presets::by_name(p.name).unwrap())
        .collect();
    for ((p, scene), frame) in list
        .iter()
        .zip(&scenes)
        .zip(render_validated(&scenes, 96, 72))
    {
        let background = scene.settings.background;
        assert!(shows_something(&frame, background), "preset {}", p.name);
    }
}

#[test]
fn file_map_scenes_render_validation_clean() {
    // Every scene in tests/scenes/good: map files beside it, of every kind a real file can be.
    let mut scenes: Vec<Scene> = xml_files("tests/scenes/good")
        .iter()
        .map(|p| xml::load_scene(p).unwrap_or_else(|e| panic!("{e}")))
        .collect();
    // A real set with a packed normal+height map under a colour map of another size.
    let assets = texture_set::real_sets_dir();
    let rockwall = xml::parse_scene(
        r#"<scene>
             <camera eye="0,1,1.5"/>
             <light kind="point" position="0.5,1,0.5"/>
             <material name="rock" technique="relief" self_shadow="true" height_scale="0.06"
                       colour="rockwall.tga" normal="rockwall_NH.tga" normal_y="gl"
                       height_kind="normal-alpha"/>
             <model shape="plane" tiling="2"/>
           </scene>"#,
        "rockwall scene",
        &assets.join("ogre-rockwall"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    scenes.push(rockwall);
    for (scene, frame) in scenes.iter().zip(render_validated(&scenes, 96, 72)) {
        let background = scene.settings.background;
        assert!(shows_something(&frame, background), "{}", scene.source);
    }
}

/// The scene files shipped in `scenes/` (not the presets), by name.
fn shipped_scenes() -> Vec<PathBuf> {
    xml_files("scenes")
        .into_iter()
        .map(|p| Path::new(env!("CARGO_MANIFEST_DIR")).join(p))
        .collect()
}

#[test]
fn every_shipped_scene_renders_validation_clean() {
    let files = shipped_scenes();
    let names: Vec<String> = files
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for expected in [
        "frog",
        "gallery",
        "geometry-pack",
        "multi-light",
        "sponza",
        "stress",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "no scenes/{expected}.xml"
        );
    }
    let (sponza, own): (Vec<PathBuf>, Vec<PathBuf>) =
        files.into_iter().partition(|p| needs_sponza(p));
    assert!(!sponza.is_empty() && !own.is_empty());
    render_scene_files(&own);
}

#[test]
fn sponza_scenes_render_validation_clean() {
    // The scenes that draw Sponza, which stays outside the repository: skipped where it is absent.
    if shared_data::sponza_for_test("sponza_scenes_render_validation_clean").is_none() {
        return;
    }
    let files: Vec<PathBuf> = shipped_scenes()
        .into_iter()
        .filter(|p| needs_sponza(p))
        .collect();
    render_scene_files(&files);
}

/// Whether a shipped scene draws Sponza (it names `assets/sponza/`).
fn needs_sponza(path: &Path) -> bool {
    std::fs::read_to_string(path).is_ok_and(|text| text.contains("assets/sponza/"))
}

/// Reads each scene file (timing it) and renders it small with validation on: something shows.
fn render_scene_files(files: &[PathBuf]) {
    let scenes: Vec<Scene> = files
        .iter()
        .map(|path| {
            let start = Instant::now();
            let scene = xml::load_scene(path).unwrap_or_else(|e| panic!("{e}"));
            let seconds = start.elapsed().as_secs_f64();
            eprintln!("{}: read in {seconds:.2} s", path.display());
            scene
        })
        .collect();
    // Small, so that Sponza's 262k triangles and parallax walls take seconds on lavapipe.
    for (scene, frame) in scenes.iter().zip(render_validated(&scenes, 160, 120)) {
        let background = scene.settings.background;
        assert!(shows_something(&frame, background), "{}", scene.source);
    }
}

#[test]
fn list_scenes_names_every_shipped_scene() {
    let o = tmtechs(&["list", "scenes"]);
    assert!(o.status.success());
    let listed = String::from_utf8_lossy(&o.stdout);
    for path in shipped_scenes() {
        let name = path.file_name().unwrap().to_string_lossy();
        let line = listed
            .lines()
            .find(|l| l.contains(name.as_ref()))
            .unwrap_or_else(|| panic!("`list scenes` lacks {name}:\n{listed}"));
        // With its description.
        assert!(line.split_whitespace().count() > 2, "{line}");
    }
}

#[test]
fn render_takes_a_scene_file() {
    let out = std::env::temp_dir().join(format!("tmtechs-scene-{}.png", std::process::id()));
    let out_arg = out.to_str().unwrap();
    let good = "tests/scenes/good/files.xml";
    let o = tmtechs(&[
        "render", "--scene", good, "--size", "16x12", "--out", out_arg,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let _ = std::fs::remove_file(&out);
    // A bad file: one line naming the file, line and attribute, and a non-zero status.
    let bad = "tests/scenes/bad/out-of-range.xml";
    let o = tmtechs(&[
        "render", "--scene", bad, "--size", "16x12", "--out", out_arg,
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(
        stderr.contains(&format!("{bad}:6:")) && stderr.contains("height_scale"),
        "{stderr}"
    );
    // --scene and --preset exclude each other.
    let o = tmtechs(&["render", "--scene", good, "--preset", "default"]);
    assert!(!o.status.success());
}
