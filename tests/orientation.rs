//! Images read the right way round on every shape: an orientation probe made here (an image whose
//! four quadrants are red, green, blue and white, top left to bottom right) is drawn on every
//! built-in shape, on each cube face, and on an OBJ and a glTF quad (the latter also with a WebP
//! image through `EXT_texture_webp`), each from a camera that looks
//! straight at the middle of one repeat of the image with the image's top up. Around the middle of
//! the screen the test must find red up and left, green up and right, blue down and left, white
//! down and right: a picture flipped either way, or turned, puts another colour there.

use crate::common;

use common::gltf::one_quad;
use common::{render, Frame, Gpu};
use glam::Vec3;
use serde_json::json;
use std::path::{Path, PathBuf};
use tmtechs::formats::xml;
use tmtechs::geometry::shapes;
use tmtechs::model::shape::{Shape, ShapeDesc};

const SIZE: u32 = 96;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Colour {
    Red,
    Green,
    Blue,
    White,
    Other,
}

/// The quadrants' colours, top left, top right, bottom left, bottom right.
const QUADRANTS: [Colour; 4] = [Colour::Red, Colour::Green, Colour::Blue, Colour::White];

fn folder() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("orientation");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The probe image, written once per test process.
fn probe() -> PathBuf {
    let path = folder().join(format!("probe-{}.png", std::process::id()));
    if !path.exists() {
        let image = image::RgbImage::from_fn(64, 64, |x, y| {
            image::Rgb(match (x < 32, y < 32) {
                (true, true) => [255, 0, 0],
                (false, true) => [0, 255, 0],
                (true, false) => [0, 0, 255],
                (false, false) => [255, 255, 255],
            })
        });
        image.save(&path).unwrap();
    }
    path
}

fn classify(frame: &Frame, x: u32, y: u32) -> Colour {
    let i = ((y * frame.width + x) * 4) as usize;
    let [r, g, b] = [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]];
    let max = r.max(g).max(b);
    if max < 0.05 {
        Colour::Other
    } else if r.min(g).min(b) > 0.5 * max {
        Colour::White
    } else if r > 2.0 * g.max(b) {
        Colour::Red
    } else if g > 2.0 * r.max(b) {
        Colour::Green
    } else if b > 2.0 * r.max(g) {
        Colour::Blue
    } else {
        Colour::Other
    }
}

/// A scene of `models` (XML elements) lit by ambient light alone, so each pixel shows its
/// texel's colour, seen by the camera `eye` -> `target` with `up`.
fn scene_text(models: &str, eye: Vec3, target: Vec3, up: Vec3) -> String {
    let v = |v: Vec3| format!("{},{},{}", v.x, v.y, v.z);
    format!(
        r#"<scene>
  <settings background="0,0,0" diffuse="false" specular="false"/>
  <camera eye="{}" target="{}" up="{}"/>
  <light ambient="1"/>
  <material name="probe" technique="texture" colour="{}"/>
  {models}
</scene>"#,
        v(eye),
        v(target),
        v(up),
        probe().display()
    )
}

/// Draws `text` and returns the colours at `offset` pixels up-left, up-right, down-left and
/// down-right of the middle of the picture.
fn corners(gpu: &Gpu, text: &str, name: &str, offset: u32) -> [Colour; 4] {
    let scene = xml::parse_scene(text, name, &folder()).unwrap_or_else(|e| panic!("{name}: {e}"));
    let frame = render(gpu, &scene, SIZE, SIZE);
    let (c, d) = (SIZE / 2, offset);
    [
        (c - d, c - d),
        (c + d, c - d),
        (c - d, c + d),
        (c + d, c + d),
    ]
    .map(|(x, y)| classify(&frame, x, y))
}

struct View {
    name: String,
    shape: Shape,
    eye: Vec3,
    target: Vec3,
    up: Vec3,
    offset: u32,
}

