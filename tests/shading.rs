//! Metallic-roughness shading against the criteria of the Khronos metal-roughness spheres: one
//! sphere per material, lit by one directional light with no ambient term, drawn validation-clean.
//! Across a roughness ramp the highlight's peak falls and its spread grows; across a metalness
//! ramp the diffuse body darkens and the highlight takes on the base colour; emission adds the
//! emissive colour times its strength; a scene-file material stays Phong unless it asks; and the
//! lighting model changes the colour but not the uv a technique's search finds.

use crate::common;

use common::{render, Frame, Gpu};
use std::path::Path;
use tmtechs::formats::xml;
use tmtechs::model::material_params::Shading;
use tmtechs::model::Scene;

const SIZE: u32 = 96;

/// One sphere with a material of `attributes`, seen from the front, lit from the upper left.
fn sphere_scene(attributes: &str) -> Scene {
    let text = format!(
        r#"<scene>
  <settings background="0,0,0"/>
  <camera eye="0,0,3" target="0,0,0" fov_y="40"/>
  <light kind="directional" direction="0.5,-0.5,-1" ambient="0" diffuse="1" specular="1"/>
  <material name="ball" technique="normal" textures="flat" base_colour="0.8,0.2,0.2"
            {attributes}/>
  <model shape="sphere" material="ball"/>
</scene>"#
    );
    let scene =
        xml::parse_scene(&text, "sphere.xml", Path::new(".")).unwrap_or_else(|e| panic!("{e}"));
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    scene
}

/// What the ramps compare of one sphere: its brightest pixel's luminance and green-to-red
/// ratio, its median lit luminance, and how many pixels are above half the brightest.
#[derive(Debug)]
struct Sphere {
    peak: f32,
    peak_green_over_red: f32,
    median: f32,
    bright: usize,
}

fn measure(frame: &Frame) -> Sphere {
    let mut lit = Vec::new();
    let (mut peak, mut at) = (0.0f32, 0);
    for y in 0..frame.height {
        for x in 0..frame.width {
            let l = frame.luminance(x, y);
            if l > 1e-4 {
                lit.push(l);
            }
            if l > peak {
                (peak, at) = (l, ((y * frame.width + x) * 4) as usize);
            }
        }
    }
    assert!(
        lit.len() > 1000,
        "the sphere covers the middle: {} lit",
        lit.len()
    );
    lit.sort_by(f32::total_cmp);
    Sphere {
        peak,
        peak_green_over_red: frame.hdr[at + 1] / frame.hdr[at].max(1e-6),
        median: lit[lit.len() / 2],
        bright: lit.iter().filter(|&&l| l > 0.5 * peak).count(),
    }
}

fn spheres(gpu: &Gpu, attributes: impl Fn(f32) -> String, ramp: &[f32]) -> Vec<Sphere> {
    ramp.iter()
        .map(|&x| {
            let frame = render(gpu, &sphere_scene(&attributes(x)), SIZE, SIZE);
            assert!(frame.all_finite());
            let sphere = measure(&frame);
            eprintln!("{}: {sphere:?}", attributes(x));
            sphere
        })
        .collect()
}

fn strictly<T: std::fmt::Debug>(values: &[T], name: &str, rule: impl Fn(&T, &T) -> bool) {
    for pair in values.windows(2) {
        assert!(rule(&pair[0], &pair[1]), "{name}: {values:?}");
    }
}

