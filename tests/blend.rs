//! Alpha blending (`alpha_blend`, glTF's BLEND): blended materials are drawn after the opaque
//! ones, back to front from the eye, without depth writes, each over what is behind it by its
//! colour map's alpha. Two half-transparent quads in front of an opaque one give the colour that
//! compositing them far to near gives, whichever of the two is nearer. A glTF material's base
//! colour alpha blends (BLEND) and cuts (MASK) as its texture's alpha does.

use crate::common;

use common::gltf::{ambient_scene, one_quad, quad};
use common::{render, Gpu};
use std::path::{Path, PathBuf};
use tmtechs::formats::xml;

/// A 4x4 PNG of one colour and alpha, written once into the test's folder.
fn swatch(dir: &Path, name: &str, rgba: [u8; 4]) -> PathBuf {
    let path = dir.join(format!("{name}.png"));
    image::RgbaImage::from_pixel(4, 4, image::Rgba(rgba))
        .save(&path)
        .unwrap();
    path
}

/// The scene: an opaque red quad at z = -1, half-transparent green and blue ones (declared in that
/// order), `far` at z = -0.5 and `near` at z = 0, seen from z = 3, lit by ambient light only.
fn scene_text(dir: &Path, far: &str, near: &str) -> String {
    let quad = |name: &str, z: f32| {
        format!(
            r#"<model shape="plane" material="{name}" position="0,0,{z}" rotation="90,0,0"
       scale="2,2,2"/>"#
        )
    };
    let material = |name: &str, rgba: [u8; 4], blend: bool| {
        format!(
            r#"<material name="{name}" technique="texture" colour="{}" double_sided="true"
          alpha_blend="{blend}"/>"#,
            swatch(dir, name, rgba).display()
        )
    };
    format!(
        r#"<scene>
  <settings background="0,0,0"/>
  <camera eye="0,0,3" target="0,0,0" fov_y="40"/>
  <light ambient="1" diffuse="0" specular="0"/>
  {}
  {}
  {}
  {}
  {}
  {}
</scene>"#,
        material("red", [255, 0, 0, 255], false),
        material("green", [0, 255, 0, 128], true),
        material("blue", [0, 0, 255, 128], true),
        quad("red", -1.0),
        quad(far, -0.5),
        quad(near, 0.0),
    )
}

#[test]
fn blended_quads_composite_back_to_front_whichever_is_nearer() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("blend");
    std::fs::create_dir_all(&dir).unwrap();
    let gpu = Gpu::open();
    let a = 128.0 / 255.0;
    let over =
        |top: [f32; 3], under: [f32; 3]| [0, 1, 2].map(|c| top[c] * a + under[c] * (1.0 - a));
    let colour = |name: &str| match name {
        "green" => [0.0, 1.0, 0.0],
        _ => [0.0, 0.0, 1.0],
    };
    // The second case draws the nearer quad's material first in the file's order: only the
    // back-to-front order per frame blends it last.
    for (far, near) in [("green", "blue"), ("blue", "green")] {
        let expected = over(colour(near), over(colour(far), [1.0, 0.0, 0.0]));
        let text = scene_text(&dir, far, near);
        let scene = xml::parse_scene(&text, "blend.xml", &dir).unwrap_or_else(|e| panic!("{e}"));
        let frame = render(&gpu, &scene, 64, 48);
        let i = ((24 * 64 + 32) * 4) as usize;
        let got = [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]];
        for (g, e) in got.iter().zip(expected) {
            assert!(
                (g - e).abs() < 0.02,
                "{near} over {far}: {got:?}, expected {expected:?}"
            );
        }
    }
    gpu.finish();
}

#[test]
fn a_gltf_base_colour_alpha_blends_and_masks() {
    use serde_json::json;
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("blend-factor");
    std::fs::create_dir_all(&dir).unwrap();
    swatch(&dir, "white", [255, 255, 255, 255]);
    let (mut bin, mut views) = (Vec::new(), Vec::new());
    let accessors = quad(&mut bin, &mut views, 2);
    std::fs::write(dir.join("quad.bin"), &bin).unwrap();
    let gpu = Gpu::open();
    let centre = |mode: &str, alpha: f32| {
        let material = json!({"alphaMode": mode, "alphaCutoff": 0.5,
                              "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
                                                       "baseColorFactor": [0.0, 1.0, 0.0, alpha]}});
        let buffer = json!({"uri": "quad.bin", "byteLength": bin.len()});
        let image = json!({"uri": "white.png"});
        let gltf = one_quad(material, image, buffer, views.clone(), accessors.clone());
        let model = dir.join("quad.gltf");
        std::fs::write(&model, serde_json::to_string(&gltf).unwrap()).unwrap();
        let text = ambient_scene(&model, Some("1,0,0"));
        let scene = xml::parse_scene(&text, "factor.xml", &dir).unwrap_or_else(|e| panic!("{e}"));
        let frame = render(&gpu, &scene, 64, 48);
        let i = ((24 * 64 + 32) * 4) as usize;
        [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]]
    };
    // Blended at a quarter: a quarter green over the red background.
    let blended = centre("BLEND", 0.25);
    assert!(
        (blended[0] - 0.75).abs() < 0.02 && (blended[1] - 0.25).abs() < 0.02,
        "{blended:?}"
    );
    // Masked at 0.5: an alpha of 0.4 is cut, 0.6 kept.
    let cut = centre("MASK", 0.4);
    assert!(cut[0] > 0.95 && cut[1] < 0.02, "{cut:?}");
    let kept = centre("MASK", 0.6);
    assert!(kept[0] < 0.02 && kept[1] > 0.95, "{kept:?}");
    gpu.finish();
}
