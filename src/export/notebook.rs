//! A problem set a student solves in code: a Jupyter notebook (nbformat 4, plain JSON) with
//! the problems as numpy arrays, one function to write per kind of problem, and cells that
//! check the student's functions on the whole set, degenerate cases included, saying which
//! case fails and why (`practice --notebook`).

use super::worksheet::Worksheet;
use crate::math::rows_of;
use crate::practice::{Degenerate, Exercise, Kind};
use crate::scene::Construction;
use serde_json::{Value, json};

/// The given code every notebook carries: elementary rotations, Rodrigues' formula and the
/// checks (Python, run by the student's kernel).
const CHECKS: &str = include_str!("../../assets/notebook/checks.py");

/// One section of the notebook: a function the student writes and the check that runs it.
struct Section {
    /// The stub cell's id (`solution-…`) and the check cell's (`check-…`).
    id: &'static str,
    heading: &'static str,
    explanation: &'static str,
    stub: &'static str,
    check: &'static str,
}

const ZYZ: Section = Section {
    id: "zyz",
    heading: "Find the ZYZ angles",
    explanation: "Write `zyz_from_matrix(R)`: the angles φ, θ, ψ in degrees with R = Rz(φ) Ry(θ) Rz(ψ), φ and ψ in [0°, 360°), θ in [0°, 180°]. θ from the third column's length and height, φ from the third column, ψ from the third row, with atan2. Where only φ + ψ or φ − ψ is fixed, take ψ = 0.",
    stub: "def zyz_from_matrix(R):\n    \"\"\"(φ, θ, ψ) in degrees with R = Rz(φ) Ry(θ) Rz(ψ).\"\"\"\n    raise NotImplementedError",
    check: "check_angles(zyz_from_matrix, \"ZYZ\")",
};

const ZYX: Section = Section {
    id: "zyx",
    heading: "Find the ZYX (Tait–Bryan) angles",
    explanation: "Write `zyx_from_matrix(R)`: the angles φ, θ, ψ in degrees with R = Rz(φ) Ry(θ) Rx(ψ), φ and ψ in [0°, 360°), θ in [−90°, 90°]. R₃₁ = −sin θ; φ from the first column, ψ from the third row. Where only φ + ψ or φ − ψ is fixed, take ψ = 0.",
    stub: "def zyx_from_matrix(R):\n    \"\"\"(φ, θ, ψ) in degrees with R = Rz(φ) Ry(θ) Rx(ψ).\"\"\"\n    raise NotImplementedError",
    check: "check_angles(zyx_from_matrix, \"ZYX\")",
};

const AXIS_ANGLE: Section = Section {
    id: "axis-angle",
    heading: "Read θₖ and k off the matrix (Euler's theorem)",
    explanation: "Write `axis_angle_from_matrix(R)`: (θₖ, k), θₖ in degrees in [0°, 180°] and k a unit numpy vector, with R the turn by θₖ about k. tr R = 1 + 2 cos θₖ, and the off-diagonal differences (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂) are 2 sin θₖ k.",
    stub: "def axis_angle_from_matrix(R):\n    \"\"\"(θk in degrees, unit k) with R the turn by θk about k.\"\"\"\n    raise NotImplementedError",
    check: "check_axis_angle(axis_angle_from_matrix)",
};

const PREDICT_Q: Section = Section {
    id: "q",
    heading: "Predict Q",
    explanation: "Write `q_from_angles(phi, theta)`: where the north pole N = (0, 0, 1) goes, Q = Rz(φ) Ry(θ) N, as a numpy vector; φ and θ in degrees. (The turn about y comes first.)",
    stub: "def q_from_angles(phi, theta):\n    \"\"\"Q = Rz(phi) Ry(theta) N, the angles in degrees.\"\"\"\n    raise NotImplementedError",
    check: "check_q(q_from_angles)",
};

