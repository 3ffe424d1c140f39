//! Fuzz target `tuning`: see `tmtechs::fuzz_entry::tuning_file`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tmtechs::fuzz_entry::tuning_file(data));
