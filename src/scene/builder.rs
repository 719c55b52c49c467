//! The figure's drawing vocabulary: lines, arrows, turning arcs, markers and labels added to
//! a `Scene` in world space, with the lengths every element shares.

use super::camera::Camera;
use super::elements::Element;
use super::geometry::{end_tangent, swept_arc_about};
use super::palette::Theme;
use super::{Cone, Label, Marker, NamedPoint, Polyline, Rgba, Scene};
use crate::shown::degrees_label;
use glam::DVec3;

/// Curves on the sphere are lifted this much above it, so the tessellated sphere (which
/// lies inside the true one) never covers them from the front.
pub(super) const ON_SPHERE: f64 = 1.004;
/// The lecture's constructions lie on the sphere too, drawn a little above the grid that
/// some of them run along (the meridian of the x–z plane).
pub(super) const ABOVE_GRID: f64 = 1.008;
pub(super) const AXIS_LENGTH: f64 = 1.45;
pub(super) const FRAME_LENGTH: f64 = 1.32;
pub(super) const EULER_AXIS_LENGTH: f64 = 1.55;
pub(super) const DASH: f32 = 0.045;
/// An arrowhead whose axis lies closer than this to the line of sight (degrees) is turned
/// about its tip, away from the line of sight, until it lies this far from it: its picture
/// still points where its shaft points, and it reads as a pointed head, not a disc.
pub(super) const STEEPEST_ARROWHEAD_DEG: f64 = 62.0;

/// A turn drawn as an arc: about `axis` through `center`, starting along the unit vector
/// `from` at `radius`, by `angle`.
#[derive(Clone, Copy)]
pub(super) struct Turn {
    pub center: DVec3,
    pub axis: DVec3,
    pub from: DVec3,
    pub radius: f64,
    pub angle: f64,
}

pub(super) struct Builder {
    pub scene: Scene,
    pub camera: Camera,
    pub theme: Theme,
    /// Whether the rotated frame is shown (its animation steps go with it).
    pub frame_shown: bool,
    /// The angle (degrees) between the points of the grid's circles.
    pub grid_step_deg: f64,
}

impl Builder {
    pub(super) fn line(
        &mut self,
        element: Element,
        points: Vec<DVec3>,
        color: Rgba,
        width: f32,
        dash: Option<f32>,
    ) {
        self.scene.lines.push(Polyline {
            points,
            color,
            width,
            dash,
            element,
        });
    }

    pub(super) fn cone(
        &mut self,
        element: Element,
        tip: DVec3,
        direction: DVec3,
        color: Rgba,
        size: f64,
    ) {
        let toward_eye = self.camera.toward_eye_from(tip);
        let direction = turned_to_read(direction, toward_eye);
        self.scene.cones.push(Cone {
            base: tip - direction * size,
            apex: tip,
            radius: size * 0.38,
            color,
            element,
        });
    }

    /// A shaft from `from` to `to` with an arrowhead at `to`.
    pub(super) fn arrow(
        &mut self,
        element: Element,
        from: DVec3,
        to: DVec3,
        color: Rgba,
        width: f32,
        dash: Option<f32>,
    ) {
        let Some(direction) = (to - from).try_normalize() else {
            return;
        };
        let head = 0.11;
        self.line(
            element,
            vec![from, to - direction * head * 0.8],
            color,
            width,
            dash,
        );
        self.cone(element, to, direction, color, head);
    }

    /// An arc with an arrowhead at its end showing the sense of the turn.
    pub(super) fn turning_arc(
        &mut self,
        element: Element,
        points: Vec<DVec3>,
        color: Rgba,
        width: f32,
    ) {
        if let Some(tangent) = end_tangent(&points) {
            let tip = *points.last().unwrap_or(&DVec3::ZERO);
            if points.len() > 6 {
                self.cone(element, tip, tangent, color, 0.075);
            }
        }
        self.line(element, points, color, width, None);
    }