/// The sections the set needs, in the order the lecture takes them.
fn sections(problems: &[Exercise]) -> Vec<&'static Section> {
    let has = |wanted: &dyn Fn(&Exercise) -> bool| problems.iter().any(wanted);
    let convention = |c: Construction| move |e: &Exercise| matches!(e, Exercise::FindAngles { construction, .. } if *construction == c);
    let mut out = Vec::new();
    if has(&convention(Construction::Zyz)) {
        out.push(&ZYZ);
    }
    if has(&convention(Construction::Zyx)) {
        out.push(&ZYX);
    }
    if has(&|e| e.kind() == Kind::ReadMatrix) {
        out.push(&AXIS_ANGLE);
    }
    if has(&|e| e.kind() == Kind::PredictQ) {
        out.push(&PREDICT_Q);
    }
    out
}

/// Python's literal for a float: Rust's shortest round-trip form reads back to the same bits.
fn float(value: f64) -> String {
    let text = format!("{value:?}");
    if text == "-0.0" { "0.0".into() } else { text }
}

fn matrix(m: &glam::DMat3) -> String {
    let rows = rows_of(m).map(|row| format!("[{}]", row.map(float).join(", ")));
    format!("np.array([{}])", rows.join(", "))
}

/// Degrees of a generated angle (a multiple of 5°), as typed.
fn degrees(radians: f64) -> f64 {
    (radians.to_degrees() * 1e9).round() / 1e9
}

/// The degenerate case as the checks name it, and in words for the reader.
fn case(e: &Exercise) -> (Option<&'static str>, Option<String>, Option<i64>) {
    match (e, e.degenerate()) {
        (Exercise::FindAngles { angles, .. }, Some(Degenerate::GimbalLock)) => {
            let theta = degrees(angles[1]) as i64;
            (
                Some("lock"),
                Some(format!("gimbal lock, θ = {theta}°")),
                Some(theta),
            )
        }
        (_, Some(Degenerate::HalfTurn)) => (Some("half-turn"), Some("θₖ = 180°".into()), None),
        (_, Some(Degenerate::NoTurn)) => (Some("no-turn"), Some("θₖ = 0, R = I".into()), None),
        (Exercise::PredictQ { theta, .. }, Some(Degenerate::AtPole)) => {
            let at = if theta.cos() > 0.0 {
                "Q = N"
            } else {
                "Q = −N"
            };
            (Some("pole"), Some(at.into()), None)
        }
        _ => (None, None, None),
    }
}

fn python_string(text: Option<&str>) -> String {
    text.map_or("None".into(), |t| {
        serde_json::to_string(t).expect("a string serialises")
    })
}

/// Problems only the notebook has: a millionth of a degree from a singular place, where the
/// lecture's acos and asin keep only some digits of the small angle and atan2 keeps them all
/// (the checks hold that angle to 1e−6 of itself). (kind, convention, what, R, small angle
/// in degrees.)
fn conditioning() -> Vec<(
    &'static str,
    Option<&'static str>,
    &'static str,
    glam::DMat3,
    f64,
)> {
    use crate::math::Sequence;
    let deg = f64::to_radians;
    let small = 1e-6;
    let k = glam::DVec3::new(1.0, 2.0, 2.0) / 3.0;
    vec![
        (
            "find-angles",
            Some("ZYZ"),
            "θ = 1e−6°, next to the lock",
            Sequence::ZYZ.compose([deg(30.0), deg(small), deg(60.0)]),
            small,
        ),
        (
            "find-angles",
            Some("ZYX"),
            "θ = 90° − 1e−6°, next to the lock",
            Sequence::ZYX.compose([deg(40.0), deg(90.0 - small), deg(20.0)]),
            small,
        ),
        (
            "read-matrix",
            None,
            "θₖ = 180° − 1e−6°, next to the half turn",
            crate::math::axis_angle::rodrigues(k, deg(180.0 - small)),
            small,
        ),
    ]
}

