//! Fuzz target `set_assignment`: see `tmtechs::fuzz_entry::set_assignment`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tmtechs::fuzz_entry::set_assignment(data));
