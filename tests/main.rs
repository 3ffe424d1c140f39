//! The integration tests, as one test binary: each test binary links its own copy of the library
//! with every SPIR-V module (`tmtechs::shaders`), so one binary instead of one per file keeps the
//! build's link steps and disk use to one. `memory.rs` and `viewer.rs` measure their own process's
//! memory and stay binaries of their own (Cargo.toml).

mod common;

mod auto;
mod bench;
mod big_maps;
mod blend;
mod cli;
mod compressed;
mod conventions;
mod cost;
mod depth_offset;
mod docs;
mod foundation;
mod fuzz_regressions;
mod gltf;
mod gltf_samples;
mod grey_maps;
mod layers;
mod lod_fade;
mod malformed;
mod masks;
mod maxmip;
mod orientation;
mod permutations;
mod preset_pictures;
mod scene_bench;
mod scene_info;
mod scenes;
mod shader_build;
mod shading;
mod silhouette;
mod stability;
mod techniques;
mod temporal;
mod tessellation;
mod texel_layers;
mod tuner;

/// Every file of `tests/` is built: a module here, or a test target of its own in Cargo.toml
/// (with `autotests = false` Cargo builds no file it is not told of, so a new file left out of
/// both would never run).
#[test]
fn every_file_of_tests_is_a_module_here_or_a_target_of_its_own() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let here = std::fs::read_to_string(root.join("tests/main.rs")).unwrap();
    let manifest = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    let mut left_out = Vec::new();
    for entry in std::fs::read_dir(root.join("tests")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "rs") {
            continue;
        }
        let stem = path.file_stem().unwrap().to_string_lossy().into_owned();
        let module = here.contains(&format!("\nmod {stem};\n"));
        let target = manifest.contains(&format!("path = \"tests/{stem}.rs\""));
        if !module && !target {
            left_out.push(stem);
        }
    }
    assert!(
        left_out.is_empty(),
        "tests/{{{}}}.rs: neither a module of tests/main.rs nor a [[test]] of Cargo.toml",
        left_out.join(",")
    );
}
