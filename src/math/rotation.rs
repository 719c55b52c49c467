//! Elementary rotations about the coordinate axes, and the check that a 3×3 matrix is a
//! rotation (with its repair to the nearest rotation when it is only slightly off).

use glam::{DMat3, DVec3};
use serde::{Deserialize, Serialize};

/// A coordinate axis of the base frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// 0, 1, 2 for x, y, z.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The unit vector along the axis.
    pub fn unit(self) -> DVec3 {
        DVec3::AXES[self.index()]
    }

    /// The lower-case letter of the axis.
    pub fn letter(self) -> char {
        ['x', 'y', 'z'][self.index()]
    }

    /// The axis named by a letter, either case.
    pub fn from_letter(letter: char) -> Option<Axis> {
        match letter.to_ascii_lowercase() {
            'x' => Some(Axis::X),
            'y' => Some(Axis::Y),
            'z' => Some(Axis::Z),
            _ => None,
        }
    }
}

/// `Rx(angle)`: `[[1, 0, 0], [0, c, −s], [0, s, c]]`.
pub fn rx(angle: f64) -> DMat3 {
    let (s, c) = angle.sin_cos();
    DMat3::from_cols(DVec3::X, DVec3::new(0.0, c, s), DVec3::new(0.0, -s, c))
}

/// `Ry(angle)`: `[[c, 0, s], [0, 1, 0], [−s, 0, c]]`, as in the lecture.
pub fn ry(angle: f64) -> DMat3 {
    let (s, c) = angle.sin_cos();
    DMat3::from_cols(DVec3::new(c, 0.0, -s), DVec3::Y, DVec3::new(s, 0.0, c))
}

/// `Rz(angle)`: `[[c, −s, 0], [s, c, 0], [0, 0, 1]]`, as in the lecture.
pub fn rz(angle: f64) -> DMat3 {
    let (s, c) = angle.sin_cos();
    DMat3::from_cols(DVec3::new(c, s, 0.0), DVec3::new(-s, c, 0.0), DVec3::Z)
}

/// The rotation by `angle` about a coordinate axis.
pub fn elementary(axis: Axis, angle: f64) -> DMat3 {
    match axis {
        Axis::X => rx(angle),
        Axis::Y => ry(angle),
        Axis::Z => rz(angle),
    }
}

/// A matrix is taken as a rotation as it is when `‖RᵀR − I‖_F` is at most this.
pub const EXACT_DEFECT: f64 = 1e-9;
/// Up to this defect (a matrix typed with four decimals) it is replaced by the nearest rotation.
pub const REPAIRABLE_DEFECT: f64 = 1e-2;

/// Why a 3×3 matrix is not accepted as a rotation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MatrixError {
    #[error("matrix entry ({row},{col}) is not a finite number")]
    NonFinite { row: usize, col: usize },
    #[error(
        "matrix is not a rotation: ‖RᵀR − I‖ = {defect:.3e}, more than the {REPAIRABLE_DEFECT:.0e} that is repaired"
    )]
    NotOrthogonal { defect: f64 },
    #[error(
        "matrix is a reflection, not a rotation: its determinant is {det:.6} (a rotation has +1)"
    )]
    Reflection { det: f64 },
}

/// A matrix accepted as a rotation, and what was done to it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidatedRotation {
    /// The rotation: the input itself, or the nearest rotation to it.
    pub rotation: DMat3,
    /// `‖RᵀR − I‖_F` of the input.
    pub defect: f64,
    /// True when the input was replaced by its nearest rotation.
    pub repaired: bool,
}

impl ValidatedRotation {
    /// The warning to show when the input was repaired.
    pub fn warning(&self) -> Option<String> {
        self.repaired.then(|| {
            format!(
                "matrix is not exactly a rotation (‖RᵀR − I‖ = {:.3e}); using the nearest rotation",
                self.defect
            )
        })
    }
}

/// `‖MᵀM − I‖_F`: how far the columns of `m` are from orthonormal.
pub fn orthogonality_defect(m: &DMat3) -> f64 {
    let e = m.transpose() * *m - DMat3::IDENTITY;
    [e.x_axis, e.y_axis, e.z_axis]
        .iter()
        .map(|c| c.length_squared())
        .sum::<f64>()
        .sqrt()
}

