//! Every figure carries its own description, in every format: the lecture's figures, run
//! through the binary as PNG (the `Description` iTXt chunk), annotations (`description`),
//! SVG (`<title>` and `<desc>`, still rendered by rsvg-convert) and TikZ (a comment), each
//! equal to what `scene::describe` says of that figure, which names the figure's angles, its
//! Q (n for the Tait–Bryan figure), gimbal lock and the half turn.

mod common;
use common::{eulerlab, outside_tool, run_tool, stderr};
use eulerlab::export::batch::resolve_all;
use eulerlab::input::SceneFile;
use eulerlab::scene::build_scene;
use eulerlab::scene::describe::{Description, describe};
use std::path::Path;

const LECTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture.toml");

/// The lecture's scene file with annotations for every figure.
fn lecture_text() -> String {
    std::fs::read_to_string(LECTURE).unwrap().replacen(
        "annotations = false",
        "annotations = true",
        1,
    )
}

/// Each figure's name and what `describe` says of it.
fn expected() -> Vec<(String, Description)> {
    let file = SceneFile::parse("lecture.toml", &lecture_text()).unwrap();
    let names: Vec<String> = file.figures.iter().map(|f| f.name.clone()).collect();
    names
        .into_iter()
        .zip(resolve_all(&file))
        .map(|(name, resolved)| {
            let (_, spec) = resolved.unwrap();
            let aspect = f64::from(spec.width) / f64::from(spec.height);
            let scene = build_scene(&spec.params, aspect);
            (name, describe(&spec.params, &scene))
        })
        .collect()
}

