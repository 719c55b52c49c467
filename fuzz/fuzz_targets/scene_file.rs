//! Fuzz target: `eulerlab::probe::bytes::scene_file` on whatever libFuzzer makes up.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| eulerlab::probe::bytes::scene_file(data));
