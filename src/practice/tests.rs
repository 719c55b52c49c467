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
        assert!(
            set[FIRST_DEGENERATE as usize].degenerate().is_some(),
            "{kind:?}"
        );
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
        f.message
            .contains("apart (the angle of the one turn that takes the target to your frame)"),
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
            .any(|h| h.text.contains("is fixed") && h.text.contains("atan2(−R₁₂, R₂₂)"))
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
    let said = e.check(&wrong_angle).message;
    assert!(said.contains("too large"), "{said}");
    // Never by exactly how much, which, added to what was typed, is the answer.
    assert!(said.ends_with("by 10° to 45°."), "{said}");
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
    assert!(
        half.hints()
            .iter()
            .any(|h| h.text.contains("(R + I)/2 = k kᵀ"))
    );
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
                hints
                    .iter()
                    .any(|h| h.text.chars().any(|c| c.is_ascii_digit())),
                "{kind:?}"
            );
            assert!(!e.solution().is_empty() && !e.prompt().is_empty());
        }
    }
}

/// What a student who does exactly what the hints say answers: every formula evaluated as
/// written (atan2 as atan2, acos as acos), put together as the hints say (at a lock ψ = 0
/// and φ the fixed combination; k scaled to unit length; no axis where none is asked).
fn follow_the_hints(e: &Exercise) -> Answer {
    follow_the_printed_hints(e, crate::practice::exercise::PAPER_DECIMALS)
}

/// The same on the numbers as printed to `decimals` decimals (three on a worksheet, four in
/// the window): the student has only those.
fn follow_the_printed_hints(e: &Exercise, decimals: usize) -> Answer {
    let r = crate::formula::printed(&e.rotation(), decimals);
    let hints = e.hints_as_printed(decimals);
    let mut angles = [None; 3];
    let mut turn = None;
    let mut axis = None;
    for hint in &hints {
        // "Add 360° if it comes out negative", as the φ and ψ hints say: the sliders run from
        // 0° to 360° and would clamp a negative value.
        let full_turn = |a: f64| {
            assert!(hint.text.contains("add 360°"), "{}", hint.text);
            if a < 0.0 {
                a + std::f64::consts::TAU
            } else {
                a
            }
        };
        match &hint.gives {
            Some(Gives::Angle { index: 1, formula }) => angles[1] = Some(formula.eval(&r)),
            Some(Gives::Angle { index, formula }) => {
                angles[*index] = Some(full_turn(formula.eval(&r)))
            }
            // φ ± 0 = the fixed combination.
            Some(Gives::Lock { formula, .. }) => {
                angles[0] = Some(full_turn(formula.eval(&r)));
                angles[2] = Some(0.0);
            }
            Some(Gives::TurnAngle(formula)) => turn = Some(formula.eval(&r)),
            Some(Gives::Axis(v)) => axis = Some(v.eval(&r).normalize()),
            Some(Gives::SignedAxis { column, sign }) => {
                let k = column.eval(&r).normalize();
                axis = Some(if k.dot(sign.eval(&r)) < 0.0 { -k } else { k });
            }
            Some(Gives::Point(v)) => return Answer::Point(v.eval(&r)),
            None => {}
        }
    }
    match e {
        Exercise::FindAngles { construction, .. } => {
            let angles = angles.map(|a| a.expect("the hints give every angle"));
            let (low, high) = construction.sequence().middle_range();
            let slider = 0.0..=std::f64::consts::TAU;
            assert!(
                slider.contains(&angles[0]),
                "φ on its slider: {}",
                angles[0]
            );
            assert!(
                slider.contains(&angles[2]),
                "ψ on its slider: {}",
                angles[2]
            );
            assert!(
                (low - 1e-12..=high + 1e-12).contains(&angles[1]),
                "θ on its slider"
            );
            Answer::Rotation(construction.sequence().compose(angles))
        }
        Exercise::ReadMatrix { .. } => Answer::AxisAngle {
            angle: turn.expect("a hint gives θₖ"),
            axis: axis.unwrap_or(DVec3::ZERO),
        },
        Exercise::PredictQ { .. } => panic!("no hint gives Q"),
    }
}

