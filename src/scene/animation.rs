//! The animations of the window, as pure functions of time: what the figure shows at a
//! moment `t ∈ [0, 1]` of (1) the construction, (2) the composition read intrinsically or
//! extrinsically, (3) Euler's theorem's single turn.

use super::animation_frame::{AnimationFrame, AnimationKind};
use super::construction::Construction;
use super::params::Params;
use crate::math::AxisAngle;
use crate::math::axis_angle::rodrigues;
use crate::math::rotation::elementary;
use glam::DMat3;

// Titled here, where the construction is known: `animation_frame` stays below `params`.
impl AnimationKind {
    /// The story's name, in the words of the construction drawn.
    pub fn title(self, construction: Construction) -> &'static str {
        match self {
            AnimationKind::Construction => match construction {
                Construction::Zyz => "Construction: θ, then φ, then ψ about Q",
                Construction::Zyx => "Construction: θ, then φ, then ψ about n",
            },
            AnimationKind::Intrinsic => match construction {
                Construction::Zyz => "Intrinsic: z, new y, new z",
                Construction::Zyx => "Intrinsic: z, new y, new x",
            },
            AnimationKind::Extrinsic => match construction {
                Construction::Zyz => "Extrinsic: fixed z, fixed y, fixed z",
                Construction::Zyx => "Extrinsic: fixed x, fixed y, fixed z",
            },
            AnimationKind::Readings => match construction {
                Construction::Zyz => "Both readings: moving z, y, z and fixed z, y, z",
                Construction::Zyx => "Both readings: moving z, y, x and fixed x, y, z",
            },
            AnimationKind::EulerTheorem => "Euler's theorem: one turn about k",
            AnimationKind::GimbalLock => "Gimbal lock: θ to the lock and back",
            AnimationKind::Interpolation => "From A to B: slerp, linear ZYZ, linear ZYX",
            AnimationKind::Compose => "Order matters: A then B, then B then A",
        }
    }
}

/// What the figure shows at one moment.
#[derive(Clone, Debug, PartialEq)]
pub struct Animated {
    /// The frame's rotation now.
    pub rotation: DMat3,
    /// The construction's angles reached so far (φ, θ, ψ), for the path and the spin.
    pub angles: [f64; 3],
    /// The frames after each finished step (drawn faintly).
    pub steps_done: Vec<DMat3>,
    /// Which step (0, 1, 2) is moving, and a caption for it.
    pub caption: String,
    /// The turn in progress of a reading of the product (intrinsic, extrinsic): drawn as its
    /// axis and the arc turned so far.
    pub turning: Option<Turning>,
}

/// A turn in progress: about the unit `axis` (in the base frame), from the unit `from`
/// (across the axis) by `angle` so far; `angle_index` says which of φ, θ, ψ it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turning {
    pub axis: glam::DVec3,
    pub from: glam::DVec3,
    pub angle: f64,
    pub angle_index: usize,
    /// The cosine between the arrow the turn carries and its axis: 0 about a moving axis
    /// (the frame's arrows are perpendicular), else that arrow's height along the fixed
    /// axis, so its arc runs on the arrow's own circle of latitude.
    pub lift: f64,
}

/// How far along each of three equal steps `t` is.
fn step_fractions(t: f64) -> [f64; 3] {
    let t = t.clamp(0.0, 1.0) * 3.0;
    [
        t.min(1.0),
        (t - 1.0).clamp(0.0, 1.0),
        (t - 2.0).clamp(0.0, 1.0),
    ]
}

