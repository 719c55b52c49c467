//! `eulerlab render` to SVG, PDF and TikZ as a user runs it, on a machine with no GPU
//! adapter at all; the format from the extension or `--format`; scene files with formats;
//! and every bad input of the new flags with one line, status 2 and no file left.

mod common;
use common::{assert_bad_input, eulerlab, stderr};
use std::path::Path;
use std::process::Command;

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// `eulerlab` where wgpu finds no adapter: only the Metal backend, which Linux lacks.
fn eulerlab_without_gpu(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args(args)
        .env("WGPU_BACKEND", "metal")
        .output()
        .expect("the eulerlab binary runs")
}

#[test]
fn vector_figures_need_no_gpu_adapter() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["fig.svg", "fig.pdf", "fig.tex"] {
        let path = dir.path().join(name);
        let json = dir.path().join(format!("{name}.json"));
        let out = eulerlab_without_gpu(&["render", "-o", arg(&path), "--annotations", arg(&json)]);
        assert!(out.status.success(), "{name}: {}", stderr(&out));
        assert!(std::fs::metadata(&path).unwrap().len() > 1000, "{name}");
        let annotations: serde_json::Value =
            serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
        assert_eq!(annotations["width"], 800);
        assert!(annotations["points"]["Q"]["pixel"][0].as_f64().unwrap() > 0.0);
    }
    // The same machine cannot render a PNG, and says so.
    let png = dir.path().join("fig.png");
    let out = eulerlab_without_gpu(&["render", "-o", arg(&png)]);
    assert_eq!(out.status.code(), Some(1));
    assert!(!png.exists());
}

