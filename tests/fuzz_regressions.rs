//! Replays what fuzzing found (as rust-lang/regex does): every file under
//! `tests/fuzz_regressions/TARGET/` is fed to the check its fuzz target runs (`eulerlab::probe`),
//! so a crash once minimised stays fixed. The fuzz targets themselves live in `fuzz/`, a
//! workspace of its own that `cargo test` does not build.

use std::path::Path;

fn replay(target: &str, check: fn(&[u8])) -> usize {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fuzz_regressions")
        .join(target);
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            continue;
        }
        let data = std::fs::read(&path).unwrap();
        println!("{}", path.display());
        check(&data);
        count += 1;
    }
    count
}

#[test]
fn rotation_text_findings_stay_fixed() {
    assert!(replay("rotation_text", eulerlab::probe::bytes::rotation_text) > 0);
}

#[test]
fn scene_file_findings_stay_fixed() {
    assert!(replay("scene_file", eulerlab::probe::bytes::scene_file) > 0);
}

#[test]
fn convert_args_findings_stay_fixed() {
    assert!(replay("convert_args", eulerlab::probe::bytes::convert_args) > 0);
}
