//! The exact traversals, `maxmip` and `packed-maxmip`, against the exact oracle on fields whose
//! surface is known in closed form (constant, tilted plane, a single one-texel spike, a step): they
//! must find the same first hit as the oracle on every pixel, at views from the normal to nearly
//! edge-on. Validation on.

use crate::common;

use common::Gpu;
use tmtechs::bench::run::view_camera;
use tmtechs::bench::truth::ground_truth::MeasuredPlane;
use tmtechs::formats::{overrides, presets};
use tmtechs::model::material::{HeightKind, TextureFiles, TextureSource, MAX_MAXMIP_LEVELS};
use tmtechs::model::shape::plane_tangent_space;
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

const VIEWS_DEG: [f64; 4] = [0.0, 60.0, 85.0, 89.0];
const N: u32 = 16;
const TOLERANCE_TEXELS: f64 = 0.01;

/// Writes a 16-bit grey N x N height map `name.png` from `h(i, j)` in [0, 1].
fn height_file(name: &str, h: impl Fn(u32, u32) -> f64) -> std::path::PathBuf {
    sized_height_file(name, N, N, h)
}

fn sized_height_file(
    name: &str,
    w: u32,
    h: u32,
    f: impl Fn(u32, u32) -> f64,
) -> std::path::PathBuf {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("maxmip-fields");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.png"));
    let data: Vec<u16> = (0..w * h)
        .map(|k| (f(k % w, k / w).clamp(0.0, 1.0) * 65535.0).round() as u16)
        .collect();
    image::ImageBuffer::<image::Luma<u16>, _>::from_raw(w, h, data)
        .unwrap()
        .save(&path)
        .unwrap();
    path
}

fn scene_on(technique: Technique, height: std::path::PathBuf) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(technique);
    let m = &mut scene.materials[0];
    m.textures = TextureSource::Files(TextureFiles {
        height: Some(height),
        height_kind: HeightKind::Height,
        ..TextureFiles::default()
    });
    m.params.height_scale = 0.1;
    scene
}

/// Per view: the largest texel error over the pixels both cover, and how many pixels only one covers.
/// Asserts that enough pixels are compared for the answer to mean something.
fn compare_with_oracle(gpu: &Gpu, scene: &Scene, name: &str) -> Vec<(f64, f64, usize)> {
    let (w, h) = (80, 60);
    let max_size = gpu.device.physical.limits.max_image_dimension2_d;
    let plane = MeasuredPlane::of_scene(scene, max_size).unwrap();
    let mut headless = Headless::new(&gpu.device, scene, w, h, true).unwrap();
    let mut out = Vec::new();
    for view in VIEWS_DEG {
        let mut scene = scene.clone();
        scene.camera = view_camera(&scene.camera, view);
        let exact = plane.exact(&scene.camera, w, h);
        headless.render(&scene).unwrap();
        let uv = headless.read_uv().unwrap().unwrap();
        let (mut worst, mut mismatched, mut compared) = (0.0f64, 0usize, 0usize);
        for (got, want) in uv.iter().zip(&exact) {
            assert!(
                got[0].is_nan() || (got[0].is_finite() && got[1].is_finite()),
                "{name} at {view}: uv {got:?}"
            );
            match (got[0].is_finite(), want) {
                (true, Some(want)) => {
                    let du = (f64::from(got[0]) - want[0]) * f64::from(plane.texture_size[0]);
                    let dv = (f64::from(got[1]) - want[1]) * f64::from(plane.texture_size[1]);
                    worst = worst.max(du.hypot(dv));
                    compared += 1;
                }
                (false, None) => {}
                _ => mismatched += 1,
            }
        }
        eprintln!(
            "{name} at {view}: {compared} pixels, worst {worst} texels, {mismatched} mismatched"
        );
        // At 89 degrees the plane is a strip one row high.
        assert!(
            compared >= 40,
            "{name} at {view}: {compared} pixels compared"
        );
        out.push((view, worst, mismatched));
    }
    out
}

fn assert_agrees(name: &str, h: impl Fn(u32, u32) -> f64) {
    assert_agrees_on(name, height_file(name, h));
}

