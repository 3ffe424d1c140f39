//! glTF 2.0 models end to end: a small file written here (two nodes, one with a child transform,
//! one textured material and one MASK material, every index width) loads with the expected
//! geometry, materials and tangent frames, and renders validation-clean with the expected pixels;
//! a model file given directly as a scene is framed by the camera; images embedded in a `.glb` or a
//! `data:` URI are decoded from memory, with nothing written to disk; and Sponza from its glTF copy
//! draws what Sponza from its OBJ copy draws (skipped where Sponza is absent).

use crate::common;

use common::gltf::{one_quad, quad};
use common::{render, Gpu};
use serde_json::json;
use std::path::{Path, PathBuf};
use tmtechs::bench::metrics::{image_flip, image_rmse};
use tmtechs::formats::gltf::load_gltf;
use tmtechs::formats::{shared_data, xml};
use tmtechs::model::material_params::Shading;

/// A folder of its own for each test.
fn folder(test: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("gltf-{test}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes `scene.gltf` (with `scene.bin` and two PNGs) into `dir`: node "wall" (a quad, textured
/// red, translated to z = -1) with a child node "leaf" (a quad with the MASK material, moved right
/// by 1 and scaled by 0.5 in the wall's space), and a root node "floor" with a quad rotated to face
/// up. The leaf texture is opaque green on its left half, transparent on its right half.
fn write_scene(dir: &Path) -> PathBuf {
    let red = image::RgbaImage::from_pixel(8, 8, image::Rgba([230, 20, 20, 255]));
    red.save(dir.join("red.png")).unwrap();
    let leaf = image::RgbaImage::from_fn(8, 8, |x, _| {
        if x < 4 {
            image::Rgba([20, 230, 20, 255])
        } else {
            image::Rgba([20, 230, 20, 0])
        }
    });
    leaf.save(dir.join("leaf.png")).unwrap();
    let (mut bin, mut views, mut accessors) = (Vec::new(), Vec::new(), Vec::new());
    let mut meshes = Vec::new();
    for (width, material) in [(1, 0), (2, 1), (4, 0)] {
        let base = accessors.len();
        accessors.extend(quad(&mut bin, &mut views, width));
        meshes.push(json!({"primitives": [{
            "attributes": {"POSITION": base, "TEXCOORD_0": base + 1},
            "indices": base + 2, "material": material}]}));
    }
    let half = std::f32::consts::FRAC_1_SQRT_2;
    let gltf = json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0, 2]}],
        "nodes": [
            {"name": "wall", "mesh": 0, "translation": [0.0, 0.0, -1.0], "children": [1]},
            {"name": "leaf", "mesh": 1, "translation": [1.0, 0.0, 0.0], "scale": [0.5, 0.5, 0.5]},
            {"name": "floor", "mesh": 2, "translation": [0.0, -0.5, -0.5],
             "rotation": [-half, 0.0, 0.0, half]}
        ],
        "meshes": meshes,
        "materials": [
            {"name": "paint", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
             "roughnessFactor": 0.5}},
            {"name": "leaves", "pbrMetallicRoughness": {"baseColorTexture": {"index": 1}},
             "alphaMode": "MASK", "doubleSided": true}
        ],
        "textures": [{"source": 0}, {"source": 1}],
        "images": [{"uri": "red.png"}, {"uri": "leaf.png"}],
        "buffers": [{"uri": "scene.bin", "byteLength": bin.len()}],
        "bufferViews": views,
        "accessors": accessors
    });
    std::fs::write(dir.join("scene.bin"), &bin).unwrap();
    let path = dir.join("scene.gltf");
    std::fs::write(&path, serde_json::to_string_pretty(&gltf).unwrap()).unwrap();
    path
}

