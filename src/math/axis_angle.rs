//! Euler's theorem both ways: every rotation is a turn by θ ∈ [0, π] about a unit axis k,
//! found from the matrix (robustly at θ = 0 and θ = π), and the matrix from k and θ
//! (Rodrigues' formula, the lecture's 3×3 form).

use super::SINGULAR_TOLERANCE;
use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// The axis and angle of a rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxisAngle {
    /// The unit axis k. When `axis_defined` is false (θ = 0) it is `(0, 0, 1)` by convention.
    pub axis: DVec3,
    /// θ in `[0, π]`.
    pub angle: f64,
    /// False at θ = 0, where every axis describes the rotation.
    pub axis_defined: bool,
    /// True at θ = π, where k and −k describe the same rotation; the sign is then fixed by
    /// [`half_turn_sign_convention`].
    pub sign_arbitrary: bool,
}

/// `vee(X − Xᵀ)`: the vector `(X32 − X23, X13 − X31, X21 − X12)`, which is `2 sin θ · k`.
pub fn skew_vector(x: &DMat3) -> DVec3 {
    let m = |row: usize, col: usize| x.col(col)[row];
    DVec3::new(m(2, 1) - m(1, 2), m(0, 2) - m(2, 0), m(1, 0) - m(0, 1))
}

/// The sign convention at θ = π: of k and −k, the one whose first component that is not
/// zero (beyond 1e-12) is positive. So a half turn about x, y or z has axis +x, +y or +z.
pub fn half_turn_sign_convention(k: DVec3) -> DVec3 {
    let first = k.to_array().into_iter().find(|c| c.abs() > 1e-12);
    match first {
        Some(c) if c < 0.0 => -k,
        _ => k,
    }
}

/// The unit vector along `k kᵀ`, from the column of a symmetric rank-one matrix with the
/// largest diagonal entry (the best conditioned one). Sign unspecified.
pub fn axis_from_outer_product(kkt: &DMat3) -> Option<DVec3> {
    let diagonal = [kkt.x_axis.x, kkt.y_axis.y, kkt.z_axis.z];
    let best = (0..3).max_by(|&a, &b| diagonal[a].total_cmp(&diagonal[b]))?;
    kkt.col(best).try_normalize()
}

impl AxisAngle {
    /// Euler's theorem: the axis and angle of a rotation matrix.
    ///
    /// θ = atan2(‖vee(X − Xᵀ)‖/2, (tr X − 1)/2), which keeps every digit at both ends
    /// where `acos` of the trace loses half of them. For θ ≤ π/2 the axis is the direction
    /// of vee(X − Xᵀ) = 2 sin θ k; beyond, sin θ shrinks towards π and the axis comes from
    /// the symmetric part instead, (X + Xᵀ)/2 − cos θ·I = (1 − cos θ) k kᵀ, with its sign
    /// taken from vee(X − Xᵀ) while that is above rounding.
    pub fn from_matrix(x: &DMat3) -> AxisAngle {
        let vee = skew_vector(x);
        let twice_sin = vee.length();
        let twice_cos = x.x_axis.x + x.y_axis.y + x.z_axis.z - 1.0;
        let angle = twice_sin.atan2(twice_cos);
        if angle <= SINGULAR_TOLERANCE {
            return AxisAngle {
                axis: DVec3::Z,
                angle: 0.0,
                axis_defined: false,
                sign_arbitrary: false,
            };
        }
        if angle <= PI / 2.0 {
            return AxisAngle {
                axis: vee / twice_sin,
                angle,
                axis_defined: true,
                sign_arbitrary: false,
            };
        }
        let cos = angle.cos();
        let symmetric = (*x + x.transpose()) * 0.5 - DMat3::from_diagonal(DVec3::splat(cos));
        let unsigned =
            axis_from_outer_product(&(symmetric * (1.0 / (1.0 - cos)))).unwrap_or(DVec3::Z);
        let sign_arbitrary = PI - angle <= SINGULAR_TOLERANCE;
        let axis = if sign_arbitrary {
            half_turn_sign_convention(unsigned)
        } else if unsigned.dot(vee) < 0.0 {
            -unsigned
        } else {
            unsigned
        };
        AxisAngle {
            axis,
            angle: if sign_arbitrary { PI } else { angle },
            axis_defined: true,
            sign_arbitrary,
        }
    }

    /// The rotation by `angle` about `axis` (need not be unit length); `None` for a zero or
    /// non-finite axis.
    pub fn new(axis: DVec3, angle: f64) -> Option<AxisAngle> {
        // Scaled by its largest component first, so that neither 1e300 nor 1e-300 overflows
        // or vanishes in the length.
        let largest = axis.abs().max_element();
        if largest == 0.0 || !largest.is_finite() {
            return None;
        }
        let axis = (axis / largest).try_normalize()?;
        Some(AxisAngle::from_matrix(&rodrigues(axis, angle)))
    }

    /// The rotation matrix (Rodrigues' formula).
    pub fn matrix(&self) -> DMat3 {
        rodrigues(self.axis, self.angle)
    }
}