/// The views of every built-in shape, each looking at the middle of a repeat of the image, as
/// docs/scene-format.md ("Texture coordinates") places them.
fn views() -> Vec<View> {
    let view = |name: &str, shape, eye, target, up, offset| View {
        name: name.into(),
        shape,
        eye,
        target,
        up,
        offset,
    };
    let mut views = Vec::new();
    // The plane and its kin from the default camera: uv (0.5, 0.5) at the origin.
    for shape in [Shape::Plane, Shape::Grid, Shape::Disk] {
        let eye = Vec3::new(0.0, 1.6, 1.6);
        views.push(view(shape.name(), shape, eye, Vec3::ZERO, Vec3::Y, 10));
    }
    // Each cube face from outside, its middle at the face's centre; the top with the far edge up,
    // the bottom (the plane turned over about X) with the front edge up.
    for (name, normal, up) in [
        ("top", Vec3::Y, Vec3::NEG_Z),
        ("bottom", Vec3::NEG_Y, Vec3::Z),
        ("front", Vec3::Z, Vec3::Y),
        ("right", Vec3::X, Vec3::Y),
        ("back", Vec3::NEG_Z, Vec3::Y),
        ("left", Vec3::NEG_X, Vec3::Y),
    ] {
        let name = format!("cube {name}");
        views.push(view(&name, Shape::Cube, 3.5 * normal, normal, up, 10));
    }
    // The sphere's front (+Z) is the middle of its second repeat round, on the equator.
    let sphere_eye = Vec3::new(0.0, 0.0, 3.5);
    views.push(view(
        "sphere",
        Shape::Sphere,
        sphere_eye,
        Vec3::Z,
        Vec3::Y,
        10,
    ));
    // Three repeats round the cylinder and the torus: the middle of one faces -X (on the torus,
    // on the outer equator).
    let side = Vec3::new(-3.5, 0.0, 0.0);
    views.push(view(
        "cylinder",
        Shape::Cylinder,
        side,
        Vec3::NEG_X,
        Vec3::Y,
        10,
    ));
    let near_side = Vec3::new(-2.5, 0.0, 0.0);
    views.push(view(
        "torus",
        Shape::Torus,
        near_side,
        Vec3::NEG_X,
        Vec3::Y,
        6,
    ));
    let (point, normal) = icosahedron_middle(Vec3::new(0.2, 0.3, 1.0).normalize());
    let eye = point + 1.5 * normal;
    views.push(view(
        "icosahedron",
        Shape::Icosahedron,
        eye,
        point,
        Vec3::Y,
        4,
    ));
    views
}

/// On the icosahedron face that faces `toward` best: the point with uv (0.5, 0.5) and the face's
/// normal. Each face holds an equilateral triangle of the image (docs/scene-format.md).
fn icosahedron_middle(toward: Vec3) -> (Vec3, Vec3) {
    let mesh = shapes::build(&ShapeDesc {
        shape: Shape::Icosahedron,
        tiling: 1.0,
        subdivisions: 1,
    });
    let face = mesh
        .indices
        .chunks_exact(3)
        .max_by(|a, b| {
            let n = |t: &[u32]| Vec3::from(mesh.vertices[t[0] as usize].normal).dot(toward);
            n(a).total_cmp(&n(b))
        })
        .unwrap();
    let corners = face.iter().map(|&i| mesh.vertices[i as usize]);
    let p: Vec<Vec3> = corners.clone().map(|v| Vec3::from(v.position)).collect();
    let uv: Vec<glam::Vec2> = corners.map(|v| glam::Vec2::from(v.uv)).collect();
    // Barycentric weights of uv (0.5, 0.5) in the face's uv triangle.
    let (e1, e2, q) = (uv[1] - uv[0], uv[2] - uv[0], glam::Vec2::splat(0.5) - uv[0]);
    let det = e1.perp_dot(e2);
    let (b1, b2) = (q.perp_dot(e2) / det, e1.perp_dot(q) / det);
    assert!(
        b1 >= 0.0 && b2 >= 0.0 && b1 + b2 <= 1.0,
        "uv (0.5, 0.5) lies on the face"
    );
    let point = p[0] + b1 * (p[1] - p[0]) + b2 * (p[2] - p[0]);
    (point, (p[1] - p[0]).cross(p[2] - p[0]).normalize())
}

#[test]
fn the_probe_reads_the_right_way_round_on_every_shape() {
    let gpu = Gpu::open();
    let mut wrong = Vec::new();
    for v in views() {
        let model = format!(
            r#"<model shape="{}" material="probe" subdivisions="8"/>"#,
            v.shape.name()
        );
        let text = scene_text(&model, v.eye, v.target, v.up);
        let seen = corners(&gpu, &text, &v.name, v.offset);
        if seen != QUADRANTS {
            wrong.push(format!("{}: {seen:?}", v.name));
        }
    }
    assert!(
        wrong.is_empty(),
        "expected {QUADRANTS:?} (up-left, up-right, down-left, down-right):\n{}",
        wrong.join("\n")
    );
    gpu.finish();
}

