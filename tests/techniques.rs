//! Known answers for the techniques (docs/architecture.md, section 10): what must be equal is
//! equal, what must not brighten does not, what must move the silhouette does, and no input reaches
//! a NaN.

use crate::common;

use common::{render, Frame, Gpu};
use glam::Vec3;
use tmtechs::formats::presets;
use tmtechs::model::light::Light;
use tmtechs::model::material::TextureSource;
use tmtechs::model::shape::Shape;
use tmtechs::model::tuning::{AutoBands, Config};
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;

const PARALLAX_FAMILY: [Technique; 4] = [
    Technique::Parallax,
    Technique::SteepParallax,
    Technique::Relief,
    Technique::Pom,
];

fn scene_with(technique: Technique, set: &str) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(technique);
    for m in &mut scene.materials {
        m.textures = TextureSource::Generated {
            name: set.into(),
            size: 64,
        };
    }
    // A point light near the surface and an oblique view, so every term and the view vector vary.
    scene.lights = vec![
        Light::point(Vec3::new(0.3, 0.5, 0.4)),
        Light::directional(Vec3::new(0.5, -1.0, -0.2)),
    ];
    scene
}

fn draw(gpu: &Gpu, scene: &Scene, name: &str) -> Frame {
    let frame = render(gpu, scene, 96, 72);
    frame.save(name);
    assert!(frame.all_finite(), "{name}: NaN or Inf in the HDR target");
    frame
}

/// Every parallax technique draws `reference` (a normal-mapped scene) exactly as normal mapping.
fn assert_family_equals_normal_mapping(gpu: &Gpu, reference: &Scene, name: &str) {
    let normal = draw(gpu, reference, &format!("{name}-normal"));
    for t in PARALLAX_FAMILY {
        let mut scene = reference.clone();
        scene.set_technique(t);
        let frame = draw(gpu, &scene, &format!("{name}-{}", t.name()));
        let d = frame.max_diff(&normal);
        assert!(
            d < 1e-3,
            "{}: max difference {d} from normal mapping",
            t.name()
        );
    }
}

#[test]
fn zero_height_scale_makes_the_parallax_family_normal_mapping() {
    let gpu = Gpu::open();
    let mut reference = scene_with(Technique::Normal, "bricks");
    reference.materials[0].params.height_scale = 0.0;
    assert_family_equals_normal_mapping(&gpu, &reference, "zero-scale");
    gpu.finish();
}

#[test]
fn constant_height_makes_the_parallax_family_normal_mapping() {
    let gpu = Gpu::open();
    // The flat set's height is 1 everywhere: the true surface is the polygon itself.
    let mut reference = scene_with(Technique::Normal, "flat");
    reference.materials[0].params.height_scale = 0.1;
    assert_family_equals_normal_mapping(&gpu, &reference, "flat-height");
    gpu.finish();
}

#[test]
fn flat_normal_map_makes_normal_mapping_texture_mapping() {
    let gpu = Gpu::open();
    let texture = draw(
        &gpu,
        &scene_with(Technique::Texture, "flat"),
        "flat-normal-texture",
    );
    let normal = draw(
        &gpu,
        &scene_with(Technique::Normal, "flat"),
        "flat-normal-normal",
    );
    // The 8-bit flat normal (128, 128, 255) decodes to a 0.3 degree tilt: allow for it.
    let d = normal.max_diff(&texture);
    assert!(d < 0.02, "max difference {d}");
    assert!(normal.rmse(&texture) < 0.005);
    // And the check can fail: the bricks' normal map does change the picture.
    let bricks = draw(
        &gpu,
        &scene_with(Technique::Normal, "bricks"),
        "bricks-normal",
    );
    let bricks_texture = draw(
        &gpu,
        &scene_with(Technique::Texture, "bricks"),
        "bricks-texture",
    );
    assert!(bricks.max_diff(&bricks_texture) > 0.05);
    gpu.finish();
}

