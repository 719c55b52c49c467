//! Choosing a view: how far apart the figure's axes lie on screen and how open the gimbal's
//! rings are seen from a camera, and a search near a wanted view for one where no two axes
//! that differ in space nearly coincide on screen and every ring is seen open. The lecture's
//! figures and the lesson's steps were given their views with it (tests/views.rs holds them
//! to it), and a figure that shows the gimbal or the body takes its default view from it.

use super::animation_frame::{AnimationFrame, AnimationKind};
use super::body::BodyModel;
use super::builder::{AXIS_LENGTH, EULER_AXIS_LENGTH, FRAME_LENGTH};
use super::camera::{Camera, TEXTBOOK_AZIMUTH_DEG, TEXTBOOK_ELEVATION_DEG};
use super::elements::Element;
use super::gimbal::rings;
use super::params::Params;
use glam::{DMat3, DVec3};

/// Two drawn directions whose |cosine| is above 1 − this are one line in space (a = z at
/// gimbal lock, n = y after a quarter turn about z): drawn, and labelled, as one.
pub const EQUAL_IN_SPACE: f64 = 1e-9;
/// The smallest angle on screen (degrees) between two drawn axes that differ in space, in
/// every figure of the lecture and every step of the lesson.
pub const SEPARATION_DEG: f64 = 8.0;
/// What a search asks for: a little more than [`SEPARATION_DEG`], so that the view found
/// is not on the edge of it.
pub const SOUGHT_SEPARATION_DEG: f64 = 10.0;
/// The least openness of a gimbal ring: its picture, an ellipse, at least a third as wide
/// as it is long (the width over the length is |m · v| for a ring across m seen along v).
pub const RING_OPENNESS: f64 = 1.0 / 3.0;
/// What a search asks of the rings, a little more than [`RING_OPENNESS`].
pub const SOUGHT_RING_OPENNESS: f64 = 0.4;
/// A search keeps every axis at least this far (degrees) from the line of sight: nearer, it
/// is a stub pointing at the viewer, and its angle on screen says little.
pub const OFF_SIGHT_DEG: f64 = 20.0;
/// A search keeps the textbook's sides: x's picture points to the left of the origin's and
/// y's to the right, each at least this far (degrees) off the vertical.
pub const SIDE_DEG: f64 = 15.0;
/// The search's reach: this far (degrees) either way of the wanted azimuth, at elevations
/// from the lowest to the highest here, in whole degrees.
const SEARCH_AZIMUTH_DEG: i32 = 90;
const SEARCH_ELEVATIONS_DEG: std::ops::RangeInclusive<i32> = 10..=60;
/// The moments of an animation at which the gimbal's rings are checked.
const ANIMATION_SAMPLES: u32 = 24;

/// Whether two directions are one line in space (either sense).
pub fn one_line(u: DVec3, v: DVec3) -> bool {
    u.dot(v).abs() > 1.0 - EQUAL_IN_SPACE
}

/// Whether two directions are one and the same (their arrows lie on each other).
pub fn same_direction(u: DVec3, v: DVec3) -> bool {
    u.dot(v) > 1.0 - EQUAL_IN_SPACE
}

/// An axis the figure draws from the origin: its name, its unit direction and its length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawnAxis {
    pub name: &'static str,
    pub direction: DVec3,
    pub length: f64,
}

/// The axes `params` draws from the origin, as `build_scene` draws them: the base axes x, y,
/// z, the frame n, o, a (the columns of R) and Euler's axis k, whose line also runs out
/// along −k, each where its element is shown (k where it is defined).
pub fn drawn_axes(params: &Params) -> Vec<DrawnAxis> {
    let mut axes = Vec::new();
    let axis = |name, direction, length| DrawnAxis {
        name,
        direction,
        length,
    };
    if params.show.contains(Element::Axes) {
        axes.extend([
            axis("x", DVec3::X, AXIS_LENGTH),
            axis("y", DVec3::Y, AXIS_LENGTH),
            axis("z", DVec3::Z, AXIS_LENGTH),
        ]);
    }
    if params.show.contains(Element::Frame) {
        let r = params.rotation;
        axes.extend([
            axis("n", r.x_axis, FRAME_LENGTH),
            axis("o", r.y_axis, FRAME_LENGTH),
            axis("a", r.z_axis, FRAME_LENGTH),
        ]);
    }
    let k = crate::math::Readout::of(&params.rotation).axis_angle;
    if params.show.contains(Element::EulerAxis) && k.axis_defined {
        axes.extend([
            axis("k", k.axis, EULER_AXIS_LENGTH),
            axis("−k", -k.axis, EULER_AXIS_LENGTH),
        ]);
    }
    axes
}

