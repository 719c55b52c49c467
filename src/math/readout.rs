//! One reading of a rotation, computed once from R: every representation the program shows
//! (both lecture conventions, Euler's axis and angle, the quaternion, Q) and what the
//! formulas cannot say at the singular places. `convert`, the panel and the scene's captions
//! each format it in their own way; none of them decomposes R again.

use super::euler::{EulerAngles, GimbalLock};
use super::lecture::{IsotropyCheck, NORTH_POLE, Recovery, isotropy_check, recovery};
use super::quaternion::quaternion_from_matrix;
use super::{AxisAngle, Sequence};
use glam::{DMat3, DQuat, DVec3};

/// Everything shown about one rotation, in radians.
#[derive(Clone, Debug, PartialEq)]
pub struct Readout {
    pub rotation: DMat3,
    /// R = Rz(φ) Ry(θ) Rz(ψ).
    pub zyz: EulerAngles,
    /// R = Rz(φ) Ry(θ) Rx(ψ).
    pub zyx: EulerAngles,
    pub axis_angle: AxisAngle,
    /// Scalar first in the program's output, `w ≥ 0`.
    pub quaternion: DQuat,
    /// Q = R N.
    pub north_pole_image: DVec3,
    /// The lecture's recovery of θ and k from X, step by step.
    pub recovery: Recovery,
    /// The isotropy step: T = Ry(θ)ᵀ Rz(φ)ᵀ X = Rz(ψ).
    pub isotropy: IsotropyCheck,
}

/// Something the formulas cannot say at a singular place, and what holds instead.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Caveat {
    /// The outer turns of `sequence` are about one axis: only `lock.combination` of the
    /// first and last angles is fixed (the last is set to 0); `middle` is the middle angle.
    GimbalLock {
        sequence: Sequence,
        middle: f64,
        lock: GimbalLock,
    },
    /// θ = 0: R = I, and every axis k works.
    NoAxis,
    /// θ = 180°: sin θ = 0, k comes from the symmetric part, and k and −k are both right.
    HalfTurn,
}

/// Within this many degrees of a lock angle (and not at it) a decomposition is near gimbal
/// lock: there a small turn of R can move the outer angles 1/sin 5° ≈ 11.5 times as far or
/// more (the wrist singularity). The rotation itself loses nothing; the angle map loses rank.
pub const NEAR_LOCK_DEG: f64 = 5.0;

/// A middle angle close to, but not at, a lock.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NearLock {
    /// The lock angle it is near (radians): 0 or π for proper Euler, ±π/2 for Tait–Bryan.
    pub lock: f64,
    /// How far the middle angle is from it (radians, > 0).
    pub distance: f64,
    /// How many times as far as R a small turn can move the outer angles: 1 / sin(distance).
    pub gain: f64,
    /// The combination of the outer angles that stays well defined (the one fixed at the lock).
    pub steady: super::euler::Combination,
}

impl Readout {
    /// Whether the decomposition into `sequence` is near (not at) gimbal lock.
    pub fn near_lock(&self, sequence: Sequence) -> Option<NearLock> {
        let angles = self.angles_in(sequence);
        if angles.gimbal_lock.is_some() {
            return None;
        }
        let middle = angles.angles[1];
        let (lock, distance) = sequence
            .lock_angles()
            .into_iter()
            .map(|lock| (lock, (middle - lock).abs()))
            .min_by(|a, b| a.1.total_cmp(&b.1))?;
        if distance.to_degrees() > NEAR_LOCK_DEG {
            return None;
        }
        // At the lock itself the fixed combination is the one the family keeps.
        let at_lock = sequence.compose([angles.angles[0], lock, angles.angles[2]]);
        let steady = sequence.decompose(&at_lock).gimbal_lock?.combination;
        Some(NearLock {
            lock,
            distance,
            gain: 1.0 / distance.sin(),
            steady,
        })
    }

    pub fn of(r: &DMat3) -> Readout {
        Readout {
            rotation: *r,
            zyz: Sequence::ZYZ.decompose(r),
            zyx: Sequence::ZYX.decompose(r),
            axis_angle: AxisAngle::from_matrix(r),
            quaternion: quaternion_from_matrix(r),
            north_pole_image: *r * NORTH_POLE,
            recovery: recovery(r),
            isotropy: isotropy_check(r),
        }
    }