/// Every walk agrees: the whole hierarchy (the default), the hierarchy's lowest two levels, the
/// cell walk (`maxmip_levels` = 1, its own loop), and packed-maxmip's walk over packed bounds.
fn assert_agrees_on(name: &str, path: std::path::PathBuf) {
    let gpu = Gpu::open();
    let walks = [
        (Technique::MaxMip, MAX_MAXMIP_LEVELS),
        (Technique::MaxMip, 2),
        (Technique::MaxMip, 1),
        (Technique::PackedMaxMip, MAX_MAXMIP_LEVELS),
    ];
    for (technique, levels) in walks {
        let mut scene = scene_on(technique, path.clone());
        scene.materials[0].params.maxmip_levels = levels;
        let name = format!("{name}, {} with {levels} levels", technique.name());
        for (view, worst, mismatched) in compare_with_oracle(&gpu, &scene, &name) {
            assert!(
                worst <= TOLERANCE_TEXELS,
                "{name} at {view} degrees: {worst} texels from the oracle"
            );
            // Only the polygon's outline may differ (rasteriser coverage against the exact edge).
            assert!(
                mismatched <= 2 * 80,
                "{name} at {view}: {mismatched} pixels"
            );
        }
    }
    gpu.finish();
}

#[test]
fn the_exact_walks_match_the_oracle_on_a_constant_field() {
    assert_agrees("constant", |_, _| 0.4);
}

#[test]
fn the_exact_walks_match_the_oracle_on_a_tilted_plane() {
    // A ramp across u (it wraps back down in the last cell, as the repeat says).
    assert_agrees("tilted", |i, _| f64::from(i) / f64::from(N - 1));
}

#[test]
fn the_exact_walks_match_the_oracle_on_a_single_spike() {
    assert_agrees("spike", |i, j| if (i, j) == (5, 9) { 1.0 } else { 0.0 });
}

#[test]
fn the_exact_walks_match_the_oracle_on_a_step() {
    assert_agrees("step", |i, _| if i < N / 2 { 0.2 } else { 0.9 });
}

/// A small integer hash in [0, 1).
fn hash(i: u32, j: u32) -> f64 {
    let mut h = i.wrapping_mul(0x8da6_b343) ^ j.wrapping_mul(0xd816_3841);
    h ^= h >> 15;
    h = h.wrapping_mul(0x2c1b_3c6d);
    h ^= h >> 12;
    f64::from(h) / 4_294_967_296.0
}

#[test]
fn the_exact_walks_match_the_oracle_on_non_power_of_two_white_noise() {
    // 12 x 10 texels pad to 16 x 16; the rays cross the tile's edges (tiling 2) at every view.
    assert_agrees_on(
        "noise-12x10",
        sized_height_file("noise-12x10", 12, 10, hash),
    );
}

#[test]
fn the_check_can_fail_pom_misses_the_spike() {
    let gpu = Gpu::open();
    let path = height_file("spike-pom", |i, j| if (i, j) == (5, 9) { 1.0 } else { 0.0 });
    let scene = scene_on(Technique::Pom, path);
    let worst = compare_with_oracle(&gpu, &scene, "spike-pom")
        .into_iter()
        .map(|(_, w, _)| w)
        .fold(0.0, f64::max);
    assert!(worst > 0.1, "pom: {worst} texels");
    gpu.finish();
}

/// Hard self-shadows against the oracle: a hit is in shadow exactly when the ray from it toward the
/// light meets the surface, i.e. when the oracle's first hit of the reversed ray (cast down from
/// where the light ray leaves the field's top) is shallower than the hit.
/// maxmip with its self-shadow shown alone, on 64x64 bricks at 50 degrees, lit by one directional
/// light travelling along `travel`.
fn shadow_scene(travel: glam::Vec3) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(Technique::MaxMip);
    let m = &mut scene.materials[0];
    m.textures = TextureSource::Generated {
        name: "bricks".into(),
        size: 64,
    };
    m.params.height_scale = 0.08;
    m.params.self_shadow = true;
    m.params.show_shadow_only = true;
    scene.lights = vec![tmtechs::model::light::Light::directional(travel)];
    scene.camera = view_camera(&scene.camera, 50.0);
    scene
}