#[test]
fn following_the_hints_on_the_printed_numbers_solves_every_exercise() {
    // The worksheet's sheet of the issue that found the half-turn hint failing (problems 12,
    // 84, 100, 116 and 188 of seed 2024), at three decimals and at the window's four.
    for decimals in [3, 4] {
        for index in 0..200 {
            let e = exercise(&[Kind::ReadMatrix], 2024, index);
            let f = e.check(&follow_the_printed_hints(&e, decimals));
            assert!(
                f.solved,
                "seed 2024 no. {} at {decimals} decimals: {}\nhints: {:#?}",
                index + 1,
                f.message,
                e.hints_as_printed(decimals)
                    .iter()
                    .map(|h| &h.text)
                    .collect::<Vec<_>>()
            );
        }
    }
    // A half turn about (1, 1, 1)/√3, the diagonal printed as −0.333 three times: the trace
    // the hint quotes is the sum of the printed entries, and its answer is 180°.
    let k = glam::DVec3::ONE.normalize();
    let e = Exercise::ReadMatrix {
        matrix: crate::math::axis_angle::rodrigues(k, PI),
        degenerate: Some(Degenerate::HalfTurn),
    };
    let first = &e.hints_as_printed(3)[0].text;
    assert!(
        first.contains("−0.333 + (−0.333) + (−0.333)") || first.contains("−0.999"),
        "{first}"
    );
    assert!(
        !first.contains("−1.000"),
        "the printed trace is −0.999: {first}"
    );
    let Answer::AxisAngle { angle, .. } = follow_the_printed_hints(&e, 3) else {
        panic!()
    };
    assert!((angle - PI).abs() < 1e-12, "{}", angle.to_degrees());
    // The lecture's acos alone on the same printed numbers is 1.8° off: the case the hint
    // must not send the student into.
    let printed = crate::formula::printed(&e.rotation(), 3);
    let trace = printed.x_axis.x + printed.y_axis.y + printed.z_axis.z;
    assert!((((trace - 1.0) / 2.0).acos().to_degrees() - 178.19).abs() < 0.01);
}

#[test]
fn following_the_hints_solves_every_exercise_degenerate_ones_included() {
    let mut cases = std::collections::HashMap::new();
    for seed in 0..60 {
        for index in 0..24 {
            let e = exercise(Kind::ALL, seed, index);
            for decimals in [3, 4] {
                let f = e.check(&follow_the_printed_hints(&e, decimals));
                assert!(
                    f.solved,
                    "seed {seed} no. {index} at {decimals} decimals: {e:?}\n{}",
                    f.message
                );
            }
            let answer = follow_the_hints(&e);
            let f = e.check(&answer);
            assert!(
                f.solved,
                "seed {seed} no. {index}: {:?}\n{}\nhints: {:#?}",
                e,
                f.message,
                e.hints().iter().map(|h| &h.text).collect::<Vec<_>>()
            );
            let case = match &e {
                Exercise::FindAngles {
                    construction,
                    angles,
                    ..
                } => format!("{construction:?} θ = {:.0}", angles[1].to_degrees()),
                other => format!("{:?} {:?}", other.kind(), other.degenerate()),
            };
            *cases
                .entry(if e.degenerate().is_some() {
                    case
                } else {
                    "usual".into()
                })
                .or_insert(0) += 1;
        }
    }
    // Every degenerate case was among them: both ZYZ locks, both ZYX locks, the half turn,
    // no turn, and Q = ±N.
    for case in [
        "Zyz θ = 0",
        "Zyz θ = 180",
        "Zyx θ = 90",
        "Zyx θ = -90",
        "ReadMatrix Some(HalfTurn)",
        "ReadMatrix Some(NoTurn)",
        "PredictQ Some(AtPole)",
    ] {
        assert!(
            cases.get(case).copied().unwrap_or(0) > 3,
            "{case}: {cases:?}"
        );
    }
}

