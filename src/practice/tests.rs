//! The exercises' generation, checking and hints, for every kind, degenerate targets included.

use super::*;
use crate::math::Sequence;
use crate::math::rotation::rz;
use glam::DMat3;
use std::f64::consts::PI;

fn first_of(kind: Kind, degenerate: bool) -> (u64, Exercise) {
    (0..40)
        .map(|i| (i, exercise(&[kind], 7, i)))
        .find(|(_, e)| e.degenerate().is_some() == degenerate)
        .expect("such an exercise within 40")
}

#[test]
fn a_seed_gives_the_same_set_and_another_seed_another() {
    let a: Vec<Exercise> = (0..12).map(|i| exercise(Kind::ALL, 42, i)).collect();
    let b: Vec<Exercise> = (0..12).map(|i| exercise(Kind::ALL, 42, i)).collect();
    let c: Vec<Exercise> = (0..12).map(|i| exercise(Kind::ALL, 43, i)).collect();
    assert_eq!(a, b);
    assert_ne!(a, c);
    // The kinds come in turn.
    assert_eq!(a[0].kind(), Kind::FindAngles);
    assert_eq!(a[1].kind(), Kind::ReadMatrix);
    assert_eq!(a[2].kind(), Kind::PredictQ);
}

#[test]
fn degenerate_cases_come_up_on_purpose() {
    for &kind in Kind::ALL {
        let set: Vec<Exercise> = (0..16).map(|i| exercise(&[kind], 1, i)).collect();
        let degenerate = set.iter().filter(|e| e.degenerate().is_some()).count();
        assert_eq!(degenerate, 4, "{kind:?}: every fourth");
        assert!(set[3].degenerate().is_some(), "{kind:?}");
    }
    let kinds: Vec<Option<Degenerate>> = (0..16)
        .map(|i| exercise(&[Kind::ReadMatrix], 1, i).degenerate())
        .collect();
    assert!(
        kinds.contains(&Some(Degenerate::HalfTurn)) && kinds.contains(&Some(Degenerate::NoTurn))
    );
}

#[test]
fn find_the_angles_is_solved_below_one_degree() {
    let (_, e) = first_of(Kind::FindAngles, false);
    let Exercise::FindAngles {
        construction,
        angles,
        target,
        ..
    } = e.clone()
    else {
        panic!()
    };
    let seq = construction.sequence();
    assert!(e.check(&Answer::Rotation(target)).solved);
    let near = seq.compose([angles[0] + 0.5f64.to_radians(), angles[1], angles[2]]);
    let f = e.check(&Answer::Rotation(near));
    assert!(f.solved, "{}", f.message);
    let off = seq.compose([angles[0] + 10f64.to_radians(), angles[1], angles[2]]);
    let f = e.check(&Answer::Rotation(off));
    assert!(!f.solved);
    assert!(
        f.message.contains("apart (the angle of R_targetᵀ R)"),
        "{}",
        f.message
    );
    let error = f.error.unwrap().to_degrees();
    assert!(error > 1.0 && error <= 10.0 + 1e-9, "{error}");
}

#[test]
fn a_gimbal_lock_target_accepts_its_whole_family_and_says_why() {
    let (_, e) = first_of(Kind::FindAngles, true);
    let Exercise::FindAngles {
        construction,
        angles,
        ..
    } = e.clone()
    else {
        panic!()
    };
    let seq = construction.sequence();
    // Along the family: φ + δ with ψ ∓ δ (the sign that keeps the fixed combination).
    let fixed_by = |sign: f64| {
        (1..8).all(|k| {
            let d = (k as f64 * 20.0).to_radians();
            e.check(&Answer::Rotation(seq.compose([
                angles[0] + d,
                angles[1],
                angles[2] + sign * d,
            ])))
            .solved
        })
    };
    assert!(
        fixed_by(-1.0) || fixed_by(1.0),
        "{construction:?} {angles:?}"
    );
    let f = e.check(&Answer::Rotation(seq.compose(angles)));
    assert!(
        f.message.contains("gimbal lock") && f.message.contains("is fixed"),
        "{}",
        f.message
    );
    assert!(
        e.hints()
            .iter()
            .any(|h| h.contains("fixed") || h.contains("φ ± ψ"))
    );
}

#[test]
fn read_the_matrix_checks_theta_and_k() {
    let (_, e) = first_of(Kind::ReadMatrix, false);
    let aa = crate::math::AxisAngle::from_matrix(&e.rotation());
    let right = Answer::AxisAngle {
        angle: aa.angle,
        axis: aa.axis * 3.0,
    };
    assert!(e.check(&right).solved);
    let wrong_angle = Answer::AxisAngle {
        angle: aa.angle + 0.2,
        axis: aa.axis,
    };
    assert!(e.check(&wrong_angle).message.contains("too large"));
    let flipped = Answer::AxisAngle {
        angle: aa.angle,
        axis: -aa.axis,
    };
    let f = e.check(&flipped);
    assert!(
        !f.solved && f.message.contains("wrong way"),
        "{}",
        f.message
    );
    let no_axis = Answer::AxisAngle {
        angle: aa.angle,
        axis: DVec3::ZERO,
    };
    assert!(e.check(&no_axis).message.contains("now give k"));
}