/// Renders the lecture's figures in `format` into `dir` (the scene file written there too).
fn lecture_in(format: &str, dir: &Path) {
    let scene = dir.join("lecture.toml");
    std::fs::write(&scene, lecture_text()).unwrap();
    let out = eulerlab(&[
        "render",
        "--scene",
        scene.to_str().unwrap(),
        "--out-dir",
        dir.to_str().unwrap(),
        "--format",
        format,
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
}

/// The text of the first `<tag …>…</tag>` of an SVG, unescaped.
fn svg_element(svg: &str, tag: &str) -> String {
    let open = svg
        .find(&format!("<{tag} "))
        .unwrap_or_else(|| panic!("<{tag}>"));
    let start = open + svg[open..].find('>').unwrap() + 1;
    let end = start + svg[start..].find(&format!("</{tag}>")).unwrap();
    svg[start..end]
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

#[test]
fn each_lecture_figure_is_described_as_it_is_drawn() {
    let all = expected();
    assert_eq!(all.len(), 6);
    let angles_zyz = "φ = 30°, θ = 45°, ψ = 60°";
    for (name, d) in &all {
        let t = &d.text;
        let must: Vec<&str> = match name.as_str() {
            "figure-1-north-pole" => vec![angles_zyz, "Q = R N = (0.61, 0.35, 0.71)", "path"],
            "figure-2-euler-axis" | "zyz-decomposition" => {
                vec![angles_zyz, "Q = R N = (0.61, 0.35, 0.71)"]
            }
            "tait-bryan" => vec![
                "ZYX Tait–Bryan angles φ = 30°, θ = 45°, ψ = 60°",
                "to n = (0.61, 0.35, −0.71)",
                "the spin about n",
            ],
            "gimbal-lock" => vec![
                "φ = 30°, θ = 0°, ψ = 60°",
                "Q = R N = (0.00, 0.00, 1.00)",
                "Gimbal lock",
                "φ + ψ = 90°",
            ],
            "half-turn" => vec![
                "φ = 45°, θ = 109.5°, ψ = 135°",
                "Q = R N = (0.67, 0.67, −0.33)",
                "half turn θₖ = 180°",
            ],
            other => panic!("a new figure {other}: say what its description must name"),
        };
        for part in must {
            assert!(t.contains(part), "{name}: {part:?} in {t}");
        }
        assert_eq!(
            t.contains("Gimbal lock"),
            name == "gimbal-lock",
            "{name}: {t}"
        );
        assert_eq!(t.contains("half turn"), name == "half-turn", "{name}: {t}");
        assert_eq!(
            t.contains("Euler's axis"),
            name.starts_with("figure-2") || name == "half-turn",
            "{name}: {t}"
        );
        if name == "tait-bryan" {
            assert!(
                !t.contains('Q') && !t.contains("north pole") && !t.contains("carries N"),
                "{t}"
            );
        }
        if name == "figure-1-north-pole" {
            assert!(!t.contains("frame n, o, a") && !t.contains("spin"), "{t}");
        }
    }
}

#[test]
fn the_png_and_its_annotations_carry_the_description() {
    let dir = tempfile::tempdir().unwrap();
    lecture_in("png", dir.path());
    for (name, d) in expected() {
        let bytes = std::fs::read(dir.path().join(format!("{name}.png"))).unwrap();
        let chunks = eulerlab::export::png::read_text_chunks(&bytes).unwrap();
        let found = chunks
            .iter()
            .find(|(k, _)| k == "Description")
            .unwrap_or_else(|| panic!("{name}: a Description chunk in {chunks:?}"));
        assert_eq!(found.1, d.text, "{name}");
        let json: serde_json::Value = serde_json::from_slice(
            &std::fs::read(dir.path().join(format!("{name}.json"))).unwrap(),
        )
        .unwrap();
        assert_eq!(json["description"], d.text.as_str(), "{name}");
    }
}

#[test]
fn the_svg_has_its_title_and_desc_and_still_renders() {
    let dir = tempfile::tempdir().unwrap();
    lecture_in("svg", dir.path());
    for (name, d) in expected() {
        let svg = std::fs::read_to_string(dir.path().join(format!("{name}.svg"))).unwrap();
        let root = &svg[svg.find("<svg").unwrap()..];
        let root = &root[..root.find('>').unwrap()];
        assert!(root.contains("role=\"img\""), "{name}: {root}");
        assert!(
            root.contains("aria-labelledby=\"figure-title figure-desc\""),
            "{name}: {root}"
        );
        let after_root = svg[svg.find("<svg").unwrap()..].split_once('>').unwrap().1;
        assert!(
            after_root
                .trim_start()
                .starts_with("<title id=\"figure-title\">"),
            "{name}: the title comes first"
        );
        assert_eq!(svg_element(&svg, "title"), d.title, "{name}");
        assert_eq!(svg_element(&svg, "desc"), d.text, "{name}");
        assert!(
            svg_element(&svg, "metadata").contains("\"construction\""),
            "{name}: the provenance is kept"
        );
    }
    let Some(rsvg) = outside_tool("rsvg-convert", "librsvg2-bin") else {
        return;
    };
    for (name, _) in expected() {
        run_tool(
            rsvg,
            &[&format!("{name}.svg"), "-o", &format!("{name}.png")],
            dir.path(),
        );
        let image = image::open(dir.path().join(format!("{name}.png"))).unwrap();
        assert_eq!((image.width(), image.height()), (800, 600), "{name}");
    }
}

#[test]
fn the_tikz_file_carries_it_as_a_comment() {
    let dir = tempfile::tempdir().unwrap();
    lecture_in("tikz", dir.path());
    for (name, d) in expected() {
        let tex = std::fs::read_to_string(dir.path().join(format!("{name}.tex"))).unwrap();
        let line = format!("% Description: {}", d.text);
        assert!(
            tex.lines().take(5).any(|l| l == line),
            "{name}: {line:?} near the top of\n{}",
            &tex[..tex.len().min(2000)]
        );
    }
}

#[test]
fn an_animation_says_what_it_plays_then_describes_its_last_frame() {
    let dir = tempfile::tempdir().unwrap();
    let (png, json) = (dir.path().join("a.png"), dir.path().join("a.json"));
    let out = eulerlab(&[
        "render",
        "--zyx",
        "30,45,60",
        "--animate",
        "intrinsic",
        "--frames",
        "4",
        "-o",
        png.to_str().unwrap(),
        "--annotations",
        json.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let params = eulerlab::scene::Params::from_angles(
        eulerlab::scene::Construction::Zyx,
        [30f64, 45.0, 60.0].map(f64::to_radians),
    );
    let json: serde_json::Value = serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let text = json["description"].as_str().unwrap();
    assert!(
        text.starts_with(
            "An animation of 4 frames at 20 per second (Intrinsic: z, new y, new x). Its last frame: "
        ),
        "{text}"
    );
    let still = describe(&params, &build_scene(&params, 4.0 / 3.0));
    assert!(
        text.ends_with(&still.text),
        "{text}\n  ends with\n{}",
        still.text
    );
    let chunks = eulerlab::export::png::read_text_chunks(&std::fs::read(&png).unwrap()).unwrap();
    assert!(chunks.iter().any(|(k, v)| k == "Description" && v == text));
}
