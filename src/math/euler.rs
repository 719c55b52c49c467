//! The 24 Euler-angle conventions (6 proper Euler and 6 Tait–Bryan axis sequences, each read
//! intrinsically or extrinsically): composition, and one general decomposition for all of
//! them, robust at and near gimbal lock.

use super::quaternion::scaled_quaternion_xyzw;
use super::rotation::{Axis, elementary};
use super::{SINGULAR_TOLERANCE, wrap_full_turn};
use glam::DMat3;
use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt;

/// Whether the axes of a sequence move with the body or stay fixed in the base frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// About the moving (body) axes: `ABC` with angles `(a, b, c)` is `R_A(a) R_B(b) R_C(c)`.
    Intrinsic,
    /// About the fixed (base) axes: `abc` with angles `(a, b, c)` is `R_C(c) R_B(b) R_A(a)`.
    Extrinsic,
}

/// An axis sequence and how it is read, written as SciPy writes it: upper case intrinsic
/// (`ZYZ`), lower case extrinsic (`zyz`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Sequence {
    pub axes: [Axis; 3],
    pub frame: Frame,
}

/// Why a sequence name is not one of the 24.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SequenceError {
    #[error(
        "unknown Euler sequence '{0}': give three of x, y, z, all upper case (intrinsic, e.g. ZYZ) or all lower case (extrinsic, e.g. zyz)"
    )]
    Malformed(String),
    #[error("unknown Euler sequence '{0}': two neighbouring axes are the same")]
    RepeatedAxis(String),
}

/// A second turn about the axis just used would merge with it: such sequences do not exist.
fn neighbours_differ(axes: &[Axis; 3]) -> bool {
    axes[0] != axes[1] && axes[1] != axes[2]
}

impl Sequence {
    /// The lecture's Euler angles: `R = Rz(φ) Ry(θ) Rz(ψ)`.
    pub const ZYZ: Sequence = Sequence::intrinsic([Axis::Z, Axis::Y, Axis::Z]);
    /// The lecture's Tait–Bryan angles: `R = Rz(φ) Ry(θ) Rx(ψ)`.
    pub const ZYX: Sequence = Sequence::intrinsic([Axis::Z, Axis::Y, Axis::X]);

    pub const fn intrinsic(axes: [Axis; 3]) -> Sequence {
        Sequence {
            axes,
            frame: Frame::Intrinsic,
        }
    }

    /// All 24 conventions: the 12 axis sequences, intrinsic then extrinsic.
    pub fn all() -> Vec<Sequence> {
        let mut out = Vec::with_capacity(24);
        for frame in [Frame::Intrinsic, Frame::Extrinsic] {
            for a in Axis::ALL {
                for b in Axis::ALL {
                    for c in Axis::ALL {
                        let axes = [a, b, c];
                        if neighbours_differ(&axes) {
                            out.push(Sequence { axes, frame });
                        }
                    }
                }
            }
        }
        out
    }

