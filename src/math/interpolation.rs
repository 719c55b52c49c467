//! Moving from one orientation to another, three ways: linearly in ZYZ angles, linearly in
//! ZYX angles, and slerp, the one turn about one axis that Euler's theorem gives for the
//! difference of the two: `R(t) = A exp(t log(Aᵀ B))`.

use super::axis_angle::{half_turn_sign_convention, rodrigues};
use super::quaternion::quaternion_from_matrix;
use super::{Sequence, wrap_full_turn};
use glam::{DMat3, DVec3};
use std::f64::consts::{PI, TAU};

/// How the orientations between the two ends are made.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, strum::VariantArray, strum::IntoStaticStr)]
#[strum(serialize_all = "lowercase")]
pub enum Method {
    /// One turn about one fixed axis (the shortest way).
    Slerp,
    /// φ, θ, ψ of `Rz(φ) Ry(θ) Rz(ψ)` each moved at a constant rate.
    Zyz,
    /// φ, θ, ψ of `Rz(φ) Ry(θ) Rx(ψ)` each moved at a constant rate.
    Zyx,
}

impl Method {
    pub const ALL: &'static [Method] = <Method as strum::VariantArray>::VARIANTS;

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The Euler sequence whose angles are moved linearly; `None` for slerp.
    pub fn sequence(self) -> Option<Sequence> {
        match self {
            Method::Slerp => None,
            Method::Zyz => Some(Sequence::ZYZ),
            Method::Zyx => Some(Sequence::ZYX),
        }
    }
}

/// An interpolation method that does not exist.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown method '{0}' (known: slerp, zyz, zyx)")]
pub struct UnknownMethod(pub String);

impl std::str::FromStr for Method {
    type Err = UnknownMethod;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Method::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s.trim())
            .ok_or_else(|| UnknownMethod(crate::shown::shown_text(s.trim())))
    }
}

/// The path from `from` to `to` by one method, ready to be sampled at any `t ∈ [0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interpolation {
    pub from: DMat3,
    pub to: DMat3,
    pub method: Method,
    /// Slerp: the unit axis and angle of `Aᵀ B` (the short way). Euler methods: unused.
    turn: (DVec3, f64),
    /// Euler methods: the start angles and their changes (φ and ψ the short way round).
    angles: ([f64; 3], [f64; 3]),
}

/// The signed change from `a` to `b` the short way round a full turn, in `(−π, π]`.
pub fn short_way(a: f64, b: f64) -> f64 {
    let d = wrap_full_turn(b - a);
    if d > PI { d - TAU } else { d }
}

/// The unit axis and the angle in `[0, π]` of a rotation, from its quaternion taken with
/// `w ≥ 0` (so the turn is the short one). At the half turn the axis follows the sign
/// convention of Euler's theorem; at no turn it is z.
pub fn short_turn(r: &DMat3) -> (DVec3, f64) {
    let q = quaternion_from_matrix(r);
    let v = DVec3::new(q.x, q.y, q.z);
    let angle = 2.0 * v.length().atan2(q.w);
    match v.try_normalize() {
        Some(axis) if q.w == 0.0 => (half_turn_sign_convention(axis), angle),
        Some(axis) => (axis, angle),
        None => (DVec3::Z, 0.0),
    }
}

/// The angle of the rotation that carries `a` onto `b`: the angle of `Aᵀ B`, in `[0, π]`.
pub fn angle_between(a: &DMat3, b: &DMat3) -> f64 {
    short_turn(&(a.transpose() * *b)).1
}

impl Interpolation {
    pub fn new(from: DMat3, to: DMat3, method: Method) -> Interpolation {
        Interpolation::with_angles(from, to, method, [None, None])
    }

    /// The same, an Euler method starting or ending at the angles given (`typed`, in the
    /// method's sequence) rather than those read back from the matrix: at a lock only those
    /// keep the φ and ψ the user wrote.
    pub fn with_angles(
        from: DMat3,
        to: DMat3,
        method: Method,
        typed: [Option<[f64; 3]>; 2],
    ) -> Interpolation {
        let turn = short_turn(&(from.transpose() * to));
        let angles = match method.sequence() {
            None => ([0.0; 3], [0.0; 3]),
            Some(sequence) => {
                let a = typed[0].unwrap_or_else(|| sequence.decompose(&from).angles);
                let b = typed[1].unwrap_or_else(|| sequence.decompose(&to).angles);
                let change = [short_way(a[0], b[0]), b[1] - a[1], short_way(a[2], b[2])];
                (a, change)
            }
        };
        Interpolation {
            from,
            to,
            method,
            turn,
            angles,
        }
    }

    /// The orientation at `t` (0 gives `from`, 1 gives `to`).
    pub fn at(&self, t: f64) -> DMat3 {
        match self.method.sequence() {
            None => {
                let (axis, angle) = self.turn;
                self.from * rodrigues(axis, t * angle)
            }
            Some(sequence) => sequence.compose(self.euler_angles_at(t)),
        }
    }

    /// The Euler methods' angles at `t` (radians); for slerp, those of its orientation.
    pub fn euler_angles_at(&self, t: f64) -> [f64; 3] {
        match self.method.sequence() {
            None => Sequence::ZYZ.decompose(&self.at(t)).angles,
            Some(_) => {
                let (start, change) = self.angles;
                [0, 1, 2].map(|i| start[i] + t * change[i])
            }
        }
    }

