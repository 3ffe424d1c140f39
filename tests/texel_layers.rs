//! Layer counts sized in texels (`layer_texels`): one layer per `layer_texels` texels
//! the ray crosses inside the height range, clamped by min_layers/max_layers. On a field at the
//! bottom everywhere a steep search walks every layer, so its reads per pixel (the cost counters)
//! are the layer count plus its first read, and the count must follow the map's size. Validation
//! on.

use crate::common;

use common::Gpu;
use glam::DVec3;
use tmtechs::formats::presets;
use tmtechs::model::material::{HeightKind, TextureFiles, TextureSource};
use tmtechs::model::shape::plane_tangent_space;
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

const W: u32 = 64;
const H: u32 = 48;
const HEIGHT_SCALE: f64 = 0.02;

/// An all-black (deepest) `size` x `size` height map.
fn bottom_field(size: u32) -> std::path::PathBuf {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("texel-layers");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("bottom-{size}.png"));
    image::GrayImage::new(size, size).save(&path).unwrap();
    path
}

fn scene(size: u32, texels_per_layer: f32) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(Technique::SteepParallax);
    scene.camera = tmtechs::bench::run::view_camera(&scene.camera, 80.0);
    let m = &mut scene.materials[0];
    m.textures = TextureSource::Files(TextureFiles {
        height: Some(bottom_field(size)),
        height_kind: HeightKind::Height,
        ..TextureFiles::default()
    });
    m.params.height_scale = HEIGHT_SCALE as f32;
    m.params.layer_texels = texels_per_layer;
    m.params.min_layers = 1.0;
    m.params.max_layers = 1024.0;
    scene
}

/// The texel rule's count for the ray of pixel (x, y), computed here in f64 from the camera: the
/// tangent frame of the plane is T = +X, B = +Z, N = +Y (docs/architecture.md, section 5).
fn expected_layers(scene: &Scene, x: u32, y: u32, size: u32, texels_per_layer: f64) -> f64 {
    let eye = scene.camera.eye.as_dvec3();
    let ray = scene.camera.pixel_ray(x, y, W, H);
    let hit = eye + ray * (-eye.y / ray.y);
    let v = (eye - hit).normalize();
    let v_ts = DVec3::from(plane_tangent_space(v.to_array()));
    let travel = (v_ts.x.abs() + v_ts.y.abs()) / v_ts.z * HEIGHT_SCALE * size as f64;
    (travel / texels_per_layer).ceil().clamp(1.0, 1024.0)
}

#[test]
fn layer_count_follows_the_texels_crossed() {
    let gpu = Gpu::open();
    let mut means = Vec::new();
    for size in [32, 64, 128] {
        for texels_per_layer in [1.0, 0.5] {
            let scene = scene(size, texels_per_layer as f32);
            let mut headless = Headless::new(&gpu.device, &scene, W, H, true).unwrap();
            headless.render(&scene).unwrap();
            let measured = headless.read_measure().unwrap().unwrap();
            let (mut sum, mut n, mut worst) = (0.0, 0, 0.0f64);
            for y in 0..H {
                for x in 0..W {
                    let m = measured[(y * W + x) as usize];
                    if m.uv[0].is_nan() {
                        continue;
                    }
                    // The first read, then one per layer; a layer more where the float walk
                    // ends a rounding short of the bottom, and the count's ceil may round the
                    // other way than f64 does.
                    let layers = m.samples as f64 - 1.0;
                    let expected = expected_layers(&scene, x, y, size, texels_per_layer);
                    worst = worst.max((layers - expected).abs() - 1.0);
                    sum += layers;
                    n += 1;
                }
            }
            assert!(
                n > (W * H / 10) as usize,
                "the plane covers the view ({n} pixels)"
            );
            assert!(
                worst <= 0.0,
                "{size}x{size} at {texels_per_layer} texels per layer: a pixel {} layers off",
                worst + 1.0
            );
            means.push(((size, texels_per_layer), sum / n as f64));
        }
    }
    println!("{means:?}");
    // Twice the texels, twice the layers (within the ceil's one layer).
    for &((size, texels), mean) in &means {
        if let Some(&(_, larger)) = means.iter().find(|m| m.0 == (2 * size, texels)) {
            let ratio = larger / mean;
            assert!(
                (1.8..2.2).contains(&ratio),
                "{size} to {}: {ratio}",
                2 * size
            );
        }
    }
    gpu.finish();
}
