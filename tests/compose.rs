//! `eulerlab render --compose A --then B` ("Order matters"): the figure's two products B·A
//! ("A then B" about the fixed axes, the frame n, o, a) and A·B (the ghost n′, o′, a′) checked
//! against the direct matrix products and against `eulerlab convert`'s readouts of each, the
//! captions naming both products' axis and angle, and bad input with one line and status 2.

mod common;
use common::{assert_bad_input, eulerlab, stderr, stdout};
use glam::{DMat3, DVec3};

/// A rotation as `convert` takes it (flag, value) and as the SPEC `--compose` takes.
const ROTATIONS: [(&str, &str, &str); 5] = [
    ("--axis-angle", "0,0,1,90", "axis-angle:0,0,1,90"),
    ("--axis-angle", "0,1,0,90", "axis-angle:0,1,0,90"),
    ("--zyz", "30,45,60", "ZYZ:30,45,60"),
    (
        "--quaternion",
        "0.5,0.5,0.5,0.5",
        "quaternion:0.5,0.5,0.5,0.5",
    ),
    ("--axis-angle", "1,-2,0.5,-140", "axis-angle:1,-2,0.5,-140"),
];

fn json_of(args: &[&str]) -> serde_json::Value {
    let out = eulerlab(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    serde_json::from_str(&stdout(&out)).expect("one JSON object")
}

fn matrix_from_rows(value: &serde_json::Value) -> DMat3 {
    let rows: [[f64; 3]; 3] = serde_json::from_value(value.clone()).expect("a 3×3 matrix");
    DMat3::from_cols_array_2d(&rows).transpose()
}

/// `convert`'s JSON of the rotation given by `flag value`.
fn convert(flag: &str, value: &str) -> serde_json::Value {
    json_of(&["convert", flag, value, "--json"])
}

fn rows_text(m: &DMat3) -> String {
    let rows = m.transpose().to_cols_array_2d();
    rows.iter()
        .map(|r| r.map(|v| format!("{v:?}")).join(" "))
        .collect::<Vec<_>>()
        .join(";")
}

fn max_difference(a: &DMat3, b: &DMat3) -> f64 {
    (*a - *b)
        .to_cols_array()
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()))
}

/// "(0.577, −0.577, 0.577)" as convert would print it to three decimals.
fn vector_text(v: [f64; 3]) -> String {
    let part = |c: f64| {
        let text = format!("{c:.3}");
        let zero = text
            .trim_start_matches('-')
            .bytes()
            .all(|b| b == b'0' || b == b'.');
        let text = if zero {
            text.trim_start_matches('-').to_string()
        } else {
            text
        };
        text.replace('-', "−")
    };
    format!("({}, {}, {})", part(v[0]), part(v[1]), part(v[2]))
}

struct Figure {
    params: serde_json::Value,
    annotations: serde_json::Value,
}

