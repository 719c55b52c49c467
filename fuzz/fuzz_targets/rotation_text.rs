//! Fuzz target: `eulerlab::probe::bytes::rotation_text` on whatever libFuzzer makes up.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| eulerlab::probe::bytes::rotation_text(data));