impl AnimationFrame {
    /// The figure at this moment of animating `params`.
    pub fn evaluate(&self, params: &Params) -> Animated {
        let [phi, theta, psi] = params.angles;
        let axes = params.construction.sequence().axes;
        let r = |axis: usize, angle: f64| elementary(axes[axis], angle);
        let [s0, s1, s2] = step_fractions(self.t);
        let step = if s1 == 0.0 {
            0
        } else if s2 == 0.0 {
            1
        } else {
            2
        };
        let deg = |a: f64| crate::shown::degrees_label(a);
        match self.kind {
            AnimationKind::Construction => {
                // θ first (about y), then φ (about z), then ψ (the spin).
                let angles = [phi * s1, theta * s0, psi * s2];
                let rotation = params.construction.sequence().compose(angles);
                let caption = match step {
                    0 => format!("1. about y by θ: {} of {}", deg(angles[1]), deg(theta)),
                    1 => format!("2. about z by φ: {} of {}", deg(angles[0]), deg(phi)),
                    _ => format!(
                        "3. spin by ψ about {} ({} stays put): {} of {}",
                        match params.construction {
                            Construction::Zyz => "the axis through Q",
                            Construction::Zyx => "n",
                        },
                        params.construction.carried_point().1,
                        deg(angles[2]),
                        deg(psi)
                    ),
                };
                Animated {
                    rotation,
                    angles,
                    steps_done: Vec::new(),
                    caption,
                    turning: None,
                }
            }
            AnimationKind::Readings => {
                let [moving, _] = readings(params, self.t);
                moving
            }
            AnimationKind::Intrinsic | AnimationKind::Extrinsic => {
                let intrinsic = self.kind == AnimationKind::Intrinsic;
                // The turns in the order they happen: the product read left to right about
                // the moving axes, or right to left about the fixed ones.
                let order = if intrinsic { [0, 1, 2] } else { [2, 1, 0] };
                let turn =
                    |k: usize, fraction: f64| r(order[k], params.angles[order[k]] * fraction);
                // A turn about a moving axis multiplies from the right, about a fixed one from the left.
                let then =
                    |done: DMat3, next: DMat3| if intrinsic { done * next } else { next * done };
                let rotation = [s0, s1, s2]
                    .iter()
                    .enumerate()
                    .fold(DMat3::IDENTITY, |done, (k, f)| then(done, turn(k, *f)));
                let steps_done: Vec<DMat3> = (0..step)
                    .scan(DMat3::IDENTITY, |done, k| {
                        *done = then(*done, turn(k, 1.0));
                        Some(*done)
                    })
                    .collect();
                let base_axis = axes[order[step]];
                let (axis, angle) = (
                    base_axis.letter(),
                    format!(
                        "{} = {}",
                        ["φ", "θ", "ψ"][order[step]],
                        deg(params.angles[order[step]])
                    ),
                );
                // The frame before the turn in progress, and that turn's axis in the base frame:
                // the moving axis as the frame carries it, or the fixed one.
                let before = steps_done_last(&steps_done);
                let turning_axis = if intrinsic {
                    before * base_axis.unit()
                } else {
                    base_axis.unit()
                };
                let across = before * crate::math::Axis::ALL[(base_axis.index() + 1) % 3].unit();
                let from = (across - turning_axis * across.dot(turning_axis))
                    .try_normalize()
                    .unwrap_or_else(|| super::geometry::any_perpendicular(turning_axis));
                let fractions = [s0, s1, s2];
                let turning = Some(Turning {
                    axis: turning_axis,
                    from,
                    angle: params.angles[order[step]] * fractions[step],
                    angle_index: order[step],
                    lift: across.dot(turning_axis),
                });
                // The frame's arrows are named n, o, a for x, y, z: the moving axis is named both ways.
                let frame_name = ['n', 'o', 'a'][base_axis.index()];
                let caption = if intrinsic {
                    let which = ["the axis", "the new axis", "the newest axis"][step];
                    format!(
                        "{}. about {which} {axis} (the frame's {frame_name}) by {angle}",
                        step + 1
                    )
                } else {
                    format!("{}. about the fixed {axis} axis by {angle}", step + 1)
                };
                // The same frame as a product Rz(φ′) Ry(θ′) R(ψ′) of the angles turned so far.
                let [fa, fb, fc] = if intrinsic {
                    [s0, s1, s2]
                } else {
                    [s2, s1, s0]
                };
                Animated {
                    rotation,
                    angles: [phi * fa, theta * fb, psi * fc],
                    steps_done,
                    caption,
                    turning,
                }
            }
            AnimationKind::EulerTheorem => {
                let aa = AxisAngle::from_matrix(&params.rotation);
                let angle = aa.angle * self.t.clamp(0.0, 1.0);
                Animated {
                    rotation: rodrigues(aa.axis, angle),
                    angles: params.angles,
                    steps_done: Vec::new(),
                    caption: format!(
                        "one turn about k by {}: {} of {}",
                        super::EULER_TURN,
                        deg(angle),
                        deg(aa.angle)
                    ),
                    turning: None,
                }
            }
            AnimationKind::GimbalLock => gimbal_lock(params, [s0, s1, s2], step),
            AnimationKind::Compose => compose(params, self.t),
            AnimationKind::Interpolation => {
                let (from, to) = params.interpolation_ends();
                let t = self.t.clamp(0.0, 1.0);
                Animated {
                    rotation: crate::math::Interpolation::new(from, to, crate::math::Method::Slerp)
                        .at(t),
                    angles: params.angles,
                    steps_done: Vec::new(),
                    caption: format!(
                        "slerp, linear ZYZ and linear ZYX from A to B together: t = {}",
                        crate::shown::fixed(t, 2)
                    ),
                    turning: None,
                }
            }
        }
    }
}

