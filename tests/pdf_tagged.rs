//! The PDF figure is tagged PDF/UA-1, as poppler reads it: `pdfinfo` says it is tagged and
//! titled as the SVG is, its XMP claims PDF/UA-1, `pdfinfo -struct-text` shows one Figure
//! under the Document holding all the figure's text, and that Figure's alternate text is
//! the figure's description (what the annotations say). pdfinfo skips (saying why) where it
//! is missing, and fails then under `EULERLAB_REQUIRE_TOOLS=1`.

mod common;
use common::{eulerlab, outside_tool, pdf_string, run_tool, stderr, stdout};
use std::path::Path;

/// The figures checked: the lecture's example, a Tait–Bryan one and the gimbal lock.
const FIGURES: [(&str, &[&str]); 3] = [
    ("lecture", &["--zyz", "30,45,60"]),
    ("zyx", &["--zyx", "30,20,10"]),
    ("gimbal-lock", &["--zyz", "30,0,60", "--view", "25,55"]),
];

/// Renders `name` with `args` to `dir/NAME.pdf` (and its annotations) and to `dir/NAME.svg`;
/// the description the annotations give and the SVG's `<title>`.
fn render(dir: &Path, name: &str, args: &[&str]) -> (String, String) {
    let at = |ext: &str| dir.join(format!("{name}.{ext}")).display().to_string();
    let (pdf, json, svg) = (at("pdf"), at("json"), at("svg"));
    for out in [
        vec!["-o", &pdf, "--annotations", &json],
        vec!["-o", svg.as_str()],
    ] {
        let all: Vec<&str> = ["render"].iter().chain(args).chain(&out).copied().collect();
        let run = eulerlab(&all);
        assert!(run.status.success(), "{all:?}: {}", stderr(&run));
    }
    let annotations: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let description = annotations["description"]
        .as_str()
        .expect("the annotations' description")
        .to_string();
    let svg = std::fs::read_to_string(&svg).unwrap();
    let title = svg
        .split_once("<title id=\"figure-title\">")
        .and_then(|(_, rest)| rest.split_once("</title>"))
        .map(|(title, _)| unescape_xml(title))
        .expect("the SVG's title");
    (description, title)
}

fn unescape_xml(text: &str) -> String {
    text.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&apos;", "'")
        .replace("&amp;", "&")
}

/// The value of pdfinfo's `KEY:` line.
fn info_line<'a>(info: &'a str, key: &str) -> Option<&'a str> {
    info.lines()
        .find_map(|l| l.strip_prefix(key)?.strip_prefix(':'))
        .map(str::trim)
}

/// The alternate text of the PDF's one Figure structure element, read from the file (the
/// structure tree is not compressed; pdfinfo does not print `/Alt`).
fn figure_alt_text(pdf: &[u8]) -> String {
    let text = String::from_utf8_lossy(pdf);
    let figures: Vec<&str> = text
        .split("endobj")
        .filter(|object| object.contains("/StructElem") && object.contains("/S/Figure"))
        .collect();
    assert_eq!(figures.len(), 1, "one Figure structure element");
    let (_, alt) = figures[0].split_once("/Alt").expect("the Figure has /Alt");
    pdf_string(alt.trim_start())
}

#[test]
fn the_pdf_is_tagged_ua_with_the_description_as_the_figures_alt_text() {
    let dir = tempfile::tempdir().unwrap();
    let mut described = Vec::new();
    for (name, args) in FIGURES {
        let (description, title) = render(dir.path(), name, args);
        let pdf = std::fs::read(dir.path().join(format!("{name}.pdf"))).unwrap();
        assert_eq!(
            figure_alt_text(&pdf),
            description,
            "{name}: the Figure's /Alt"
        );
        described.push((name, description, title));
    }
    let Some(pdfinfo) = outside_tool("pdfinfo", "poppler-utils") else {
        return;
    };
    for (name, _, title) in described {
        let pdf = format!("{name}.pdf");
        let info = stdout(&run_tool(pdfinfo, &[&pdf], dir.path()));
        assert_eq!(info_line(&info, "Tagged"), Some("yes"), "{name}: {info}");
        assert_eq!(info_line(&info, "Title"), Some(title.as_str()), "{name}");
        if let Some(subtype) = info_line(&info, "PDF subtype") {
            assert!(subtype.contains("UA"), "{name}: PDF subtype {subtype}");
        }
        let meta = stdout(&run_tool(pdfinfo, &["-meta", &pdf], dir.path()));
        assert!(
            meta.contains("<pdfuaid:part>1</pdfuaid:part>"),
            "{name}: the XMP claims PDF/UA-1: {meta}"
        );
        assert!(
            meta.contains("<dc:language><rdf:Bag><rdf:li>en</rdf:li>"),
            "{name}: in English: {meta}"
        );

        // Document, the Figure under it (its attributes, then the text of its content), and
        // nothing else: every label is part of the Figure.
        let tree = stdout(&run_tool(pdfinfo, &["-struct-text", &pdf], dir.path()));
        let lines: Vec<&str> = tree.lines().collect();
        assert_eq!(lines.first(), Some(&"Document"), "{name}: {tree}");
        assert_eq!(lines.get(1), Some(&"  Figure:"), "{name}: {tree}");
        assert!(
            lines[2..].iter().all(|l| l.starts_with("    ")),
            "{name}: only the Figure's attributes and content: {tree}"
        );
        assert!(
            lines.iter().any(|l| l.trim_start().starts_with("/BBox")),
            "{name}: the Figure has its bounding box: {tree}"
        );
        let content: String = lines
            .iter()
            .filter_map(|l| l.trim().strip_prefix('"')?.strip_suffix('"'))
            .collect();
        assert!(
            ["N", "Q", "θ = ", "φ = ", "ψ = "]
                .iter()
                .all(|label| content.contains(label)),
            "{name}: the labels are the Figure's content: {tree}"
        );
        if let Some(pdftotext) = outside_tool("pdftotext", "poppler-utils") {
            let page = stdout(&run_tool(pdftotext, &[&pdf, "-"], dir.path()));
            let squeeze = |s: &str| s.chars().filter(|c| !c.is_whitespace()).collect::<String>();
            let (mut tagged, mut shown) =
                (squeeze(&content).into_bytes(), squeeze(&page).into_bytes());
            tagged.sort_unstable();
            shown.sort_unstable();
            assert_eq!(
                tagged, shown,
                "{name}: all the page's text is in the Figure"
            );
        }
    }
}
