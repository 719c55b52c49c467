//! The gimbal element: three nested rings, one per angle of the construction's sequence.
//!
//! Each ring lies across its own axis of turning, as the circle its angle is measured along:
//! the outer ring across the base axis of the first turn (z), turned by φ; the middle ring
//! across the outer ring's second axis (y), turned by θ; the inner ring across the middle
//! ring's third axis (z for ZYZ, x for ZYX), turned by ψ, with the body frame fixed to it.
//! Each ring carries the pivots of the ring inside it, on the next axis. At gimbal lock the
//! inner ring's axis comes onto the outer ring's, and the two rings lie in one plane.

use super::builder::Builder;
use super::construction::Construction;
use super::elements::Element;
use super::geometry::{circle, swept_arc};
use super::palette;
use crate::math::rotation::elementary;
use crate::shown::degrees_label;
use glam::{DMat3, DVec3};

/// Radii of the outer, middle and inner rings: outside the unit sphere, inside the frame's
/// arrowheads.
pub const RING_RADII: [f64; 3] = [1.26, 1.16, 1.06];
const RING_WIDTH: f32 = 3.5;

/// One ring: the frame it turns with, the axis (in that frame) it lies across.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ring {
    /// The frame after this ring's turn (F₁ = R_a(φ), F₂ = F₁ R_b(θ), F₃ = F₂ R_c(ψ) = R).
    pub frame: DMat3,
    /// The ring's axis of turning, in the base frame.
    pub axis: DVec3,
    /// Where the ring's zero mark has been turned to: it starts on a base axis across `axis`.
    pub mark: DVec3,
    /// Where the zero mark was before this ring's own turn.
    pub zero: DVec3,
    pub radius: f64,
}

/// The three rings for these angles (radians) of the construction's sequence.
pub fn rings(construction: Construction, angles: [f64; 3]) -> [Ring; 3] {
    let axes = construction.sequence().axes;
    let mut frame = DMat3::IDENTITY;
    [0, 1, 2].map(|i| {
        let before = frame;
        frame *= elementary(axes[i], angles[i]);
        let axis = frame * axes[i].unit();
        // The mark sits on the base axis that is neither this turn's nor the next one's.
        let next = axes.get(i + 1).copied().unwrap_or(axes[1]);
        let mark_axis = crate::math::Axis::ALL
            .into_iter()
            .find(|a| *a != axes[i] && *a != next)
            .unwrap_or(axes[(i + 1) % 3]);
        Ring {
            frame,
            axis,
            mark: frame * mark_axis.unit(),
            zero: before * mark_axis.unit(),
            radius: RING_RADII[i],
        }
    })
}

/// Draws the rings, their pivots and marks, and the angle of each beside its mark.
pub(super) fn gimbal(b: &mut Builder, construction: Construction, angles: [f64; 3]) {
    let rings = rings(construction, angles);
    let hues = [palette::PHI, palette::THETA, palette::PSI];
    let names = ["φ", "θ", "ψ"];
    for (i, ring) in rings.iter().enumerate() {
        let color = b.theme.hue(hues[i]);
        b.line(
            Element::Gimbal,
            circle(DVec3::ZERO, ring.axis, ring.mark, ring.radius),
            color,
            RING_WIDTH,
            None,
        );
        // The ring's own angle, as a bold arc from where its mark was to where it is.
        b.turning_arc(
            Element::Gimbal,
            swept_arc(ring.zero * ring.radius, ring.axis, angles[i]),
            color,
            RING_WIDTH + 3.0,
        );
        b.marker(Element::Gimbal, ring.zero * ring.radius, color, 3.0);
        b.label(
            Element::Gimbal,
            ring.mark * (ring.radius + 0.16),
            format!("{} = {}", names[i], degrees_label(angles[i])),
            color,
            15.0,
        );
        // The pivots of the ring inside (or, for the inner ring, of the frame it carries),
        // on the axis of the next turn: short spokes from this ring to the one inside.
        if let Some(inner) = rings.get(i + 1) {
            for side in [1.0, -1.0] {
                b.line(
                    Element::Gimbal,
                    vec![
                        inner.axis * side * inner.radius,
                        inner.axis * side * ring.radius,
                    ],
                    b.theme.hue(hues[i + 1]),
                    RING_WIDTH + 1.5,
                    None,
                );
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;

    fn deg(a: [f64; 3]) -> [f64; 3] {
        a.map(f64::to_radians)
    }

    #[test]
    fn the_inner_ring_turns_with_the_frame() {
        for construction in [Construction::Zyz, Construction::Zyx] {
            let angles = deg([30.0, 45.0, 60.0]);
            let [outer, middle, inner] = rings(construction, angles);
            let r = construction.sequence().compose(angles);
            assert!(max_abs_difference(&inner.frame, &r) < 1e-15);
            // Each ring's plane holds the axis of the ring inside it (its pivots).
            assert!(outer.axis.dot(middle.axis).abs() < 1e-15);
            assert!(middle.axis.dot(inner.axis).abs() < 1e-15);
            // The marks lie on their rings.
            for (ring, angle) in [outer, middle, inner].iter().zip(angles) {
                assert!(ring.mark.dot(ring.axis).abs() < 1e-15);
                let turned = crate::math::axis_angle::rodrigues(ring.axis, angle) * ring.zero;
                assert!((turned - ring.mark).length() < 1e-15);
            }
            assert_eq!(outer.axis, DVec3::Z);
        }
    }

    #[test]
    fn at_gimbal_lock_the_inner_and_outer_rings_lie_in_one_plane() {
        let [outer, _, inner] = rings(Construction::Zyz, deg([30.0, 0.0, 60.0]));
        assert!((outer.axis.cross(inner.axis)).length() < 1e-15);
        let [outer, _, inner] = rings(Construction::Zyx, deg([30.0, 90.0, 60.0]));
        assert!((outer.axis.cross(inner.axis)).length() < 1e-15);
        let [outer, _, inner] = rings(Construction::Zyz, deg([30.0, 45.0, 60.0]));
        assert!((outer.axis.cross(inner.axis)).length() > 0.5);
    }
}
