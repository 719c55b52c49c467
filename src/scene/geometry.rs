//! Curves for the figure: arcs swept by turning a point about an axis, circles, and the
//! sampling that keeps them smooth at any size.

use crate::math::axis_angle::rodrigues;
use glam::DVec3;

/// Points along the path of `start` turned about the unit `axis` (through the origin) by
/// `angle`, with at most 1° between points (and at least 2 points).
pub fn swept_arc(start: DVec3, axis: DVec3, angle: f64) -> Vec<DVec3> {
    swept_arc_in_steps(start, axis, angle, 1.0)
}

/// `swept_arc` with at most `step_deg` degrees between points.
pub fn swept_arc_in_steps(start: DVec3, axis: DVec3, angle: f64, step_deg: f64) -> Vec<DVec3> {
    let steps = ((angle.abs().to_degrees() / step_deg).ceil() as usize).max(1);
    (0..=steps)
        .map(|i| rodrigues(axis, angle * i as f64 / steps as f64) * start)
        .collect()
}

/// The same arc about an axis through `center` instead of the origin.
pub fn swept_arc_about(center: DVec3, start: DVec3, axis: DVec3, angle: f64) -> Vec<DVec3> {
    swept_arc(start - center, axis, angle)
        .into_iter()
        .map(|p| p + center)
        .collect()
}

/// A full circle of `radius` about the unit `axis` through `center`, starting along
/// `reference` (perpendicular to the axis).
pub fn circle(center: DVec3, axis: DVec3, reference: DVec3, radius: f64) -> Vec<DVec3> {
    swept_arc_about(
        center,
        center + reference * radius,
        axis,
        std::f64::consts::TAU,
    )
}

/// The unit tangent at the end of a polyline (the direction it was heading).
pub fn end_tangent(points: &[DVec3]) -> Option<DVec3> {
    let [.., before, last] = points else {
        return None;
    };
    (*last - *before).try_normalize()
}

/// A unit vector perpendicular to `v` (any of them, chosen stably).
pub fn any_perpendicular(v: DVec3) -> DVec3 {
    let helper = if v.x.abs() < 0.9 { DVec3::X } else { DVec3::Y };
    v.cross(helper).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn arcs_end_where_the_turn_takes_them() {
        let coarse = swept_arc_in_steps(DVec3::Z, DVec3::Y, FRAC_PI_2, 3.0);
        assert_eq!(coarse.len(), 31);
        assert!((coarse[30] - DVec3::X).length() < 1e-15);
        let arc = swept_arc(DVec3::Z, DVec3::Y, FRAC_PI_2);
        assert_eq!(arc.len(), 91);
        assert!((arc[0] - DVec3::Z).length() < 1e-15);
        assert!((arc[90] - DVec3::X).length() < 1e-15);
        assert!(arc.iter().all(|p| (p.length() - 1.0).abs() < 1e-15));
        assert_eq!(swept_arc(DVec3::Z, DVec3::Y, 0.0).len(), 2);
    }

    #[test]
    fn circles_close_and_keep_their_radius() {
        let c = circle(DVec3::Z, DVec3::Z, DVec3::X, 0.5);
        assert!((c[0] - c[c.len() - 1]).length() < 1e-14);
        assert!(
            c.iter()
                .all(|p| ((*p - DVec3::Z).length() - 0.5).abs() < 1e-14)
        );
    }

    #[test]
    fn tangent_and_perpendicular() {
        let arc = swept_arc(DVec3::X, DVec3::Z, FRAC_PI_2);
        assert!((end_tangent(&arc).unwrap() + DVec3::X).length() < 0.01);
        for v in [DVec3::X, DVec3::Y, DVec3::new(1.0, 2.0, 3.0).normalize()] {
            assert!(any_perpendicular(v).dot(v).abs() < 1e-15);
        }
    }
}