/// The half turn about the unit axis `k`, exactly symmetric: 2 k kᵀ − I (Rodrigues' formula
/// would leave sin π ≈ 1.2e−16 in its off-diagonal differences).
pub fn half_turn(k: DVec3) -> DMat3 {
    DMat3::from_cols(k * k.x, k * k.y, k * k.z) * 2.0 - DMat3::IDENTITY
}

/// Rodrigues' formula, entry by entry as the lecture writes it:
/// `X_ij = k_i k_j (1 − cos θ) + δ_ij cos θ − ε_ijl k_l sin θ`. `k` must be a unit vector.
pub fn rodrigues(k: DVec3, angle: f64) -> DMat3 {
    let (s, c) = angle.sin_cos();
    let v = 1.0 - c;
    DMat3::from_cols(
        DVec3::new(
            k.x * k.x * v + c,
            k.z * s + k.x * k.y * v,
            -k.y * s + k.x * k.z * v,
        ),
        DVec3::new(
            -k.z * s + k.x * k.y * v,
            k.y * k.y * v + c,
            k.x * s + k.y * k.z * v,
        ),
        DVec3::new(
            k.y * s + k.x * k.z * v,
            -k.x * s + k.y * k.z * v,
            k.z * k.z * v + c,
        ),
    )
}

/// A frame `C` (a rotation) whose third column is the unit vector `k`: `C (0,0,1)ᵀ = k`, as
/// in the lecture's construction. Its first column is the unit vector perpendicular to k
/// in the plane of k and the base axis least aligned with k.
pub fn frame_with_third_column(k: DVec3) -> DMat3 {
    let helper = DVec3::AXES
        .into_iter()
        .min_by(|a, b| a.dot(k).abs().total_cmp(&b.dot(k).abs()))
        .unwrap_or(DVec3::X);
    let n = (helper - k * helper.dot(k)).normalize();
    let o = k.cross(n);
    DMat3::from_cols(n, o, k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;
    use crate::math::rotation::{rx, ry, rz};

    #[test]
    fn rodrigues_matches_elementary_rotations() {
        for a in [0.0, 0.3, 2.0, PI] {
            assert!(max_abs_difference(&rodrigues(DVec3::X, a), &rx(a)) < 1e-15);
            assert!(max_abs_difference(&rodrigues(DVec3::Y, a), &ry(a)) < 1e-15);
            assert!(max_abs_difference(&rodrigues(DVec3::Z, a), &rz(a)) < 1e-15);
        }
    }

    #[test]
    fn recovers_axis_and_angle() {
        let k = DVec3::new(1.0, -2.0, 0.5).normalize();
        for angle in [1e-9, 0.4, 1.5, 2.5, PI - 1e-9, PI - 1e-13] {
            let x = rodrigues(k, angle);
            let aa = AxisAngle::from_matrix(&x);
            assert!(aa.axis_defined && !aa.sign_arbitrary, "{angle}");
            assert!((aa.angle - angle).abs() < 1e-14, "{angle}");
            assert!(max_abs_difference(&aa.matrix(), &x) < 2e-15, "{angle}");
            if angle > 1e-6 {
                assert!((aa.axis - k).length() < 1e-9, "{angle}");
            }
        }
    }

    #[test]
    fn identity_has_no_axis() {
        let aa = AxisAngle::from_matrix(&DMat3::IDENTITY);
        assert!(!aa.axis_defined);
        assert_eq!(aa.angle, 0.0);
        assert_eq!(aa.axis, DVec3::Z);
    }

    #[test]
    fn half_turns_use_the_sign_convention() {
        let aa = AxisAngle::from_matrix(&rx(PI));
        assert!(aa.sign_arbitrary);
        assert_eq!(aa.angle, PI);
        assert!((aa.axis - DVec3::X).length() < 1e-15);
        let k = DVec3::new(-1.0, 2.0, 2.0) / 3.0;
        let aa = AxisAngle::from_matrix(&rodrigues(k, PI));
        assert!((aa.axis + k).length() < 1e-15, "{:?}", aa.axis);
        assert!(max_abs_difference(&aa.matrix(), &rodrigues(k, PI)) < 1e-15);
    }

    #[test]
    fn zero_axis_is_rejected() {
        assert!(AxisAngle::new(DVec3::ZERO, 1.0).is_none());
        assert!(AxisAngle::new(DVec3::new(f64::NAN, 0.0, 1.0), 1.0).is_none());
    }

    #[test]
    fn frame_c_carries_the_pole_to_k() {
        for k in [
            DVec3::Z,
            -DVec3::Z,
            DVec3::X,
            DVec3::new(1.0, 2.0, 3.0).normalize(),
        ] {
            let c = frame_with_third_column(k);
            assert!((c * DVec3::Z - k).length() < 1e-15);
            assert!((c.determinant() - 1.0).abs() < 1e-15);
            let x = rodrigues(k, 0.9);
            assert!(max_abs_difference(&(c * rz(0.9) * c.transpose()), &x) < 2e-15);
        }
    }
}