#[test]
fn maxmip_shadows_agree_with_the_oracle() {
    use tmtechs::bench::truth::oracle;
    let gpu = Gpu::open();
    let travel = glam::Vec3::new(-1.0, -0.45, 0.3).normalize();
    let scene = shadow_scene(travel);
    let (w, h) = (96, 72);
    let max_size = gpu.device.physical.limits.max_image_dimension2_d;
    let plane = MeasuredPlane::of_scene(&scene, max_size).unwrap();
    let exact = plane.exact(&scene.camera, w, h);
    let mut headless = Headless::new(&gpu.device, &scene, w, h, true).unwrap();
    headless.render(&scene).unwrap();
    let hdr = headless.read_hdr().unwrap();
    let measured = headless.read_measure().unwrap().unwrap();
    // l points to the light.
    let l = plane_tangent_space((-travel.as_dvec3()).to_array());
    let (du, dv) = (l[0] / l[2], l[1] / l[2]);
    let (mut compared, mut shadowed, mut disagree) = (0usize, 0usize, 0usize);
    for (i, (m, e)) in measured.iter().zip(&exact).enumerate() {
        let Some(hit) = e else { continue };
        if !m.uv[0].is_finite() {
            continue;
        }
        // The exact hit's depth, from its uv offset along the view ray (uv units).
        let d = plane.height_scale * (1.0 - plane.field.sample(hit[0], hit[1]));
        let top = [hit[0] + d * du, hit[1] + d * dv];
        let first = oracle::intersect(&plane.field, plane.height_scale, top, l, None)
            .map_or(f64::INFINITY, |o| o.depth);
        let gpu_shadowed = hdr[i * 4] < 0.5;
        // Lit: the reversed ray's first hit is the hit itself. Occluders within a thousandth of
        // the field's depth of it are grazing contacts that f32 may decide either way.
        let gap = d - first;
        let tolerance = 1e-3 * plane.height_scale;
        if gap > 0.1 * tolerance && gap < tolerance {
            continue;
        }
        compared += 1;
        let cpu_shadowed = gap >= tolerance;
        shadowed += usize::from(cpu_shadowed);
        disagree += usize::from(cpu_shadowed != gpu_shadowed);
    }
    eprintln!("{compared} pixels, {shadowed} in shadow, {disagree} disagree");
    assert!(
        compared > 3000 && shadowed > 200,
        "{compared} pixels, {shadowed} shadowed"
    );
    assert!(
        disagree * 1000 <= compared,
        "{disagree} of {compared} pixels disagree with the oracle"
    );
    gpu.finish();
}

/// Mean texel error and share of pixels over one texel between two per-pixel answers, over the
/// pixels both have.
fn compare_answers(a: &[Option<[f64; 2]>], b: &[Option<[f64; 2]>], size: [u32; 2]) -> (f64, f64) {
    let (mut sum, mut over, mut n) = (0.0, 0usize, 0usize);
    for (a, b) in a.iter().zip(b) {
        if let (Some(a), Some(b)) = (a, b) {
            let du = (a[0] - b[0]) * f64::from(size[0]);
            let dv = (a[1] - b[1]) * f64::from(size[1]);
            let e = du.hypot(dv);
            n += 1;
            sum += e;
            over += usize::from(e > 1.0);
        }
    }
    (sum / n.max(1) as f64, over as f64 / n.max(1) as f64)
}

/// The uv output of `technique` drawing `scene`.
fn draw_uv(gpu: &Gpu, technique: Technique, scene: &Scene, w: u32, h: u32) -> Vec<[f32; 2]> {
    let mut scene = scene.clone();
    scene.set_technique(technique);
    let mut headless = Headless::new(&gpu.device, &scene, w, h, true).unwrap();
    headless.render(&scene).unwrap();
    headless.read_uv().unwrap().unwrap()
}

fn widen(uv: &[[f32; 2]]) -> Vec<Option<[f64; 2]>> {
    uv.iter()
        .map(|p| p[0].is_finite().then(|| [f64::from(p[0]), f64::from(p[1])]))
        .collect()
}

