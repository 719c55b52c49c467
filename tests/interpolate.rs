//! `eulerlab interpolate`: slerp checked against SciPy's `Slerp` (tests/data/scipy_slerp.jsonl,
//! made by make_slerp_vectors.py beside it) to 1e-12, the Euler methods' ends and lengths, the
//! JSON's shape, and every bad input with one line and status 2.

mod common;
use common::{assert_bad_input, eulerlab, stderr, stdout};
use eulerlab::input::AngleUnit;
use eulerlab::interpolate::interpolate_output;
use eulerlab::math::Method;
use serde::Deserialize;

#[derive(Deserialize)]
struct SlerpVector {
    case: String,
    from: [[f64; 3]; 3],
    to: [[f64; 3]; 3],
    times: Vec<f64>,
    matrices: Vec<[[f64; 3]; 3]>,
}

/// A matrix as a `matrix:` SPEC, every digit kept.
fn spec(rows: &[[f64; 3]; 3]) -> String {
    let rows: Vec<String> = rows
        .iter()
        .map(|r| r.map(|v| format!("{v:?}")).join(" "))
        .collect();
    format!("matrix:{}", rows.join(";"))
}

fn report(from: &str, to: &str, steps: usize, method: Method) -> serde_json::Value {
    let text = interpolate_output(from, to, steps, method, AngleUnit::Degrees, true)
        .unwrap_or_else(|e| panic!("{from} → {to}: {e}"));
    serde_json::from_str(&text).expect("one JSON object")
}

fn matrix_of(step: &serde_json::Value) -> [[f64; 3]; 3] {
    serde_json::from_value(step["matrix"].clone()).expect("a 3×3 matrix")
}

#[test]
fn slerp_matches_scipy_to_1e_12() {
    let text = include_str!("data/scipy_slerp.jsonl");
    let vectors: Vec<SlerpVector> = text
        .lines()
        .map(|l| serde_json::from_str(l).expect("a vector line"))
        .collect();
    assert!(vectors.len() >= 50);
    let mut worst: f64 = 0.0;
    for v in &vectors {
        let out = report(&spec(&v.from), &spec(&v.to), v.times.len(), Method::Slerp);
        let steps = out["steps"].as_array().unwrap();
        assert_eq!(steps.len(), v.times.len(), "{}", v.case);
        for (step, (t, expected)) in steps.iter().zip(v.times.iter().zip(&v.matrices)) {
            assert!(
                (step["t"].as_f64().unwrap() - t).abs() < 1e-15,
                "{}",
                v.case
            );
            let ours = matrix_of(step);
            for (a, b) in ours.iter().flatten().zip(expected.iter().flatten()) {
                worst = worst.max((a - b).abs());
                assert!((a - b).abs() < 1e-12, "{} at t = {t}: {a} vs {b}", v.case);
            }
        }
    }
    eprintln!("slerp against SciPy: largest entry difference {worst:.2e}");
}

#[test]
fn slerp_is_the_shortest_and_the_euler_paths_are_not() {
    let lengths: Vec<f64> = Method::ALL
        .iter()
        .map(|&m| {
            report("ZYZ:10,20,30", "ZYZ:200,120,300", 5, m)["total_angle"]
                .as_f64()
                .unwrap()
        })
        .collect();
    let between = report("ZYZ:10,20,30", "ZYZ:200,120,300", 5, Method::Slerp)["angle_between_ends"]
        .as_f64()
        .unwrap();
    assert!(
        (lengths[0] - between).abs() < 1e-6,
        "{lengths:?} vs {between}"
    );
    assert!(
        lengths[1] > between + 1.0 && lengths[2] > between + 1.0,
        "{lengths:?}"
    );
}

