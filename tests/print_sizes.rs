//! Vector figures sized for a page: TikZ fits the document's column (`\linewidth`, or the
//! `\eulerlabwidth` it sets), `--width` fixes the printed width of SVG, PDF and TikZ alike,
//! and TikZ colours are named by meaning so a document's own definition wins. The pdflatex
//! and pdfinfo checks skip (saying why) where the program is missing, and fail then under
//! `EULERLAB_REQUIRE_TOOLS=1`, as in CI.

mod common;
use common::{assert_bad_input, eulerlab, outside_tool, render_scene, run_tool, stderr};
use std::path::Path;

const LECTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture.toml");
/// 1 cm in TeX points (72.27 to the inch).
const TEX_PT_PER_CM: f64 = 72.27 / 2.54;

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

fn render(args: &[&str]) {
    let out = eulerlab(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
}

/// Compiles `dir/NAME.tex` (an article with tikz and amsmath, `body` its body, `preamble`
/// before `\begin{document}`) with pdflatex; returns its log.
fn compile(pdflatex: &str, dir: &Path, name: &str, preamble: &str, body: &str) -> String {
    std::fs::write(
        dir.join(format!("{name}.tex")),
        format!(
            "\\documentclass{{article}}\n\\usepackage{{tikz}}\n\\usepackage{{amsmath}}\n{preamble}\\begin{{document}}\n{body}\\end{{document}}\n"
        ),
    )
    .unwrap();
    run_tool(
        pdflatex,
        &[
            "-interaction=nonstopmode",
            "-halt-on-error",
            &format!("{name}.tex"),
        ],
        dir,
    );
    std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap()
}

/// The length in pt the log's `KEY=…pt` line gives.
fn typed_out(log: &str, key: &str) -> f64 {
    let line = log
        .lines()
        .find_map(|l| l.strip_prefix(&format!("{key}=")))
        .unwrap_or_else(|| panic!("{key} in the log"));
    line.trim_end_matches("pt").parse().unwrap()
}

/// TeX that measures `\input{FILE}` into the log as `NAME-WIDTH=…pt` and `NAME-HEIGHT=…pt`.
fn measure(file: &str, name: &str) -> String {
    format!(
        "\\sbox0{{\\input{{{file}}}}}\\typeout{{{name}-WIDTH=\\the\\wd0}}\\typeout{{{name}-HEIGHT=\\the\\ht0}}\n"
    )
}

#[test]
fn every_lecture_figure_fits_a_plain_article() {
    let Some(pdflatex) = outside_tool("pdflatex", "texlive-latex-base texlive-pictures") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    render(&[
        "render",
        "--scene",
        LECTURE,
        "--format",
        "tikz",
        "--out-dir",
        arg(dir.path()),
    ]);
    let mut figures: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| {
            let name = e.unwrap().file_name().into_string().unwrap();
            name.strip_suffix(".tex").map(str::to_string)
        })
        .collect();
    figures.sort();
    assert_eq!(figures.len(), 6, "{figures:?}");
    let body: String = figures
        .iter()
        .map(|name| format!("\\input{{{name}.tex}}\n\n"))
        .collect();
    let log = compile(pdflatex, dir.path(), "notes", "", &body);
    assert!(log.contains("Output written on notes.pdf"));
    assert!(
        !log.contains("Overfull \\hbox"),
        "the figures fit the column"
    );
}