    /// Proper Euler (first and last axis the same) rather than Tait–Bryan.
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }

    /// The range of the middle angle: `[0, π]` for proper Euler, `[−π/2, π/2]` for Tait–Bryan.
    /// The first and last angles are always in `[0, 2π)`.
    pub fn middle_range(&self) -> (f64, f64) {
        if self.is_proper() {
            (0.0, PI)
        } else {
            (-FRAC_PI_2, FRAC_PI_2)
        }
    }

    /// The middle angles at which the sequence is in gimbal lock.
    pub fn lock_angles(&self) -> [f64; 2] {
        if self.is_proper() {
            [0.0, PI]
        } else {
            [-FRAC_PI_2, FRAC_PI_2]
        }
    }

    /// The name as SciPy writes it.
    pub fn name(&self) -> String {
        self.axes
            .iter()
            .map(|a| match self.frame {
                Frame::Intrinsic => a.letter().to_ascii_uppercase(),
                Frame::Extrinsic => a.letter(),
            })
            .collect()
    }

    /// The rotation with these angles (radians, in the order of the axes as written).
    pub fn compose(&self, angles: [f64; 3]) -> DMat3 {
        let [r0, r1, r2] = [0, 1, 2].map(|i| elementary(self.axes[i], angles[i]));
        match self.frame {
            Frame::Intrinsic => r0 * r1 * r2,
            Frame::Extrinsic => r2 * r1 * r0,
        }
    }

    /// The angles of a rotation in this convention.
    ///
    /// One algorithm serves all 24 conventions: the quaternion method of Bernardes and
    /// Viollet (PLoS ONE 17(11), 2022), which works on the extrinsic reading, so an intrinsic
    /// sequence is decomposed as its reversed extrinsic twin. The middle angle comes from
    /// `2·atan2(‖(c, d)‖, ‖(a, b)‖)` and the outer two from the half sum `atan2(b, a)` and half
    /// difference `atan2(d, c)`: no `acos`, nothing divided by a small number, and near
    /// gimbal lock the poorly determined half is weighted by the small factor that makes it
    /// so. Every result rebuilds its input to rounding.
    pub fn decompose(&self, r: &DMat3) -> EulerAngles {
        // Every step below is a ratio or an atan2: the quaternion's scale does not matter.
        let quat = scaled_quaternion_xyzw(r);
        // The extrinsic reading: R = R_e2(t2) R_e1(t1) R_e0(t0).
        let extrinsic_axes = match self.frame {
            Frame::Extrinsic => self.axes,
            Frame::Intrinsic => [self.axes[2], self.axes[1], self.axes[0]],
        };
        let i = extrinsic_axes[0].index();
        let j = extrinsic_axes[1].index();
        let proper = self.is_proper();
        let k = if proper {
            3 - i - j
        } else {
            extrinsic_axes[2].index()
        };
        // +1 for an even permutation (i, j, k), −1 for an odd one.
        let sign =
            ((i as i32 - j as i32) * (j as i32 - k as i32) * (k as i32 - i as i32) / 2) as f64;
        let (a, b, c, d) = if proper {
            (quat[3], quat[i], quat[j], quat[k] * sign)
        } else {
            (
                quat[3] - quat[j],
                quat[i] + quat[k] * sign,
                quat[j] + quat[3],
                quat[k] * sign - quat[i],
            )
        };
        // Plain square roots: the components are at most 4 in size, and a norm small enough
        // to underflow is far inside the lock tolerance.
        let near = (c * c + d * d).sqrt();
        let far = (a * a + b * b).sqrt();
        // The distance to the nearer singularity, from the smaller of the two norms over the
        // larger: exact at both ends.
        let near_zero = near <= far;
        let lock_distance = 2.0 * near.min(far).atan2(near.max(far));
        let middle_raw = if near_zero {
            lock_distance
        } else {
            PI - lock_distance
        };
        let half_sum = b.atan2(a);
        let half_diff = d.atan2(c);

        let locked = lock_distance <= SINGULAR_TOLERANCE;
        let (mut first, mut third) = if !locked {
            (half_sum - half_diff, half_sum + half_diff)
        } else {
            // Only one combination of the outer angles is fixed; the angle written last
            // (the lecture's ψ) is set to zero and the other takes the whole turn.
            let whole = if near_zero {
                2.0 * half_sum
            } else {
                2.0 * half_diff
            };
            match self.frame {
                Frame::Extrinsic if near_zero => (whole, 0.0),
                Frame::Extrinsic => (-whole, 0.0),
                Frame::Intrinsic => (0.0, whole),
            }
        };
        let mut middle = middle_raw;
        if !proper {
            third *= sign;
            middle -= FRAC_PI_2;
        }
        // (first, middle, third) belong to the extrinsic axes; put them in written order.
        if self.frame == Frame::Intrinsic {
            std::mem::swap(&mut first, &mut third);
        }
        let angles = [wrap_full_turn(first), middle, wrap_full_turn(third)];
        let gimbal_lock = locked.then(|| GimbalLock::of(self, angles));
        EulerAngles {
            sequence: *self,
            angles,
            gimbal_lock,
            lock_distance,
        }
    }
}

impl fmt::Display for Sequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name())
    }
}