#[test]
fn the_two_hints_that_misled_now_lead_to_the_answer() {
    // ZYZ at θ = 180° with φ = 100°, ψ = 20°: atan2(R₂₁, R₁₁), the old hint, gives −100°; the
    // fixed φ − ψ is 80°.
    let target = Sequence::ZYZ.compose([100f64.to_radians(), PI, 20f64.to_radians()]);
    let old = target.col(0)[1].atan2(target.col(0)[0]).to_degrees();
    assert!((old + 100.0).abs() < 1e-9, "{old}");
    let e = Exercise::FindAngles {
        construction: Construction::Zyz,
        angles: [100f64.to_radians(), PI, 20f64.to_radians()],
        target,
        degenerate: Some(Degenerate::GimbalLock),
    };
    let lock = e.hints().into_iter().find_map(|h| match h.gives {
        Some(Gives::Lock {
            formula,
            combination,
        }) => Some((formula.eval(&target), combination, h.text)),
        _ => None,
    });
    let (value, combination, text) = lock.expect("a lock hint");
    assert!((value.to_degrees() - 80.0).abs() < 1e-9, "{text}");
    assert_eq!(combination.sign(), '−', "{text}");
    assert!(text.contains("φ − ψ = atan2(−R₁₂, R₂₂)"), "{text}");
    // The half turn about k = (1, −2, 2)/3: the diagonal gives (1, 2, 2)/3, 83.6° off; the
    // hint's column gives ±k.
    let k = DVec3::new(1.0, -2.0, 2.0) / 3.0;
    let e = Exercise::ReadMatrix {
        matrix: crate::math::axis_angle::rodrigues(k, PI),
        degenerate: Some(Degenerate::HalfTurn),
    };
    let diagonal_only = DVec3::new(1.0, 2.0, 2.0) / 3.0;
    assert!((diagonal_only.dot(k).acos().to_degrees() - 83.62).abs() < 0.01);
    let Answer::AxisAngle { axis, .. } = follow_the_hints(&e) else {
        panic!()
    };
    // From the printed entries: within the checker's tolerance of ±k.
    assert!(axis.dot(k).abs() > 0.5f64.to_radians().cos(), "{axis}");
}

#[test]
fn an_angle_past_180_degrees_is_explained_as_the_turn_the_other_way() {
    let k = DVec3::new(0.0, 0.6, 0.8);
    let e = Exercise::ReadMatrix {
        matrix: crate::math::axis_angle::rodrigues(k, 100f64.to_radians()),
        degenerate: None,
    };
    let f = e.check(&Answer::AxisAngle {
        angle: 260f64.to_radians(),
        axis: -k,
    });
    assert!(!f.solved);
    assert!(
        f.message
            .contains("same turn as 100° about your k reversed")
            && f.message.contains("[0°, 180°]"),
        "{}",
        f.message
    );
    // Doing what it says, 100° about the typed k reversed, solves it.
    let followed = e.check(&Answer::AxisAngle {
        angle: 100f64.to_radians(),
        axis: k,
    });
    assert!(followed.solved, "{}", followed.message);
}