#[test]
fn self_shadowing_never_brightens() {
    let gpu = Gpu::open();
    // The layered searches, maxmip and auto: the techniques that march toward a light too.
    for t in Technique::COMPILED
        .into_iter()
        .filter(|t| t.supports_self_shadow())
    {
        let mut lit = scene_with(t, "bricks");
        // auto, as a tuning that chose POM at every angle would draw it.
        lit.materials[0].auto = (t == Technique::Auto)
            .then(|| AutoBands::fixed(Config::layered(Technique::Pom, 8, 32, 0)));
        // A low light makes long shadows.
        lit.lights = vec![Light::directional(Vec3::new(1.0, -0.35, 0.2))];
        lit.materials[0].params.height_scale = 0.08;
        let without = draw(&gpu, &lit, &format!("shadow-off-{}", t.name()));
        let mut shadowed = lit.clone();
        shadowed.materials[0].params.self_shadow = true;
        let with = draw(&gpu, &shadowed, &format!("shadow-on-{}", t.name()));
        for (a, b) in with.hdr.iter().zip(&without.hdr) {
            assert!(
                *a <= *b + 1e-3,
                "{}: shadowed {a} > unshadowed {b}",
                t.name()
            );
        }
        assert!(
            with.rmse(&without) > 1e-3,
            "{}: self-shadowing changed nothing",
            t.name()
        );
    }
    gpu.finish();
}

#[test]
fn only_geometry_techniques_move_the_silhouette() {
    let gpu = Gpu::open();
    for t in Technique::ALL.into_iter().chain(Technique::NEW) {
        let mut low = scene_with(t, "bricks");
        // A grazing view of the near edge, where displacement lowers the surface.
        low.camera.eye = Vec3::new(0.0, 0.35, 1.9);
        low.camera.target = Vec3::new(0.0, 0.0, 0.6);
        low.materials[0].params.height_scale = 0.0;
        let mut high = low.clone();
        high.materials[0].params.height_scale = 0.1;
        let bg = low.settings.background;
        let a = draw(&gpu, &low, &format!("silhouette-flat-{}", t.name())).coverage(bg);
        let b = draw(&gpu, &high, &format!("silhouette-deep-{}", t.name())).coverage(bg);
        let changed = a.iter().zip(&b).filter(|(x, y)| x != y).count();
        let moves = matches!(t, Technique::Displacement | Technique::Tessellation);
        if moves {
            assert!(
                changed > 20,
                "{}: silhouette did not move ({changed} px)",
                t.name()
            );
        } else {
            assert_eq!(changed, 0, "{}: silhouette moved by {changed} px", t.name());
        }
    }
    gpu.finish();
}

#[test]
fn degenerate_inputs_stay_finite() {
    let gpu = Gpu::open();
    for t in Technique::ALL.into_iter().chain(Technique::NEW) {
        let mut scene = scene_with(t, "bricks");
        let p = &mut scene.materials[0].params;
        p.shininess = 0.0;
        if t.supports_self_shadow() {
            p.self_shadow = true;
        }
        let mut point = Light::point(Vec3::new(0.0, 0.3, 0.0));
        (point.constant, point.linear, point.quadratic) = (0.0, 0.0, 0.0);
        let mut spot = Light::spot(Vec3::new(0.0, 1.0, 0.0), Vec3::NEG_Y);
        (spot.inner_deg, spot.outer_deg) = (20.0, 20.0);
        scene.lights = vec![point, spot];
        // Grazing: the eye a hair above the plane's level, and exactly level with it.
        for (i, eye_y) in [1e-4f32, 0.0, 0.5].into_iter().enumerate() {
            scene.camera.eye = Vec3::new(0.0, eye_y, 2.5);
            scene.camera.target = Vec3::new(0.0, 0.0, 0.0);
            draw(&gpu, &scene, &format!("guards-{}-{i}", t.name()));
        }
        // A sphere: interpolated normals give V.z <= 0 along its silhouette.
        scene.models[0].shape_mut().unwrap().shape = Shape::Sphere;
        scene.camera.eye = Vec3::new(0.0, 0.5, 2.5);
        draw(&gpu, &scene, &format!("guards-{}-sphere", t.name()));
    }
    gpu.finish();
}

#[test]
fn every_technique_on_every_shape() {
    let gpu = Gpu::open();
    for shape in Shape::ALL {
        for t in Technique::ALL.into_iter().chain(Technique::NEW) {
            let mut scene = scene_with(t, "bricks");
            let desc = scene.models[0].shape_mut().unwrap();
            desc.shape = shape;
            desc.tiling = 1.0;
            scene.camera.eye = Vec3::new(1.5, 1.8, 2.2);
            let frame = render(&gpu, &scene, 48, 36);
            assert!(
                frame.all_finite(),
                "{} on {}: NaN/Inf",
                t.name(),
                shape.name()
            );
            let covered = frame
                .coverage(scene.settings.background)
                .iter()
                .filter(|c| **c)
                .count();
            assert!(
                covered > 50,
                "{} on {}: {covered} pixels drawn",
                t.name(),
                shape.name()
            );
        }
    }
    gpu.finish();
}
