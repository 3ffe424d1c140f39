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