#[test]
fn eulerlabwidth_sets_the_width_and_a_documents_colour_wins() {
    let Some(pdflatex) = outside_tool("pdflatex", "texlive-latex-base texlive-pictures") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let tex = dir.path().join("fig.tex");
    render(&["render", "--size", "800x600", "-o", arg(&tex)]);
    assert!(
        std::fs::read_to_string(&tex)
            .unwrap()
            .contains("eulerlab-theta")
    );
    let body = format!(
        "{}\\newlength\\eulerlabwidth \\setlength\\eulerlabwidth{{6cm}}\n{}\\noindent\\input{{fig.tex}}\n\\extractcolorspecs{{eulerlab-theta}}\\model\\spec\\typeout{{THETA=\\model:\\spec}}\n",
        measure("fig.tex", "COLUMN"),
        measure("fig.tex", "SIX"),
    );
    let log = compile(
        pdflatex,
        dir.path(),
        "doc",
        "\\definecolor{eulerlab-theta}{RGB}{255,0,0}\n",
        &body,
    );
    // article's column at 10pt on letter paper: 345pt.
    assert!(
        (typed_out(&log, "COLUMN-WIDTH") - 345.0).abs() < 0.5,
        "{log}"
    );
    let (w, h) = (typed_out(&log, "SIX-WIDTH"), typed_out(&log, "SIX-HEIGHT"));
    assert!((w - 6.0 * TEX_PT_PER_CM).abs() < 0.5, "6 cm wide: {w}pt");
    assert!(
        (h - w * 0.75).abs() < 0.5,
        "the height follows the aspect: {h}pt"
    );
    assert!(
        log.contains("THETA=rgb:1,0,0"),
        "the document's θ colour is kept"
    );
}

#[test]
fn width_fixes_the_printed_width_of_svg_pdf_and_tikz() {
    let dir = tempfile::tempdir().unwrap();
    let at = |name: &str| dir.path().join(name);
    render(&["render", "--width", "8cm", "-o", arg(&at("f.svg"))]);
    let svg = std::fs::read_to_string(at("f.svg")).unwrap();
    assert!(
        svg.contains("width=\"8cm\"") && svg.contains("height=\"6cm\""),
        "{}",
        &svg[..300]
    );
    assert!(svg.contains("viewBox=\"0 0 800 600\""));
    // A scene file's shared `width` applies to its figures.
    let run = render_scene(
        "width = \"80mm\"\nformat = \"svg\"\n[[figure]]\nname = \"a\"\n",
        &[],
    );
    assert!(run.output.status.success(), "{}", stderr(&run.output));
    let svg = std::fs::read_to_string(run.out_dir.join("a.svg")).unwrap();
    assert!(svg.contains("width=\"80mm\""), "{}", &svg[..300]);

    render(&["render", "--width", "8cm", "-o", arg(&at("f.pdf"))]);
    if let Some(pdfinfo) = outside_tool("pdfinfo", "poppler-utils") {
        let info = run_tool(pdfinfo, &["f.pdf"], dir.path());
        let info = String::from_utf8_lossy(&info.stdout);
        let size: Vec<f64> = info
            .lines()
            .find_map(|l| l.strip_prefix("Page size:"))
            .expect("pdfinfo gives the page size")
            .split_whitespace()
            .filter_map(|word| word.parse().ok())
            .collect();
        assert!(
            (size[0] - 226.77).abs() < 0.01 && (size[1] - 170.08).abs() < 0.01,
            "8 cm is 226.77 bp, the height 3/4 of it: {size:?}"
        );
    }
    render(&["render", "--width", "8cm", "-o", arg(&at("f.tex"))]);
    if let Some(pdflatex) = outside_tool("pdflatex", "texlive-latex-base texlive-pictures") {
        // --width wins over the document's \eulerlabwidth.
        let body = format!(
            "\\newlength\\eulerlabwidth \\setlength\\eulerlabwidth{{6cm}}\n{}",
            measure("f.tex", "EIGHT")
        );
        let log = compile(pdflatex, dir.path(), "doc", "", &body);
        let w = typed_out(&log, "EIGHT-WIDTH");
        assert!((w - 8.0 * TEX_PT_PER_CM).abs() < 0.5, "8 cm wide: {w}pt");
    }
}

#[test]
fn bad_widths_get_one_line_naming_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("f.svg");
    for width in ["0cm", "-3cm", "8furlongs", "cm", "nan"] {
        assert_bad_input(
            &["render", "-o", arg(&svg), "--width", width],
            &format!("--width: '{width}'"),
        );
    }
    assert_bad_input(
        &[
            "render",
            "-o",
            arg(&dir.path().join("f.png")),
            "--width",
            "8cm",
        ],
        "--width: a PNG has pixels, not a printed width: give --size or --scale",
    );
    assert!(!svg.exists(), "no file is written");
}