#[test]
fn every_method_prints_both_ends_in_every_form() {
    for &method in Method::ALL {
        let out = report("ZYZ:30,45,60", "zyx:10,-20,40", 4, method);
        let steps = out["steps"].as_array().unwrap();
        assert_eq!(steps.len(), 4);
        let first = &steps[0];
        assert_eq!(first["t"], 0.0);
        let zyz: Vec<f64> = serde_json::from_value(first["zyz"].clone()).unwrap();
        for (a, b) in zyz.iter().zip([30.0, 45.0, 60.0]) {
            assert!((a - b).abs() < 1e-9, "{method:?}: {zyz:?}");
        }
        let q: Vec<f64> = serde_json::from_value(first["quaternion"].clone()).unwrap();
        assert!(q[0] >= 0.0 && (q.iter().map(|v| v * v).sum::<f64>() - 1.0).abs() < 1e-12);
        assert_eq!(steps[3]["t"], 1.0);
        assert_eq!(out["method"], method.name());
    }
}

#[test]
fn equal_and_opposite_ends_are_handled() {
    let still = report("ZYZ:30,45,60", "ZYZ:30,45,60", 3, Method::Slerp);
    assert!(still["total_angle"].as_f64().unwrap().abs() < 1e-9);
    let half = report(
        "quaternion:1,0,0,0",
        "axis-angle:1,0,0,180",
        3,
        Method::Slerp,
    );
    let mid = matrix_of(&half["steps"][1]);
    // Halfway through a half turn about x: a quarter turn about x (either sense is right).
    assert!((mid[0][0] - 1.0).abs() < 1e-12 && mid[1][1].abs() < 1e-12 && mid[2][2].abs() < 1e-12);
    assert!((half["total_angle"].as_f64().unwrap() - 180.0).abs() < 1e-6);
}

