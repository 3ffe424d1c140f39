//! Fuzz target `texture`: see `tmtechs::fuzz_entry::texture`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tmtechs::fuzz_entry::texture(data));
