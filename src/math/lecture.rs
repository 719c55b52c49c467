//! The lecture's constructions, with the intermediate numbers a learner checks by hand: the
//! north pole's path to Q, the isotropy residual that yields ψ, and the recovery of θ and k
//! from a matrix (trace → cos θ → θ; off-diagonals → k sin θ → k; the frame C).

use super::SINGULAR_TOLERANCE;
use super::axis_angle::{AxisAngle, frame_with_third_column, skew_vector};
use super::euler::Sequence;
use super::max_abs_difference;
use super::rotation::{ry, rz};
use glam::{DMat3, DVec3};

/// The north pole `N = (0, 0, 1)ᵀ`.
pub const NORTH_POLE: DVec3 = DVec3::Z;

/// `Q = Rz(φ) Ry(θ) N = (cos φ sin θ, sin φ sin θ, cos θ)`: θ is the polar angle, φ the
/// azimuth (ERRATA 1: first about y by θ, then about z by φ).
pub fn north_pole_image(phi: f64, theta: f64) -> DVec3 {
    rz(phi) * ry(theta) * NORTH_POLE
}

/// Where the first turn (about y by θ, down the meridian in the x–z plane) leaves the pole:
/// `Ry(θ) N = (sin θ, 0, cos θ)`.
pub fn meridian_point(theta: f64) -> DVec3 {
    ry(theta) * NORTH_POLE
}

/// The isotropy step: `T = Ry(θ)ᵀ Rz(φ)ᵀ X` maps N to N, so it is `Rz(ψ)` for one ψ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsotropyCheck {
    pub phi: f64,
    pub theta: f64,
    pub t: DMat3,
    /// ψ = atan2(T21, T11), in `[0, 2π)`.
    pub psi: f64,
    /// `max |T − Rz(ψ)|`: zero up to rounding.
    pub residual: f64,
}

/// The isotropy step for a rotation, with φ, θ of its ZYZ angles.
pub fn isotropy_check(x: &DMat3) -> IsotropyCheck {
    let zyz = Sequence::ZYZ.decompose(x);
    let [phi, theta, _] = zyz.angles;
    let t = ry(theta).transpose() * rz(phi).transpose() * *x;
    let psi = super::wrap_full_turn(t.x_axis.y.atan2(t.x_axis.x));
    IsotropyCheck {
        phi,
        theta,
        t,
        psi,
        residual: max_abs_difference(&t, &rz(psi)),
    }
}

/// The map from the angles' rates to the frame's angular velocity, ω = J (φ̇, θ̇, ψ̇)ᵀ, of an
/// intrinsic product R = R₁(φ) R₂(θ) R₃(ψ): J's columns are the first axis, the second as
/// the first turn carries it, and the third as the first two carry it. Its rank drops where
/// the sequence locks (det J = −sin θ for ZYZ, −cos θ for ZYX).
pub fn angle_rate_matrix(sequence: Sequence, [first, middle, _]: [f64; 3]) -> DMat3 {
    use super::rotation::elementary;
    let [a, b, c] = sequence.axes;
    let after_first = elementary(a, first);
    DMat3::from_cols(
        a.unit(),
        after_first * b.unit(),
        after_first * elementary(b, middle) * c.unit(),
    )
}

/// Which of the lecture's recovery formulas holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum RecoveryCase {
    /// θ = 0: X = I and every axis works.
    Zero,
    /// 0 < θ < π: k = (off-diagonals / 2) / sin θ.
    General,
    /// θ = π: sin θ = 0 and the off-diagonals read 0 = 0; k k ᵀ = (X + I)/2, k up to sign.
    HalfTurn,
}

/// The recovery of θ and k from X, step by step as in the lecture.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Recovery {
    /// `tr X = n̄x + ōy + āz = 1 + 2 cos θ`.
    pub trace: f64,
    pub cos_theta: f64,
    /// The lecture's θ = acos((tr X − 1)/2), clamped: loses about half the digits near 0 and π.
    pub theta_acos: f64,
    /// θ = atan2(‖vee(X − Xᵀ)‖/2, (tr X − 1)/2): keeps them.
    pub theta: f64,
    /// θ's distance from the nearer end of [0, π], computed directly: atan2(s, c) below π/2
    /// and atan2(s, −c) above it, with s = ‖vee(X − Xᵀ)‖/2 and c = (tr X − 1)/2. Taking π − θ
    /// after θ would keep only the digits that θ ≈ π leaves (about ten at 180° − 0.0001°).
    pub from_end: f64,
    pub sin_theta: f64,
    /// `(k_x, k_y, k_z) sin θ = ((ōz − āy)/2, (āx − n̄z)/2, (n̄y − ōx)/2)`.
    pub k_sin_theta: DVec3,
    pub case: RecoveryCase,
    /// `((X + Xᵀ)/2 − cos θ I)/(1 − cos θ) = k kᵀ`; at θ = π it is `(X + I)/2`. None at θ = 0.
    pub outer_product: Option<DMat3>,
    /// The axis (robust at every θ), `None` at θ = 0.
    pub k: Option<DVec3>,
    /// The frame C whose third column is k (the identity when k is undefined).
    pub c: DMat3,
    /// `max |C Rz(θ) Cᵀ − X|`: zero up to rounding.
    pub c_residual: f64,
}