/// A 2 x 2 quad in the XY plane facing +Z, its OBJ texture coordinates as a modelling tool writes
/// them: (0, 0) at the bottom left of the image, on the quad's bottom left corner.
fn write_obj(dir: &Path) -> PathBuf {
    let probe = probe();
    std::fs::write(
        dir.join("probe-quad.mtl"),
        format!(
            "newmtl probe\nKa 1 1 1\nKd 1 1 1\nmap_Kd {}\n",
            probe.display()
        ),
    )
    .unwrap();
    let obj = "mtllib probe-quad.mtl\n\
               v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n\
               vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n\
               usemtl probe\nf 1/1/1 2/2/1 3/3/1 4/4/1\n";
    let path = dir.join("probe-quad.obj");
    std::fs::write(&path, obj).unwrap();
    path
}

/// The same quad as a glTF file, its texture coordinates as glTF defines them: (0, 0) at the top
/// left of the image, on the quad's top left corner. With `webp`, its texture is a WebP copy of the
/// probe named by `EXT_texture_webp` alone (the extension required, no other source).
fn write_gltf(dir: &Path, webp: bool) -> PathBuf {
    let floats: [[f32; 5]; 4] = [
        [-1.0, 1.0, 0.0, 0.0, 0.0],
        [-1.0, -1.0, 0.0, 0.0, 1.0],
        [1.0, -1.0, 0.0, 1.0, 1.0],
        [1.0, 1.0, 0.0, 1.0, 0.0],
    ];
    let mut bin: Vec<u8> = Vec::new();
    for range in [0..3, 3..5] {
        for c in &floats {
            bin.extend(c[range.clone()].iter().flat_map(|x| x.to_le_bytes()));
        }
    }
    bin.extend([0u16, 1, 2, 0, 2, 3].iter().flat_map(|i| i.to_le_bytes()));
    let name = if webp {
        "probe-quad-webp"
    } else {
        "probe-quad"
    };
    let mut image = probe().file_name().unwrap().to_str().unwrap().to_string();
    let mut texture = json!({"source": 0});
    if webp {
        image = image.replace(".png", ".webp");
        image::open(probe())
            .unwrap()
            .save(dir.join(&image))
            .unwrap();
        texture = json!({"extensions": {"EXT_texture_webp": {"source": 0}}});
    }
    let material =
        json!({"name": "probe", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}});
    let buffer = json!({"uri": format!("{name}.bin"), "byteLength": bin.len()});
    let views = vec![
        json!({"buffer": 0, "byteOffset": 0, "byteLength": 48}),
        json!({"buffer": 0, "byteOffset": 48, "byteLength": 32}),
        json!({"buffer": 0, "byteOffset": 80, "byteLength": 12}),
    ];
    let accessors = [
        json!({"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3",
               "min": [-1.0, -1.0, 0.0], "max": [1.0, 1.0, 0.0]}),
        json!({"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"}),
        json!({"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}),
    ];
    let mut gltf = one_quad(material, json!({"uri": image}), buffer, views, accessors);
    gltf["textures"][0] = texture;
    if webp {
        gltf["extensionsUsed"] = json!(["EXT_texture_webp"]);
        gltf["extensionsRequired"] = json!(["EXT_texture_webp"]);
    }
    std::fs::write(dir.join(format!("{name}.bin")), &bin).unwrap();
    let path = dir.join(format!("{name}.gltf"));
    std::fs::write(&path, serde_json::to_string(&gltf).unwrap()).unwrap();
    path
}

#[test]
fn the_probe_reads_the_right_way_round_on_obj_and_gltf_quads() {
    let gpu = Gpu::open();
    let dir = folder();
    let eye = Vec3::new(0.0, 0.0, 3.0);
    for (attribute, path) in [
        ("obj", write_obj(&dir)),
        ("gltf", write_gltf(&dir, false)),
        ("gltf", write_gltf(&dir, true)),
    ] {
        let model = format!(r#"<model {attribute}="{}"/>"#, path.display());
        let text = scene_text(&model, eye, Vec3::ZERO, Vec3::Y);
        let name = path.display().to_string();
        assert_eq!(corners(&gpu, &text, &name, 10), QUADRANTS, "{name}");
    }
    gpu.finish();
}
