//! Fuzz target `block_texture`: see `tmtechs::fuzz_entry::block_texture`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tmtechs::fuzz_entry::block_texture(data));
