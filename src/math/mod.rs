//! The rotation mathematics of the lecture, in pure f64: no GPU, no UI, no I/O.
//!
//! Everything here acts on column vectors from the left, as the lecture writes it, and
//! every angle is in radians.

pub mod axis_angle;
pub mod double_double;
pub mod euler;
pub mod interpolation;
pub mod lecture;
pub mod quaternion;
pub mod readout;
pub mod rotation;

pub use axis_angle::AxisAngle;
pub use euler::{EulerAngles, Frame, GimbalLock, Sequence};
pub use interpolation::{Interpolation, Method};
pub use readout::{Caveat, NEAR_LOCK_DEG, NearLock, Readout};
pub use rotation::{Axis, MatrixError, ValidatedRotation};

/// How close (radians) a decomposition may come to a singularity before it is treated as
/// exactly singular. Collapsing a case this close changes the rebuilt matrix by no more
/// than about this much, so rebuilds stay at the level of rounding.
pub const SINGULAR_TOLERANCE: f64 = 1e-15;

/// Wraps an angle into `[0, 2π)`, never returning `-0.0`, `2π` itself or an angle within
/// rounding of it (a few units in the last place): those are 0, so that a φ of −1e−16 that
/// rounding left in atan2 is printed as 0°, not 360.000000°.
pub fn wrap_full_turn(angle: f64) -> f64 {
    use std::f64::consts::TAU;
    // Most angles are within a turn of the range: a branch, not a floating remainder.
    let wrapped = match angle {
        a if (0.0..TAU).contains(&a) => a,
        a if (-TAU..0.0).contains(&a) => a + TAU,
        a => a.rem_euclid(TAU),
    };
    if wrapped >= std::f64::consts::TAU * (1.0 - 4.0 * f64::EPSILON) {
        0.0
    } else {
        wrapped + 0.0
    }
}

/// The largest absolute entry of `a − b`.
pub fn max_abs_difference(a: &glam::DMat3, b: &glam::DMat3) -> f64 {
    (0..3)
        .flat_map(|col| (0..3).map(move |row| (col, row)))
        .map(|(col, row)| (a.col(col)[row] - b.col(col)[row]).abs())
        .fold(0.0, f64::max)
}

/// The matrix as rows, `[row][column]`, as people write it.
pub fn rows_of(m: &glam::DMat3) -> [[f64; 3]; 3] {
    let r = m.transpose();
    [
        r.x_axis.to_array(),
        r.y_axis.to_array(),
        r.z_axis.to_array(),
    ]
}

/// The matrix with the given rows.
pub fn from_rows(rows: [[f64; 3]; 3]) -> glam::DMat3 {
    glam::DMat3::from_cols_array_2d(&rows).transpose()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::TAU;

    #[test]
    fn wrap_full_turn_stays_in_range() {
        assert_eq!(wrap_full_turn(-1e-300), 0.0);
        assert!(wrap_full_turn(-1e-300).is_sign_positive());
        assert_eq!(wrap_full_turn(-0.0).to_bits(), 0.0f64.to_bits());
        assert!((wrap_full_turn(-1.0) - (TAU - 1.0)).abs() < 1e-15);
        assert_eq!(wrap_full_turn(TAU), 0.0);
        // One unit in the last place below a turn (what atan2 leaves for −0 and a tiny
        // negative entry) is a turn, that is 0.
        assert_eq!(wrap_full_turn(TAU - TAU * f64::EPSILON), 0.0);
        assert_eq!(wrap_full_turn(-1e-16), 0.0);
        assert!(wrap_full_turn(-1e-9) > TAU - 2e-9);
        assert!((wrap_full_turn(7.0) - (7.0 - TAU)).abs() < 1e-15);
    }

    #[test]
    fn rows_round_trip() {
        let rows = [[1.0, 2.0, 3.0], [4.0, 5.0, 6.0], [7.0, 8.0, 9.0]];
        let m = from_rows(rows);
        assert_eq!(m.col(0), glam::DVec3::new(1.0, 4.0, 7.0));
        assert_eq!(rows_of(&m), rows);
    }
}
