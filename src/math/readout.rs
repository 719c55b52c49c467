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

impl Readout {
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
}
