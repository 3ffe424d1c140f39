//! `auto` draws, per band of view angle, exactly what the configuration chosen there draws alone:
//! the same texture coordinate at every pixel, for each kind its pipeline holds, and the band
//! switch follows each pixel's own view angle. Validation on.

use crate::common;

use common::Gpu;
use glam::DVec3;
use tmtechs::formats::presets;
use tmtechs::model::tuning::{AutoBands, Config};
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

const W: u32 = 96;
const H: u32 = 72;

fn scene(config: Config, view_deg: f64) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(config.technique);
    scene.camera = tmtechs::bench::run::view_camera(&scene.camera, view_deg);
    let m = &mut scene.materials[0];
    m.params.height_scale = 0.08;
    for (key, value) in config.settings() {
        match key {
            "min_layers" => m.params.min_layers = value as f32,
            "max_layers" => m.params.max_layers = value as f32,
            "binary_steps" => m.params.binary_steps = value,
            "secant_steps" => m.params.secant_steps = value,
            _ => unreachable!("{key}"),
        }
    }
    scene
}

fn auto_scene(bands: AutoBands, view_deg: f64) -> Scene {
    let mut scene = scene(Config::of(Technique::Auto), view_deg);
    scene.materials[0].auto = Some(bands);
    scene
}

fn uv(gpu: &Gpu, scene: &Scene) -> Vec<[f32; 2]> {
    let mut headless = Headless::new(&gpu.device, scene, W, H, true).unwrap();
    headless.render(scene).unwrap();
    let measured = headless.read_measure().unwrap().unwrap();
    measured.iter().map(|m| m.uv).collect()
}

/// The view angle (degrees from the plane's normal) of pixel (x, y)'s ray where it meets the
/// plane; `None` off the plane.
fn pixel_angle(scene: &Scene, x: u32, y: u32) -> Option<f64> {
    let eye = scene.camera.eye.as_dvec3();
    let ray = scene.camera.pixel_ray(x, y, W, H);
    if ray.y >= 0.0 {
        return None;
    }
    let hit = eye + ray * (-eye.y / ray.y);
    let v: DVec3 = (eye - hit).normalize();
    Some(v.y.clamp(-1.0, 1.0).acos().to_degrees())
}

fn same(a: [f32; 2], b: [f32; 2]) -> bool {
    (a[0].is_nan() && b[0].is_nan()) || a == b
}

fn configs() -> [Config; 6] {
    [
        Config::of(Technique::Normal),
        Config::of(Technique::Parallax),
        Config::layered(Technique::SteepParallax, 8, 32, 0),
        Config::layered(Technique::Relief, 4, 16, 5),
        Config::layered(Technique::Pom, 8, 32, 2),
        Config::of(Technique::MaxMip),
    ]
}

#[test]
fn one_band_draws_what_its_configuration_draws_alone() {
    let gpu = Gpu::open();
    for config in configs() {
        let alone = uv(&gpu, &scene(config, 70.0));
        let auto = uv(&gpu, &auto_scene(AutoBands::fixed(config), 70.0));
        let differing = alone
            .iter()
            .zip(&auto)
            .filter(|(a, b)| !same(**a, **b))
            .count();
        assert_eq!(
            differing,
            0,
            "{}: {differing} pixels differ",
            config.label()
        );
        assert!(alone.iter().any(|u| u[0].is_finite()));
    }
    gpu.finish();
}

#[test]
fn each_pixel_takes_the_band_of_its_own_view_angle() {
    let gpu = Gpu::open();
    let (near, far) = (configs()[1], configs()[4]);
    let view = 60.0;
    let split = 60.0;
    let bands = AutoBands {
        band_deg: split as f32,
        bands: vec![near, far],
        tuning: None,
    };
    let auto_scene = auto_scene(bands, view);
    let auto = uv(&gpu, &auto_scene);
    let near_uv = uv(&gpu, &scene(near, view));
    let far_uv = uv(&gpu, &scene(far, view));
    let (mut below, mut above) = (0, 0);
    for y in 0..H {
        for x in 0..W {
            let i = (y * W + x) as usize;
            let Some(angle) = pixel_angle(&auto_scene, x, y) else {
                continue;
            };
            // The shader's angle comes from an interpolated view vector: a margin at the split.
            if (angle - split).abs() < 0.5 || auto[i][0].is_nan() {
                continue;
            }
            let expected = if angle < split { near_uv[i] } else { far_uv[i] };
            assert!(
                same(auto[i], expected),
                "pixel {x},{y} at {angle:.2} degrees"
            );
            if angle < split {
                below += 1;
            } else {
                above += 1;
            }
        }
    }
    assert!(
        below > 500 && above > 500,
        "{below} below, {above} above the split"
    );
    gpu.finish();
}
