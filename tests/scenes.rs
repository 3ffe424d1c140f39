//! Scene files end to end: every preset and the file-map scenes render headless with the validation
//! layer on, and the layer says nothing (errors and warnings, leak reports at teardown included).
//! Small images keep it to seconds on lavapipe.

use tmtechs::render::headless::Headless;
use tmtechs::scene::{presets, texture_set, xml, Scene};

/// Renders each scene once on one validated device, then tears everything down and asserts the
/// validation layer reported nothing. Returns each frame's output pixels.
fn render_validated(scenes: &[Scene]) -> Vec<Vec<u8>> {
    let device =
        tmtechs::gpu::open(true, None).expect("a Vulkan device (lavapipe) with validation");
    let counts = device
        .instance
        .validation_counts()
        .expect("validation is on");
    let mut frames = Vec::new();
    for scene in scenes {
        let mut headless = Headless::new(&device, scene, 96, 72, false)
            .unwrap_or_else(|e| panic!("{}: {e}", scene.source));
        headless
            .render(scene)
            .unwrap_or_else(|e| panic!("{}: {e}", scene.source));
        frames.push(headless.read_output().expect("output readback"));
    }
    drop(device);
    assert_eq!(
        (counts.errors(), counts.warnings()),
        (0, 0),
        "validation errors/warnings (see stderr)"
    );
    frames
}

/// Whether the picture shows more than the background: some pixel differs from the corner.
fn shows_something(pixels: &[u8]) -> bool {
    let corner = &pixels[..4];
    pixels.chunks_exact(4).any(|p| p != corner)
}

#[test]
fn every_preset_renders_validation_clean() {
    let list = presets::list();
    let scenes: Vec<Scene> = list
        .iter()
        .map(|p| presets::by_name(p.name).unwrap())
        .collect();
    for (p, frame) in list.iter().zip(render_validated(&scenes)) {
        assert!(shows_something(&frame), "preset {} is blank", p.name);
    }
}

#[test]
fn file_map_scenes_render_validation_clean() {
    let local = xml::load_scene(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes/good/files.xml"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    // A real set with a packed normal+height map under a colour map of another size.
    let shared = texture_set::shared_textures_dir().unwrap_or_else(|e| panic!("{e}"));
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
        &shared.join("ogre-rockwall"),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    for frame in render_validated(&[local, rockwall]) {
        assert!(shows_something(&frame));
    }
}