/// The lecture's recovery of θ and k from a rotation.
pub fn recovery(x: &DMat3) -> Recovery {
    let trace = x.x_axis.x + x.y_axis.y + x.z_axis.z;
    let cos_theta = (trace - 1.0) / 2.0;
    let axis_angle = AxisAngle::from_matrix(x);
    let theta = axis_angle.angle;
    let half_sin = skew_vector(x).length() / 2.0;
    let from_end = if theta > std::f64::consts::FRAC_PI_2 {
        half_sin.atan2(-cos_theta)
    } else {
        half_sin.atan2(cos_theta)
    };
    let sin_theta = theta.sin();
    let case = if !axis_angle.axis_defined {
        RecoveryCase::Zero
    } else if sin_theta <= SINGULAR_TOLERANCE {
        RecoveryCase::HalfTurn
    } else {
        RecoveryCase::General
    };
    let outer_product = axis_angle.axis_defined.then(|| {
        let c = theta.cos();
        ((*x + x.transpose()) * 0.5 - DMat3::from_diagonal(DVec3::splat(c))) * (1.0 / (1.0 - c))
    });
    let k = axis_angle.axis_defined.then_some(axis_angle.axis);
    let c = k.map_or(DMat3::IDENTITY, frame_with_third_column);
    Recovery {
        trace,
        cos_theta,
        theta_acos: cos_theta.clamp(-1.0, 1.0).acos(),
        theta,
        from_end,
        sin_theta,
        k_sin_theta: skew_vector(x) * 0.5,
        case,
        outer_product,
        k,
        c,
        c_residual: max_abs_difference(&(c * rz(theta) * c.transpose()), x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::axis_angle::rodrigues;
    use crate::math::rotation::rx;
    use std::f64::consts::PI;

    #[test]
    fn q_is_polar_angle_theta_and_azimuth_phi() {
        let (phi, theta) = (0.5_f64, 0.8_f64);
        let q = north_pole_image(phi, theta);
        let want = DVec3::new(
            phi.cos() * theta.sin(),
            phi.sin() * theta.sin(),
            theta.cos(),
        );
        assert!((q - want).length() < 1e-15);
        assert!(
            (meridian_point(theta) - DVec3::new(theta.sin(), 0.0, theta.cos())).length() < 1e-15
        );
        let x = Sequence::ZYZ.compose([phi, theta, 1.3]);
        assert!((x * NORTH_POLE - q).length() < 1e-15);
    }

    #[test]
    fn isotropy_residual_gives_psi() {
        let x = Sequence::ZYZ.compose([0.5, 0.8, 1.3]);
        let check = isotropy_check(&x);
        assert!((check.psi - 1.3).abs() < 1e-14);
        assert!(check.residual < 1e-15);
        assert!((check.t * NORTH_POLE - NORTH_POLE).length() < 1e-15);
    }

    #[test]
    fn recovery_in_the_general_case() {
        let k = DVec3::new(2.0, -1.0, 2.0) / 3.0;
        let x = rodrigues(k, 1.0);
        let r = recovery(&x);
        assert_eq!(r.case, RecoveryCase::General);
        assert!((r.trace - (1.0 + 2.0 * 1f64.cos())).abs() < 1e-15);
        assert!((r.theta - 1.0).abs() < 1e-15);
        assert!((r.k_sin_theta - k * 1f64.sin()).length() < 1e-15);
        assert!((r.k.unwrap() - k).length() < 1e-15);
        let kkt = r.outer_product.unwrap();
        assert!(max_abs_difference(&kkt, &DMat3::from_cols(k * k.x, k * k.y, k * k.z)) < 1e-14);
        assert!(r.c_residual < 2e-15);
    }

    #[test]
    fn recovery_at_the_ends() {
        let r = recovery(&DMat3::IDENTITY);
        assert_eq!(r.case, RecoveryCase::Zero);
        assert!(r.k.is_none() && r.outer_product.is_none());
        let r = recovery(&rx(PI));
        assert_eq!(r.case, RecoveryCase::HalfTurn);
        assert!((r.k.unwrap() - DVec3::X).length() < 1e-15);
        let half = (rx(PI) + DMat3::IDENTITY) * 0.5;
        assert!(max_abs_difference(&r.outer_product.unwrap(), &half) < 1e-15);
        assert!(r.c_residual < 1e-15);
    }

    #[test]
    fn acos_loses_digits_near_zero_and_atan2_does_not() {
        let x = rodrigues(DVec3::Z, 1e-9);
        let r = recovery(&x);
        assert!((r.theta - 1e-9).abs() < 1e-22);
        assert!((r.theta_acos - 1e-9).abs() > 1e-10);
    }

    #[test]
    fn the_gap_from_a_half_turn_keeps_every_digit_against_double_double() {
        // Step 12's rotation, and others near the half turn.
        for (k, degrees) in [
            (DVec3::new(1.0, 2.0, 2.0) / 3.0, 179.9999),
            (DVec3::new(-2.0, 1.0, 2.0) / 3.0, 179.99),
            (DVec3::new(0.6, 0.0, 0.8), 179.999999),
        ] {
            let x = rodrigues(k, f64::to_radians(degrees));
            let truth = crate::math::double_double::gap_from_end(&x, true).unwrap();
            let r = recovery(&x);
            let relative = |g: f64| ((g - truth) / truth).abs();
            assert!(
                relative(r.from_end) < 1e-15,
                "{degrees}: {:e}",
                relative(r.from_end)
            );
            // θₖ first, then 180° − θₖ: only the digits θₖ ≈ π leaves (ulp(π)/gap).
            let subtracted = relative(PI - r.theta);
            assert!(
                subtracted > 1e-15 && subtracted < 1e-7,
                "{degrees}: {subtracted:e}"
            );
            assert!(
                relative(PI - r.theta_acos) > subtracted,
                "{degrees}: acos keeps fewer"
            );
        }
    }
}