#[test]
fn a_small_gltf_loads_its_hierarchy_materials_and_frames() {
    let dir = folder("load");
    let model = load_gltf(&write_scene(&dir)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(model.meshes.len(), 3);
    assert_eq!(model.stats.triangles, 6);
    let by_name = |n: &str| {
        model
            .meshes
            .iter()
            .find(|m| m.name.contains(n))
            .unwrap_or_else(|| {
                panic!(
                    "no mesh {n}: {:?}",
                    model.meshes.iter().map(|m| &m.name).collect::<Vec<_>>()
                )
            })
    };
    // The leaf: the child's translation and scale inside the wall's translation.
    let leaf = by_name("leaf");
    let xs: Vec<f32> = leaf.mesh.vertices.iter().map(|v| v.position[0]).collect();
    let zs: Vec<f32> = leaf.mesh.vertices.iter().map(|v| v.position[2]).collect();
    assert!(
        xs.iter()
            .all(|&x| (x - 0.75).abs() < 1e-5 || (x - 1.25).abs() < 1e-5),
        "{xs:?}"
    );
    assert!(zs.iter().all(|&z| (z + 1.0).abs() < 1e-5), "{zs:?}");
    // The floor: rotated -90 degrees about X, so it faces +Y.
    let floor = by_name("floor");
    for v in &floor.mesh.vertices {
        assert!((v.normal[1] - 1.0).abs() < 1e-4, "{:?}", v.normal);
    }
    // Every frame is orthonormal, and MikkTSpace's frame is ours: T = dP/du = +X on the wall, and
    // B = w cross(N, T) = dP/dv = -Y (v grows down the quad).
    for m in &model.meshes {
        for v in &m.mesh.vertices {
            assert_eq!(v.frame_problem(), None, "{}", m.name);
        }
    }
    let wall = by_name("wall");
    for v in &wall.mesh.vertices {
        assert!((v.tangent[0] - 1.0).abs() < 1e-4, "{:?}", v.tangent);
        let b = glam::Vec3::from(v.normal).cross(glam::Vec3::from_slice(&v.tangent[..3]))
            * v.tangent[3];
        assert!((b.y + 1.0).abs() < 1e-4, "B {b:?}");
    }
    // Materials: paint textured, shininess from roughness 0.5 (a = 0.25: 2 / a^2 - 2 = 30);
    // leaves alpha-tested and double-sided.
    let paint = model.materials.iter().find(|m| m.name == "paint").unwrap();
    assert!(paint
        .colour_map
        .as_ref()
        .is_some_and(|p| p.ends_with("red.png")));
    assert!((paint.shininess - 30.0).abs() < 1e-3, "{}", paint.shininess);
    assert!(!paint.alpha_test);
    let leaves = model.materials.iter().find(|m| m.name == "leaves").unwrap();
    assert!(leaves.alpha_test && leaves.double_sided);
    assert_eq!(
        model.materials.len(),
        2,
        "no default material: every primitive has one"
    );
    assert_eq!(model.warnings, Vec::<String>::new());
}

#[test]
fn a_small_gltf_renders_validation_clean_with_the_expected_pixels() {
    let dir = folder("render");
    write_scene(&dir);
    // Seen from straight in front, the wall fills the middle; the leaf sits to the right of it,
    // its left half green, its right half cut away by the alpha test.
    let scene_file = dir.join("view.xml");
    std::fs::write(
        &scene_file,
        r#"<scene>
  <settings background="0,0,1"/>
  <camera eye="0.5,0,1.5" target="0.5,0,-1" fov_y="40"/>
  <light kind="directional" direction="0,0,-1" ambient="0.3" specular="0"/>
  <model gltf="scene.gltf"/>
  <material name="scene.gltf/*" shininess="8"/>
</scene>"#,
    )
    .unwrap();
    let scene = xml::load_scene(&scene_file).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.materials.len(), 2);
    let gpu = Gpu::open();
    let (w, h) = (160, 120);
    let frame = render(&gpu, &scene, w, h);
    assert!(frame.all_finite());
    let pixel = |x: f32, y: f32| {
        let (x, y) = ((x * w as f32) as u32, (y * h as f32) as u32);
        let i = ((y * w + x) * 4) as usize;
        [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]]
    };
    // Projection: eye 2.5 in front of the wall plane, tan(20 deg) * 2.5 = 0.91 half-height.
    let to_screen = |x: f32, y: f32| {
        let half = 2.5 * (20f32).to_radians().tan();
        let aspect = w as f32 / h as f32;
        (
            0.5 + (x - 0.5) / (2.0 * half * aspect),
            0.5 - y / (2.0 * half),
        )
    };
    let is = |c: [f32; 3], r: bool, g: bool, b: bool| {
        (c[0] > c[1].max(c[2])) == r && (c[1] > c[0].max(c[2])) == g && (c[2] > c[0].max(c[1])) == b
    };
    let (x, y) = to_screen(0.0, 0.2);
    assert!(
        is(pixel(x, y), true, false, false),
        "wall {:?}",
        pixel(x, y)
    );
    let (x, y) = to_screen(0.85, 0.1);
    assert!(
        is(pixel(x, y), false, true, false),
        "leaf {:?}",
        pixel(x, y)
    );
    let (x, y) = to_screen(1.15, 0.1);
    assert!(
        is(pixel(x, y), false, false, true),
        "cut leaf {:?}",
        pixel(x, y)
    );
    drop(frame);
    gpu.finish();
}

