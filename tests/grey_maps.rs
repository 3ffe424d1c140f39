//! Grey maps in one channel: specular and AO maps, from files or generated, upload as `R8_UNORM`
//! (a quarter of the memory of RGBA8), and the picture they draw is the one the same maps draw
//! uploaded as RGBA8.
//!
//! `tests/golden/grey-maps.png` is `tests/scenes/good/grey-maps.xml` at 96x64 as drawn on lavapipe
//! with these maps uploaded as RGBA8. `TMTECHS_BLESS=1 cargo test --test grey_maps` rewrites it
//! from the current build; only do that for a change that is meant to alter the picture.

use crate::common;

use common::{render, tmtechs, Gpu};
use std::path::Path;
use tmtechs::formats::xml;
use tmtechs::render::headless::Headless;
use tmtechs::render::info::SceneInfo;

const SCENE: &str = "tests/scenes/good/grey-maps.xml";
const GOLDEN: &str = "tests/golden/grey-maps.png";
const SIZE: (u32, u32) = (96, 64);

fn crate_path(relative: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(relative)
}

/// Whether a texture is bound as some material's specular or AO map.
fn is_grey_map(used_as: &[String]) -> bool {
    used_as
        .iter()
        .any(|u| u.ends_with(":specular") || u.ends_with(":ao"))
}

#[test]
fn specular_and_ao_maps_upload_as_one_channel() {
    let gpu = Gpu::open();
    let scene = xml::load_scene(&crate_path(SCENE)).unwrap_or_else(|e| panic!("{e}"));
    let headless = Headless::new(&gpu.device, &scene, 32, 24, false).expect("renderer");
    let info = SceneInfo::new(&scene, &headless.renderer, 0.0);
    let grey: Vec<_> = info
        .textures
        .iter()
        .filter(|t| is_grey_map(&t.used_as))
        .collect();
    // Generated tiles: AO and specular; the cheese: an AO file and a specular file.
    assert_eq!(grey.len(), 4, "{:#?}", info.textures);
    for t in grey {
        assert_eq!(t.format, "R8_UNORM", "{}", t.source);
        assert!(t.mips > 1, "{}: grey maps keep their mip chain", t.source);
        // One byte per texel plus mips is under 2 bytes per texel; RGBA8 would be at least 4.
        let texels = u64::from(t.width) * u64::from(t.height);
        assert!(
            t.bytes < 2 * texels,
            "{}: {} bytes for {texels} texels",
            t.source,
            t.bytes
        );
    }
    drop(headless);
    gpu.finish();

    // The command line's JSON says the same.
    let o = tmtechs(&["scene-info", SCENE, "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let ao = json["textures"]
        .as_array()
        .unwrap()
        .iter()
        .find(|t| {
            t["source"]
                .as_str()
                .unwrap()
                .ends_with("texture_cheese_ao.png")
        })
        .expect("the cheese AO map is listed");
    assert_eq!(ao["format"], "R8_UNORM");
}

#[test]
fn specular_and_ao_maps_draw_the_picture_they_drew_as_rgba() {
    let gpu = Gpu::open();
    let scene = xml::load_scene(&crate_path(SCENE)).unwrap_or_else(|e| panic!("{e}"));
    let frame = render(&gpu, &scene, SIZE.0, SIZE.1);
    gpu.finish();
    if std::env::var_os("TMTECHS_BLESS").is_some() {
        image::save_buffer(
            crate_path(GOLDEN),
            &frame.output,
            SIZE.0,
            SIZE.1,
            image::ColorType::Rgba8,
        )
        .unwrap();
        return;
    }
    let golden = image::open(crate_path(GOLDEN))
        .expect("the golden image")
        .into_rgba8();
    assert_eq!(golden.dimensions(), SIZE);
    let diffs: Vec<u8> = golden
        .as_raw()
        .iter()
        .zip(&frame.output)
        .map(|(a, b)| a.abs_diff(*b))
        .collect();
    let max = diffs.iter().copied().max().unwrap();
    let mean = diffs.iter().map(|&d| f64::from(d)).sum::<f64>() / diffs.len() as f64;
    eprintln!("against {GOLDEN}: max {max}, mean {mean:.4} levels");
    // An 8-bit map sampled from R8 or from RGBA8 is the same value, and lavapipe draws the golden
    // exactly (max 0) on the machine that made it. One level allows for a driver's rounding in
    // filtering and mip blits, and for llvmpipe's code, which depends on the CPU (with AVX-512 the
    // same build draws a few pixels one level off). A 10% change of either material's
    // `ao_strength`, or shininess 16 -> 17, moves pixels by 3 levels: the max catches it.
    if max > 1 || mean > 0.02 {
        let actual = frame.save("grey-maps-actual");
        let difference: Vec<u8> = diffs
            .chunks_exact(4)
            .flat_map(|d| {
                let m = d[..3].iter().copied().max().unwrap().saturating_mul(32);
                [m, m, m, 255]
            })
            .collect();
        let diff_path = actual.with_file_name("grey-maps-difference.png");
        image::save_buffer(
            &diff_path,
            &difference,
            SIZE.0,
            SIZE.1,
            image::ColorType::Rgba8,
        )
        .unwrap();
        panic!(
            "the picture changed: max {max}, mean {mean:.3} levels (actual {}, difference {})",
            actual.display(),
            diff_path.display()
        );
    }
}