/// Every degenerate case, after the set's problems, so that every notebook has each of them
/// whatever its seed and count: the ZYZ locks at 0° and 180°, ZYX's at ±90°, the half turn,
/// no turn, and Q at either pole.
fn every_case() -> Vec<Exercise> {
    use crate::practice::at_the_lock;
    let deg = |d: [f64; 3]| d.map(f64::to_radians);
    let lock = |construction, angles: [f64; 3]| {
        let angles = deg(angles);
        Exercise::FindAngles {
            construction,
            angles,
            target: at_the_lock(construction, angles),
            degenerate: Some(Degenerate::GimbalLock),
        }
    };
    let k = glam::DVec3::new(1.0, -2.0, 2.0) / 3.0;
    vec![
        lock(Construction::Zyz, [30.0, 0.0, 60.0]),
        lock(Construction::Zyz, [100.0, 180.0, 20.0]),
        lock(Construction::Zyx, [130.0, 90.0, 310.0]),
        lock(Construction::Zyx, [40.0, -90.0, 20.0]),
        Exercise::ReadMatrix {
            matrix: crate::math::axis_angle::half_turn(k),
            degenerate: Some(Degenerate::HalfTurn),
        },
        Exercise::ReadMatrix {
            matrix: glam::DMat3::IDENTITY,
            degenerate: Some(Degenerate::NoTurn),
        },
        Exercise::PredictQ {
            phi: 30f64.to_radians(),
            theta: 0.0,
        },
        Exercise::PredictQ {
            phi: 210f64.to_radians(),
            theta: std::f64::consts::PI,
        },
    ]
}

/// The problems as Python data, one dict a problem.
fn problems_cell(problems: &[Exercise]) -> String {
    let mut lines = vec![
        "# The problems, numbered as the worksheet of the same seed numbers them. Matrices are at"
            .to_string(),
        "# full precision; `case` names a degenerate case, put in on purpose.".into(),
        "PROBLEMS = [".into(),
    ];
    let cases = every_case();
    for (i, e) in problems.iter().chain(&cases).enumerate() {
        if i == problems.len() {
            lines
                .push("    # Only in the notebook: each degenerate case, whatever the set.".into());
        }
        let (case, about, lock) = case(e);
        let mut fields = vec![
            format!("number={}", i + 1),
            format!("kind={}", python_string(Some(e.kind().name()))),
            format!("case={}", python_string(case)),
            format!("about={}", python_string(about.as_deref())),
        ];
        match e {
            Exercise::FindAngles {
                construction,
                target,
                ..
            } => {
                let name = crate::practice::exercise::convention_words(*construction).0;
                fields.push(format!("convention={}", python_string(Some(name))));
                if let Some(lock) = lock {
                    fields.push(format!("lock={lock}"));
                }
                fields.push(format!("R={}", matrix(target)));
            }
            Exercise::ReadMatrix { matrix: m, .. } => fields.push(format!("R={}", matrix(m))),
            Exercise::PredictQ { phi, theta } => {
                fields.push(format!("phi={}", float(degrees(*phi))));
                fields.push(format!("theta={}", float(degrees(*theta))));
            }
        }
        lines.push(format!("    dict({}),", fields.join(", ")));
    }
    lines.push("    # Only in the notebook: a millionth of a degree from a singular place.".into());
    for (i, (kind, convention, about, m, small)) in conditioning().into_iter().enumerate() {
        let mut fields = vec![
            format!("number={}", problems.len() + cases.len() + i + 1),
            format!("kind={}", python_string(Some(kind))),
            "case=\"near\"".into(),
            format!("about={}", python_string(Some(about))),
            format!("small={}", float(small)),
        ];
        if let Some(name) = convention {
            fields.push(format!("convention={}", python_string(Some(name))));
        }
        fields.push(format!("R={}", matrix(&m)));
        lines.push(format!("    dict({}),", fields.join(", ")));
    }
    lines.push("]".into());
    lines.join("\n")
}

/// A cell's source as nbformat keeps it: its lines, each with its line break but the last.
fn source(text: &str) -> Value {
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    json!(lines)
}