/// Writes `cut.gltf` into `dir`: the unit quad with a MASK material at `cutoff` whose colour map's
/// alpha grows from 0 at the left edge to 1 at the right.
fn write_masked_quad(dir: &Path, cutoff: f32) -> PathBuf {
    let ramp = image::RgbaImage::from_fn(64, 4, |x, _| image::Rgba([240, 240, 240, (x * 4) as u8]));
    ramp.save(dir.join("ramp.png")).unwrap();
    let (mut bin, mut views) = (Vec::new(), Vec::new());
    let accessors = quad(&mut bin, &mut views, 2);
    let material = json!({"name": "cut", "alphaMode": "MASK", "alphaCutoff": cutoff,
                          "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}});
    let buffer = json!({"uri": "cut.bin", "byteLength": bin.len()});
    let gltf = one_quad(
        material,
        json!({"uri": "ramp.png"}),
        buffer,
        views,
        accessors,
    );
    std::fs::write(dir.join("cut.bin"), &bin).unwrap();
    let path = dir.join("cut.gltf");
    std::fs::write(&path, serde_json::to_string(&gltf).unwrap()).unwrap();
    path
}

/// Writes `view.xml` into `dir`: `model` seen from the front at 1.2, lit by ambient light only
/// on black, so each pixel shows the colour map as it is.
fn write_front_view(dir: &Path, model: &Path) -> PathBuf {
    let view = dir.join("view.xml");
    let text = format!(
        r#"<scene>
  <settings background="0,0,0"/>
  <camera eye="0,0,1.2" target="0,0,0"/>
  <light ambient="1" diffuse="0" specular="0"/>
  <model gltf="{}"/>
</scene>"#,
        model.display()
    );
    std::fs::write(&view, text).unwrap();
    view
}

#[test]
fn a_mask_cuts_at_its_alpha_cutoff() {
    let gpu = Gpu::open();
    let (w, h) = (160, 120);
    // Seen from the front, the quad spans the middle half of the picture: a row across it is
    // kept where the ramp's alpha reaches the cutoff, the right (1 - cutoff) of the quad.
    let kept = |cutoff: f32| {
        let dir = folder(&format!("cutoff-{cutoff}"));
        let path = write_masked_quad(&dir, cutoff);
        let view = write_front_view(&dir, &path);
        let scene = xml::load_scene(&view).unwrap_or_else(|e| panic!("{e}"));
        assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
        assert_eq!(scene.materials[0].params.alpha_cutoff, cutoff);
        let frame = render(&gpu, &scene, w, h);
        let row: Vec<bool> = (0..w).map(|x| frame.luminance(x, h / 2) > 0.1).collect();
        let first = row
            .iter()
            .position(|&c| c)
            .expect("some of the quad is kept");
        let last = row.iter().rposition(|&c| c).unwrap();
        (first, last, row.iter().filter(|&&c| c).count())
    };
    let (first_low, last_low, low) = kept(0.25);
    let (first_high, last_high, high) = kept(0.75);
    // Both keep the quad's right edge; the lower cut keeps three times as much of it.
    assert_eq!(last_low, last_high);
    assert!(first_low < first_high, "{first_low} {first_high}");
    let ratio = low as f64 / high as f64;
    assert!(
        (2.6..=3.4).contains(&ratio),
        "{low} kept at 0.25, {high} at 0.75"
    );
    gpu.finish();
}

#[test]
fn a_model_file_given_as_the_scene_is_framed_by_the_camera() {
    let dir = folder("direct");
    let path = write_scene(&dir);
    let scene = xml::load_scene(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(scene.models.len(), 1);
    assert!(!scene.lights.is_empty());
    // Bounds: x -0.5..1.25, y -0.5..0.5, z -1..0; the camera looks at the centre from the front.
    let c = scene.camera.target;
    assert!(
        (c - glam::Vec3::new(0.375, 0.0, -0.5)).length() < 1e-4,
        "{c:?}"
    );
    assert!(scene.camera.eye.z > c.z + 1.0);
    let o = common::tmtechs(&[
        "render",
        "--validate",
        "--scene",
        path.to_str().unwrap(),
        "--size",
        "48x36",
        "--out",
        dir.join("direct.png").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // A broken model file as the scene: one line naming the file, not a place in made-up XML.
    std::fs::write(dir.join("scene.bin"), b"short").unwrap();
    let o = common::tmtechs(&["render", "--scene", path.to_str().unwrap(), "--size", "8x6"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(
        stderr.starts_with(&format!("tmtechs: {}: buffers[0]", path.display())),
        "{stderr}"
    );
}

#[test]
fn sponza_from_gltf_draws_what_sponza_from_obj_draws() {
    if shared_data::sponza_for_test("sponza_from_gltf_draws_what_sponza_from_obj_draws").is_none() {
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes");
    let obj = xml::load_scene(&root.join("sponza.xml")).unwrap_or_else(|e| panic!("{e}"));
    let mut gltf = xml::load_scene(&root.join("sponza-gltf.xml")).unwrap_or_else(|e| panic!("{e}"));
    // Lit with Phong, as the OBJ file's materials are: the comparison is of geometry, uvs, maps
    // and tangent frames (metallic-roughness shading has tests of its own).
    for material in &mut gltf.materials {
        material.params.shading = Shading::Phong;
    }
    let gpu = Gpu::open();
    let (w, h) = (160, 120);
    let a = render(&gpu, &obj, w, h);
    let b = render(&gpu, &gltf, w, h);
    let rmse = image_rmse(&a.output, &b.output);
    let flip = image_flip(&a.output, &b.output, w, h);
    eprintln!("sponza OBJ vs glTF at {w}x{h}: RMSE {rmse:.4}, FLIP {flip:.4}");
    // The files hold the same geometry, UVs and maps; what differs is the tangent frames
    // (Gram-Schmidt for OBJ, MikkTSpace for glTF) and rounding. Measured here: RMSE 0.0046 and
    // FLIP 0.0055 (of 1). The same glTF scene with its normal maps declared DX measured RMSE
    // 0.026 and FLIP 0.041; moved by 0.2 m, 0.149 and 0.220; turned by 2 degrees, 0.189 and
    // 0.310. The bounds sit between: over twice what was measured, under half of the smallest
    // real mistake.
    assert!(rmse < 0.012 && flip < 0.02, "RMSE {rmse}, FLIP {flip}");
    a.save("sponza-obj");
    b.save("sponza-gltf");
    drop((a, b));
    gpu.finish();
}

/// The texel colour of the embedded-image tests: a blue no neutral map gives.
const EMBEDDED_BLUE: [u8; 3] = [20, 60, 230];

/// The unit quad with a material whose colour map is a blue PNG, the image given by `image` (a
/// JSON image object) and the PNG's bytes appended to `bin` where `image` is `None`; returns the
/// glTF JSON and the binary chunk.
fn embedded_image_quad(image: Option<serde_json::Value>) -> (serde_json::Value, Vec<u8>) {
    let (mut bin, mut views) = (Vec::new(), Vec::new());
    let accessors = quad(&mut bin, &mut views, 2);
    let image = image.unwrap_or_else(|| {
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        let png = blue_png();
        views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": png.len()}));
        bin.extend(png);
        json!({"bufferView": views.len() - 1, "mimeType": "image/png"})
    });
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let material =
        json!({"name": "blue", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}});
    let buffer = json!({"byteLength": bin.len()});
    (one_quad(material, image, buffer, views, accessors), bin)
}

fn blue_png() -> Vec<u8> {
    let [r, g, b] = EMBEDDED_BLUE;
    let image = image::RgbaImage::from_pixel(4, 4, image::Rgba([r, g, b, 255]));
    let mut png = Vec::new();
    image
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .unwrap();
    png
}

/// A binary glTF file: the 12-byte header, the JSON chunk (padded with spaces), the BIN chunk.
fn glb(gltf: &serde_json::Value, bin: &[u8]) -> Vec<u8> {
    let mut text = serde_json::to_vec(gltf).unwrap();
    while !text.len().is_multiple_of(4) {
        text.push(b' ');
    }
    let length = 12 + 8 + text.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(length);
    out.extend(b"glTF");
    out.extend(2u32.to_le_bytes());
    out.extend((length as u32).to_le_bytes());
    out.extend((text.len() as u32).to_le_bytes());
    out.extend(b"JSON");
    out.extend(text);
    out.extend((bin.len() as u32).to_le_bytes());
    out.extend(b"BIN\0");
    out.extend(bin);
    out
}

/// Every file under `dir`, as paths relative to it.
fn files_under(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                folders.push(path);
            } else {
                found.push(path.strip_prefix(dir).unwrap().to_path_buf());
            }
        }
    }
    found
}

#[test]
fn a_glb_image_is_decoded_from_memory_and_nothing_is_written_beside_the_output() {
    let dir = folder("glb-image");
    let (gltf, bin) = embedded_image_quad(None);
    let model = dir.join("quad.glb");
    std::fs::write(&model, glb(&gltf, &bin)).unwrap();
    let view = write_front_view(&dir, &model);
    // The places a run could write to besides its output: the temporary folder and the user's
    // home and cache, all pointed into folders of this test's own, empty at the start.
    let (tmp, home, out) = (dir.join("tmp"), dir.join("home"), dir.join("out"));
    let cache = dir.join("cache");
    for folder in [&tmp, &home, &out, &cache] {
        std::fs::create_dir_all(folder).unwrap();
    }
    let picture = out.join("quad.png");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .args(["render", "--validate", "--scene", view.to_str().unwrap()])
        .args(["--size", "48x36", "--out", picture.to_str().unwrap()])
        .env("TMPDIR", &tmp)
        .env("HOME", &home)
        .env("XDG_CACHE_HOME", &cache)
        .env_remove("TMTECHS_CONE_CACHE")
        .current_dir(&out)
        .output()
        .expect("the tmtechs binary runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let image = image::open(&picture).unwrap().into_rgb8();
    let centre = image.get_pixel(24, 18).0;
    let [r, g, b] = centre.map(i32::from);
    assert!(
        b > 150 && b > r + 100 && b > g + 80,
        "the embedded blue: {centre:?}"
    );
    assert!(files_under(&tmp).is_empty(), "{:?}", files_under(&tmp));
    assert!(files_under(&home).is_empty(), "{:?}", files_under(&home));
    // The Vulkan driver's and the validation layer's shader caches are theirs; nothing else.
    let ours: Vec<PathBuf> = files_under(&cache)
        .into_iter()
        .filter(|f| {
            let f = f.to_string_lossy();
            !(f.starts_with("mesa_shader_cache") || f.starts_with("shader_validation_cache"))
        })
        .collect();
    assert!(ours.is_empty(), "{ours:?}");
    assert_eq!(files_under(&out), [PathBuf::from("quad.png")]);
}

#[test]
fn a_data_uri_image_loads_under_the_model_s_name_and_a_bad_one_is_a_warning() {
    use tmtechs::formats::image::{load_map, MapKind};
    let dir = folder("data-uri");
    let png = blue_png();
    let uri = format!("data:image/png;base64,{}", base64::encode(&png));
    for (image, good) in [
        (json!({"uri": uri}), true),
        (json!({"uri": "data:image/png;base64,@@"}), false),
    ] {
        let (mut gltf, bin) = embedded_image_quad(Some(image));
        gltf["buffers"][0]["uri"] = json!("quad.bin");
        std::fs::write(dir.join("quad.bin"), &bin).unwrap();
        let path = dir.join("quad.gltf");
        std::fs::write(&path, serde_json::to_string(&gltf).unwrap()).unwrap();
        let scene = load_gltf(&path).unwrap_or_else(|e| panic!("{e}"));
        let map = scene.materials[0].colour_map.clone();
        if good {
            let map = map.expect("a colour map");
            assert_eq!(map, dir.join("quad.gltf#images[0].png"));
            let data = load_map(&map, MapKind::Colour, 4096).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(&data.data[..3], &EMBEDDED_BLUE);
            assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
        } else {
            assert!(map.is_none());
            assert!(
                scene
                    .warnings
                    .iter()
                    .any(|w| w.contains(": images[0]: the data: URI")),
                "{:?}",
                scene.warnings
            );
        }
    }
}

/// The quad with a second UV set (TEXCOORD_1, the first mirrored left to right) and a material
/// whose textures name `sets` (base colour, then occlusion), `extras` merged into the file's top
/// level; returns the path of `uvsets.gltf`.
fn write_two_uv_sets(dir: &Path, sets: [u32; 2], extras: serde_json::Value) -> PathBuf {
    image::RgbaImage::from_pixel(4, 4, image::Rgba([200, 200, 200, 255]))
        .save(dir.join("grey.png"))
        .unwrap();
    let (mut bin, mut views) = (Vec::new(), Vec::new());
    let accessors = quad(&mut bin, &mut views, 2);
    let mirrored: Vec<u8> = [[1.0f32, 0.0], [0.0, 0.0], [0.0, 1.0], [1.0, 1.0]]
        .iter()
        .flat_map(|uv| uv.iter().flat_map(|x| x.to_le_bytes()))
        .collect();
    views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": mirrored.len()}));
    bin.extend(mirrored);
    let mut gltf = one_quad(
        json!({"name": "two", "pbrMetallicRoughness": {
                   "baseColorTexture": {"index": 0, "texCoord": sets[0]}},
               "occlusionTexture": {"index": 0, "texCoord": sets[1]}}),
        json!({"uri": "grey.png"}),
        json!({"uri": "uvsets.bin", "byteLength": bin.len()}),
        views,
        accessors,
    );
    let second = gltf["bufferViews"].as_array().unwrap().len() - 1;
    gltf["accessors"]
        .as_array_mut()
        .unwrap()
        .push(json!({"bufferView": second, "componentType": 5126, "count": 4, "type": "VEC2"}));
    gltf["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = json!(3);
    for (key, value) in extras.as_object().unwrap() {
        gltf[key] = value.clone();
    }
    std::fs::write(dir.join("uvsets.bin"), &bin).unwrap();
    let path = dir.join("uvsets.gltf");
    std::fs::write(&path, serde_json::to_string(&gltf).unwrap()).unwrap();
    path
}

#[test]
fn a_material_on_texcoord_1_reads_that_set_and_mixed_sets_are_a_warning() {
    let dir = folder("uv-sets");
    let first_u = |sets: [u32; 2]| {
        let path = write_two_uv_sets(&dir, sets, json!({}));
        let scene = load_gltf(&path).unwrap_or_else(|e| panic!("{e}"));
        (scene.meshes[0].mesh.vertices[0].uv[0], scene.warnings)
    };
    let (u, warnings) = first_u([0, 0]);
    assert_eq!((u, warnings.len()), (0.0, 0), "{warnings:?}");
    let (u, warnings) = first_u([1, 1]);
    assert_eq!((u, warnings.len()), (1.0, 0), "{warnings:?}");
    let (u, warnings) = first_u([1, 0]);
    assert_eq!(u, 1.0);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("material two")
            && warnings[0].contains("TEXCOORD_1")
            && warnings[0].contains("occlusionTexture (TEXCOORD_0)"),
        "{warnings:?}"
    );
}

#[test]
fn what_is_not_drawn_is_one_warning_naming_it() {
    let dir = folder("unsupported");
    let extras = json!({
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
        "animations": [],
        "extensionsUsed": ["KHR_materials_clearcoat", "KHR_texture_transform"]
    });
    let path = write_two_uv_sets(&dir, [0, 0], extras);
    let scene = load_gltf(&path).unwrap_or_else(|e| panic!("{e}"));
    let named: Vec<&String> = scene
        .warnings
        .iter()
        .filter(|w| w.contains("not drawn"))
        .collect();
    assert_eq!(named.len(), 1, "{:?}", scene.warnings);
    assert!(
        named[0].contains("1 cameras")
            && named[0].contains("KHR_materials_clearcoat")
            && !named[0].contains("KHR_texture_transform")
            && !named[0].contains("animations"),
        "{named:?}"
    );
}

#[test]
fn vertex_colours_multiply_the_base_colour() {
    let dir = folder("vertex-colours");
    image::RgbaImage::from_pixel(4, 4, image::Rgba([255, 255, 255, 255]))
        .save(dir.join("white.png"))
        .unwrap();
    let (mut bin, mut views) = (Vec::new(), Vec::new());
    let accessors = quad(&mut bin, &mut views, 2);
    let colours: Vec<u8> = (0..4)
        .flat_map(|_| [0.5f32, 1.0, 0.25].into_iter().flat_map(f32::to_le_bytes))
        .collect();
    views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": colours.len()}));
    bin.extend(colours);
    let material = json!({"name": "tinted", "pbrMetallicRoughness": {
        "baseColorTexture": {"index": 0}, "baseColorFactor": [1.0, 0.5, 1.0, 1.0]}});
    let buffer = json!({"uri": "tinted.bin", "byteLength": bin.len()});
    let mut gltf = one_quad(
        material,
        json!({"uri": "white.png"}),
        buffer,
        views,
        accessors,
    );
    let view = gltf["bufferViews"].as_array().unwrap().len() - 1;
    gltf["accessors"]
        .as_array_mut()
        .unwrap()
        .push(json!({"bufferView": view, "componentType": 5126, "count": 4, "type": "VEC3"}));
    gltf["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = json!(3);
    std::fs::write(dir.join("tinted.bin"), &bin).unwrap();
    let model = dir.join("tinted.gltf");
    std::fs::write(&model, serde_json::to_string(&gltf).unwrap()).unwrap();
    let scene = xml::load_scene(&write_front_view(&dir, &model)).unwrap_or_else(|e| panic!("{e}"));
    assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
    let gpu = Gpu::open();
    let frame = render(&gpu, &scene, 64, 48);
    let i = ((24 * 64 + 32) * 4) as usize;
    let got = [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]];
    // Vertex colour (0.5, 1, 0.25) times the base colour factor (1, 0.5, 1), under ambient 1.
    let expected = [0.5, 0.5, 0.25];
    for (g, e) in got.iter().zip(expected) {
        assert!((g - e).abs() < 0.02, "{got:?}, expected {expected:?}");
    }
    drop(frame);
    gpu.finish();
}
