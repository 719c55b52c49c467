//! Every rotation of SciPy's test vectors, checked as their README says: angles compared with
//! the oracle's on random rotations; near gimbal lock and at θ = 180°, where many answers are
//! right, the project's own answer rebuilt and compared with the matrix.

use eulerlab::math::euler::EulerAngles;
use eulerlab::math::{AxisAngle, Sequence, from_rows, max_abs_difference};
use glam::{DMat3, DVec3};
use serde::Deserialize;

#[derive(Deserialize)]
struct Vector {
    kind: String,
    matrix: [[f64; 3]; 3],
    zyz: [f64; 3],
    zyx: [f64; 3],
    angle: f64,
    axis: [f64; 3],
}

fn vectors() -> Vec<Vector> {
    let text = include_str!("data/scipy_rotations.jsonl");
    text.lines()
        .map(|line| serde_json::from_str(line).expect("a vector line"))
        .collect()
}

/// The smallest difference between two angles in degrees, modulo a full turn.
fn angle_gap_deg(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    d.min(360.0 - d)
}

fn check_ranges(e: &EulerAngles) {
    let (lo, hi) = e.sequence.middle_range();
    let [a, b, c] = e.angles;
    assert!((0.0..std::f64::consts::TAU).contains(&a), "{a}");
    assert!((0.0..std::f64::consts::TAU).contains(&c), "{c}");
    assert!((lo..=hi).contains(&b), "{b}");
}

#[test]
fn every_vector_rebuilds_and_agrees_with_scipy() {
    let vectors = vectors();
    assert!(vectors.len() > 250, "all vectors read");
    let mut worst_rebuild: f64 = 0.0;
    let mut worst_angle_deg: f64 = 0.0;
    for v in &vectors {
        let m: DMat3 = from_rows(v.matrix);
        for (sequence, oracle) in [(Sequence::ZYZ, v.zyz), (Sequence::ZYX, v.zyx)] {
            let e = sequence.decompose(&m);
            check_ranges(&e);
            let rebuild = max_abs_difference(&e.matrix(), &m);
            assert!(
                rebuild < 4e-15,
                "{} {sequence}: rebuild {rebuild:e}",
                v.kind
            );
            worst_rebuild = worst_rebuild.max(rebuild);
            if v.kind == "random" {
                for (ours, theirs) in e.angles.iter().zip(oracle) {
                    let gap = angle_gap_deg(ours.to_degrees(), theirs);
                    assert!(gap < 1e-9, "{} {sequence}: {ours} vs {theirs}", v.kind);
                    worst_angle_deg = worst_angle_deg.max(gap);
                }
            }
        }
        let aa = AxisAngle::from_matrix(&m);
        let rebuild = max_abs_difference(&aa.matrix(), &m);
        assert!(
            rebuild < 4e-15,
            "{} axis-angle: rebuild {rebuild:e}",
            v.kind
        );
        worst_rebuild = worst_rebuild.max(rebuild);
        assert!(
            (aa.angle.to_degrees() - v.angle).abs() < 1e-9,
            "{}: angle",
            v.kind
        );
        assert!((0.0..=std::f64::consts::PI).contains(&aa.angle));
        let oracle_axis = DVec3::from_array(v.axis);
        if v.angle == 0.0 {
            assert!(!aa.axis_defined, "{}", v.kind);
        } else if v.angle.to_radians() > 1e-3 {
            let gap = if aa.sign_arbitrary {
                (aa.axis - oracle_axis)
                    .length()
                    .min((aa.axis + oracle_axis).length())
            } else {
                (aa.axis - oracle_axis).length()
            };
            assert!(
                gap < 1e-9,
                "{}: axis {:?} vs {:?}",
                v.kind,
                aa.axis,
                oracle_axis
            );
        }
    }
    println!(
        "{} vectors: worst rebuild {worst_rebuild:.2e}, worst angle gap on random cases {worst_angle_deg:.2e} deg",
        vectors.len()
    );
}

#[test]
fn near_lock_vectors_rebuild_better_than_scipy_itself() {
    for v in vectors()
        .iter()
        .filter(|v| v.kind.starts_with("zyz-near") || v.kind.starts_with("zyx-near"))
    {
        let m = from_rows(v.matrix);
        let (sequence, oracle) = if v.kind.starts_with("zyz") {
            (Sequence::ZYZ, v.zyz)
        } else {
            (Sequence::ZYX, v.zyx)
        };
        let ours = max_abs_difference(&sequence.decompose(&m).matrix(), &m);
        let scipy = max_abs_difference(&sequence.compose(oracle.map(f64::to_radians)), &m);
        assert!(
            ours <= scipy.max(4e-15),
            "{}: ours {ours:e}, SciPy's {scipy:e}",
            v.kind
        );
        let locked = v.kind.ends_with("eps=0.0");
        assert_eq!(
            sequence.decompose(&m).gimbal_lock.is_some(),
            locked,
            "{}",
            v.kind
        );
    }
}