/// Both readings at `t`, step for step: the intrinsic one (the frame n, o, a) and the
/// extrinsic one (drawn as n′, o′, a′), each captioned with the axes it turns about.
pub fn readings(params: &Params, t: f64) -> [Animated; 2] {
    let at = |kind| AnimationFrame { kind, t }.evaluate(params);
    let (mut moving, mut fixed) = (at(AnimationKind::Intrinsic), at(AnimationKind::Extrinsic));
    moving.caption = format!("moving axes, n, o, a (dashed): {}", moving.caption);
    fixed.caption = format!("fixed axes, n′, o′, a′ (dotted): {}", fixed.caption);
    [moving, fixed]
}

/// A turn of the "Order matters" story as its caption names it: "Rz(90°)" about "z" for a
/// turn about a base axis, else its angle about its axis; the identity as "I".
fn turn_words(m: &DMat3) -> (String, String) {
    let aa = AxisAngle::from_matrix(m);
    if !aa.axis_defined {
        return ("I".into(), "no axis".into());
    }
    let deg = crate::shown::degrees_label;
    for axis in crate::math::Axis::ALL {
        let along = aa.axis.dot(axis.unit());
        if (along.abs() - 1.0).abs() < 1e-12 {
            let letter = axis.letter();
            let angle = aa.angle * along.signum();
            return (format!("R{letter}({})", deg(angle)), letter.to_string());
        }
    }
    (
        deg(aa.angle),
        format!("k = {}", super::order::vector_text(aa.axis)),
    )
}

/// Order matters, from the identity each time: in the first half A then B about the fixed
/// axes (A about its axis, then B about its axis fixed in space: B·A); in the second B then
/// A (A·B, the ghost n′, o′, a′). Each half's end is its product, exactly; the first half's
/// result stays, faint, through the second. Without a comparison (`params.compose`), A is
/// the rotation and B the identity.
fn compose(params: &Params, t: f64) -> Animated {
    let order = params.compose.unwrap_or(super::order::Order {
        a: params.rotation,
        b: DMat3::IDENTITY,
    });
    let t = t.clamp(0.0, 1.0);
    let second_half = t > 0.5;
    let (first, second, names) = if second_half {
        (order.b, order.a, ["B", "A", "AB (n′, o′, a′)"])
    } else {
        (order.a, order.b, ["A", "B", "BA"])
    };
    // The half's two steps, each a quarter of the run.
    let u = if second_half { t * 2.0 - 1.0 } else { t * 2.0 };
    let (s0, s1) = ((u * 2.0).min(1.0), (u * 2.0 - 1.0).clamp(0.0, 1.0));
    let part = |m: &DMat3, s: f64| {
        if s >= 1.0 {
            *m
        } else {
            let aa = AxisAngle::from_matrix(m);
            rodrigues(aa.axis, aa.angle * s)
        }
    };
    // A turn about a fixed axis acts on the left.
    let rotation = part(&second, s1) * part(&first, s0);
    let mut steps_done = Vec::new();
    if second_half {
        steps_done.push(order.ba());
    }
    let step = usize::from(s0 >= 1.0 && s1 > 0.0);
    if step == 1 {
        steps_done.push(first);
    }
    let (first_turn, first_axis) = turn_words(&first);
    let (second_turn, second_axis) = turn_words(&second);
    let deg = crate::shown::degrees_label;
    let now = [&first, &second][step];
    let total = AxisAngle::from_matrix(now).angle;
    let so_far = total * [s0, s1][step];
    let caption = format!(
        "{} then {}: {first_turn} about {first_axis}, then {second_turn} about the fixed {second_axis}, ending on {}; now {}: {} of {}",
        names[0],
        names[1],
        names[2],
        names[step],
        deg(so_far),
        deg(total)
    );
    Animated {
        rotation,
        angles: params.angles,
        steps_done,
        caption,
        turning: None,
    }
}