/// The angle (degrees) between the pictures of two arrows from the origin to `u` and `v`
/// (world points) seen by `camera`: 0 where either is seen end-on, as a point.
pub fn on_screen_angle_deg(camera: &Camera, u: DVec3, v: DVec3) -> f64 {
    let image = |p: DVec3| {
        let origin = camera.on_screen(DVec3::ZERO)?;
        camera.on_screen(p).map(|q| q - origin)
    };
    match (image(u), image(v)) {
        (Some(a), Some(b)) if a.length() > 1e-12 && b.length() > 1e-12 => {
            a.perp_dot(b).abs().atan2(a.dot(b)).to_degrees()
        }
        _ => 0.0,
    }
}

/// Two drawn axes and the angle between them on screen.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosestPair {
    pub first: &'static str,
    pub second: &'static str,
    pub angle_deg: f64,
}

/// The two drawn axes of `params` that lie closest on screen from its camera, of those that
/// are not one line in space (`None` with fewer than two such).
pub fn closest_pair(params: &Params) -> Option<ClosestPair> {
    closest_pair_from(&drawn_axes(params), &params.camera)
}

fn closest_pair_from(axes: &[DrawnAxis], camera: &Camera) -> Option<ClosestPair> {
    let mut closest: Option<ClosestPair> = None;
    for (i, u) in axes.iter().enumerate() {
        for v in &axes[i + 1..] {
            if one_line(u.direction, v.direction) {
                continue;
            }
            let angle_deg =
                on_screen_angle_deg(camera, u.direction * u.length, v.direction * v.length);
            if closest.as_ref().is_none_or(|c| angle_deg < c.angle_deg) {
                closest = Some(ClosestPair {
                    first: u.name,
                    second: v.name,
                    angle_deg,
                });
            }
        }
    }
    closest
}

/// The smallest angle (degrees) between a drawn axis and the line of sight through the
/// origin (90 with no axis drawn).
pub fn nearest_to_line_of_sight_deg(params: &Params) -> f64 {
    off_sight_from(&drawn_axes(params), &params.camera)
}

fn off_sight_from(axes: &[DrawnAxis], camera: &Camera) -> f64 {
    let toward_eye = camera.toward_eye_from(DVec3::ZERO);
    axes.iter()
        .map(|a| {
            a.direction
                .dot(toward_eye)
                .abs()
                .min(1.0)
                .acos()
                .to_degrees()
        })
        .fold(90.0, f64::min)
}

/// How open each gimbal ring (outer, middle, inner) is seen from `camera` at these angles
/// (radians) of the construction's sequence: the width of its picture over its length,
/// |m · v| for the ring's axis m and the line of sight v through the origin (1 seen face
/// on, 0 edge-on).
pub fn ring_openness(params: &Params, angles: [f64; 3], camera: &Camera) -> [f64; 3] {
    let toward_eye = camera.toward_eye_from(DVec3::ZERO);
    rings(params.construction, angles).map(|ring| ring.axis.dot(toward_eye).abs())
}

/// The angles the gimbal is drawn at: the figure's, and with an animation those of every
/// moment sampled.
pub fn gimbal_angles(params: &Params, animation: Option<AnimationKind>) -> Vec<[f64; 3]> {
    let mut angles = vec![params.angles];
    if let Some(kind) = animation {
        angles.extend((0..=ANIMATION_SAMPLES).map(|i| {
            AnimationFrame {
                kind,
                t: f64::from(i) / f64::from(ANIMATION_SAMPLES),
            }
            .evaluate(params)
            .angles
        }));
    }
    angles
}

