//! Pixel depth offset (`depth_offset`): the parallax family, maxmip and cone write the depth of the
//! hit they found, so the depth buffer holds the relief surface; off, it holds the polygon's.
//! Checked on the plane against the depth computed from each pixel's ray and its final uv, and in
//! `scenes/depth-offset.xml` against the same floor drawn as geometry by tessellation. Validation
//! on.

use crate::common;

use common::Gpu;
use glam::{DVec3, DVec4};
use tmtechs::formats::{overrides, presets, xml};
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

const W: u32 = 96;
const H: u32 = 72;

/// The plane of the default preset (2 x 2, tiling 2, at the origin) under `technique`, seen 55
/// degrees from the normal, deep enough for the offset to matter.
fn plane_scene(technique: Technique, depth_offset: bool) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(technique);
    scene.camera = tmtechs::bench::run::view_camera(&scene.camera, 55.0);
    let m = &mut scene.materials[0];
    m.params.height_scale = 0.1;
    m.params.depth_offset = depth_offset;
    scene
}

/// The window depth of world point `p` as the renderer projects it.
fn window_depth(scene: &Scene, p: DVec3) -> f64 {
    let camera = &scene.camera;
    let m = (camera.projection(W as f32 / H as f32) * camera.view()).as_dmat4();
    let clip = m * DVec4::new(p.x, p.y, p.z, 1.0);
    clip.z / clip.w
}

/// Per pixel, the depth buffer after one frame (`measure` false) or the final uv (`measure` true).
fn depth_and_uv(gpu: &Gpu, scene: &Scene) -> (Vec<f32>, Vec<[f32; 2]>) {
    let mut plain = Headless::new(&gpu.device, scene, W, H, false).unwrap();
    plain.render(scene).unwrap();
    let depth = plain.read_depth().unwrap();
    let mut measuring = Headless::new(&gpu.device, scene, W, H, true).unwrap();
    measuring.render(scene).unwrap();
    (depth, measuring.read_uv().unwrap().unwrap())
}

/// Per covered pixel: the depth written, the depth of the point of the pixel's ray whose plane
/// position is the final uv's (the hit, below the polygon), and the polygon's depth there.
fn depths(gpu: &Gpu, scene: &Scene) -> Vec<(f64, f64, f64)> {
    let (depth, uv) = depth_and_uv(gpu, scene);
    let k = scene.models[0].shape().unwrap().tiling as f64;
    let eye = scene.camera.eye.as_dvec3();
    let mut out = Vec::new();
    for y in 0..H {
        for x in 0..W {
            let i = (y * W + x) as usize;
            let [u, v] = uv[i];
            if u.is_nan() {
                continue;
            }
            let ray = scene.camera.pixel_ray(x, y, W, H);
            // The plane's position of the uv (docs/architecture.md, section 5), then the ray's
            // point above or below it: least squares over x and z (the ray is far from vertical at
            // 55 degrees).
            let (px, pz) = (2.0 * u as f64 / k - 1.0, 2.0 * v as f64 / k - 1.0);
            let t = ((px - eye.x) * ray.x + (pz - eye.z) * ray.z) / (ray.x * ray.x + ray.z * ray.z);
            let polygon_t = -eye.y / ray.y;
            out.push((
                depth[i] as f64,
                window_depth(scene, eye + ray * t),
                window_depth(scene, eye + ray * polygon_t),
            ));
        }
    }
    assert!(
        out.len() > (W * H / 4) as usize,
        "the plane covers the view ({})",
        out.len()
    );
    out
}