#[test]
fn a_roughness_ramp_lowers_and_spreads_the_highlight() {
    let gpu = Gpu::open();
    let ramp = [0.2, 0.35, 0.5, 0.65, 0.8];
    let dielectric =
        |r: f32| format!(r#"shading="metallic_roughness" metallic="0" roughness="{r}""#);
    let metal = |r: f32| format!(r#"shading="metallic_roughness" metallic="1" roughness="{r}""#);
    for (name, spheres) in [
        ("dielectric", spheres(&gpu, dielectric, &ramp)),
        ("metal", spheres(&gpu, metal, &ramp)),
    ] {
        let peaks: Vec<f32> = spheres.iter().map(|s| s.peak).collect();
        let bright: Vec<usize> = spheres.iter().map(|s| s.bright).collect();
        strictly(&peaks, &format!("{name} peaks"), |a, b| a > b);
        strictly(
            &bright,
            &format!("{name} pixels over half the peak"),
            |a, b| a <= b,
        );
        assert!(bright[0] < bright[4], "{name}: {bright:?}");
    }
    gpu.finish();
}

#[test]
fn a_metalness_ramp_darkens_the_body_and_tints_the_highlight() {
    let gpu = Gpu::open();
    let ramp = [0.0, 0.25, 0.5, 0.75, 1.0];
    let attributes =
        |m: f32| format!(r#"shading="metallic_roughness" metallic="{m}" roughness="0.4""#);
    let spheres = spheres(&gpu, attributes, &ramp);
    let medians: Vec<f32> = spheres.iter().map(|s| s.median).collect();
    let tint: Vec<f32> = spheres.iter().map(|s| s.peak_green_over_red).collect();
    // The diffuse body is mix(base, 0, metallic): it darkens toward the metal.
    strictly(&medians, "median luminance", |a, b| a > b);
    // A dielectric's highlight is white (F0 0.04) over the red body; a metal's is the base colour.
    strictly(&tint, "the highlight's green over red", |a, b| a > b);
    assert!(tint[4] < 0.35, "a metal's highlight is red: {tint:?}");
    gpu.finish();
}

#[test]
fn emission_adds_its_colour_times_its_strength() {
    let gpu = Gpu::open();
    let glow = |strength: f32| {
        let attributes = format!(
            r#"shading="metallic_roughness" metallic="0" roughness="1"
               emissive_colour="0,0.25,0" emissive_strength="{strength}""#
        );
        let mut scene = sphere_scene(&attributes);
        scene.lights[0].diffuse = 0.0;
        scene.lights[0].specular = 0.0;
        let frame = render(&gpu, &scene, SIZE, SIZE);
        let i = ((SIZE / 2 * SIZE + SIZE / 2) * 4) as usize;
        [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]]
    };
    let (one, three) = (glow(1.0), glow(3.0));
    assert!((one[1] - 0.25).abs() < 0.01 && one[0] < 1e-3, "{one:?}");
    assert!(
        (three[1] - 0.75).abs() < 0.02 && three[2] < 1e-3,
        "{three:?}"
    );
    gpu.finish();
}

#[test]
fn a_scene_material_is_phong_unless_it_asks() {
    let phong = sphere_scene("");
    assert_eq!(phong.materials[0].params.shading, Shading::Phong);
    let mr = sphere_scene(r#"shading="metallic_roughness""#);
    assert_eq!(mr.materials[0].params.shading, Shading::MetallicRoughness);
    let bad = r#"<scene><material name="m" shading="pbr"/></scene>"#;
    let error = xml::parse_scene(bad, "bad.xml", Path::new(".")).unwrap_err();
    assert!(error.to_string().contains("shading"), "{error}");
}

#[test]
fn the_lighting_model_changes_the_colour_and_not_the_uv_search() {
    use tmtechs::render::headless::Headless;
    let gpu = Gpu::open();
    let draw = |shading: &str| {
        let text = format!(
            r#"<scene>
  <settings background="0,0,0"/>
  <camera eye="0,1.2,1.6" target="0,0,0" fov_y="50"/>
  <light kind="directional" direction="0.3,-0.8,-0.5" ambient="0.1" diffuse="1" specular="1"/>
  <material name="floor" technique="pom" textures="bricks" height_scale="0.06"
            self_shadow="true" shading="{shading}" metallic="0.3" roughness="0.5"/>
  <model shape="plane" material="floor" tiling="2"/>
</scene>"#
        );
        let scene =
            xml::parse_scene(&text, "floor.xml", Path::new(".")).unwrap_or_else(|e| panic!("{e}"));
        let mut headless = Headless::new(&gpu.device, &scene, 96, 72, true).unwrap();
        headless.render(&scene).unwrap();
        let uv = headless
            .read_uv()
            .unwrap()
            .expect("a measuring renderer reads uv");
        (uv, headless.read_hdr().unwrap())
    };
    let (phong_uv, phong) = draw("phong");
    let (mr_uv, mr) = draw("metallic_roughness");
    // Bit for bit (the background's uv is NaN in both).
    let same = |a: &[f32; 2], b: &[f32; 2]| a.map(f32::to_bits) == b.map(f32::to_bits);
    let moved = phong_uv
        .iter()
        .zip(&mr_uv)
        .filter(|(a, b)| !same(a, b))
        .count();
    assert_eq!(
        moved, 0,
        "pixels whose uv differs between the lighting models"
    );
    let surface = mr_uv.iter().filter(|uv| uv[0].is_finite()).count();
    assert!(
        surface > 3000,
        "the floor fills the picture: {surface} pixels"
    );
    assert!(mr.iter().all(|x| x.is_finite()));
    let differ = phong
        .chunks(4)
        .zip(mr.chunks(4))
        .filter(|(a, b)| (a[0] - b[0]).abs() > 0.01);
    assert!(
        differ.count() > 1000,
        "the lighting model changed the colour"
    );
    gpu.finish();
}