#[test]
fn the_command_prints_text_and_json() {
    let out = eulerlab(&[
        "interpolate",
        "--from",
        "ZYZ:0,0,0",
        "--to",
        "ZYZ:30,45,60",
        "--steps",
        "3",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(text.starts_with("slerp from A to B in 3 steps"), "{text}");
    assert_eq!(text.matches("step ").count(), 3, "{text}");
    assert!(
        text.contains("ZYZ: φ = 30.000000°  θ = 45.000000°  ψ = 60.000000°"),
        "{text}"
    );
    let out = eulerlab(&[
        "interpolate",
        "--from",
        "ZYZ:0,0,0",
        "--to",
        "ZYZ:0.5,0.7,0.9",
        "--radians",
        "--method",
        "zyz",
        "--json",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    assert_eq!(v["units"], "radians");
    assert_eq!(v["steps"].as_array().unwrap().len(), 11);
    let mid: Vec<f64> = serde_json::from_value(v["steps"][5]["zyz"].clone()).unwrap();
    for (a, b) in mid.iter().zip([0.25, 0.35, 0.45]) {
        assert!((a - b).abs() < 1e-12, "{mid:?}");
    }
}

#[test]
fn bad_input_gets_one_line_and_status_2() {
    let ends = ["interpolate", "--from", "ZYZ:0,0,0", "--to", "ZYZ:30,45,60"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        ends.iter().copied().chain(extra.iter().copied()).collect()
    };
    assert_bad_input(&with(&["--steps", "0"]), "--steps: 0 is out of range");
    assert_bad_input(&with(&["--steps", "1"]), "both ends are included");
    assert_bad_input(&with(&["--steps", "many"]), "--steps");
    assert_bad_input(&with(&["--method", "lerp"]), "unknown method 'lerp'");
    assert_bad_input(
        &["interpolate", "--from", "30,45,60", "--to", "ZYZ:0,0,0"],
        "--from: '30,45,60' is not a rotation",
    );
    assert_bad_input(
        &["interpolate", "--from", "ZYZ:0,0,0", "--to", "ZYQ:1,2,3"],
        "--to: unknown Euler sequence 'ZYQ'",
    );
    assert_bad_input(
        &[
            "interpolate",
            "--from",
            "matrix:1 0 0; 0 1 0; 0 0 -1",
            "--to",
            "ZYZ:0,0,0",
        ],
        "--from: matrix is a reflection",
    );
    assert_bad_input(
        &[
            "interpolate",
            "--from",
            "quaternion:0,0,0,0",
            "--to",
            "ZYZ:0,0,0",
        ],
        "--from: the quaternion is zero",
    );
    assert_bad_input(
        &[
            "interpolate",
            "--from",
            "axis-angle:1,0,0",
            "--to",
            "ZYZ:0,0,0",
        ],
        "--from: expected 4 numbers",
    );
    assert_bad_input(
        &["interpolate", "--from", "ZYZ:1,nan,3", "--to", "ZYZ:0,0,0"],
        "--from: 'nan' is not finite",
    );
    assert_bad_input(&["interpolate", "--from", "ZYZ:0,0,0"], "--to");
}

#[test]
fn render_draws_the_interpolation_and_the_gimbal_and_rejects_bad_ends() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("paths.svg");
    let run = eulerlab(&[
        "render",
        "--from",
        "ZYZ:10,20,30",
        "--to",
        "ZYZ:200,120,300",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(
        svg.contains("id=\"interpolation\""),
        "--from/--to show the interpolation"
    );
    assert!(svg.contains("slerp (solid)"), "the legend");
    for kind in ["gimbal-lock", "interpolation"] {
        let gif = dir.path().join(format!("{kind}.gif"));
        let run = eulerlab(&[
            "render",
            "--animate",
            kind,
            "--frames",
            "4",
            "--size",
            "160x120",
            "--show",
            "sphere,frame,gimbal",
            "-o",
            gif.to_str().unwrap(),
        ]);
        assert!(run.status.success(), "{kind}: {}", stderr(&run));
        assert!(std::fs::metadata(&gif).unwrap().len() > 1000, "{kind}");
    }
    let bad = dir.path().join("bad.png");
    let bad = bad.to_str().unwrap();
    assert_bad_input(
        &["render", "--from", "ZYZ:1,2", "-o", bad],
        "--from: expected 3 numbers",
    );
    assert_bad_input(
        &["render", "--to", "north", "-o", bad],
        "--to: 'north' is not a rotation",
    );
    assert_bad_input(
        &["render", "--animate", "gimbal", "-o", bad],
        "unknown animation 'gimbal'",
    );
    assert!(!std::path::Path::new(bad).exists());
}

#[test]
fn an_euler_path_from_a_lock_starts_on_the_angles_typed() {
    // ZYZ:30,0,60 is the lock's R = Rz(90°); the path moves φ from 30° and ψ from 60°, not
    // from the ψ = 0 member (90°, 0°, 0°) read back.
    let r = report("ZYZ:30,0,60", "ZYZ:90,90,0", 3, Method::Zyz);
    let first = &r["steps"][0]["zyz"];
    let degrees: Vec<f64> = (0..3).map(|i| first[i].as_f64().unwrap()).collect();
    assert!(
        (degrees[0] - 30.0).abs() < 1e-9 && (degrees[2] - 60.0).abs() < 1e-9,
        "{first}"
    );
    let middle = &r["steps"][1]["zyz"];
    assert!(
        (middle[0].as_f64().unwrap() - 60.0).abs() < 1e-9,
        "φ halfway: {middle}"
    );
    assert!(
        (middle[2].as_f64().unwrap() - 30.0).abs() < 1e-9,
        "ψ halfway: {middle}"
    );
    // Both ends are still exactly the rotations asked for.
    let start = matrix_of(&r["steps"][0]);
    let lock = eulerlab::math::rotation::rz(90f64.to_radians());
    for (row, want) in start.iter().zip(eulerlab::math::rows_of(&lock)) {
        for (a, b) in row.iter().zip(want) {
            assert!((a - b).abs() < 1e-12);
        }
    }
}
