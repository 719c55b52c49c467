//! Fuzz target: `eulerlab::probe::bytes::convert_args` on whatever libFuzzer makes up.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| eulerlab::probe::bytes::convert_args(data));