    /// The angles in `sequence` (the two lecture conventions are already at hand).
    pub fn angles_in(&self, sequence: Sequence) -> EulerAngles {
        if sequence == Sequence::ZYZ {
            self.zyz
        } else if sequence == Sequence::ZYX {
            self.zyx
        } else {
            sequence.decompose(&self.rotation)
        }
    }

    /// The caveats that apply, for the decomposition into `sequence` and for Euler's
    /// theorem, in that order.
    pub fn caveats(&self, sequence: Sequence) -> Vec<Caveat> {
        let angles = self.angles_in(sequence);
        let lock = angles.gimbal_lock.map(|lock| Caveat::GimbalLock {
            sequence,
            middle: angles.angles[1],
            lock,
        });
        let theorem = if !self.axis_angle.axis_defined {
            Some(Caveat::NoAxis)
        } else if self.axis_angle.sign_arbitrary {
            Some(Caveat::HalfTurn)
        } else {
            None
        };
        lock.into_iter().chain(theorem).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::euler::Combination;

    #[test]
    fn the_caveats_follow_the_singular_places() {
        let lecture = Sequence::ZYZ.compose([30f64, 45.0, 60.0].map(f64::to_radians));
        assert!(Readout::of(&lecture).caveats(Sequence::ZYZ).is_empty());
        let locked = Sequence::ZYZ.compose([30f64, 0.0, 60.0].map(f64::to_radians));
        let caveats = Readout::of(&locked).caveats(Sequence::ZYZ);
        match caveats[0] {
            Caveat::GimbalLock { lock, middle, .. } => {
                assert_eq!(lock.combination, Combination::Sum);
                assert!((lock.value - 90f64.to_radians()).abs() < 1e-12);
                assert_eq!(middle, 0.0);
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(caveats.len(), 1, "a quarter turn about z: k is defined");
        let identity = Readout::of(&DMat3::IDENTITY);
        assert!(matches!(
            identity.caveats(Sequence::ZYX)[..],
            [Caveat::NoAxis]
        ));
        let half_turn = Readout::of(&crate::math::rotation::rx(std::f64::consts::PI));
        assert!(matches!(
            half_turn.caveats(Sequence::ZYZ)[..],
            [Caveat::GimbalLock { .. }, Caveat::HalfTurn]
        ));
    }

    #[test]
    fn near_a_lock_the_outer_angles_move_one_over_sine_as_far() {
        let deg = |d: f64| d.to_radians();
        let near = Readout::of(&Sequence::ZYZ.compose([deg(30.0), deg(2.0), deg(60.0)]));
        let n = near.near_lock(Sequence::ZYZ).expect("2° from θ = 0");
        assert_eq!(n.lock, 0.0);
        assert!((n.distance - deg(2.0)).abs() < 1e-12);
        assert_eq!(n.steady, Combination::Sum);
        // A turn of 1e-7 rad about x moves φ and ψ by about gain × 1e-7, oppositely.
        let nudged = Readout::of(&(crate::math::rotation::rx(1e-7) * near.rotation));
        let dphi = nudged.zyz.angles[0] - near.zyz.angles[0];
        let dpsi = nudged.zyz.angles[2] - near.zyz.angles[2];
        assert!(
            dphi.abs() > 0.5 * n.gain * 1e-7 && dphi.abs() < 1.01 * n.gain * 1e-7,
            "{dphi}"
        );
        assert!(
            (dphi + dpsi).abs() < 0.1 * dphi.abs(),
            "φ + ψ steady: {dphi} {dpsi}"
        );
        let tb = Readout::of(&Sequence::ZYX.compose([deg(10.0), deg(-87.0), deg(20.0)]));
        let n = tb.near_lock(Sequence::ZYX).unwrap();
        assert!((n.lock + deg(90.0)).abs() < 1e-12 && n.steady == Combination::Sum);
        let tb = Readout::of(&Sequence::ZYX.compose([deg(10.0), deg(88.0), deg(20.0)]));
        assert_eq!(
            tb.near_lock(Sequence::ZYX).unwrap().steady,
            Combination::Difference
        );
        for far in [[30.0, 45.0, 60.0], [30.0, 0.0, 60.0], [30.0, 174.0, 60.0]] {
            let r = Readout::of(&Sequence::ZYZ.compose(far.map(deg)));
            assert!(r.near_lock(Sequence::ZYZ).is_none(), "{far:?}");
        }
        let r = Readout::of(&Sequence::ZYZ.compose([deg(30.0), deg(176.0), deg(60.0)]));
        assert_eq!(
            r.near_lock(Sequence::ZYZ).unwrap().steady,
            Combination::Difference
        );
    }
}