#[test]
fn each_format_is_what_it_claims() {
    let dir = tempfile::tempdir().unwrap();
    let at = |name: &str| dir.path().join(name);
    let run = |args: &[&str]| {
        let out = eulerlab(args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    };
    run(&["render", "--zyx", "10,20,30", "-o", arg(&at("a.svg"))]);
    let svg = std::fs::read_to_string(at("a.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("xmlns=\"http://www.w3.org/2000/svg\""));
    assert!(
        svg.contains("\"zyx\":\"10,20,30\""),
        "provenance in <metadata>"
    );
    run(&["render", "-o", arg(&at("a.pdf")), "--scale", "2"]);
    let pdf = std::fs::read(at("a.pdf")).unwrap();
    assert!(pdf.starts_with(b"%PDF-"));
    // 800x600 at scale 2 is 1600x1200 pixels, 1200x900 pt.
    assert!(String::from_utf8_lossy(&pdf).contains("/MediaBox[0 0 1200 900]"));
    run(&["render", "-o", arg(&at("a.tex"))]);
    let tex = std::fs::read_to_string(at("a.tex")).unwrap();
    assert!(tex.contains("\\begin{tikzpicture}") && !tex.contains("\\documentclass"));
    run(&["render", "-o", arg(&at("b.tex")), "--tikz-standalone"]);
    let tex = std::fs::read_to_string(at("b.tex")).unwrap();
    assert!(
        tex.contains("\\documentclass[tikz,border=0pt]{standalone}")
            && tex.contains("\\end{document}")
    );
    // --format wins over the extension.
    run(&["render", "-o", arg(&at("c.out")), "--format", "svg"]);
    assert!(
        std::fs::read_to_string(at("c.out"))
            .unwrap()
            .starts_with("<svg")
    );
}

#[test]
fn scene_files_take_formats_at_the_top_and_per_figure() {
    let no_gpu = [("WGPU_BACKEND", "metal")];
    let run = common::render_scene(
        "size = \"200x150\"\nformat = \"svg\"\n\n[[figure]]\nname = \"a\"\n\n[[figure]]\nname = \"b\"\nformat = \"tikz\"\nannotations = true\n\n[[figure]]\nname = \"c\"\nformat = \"pdf\"\n",
        &no_gpu,
    );
    assert!(run.output.status.success(), "{}", stderr(&run.output));
    let mut names: Vec<String> = std::fs::read_dir(&run.out_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["a.svg", "b.json", "b.tex", "c.pdf"]);
    // A bad format in one figure is reported with its line; the rest are written.
    let run = common::render_scene(
        "[[figure]]\nname = \"good\"\nformat = \"svg\"\n\n[[figure]]\nname = \"bad\"\nformat = \"jpeg\"\n",
        &no_gpu,
    );
    assert_eq!(run.output.status.code(), Some(1));
    let err = stderr(&run.output);
    assert!(
        err.contains("figure 'bad' (line 5): format: unknown format 'jpeg'"),
        "{err}"
    );
    assert!(run.out_dir.join("good.svg").exists());
}

#[test]
fn bad_formats_and_animation_flags_are_one_line_and_leave_no_file() {
    let dir = tempfile::tempdir().unwrap();
    // Each case's output file is named relative to `dir` (or is absolute).
    let cases: [(&[&str], &str); 19] = [
        (
            &["-o", "f.jpg"],
            "-o: unknown extension '.jpg' (known: .png, .svg, .pdf, .tex, .gif",
        ),
        (&["-o", "f"], "has no extension"),
        (
            &["-o", "f.png", "--format", "bmp"],
            "--format: unknown format 'bmp' (known: png, svg, pdf, tikz, gif)",
        ),
        (
            &["-o", "f.svg", "--animate", "construction"],
            "--animate: an animation is written as PNG (APNG) or GIF, not svg",
        ),
        (&["-o", "f.tex", "--animate", "euler-turn"], "not tikz"),
        (
            &["-o", "f.png", "--animate", "twirl"],
            "--animate: unknown animation 'twirl'",
        ),
        (
            &["-o", "f.png", "--animate", "construction", "--frames", "0"],
            "--frames: 0 is out of range: give 1 to 1000",
        ),
        (
            &[
                "-o",
                "f.gif",
                "--animate",
                "construction",
                "--frames",
                "1001",
            ],
            "--frames: 1001 is out of range",
        ),
        (
            &["-o", "f.gif", "--animate", "construction", "--fps", "0"],
            "--fps: 0 is out of range: give 1 to 60",
        ),
        (
            &["-o", "f.gif", "--animate", "construction", "--fps", "61"],
            "--fps: 61 is out of range",
        ),
        (
            &["-o", "f.png", "--frames", "10"],
            "--frames: goes with --animate",
        ),
        (
            &["-o", "f.gif", "--animate", "construction", "--hold", "-1"],
            "--hold: -1 is out of range: give 0 to 60 seconds",
        ),
        (
            &["-o", "f.gif", "--animate", "construction", "--hold", "nan"],
            "--hold",
        ),
        (
            &["-o", "f.gif", "--animate", "construction", "--loops", "-2"],
            "--loops: -2 is out of range: give 1 to 1000, or 0 for ever",
        ),
        (
            &["-o", "f.png", "--loops", "2"],
            "--loops: goes with --animate",
        ),
        (
            &["-o", "f.png", "--hold", "1"],
            "--hold: goes with --animate",
        ),
        (&["-o", "f.png", "--frames", "ten"], "--frames"),
        (
            &["-o", "f.svg", "--tikz-standalone"],
            "--tikz-standalone: only TikZ output",
        ),
        (
            &["-o", "/nonexistent-dir/f.tex"],
            "cannot write '/nonexistent-dir/f.tex'",
        ),
    ];
    for (args, needle) in cases {
        let out = dir.path().join(args[1]).to_string_lossy().into_owned();
        let mut all = vec!["render", "-o", &out];
        all.extend(&args[2..]);
        assert_bad_input(&all, needle);
    }
    // --frames-dir: with --animate only, PNG only, and not beside -o.
    let frames = dir.path().join("frames").to_string_lossy().into_owned();
    for (args, needle) in [
        (
            vec!["render", "--frames-dir", &frames],
            "--frames-dir: goes with --animate",
        ),
        (
            vec![
                "render",
                "--animate",
                "construction",
                "--format",
                "svg",
                "--frames-dir",
                &frames,
            ],
            "the frames are PNG",
        ),
        (
            vec![
                "render",
                "--animate",
                "construction",
                "-o",
                "a.png",
                "--frames-dir",
                &frames,
            ],
            "--frames-dir",
        ),
    ] {
        assert_bad_input(&args, needle);
    }
    assert!(
        !dir.path().join("frames/animation.tex").exists(),
        "nothing written"
    );
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "no file left"
    );
}