impl std::str::FromStr for Sequence {
    type Err = SequenceError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let letters: Vec<char> = s.chars().collect();
        let malformed = || SequenceError::Malformed(crate::shown::shown_text(s));
        if letters.len() != 3 {
            return Err(malformed());
        }
        let frame = if letters.iter().all(|c| c.is_ascii_uppercase()) {
            Frame::Intrinsic
        } else if letters.iter().all(|c| c.is_ascii_lowercase()) {
            Frame::Extrinsic
        } else {
            return Err(malformed());
        };
        let mut axes = [Axis::X; 3];
        for (slot, letter) in axes.iter_mut().zip(&letters) {
            *slot = Axis::from_letter(*letter).ok_or_else(malformed)?;
        }
        if !neighbours_differ(&axes) {
            return Err(SequenceError::RepeatedAxis(crate::shown::shown_text(s)));
        }
        Ok(Sequence { axes, frame })
    }
}

/// Which combination of the outer angles `a` (first written) and `c` (last written) is
/// fixed at gimbal lock.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Combination {
    /// `a + c` is fixed: the two outer turns are about the same axis, the same way.
    Sum,
    /// `a − c` is fixed: the two outer turns are about the same axis, opposite ways.
    Difference,
}

impl Combination {
    /// The sign between the two outer angles' names, as set in text: `+` or `−` (a true
    /// minus sign).
    pub fn sign(self) -> char {
        match self {
            Combination::Sum => '+',
            Combination::Difference => '−',
        }
    }

    /// The same sign in ASCII, for JSON that scripts read.
    pub fn ascii_sign(self) -> char {
        match self {
            Combination::Sum => '+',
            Combination::Difference => '-',
        }
    }

    /// "first ± last", as set in text.
    pub fn between(self, first: &str, last: &str) -> String {
        format!("{first} {} {last}", self.sign())
    }
}

/// Gimbal lock: the first and last rotation axes coincide, so only `a ± c` is fixed and
/// every triple of the family `family(t)` gives the same matrix.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct GimbalLock {
    pub combination: Combination,
    /// The value of the fixed combination, in `[0, 2π)`.
    pub value: f64,
}

impl GimbalLock {
    fn of(sequence: &Sequence, angles: [f64; 3]) -> GimbalLock {
        let [first, middle, last] = sequence.axes;
        // The axis of the third turn, carried by the middle turn, lies along the axis of
        // the first (intrinsic reading); in the extrinsic reading the roles swap.
        let (carried, along) = match sequence.frame {
            Frame::Intrinsic => (last, first),
            Frame::Extrinsic => (first, last),
        };
        let alignment = (elementary(middle, angles[1]) * carried.unit()).dot(along.unit());
        let combination = if alignment > 0.0 {
            Combination::Sum
        } else {
            Combination::Difference
        };
        let value = match combination {
            Combination::Sum => angles[0] + angles[2],
            Combination::Difference => angles[0] - angles[2],
        };
        GimbalLock {
            combination,
            value: wrap_full_turn(value),
        }
    }

    /// The member of the family of equivalent triples whose last angle is `t`.
    pub fn family(&self, middle: f64, t: f64) -> [f64; 3] {
        let first = match self.combination {
            Combination::Sum => self.value - t,
            Combination::Difference => self.value + t,
        };
        [wrap_full_turn(first), middle, wrap_full_turn(t)]
    }
}

/// The angles of a rotation in one convention.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    pub sequence: Sequence,
    /// Radians, in the order of the axes as written: outer angles in `[0, 2π)`, the middle
    /// one in `sequence.middle_range()`.
    pub angles: [f64; 3],
    /// Present when the rotation is at gimbal lock (to within `SINGULAR_TOLERANCE`); the
    /// last angle is then 0.
    pub gimbal_lock: Option<GimbalLock>,
    /// How far (radians of the middle angle) the rotation is from gimbal lock.
    pub lock_distance: f64,
}