#[test]
fn at_half_turn_both_k_and_minus_k_and_at_no_turn_any_axis() {
    let half = (0..40)
        .map(|i| exercise(&[Kind::ReadMatrix], 3, i))
        .find(|e| e.degenerate() == Some(Degenerate::HalfTurn))
        .unwrap();
    let aa = crate::math::AxisAngle::from_matrix(&half.rotation());
    for axis in [aa.axis, -aa.axis] {
        let f = half.check(&Answer::AxisAngle { angle: PI, axis });
        assert!(
            f.solved && f.message.contains("either sign"),
            "{}",
            f.message
        );
    }
    assert!(half.hints().iter().any(|h| h.contains("(R + I)/2 = k kᵀ")));
    let none = (0..40)
        .map(|i| exercise(&[Kind::ReadMatrix], 3, i))
        .find(|e| e.degenerate() == Some(Degenerate::NoTurn))
        .unwrap();
    assert_eq!(none.rotation(), DMat3::IDENTITY);
    for axis in [DVec3::X, DVec3::new(1.0, 2.0, 3.0), DVec3::ZERO] {
        assert!(none.check(&Answer::AxisAngle { angle: 0.0, axis }).solved);
    }
}

#[test]
fn predict_q_checks_the_point_on_the_sphere() {
    let (_, e) = first_of(Kind::PredictQ, false);
    let Exercise::PredictQ { phi, theta } = e else {
        panic!()
    };
    let q = crate::math::lecture::north_pole_image(phi, theta);
    assert!(e.check(&Answer::Point(q)).solved);
    assert!(e.check(&Answer::Point(q * 1.01)).solved);
    let f = e.check(&Answer::Point(q * 2.0));
    assert!(
        !f.solved && f.message.contains("unit sphere"),
        "{}",
        f.message
    );
    // The prose's order (φ about z first, then θ about y) gives another point.
    let wrong_order = (crate::math::rotation::ry(theta) * rz(phi)).z_axis;
    if (wrong_order - q).length() > 0.05 {
        assert!(!e.check(&Answer::Point(wrong_order)).solved);
    }
    let (_, pole) = first_of(Kind::PredictQ, true);
    let Exercise::PredictQ { theta, .. } = pole else {
        panic!()
    };
    let expected = if theta < 1.0 { DVec3::Z } else { -DVec3::Z };
    assert!(pole.check(&Answer::Point(expected)).solved);
}

#[test]
fn hints_carry_the_exercises_own_numbers() {
    for &kind in Kind::ALL {
        for degenerate in [false, true] {
            let (_, e) = first_of(kind, degenerate);
            let hints = e.hints();
            assert!(hints.len() >= 2, "{kind:?}");
            assert!(
                hints.iter().any(|h| h.chars().any(|c| c.is_ascii_digit())),
                "{kind:?}"
            );
            assert!(!e.solution().is_empty() && !e.prompt().is_empty());
        }
    }
    // The ZYZ hints' atan2 give the target's angles back.
    let e = (0..40)
        .map(|i| exercise(&[Kind::FindAngles], 5, i))
        .find(|e| {
            matches!(
                e,
                Exercise::FindAngles {
                    construction: Construction::Zyz,
                    degenerate: None,
                    ..
                }
            )
        })
        .unwrap();
    let Exercise::FindAngles { angles, target, .. } = e else {
        panic!()
    };
    let x = |r: usize, c: usize| target.col(c - 1)[r - 1];
    assert!((x(2, 3).atan2(x(1, 3)).rem_euclid(2.0 * PI) - angles[0]).abs() < 1e-9);
    assert!((x(3, 2).atan2(-x(3, 1)).rem_euclid(2.0 * PI) - angles[2]).abs() < 1e-9);
    assert!((Sequence::ZYZ.compose(angles) - target).abs_diff_eq(DMat3::ZERO, 1e-12));
}

#[test]
fn the_session_keeps_score() {
    let mut s = Session::new(&[Kind::PredictQ], 9);
    let q = s.current.rotation().z_axis;
    s.hint();
    s.hint();
    assert_eq!(s.hints_shown, 2);
    assert!(!s.check(&Answer::Point(-q)).solved || q.z.abs() > 0.99);
    assert!(s.check(&Answer::Point(q)).solved);
    s.check(&Answer::Point(q));
    assert_eq!(s.score.solved, 1, "a second check does not count twice");
    s.next();
    s.reveal();
    let q = s.current.rotation().z_axis;
    s.check(&Answer::Point(q));
    assert_eq!(s.score.solved, 1, "revealed first: not counted");
    s.next();
    assert_eq!(
        s.score,
        Score {
            solved: 1,
            done: 2,
            hints: 2
        }
    );
    assert_eq!(s.score_text(), "Score: 1 solved of 3 (2 hints)");
    assert_eq!(s.hints_shown, 0);
    assert!(s.feedback.is_none());
}

#[test]
fn kinds_parse_by_name() {
    assert_eq!("read-matrix".parse::<Kind>().unwrap(), Kind::ReadMatrix);
    assert_eq!(
        "matrix".parse::<Kind>().unwrap_err().to_string(),
        "unknown kind 'matrix' (known: find-angles, read-matrix, predict-q, all)"
    );
}
