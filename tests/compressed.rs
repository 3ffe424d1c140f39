//! Block-compressed textures: KTX2 and DDS files of BC1, BC3, BC4, BC5 and BC7 load wherever a
//! map can be named and render validation-clean, near the uncompressed render; maxmip on a BC4
//! height map finds the oracle's hit on the decoded heights.

use crate::common;

use common::{render, Gpu};
use std::path::{Path, PathBuf};
use tmtechs::bench::run::view_camera;
use tmtechs::bench::truth::ground_truth::MeasuredPlane;
use tmtechs::formats::block::{encode::encode, write};
use tmtechs::formats::xml;
use tmtechs::model::block::BlockCodec;
use tmtechs::model::texture::{TexelFormat, TextureData};
use tmtechs::render::headless::Headless;
use tmtechs::surface::texgen;

const SIZE: u32 = 64;

fn dir() -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("compressed");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Writes `map` as a PNG (8-bit RGBA or 16-bit grey) named `name.png`.
fn png(map: &TextureData, name: &str) -> PathBuf {
    let path = dir().join(format!("{name}.png"));
    match map.format {
        TexelFormat::R16Unorm => {
            image::ImageBuffer::<image::Luma<u16>, _>::from_raw(
                map.width,
                map.height,
                map.heights_u16().unwrap(),
            )
            .unwrap()
            .save(&path)
            .unwrap();
        }
        TexelFormat::R8Unorm => image::GrayImage::from_raw(map.width, map.height, map.data.clone())
            .unwrap()
            .save(&path)
            .unwrap(),
        _ => image::RgbaImage::from_raw(map.width, map.height, map.data.clone())
            .unwrap()
            .save(&path)
            .unwrap(),
    }
    path
}

/// Writes `map` encoded as `codec` into a `container` ("ktx2" or "dds") file.
fn block_file(map: &TextureData, codec: BlockCodec, container: &str, name: &str) -> PathBuf {
    let mips = codec != BlockCodec::Bc4 || map.format == TexelFormat::R8Unorm;
    let image = encode(map, codec, mips).unwrap();
    let srgb = map.format == TexelFormat::Rgba8Srgb;
    let bytes = match container {
        "ktx2" => write::ktx2_bytes(&image, srgb),
        _ => write::dds_bytes(&image, srgb),
    };
    let path = dir().join(format!("{name}-{}.{container}", codec.name()));
    std::fs::write(&path, bytes).unwrap();
    path
}