    /// A turn's arc with its arrowhead, labelled "name = angle" at its middle, `label_radius`
    /// from its centre.
    pub(super) fn labelled_turn(
        &mut self,
        element: Element,
        turn: Turn,
        name: &str,
        color: Rgba,
        label_radius: f64,
    ) {
        let Turn {
            center,
            axis,
            from,
            radius,
            angle,
        } = turn;
        let arc = swept_arc_about(center, center + from * radius, axis, angle);
        let label_at =
            center + crate::math::axis_angle::rodrigues(axis, angle / 2.0) * from * label_radius;
        self.turning_arc(element, arc, color, 3.0);
        self.label(
            element,
            label_at,
            format!("{name} = {}", degrees_label(angle)),
            color,
            16.0,
        );
    }

    pub(super) fn marker(&mut self, element: Element, position: DVec3, color: Rgba, radius: f32) {
        self.scene.markers.push(Marker {
            position,
            color,
            radius,
            element,
        });
    }

    pub(super) fn label(
        &mut self,
        element: Element,
        anchor: DVec3,
        text: impl Into<String>,
        color: Rgba,
        size: f32,
    ) {
        self.scene.labels.push(Label {
            anchor,
            text: text.into(),
            color: self.theme.text_tone(color),
            size,
            visible: !self.camera.sphere_hides(anchor),
            beside_radius: false,
            element,
        });
    }

    pub(super) fn name_point(&mut self, name: &'static str, world: DVec3) {
        self.scene.named_points.push(NamedPoint { name, world });
    }
}

/// `direction` (a unit vector), turned in the plane that it and the line of sight span until
/// it is at least `STEEPEST_ARROWHEAD_DEG` from the line of sight (either way along it). Its
/// projection keeps its direction on screen; seen exactly end-on there is none, and it stays.
fn turned_to_read(direction: DVec3, toward_eye: DVec3) -> DVec3 {
    let along = direction.dot(toward_eye);
    let across = direction - toward_eye * along;
    let steepest = STEEPEST_ARROWHEAD_DEG.to_radians();
    if across.length() >= steepest.sin() {
        return direction;
    }
    let Some(sideways) = across.try_normalize() else {
        return direction;
    };
    toward_eye * (steepest.cos() * along.signum()) + sideways * steepest.sin()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn degrees_between(a: DVec3, b: DVec3) -> f64 {
        a.angle_between(b).to_degrees()
    }

    #[test]
    fn an_arrowhead_near_end_on_is_turned_to_read_and_keeps_its_screen_direction() {
        let eye = DVec3::Z;
        for (tilt, sign) in [(5.0_f64, 1.0), (25.0, 1.0), (61.0, 1.0), (30.0, -1.0)] {
            let t = tilt.to_radians();
            let d = DVec3::new(t.sin() * 0.6, t.sin() * 0.8, sign * t.cos());
            let turned = turned_to_read(d, eye);
            assert!((turned.length() - 1.0).abs() < 1e-12);
            let from_sight = degrees_between(turned, eye * sign);
            assert!(
                (from_sight - STEEPEST_ARROWHEAD_DEG).abs() < 1e-9,
                "{tilt}: {from_sight}"
            );
            // Its picture (the part across the line of sight) points the same way.
            let (a, b) = (d - eye * d.z, turned - eye * turned.z);
            assert!(a.normalize().dot(b.normalize()) > 1.0 - 1e-12);
            // Still towards the eye if it was, still away if it was.
            assert_eq!(turned.z.signum(), sign);
        }
    }

    #[test]
    fn an_arrowhead_seen_from_the_side_or_exactly_end_on_stays() {
        let eye = DVec3::new(0.0, 0.6, 0.8);
        let side = DVec3::X;
        assert_eq!(turned_to_read(side, eye), side);
        let steep = (eye * 0.4 + side * 0.92).normalize();
        assert_eq!(turned_to_read(steep, eye), steep);
        assert_eq!(turned_to_read(eye, eye), eye);
        assert_eq!(turned_to_read(-eye, eye), -eye);
    }
}
