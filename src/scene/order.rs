//! "Order matters": two rotations A and B composed both ways, for `render --compose A --then B`,
//! the panel's "Order matters" section and the lesson's step of that name.
//!
//! The reading of "A then B" is the fixed axes' (the base axes x, y, z of the figure): a turn
//! about the fixed frame acts on the left, so "A then B" is B·A, as the lecture's left action
//! says, B∘(A∘m) = (BA)∘m. The other order, "B then A" about the fixed axes, is A·B, which is
//! also "A then B about the moving axes" (a turn about the moving frame acts on the right).
//! The figure draws B·A as the frame n, o, a and A·B as the primed ghost frame n′, o′, a′.

use crate::math::AxisAngle;
use crate::shown::{degrees_label, fixed, true_minus};
use glam::{DMat3, DVec3};

/// Two rotations composed both ways.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Order {
    /// The first rotation, A.
    pub a: DMat3,
    /// The second, B.
    pub b: DMat3,
}

/// The elements the order figure draws unless told otherwise: the two products' frames and
/// the axes to read them.
pub const ORDER_ELEMENTS: &str = "sphere,grid,axes,frame,labels";

/// How far apart (largest entry) the two products may be and still be called equal.
pub const COMMUTE_TOLERANCE: f64 = 1e-9;

impl Order {
    /// "A then B" about the fixed axes: B·A, drawn as n, o, a.
    pub fn ba(&self) -> DMat3 {
        self.b * self.a
    }

    /// "B then A" about the fixed axes, which is "A then B" about the moving axes: A·B,
    /// drawn as n′, o′, a′.
    pub fn ab(&self) -> DMat3 {
        self.a * self.b
    }

    /// Whether A and B commute (the two products agree to `COMMUTE_TOLERANCE`).
    pub fn commutes(&self) -> bool {
        let d = self.ba() - self.ab();
        [d.x_axis, d.y_axis, d.z_axis]
            .iter()
            .all(|c| c.abs().max_element() <= COMMUTE_TOLERANCE)
    }

    /// The figure's captions: what "A then B" means here and both products' axis and angle.
    pub fn captions(&self) -> Vec<String> {
        let verdict = if self.commutes() {
            "here A and B commute, AB = BA"
        } else {
            "AB ≠ BA"
        };
        vec![
            "A then B about the fixed x, y, z is BA; A then B about the moving axes is AB".into(),
            format!(
                "BA (n, o, a): {}",
                axis_angle_text(&AxisAngle::from_matrix(&self.ba()))
            ),
            format!(
                "AB (n′, o′, a′): {}; {verdict}",
                axis_angle_text(&AxisAngle::from_matrix(&self.ab()))
            ),
        ]
    }
}

/// A unit vector with three decimals and true minus signs: "(0.577, −0.577, 0.577)".
pub fn vector_text(v: DVec3) -> String {
    let [x, y, z] = v.to_array().map(|c| fixed(c, 3));
    true_minus(&format!("({x}, {y}, {z})"))
}

/// A rotation's Euler axis and angle as a caption says it: "θₖ = 120° about k = (…)", the
/// identity and the half turn (k or −k) said as such.
pub fn axis_angle_text(axis_angle: &AxisAngle) -> String {
    let turn = super::EULER_TURN;
    if !axis_angle.axis_defined {
        return format!("{turn} = 0°, the identity (every axis k works)");
    }
    let sign = if axis_angle.sign_arbitrary { "±" } else { "" };
    format!(
        "{turn} = {} about k = {sign}{}",
        degrees_label(axis_angle.angle),
        vector_text(axis_angle.axis)
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rotation::{ry, rz};

    #[test]
    fn a_then_b_about_the_fixed_axes_is_b_a() {
        let order = Order {
            a: rz(90f64.to_radians()),
            b: ry(90f64.to_radians()),
        };
        // A then B about the fixed axes carries x first to y (A), which B leaves alone.
        assert!((order.ba() * DVec3::X - DVec3::Y).length() < 1e-12);
        // B first carries x to −z, which A leaves alone.
        assert!((order.ab() * DVec3::X + DVec3::Z).length() < 1e-12);
        assert!(!order.commutes());
        let captions = order.captions();
        assert!(captions[0].contains("fixed x, y, z is BA"), "{captions:?}");
        assert!(captions[0].ends_with("moving axes is AB"), "{captions:?}");
        assert_eq!(
            captions[1],
            "BA (n, o, a): θₖ = 120° about k = (0.577, 0.577, 0.577)"
        );
        assert_eq!(
            captions[2],
            "AB (n′, o′, a′): θₖ = 120° about k = (−0.577, 0.577, 0.577); AB ≠ BA"
        );
    }

    #[test]
    fn turns_about_one_axis_commute() {
        let order = Order {
            a: rz(0.3),
            b: rz(-0.3),
        };
        assert!(order.commutes());
        assert!(order.captions()[1].ends_with("the identity (every axis k works)"));
        let half = Order {
            a: rz(std::f64::consts::FRAC_PI_2),
            b: rz(std::f64::consts::FRAC_PI_2),
        };
        assert!(
            half.captions()[2]
                .starts_with("AB (n′, o′, a′): θₖ = 180° about k = ±(0.000, 0.000, 1.000)")
        );
    }
}