#[test]
fn an_angle_past_180_degrees_with_the_right_k_is_told_to_keep_k() {
    // 200° about the right k is 160° about −k: the inverse. The feedback follows the k typed.
    let k = DVec3::new(1.0, 2.0, 2.0) / 3.0;
    let e = Exercise::ReadMatrix {
        matrix: crate::math::axis_angle::rodrigues(k, 160f64.to_radians()),
        degenerate: None,
    };
    let f = e.check(&Answer::AxisAngle {
        angle: 200f64.to_radians(),
        axis: k * 3.0,
    });
    assert!(!f.solved);
    assert!(
        f.message.contains("give 160° and keep k") && f.message.contains("inverse"),
        "{}",
        f.message
    );
    let followed = e.check(&Answer::AxisAngle {
        angle: 160f64.to_radians(),
        axis: k * 3.0,
    });
    assert!(followed.solved, "{}", followed.message);
    // A k that is neither: the angle in range is named, and nothing about the typed k.
    let f = e.check(&Answer::AxisAngle {
        angle: 200f64.to_radians(),
        axis: DVec3::X,
    });
    assert!(f.message.contains("then check k"), "{}", f.message);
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

#[test]
fn a_ten_problem_sheet_of_all_kinds_has_each_kinds_hard_case() {
    for seed in 0..100 {
        let set: Vec<Exercise> = (0..10).map(|i| exercise(Kind::ALL, seed, i)).collect();
        for kind in Kind::ALL {
            assert!(
                set.iter()
                    .any(|e| e.kind() == *kind && e.degenerate().is_some()),
                "seed {seed}: no degenerate {kind:?} in ten"
            );
        }
        assert!(
            set.iter()
                .any(|e| e.degenerate() == Some(Degenerate::HalfTurn)),
            "seed {seed}: the half turn is the first read-matrix case"
        );
        // And a sheet of one kind has it by its third problem.
        for kind in Kind::ALL {
            assert!(
                exercise(&[*kind], seed, 2).degenerate().is_some(),
                "{kind:?}"
            );
        }
    }
}

#[test]
fn lock_targets_are_exact_and_near_ones_defeat_acos_on_paper() {
    for seed in 0..30 {
        for index in 0..24 {
            let e = exercise(&[Kind::FindAngles], seed, index);
            let Exercise::FindAngles {
                construction,
                angles,
                target,
                degenerate,
            } = &e
            else {
                panic!()
            };
            let r = |row: usize, col: usize| target.col(col - 1)[row - 1];
            let composed = construction.sequence().compose(*angles);
            assert!(crate::math::max_abs_difference(target, &composed) < 1e-15);
            if degenerate.is_some() {
                // The entries the lock makes zero are zero, not 1e−16 that atan2 would read.
                let zeros = match construction {
                    Construction::Zyz => [r(1, 3), r(2, 3), r(3, 1), r(3, 2)],
                    Construction::Zyx => [r(1, 1), r(2, 1), r(3, 2), r(3, 3)],
                };
                assert_eq!(zeros, [0.0; 4], "{e:?}");
            }
            let (low, high) = construction.sequence().middle_range();
            let theta = angles[1];
            let near = [low, high]
                .iter()
                .any(|end| ((theta - end).abs().to_degrees() - NEAR_DEG).abs() < 1e-9);
            if index % DEGENERATE_EVERY == FIRST_NEAR {
                assert!(near, "{e:?}");
                // The lecture's acos (asin for ZYX) of the entry as printed misses by ≥ 1°.
                let printed = crate::formula::printed(target, 3);
                let naive = match construction {
                    Construction::Zyz => printed.z_axis.z.clamp(-1.0, 1.0).acos(),
                    Construction::Zyx => (-printed.x_axis.z).clamp(-1.0, 1.0).asin(),
                };
                assert!((naive - theta).abs().to_degrees() >= 0.999, "{e:?}");
            }
        }
    }
}

#[test]
fn a_seed_gives_these_exercises_everywhere_and_for_ever() {
    // Pinned: seed 2024's first six, as a class was handed them. A change to the generator
    // that moves them breaks every sheet already printed: it must be deliberate, and this
    // table updated with it.
    let pinned: [(Kind, [f64; 3]); 6] = [
        (Kind::FindAngles, [-0.604023, -0.697130, -0.386220]),
        (Kind::ReadMatrix, [0.213212, 0.579228, -0.786788]),
        (Kind::PredictQ, [0.212012, -0.965926, -0.148453]),
        (Kind::FindAngles, [-0.766052, -0.642777, -0.001521]),
        (Kind::ReadMatrix, [-0.777642, -0.432776, -0.456046]),
        (Kind::PredictQ, [0.906170, 0.422618, 0.015817]),
    ];
    for (i, (kind, first_row)) in pinned.into_iter().enumerate() {
        let e = exercise(&[], 2024, i as u64);
        assert_eq!(e.kind(), kind, "no. {i}");
        let row = crate::math::rows_of(&e.rotation())[0];
        for (got, want) in row.iter().zip(first_row) {
            assert!((got - want).abs() < 5e-7, "no. {i}: {row:?}");
        }
    }
}