fn render(a: &str, b: &str) -> Figure {
    let dir = tempfile::tempdir().unwrap();
    let (png, json) = (dir.path().join("c.png"), dir.path().join("c.json"));
    let out = eulerlab(&[
        "render",
        "--compose",
        a,
        "--then",
        b,
        "--size",
        "480x360",
        "-o",
        png.to_str().unwrap(),
        "--annotations",
        json.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{a} then {b}: {}", stderr(&out));
    let image = image::open(&png).expect("a PNG");
    assert_eq!((image.width(), image.height()), (480, 360));
    Figure {
        params: common::png_params(&png),
        annotations: serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap(),
    }
}

fn captions(figure: &Figure) -> String {
    figure.annotations["labels"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["kind"] == "caption")
        .map(|t| t["text"].as_str().unwrap())
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn both_products_match_the_matrix_products_and_convert() {
    for (i, j) in [(0, 1), (1, 0), (2, 3), (3, 4), (4, 2)] {
        let (a, b) = (ROTATIONS[i], ROTATIONS[j]);
        let ma = matrix_from_rows(&convert(a.0, a.1)["matrix"]);
        let mb = matrix_from_rows(&convert(b.0, b.1)["matrix"]);
        let figure = render(a.2, b.2);
        // The figure's rotation, n, o, a, is B·A: A then B about the fixed axes.
        let rotation = matrix_from_rows(&figure.params["rotation"]);
        assert!(
            max_difference(&rotation, &(mb * ma)) < 1e-12,
            "{} then {}: {rotation:?}",
            a.2,
            b.2
        );
        // The ghost n′, o′, a′ is A·B's columns.
        let ab = ma * mb;
        for (name, column) in [("n′", ab.x_axis), ("o′", ab.y_axis), ("a′", ab.z_axis)] {
            let world: [f64; 3] =
                serde_json::from_value(figure.annotations["points"][name]["world"].clone())
                    .unwrap_or_else(|_| panic!("{name} is a named point"));
            let direction = DVec3::from_array(world).normalize();
            assert!((direction - column).length() < 1e-12, "{name}");
        }
        // Each product's readout by convert, and the captions saying its axis and angle.
        let text = captions(&figure);
        for (product, name) in [(mb * ma, "BA"), (ab, "AB")] {
            let readout = json_of(&["convert", "--matrix", &rows_text(&product), "--json"]);
            let converted = matrix_from_rows(&readout["matrix"]);
            assert!(max_difference(&converted, &product) < 1e-12, "{name}");
            let axis_angle = &readout["axis_angle"];
            let angle = axis_angle["angle"].as_f64().unwrap();
            let axis: [f64; 3] = serde_json::from_value(axis_angle["axis"].clone()).unwrap();
            let angle_text = eulerlab::shown::degrees_label(angle.to_radians());
            let said = format!("θₖ = {angle_text} about k = {}", vector_text(axis));
            assert!(text.contains(&format!("{name} (")), "{name}: {text}");
            assert!(
                text.contains(&said),
                "{} then {}: {name} should say {said:?}: {text}",
                a.2,
                b.2
            );
        }
        assert!(text.contains("A then B about the fixed x, y, z"), "{text}");
        assert!(
            text.contains("A then B about the moving axes is AB"),
            "{text}"
        );
    }
}

#[test]
fn the_quarter_turns_do_not_commute() {
    let figure = render("axis-angle:0,0,1,90", "axis-angle:0,1,0,90");
    let text = captions(&figure);
    assert!(
        text.contains("θₖ = 120° about k = (0.577, 0.577, 0.577)"),
        "{text}"
    );
    assert!(
        text.contains("θₖ = 120° about k = (−0.577, 0.577, 0.577)"),
        "{text}"
    );
    assert!(text.contains("AB ≠ BA"), "{text}");
    let shown = figure.params["show"].as_str().unwrap();
    assert_eq!(shown, "sphere,grid,axes,frame,labels");
    let labels: Vec<&str> = figure.annotations["labels"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["kind"] == "label")
        .map(|t| t["text"].as_str().unwrap())
        .collect();
    for name in ["n′", "o′", "a′"] {
        assert!(labels.contains(&name), "{name} in {labels:?}");
    }
    let same = render("axis-angle:0,0,1,30", "axis-angle:0,0,1,45");
    assert!(captions(&same).contains("here A and B commute, AB = BA"));
}

#[test]
fn the_description_names_both_products_with_the_captions_numbers() {
    let figure = render("axis-angle:0,0,1,90", "axis-angle:0,1,0,90");
    let description = figure.annotations["description"]
        .as_str()
        .expect("the annotations' description");
    let text = captions(&figure);
    for (name, frame) in [("BA", "n, o, a"), ("AB", "n′, o′, a′")] {
        // The caption's axis and angle, "BA (n, o, a): θₖ = 120° about k = (…)".
        let start = format!("{name} ({frame}): ");
        let said = text
            .split(&start)
            .nth(1)
            .and_then(|rest| rest.split(';').next())
            .map(|s| s.split(" AB (").next().unwrap().trim())
            .unwrap_or_else(|| panic!("{start:?} in {text}"));
        assert!(
            description.contains(&format!("{frame}: {said}")),
            "{name}: {said:?} in {description}"
        );
    }
    for part in [
        "BA (A then B about the fixed axes) is the frame n, o, a",
        "AB (A then B about the moving axes) is the primed frame n′, o′, a′",
        "θₖ = 120° about k = (0.577, 0.577, 0.577)",
        "θₖ = 120° about k = (−0.577, 0.577, 0.577)",
        "AB ≠ BA",
    ] {
        assert!(description.contains(part), "{part:?} in {description}");
    }
}

#[test]
fn animate_compose_plays_both_orders_and_needs_them() {
    let dir = tempfile::tempdir().unwrap();
    let (png, json) = (dir.path().join("x.png"), dir.path().join("x.json"));
    let out = eulerlab(&[
        "render",
        "--compose",
        "axis-angle:0,0,1,90",
        "--then",
        "axis-angle:0,1,0,90",
        "--animate",
        "compose",
        "--frames",
        "8",
        "--size",
        "320x240",
        "-o",
        png.to_str().unwrap(),
        "--annotations",
        json.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let bytes = std::fs::read(&png).unwrap();
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let reader = decoder.read_info().unwrap();
    let frames = reader
        .info()
        .animation_control()
        .expect("an APNG")
        .num_frames;
    assert_eq!(frames, 8);
    let params = common::png_params(&png);
    assert_eq!(params["animation"]["kind"], "compose", "{params}");
    let annotations: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    let description = annotations["description"].as_str().unwrap();
    assert!(
        description.contains("Order matters: A then B, then B then A"),
        "{description}"
    );
    let png = png.to_str().unwrap();
    assert_bad_input(
        &[
            "render",
            "--zyz",
            "30,45,60",
            "--animate",
            "compose",
            "-o",
            png,
        ],
        "--animate: compose plays the two orders of --compose A --then B",
    );
}

#[test]
fn a_scene_file_takes_compose_and_then() {
    let run = common::render_scene(
        "[[figure]]\nname = \"order\"\ncompose = \"axis-angle:0,0,1,90\"\nthen = \"axis-angle:0,1,0,90\"\nsize = \"320x240\"\n",
        &[],
    );
    assert!(run.output.status.success(), "{}", stderr(&run.output));
    let params = common::png_params(&run.out_dir.join("order.png"));
    let rotation = matrix_from_rows(&params["rotation"]);
    let expected =
        DMat3::from_rotation_y(90f64.to_radians()) * DMat3::from_rotation_z(90f64.to_radians());
    assert!(max_difference(&rotation, &expected) < 1e-12);
    let half = common::render_scene(
        "[[figure]]\nname = \"half\"\ncompose = \"axis-angle:0,0,1,90\"\n",
        &[],
    );
    let err = stderr(&half.output);
    assert!(!half.output.status.success());
    assert!(err.contains("compose: goes with then SPEC"), "{err}");
}

#[test]
fn bad_input_is_one_line_and_status_2() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("bad.png");
    let out = png.to_str().unwrap();
    for (args, needle) in [
        (
            vec!["--compose", "axis-angle:0,0,1,90"],
            "--compose: goes with --then",
        ),
        (
            vec!["--then", "axis-angle:0,0,1,90"],
            "--then: goes with --compose",
        ),
        (
            vec!["--compose", "bogus", "--then", "ZYZ:1,2,3"],
            "--compose:",
        ),
        (
            vec!["--compose", "ZYZ:1,2,3", "--then", "ZYZ:1,2"],
            "--then:",
        ),
        (
            vec!["--compose", "axis-angle:0,0,0,90", "--then", "ZYZ:1,2,3"],
            "--compose:",
        ),
        (
            vec![
                "--compose",
                "ZYZ:1,2,3",
                "--then",
                "ZYZ:4,5,6",
                "--zyz",
                "1,2,3",
            ],
            "--compose: gives the figure's rotation",
        ),
        (
            vec![
                "--compose",
                "ZYZ:1,2,3",
                "--then",
                "ZYZ:4,5,6",
                "--to",
                "ZYZ:1,2,3",
            ],
            "leave out --to",
        ),
    ] {
        let mut all = vec!["render"];
        all.extend(args);
        all.extend(["-o", out]);
        assert_bad_input(&all, needle);
        assert!(!png.exists(), "{all:?} left a file");
    }
}
