//! Mip-aware sampling and distance fade (`mip_lod`, `fade_start`/`fade_end`): past
//! `fade_end` a parallax technique's picture is normal mapping's, nearer than `fade_start` it is
//! the technique's without the fade; where the height map is magnified, `mip_lod` reads mip 0 and
//! changes nothing. Validation on.

use crate::common;

use common::Gpu;
use tmtechs::formats::presets;
use tmtechs::model::Scene;
use tmtechs::permutation::Technique;
use tmtechs::render::headless::Headless;

const W: u32 = 96;
const H: u32 = 72;

fn plane(technique: Technique) -> Scene {
    let mut scene = presets::by_name("default").unwrap();
    scene.set_technique(technique);
    scene.camera = tmtechs::bench::run::view_camera(&scene.camera, 70.0);
    scene.materials[0].params.height_scale = 0.08;
    scene
}

/// Per pixel, the distance from the eye to the plane along the pixel's ray (the fragment's world
/// position, which the fade measures); None off the plane.
fn distances(scene: &Scene) -> Vec<Option<f64>> {
    let eye = scene.camera.eye.as_dvec3();
    (0..H)
        .flat_map(|y| (0..W).map(move |x| (x, y)))
        .map(|(x, y)| {
            let ray = scene.camera.pixel_ray(x, y, W, H);
            let t = -eye.y / ray.y;
            let p = eye + ray * t;
            (t > 0.0 && p.x.abs() < 1.0 && p.z.abs() < 1.0).then_some(t)
        })
        .collect()
}

fn pixel(frame: &common::Frame, i: usize) -> [f32; 3] {
    [frame.hdr[4 * i], frame.hdr[4 * i + 1], frame.hdr[4 * i + 2]]
}

#[test]
fn the_fade_goes_from_the_technique_to_normal_mapping() {
    let gpu = Gpu::open();
    for technique in [Technique::Parallax, Technique::Relief, Technique::Pom] {
        let base = plane(technique);
        let d = distances(&base);
        let (near, far) = d
            .iter()
            .flatten()
            .fold((f64::MAX, 0.0f64), |(a, b), &t| (a.min(t), b.max(t)));
        let (start, end) = (near + 0.25 * (far - near), near + 0.5 * (far - near));
        let mut faded = base.clone();
        faded.materials[0].params.fade_start = start as f32;
        faded.materials[0].params.fade_end = end as f32;
        let frames = [
            common::render(&gpu, &faded, W, H),
            common::render(&gpu, &base, W, H),
            common::render(&gpu, &plane(Technique::Normal), W, H),
        ];
        // Which side of the fade each pixel is on (0 before, 2 past, 1 between or off the
        // plane); only pixels whose 3 x 3 neighbourhood is on one side are compared: a 2 x 2 quad
        // shares derivatives (the colour map's LOD) across the boundary.
        let side: Vec<u8> = d
            .iter()
            .map(|t| match *t {
                Some(t) if t < start => 0,
                Some(t) if t > end => 2,
                _ => 1,
            })
            .collect();
        let settled = |i: usize| {
            let (x, y) = ((i as u32 % W) as i64, (i as u32 / W) as i64);
            (-1..=1).all(|dy| {
                (-1..=1).all(|dx| {
                    let (nx, ny) = (x + dx, y + dy);
                    nx < 0
                        || ny < 0
                        || nx >= W as i64
                        || ny >= H as i64
                        || side[(ny * W as i64 + nx) as usize] == side[i]
                })
            })
        };
        let (mut before, mut past) = (0, 0);
        for (i, &s) in side.iter().enumerate() {
            if s == 1 || !settled(i) {
                continue;
            }
            let (f, name) = (pixel(&frames[0], i), technique.name());
            if s == 0 {
                assert_eq!(
                    f,
                    pixel(&frames[1], i),
                    "{name}: pixel {i} before fade_start"
                );
                before += 1;
            } else {
                assert_eq!(f, pixel(&frames[2], i), "{name}: pixel {i} past fade_end");
                past += 1;
            }
        }
        assert!(
            before > 200 && past > 200,
            "{}: {before} and {past} pixels compared",
            technique.name()
        );
        // And the fade does something: the technique and normal mapping differ past the end.
        let differ = d
            .iter()
            .enumerate()
            .filter(|(i, t)| {
                t.is_some_and(|t| t > end) && pixel(&frames[1], *i) != pixel(&frames[2], *i)
            })
            .count();
        assert!(
            differ > past / 4,
            "{}: {differ} of {past}",
            technique.name()
        );
    }
    gpu.finish();
}

fn uvs(gpu: &Gpu, scene: &Scene) -> Vec<[f32; 2]> {
    let mut headless = Headless::new(&gpu.device, scene, W, H, true).unwrap();
    headless.render(scene).unwrap();
    headless.read_uv().unwrap().unwrap()
}

#[test]
fn mip_lod_reads_mip_0_where_the_map_is_magnified() {
    let gpu = Gpu::open();
    let set =
        |scene: &mut Scene, key: &str| tmtechs::formats::overrides::apply(scene, key).unwrap();
    // An 8 x 8 map, tiled twice over a plane seen 30 degrees from the normal, 96 pixels wide:
    // every pixel is smaller than a texel.
    let mut base = plane(Technique::Pom);
    base.camera = tmtechs::bench::run::view_camera(&base.camera, 30.0);
    set(&mut base, "material.texture_size=8");
    let mut lod = base.clone();
    lod.materials[0].params.mip_lod = true;
    let (a, b) = (uvs(&gpu, &base), uvs(&gpu, &lod));
    let covered = a.iter().filter(|p| !p[0].is_nan()).count();
    assert!(covered > 1000);
    for (i, (p, q)) in a.iter().zip(&b).enumerate() {
        assert!(
            p == q || (p[0].is_nan() && q[0].is_nan()),
            "pixel {i}: {p:?} against {q:?}"
        );
    }
    // At 256 x 256 and 70 degrees the map is minified: the search reads coarser levels.
    let mut base = plane(Technique::Pom);
    set(&mut base, "material.texture_size=256");
    let mut lod = base.clone();
    lod.materials[0].params.mip_lod = true;
    let (a, b) = (uvs(&gpu, &base), uvs(&gpu, &lod));
    let differ = a
        .iter()
        .zip(&b)
        .filter(|(p, q)| !p[0].is_nan() && p != q)
        .count();
    assert!(differ > covered / 4, "{differ} of {covered} pixels moved");
    gpu.finish();
}
