//! Helpers shared by the integration tests that run the `eulerlab` binary.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs `eulerlab` with these arguments.
pub fn eulerlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args(args)
        .output()
        .expect("the eulerlab binary runs")
}

pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Asserts that a run failed as bad input must: status 2, exactly one line on stderr that
/// contains `needle`, nothing on stdout, no panic.
pub fn assert_bad_input(args: &[&str], needle: &str) {
    let out = eulerlab(args);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
    assert_eq!(err.lines().count(), 1, "{args:?}: one line, got {err:?}");
    assert!(err.contains(needle), "{args:?}: {err:?} lacks {needle:?}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

/// Splits a command line as a POSIX shell would (quotes included).
pub fn shell_words(line: &str) -> Vec<String> {
    shlex::split(line).unwrap_or_else(|| panic!("not a shell command line: {line}"))
}

/// The `$ eulerlab …` commands of the README's `console` blocks, with the output shown
/// after each.
pub fn readme_examples() -> Vec<(Vec<String>, String)> {
    let readme = include_str!("../../README.md");
    let mut examples = Vec::new();
    let mut in_console = false;
    for line in readme.lines() {
        if line.starts_with("```console") {
            in_console = true;
        } else if line.starts_with("```") {
            in_console = false;
        } else if in_console {
            if let Some(command) = line.strip_prefix("$ eulerlab ") {
                examples.push((shell_words(command), String::new()));
            } else if let Some((_, expected)) = examples.last_mut() {
                expected.push_str(line);
                expected.push('\n');
            }
        }
    }
    examples
}

/// An outside program the test checks its output with (rsvg-convert, pdflatex, …): its
/// name when it is on the PATH. When it is missing the test says why and skips, unless
/// `EULERLAB_REQUIRE_TOOLS=1` (as CI sets it), where a missing tool fails the test.
pub fn outside_tool(name: &str, package: &str) -> Option<&'static str> {
    let found = std::process::Command::new("sh")
        .args(["-c", &format!("command -v {name}")])
        .output()
        .is_ok_and(|o| o.status.success());
    if found {
        return Some(Box::leak(name.to_string().into_boxed_str()));
    }
    let required = std::env::var("EULERLAB_REQUIRE_TOOLS").is_ok_and(|v| v == "1");
    assert!(
        !required,
        "{name} is missing (apt-get install {package}) and EULERLAB_REQUIRE_TOOLS=1"
    );
    println!("skipped: {name} is missing (apt-get install {package})");
    None
}

/// Runs an outside program and asserts that it succeeded.
pub fn run_tool(program: &str, args: &[&str], dir: &std::path::Path) -> Output {
    let out = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("{program} runs: {e}"));
    assert!(
        out.status.success(),
        "{program} {args:?} failed: {}{}",
        stdout(&out),
        stderr(&out)
    );
    out
}

/// A scene file's figures rendered into a fresh folder: `scene.toml` holding `text`, the
/// figures in `out/`, with these environment variables set.
pub struct SceneRun {
    pub dir: tempfile::TempDir,
    pub out_dir: std::path::PathBuf,
    pub output: Output,
}

pub fn render_scene(text: &str, envs: &[(&str, &str)]) -> SceneRun {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let out_dir = dir.path().join("out");
    let output = Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args(["render", "--scene"])
        .arg(&scene)
        .arg("--out-dir")
        .arg(&out_dir)
        .envs(envs.iter().copied())
        .output()
        .expect("the eulerlab binary runs");
    SceneRun {
        dir,
        out_dir,
        output,
    }
}

/// Runs `eulerlab` with these arguments in `dir`.
pub fn eulerlab_in(dir: &std::path::Path, args: &[String]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the eulerlab binary runs")
}

/// The parameters a PNG (or APNG) carries in its `eulerlab:params` chunk.
pub fn png_params(path: &std::path::Path) -> serde_json::Value {
    let bytes = std::fs::read(path).unwrap();
    let chunks = eulerlab::export::png::read_text_chunks(&bytes).unwrap();
    let (_, params) = chunks
        .iter()
        .find(|(k, _)| k == "eulerlab:params")
        .expect("an eulerlab:params chunk");
    serde_json::from_str(params).unwrap()
}