/// What a view must give.
#[derive(Clone, Debug, PartialEq)]
pub struct Wanted {
    /// The least angle on screen (degrees) between drawn axes that differ in space.
    pub separation_deg: f64,
    /// The least angle (degrees) between a drawn axis and the line of sight.
    pub off_sight_deg: f64,
    /// The least openness of every gimbal ring at each of these angles (none: no gimbal).
    pub ring_openness: f64,
    pub ring_angles: Vec<[f64; 3]>,
    /// Whether x must point to the left on screen and y to the right (by [`SIDE_DEG`]).
    pub textbook_sides: bool,
    /// The body drawn, carried by this rotation, which must read (`body_reads`).
    pub body: Option<(BodyModel, DMat3)>,
}

/// The most a body's key axis may lie along the line of sight (|cos|): the aircraft's nose
/// and the gripper's approach at least 41° off it, so they are seen across, not end-on.
pub const BODY_AXIS_ALONG_SIGHT: f64 = 0.75;
/// The least the aircraft's wings' plane is seen open (|cos| of its normal, a, with the line
/// of sight): a wing seen edge-on is a line.
pub const WINGS_OPEN: f64 = 0.3;

/// How nearly a side view looks along the wings (|cos| of o with the line of sight): seen
/// so, the fuselage, fin and tailplane show the pitch as a profile does.
pub const SIDE_ON: f64 = 0.8;

/// Whether the body `model`, carried by `r`, reads from `camera`: the aircraft with its nose
/// across the line of sight and its wings open, or seen side-on (its profile); the gripper
/// with its approach across it and its fingers apart on screen (their sliding axis o not
/// along it either).
pub fn body_reads(model: BodyModel, r: DMat3, camera: &Camera) -> bool {
    let toward_eye = camera.toward_eye_from(DVec3::ZERO);
    let along = |axis: DVec3| axis.dot(toward_eye).abs();
    match model {
        BodyModel::Aircraft => {
            along(r.x_axis) <= BODY_AXIS_ALONG_SIGHT
                && (along(r.z_axis) >= WINGS_OPEN || along(r.y_axis) >= SIDE_ON)
        }
        BodyModel::Gripper => {
            along(r.z_axis) <= BODY_AXIS_ALONG_SIGHT && along(r.y_axis) <= BODY_AXIS_ALONG_SIGHT
        }
    }
}

/// The default view of a figure that shows the body: the one nearest the textbook view, with
/// its sides, where the body reads (`body_reads`) and no two axes nearly coincide; the
/// textbook view where none does.
pub fn body_view(params: &Params) -> (f64, f64) {
    let textbook = (TEXTBOOK_AZIMUTH_DEG, TEXTBOOK_ELEVATION_DEG);
    let body = Some((params.body, params.rotation));
    [SOUGHT_SEPARATION_DEG, SEPARATION_DEG]
        .into_iter()
        .find_map(|separation_deg| {
            let wanted = Wanted {
                separation_deg,
                body,
                ..Wanted::axes_apart()
            };
            view_near(params, textbook, &wanted)
        })
        .unwrap_or(textbook)
}

/// Whether `camera` shows x pointing to the left and y to the right, each at least
/// [`SIDE_DEG`] off the vertical, as the textbook view does.
pub fn keeps_textbook_sides(camera: &Camera) -> bool {
    let sideways = |axis: DVec3| {
        let (origin, tip) = (camera.on_screen(DVec3::ZERO), camera.on_screen(axis));
        match (origin, tip) {
            (Some(o), Some(t)) => (t - o).try_normalize().map_or(0.0, |d| d.x),
            _ => 0.0,
        }
    };
    let least = SIDE_DEG.to_radians().sin();
    sideways(DVec3::X * AXIS_LENGTH) <= -least && sideways(DVec3::Y * AXIS_LENGTH) >= least
}

