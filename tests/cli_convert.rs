//! `eulerlab convert` run as a user runs it: `--json` prints one object with the documented
//! fields, and every bad input gets one clear line and status 2. (The examples of the README
//! and of the manual, `convert`'s among them, are run by `tests/docs.rs`.)

mod common;
use common::{assert_bad_input, eulerlab, stderr, stdout};

fn json(args: &[&str]) -> serde_json::Value {
    let out = eulerlab(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

#[test]
fn json_has_the_documented_shape() {
    let v = json(&[
        "convert",
        "--zyz",
        "30,45,60",
        "--json",
        "--sequence",
        "ZXZ",
        "--sequence",
        "xyz",
    ]);
    assert_eq!(v["units"], "degrees");
    let phi = v["zyz"]["phi"].as_f64().unwrap();
    assert!((phi - 30.0).abs() < 1e-12);
    assert!((v["zyz"]["theta"].as_f64().unwrap() - 45.0).abs() < 1e-12);
    assert!((v["zyz"]["psi"].as_f64().unwrap() - 60.0).abs() < 1e-12);
    assert_eq!(v["zyz"]["gimbal_lock"], false);
    assert_eq!(v["matrix"].as_array().unwrap().len(), 3);
    for key in ["zyx", "axis_angle", "quaternion", "north_pole_image"] {
        assert!(!v[key].is_null(), "{key}");
    }
    let keys: Vec<&String> = v["euler"].as_object().unwrap().keys().collect();
    assert_eq!(keys, ["ZXZ", "xyz"]);
    // Q = (cos φ sin θ, sin φ sin θ, cos θ) to full precision.
    let q: Vec<f64> = serde_json::from_value(v["north_pole_image"].clone()).unwrap();
    let (p, t) = (30f64.to_radians(), 45f64.to_radians());
    assert!((q[0] - p.cos() * t.sin()).abs() < 1e-15);
    assert!((q[2] - t.cos()).abs() < 1e-15);
}

#[test]
fn json_reports_gimbal_lock_and_the_undefined_axis() {
    let v = json(&["convert", "--zyz", "20,0,25", "--json"]);
    assert_eq!(v["zyz"]["gimbal_lock"], true);
    assert_eq!(v["zyz"]["psi"], 0.0);
    assert_eq!(v["zyz"]["family"]["fixed"], "phi + psi");
    assert!((v["zyz"]["family"]["value"].as_f64().unwrap() - 45.0).abs() < 1e-12);
    let v = json(&["convert", "--quaternion", "1,0,0,0", "--json"]);
    assert_eq!(v["axis_angle"]["axis_defined"], false);
    assert_eq!(
        v["axis_angle"]["axis"],
        serde_json::Value::Null,
        "no axis, not (0, 0, 1)"
    );
    assert_eq!(v["axis_angle"]["angle"], 0.0);
    assert_eq!(v["axis_angle"]["sign_arbitrary"], false);
    let v = json(&["convert", "--axis-angle", "1,1,0,180", "--json"]);
    assert_eq!(v["axis_angle"]["sign_arbitrary"], true, "k and −k at 180°");
    assert_eq!(v["axis_angle"]["axis_defined"], true);
}

#[test]
fn a_half_turn_warns_that_the_axis_sign_is_a_convention() {
    let out = eulerlab(&["convert", "--axis-angle", "-1,0,0,180", "--json"]);
    assert!(out.status.success());
    assert!(
        stderr(&out).contains("k and −k give the same rotation"),
        "{}",
        stderr(&out)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["axis_angle"]["axis"], serde_json::json!([1.0, 0.0, 0.0]));
    let quiet = eulerlab(&["convert", "--axis-angle", "1,0,0,179", "--json"]);
    assert!(stderr(&quiet).is_empty(), "{}", stderr(&quiet));
}

#[test]
fn radians_in_and_out() {
    let v = json(&["convert", "--zyx", "0.5,-0.25,1", "--radians", "--json"]);
    assert_eq!(v["units"], "radians");
    assert!((v["zyx"]["theta"].as_f64().unwrap() + 0.25).abs() < 1e-15);
}

#[test]
fn repaired_matrix_warns_on_stderr_only() {
    let out = eulerlab(&[
        "convert",
        "--json",
        "--matrix",
        "0.6124 -0.0474 0.7891; 0.6124 0.6597 -0.4356; -0.5 0.75 0.433",
    ]);
    assert!(out.status.success());
    assert!(stderr(&out).contains("nearest rotation"));
    serde_json::from_slice::<serde_json::Value>(&out.stdout).expect("stdout stays pure JSON");
}

/// Huge and tiny components are scaled before they are normalised: the quaternion
/// (1e300, 1e300, 0, 0) is a quarter turn about x, not "zero".
#[test]
fn huge_quaternions_and_axes_are_rotations() {
    let out = eulerlab(&["convert", "--quaternion", "1e300,1e300,0,0", "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let angle = report["axis_angle"]["angle"].as_f64().unwrap();
    assert!((angle - 90.0).abs() < 1e-9, "{report}");
    assert!(stderr(&out).contains("1.414214e300"), "{}", stderr(&out));
    let out = eulerlab(&["convert", "--axis-angle", "1e300,1e300,0,30", "--json"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let report: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let axis = report["axis_angle"]["axis"].as_array().unwrap();
    assert!(
        (axis[0].as_f64().unwrap() - 0.5f64.sqrt()).abs() < 1e-12,
        "{report}"
    );
}

#[test]
fn bad_input_gets_one_line_and_status_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["convert"], "no rotation given"),
        (&["convert", "--zyz", "1,2"], "expected 3 numbers"),
        (&["convert", "--zyz", "1,two,3"], "'two' is not a number"),
        (&["convert", "--zyz", "1,nan,3"], "not finite"),
        (&["convert", "--zyx", "1,2,3,4"], "found 4"),
        (
            &["convert", "--zyz", "1,2,3", "--zyx", "1,2,3"],
            "give only one",
        ),
        (&["convert", "--matrix", "1 0 0; 0 1 0"], "3 rows"),
        (
            &["convert", "--matrix", "1 0 0; 0 1 0; 0 0"],
            "row 3 has 2 entries",
        ),
        (
            &["convert", "--matrix", "1 0 0; 0 1 0; 0 0 -1"],
            "reflection",
        ),
        (
            &["convert", "--matrix", "1 0 0; 0 2 0; 0 0 1"],
            "not a rotation",
        ),
        (
            &["convert", "--matrix", "1 0 0; 0 1 0; 0 0 inf"],
            "not finite",
        ),
        (
            &["convert", "--euler", "ZQZ:1,2,3"],
            "unknown Euler sequence 'ZQZ'",
        ),
        (&["convert", "--euler", "ZZX:1,2,3"], "neighbouring axes"),
        (&["convert", "--euler", "1,2,3"], "SEQ:A,B,C"),
        (
            &["convert", "--zyz", "1,2,3", "--sequence", "zYz"],
            "unknown Euler sequence 'zYz'",
        ),
        (&["convert", "--axis-angle", "0,0,0,30"], "axis is zero"),
        (&["convert", "--axis-angle", "1,0,0"], "expected 4 numbers"),
        (
            &["convert", "--quaternion", "0,0,0,0"],
            "quaternion is zero",
        ),
        (&["convert", "--zyz"], "--zyz"),
        (
            &["convert", "--frobnicate"],
            "unexpected argument '--frobnicate'",
        ),
        (&["frobnicate"], "unrecognized subcommand"),
    ];
    for (args, needle) in cases {
        assert_bad_input(args, needle);
    }
}

#[test]
fn help_and_version_succeed() {
    for args in [&["--help"][..], &["--version"], &["convert", "--help"]] {
        let out = eulerlab(args);
        assert!(out.status.success(), "{args:?}");
        assert!(!out.stdout.is_empty());
    }
}

#[test]
fn near_gimbal_lock_is_said_with_how_much_faster_the_angles_move() {
    let out = eulerlab(&["convert", "--zyz", "30,2,60"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("  near gimbal lock: θ is 2.000000° from 0°; a small turn of R can move φ and ψ 28.7 times as far (only φ + ψ moves slowly)"),
        "{text}"
    );
    assert!(text.contains("Euler's theorem: θₖ = "), "{text}");
    let v = json(&["convert", "--zyx", "10,-87,20", "--json"]);
    let near = &v["zyx"]["near_gimbal_lock"];
    assert!(
        (near["lock"].as_f64().unwrap() + 90.0).abs() < 1e-12,
        "{near}"
    );
    assert!(
        (near["distance"].as_f64().unwrap() - 3.0).abs() < 1e-9,
        "{near}"
    );
    assert_eq!(near["steady"], "phi + psi");
    assert!((near["gain"].as_f64().unwrap() - 1.0 / 3f64.to_radians().sin()).abs() < 1e-9);
    // Far from a lock, and at one, no such note.
    for args in [
        ["convert", "--zyz", "30,45,60"],
        ["convert", "--zyz", "30,0,60"],
    ] {
        let text = stdout(&eulerlab(&args));
        assert!(!text.contains("near gimbal lock"), "{args:?}: {text}");
    }
}
