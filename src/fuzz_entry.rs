//! The loaders as fuzz targets see them: one function per loader that takes any bytes, runs the
//! loader the way the command line does (up to building the plan, without a device), and returns.
//! A loader must answer every input with a value or an error; a panic, a hang or an allocation
//! beyond the limits is a bug. The `cargo fuzz` targets in `fuzz/` call these, and
//! `tests/fuzz_regressions.rs` replays every input kept in `tests/fuzz/TARGET/` through them on
//! stable Rust, so CI guards what the fuzzer found without nightly.

use crate::formats::image::{load_height_from_alpha, load_map, MapKind};
use crate::formats::tuning_file::TuningFile;
use crate::formats::{gltf, obj, overrides, presets, xml};
use crate::render::plan::Plan;
use std::path::{Path, PathBuf};

/// A loader as a fuzz target sees it: any bytes in, nothing out.
pub type Entry = fn(&[u8]);

/// The fuzz targets, by name (`fuzz/fuzz_targets/NAME.rs`, `tests/fuzz/NAME/`).
pub const TARGETS: [(&str, Entry); 7] = [
    ("scene_xml", scene_xml),
    ("obj", obj_mtl),
    ("texture", texture),
    ("block_texture", block_texture),
    ("set_assignment", set_assignment),
    ("gltf", gltf_file),
    ("tuning", tuning_file),
];

/// The largest image side the texture target accepts (a real device's limit is of this order).
const MAX_SIZE: u32 = 16384;

/// A folder of this process's own for the files a target writes.
fn scratch() -> PathBuf {
    let dir = std::env::temp_dir().join(format!("tmtechs-fuzz-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&dir);
    dir
}

/// Scene XML, read as `render --scene` reads it (relative paths from `tests/scenes/good`, whose
/// real map and OBJ files they may name), then planned.
pub fn scene_xml(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes/good");
    if let Ok(scene) = xml::parse_scene(&text, "fuzz.xml", &base) {
        if scene.check().is_ok() {
            let _ = Plan::new(&scene, false);
        }
    }
}

/// An OBJ file and the MTL file it may name (`mtllib m.mtl`): the first byte splits the input.
pub fn obj_mtl(data: &[u8]) {
    let Some((&split, rest)) = data.split_first() else {
        return;
    };
    let at = (split as usize * rest.len()) / 255;
    let (obj_text, mtl_text) = rest.split_at(at.min(rest.len()));
    let dir = scratch();
    let obj_path = dir.join("m.obj");
    if std::fs::write(&obj_path, obj_text).is_err()
        || std::fs::write(dir.join("m.mtl"), mtl_text).is_err()
    {
        return;
    }
    let _ = obj::load_obj(&obj_path);
}

/// Any bytes as an image file: the first byte picks the extension (PNG, JPEG, TGA, BMP, EXR, WebP)
/// and how it is read (colour, normal, height, depth, grey data, or the height in a packed map's alpha).
pub fn texture(data: &[u8]) {
    let Some((&pick, bytes)) = data.split_first() else {
        return;
    };
    const EXTENSIONS: [&str; 6] = ["png", "jpg", "tga", "bmp", "exr", "webp"];
    let ext = EXTENSIONS[pick as usize % EXTENSIONS.len()];
    let path = scratch().join(format!("t.{ext}"));
    if std::fs::write(&path, bytes).is_err() {
        return;
    }
    match (pick as usize / EXTENSIONS.len()) % 7 {
        0 => drop(load_map(&path, MapKind::Colour, MAX_SIZE)),
        1 => drop(load_map(&path, MapKind::Normal, MAX_SIZE)),
        2 => drop(load_map(&path, MapKind::Height, MAX_SIZE)),
        3 => drop(load_map(&path, MapKind::Depth, MAX_SIZE)),
        4 => drop(load_map(&path, MapKind::Linear, MAX_SIZE)),
        5 => drop(load_map(&path, MapKind::Data, MAX_SIZE)),
        _ => drop(load_height_from_alpha(&path, MAX_SIZE)),
    }
}

/// Any bytes as a block-compressed file: the first byte picks the container's extension (KTX2 or
/// DDS; content decides) and how it is read (each map kind, a packed height, an alpha mask).
pub fn block_texture(data: &[u8]) {
    let Some((&pick, bytes)) = data.split_first() else {
        return;
    };
    let ext = if pick % 2 == 0 { "ktx2" } else { "dds" };
    let path = scratch().join(format!("b.{ext}"));
    if std::fs::write(&path, bytes).is_err() {
        return;
    }
    let _ = crate::formats::image::dimensions(&path);
    match (pick as usize / 2) % 8 {
        0 => drop(load_map(&path, MapKind::Colour, MAX_SIZE)),
        1 => drop(load_map(&path, MapKind::Normal, MAX_SIZE)),
        2 => drop(load_map(&path, MapKind::Height, MAX_SIZE).map(|t| t.heights())),
        3 => drop(load_map(&path, MapKind::Depth, MAX_SIZE)),
        4 => drop(load_map(&path, MapKind::Linear, MAX_SIZE)),
        5 => drop(load_map(&path, MapKind::Data, MAX_SIZE)),
        6 => drop(crate::formats::image::load_mask(&path, MAX_SIZE)),
        _ => drop(load_height_from_alpha(&path, MAX_SIZE)),
    }
}

/// `--set KEY=VALUE` assignments, one per line, applied in order to the default preset as the
/// command line does, then the scene checked and planned.
pub fn set_assignment(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    let Some(mut scene) = presets::by_name("default") else {
        return;
    };
    for line in text.lines().take(64) {
        if overrides::apply(&mut scene, line).is_err() {
            return;
        }
    }
    if scene.check().is_ok() {
        let _ = Plan::new(&scene, false);
    }
}

/// Any bytes as a glTF file: `.glb` when they start with the binary magic, else `.gltf`.
pub fn gltf_file(data: &[u8]) {
    let ext = if data.starts_with(b"glTF") {
        "glb"
    } else {
        "gltf"
    };
    let path = scratch().join(format!("g.{ext}"));
    if std::fs::write(&path, data).is_ok() {
        let _ = gltf::load_gltf(&path);
    }
}

/// Any bytes as a tuning file, parsed and checked as `auto` reads it, then every tuning's choice
/// under a budget packed as the uniform block takes it.
pub fn tuning_file(data: &[u8]) {
    let Ok(file) = TuningFile::parse(&String::from_utf8_lossy(data)) else {
        return;
    };
    let budget = crate::model::tuning::Budget {
        mean_texels: 0.1,
        max_over: Some(0.01),
    };
    for tuning in file.tunings {
        let _ = std::sync::Arc::new(tuning).auto_bands(&budget).uniforms();
    }
}