impl Wanted {
    /// Axes apart by [`SOUGHT_SEPARATION_DEG`], none near the line of sight, x to the left
    /// and y to the right, no gimbal.
    pub fn axes_apart() -> Wanted {
        Wanted {
            separation_deg: SOUGHT_SEPARATION_DEG,
            off_sight_deg: OFF_SIGHT_DEG,
            ring_openness: 0.0,
            ring_angles: Vec::new(),
            textbook_sides: true,
            body: None,
        }
    }

    /// Whether `params`'s figure seen by `camera` gives it.
    pub fn met_by(&self, params: &Params, camera: &Camera) -> bool {
        self.met(params, &drawn_axes(params), camera)
    }

    fn met(&self, params: &Params, axes: &[DrawnAxis], camera: &Camera) -> bool {
        (!self.textbook_sides || keeps_textbook_sides(camera))
            && self
                .body
                .is_none_or(|(model, r)| body_reads(model, r, camera))
            && self.ring_angles.iter().all(|&angles| {
                ring_openness(params, angles, camera)
                    .iter()
                    .all(|&o| o >= self.ring_openness)
            })
            && off_sight_from(axes, camera) >= self.off_sight_deg
            && closest_pair_from(axes, camera).is_none_or(|c| c.angle_deg >= self.separation_deg)
    }
}

/// The view (azimuth, elevation, degrees) nearest `near` from which `params`'s figure gives
/// `wanted`: `near` itself where it does, else the nearest (by the angle between the eye's
/// directions) of the views in whole degrees within [`SEARCH_AZIMUTH_DEG`] of its azimuth,
/// at elevations 10° to 60°; `None` where none does.
pub fn view_near(params: &Params, near: (f64, f64), wanted: &Wanted) -> Option<(f64, f64)> {
    let axes = drawn_axes(params);
    let camera = params.camera.looking_from(near.0, near.1);
    if wanted.met(params, &axes, &camera) {
        return Some(near);
    }
    let wanted_eye = camera.eye_direction();
    let start = near.0.round() as i32;
    let mut views: Vec<(f64, i32, i32, i32)> = (-SEARCH_AZIMUTH_DEG..=SEARCH_AZIMUTH_DEG)
        .flat_map(|turn| {
            SEARCH_ELEVATIONS_DEG.map(move |elevation| (start + turn, elevation, turn.abs()))
        })
        .map(|(azimuth, elevation, turn)| {
            let eye = camera
                .looking_from(f64::from(azimuth), f64::from(elevation))
                .eye_direction();
            let apart = eye.dot(wanted_eye).clamp(-1.0, 1.0).acos();
            (apart, turn, azimuth, elevation)
        })
        .collect();
    views.sort_by(|a, b| {
        a.0.total_cmp(&b.0)
            .then(a.1.cmp(&b.1))
            .then(a.2.cmp(&b.2))
            .then(a.3.cmp(&b.3))
    });
    views
        .into_iter()
        .map(|(_, _, azimuth, elevation)| (f64::from(azimuth), f64::from(elevation)))
        .find(|&(azimuth, elevation)| {
            wanted.met(params, &axes, &camera.looking_from(azimuth, elevation))
        })
        .map(|(azimuth, elevation)| (normalized_azimuth(azimuth), elevation))
}

/// An azimuth in (−180°, 180°].
fn normalized_azimuth(azimuth: f64) -> f64 {
    let a = azimuth.rem_euclid(360.0);
    if a > 180.0 { a - 360.0 } else { a }
}