// The accuracy target for maxmip, "mean <= 0.02 texel and at most 0.05% of pixels over one
// texel at every view on every set: as good as the exact oracle allows in f32", on the benchmark's
// scene (height scale 0.08) at its views, the four stiff sets and a real one. Against the exact hit
// of each pixel's ray, white noise at 85 degrees has 0.19% of its pixels over one texel. Those are
// the rasterizer's: the exact search from the renderer's own start (texture mapping's interpolated
// uv at height 0, a few float roundings off the exact start) lands on them too, and maxmip agrees
// with that search everywhere. Rounding the exact start to f32 once moves no pixel over one texel,
// so what is left is the interpolation, which no shader controls. This holds maxmip to the target
// against the exact search from its own start, and prints the split (docs/techniques.md, maxmip);
// its cell walk (maxmip_levels 1, with cells enough for any hit) and packed-maxmip are held to the
// same.
#[test]
fn maxmip_and_packed_maxmip_are_exact_from_the_rasterizers_start() {
    let gpu = Gpu::open();
    let (w, h) = (160, 120);
    let max_size = gpu.device.physical.limits.max_image_dimension2_d;
    let ground = tmtechs::formats::texture_set::real_sets_dir()
        .join("ambientcg-ground054/Ground054_1K-JPG_Displacement.jpg");
    let sets: [(&str, Option<std::path::PathBuf>); 5] = [
        ("bricks", None),
        ("spikes", None),
        ("terraces", None),
        ("noise", None),
        ("ground054", Some(ground)),
    ];
    eprintln!("| set | view | against the exact hit | against the exact search from its start | that search against the exact hit |");
    for (set, file) in sets {
        let mut base = tmtechs::bench::run::default_scene();
        match file {
            None => overrides::apply(&mut base, &format!("material.textures={set}")).unwrap(),
            Some(path) => {
                base.materials[0].textures = TextureSource::Files(TextureFiles {
                    height: Some(path),
                    height_kind: HeightKind::Height,
                    ..TextureFiles::default()
                })
            }
        }
        for view in [0.0, 45.0, 70.0, 80.0, 85.0] {
            let mut scene = base.clone();
            scene.camera = view_camera(&scene.camera, view);
            let plane = MeasuredPlane::of_scene(&scene, max_size).unwrap();
            let maxmip = widen(&draw_uv(&gpu, Technique::MaxMip, &scene, w, h));
            let mut flat = scene.clone();
            flat.materials[0].params.height_scale = 0.0;
            let starts = draw_uv(&gpu, Technique::Texture, &flat, w, h);
            let exact = plane.exact(&scene.camera, w, h);
            let from_start = plane.exact_from(&scene.camera, w, h, &starts);
            let size = plane.texture_size;
            let own = compare_answers(&maxmip, &from_start, size);
            // The cell walk, given cells enough to reach any hit, finds the same answers.
            let mut walk = scene.clone();
            walk.materials[0].params.maxmip_levels = 1;
            walk.materials[0].params.maxmip_iterations = 4096;
            let cells = widen(&draw_uv(&gpu, Technique::MaxMip, &walk, w, h));
            let walked = compare_answers(&cells, &from_start, size);
            assert!(
                walked.0 <= 0.02 && walked.1 <= 0.0005,
                "{set} at {view} deg: the cell walk {:.4} texels from the exact search from its \
                 start, {:.3}% of pixels over one texel",
                walked.0,
                100.0 * walked.1
            );
            let show = |(m, o): (f64, f64)| format!("{m:.4} / {:.3}%", 100.0 * o);
            eprintln!(
                "| {set} | {view} | {} | {} | {} |",
                show(compare_answers(&maxmip, &exact, size)),
                show(own),
                show(compare_answers(&from_start, &exact, size)),
            );
            assert!(
                own.0 <= 0.02 && own.1 <= 0.0005,
                "{set} at {view} deg: maxmip {:.4} texels from the exact search from its start, \
                 {:.3}% of pixels over one texel",
                own.0,
                100.0 * own.1
            );
            // packed-maxmip is held to the same.
            let packed = widen(&draw_uv(&gpu, Technique::PackedMaxMip, &scene, w, h));
            let packed = compare_answers(&packed, &from_start, size);
            assert!(
                packed.0 <= 0.02 && packed.1 <= 0.0005,
                "{set} at {view} deg: packed-maxmip {:.4} texels from the exact search from its \
                 start, {:.3}% of pixels over one texel",
                packed.0,
                100.0 * packed.1
            );
        }
    }
    gpu.finish();
}

