//! Fuzz target `obj`: see `tmtechs::fuzz_entry::obj_mtl`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tmtechs::fuzz_entry::obj_mtl(data));