fn markdown(id: &str, text: &str) -> Value {
    json!({"cell_type": "markdown", "id": id, "metadata": {}, "source": source(text)})
}

fn code(id: &str, text: &str, tags: &[&str]) -> Value {
    json!({
        "cell_type": "code",
        "id": id,
        "execution_count": null,
        "metadata": {"tags": tags},
        "outputs": [],
        "source": source(text),
    })
}

/// The notebook of `sheet`'s problems, as nbformat 4 JSON.
pub fn notebook(sheet: &Worksheet) -> String {
    let problems = sheet.problems();
    let file = format!("week-{}.ipynb", sheet.seed);
    let command = sheet.command(&file).replace("--worksheet", "--notebook");
    let mut cells = vec![
        markdown(
            "title",
            &format!(
                "# Euler angles and Euler's theorem in code (ME/SE 740, lecture 9)\n\n{count} problems, seed {seed}, then {extra} more: each degenerate case, and three a millionth of a degree from a singular place: `{command}` writes this notebook again, and `eulerlab practice --seed {seed}` gives the same exercises in the window.\n\nRun the two cells below first. Then, for each section, write the function in its cell and run the check under it: it runs your function on every problem of that kind and says which fail and why. Some problems are degenerate on purpose (a gimbal lock, a half turn, no turn, Q at a pole), where the lecture's formulas break.",
                count = problems.len(),
                seed = sheet.seed,
                extra = every_case().len() + conditioning().len(),
            ),
        ),
        code("given", CHECKS.trim_end(), &["given"]),
        code("problems", &problems_cell(&problems), &["given"]),
    ];
    for section in sections(&problems) {
        cells.push(markdown(
            &format!("about-{}", section.id),
            &format!("## {}\n\n{}", section.heading, section.explanation),
        ));
        cells.push(code(
            &format!("solution-{}", section.id),
            section.stub,
            &["solution"],
        ));
        cells.push(code(
            &format!("check-{}", section.id),
            section.check,
            &["check"],
        ));
    }
    let document = json!({
        "cells": cells,
        "metadata": {
            "kernelspec": {"display_name": "Python 3", "language": "python", "name": "python3"},
            "language_info": {"name": "python"},
        },
        "nbformat": 4,
        "nbformat_minor": 5,
    });
    serde_json::to_string_pretty(&document).expect("a notebook serialises") + "\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_notebook_is_nbformat_4_with_a_section_for_each_kind_in_the_set() {
        let sheet = Worksheet::new(&[], 2024, 30, false);
        let nb: Value = serde_json::from_str(&notebook(&sheet)).unwrap();
        assert_eq!(nb["nbformat"], 4);
        let ids: Vec<&str> = nb["cells"]
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["id"].as_str().unwrap())
            .collect();
        for id in ["given", "problems", "solution-axis-angle", "check-q"] {
            assert!(ids.contains(&id), "{id}: {ids:?}");
        }
        let data = nb["cells"][2]["source"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l.as_str().unwrap())
            .collect::<String>();
        let extras = every_case().len() + conditioning().len();
        assert_eq!(data.matches("dict(").count(), 30 + extras);
        for case in [
            "case=\"lock\"",
            "case=\"half-turn\"",
            "case=\"no-turn\"",
            "case=\"pole\"",
        ] {
            assert!(data.contains(case), "{case}");
        }
        // Only the kinds asked for.
        let q_only = Worksheet::new(&[Kind::PredictQ], 1, 3, false);
        let text = notebook(&q_only);
        assert!(text.contains("check-q") && !text.contains("check-zyz"));
    }

    #[test]
    fn floats_read_back_to_the_same_bits() {
        for v in [0.1, -0.3333333333333333, 1e-17, 6.123233995736766e-17, 1.0] {
            assert_eq!(float(v).parse::<f64>().unwrap(), v);
        }
        assert_eq!(float(-0.0), "0.0");
    }
}