impl EulerAngles {
    /// The rotation these angles stand for.
    pub fn matrix(&self) -> DMat3 {
        self.sequence.compose(self.angles)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;
    use crate::math::rotation::{rx, ry, rz};

    #[test]
    fn parses_names_as_scipy_writes_them() {
        let s: Sequence = "ZXZ".parse().unwrap();
        assert_eq!(s.axes, [Axis::Z, Axis::X, Axis::Z]);
        assert_eq!(s.frame, Frame::Intrinsic);
        let s: Sequence = "xyz".parse().unwrap();
        assert_eq!(s.frame, Frame::Extrinsic);
        assert_eq!(s.name(), "xyz");
        for bad in ["", "ZY", "ZYZY", "ZyZ", "ZWZ", "ZZY", "xyy", "Z Y"] {
            assert!(bad.parse::<Sequence>().is_err(), "{bad}");
        }
        assert!(matches!(
            "ZZY".parse::<Sequence>(),
            Err(SequenceError::RepeatedAxis(_))
        ));
    }

    #[test]
    fn there_are_24_conventions() {
        let all = Sequence::all();
        assert_eq!(all.len(), 24);
        assert_eq!(all.iter().filter(|s| s.is_proper()).count(), 12);
        for s in &all {
            assert_eq!(s.name().parse::<Sequence>().unwrap(), *s);
        }
    }

    #[test]
    fn lecture_sequences_compose_as_written() {
        let (p, t, s) = (0.5, 0.8, 1.1);
        assert_eq!(Sequence::ZYZ.compose([p, t, s]), rz(p) * ry(t) * rz(s));
        assert_eq!(Sequence::ZYX.compose([p, t, s]), rz(p) * ry(t) * rx(s));
        let zyx_fixed: Sequence = "zyx".parse().unwrap();
        assert_eq!(zyx_fixed.compose([p, t, s]), rx(s) * ry(t) * rz(p));
    }

    #[test]
    fn decomposes_the_lecture_example() {
        let angles = [30f64, 45.0, 60.0].map(f64::to_radians);
        let r = Sequence::ZYZ.compose(angles);
        let e = Sequence::ZYZ.decompose(&r);
        for (got, want) in e.angles.iter().zip(angles) {
            assert!((got - want).abs() < 1e-14);
        }
        assert!(e.gimbal_lock.is_none());
    }

    #[test]
    fn zyz_lock_at_zero_fixes_the_sum() {
        let r = Sequence::ZYZ.compose([0.5, 0.0, 0.25]);
        let e = Sequence::ZYZ.decompose(&r);
        let lock = e.gimbal_lock.expect("locked");
        assert_eq!(lock.combination, Combination::Sum);
        assert!((lock.value - 0.75).abs() < 1e-15);
        assert_eq!(e.angles[2], 0.0);
        for t in [0.0, 1.0, 4.0] {
            let m = Sequence::ZYZ.compose(lock.family(e.angles[1], t));
            assert!(max_abs_difference(&m, &r) < 1e-15);
        }
    }

    #[test]
    fn zyz_lock_at_half_turn_fixes_the_difference() {
        let r = Sequence::ZYZ.compose([0.5, PI, 0.25]);
        let e = Sequence::ZYZ.decompose(&r);
        let lock = e.gimbal_lock.expect("locked");
        assert_eq!(lock.combination, Combination::Difference);
        assert!((lock.value - 0.25).abs() < 1e-15);
        assert!((e.angles[1] - PI).abs() < 1e-15);
        assert!(max_abs_difference(&e.matrix(), &r) < 1e-15);
    }

    #[test]
    fn zyx_lock_at_plus_and_minus_ninety() {
        let up = Sequence::ZYX.decompose(&Sequence::ZYX.compose([0.5, FRAC_PI_2, 0.25]));
        assert_eq!(up.gimbal_lock.unwrap().combination, Combination::Difference);
        let down = Sequence::ZYX.decompose(&Sequence::ZYX.compose([0.5, -FRAC_PI_2, 0.25]));
        assert_eq!(down.gimbal_lock.unwrap().combination, Combination::Sum);
        assert!((down.gimbal_lock.unwrap().value - 0.75).abs() < 1e-15);
    }

    #[test]
    fn near_lock_is_not_lock_and_still_rebuilds() {
        for s in Sequence::all() {
            for lock in s.lock_angles() {
                for eps in [1e-12, -1e-12, 1e-9, 1e-6] {
                    let middle = lock + eps;
                    let r = s.compose([1.0, middle, 2.0]);
                    let e = s.decompose(&r);
                    assert!(e.gimbal_lock.is_none() || eps.abs() < 1e-15, "{s} {middle}");
                    let err = max_abs_difference(&e.matrix(), &r);
                    assert!(err < 2e-15, "{s} middle {middle}: {err:e}");
                }
            }
        }
    }
}
