//! Property tests: composing the angles a decomposition returns rebuilds the rotation, for
//! all 24 conventions, on random rotations and within 1e-12…1e-3 of every singularity; and
//! glam's own Euler code agrees wherever it covers the same convention.

use eulerlab::math::euler::Frame;
use eulerlab::math::quaternion::quaternion_from_matrix;
use eulerlab::math::{AxisAngle, Sequence, max_abs_difference};
use glam::{DMat3, DQuat, EulerRot};
use proptest::prelude::*;
use std::f64::consts::{PI, TAU};

/// A rotation uniform on SO(3), from three uniform numbers (Shoemake's method).
fn uniform_rotation() -> impl Strategy<Value = DMat3> {
    (0.0..1.0f64, 0.0..TAU, 0.0..TAU).prop_map(|(u, a, b)| {
        let (r1, r2) = ((1.0 - u).sqrt(), u.sqrt());
        DMat3::from_quat(DQuat::from_xyzw(
            r1 * a.sin(),
            r1 * a.cos(),
            r2 * b.sin(),
            r2 * b.cos(),
        ))
    })
}

fn any_sequence() -> impl Strategy<Value = Sequence> {
    (0..24usize).prop_map(|i| Sequence::all()[i])
}

/// A distance from a singularity, log-uniform in 1e-12…1e-3, either side.
fn near_singular_offset() -> impl Strategy<Value = f64> {
    (-12.0..-3.0f64, any::<bool>()).prop_map(|(exp, neg)| {
        if neg {
            -10f64.powf(exp)
        } else {
            10f64.powf(exp)
        }
    })
}

const REBUILD: f64 = 4e-15;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn decompose_then_compose_is_identity(r in uniform_rotation(), s in any_sequence()) {
        let e = s.decompose(&r);
        prop_assert!(max_abs_difference(&e.matrix(), &r) < REBUILD);
        let (lo, hi) = s.middle_range();
        prop_assert!((lo..=hi).contains(&e.angles[1]));
        prop_assert!((0.0..TAU).contains(&e.angles[0]) && (0.0..TAU).contains(&e.angles[2]));
    }

    #[test]
    fn decompose_is_exact_near_every_singularity(
        s in any_sequence(),
        which in 0..2usize,
        offset in near_singular_offset(),
        a in 0.0..TAU,
        c in 0.0..TAU,
    ) {
        let r = s.compose([a, s.lock_angles()[which] + offset, c]);
        let e = s.decompose(&r);
        let err = max_abs_difference(&e.matrix(), &r);
        prop_assert!(err < REBUILD, "{} offset {:e}: {:e}", s, offset, err);
        prop_assert!(e.gimbal_lock.is_none());
    }

    #[test]
    fn at_lock_the_whole_family_rebuilds(s in any_sequence(), which in 0..2usize, a in 0.0..TAU, c in 0.0..TAU, t in 0.0..TAU) {
        let r = s.compose([a, s.lock_angles()[which], c]);
        let e = s.decompose(&r);
        let lock = e.gimbal_lock.expect("at lock");
        prop_assert_eq!(e.angles[2], 0.0);
        prop_assert!(max_abs_difference(&e.matrix(), &r) < REBUILD);
        let member = s.compose(lock.family(e.angles[1], t));
        prop_assert!(max_abs_difference(&member, &r) < 1e-14);
    }

    #[test]
    fn angles_come_back_where_they_are_unique(s in any_sequence(), a in 0.0..TAU, b in 0.01..(PI - 0.01), c in 0.0..TAU) {
        let (lo, _) = s.middle_range();
        let middle = lo + b;
        let e = s.decompose(&s.compose([a, middle, c]));
        let gap = |x: f64, y: f64| { let d = (x - y).rem_euclid(TAU); d.min(TAU - d) };
        prop_assert!(gap(e.angles[0], a) < 1e-12 && (e.angles[1] - middle).abs() < 1e-12 && gap(e.angles[2], c) < 1e-12);
    }

    #[test]
    fn axis_angle_rebuilds(r in uniform_rotation()) {
        let aa = AxisAngle::from_matrix(&r);
        prop_assert!(max_abs_difference(&aa.matrix(), &r) < REBUILD);
        prop_assert!((aa.axis.length() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn axis_angle_rebuilds_near_half_turn(offset in near_singular_offset(), r in uniform_rotation()) {
        let k = AxisAngle::from_matrix(&r).axis;
        let x = eulerlab::math::axis_angle::rodrigues(k, PI - offset.abs());
        let aa = AxisAngle::from_matrix(&x);
        prop_assert!(max_abs_difference(&aa.matrix(), &x) < REBUILD);
    }

    #[test]
    fn quaternion_round_trips(r in uniform_rotation()) {
        let q = quaternion_from_matrix(&r);
        prop_assert!(q.w >= 0.0);
        prop_assert!(max_abs_difference(&DMat3::from_quat(q), &r) < REBUILD);
    }

    #[test]
    fn glam_composes_the_same(s in any_sequence(), a in -PI..PI, b in -PI..PI, c in -PI..PI) {
        let glams = DMat3::from_euler(glam_rot(s), a, b, c);
        prop_assert!(max_abs_difference(&glams, &s.compose([a, b, c])) < 1e-15);
    }

    #[test]
    fn glam_decomposes_the_same_away_from_lock(s in any_sequence(), r in uniform_rotation()) {
        let ours = s.decompose(&r);
        prop_assume!(ours.lock_distance > 1e-3);
        let (ga, gb, gc) = DQuat::from_mat3(&r).to_euler(glam_rot(s));
        let theirs = canonical(s, [ga, gb, gc]);
        for (x, y) in ours.angles.iter().zip(theirs) {
            let d = (x - y).rem_euclid(TAU);
            prop_assert!(d.min(TAU - d) < 1e-9, "{}: {:?} vs {:?}", s, ours.angles, theirs);
        }
    }
}

/// glam's name for the same convention.
fn glam_rot(s: Sequence) -> EulerRot {
    use EulerRot::*;
    let name = s.name().to_ascii_uppercase();
    let intrinsic = s.frame == Frame::Intrinsic;
    let table = [
        ("ZYX", ZYX, ZYXEx),
        ("ZXY", ZXY, ZXYEx),
        ("YXZ", YXZ, YXZEx),
        ("YZX", YZX, YZXEx),
        ("XYZ", XYZ, XYZEx),
        ("XZY", XZY, XZYEx),
        ("ZYZ", ZYZ, ZYZEx),
        ("ZXZ", ZXZ, ZXZEx),
        ("YXY", YXY, YXYEx),
        ("YZY", YZY, YZYEx),
        ("XYX", XYX, XYXEx),
        ("XZX", XZX, XZXEx),
    ];
    let (_, i, e) = table
        .into_iter()
        .find(|(n, _, _)| *n == name)
        .expect("all 12 in glam");
    if intrinsic { i } else { e }
}

/// Another triple for the same rotation, moved into this project's ranges.
fn canonical(s: Sequence, [a, b, c]: [f64; 3]) -> [f64; 3] {
    let (lo, hi) = s.middle_range();
    let (a, b, c) = if (lo..=hi).contains(&b) {
        (a, b, c)
    } else if s.is_proper() {
        (a + PI, -b, c + PI)
    } else if b > hi {
        (a + PI, PI - b, c + PI)
    } else {
        (a + PI, -PI - b, c + PI)
    };
    [a.rem_euclid(TAU), b, c.rem_euclid(TAU)]
}