#[test]
fn the_depth_written_is_the_hits() {
    let gpu = Gpu::open();
    for technique in [
        Technique::Parallax,
        Technique::SteepParallax,
        Technique::Relief,
        Technique::Pom,
        Technique::MaxMip,
        Technique::Cone,
    ] {
        let on = depths(&gpu, &plane_scene(technique, true));
        // How far below the polygon the hits are, in window depth: the offset must be most of it.
        let offset = on
            .iter()
            .map(|&(_, hit, poly)| hit - poly)
            .fold(0.0, f64::max);
        let worst = on
            .iter()
            .map(|&(written, hit, _)| (written - hit).abs())
            .fold(0.0, f64::max);
        println!(
            "{}: largest offset {offset:.3e}, largest |written - hit| {worst:.3e}",
            technique.name()
        );
        assert!(
            offset > 1e-4,
            "{}: the relief is deep enough to see",
            technique.name()
        );
        // D32 keeps 2^-24 (6e-8) near 1; the shader's hit point is f32 arithmetic on world
        // positions, the test's f64 from the f32 uv: a few units of 1e-7 apart.
        assert!(
            worst < 1e-6,
            "{}: depth written {worst:.3e} off the hit's (offsets up to {offset:.3e})",
            technique.name()
        );
    }
    gpu.finish();
}

#[test]
fn without_depth_offset_the_depth_is_the_polygons() {
    let gpu = Gpu::open();
    let off = depths(&gpu, &plane_scene(Technique::Pom, false));
    let worst = off
        .iter()
        .map(|&(written, _, poly)| (written - poly).abs())
        .fold(0.0, f64::max);
    assert!(worst < 2e-6, "depth written {worst:.3e} off the polygon's");
    gpu.finish();
}

/// The pixels that show the sphere (green) or the cube (blue) rather than the red-and-grey floor
/// or the dark background.
fn object_pixels(gpu: &Gpu, scene: &Scene) -> Vec<bool> {
    common::render(gpu, scene, 160, 120)
        .hdr
        .chunks_exact(4)
        .map(|p| {
            let other = p[1].max(p[2]);
            other > 1.3 * p[0] && other > 0.1
        })
        .collect()
}

#[test]
fn a_sunk_in_sphere_is_hidden_where_the_relief_is_higher() {
    let gpu = Gpu::open();
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/depth-offset.xml");
    let scene = xml::load_scene(&path).unwrap();
    let with_sets = |sets: &[&str]| {
        let mut s = scene.clone();
        for set in sets {
            overrides::apply(&mut s, set).unwrap();
        }
        s
    };
    // The reference: the same floor as geometry (docs/techniques.md, scenes/depth-offset.xml).
    let reference = object_pixels(
        &gpu,
        &with_sets(&[
            "material0.technique=tessellation",
            "model0.shape=grid",
            "material0.tess_edge_px=1",
            "material0.tess_factor=64",
            "settings.triangle_budget=400000",
        ]),
    );
    let on = object_pixels(&gpu, &scene);
    let off = object_pixels(&gpu, &with_sets(&["material0.depth_offset=false"]));
    let mismatch = |a: &[bool]| a.iter().zip(&reference).filter(|(a, b)| a != b).count();
    let objects = reference.iter().filter(|&&r| r).count();
    let (on_miss, off_miss) = (mismatch(&on), mismatch(&off));
    println!("object pixels {objects}; mismatch with depth offset {on_miss}, without {off_miss}");
    // Without the offset everything below the polygon is hidden: the sunk parts the grooves show.
    assert!(off_miss >= 30, "the scene sinks enough to see ({off_miss})");
    assert!(
        on_miss * 4 <= off_miss,
        "with depth offset {on_miss} pixels differ from the tessellated reference, without {off_miss}"
    );
    gpu.finish();
}

#[test]
fn scene_info_says_early_depth_testing_is_lost() {
    let out = common::tmtechs(&["scene-info", "scenes/depth-offset.xml"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text
        .lines()
        .find(|l| l.trim_start().starts_with("pom+") && l.contains("+depth"))
        .unwrap_or_else(|| panic!("a pom+depth pipeline in:\n{text}"));
    assert!(line.contains("no early depth test"), "{line}");
    // The other pipelines keep it.
    assert_eq!(text.matches("no early depth test").count(), 1, "{text}");
}
