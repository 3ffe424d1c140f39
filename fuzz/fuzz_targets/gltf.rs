//! Fuzz target `gltf`: see `tmtechs::fuzz_entry::gltf_file`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tmtechs::fuzz_entry::gltf_file(data));