/// Accepts `m` as a rotation, repairs it when it is nearly one, or says why it is not.
pub fn validate_rotation(m: &DMat3) -> Result<ValidatedRotation, MatrixError> {
    for col in 0..3 {
        for row in 0..3 {
            if !m.col(col)[row].is_finite() {
                return Err(MatrixError::NonFinite {
                    row: row + 1,
                    col: col + 1,
                });
            }
        }
    }
    let defect = orthogonality_defect(m);
    if defect > REPAIRABLE_DEFECT {
        return Err(MatrixError::NotOrthogonal { defect });
    }
    let det = m.determinant();
    if det < 0.0 {
        return Err(MatrixError::Reflection { det });
    }
    if defect <= EXACT_DEFECT {
        return Ok(ValidatedRotation {
            rotation: *m,
            defect,
            repaired: false,
        });
    }
    Ok(ValidatedRotation {
        rotation: nearest_rotation(m),
        defect,
        repaired: true,
    })
}

/// The orthogonal polar factor of `m`, the rotation nearest to it in the Frobenius norm,
/// by Newton's iteration `X ← (X + X⁻ᵀ)/2`. `m` must have a positive determinant and be
/// close to a rotation (as `validate_rotation` ensures); the iteration then converges
/// quadratically in a handful of steps.
pub fn nearest_rotation(m: &DMat3) -> DMat3 {
    let mut x = *m;
    for _ in 0..64 {
        let next = (x + x.inverse().transpose()) * 0.5;
        let step = crate::math::max_abs_difference(&next, &x);
        x = next;
        if step <= 1e-16 {
            break;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{from_rows, max_abs_difference};
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn elementary_rotations_match_the_lecture() {
        let a = 0.3_f64;
        let (s, c) = a.sin_cos();
        assert_eq!(
            rz(a),
            from_rows([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        );
        assert_eq!(
            ry(a),
            from_rows([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
        );
        assert_eq!(
            rx(a),
            from_rows([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
        );
    }

    #[test]
    fn elementary_rotations_turn_counter_clockwise() {
        assert!((rz(FRAC_PI_2) * DVec3::X - DVec3::Y).length() < 1e-15);
        assert!((rx(FRAC_PI_2) * DVec3::Y - DVec3::Z).length() < 1e-15);
        assert!((ry(FRAC_PI_2) * DVec3::Z - DVec3::X).length() < 1e-15);
        for axis in Axis::ALL {
            assert_eq!(elementary(axis, 0.7) * axis.unit(), axis.unit());
        }
    }

    #[test]
    fn accepts_rotations_as_they_are() {
        let r = rz(0.4) * ry(1.1);
        let v = validate_rotation(&r).unwrap();
        assert!(!v.repaired);
        assert_eq!(v.rotation, r);
        assert!(v.warning().is_none());
    }

    #[test]
    fn repairs_a_matrix_typed_with_four_decimals() {
        let typed = from_rows([
            [0.6124, -0.0474, 0.7891],
            [0.6124, 0.6597, -0.4356],
            [-0.5, 0.75, 0.433],
        ]);
        let v = validate_rotation(&typed).unwrap();
        assert!(v.repaired);
        assert!(v.defect > EXACT_DEFECT && v.defect < REPAIRABLE_DEFECT);
        assert!(orthogonality_defect(&v.rotation) < 1e-15);
        assert!((v.rotation.determinant() - 1.0).abs() < 1e-15);
        assert!(max_abs_difference(&v.rotation, &typed) < 1e-3);
        assert!(v.warning().unwrap().contains("nearest rotation"));
    }

    #[test]
    fn nearest_rotation_of_a_rotation_is_itself() {
        let r = rx(2.0) * rz(-1.0);
        assert!(max_abs_difference(&nearest_rotation(&r), &r) < 1e-15);
    }

    #[test]
    fn rejects_bad_matrices_with_the_reason() {
        let mut m = DMat3::IDENTITY;
        m.y_axis.z = f64::NAN;
        assert_eq!(
            validate_rotation(&m),
            Err(MatrixError::NonFinite { row: 3, col: 2 })
        );
        let reflection = DMat3::from_diagonal(DVec3::new(1.0, 1.0, -1.0));
        assert!(matches!(
            validate_rotation(&reflection),
            Err(MatrixError::Reflection { det }) if det == -1.0
        ));
        let scaled = DMat3::IDENTITY * 2.0;
        assert!(matches!(
            validate_rotation(&scaled),
            Err(MatrixError::NotOrthogonal { .. })
        ));
        assert!(matches!(
            validate_rotation(&DMat3::ZERO),
            Err(MatrixError::NotOrthogonal { .. })
        ));
    }
}