/// The default view of a figure that shows the gimbal (and `animation`, where one plays):
/// the one nearest the textbook view, with its sides (x to the left, y to the right), where
/// every ring is open all along and no two axes nearly coincide on screen; asking for less
/// where no view gives that, and the textbook view itself where no view opens every ring.
pub fn gimbal_view(params: &Params, animation: Option<AnimationKind>) -> (f64, f64) {
    let ring_angles = gimbal_angles(params, animation);
    let textbook = (TEXTBOOK_AZIMUTH_DEG, TEXTBOOK_ELEVATION_DEG);
    // The textbook's sides kept first; the rings asked for less open step by step.
    let asks = [true, false].into_iter().flat_map(|textbook_sides| {
        [
            (SOUGHT_SEPARATION_DEG, SOUGHT_RING_OPENNESS),
            (
                SOUGHT_SEPARATION_DEG,
                (SOUGHT_RING_OPENNESS + RING_OPENNESS) / 2.0,
            ),
            (SEPARATION_DEG, RING_OPENNESS),
        ]
        .map(|(separation_deg, ring_openness)| {
            (separation_deg, OFF_SIGHT_DEG, ring_openness, textbook_sides)
        })
    });
    asks.chain([(0.0, 0.0, RING_OPENNESS, false)])
        .find_map(
            |(separation_deg, off_sight_deg, ring_openness, textbook_sides)| {
                let wanted = Wanted {
                    separation_deg,
                    off_sight_deg,
                    ring_openness,
                    ring_angles: ring_angles.clone(),
                    textbook_sides,
                    body: None,
                };
                view_near(params, textbook, &wanted)
            },
        )
        .unwrap_or(textbook)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::ElementSet;

    fn deg(a: [f64; 3]) -> [f64; 3] {
        a.map(f64::to_radians)
    }

    #[test]
    fn the_angle_on_screen_is_the_pictures() {
        // From straight above (orthographic, so no perspective), x and y are 90° apart and
        // z is seen end-on.
        let camera = Camera {
            projection: crate::scene::Projection::Orthographic { fov_deg: 27.0 },
            ..Camera::default().looking_from(0.0, 90.0)
        };
        assert!((on_screen_angle_deg(&camera, DVec3::X, DVec3::Y) - 90.0).abs() < 1e-9);
        assert_eq!(on_screen_angle_deg(&camera, DVec3::X, DVec3::Z), 0.0);
        // Opposite arrows are opposite on screen, in perspective too.
        let camera = Camera::default();
        let k = DVec3::new(1.0, 2.0, 2.0) / 3.0;
        assert!((on_screen_angle_deg(&camera, k, -k) - 180.0).abs() < 1e-9);
    }

    #[test]
    fn one_line_in_space_is_not_a_near_miss() {
        // At gimbal lock a = z and n = y: those pairs are not counted.
        let mut params =
            Params::from_angles(crate::scene::Construction::Zyz, deg([90.0, 0.0, 0.0]));
        params.show = ElementSet::parse_list("axes,frame").unwrap();
        let closest = closest_pair(&params).unwrap();
        assert!(closest.angle_deg > 20.0, "{closest:?}");
    }

    #[test]
    fn the_search_keeps_a_good_view_and_moves_off_a_bad_one() {
        let mut params = Params::default();
        params.show.set(Element::EulerAxis, false);
        let textbook = (TEXTBOOK_AZIMUTH_DEG, TEXTBOOK_ELEVATION_DEG);
        let wanted = Wanted {
            separation_deg: 8.0,
            ..Wanted::axes_apart()
        };
        assert_eq!(view_near(&params, textbook, &wanted), Some(textbook));
        // Euler's axis k lies within a degree of o from the textbook view.
        let mut with_k = params;
        with_k.show.set(Element::EulerAxis, true);
        let view = view_near(&with_k, textbook, &Wanted::axes_apart()).unwrap();
        assert_ne!(view, textbook);
        with_k.camera = with_k.camera.looking_from(view.0, view.1);
        assert!(closest_pair(&with_k).unwrap().angle_deg >= SOUGHT_SEPARATION_DEG);
    }

    #[test]
    fn the_gimbal_s_view_opens_every_ring() {
        for angles in [[30.0, 45.0, 60.0], [30.0, 0.0, 60.0], [0.0, 90.0, 0.0]] {
            let mut params = Params::from_angles(crate::scene::Construction::Zyz, deg(angles));
            params.show.set(Element::Gimbal, true);
            let (az, el) = gimbal_view(&params, None);
            let camera = params.camera.looking_from(az, el);
            let open = ring_openness(&params, params.angles, &camera);
            assert!(
                open.iter().all(|&o| o >= RING_OPENNESS),
                "{angles:?}: {open:?}"
            );
        }
    }
}
