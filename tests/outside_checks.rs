//! The vector figures checked by programs that did not write them: rsvg-convert renders
//! each SVG and pdftoppm each PDF at the PNG's size, N, Q and k+ land within 1.5 px of
//! their annotations there, pdftotext finds the labels, and pdflatex compiles a document
//! that `\input`s every TikZ figure. Each test skips (saying why) where its tool is
//! missing, and fails then under `EULERLAB_REQUIRE_TOOLS=1`, as in CI.

mod common;
use common::{eulerlab, outside_tool, run_tool, stderr};
use std::path::Path;

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

const LECTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture.toml");
const LECTURE_FIGURES: [&str; 6] = [
    "figure-1-north-pole",
    "figure-2-euler-axis",
    "zyz-decomposition",
    "tait-bryan",
    "gimbal-lock",
    "half-turn",
];

/// Writes the lecture's figures in `format` into `dir`.
fn lecture_in(format: &str, dir: &Path) {
    let out = eulerlab(&[
        "render",
        "--scene",
        LECTURE,
        "--out-dir",
        arg(dir),
        "--format",
        format,
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
}

/// Rasterises the first page of `dir/NAME.pdf` at 96 dpi (a pixel of the figure is 0.75 pt)
/// into `dir/OUT.png`, and loads it.
fn rasterise_pdf(pdftoppm: &str, dir: &Path, name: &str, out: &str) -> image::RgbaImage {
    let pdf = format!("{name}.pdf");
    run_tool(
        pdftoppm,
        &["-r", "96", "-png", "-singlefile", &pdf, out],
        dir,
    );
    load(&dir.join(format!("{out}.png")))
}

/// Compiles `dir/NAME.tex` with pdflatex, stopping at the first error; returns its log.
fn compile(pdflatex: &str, dir: &Path, name: &str) -> String {
    let tex = format!("{name}.tex");
    run_tool(
        pdflatex,
        &["-interaction=nonstopmode", "-halt-on-error", &tex],
        dir,
    );
    std::fs::read_to_string(dir.join(format!("{name}.log"))).unwrap()
}

fn load(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// The darkness-weighted centre of the dark pixels within `radius` of `at`.
fn dark_centroid(image: &image::RgbaImage, at: [f64; 2], radius: f64) -> Option<[f64; 2]> {
    let (mut sum, mut x, mut y) = (0.0, 0.0, 0.0);
    let r = radius.ceil() as i64;
    for dy in -r..=r {
        for dx in -r..=r {
            let (px, py) = (at[0].floor() as i64 + dx, at[1].floor() as i64 + dy);
            let (cx, cy) = (px as f64 + 0.5, py as f64 + 0.5);
            if (cx - at[0]).hypot(cy - at[1]) > radius
                || px < 0
                || py < 0
                || px >= i64::from(image.width())
                || py >= i64::from(image.height())
            {
                continue;
            }
            let p = image.get_pixel(px as u32, py as u32).0;
            let luminance = 0.3 * f64::from(p[0]) + 0.59 * f64::from(p[1]) + 0.11 * f64::from(p[2]);
            let weight = (140.0 - luminance).max(0.0);
            sum += weight;
            x += weight * cx;
            y += weight * cy;
        }
    }
    (sum > 0.0).then(|| [x / sum, y / sum])
}

/// Every lecture figure with only its markers N, Q and k± (and k's axis) shown, in
/// `format`, into `dir/markers/`; returns each figure's annotations.
fn lecture_markers(
    format: &str,
    dir: &Path,
    extra: &[&str],
) -> Vec<(&'static str, serde_json::Value)> {
    let scene = std::fs::read_to_string(LECTURE)
        .unwrap()
        .replace("annotations = false", "annotations = true");
    let scene_path = dir.join("markers.toml");
    std::fs::write(&scene_path, scene).unwrap();
    let out_dir = dir.join("markers");
    let mut args = vec![
        "render",
        "--scene",
        arg(&scene_path),
        "--out-dir",
        arg(&out_dir),
        "--format",
        format,
        "--show",
        "pole,q,euler-axis",
        "--hide",
        "",
    ];
    args.extend(extra);
    let out = eulerlab(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    LECTURE_FIGURES
        .iter()
        .map(|name| {
            let json = std::fs::read(out_dir.join(format!("{name}.json"))).unwrap();
            (*name, serde_json::from_slice(&json).unwrap())
        })
        .collect()
}

fn assert_markers_where_annotated(
    image: &image::RgbaImage,
    annotations: &serde_json::Value,
    what: &str,
) {
    assert_eq!(
        (image.width(), image.height()),
        (
            annotations["width"].as_u64().unwrap() as u32,
            annotations["height"].as_u64().unwrap() as u32
        ),
        "{what}: the PNG's size"
    );
    for point in ["N", "Q", "k+"] {
        let pixel = &annotations["points"][point]["pixel"];
        let at = [pixel[0].as_f64().unwrap(), pixel[1].as_f64().unwrap()];
        let found = dark_centroid(image, at, 8.0).unwrap_or_else(|| panic!("{what}: no {point}"));
        let off = (found[0] - at[0]).hypot(found[1] - at[1]);
        println!("{what}: {point} at {found:?}, annotated {at:?}: {off:.2} px off");
        assert!(
            off <= 1.5,
            "{what}: {point} is {off:.2} px from its annotation"
        );
    }
}

#[test]
fn svg_figures_render_in_rsvg_at_the_pngs_size_with_markers_where_annotated() {
    let Some(rsvg) = outside_tool("rsvg-convert", "librsvg2-bin") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    lecture_in("svg", dir.path());
    for name in LECTURE_FIGURES {
        run_tool(
            rsvg,
            &[&format!("{name}.svg"), "-o", &format!("{name}.png")],
            dir.path(),
        );
        let image = load(&dir.path().join(format!("{name}.png")));
        assert_eq!(image.dimensions(), (800, 600), "{name}");
    }
    for (name, annotations) in lecture_markers("svg", dir.path(), &[]) {
        let markers = dir.path().join("markers");
        run_tool(
            rsvg,
            &[&format!("{name}.svg"), "-o", &format!("{name}.png")],
            &markers,
        );
        let image = load(&markers.join(format!("{name}.png")));
        assert_markers_where_annotated(&image, &annotations, &format!("SVG {name}"));
    }
}

#[test]
fn pdf_figures_rasterise_at_the_pngs_size_and_keep_their_text() {
    let (Some(pdftoppm), Some(pdftotext)) = (
        outside_tool("pdftoppm", "poppler-utils"),
        outside_tool("pdftotext", "poppler-utils"),
    ) else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    lecture_in("pdf", dir.path());
    for name in LECTURE_FIGURES {
        let image = rasterise_pdf(pdftoppm, dir.path(), name, name);
        assert_eq!(image.dimensions(), (800, 600), "{name}");
    }
    let text = |name: &str| {
        let out = run_tool(pdftotext, &[&format!("{name}.pdf"), "-"], dir.path());
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    let figure_1 = text("figure-1-north-pole");
    for label in ["N", "Q", "x", "y", "z", "θ = 45°", "φ = 30°"] {
        assert!(
            figure_1.contains(label),
            "pdftotext finds '{label}' in {figure_1:?}"
        );
    }
    let gimbal = text("gimbal-lock");
    assert!(gimbal.contains("Gimbal lock"), "{gimbal:?}");
    for (name, annotations) in lecture_markers("pdf", dir.path(), &[]) {
        let image = rasterise_pdf(pdftoppm, &dir.path().join("markers"), name, name);
        assert_markers_where_annotated(&image, &annotations, &format!("PDF {name}"));
    }
}

#[test]
fn tikz_figures_compile_in_a_document_that_inputs_them() {
    let Some(pdflatex) = outside_tool("pdflatex", "texlive-latex-base texlive-pictures") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    lecture_in("tikz", dir.path());
    let inputs: String = LECTURE_FIGURES
        .iter()
        .map(|name| format!("\\noindent\\input{{{name}.tex}}\n\\clearpage\n"))
        .collect();
    std::fs::write(
        dir.path().join("notes.tex"),
        format!(
            "\\documentclass{{article}}\n\\usepackage[paperwidth=24cm,paperheight=20cm,margin=1cm]{{geometry}}\n\\usepackage{{tikz}}\n\\usepackage{{amsmath}}\n\\begin{{document}}\n{inputs}\\end{{document}}\n"
        ),
    )
    .unwrap();
    let log = compile(pdflatex, dir.path(), "notes");
    assert!(
        log.contains("Output written on notes.pdf (6 pages"),
        "one page a figure"
    );
    assert!(!log.contains("Overfull \\hbox"), "the figures fit the page");
    if let Some(pdftoppm) = outside_tool("pdftoppm", "poppler-utils") {
        // A standalone figure's page is the figure, so its markers land where annotated.
        for (name, annotations) in lecture_markers("tikz", dir.path(), &["--tikz-standalone"]) {
            let markers = dir.path().join("markers");
            compile(pdflatex, &markers, name);
            let image = rasterise_pdf(pdftoppm, &markers, name, name);
            assert_markers_where_annotated(&image, &annotations, &format!("TikZ {name}"));
        }
    }
}

#[test]
fn the_manuals_latex_documents_compile_with_the_figures_its_commands_make() {
    let Some(pdflatex) = outside_tool("pdflatex", "texlive-latex-base texlive-pictures") else {
        return;
    };
    let guide = common::doc("docs/guide.md");
    let section = common::section(&guide, "## Figures for LaTeX notes", "docs/guide.md");
    let dir = tempfile::tempdir().unwrap();
    for command in section
        .lines()
        .filter_map(|l| l.strip_prefix("eulerlab render "))
    {
        let args = common::shell_words(&format!("render {command}"));
        let out = common::eulerlab_in(dir.path(), &args);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    }
    let documents: Vec<&str> = section
        .split("```latex\n")
        .skip(1)
        .filter_map(|block| block.split("```").next())
        .collect();
    assert_eq!(
        documents.len(),
        2,
        "one document for the TikZ figure, one for the PDF"
    );
    for (i, document) in documents.iter().enumerate() {
        let name = format!("guide-{i}");
        std::fs::write(dir.path().join(format!("{name}.tex")), document).unwrap();
        let log = compile(pdflatex, dir.path(), &name);
        assert!(log.contains("Output written on"), "{name}");
        assert!(
            !log.contains("Overfull"),
            "{name}: the figure fits the page"
        );
    }
}