    /// `steps` orientations from `from` to `to`, both ends included (`steps ≥ 2`).
    pub fn samples(&self, steps: usize) -> Vec<(f64, DMat3)> {
        let last = steps.max(2) - 1;
        (0..=last)
            .map(|i| {
                let t = i as f64 / last as f64;
                (t, self.at(t))
            })
            .collect()
    }

    /// How far the path turns in all, the sum of the angles between orientations close
    /// together along it (its length in the rotation group). Slerp's is the angle of
    /// `Aᵀ B`, the least any path can turn.
    pub fn total_angle(&self) -> f64 {
        // The turns between neighbouring samples fall short of a curved path's length by a
        // part in h²; two sample counts and Richardson's step cancel that term, leaving h⁴
        // (better than 1e−9 of the length; slerp's one turn is exact either way).
        const PIECES: usize = 720;
        let chords = |pieces: usize| -> f64 {
            self.samples(pieces + 1)
                .windows(2)
                .map(|w| angle_between(&w[0].1, &w[1].1))
                .sum()
        };
        let (coarse, fine) = (chords(PIECES), chords(2 * PIECES));
        (4.0 * fine - coarse) / 3.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;
    use crate::math::rotation::{rx, ry, rz};

    #[test]
    fn an_euler_path_s_length_is_right_to_its_printed_decimals() {
        // Against 200 000 chords, whose shortfall (a part in h²) is below 1e−10 rad.
        let path = Interpolation::new(
            Sequence::ZYZ.compose([30f64, 0.0, 60.0].map(f64::to_radians)),
            Sequence::ZYZ.compose([90f64, 90.0, 0.0].map(f64::to_radians)),
            Method::Zyz,
        );
        let fine: f64 = path
            .samples(200_001)
            .windows(2)
            .map(|w| angle_between(&w[0].1, &w[1].1))
            .sum();
        assert!(
            (path.total_angle() - fine).abs().to_degrees() < 5e-7,
            "{}",
            fine.to_degrees()
        );
    }

    fn lecture() -> DMat3 {
        Sequence::ZYZ.compose([30f64, 45.0, 60.0].map(f64::to_radians))
    }

    #[test]
    fn every_method_starts_and_ends_at_the_ends() {
        let (a, b) = (rx(0.3) * ry(-0.4), lecture());
        for &method in Method::ALL {
            let path = Interpolation::new(a, b, method);
            assert!(max_abs_difference(&path.at(0.0), &a) < 1e-14, "{method:?}");
            assert!(max_abs_difference(&path.at(1.0), &b) < 1e-14, "{method:?}");
        }
    }

    #[test]
    fn slerp_turns_about_one_axis_at_a_constant_rate() {
        let (a, b) = (rz(0.2), lecture());
        let path = Interpolation::new(a, b, Method::Slerp);
        let whole = angle_between(&a, &b);
        for t in [0.1, 0.25, 0.5, 0.9] {
            assert!((angle_between(&a, &path.at(t)) - t * whole).abs() < 1e-13);
        }
        assert!((path.total_angle() - whole).abs() < 1e-9);
    }

    #[test]
    fn euler_paths_turn_further_than_slerp() {
        let (a, b) = (DMat3::IDENTITY, lecture());
        let slerp = Interpolation::new(a, b, Method::Slerp).total_angle();
        for method in [Method::Zyz, Method::Zyx] {
            let euler = Interpolation::new(a, b, method).total_angle();
            assert!(euler > slerp + 1e-3, "{method:?}: {euler} vs {slerp}");
        }
    }

    #[test]
    fn slerp_takes_the_short_way_and_handles_equal_and_opposite_ends() {
        // 350° about z is 10° the other way.
        let path = Interpolation::new(DMat3::IDENTITY, rz(350f64.to_radians()), Method::Slerp);
        assert!((path.total_angle() - 10f64.to_radians()).abs() < 1e-9);
        assert!(max_abs_difference(&path.at(0.5), &rz(-5f64.to_radians())) < 1e-14);
        // Equal ends: the path stays put.
        let still = Interpolation::new(lecture(), lecture(), Method::Slerp);
        assert!(max_abs_difference(&still.at(0.5), &lecture()) < 1e-14);
        // Opposite ends (a half turn apart): one of the two half turns, about a fixed axis.
        let half = Interpolation::new(DMat3::IDENTITY, rx(PI), Method::Slerp);
        assert!(max_abs_difference(&half.at(0.5), &rx(PI / 2.0)) < 1e-14);
        assert!(max_abs_difference(&half.at(1.0), &rx(PI)) < 1e-14);
    }

    #[test]
    fn euler_angles_go_the_short_way_round() {
        let a = Sequence::ZYZ.compose([350f64, 40.0, 10.0].map(f64::to_radians));
        let b = Sequence::ZYZ.compose([10f64, 60.0, 350.0].map(f64::to_radians));
        let path = Interpolation::new(a, b, Method::Zyz);
        let mid = path
            .euler_angles_at(0.5)
            .map(|x| wrap_full_turn(x).to_degrees());
        assert!(mid[0] < 1e-9 || (mid[0] - 360.0).abs() < 1e-9);
        assert!((mid[1] - 50.0).abs() < 1e-9);
        assert!(mid[2] < 1e-9 || (mid[2] - 360.0).abs() < 1e-9);
    }

    #[test]
    fn methods_parse_by_name() {
        assert_eq!("zyx".parse::<Method>().unwrap(), Method::Zyx);
        assert_eq!(
            "lerp".parse::<Method>().unwrap_err().to_string(),
            "unknown method 'lerp' (known: slerp, zyz, zyx)"
        );
    }
}
