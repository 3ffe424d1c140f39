//! Fuzz target `scene_xml`: see `tmtechs::fuzz_entry::scene_xml`.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| tmtechs::fuzz_entry::scene_xml(data));