/// The shadow factor per pixel of `scene` (shown alone, `show_shadow_only`), from the HDR target.
fn shadow_factors(gpu: &Gpu, scene: &Scene, w: u32, h: u32) -> Vec<f32> {
    let mut headless = Headless::new(&gpu.device, scene, w, h, true).unwrap();
    headless.render(scene).unwrap();
    let hdr = headless.read_hdr().unwrap();
    hdr.chunks_exact(4).map(|p| p[0]).collect()
}

// The soft variant of maxmip's self-shadow: never darker than the hard, exact
// test (a pixel the hard test lights is lit, a shadowed one gets between 0 and 1), and soft
// indeed: part of the hard shadow is a penumbra.
#[test]
fn maxmip_soft_shadows_lie_between_the_hard_shadow_and_light() {
    let gpu = Gpu::open();
    let mut scene = shadow_scene(glam::Vec3::new(-1.0, -0.45, 0.3).normalize());
    let (w, h) = (96, 72);
    let hard = shadow_factors(&gpu, &scene, w, h);
    scene.materials[0].params.soft_shadow = true;
    let soft = shadow_factors(&gpu, &scene, w, h);
    let (mut lit, mut shadowed, mut penumbra) = (0usize, 0usize, 0usize);
    for (i, (&h, &s)) in hard.iter().zip(&soft).enumerate() {
        assert!(
            s.is_finite() && (0.0..=1.0 + 1e-3).contains(&s),
            "pixel {i}: {s}"
        );
        assert!(s >= h - 1e-3, "pixel {i}: soft {s} darker than hard {h}");
        if h > 0.999 {
            lit += 1;
            assert!(s > 0.999, "pixel {i}: lit by the hard test, soft {s}");
        } else if h < 0.001 {
            shadowed += 1;
            penumbra += usize::from(s > 0.02 && s < 0.98);
        }
    }
    eprintln!("{lit} lit, {shadowed} shadowed, {penumbra} of them in between when soft");
    assert!(
        lit > 1000 && shadowed > 200,
        "{lit} lit, {shadowed} shadowed"
    );
    assert!(
        penumbra * 10 >= shadowed,
        "{penumbra} of {shadowed} shadowed pixels are soft"
    );
    gpu.finish();
}

// The cell walk is its own permutation (`+cells`), chosen by `maxmip_levels` 1: the viewer's
// slider crossing 1 rebuilds the pipeline (not in place) and the picture is the one a fresh build
// of the new value draws; a change between hierarchy levels stays in place.
#[test]
fn maxmip_levels_of_1_switch_to_the_cell_walk_permutation() {
    let gpu = Gpu::open();
    let hierarchy = presets::by_name("maxmip").unwrap();
    assert!(hierarchy.materials[0].params.maxmip_levels > 2);
    let mut cells = hierarchy.clone();
    cells.materials[0].params.maxmip_levels = 1;
    let mut two = hierarchy.clone();
    two.materials[0].params.maxmip_levels = 2;

    let mut headless = Headless::new(&gpu.device, &hierarchy, 64, 48, false).unwrap();
    headless.render(&hierarchy).unwrap();
    let labels =
        |h: &Headless| -> Vec<String> { h.renderer.pipeline_keys().map(|k| k.label()).collect() };
    assert!(labels(&headless).iter().all(|l| !l.contains("+cells")));
    assert!(
        headless.renderer.updates_in_place(&two),
        "2 levels: the same walk"
    );
    assert!(
        !headless.renderer.updates_in_place(&cells),
        "1 level: the cell walk's permutation"
    );
    headless.update_scene(&cells).unwrap();
    headless.render(&cells).unwrap();
    let built = labels(&headless);
    assert!(
        built
            .iter()
            .any(|l| l.starts_with("maxmip") && l.contains("+cells")),
        "{built:?}"
    );
    assert_eq!(
        headless.read_hdr().unwrap(),
        common::render(&gpu, &cells, 64, 48).hdr
    );
    drop(headless);
    gpu.finish();
}