/// The frame after the last finished step (the identity before the first).
fn steps_done_last(steps_done: &[DMat3]) -> DMat3 {
    steps_done.last().copied().unwrap_or(DMat3::IDENTITY)
}

/// How far the outer angles turn against each other at the lock.
const LOCKED_TURN_DEG: f64 = 60.0;

/// The gimbal-lock story in three equal steps: θ to the nearest lock angle; there φ and ψ
/// turned against each other (φ + δ with ψ ∓ δ, the sign that keeps the fixed combination,
/// δ up to 60° and back), which moves two rings and not the frame; θ back again.
fn gimbal_lock(params: &Params, [s0, s1, s2]: [f64; 3], step: usize) -> Animated {
    let [phi, theta, psi] = params.angles;
    let sequence = params.construction.sequence();
    let lock = sequence
        .lock_angles()
        .into_iter()
        .min_by(|a, b| (a - theta).abs().total_cmp(&(b - theta).abs()))
        .unwrap_or(0.0);
    let at_lock = |delta: f64, sign: f64| sequence.compose([phi + delta, lock, psi + sign * delta]);
    let one_degree = 1f64.to_radians();
    let sign = if crate::math::max_abs_difference(&at_lock(one_degree, -1.0), &at_lock(0.0, 1.0))
        < 1e-12
    {
        -1.0
    } else {
        1.0
    };
    let delta = LOCKED_TURN_DEG.to_radians() * (std::f64::consts::PI * s1).sin();
    let middle = theta + (lock - theta) * (s0 - s2);
    let angles = [phi + delta, middle, psi + sign * delta];
    let deg = crate::shown::degrees_label;
    let fixed = if sign < 0.0 { "φ + ψ" } else { "φ − ψ" };
    let caption = match step {
        0 => format!(
            "1. θ to {}: the inner ring's axis comes onto the outer ring's",
            deg(lock)
        ),
        1 => format!(
            "2. locked: φ and ψ change {} ({fixed} stays); the outer rings move, the inner ring and the frame do not: the angles' rates have lost a direction",
            if sign < 0.0 { "oppositely" } else { "together" }
        ),
        _ => format!("3. θ back to {}: three independent turns again", deg(theta)),
    };
    Animated {
        rotation: sequence.compose(angles),
        angles,
        steps_done: Vec::new(),
        caption,
        turning: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;
    use crate::scene::Construction;

    #[test]
    fn every_animation_ends_at_the_rotation_and_starts_at_identity() {
        let params = Params::default();
        for kind in AnimationKind::ALL {
            if kind == AnimationKind::GimbalLock {
                continue; // It starts at the rotation, not at the identity.
            }
            let start = AnimationFrame { kind, t: 0.0 }.evaluate(&params);
            assert!(
                max_abs_difference(&start.rotation, &DMat3::IDENTITY) < 1e-15,
                "{kind:?}"
            );
            let end = AnimationFrame { kind, t: 1.0 }.evaluate(&params);
            assert!(
                max_abs_difference(&end.rotation, &params.rotation) < 1e-14,
                "{kind:?}"
            );
        }
    }

    #[test]
    fn intrinsic_and_extrinsic_pass_different_frames_on_the_way() {
        let params = Params::default();
        let intrinsic = AnimationFrame {
            kind: AnimationKind::Intrinsic,
            t: 0.5,
        }
        .evaluate(&params);
        let extrinsic = AnimationFrame {
            kind: AnimationKind::Extrinsic,
            t: 0.5,
        }
        .evaluate(&params);
        assert!(max_abs_difference(&intrinsic.rotation, &extrinsic.rotation) > 0.1);
        assert_eq!(intrinsic.steps_done.len(), 1);
        assert!(
            intrinsic
                .caption
                .starts_with("2. about the new axis y (the frame's o)"),
            "{}",
            intrinsic.caption
        );
        assert!(
            extrinsic.caption.starts_with("2. about the fixed y axis"),
            "{}",
            extrinsic.caption
        );
    }

    #[test]
    fn construction_goes_theta_then_phi_then_psi() {
        let params = Params::default();
        let third = AnimationFrame {
            kind: AnimationKind::Construction,
            t: 1.0 / 3.0,
        }
        .evaluate(&params);
        assert!((third.angles[1] - params.angles[1]).abs() < 1e-12 && third.angles[0] == 0.0);
        let two_thirds = AnimationFrame {
            kind: AnimationKind::Construction,
            t: 2.0 / 3.0,
        }
        .evaluate(&params);
        assert!(
            (two_thirds.angles[0] - params.angles[0]).abs() < 1e-12 && two_thirds.angles[2] == 0.0
        );
    }

    #[test]
    fn gimbal_lock_reaches_the_lock_and_keeps_the_frame_still_there() {
        for (construction, lock) in [(Construction::Zyz, 0.0), (Construction::Zyx, 90.0)] {
            let params =
                Params::from_angles(construction, [30f64, 60.0, 40.0].map(f64::to_radians));
            let frame = |t: f64| {
                AnimationFrame {
                    kind: AnimationKind::GimbalLock,
                    t,
                }
                .evaluate(&params)
            };
            let locked = frame(1.0 / 3.0);
            assert!((locked.angles[1] - f64::to_radians(lock)).abs() < 1e-12);
            let turning = frame(0.5);
            assert!(
                (turning.angles[0] - locked.angles[0]).abs() > 0.5,
                "{construction:?}"
            );
            assert!(max_abs_difference(&turning.rotation, &locked.rotation) < 1e-12);
            assert!(
                turning
                    .caption
                    .contains("the angles' rates have lost a direction"),
                "{}",
                turning.caption
            );
            assert!(max_abs_difference(&frame(1.0).rotation, &params.rotation) < 1e-14);
            assert!(max_abs_difference(&frame(0.0).rotation, &params.rotation) < 1e-14);
        }
    }

    #[test]
    fn compose_ends_its_halves_on_ba_and_ab() {
        use crate::math::rotation::{ry, rz};
        use crate::scene::order::Order;
        let quarter = std::f64::consts::FRAC_PI_2;
        for order in [
            Order {
                a: rz(quarter),
                b: ry(quarter),
            },
            Order {
                a: Construction::Zyz.sequence().compose([0.3, 1.1, -0.7]),
                b: rodrigues(glam::DVec3::new(1.0, -2.0, 0.5).normalize(), -2.4),
            },
        ] {
            let mut params = Params::from_matrix(order.ba());
            params.compose = Some(order);
            let at = |t: f64| {
                AnimationFrame {
                    kind: AnimationKind::Compose,
                    t,
                }
                .evaluate(&params)
            };
            assert!(max_abs_difference(&at(0.0).rotation, &DMat3::IDENTITY) < 1e-15);
            assert!(max_abs_difference(&at(0.25).rotation, &order.a) < 1e-12);
            assert!(max_abs_difference(&at(0.5).rotation, &order.ba()) < 1e-12);
            assert!(max_abs_difference(&at(0.75).rotation, &order.b) < 1e-12);
            assert!(max_abs_difference(&at(1.0).rotation, &order.ab()) < 1e-12);
            // The second half starts over from the identity, the first's result kept faint.
            let restart = at(0.5 + 1e-9);
            assert!(max_abs_difference(&restart.rotation, &DMat3::IDENTITY) < 1e-6);
            assert!(max_abs_difference(&restart.steps_done[0], &order.ba()) < 1e-12);
        }
        let params = {
            let order = Order {
                a: rz(quarter),
                b: ry(quarter),
            };
            let mut params = Params::from_matrix(order.ba());
            params.compose = Some(order);
            params
        };
        let caption = |t: f64| {
            AnimationFrame {
                kind: AnimationKind::Compose,
                t,
            }
            .evaluate(&params)
            .caption
        };
        assert_eq!(
            caption(0.125),
            "A then B: Rz(90°) about z, then Ry(90°) about the fixed y, ending on BA; now A: 45° of 90°"
        );
        assert!(
            caption(0.375).ends_with("now B: 45° of 90°"),
            "{}",
            caption(0.375)
        );
        assert!(
            caption(0.875).starts_with(
                "B then A: Ry(90°) about y, then Rz(90°) about the fixed z, ending on AB (n′, o′, a′); now A"
            ),
            "{}",
            caption(0.875)
        );
    }

    #[test]
    fn both_readings_pass_through_their_own_frames_and_end_on_r() {
        use crate::math::rotation::{rx, ry, rz};
        let close = |a: &DMat3, b: &DMat3| max_abs_difference(a, b) < 1e-12;
        for (construction, last) in [
            (Construction::Zyz, rz as fn(f64) -> DMat3),
            (Construction::Zyx, rx),
        ] {
            for angles in [
                [30.0f64, 45.0, 60.0],
                [200.0, -70.0, 310.0],
                [10.0, 0.0, 80.0],
            ] {
                let [phi, theta, psi] = angles.map(f64::to_radians);
                let params = Params::from_angles(construction, [phi, theta, psi]);
                let r = params.rotation;
                let at = |t: f64| readings(&params, t).map(|a| a.rotation);
                // Each step's end: the moving axes reading has Rz(φ), then Rz(φ) Ry(θ); the
                // fixed axes one R(ψ), then Ry(θ) R(ψ).
                let [moving, fixed] = at(1.0 / 3.0);
                assert!(close(&moving, &rz(phi)), "{construction:?} {angles:?}");
                assert!(close(&fixed, &last(psi)), "{construction:?} {angles:?}");
                let [moving, fixed] = at(2.0 / 3.0);
                assert!(close(&moving, &(rz(phi) * ry(theta))));
                assert!(close(&fixed, &(ry(theta) * last(psi))));
                let [moving, fixed] = at(1.0);
                assert!(close(&moving, &r) && close(&fixed, &r), "both end on R");
                // Between, the two frames differ (where the angles do).
                let [moving, fixed] = at(0.5);
                if phi != psi {
                    assert!(max_abs_difference(&moving, &fixed) > 1e-3);
                }
                // The animation's own frame is the moving axes' reading.
                let now = AnimationFrame {
                    kind: AnimationKind::Readings,
                    t: 0.5,
                }
                .evaluate(&params);
                assert!(close(&now.rotation, &moving));
            }
        }
    }

    #[test]
    fn both_readings_are_captioned_with_the_axes_they_turn_about() {
        let params = Params::default();
        let [moving, fixed] = readings(&params, 0.5);
        assert_eq!(
            moving.caption,
            "moving axes, n, o, a (dashed): 2. about the new axis y (the frame's o) by θ = 45°"
        );
        assert_eq!(
            fixed.caption,
            "fixed axes, n′, o′, a′ (dotted): 2. about the fixed y axis by θ = 45°"
        );
        let [moving, fixed] = readings(&params, 0.1);
        assert!(
            moving
                .caption
                .ends_with("1. about the axis z (the frame's a) by φ = 30°")
        );
        assert!(
            fixed
                .caption
                .ends_with("1. about the fixed z axis by ψ = 60°")
        );
    }

    #[test]
    fn intrinsic_angles_so_far_build_the_frame_of_the_moment() {
        for kind in [AnimationKind::Intrinsic, AnimationKind::Extrinsic] {
            for t in [0.2, 0.5, 0.8] {
                let params = Params::default();
                let now = AnimationFrame { kind, t }.evaluate(&params);
                let rebuilt = params.construction.sequence().compose(now.angles);
                assert!(
                    max_abs_difference(&rebuilt, &now.rotation) < 1e-14,
                    "{kind:?} {t}"
                );
            }
        }
    }
}