/// A plane under POM with these maps, seen at 50 degrees.
fn scene(colour: &Path, normal: &Path, height: &Path, ao: &Path) -> tmtechs::model::Scene {
    let text = format!(
        r#"<scene>
  <camera eye="0,1.2,1.4" target="0,0,0" fov_y="50"/>
  <light kind="directional" direction="-0.4,-1,-0.3"/>
  <material name="m" technique="pom" height_scale="0.06" normal_y="dx" colour="{}" normal="{}" height="{}"
            height_kind="height" ao="{}"/>
  <model shape="plane" material="m"/>
</scene>"#,
        colour.display(),
        normal.display(),
        height.display(),
        ao.display()
    );
    xml::parse_scene(&text, "compressed.xml", &dir()).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_codec_in_either_container_renders_validation_clean_near_the_uncompressed_render() {
    let set = texgen::by_name("bricks", SIZE).unwrap();
    let ao = set.ao.clone().expect("bricks has an AO map");
    let plain = [
        png(&set.colour, "colour"),
        png(&set.normal, "normal"),
        png(&set.height, "height"),
        png(&ao, "ao"),
    ];
    let gpu = Gpu::open();
    let reference = render(
        &gpu,
        &scene(&plain[0], &plain[1], &plain[2], &plain[3]),
        96,
        72,
    );
    let mean = reference.mean_luminance(0, 0, 96, 72);
    assert!(mean > 0.05, "the uncompressed render is lit: {mean}");
    // Each codec once as colour or normal, BC4 as the height and AO; both containers.
    let cases = [
        (BlockCodec::Bc1, BlockCodec::Bc5),
        (BlockCodec::Bc3, BlockCodec::Bc7),
        (BlockCodec::Bc7, BlockCodec::Bc1),
        (BlockCodec::Bc7, BlockCodec::Bc3),
    ];
    for container in ["ktx2", "dds"] {
        for (colour, normal) in cases {
            let files = [
                block_file(&set.colour, colour, container, "colour"),
                block_file(&set.normal, normal, container, "normal"),
                block_file(&set.height, BlockCodec::Bc4, container, "height"),
                block_file(&ao, BlockCodec::Bc4, container, "ao"),
            ];
            let frame = render(
                &gpu,
                &scene(&files[0], &files[1], &files[2], &files[3]),
                96,
                72,
            );
            let name = format!("{container}: colour {colour:?}, normal {normal:?}");
            let rmse = frame.rmse(&reference);
            eprintln!("{name}: RMSE {rmse:.4} against the uncompressed render");
            assert!(frame.all_finite(), "{name}");
            assert!(
                (frame.mean_luminance(0, 0, 96, 72) - mean).abs() < 0.1 * mean,
                "{name}: mean luminance {} against {mean}",
                frame.mean_luminance(0, 0, 96, 72)
            );
            assert!(rmse < 0.08, "{name}: RMSE {rmse}");
        }
    }
    gpu.finish();
}

#[test]
fn maxmip_on_a_bc4_height_map_finds_the_oracle_s_hit_on_the_decoded_heights() {
    let set = texgen::by_name("bricks", SIZE).unwrap();
    let height = block_file(&set.height, BlockCodec::Bc4, "ktx2", "maxmip-height");
    let mut scene = scene(&height, &height, &height, &height);
    let m = &mut scene.materials[0];
    let tmtechs::model::material::TextureSource::Files(files) = &mut m.textures else {
        unreachable!()
    };
    *files = tmtechs::model::material::TextureFiles {
        height: Some(height.clone()),
        height_kind: tmtechs::model::material::HeightKind::Height,
        ..Default::default()
    };
    scene.set_technique(tmtechs::permutation::Technique::MaxMip);
    let gpu = Gpu::open();
    let (w, h) = (96, 72);
    let max_size = gpu.device.physical.limits.max_image_dimension2_d;
    let plane = MeasuredPlane::of_scene(&scene, max_size).unwrap();
    let mut headless = Headless::new(&gpu.device, &scene, w, h, true).unwrap();
    for view in [0.0, 45.0, 70.0, 85.0] {
        let mut scene = scene.clone();
        scene.camera = view_camera(&scene.camera, view);
        let exact = plane.exact(&scene.camera, w, h);
        headless.render(&scene).unwrap();
        let uv = headless.read_uv().unwrap().unwrap();
        let (mut sum, mut over, mut compared) = (0.0f64, 0usize, 0usize);
        for (got, want) in uv.iter().zip(&exact) {
            if let (true, Some(want)) = (got[0].is_finite(), want) {
                let du = (f64::from(got[0]) - want[0]) * f64::from(SIZE);
                let dv = (f64::from(got[1]) - want[1]) * f64::from(SIZE);
                let e = du.hypot(dv);
                sum += e;
                over += usize::from(e > 1.0);
                compared += 1;
            }
        }
        let mean = sum / compared.max(1) as f64;
        eprintln!(
            "maxmip on BC4 at {view}: {compared} pixels, mean {mean:.5} texel, {over} over one"
        );
        assert!(compared > 500, "{view}: {compared} pixels");
        assert!(mean <= 0.02, "{view} degrees: mean {mean} texel");
        assert!(
            over * 2000 <= compared,
            "{view} degrees: {over} pixels over one texel"
        );
    }
    gpu.finish();
}

/// Runs the binary with the block-compressed maps' cache in `cache`.
fn tmtechs_with_cache(cache: &Path, args: &[&str]) -> std::process::Output {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_tmtechs"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .env(tmtechs::formats::block::cache::ENV, cache)
        .env(tmtechs::surface::cone_cache::ENV, "")
        .output()
        .expect("the tmtechs binary runs");
    assert!(
        out.status.success(),
        "tmtechs {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn modified(dir: &Path) -> Vec<(PathBuf, std::time::SystemTime)> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .flatten()
        .map(|e| (e.path(), e.metadata().unwrap().modified().unwrap()))
        .collect();
    files.sort();
    files
}

#[test]
fn compress_fills_the_cache_that_bc_materials_draw_from_and_writes_the_files_asked_for() {
    let cache = dir().join("cli-cache");
    let out = dir().join("cli-out");
    let _ = std::fs::remove_dir_all(&cache);
    let _ = std::fs::remove_dir_all(&out);
    let set = [
        "--set",
        "material.textures=bricks",
        "--set",
        "material.texture_size=64",
    ];
    let mut args = vec!["compress"];
    args.extend(set);
    args.extend(["--out", out.to_str().unwrap()]);
    let run = tmtechs_with_cache(&cache, &args);
    let text = String::from_utf8_lossy(&run.stdout);
    // bricks: colour, normal, height, specular and AO.
    assert!(
        text.contains("5 maps:") && text.contains("block-compressed"),
        "{text}"
    );
    for (role, codec) in [
        ("colour", "BC7"),
        ("normal", "BC5"),
        ("height", "BC4"),
        ("ao", "BC4"),
        ("specular", "BC4"),
    ] {
        assert!(
            text.lines().any(|l| l.contains(role) && l.contains(codec)),
            "{role} as {codec}: {text}"
        );
    }
    let written = modified(&out);
    assert_eq!(written.len(), 5, "{written:?}");
    for (path, _) in &written {
        let bytes = std::fs::read(path).unwrap();
        let image = tmtechs::formats::block::parse(&bytes).unwrap();
        assert_eq!((image.width, image.height), (64, 64), "{}", path.display());
    }
    let cached = modified(&cache);
    assert_eq!(cached.len(), 5);
    // A BC material draws from the cache: nothing is encoded (written) again.
    let picture = dir().join("cli-bc.png");
    let mut args = vec![
        "--validate",
        "render",
        "--technique",
        "pom",
        "--size",
        "64x48",
    ];
    args.extend(set);
    args.extend(["--set", "material.texture_compression=bc"]);
    args.extend(["--out", picture.to_str().unwrap()]);
    tmtechs_with_cache(&cache, &args);
    assert_eq!(modified(&cache), cached, "the cache is read, not written");
    assert!(picture.exists());
}

#[test]
fn a_gltf_texture_draws_its_msft_texture_dds_image_and_an_embedded_ktx2_one() {
    use common::gltf::{ambient_scene, one_quad, quad};
    use serde_json::json;
    let dir = dir().join("gltf");
    std::fs::create_dir_all(&dir).unwrap();
    let solid = |rgba: [u8; 4]| TextureData::rgba8(8, 8, rgba.repeat(64), true, "solid");
    image::RgbaImage::from_pixel(8, 8, image::Rgba([255, 0, 0, 255]))
        .save(dir.join("red.png"))
        .unwrap();
    let green = encode(&solid([0, 255, 0, 255]), BlockCodec::Bc1, true).unwrap();
    std::fs::write(dir.join("green.dds"), write::dds_bytes(&green, true)).unwrap();
    let blue = encode(&solid([0, 0, 255, 255]), BlockCodec::Bc7, true).unwrap();
    let blue = write::ktx2_bytes(&blue, true);
    let gpu = Gpu::open();
    let centre = |embedded: bool| {
        let (mut bin, mut views) = (Vec::new(), Vec::new());
        let accessors = quad(&mut bin, &mut views, 2);
        let mut image = json!({"uri": "green.dds"});
        if embedded {
            while bin.len() % 4 != 0 {
                bin.push(0);
            }
            views.push(json!({"buffer": 0, "byteOffset": bin.len(), "byteLength": blue.len()}));
            bin.extend(&blue);
            image = json!({"bufferView": views.len() - 1, "mimeType": "image/ktx2"});
        }
        std::fs::write(dir.join("quad.bin"), &bin).unwrap();
        let material = json!({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}});
        let buffer = json!({"uri": "quad.bin", "byteLength": bin.len()});
        let mut gltf = one_quad(
            material,
            json!({"uri": "red.png"}),
            buffer,
            views,
            accessors,
        );
        gltf["images"].as_array_mut().unwrap().push(image);
        gltf["textures"][0]["extensions"] = json!({"MSFT_texture_dds": {"source": 1}});
        gltf["extensionsUsed"] = json!(["MSFT_texture_dds"]);
        let model = dir.join("quad.gltf");
        std::fs::write(&model, serde_json::to_string(&gltf).unwrap()).unwrap();
        let text = ambient_scene(&model, None);
        let scene = xml::parse_scene(&text, "dds.xml", &dir).unwrap_or_else(|e| panic!("{e}"));
        assert!(scene.warnings.is_empty(), "{:?}", scene.warnings);
        let frame = render(&gpu, &scene, 64, 48);
        let i = ((24 * 64 + 32) * 4) as usize;
        [frame.hdr[i], frame.hdr[i + 1], frame.hdr[i + 2]]
    };
    let from_file = centre(false);
    assert!(
        from_file[1] > 0.9 && from_file[0] < 0.05,
        "the DDS image's green: {from_file:?}"
    );
    let embedded = centre(true);
    assert!(
        embedded[2] > 0.9 && embedded[0] < 0.05,
        "the embedded KTX2's blue: {embedded:?}"
    );
    gpu.finish();
}
