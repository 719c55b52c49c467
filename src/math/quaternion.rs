//! Unit quaternions `(w, x, y, z)` to and from rotation matrices, for the readout and as the
//! well-conditioned middle step of the Euler-angle decomposition.

use glam::{DMat3, DQuat};

/// The unit quaternion of a rotation matrix, with `w ≥ 0`.
///
/// Shepperd's method: of the four candidates `4w², 4x², 4y², 4z²` (from the trace and the
/// diagonal) the largest is taken as the pivot, so no square root of a small number and no
/// division by one is ever formed. Accurate to rounding for every rotation.
pub fn quaternion_from_matrix(r: &DMat3) -> DQuat {
    let q = scaled_quaternion_xyzw(r);
    let norm = q.iter().map(|v| v * v).sum::<f64>().sqrt();
    let sign = if q[3] < 0.0 { -1.0 } else { 1.0 };
    let [x, y, z, w] = q.map(|v| sign * v / norm);
    DQuat::from_xyzw(x, y, z, w)
}

/// The quaternion of `r` as (x, y, z, w), scaled by an unspecified positive factor and of
/// either sign: all that ratios and `atan2` need (Shepperd's method, as above).
pub fn scaled_quaternion_xyzw(r: &DMat3) -> [f64; 4] {
    let m = |row: usize, col: usize| r.col(col)[row];
    let trace = m(0, 0) + m(1, 1) + m(2, 2);
    let candidates = [m(0, 0), m(1, 1), m(2, 2), trace];
    let pivot = (0..4)
        .max_by(|&a, &b| candidates[a].total_cmp(&candidates[b]))
        .unwrap_or(3);
    // Unnormalised (x, y, z, w), all scaled by the same 4·pivot component.
    let mut q = [0.0; 4];
    if pivot == 3 {
        q = [
            m(2, 1) - m(1, 2),
            m(0, 2) - m(2, 0),
            m(1, 0) - m(0, 1),
            1.0 + trace,
        ];
    } else {
        let i = pivot;
        let j = (i + 1) % 3;
        let k = (j + 1) % 3;
        q[i] = 1.0 - trace + 2.0 * m(i, i);
        q[j] = m(j, i) + m(i, j);
        q[k] = m(k, i) + m(i, k);
        q[3] = m(k, j) - m(j, k);
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;
    use crate::math::rotation::{rx, ry, rz};
    use std::f64::consts::PI;

    #[test]
    fn round_trips_every_pivot() {
        let cases = [
            DMat3::IDENTITY,
            rx(PI),
            ry(PI),
            rz(PI),
            rx(3.0) * ry(0.2),
            ry(2.9) * rz(0.1),
            rz(-3.1) * rx(0.3),
            rz(0.3) * ry(1.0) * rz(0.5),
        ];
        for r in cases {
            let q = quaternion_from_matrix(&r);
            assert!(q.w >= 0.0);
            assert!((q.length() - 1.0).abs() < 1e-15);
            assert!(max_abs_difference(&DMat3::from_quat(q), &r) < 2e-15);
        }
    }

    #[test]
    fn agrees_with_glam() {
        let r = rz(0.7) * ry(-0.4) * rx(2.2);
        let ours = quaternion_from_matrix(&r);
        let mut glams = DQuat::from_mat3(&r);
        if glams.w < 0.0 {
            glams = -glams;
        }
        assert!((ours - glams).length() < 1e-15);
    }

    #[test]
    fn half_turn_about_x_is_pure_vector() {
        let q = quaternion_from_matrix(&rx(PI));
        assert!((q.x.abs() - 1.0).abs() < 1e-15);
        assert!(q.w.abs() < 1e-15);
    }
}
