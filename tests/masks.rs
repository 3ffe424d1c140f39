//! Masked and double-sided materials: the alpha test discards what the mask says, for every
//! technique that has it, and a double-sided material shows its back face where a one-sided one is
//! culled.

use crate::common;

use common::{render, Gpu};
use tmtechs::formats::presets;
use tmtechs::model::material::{TextureFiles, TextureSource};
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;

/// The default plane, seen from straight above, with a colour map whose left half is transparent.
fn masked_plane(dir: &std::path::Path) -> Scene {
    let colour = dir.join("half.png");
    image::RgbaImage::from_fn(8, 8, |x, _| {
        let alpha = if x < 4 { 0 } else { 255 };
        image::Rgba([200, 180, 160, alpha])
    })
    .save(&colour)
    .unwrap();
    let mut scene = presets::by_name("default").unwrap();
    scene.camera.eye = glam::Vec3::new(0.0, 2.0, 0.001);
    scene.camera.target = glam::Vec3::ZERO;
    scene.models[0].shape_mut().unwrap().tiling = 1.0;
    scene.materials[0].textures = TextureSource::Files(TextureFiles {
        colour: Some(colour),
        ..TextureFiles::default()
    });
    scene
}

#[test]
fn the_alpha_test_discards_the_masked_half() {
    let dir = std::env::temp_dir().join(format!("tmtechs-masks-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let gpu = Gpu::open();
    let base = masked_plane(&dir);
    let background = base.settings.background;
    for technique in [Technique::Texture, Technique::Normal, Technique::Pom] {
        let mut scene = base.clone();
        scene.set_technique(technique);
        let opaque = render(&gpu, &scene, 64, 48);
        scene.materials[0].params.alpha_test = true;
        let masked = render(&gpu, &scene, 64, 48);
        masked.save(&format!("alpha-test-{}", technique.name()));
        let (opaque, masked) = (opaque.coverage(background), masked.coverage(background));
        // Image x grows with world x here, so the mask's left half is the picture's left half.
        let at = |cover: &[bool], x: u32| cover[(24 * 64 + x) as usize];
        let name = technique.name();
        assert!(
            at(&opaque, 24) && at(&opaque, 40),
            "{name}: the plane is there"
        );
        assert!(
            !at(&masked, 24),
            "{name}: the transparent half is discarded"
        );
        assert!(at(&masked, 40), "{name}: the opaque half stays");
    }
    gpu.finish();
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_double_sided_material_shows_its_back() {
    let gpu = Gpu::open();
    let mut scene = presets::by_name("default").unwrap();
    // From below the plane: its back face.
    scene.camera.eye = glam::Vec3::new(0.0, -1.5, 0.5);
    scene.camera.target = glam::Vec3::ZERO;
    let background = scene.settings.background;
    let covered = |scene: &Scene| {
        let frame = render(&gpu, scene, 48, 36);
        assert!(frame.all_finite());
        frame.coverage(background).iter().filter(|c| **c).count()
    };
    assert_eq!(covered(&scene), 0, "one-sided: the back face is culled");
    for technique in [Technique::Normal, Technique::Pom] {
        scene.set_technique(technique);
        scene.materials[0].params.double_sided = true;
        assert!(covered(&scene) > 48 * 36 / 4, "{}", technique.name());
    }
    gpu.finish();
}
