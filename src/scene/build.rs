//! `Params` → `Scene`: the lecture's figure as world-space primitives. Pure; no GPU.
//!
//! The points of interest, in drawing order:
//! 1. the grid of meridians and circles of latitude (every 30°, the equator stronger);
//! 2. the base axes x, y, z (solid) and the rotated frame n, o, a (dashed, same hues);
//! 3. N's path to Q: θ down the meridian in the x–z plane, then φ along the latitude, each
//!    angle marked at the origin;
//! 4. the spin ψ about the axis through Q;
//! 5. Euler's axis k and the arc a point sweeps turning by θ about it.

use super::animation_frame::AnimationKind;
use super::builder::{
    ABOVE_GRID, AXIS_LENGTH, Builder, DASH, EULER_AXIS_LENGTH, FRAME_LENGTH, ON_SPHERE, Turn,
};
use super::construction::Construction;
use super::elements::{Element, ElementSet};
use super::geometry::{any_perpendicular, circle, swept_arc, swept_arc_in_steps};
use super::palette::{self, Theme};
use super::params::{Background, Params};
use super::{EULER_TURN, Scene};
use crate::math::AxisAngle;
use crate::math::lecture::{NORTH_POLE, meridian_point};
use crate::math::rotation::{ry, rz};
use crate::math::{Caveat, Readout};
use crate::shown::degrees_label;
use glam::DVec3;

/// Builds the figure for a viewport of this aspect ratio (width / height), its grid as
/// fine as the largest figures need (for vector figures, which are zoomed).
pub fn build_scene(params: &Params, aspect: f64) -> Scene {
    build_scene_with_grid(params, aspect, FINEST_GRID_STEP_DEG)
}

/// Builds the figure for a raster view `width × height` points (a figure's pixels at scale
/// 1, the window's own pixels): its grid's circles in steps that keep each chord within
/// `GRID_CHORD_POINTS` of its circle there (`grid_step_for`). A figure at `--scale 4` keeps
/// the grid of scale 1, so that it is the same figure with more pixels.
pub fn build_raster_scene(params: &Params, width: f64, height: f64) -> Scene {
    let aspect = width / height;
    let radius = params.camera.sphere_radius_on_screen(aspect) * height / 2.0;
    build_scene_with_grid(params, aspect, grid_step_for(radius))
}

fn build_scene_with_grid(params: &Params, aspect: f64, grid_step_deg: f64) -> Scene {
    let theme = match params.background {
        Background::White => Theme::light(false),
        Background::Transparent => Theme::light(true),
        Background::Dark => Theme::dark(),
    };
    let mut b = Builder {
        scene: Scene {
            clip_from_world: params.camera.clip_from_world(aspect),
            eye: params.camera.eye(),
            background: theme.background,
            sphere: params
                .show
                .contains(Element::Sphere)
                .then_some(theme.sphere),
            lines: Vec::new(),
            markers: Vec::new(),
            cones: Vec::new(),
            facets: Vec::new(),
            labels: Vec::new(),
            notes: Vec::new(),
            named_points: Vec::new(),
            text_color: theme.ink,
            legend: Vec::new(),
        },
        camera: params.camera,
        theme,
        frame_shown: params.show.contains(Element::Frame),
        grid_step_deg,
    };
    // The moment of the animation; with both readings at once, the extrinsic one too, drawn
    // beside the intrinsic `animated`.
    let (animated, fixed_reading) = match params.animation {
        Some(a) if a.kind == AnimationKind::Readings => {
            let [moving, fixed] = super::animation::readings(params, a.t);
            (Some(moving), Some(fixed))
        }
        moment => (moment.map(|a| a.evaluate(params)), None),
    };
    let show = shown_while_animating(params);
    // The frame and Q as they are now (mid-animation, or the rotation itself).
    let r = animated.as_ref().map_or(params.rotation, |a| a.rotation);
    let [phi, theta, psi] = animated.as_ref().map_or(params.angles, |a| a.angles);
    let construction = params.construction;
    // Q is where the frame takes N: moving with it in the construction (the path carries N
    // to Q), but in the readings of the product Q = R N stays put as the target that a
    // reaches (after two turns about the moving axes, only after the third about the fixed).
    let reading = params.animation.is_some_and(|a| {
        matches!(
            a.kind,
            AnimationKind::Intrinsic | AnimationKind::Extrinsic | AnimationKind::Readings
        )
    });
    let q = if reading { params.rotation } else { r } * NORTH_POLE;
    let readout = Readout::of(&params.rotation);
    let axis_angle = readout.axis_angle;

    b.name_point("origin", DVec3::ZERO);
    b.name_point("N", NORTH_POLE);
    b.name_point("Q", q);
    b.name_point("k+", axis_angle.axis);
    b.name_point("k-", -axis_angle.axis);
    for (name, axis) in [("x", DVec3::X), ("y", DVec3::Y), ("z", DVec3::Z)] {
        b.name_point(name, axis * AXIS_LENGTH);
    }
    for (name, column) in [("n", r.x_axis), ("o", r.y_axis), ("a", r.z_axis)] {
        b.name_point(name, column * FRAME_LENGTH);
    }

    if show.contains(Element::Body) {
        // Carried by the frame as it is now: each animation frame carries it too.
        let model = params.body;
        b.name_point(model.point_name(), r * model.point());
        b.scene.facets = super::body::carried(model, r, &b.theme);
        let camera = b.camera;
        let edge = super::body::outline_color(&b.theme);
        for run in super::body_outline::outline(&b.scene.facets, |p| camera.toward_eye_from(p)) {
            b.line(Element::Body, run.to_vec(), edge, BODY_OUTLINE_WIDTH, None);
        }
    }
    if show.contains(Element::Grid) {
        grid(&mut b);
    }
    let mut axis_labels = AxisLabels::of(
        show.contains(Element::Axes),
        show.contains(Element::Frame),
        r,
        (show.contains(Element::EulerAxis) && axis_angle.axis_defined).then_some(axis_angle.axis),
    );
    if let (Some(fixed), true) = (&fixed_reading, show.contains(Element::Frame)) {
        axis_labels.name_primes_on(r, &fixed.rotation);
    }
    if show.contains(Element::Axes) {
        for (i, (axis, hex)) in [
            (DVec3::X, palette::X),
            (DVec3::Y, palette::Y),
            (DVec3::Z, palette::Z),
        ]
        .into_iter()
        .enumerate()
        {
            let color = b.theme.hue(hex);
            b.arrow(
                Element::Axes,
                DVec3::ZERO,
                axis * AXIS_LENGTH,
                color,
                2.0,
                None,
            );
            if let Some(text) = &axis_labels.texts[i] {
                let color = label_color(text, color, b.theme.ink);
                b.label(Element::Axes, axis * (AXIS_LENGTH + 0.1), text, color, 18.0);
            }
        }
    }
    if show.contains(Element::Frame) {
        for (i, (column, hex)) in [
            (r.x_axis, palette::X),
            (r.y_axis, palette::Y),
            (r.z_axis, palette::Z),
        ]
        .into_iter()
        .enumerate()
        {
            let color = b.theme.hue(hex);
            if axis_labels.frame_heads[i] {
                b.arrow(
                    Element::Frame,
                    DVec3::ZERO,
                    column * FRAME_LENGTH,
                    color,
                    3.0,
                    Some(DASH),
                );
            } else {
                // On its base axis, whose arrowhead lies just beyond: one arrow, not two.
                b.line(
                    Element::Frame,
                    vec![DVec3::ZERO, column * FRAME_LENGTH],
                    color,
                    3.0,
                    Some(DASH),
                );
            }
            if let Some(text) = &axis_labels.texts[3 + i] {
                let color = label_color(text, color, b.theme.ink);
                b.label(
                    Element::Frame,
                    column * (FRAME_LENGTH + 0.1),
                    text,
                    color,
                    18.0,
                );
            }
        }
    }
    if let Some(animated) = &animated {
        steps_done(&mut b, &animated.steps_done);
        // Once the turn has begun: the first frame is still the unrotated one.
        if let Some(turning) = animated.turning.filter(|t| t.angle != 0.0) {
            turn_in_progress(&mut b, &turning, false);
        }
        b.scene.notes.push(animated.caption.clone());
    }
    if let Some(fixed) = &fixed_reading {
        // The extrinsic reading beside the intrinsic one: its frame primed, its turn on a
        // smaller circle, so the two turns in progress are told apart.
        if b.frame_shown {
            reading_ghost(&mut b, &fixed.rotation, r);
        }
        if let Some(turning) = fixed.turning.filter(|t| t.angle != 0.0) {
            turn_in_progress(&mut b, &turning, true);
        }
        b.scene.notes.push(fixed.caption.clone());
    }
    // While the construction is at its first step, the turns still to come are not drawn
    // (no "φ = 0°" before φ starts).
    let constructing = params
        .animation
        .is_some_and(|a| a.kind == AnimationKind::Construction);
    if show.contains(Element::Path) {
        // At gimbal lock the latitude through P is the pole itself, and φ is drawn where it
        // turns, at the pole with ψ (`spin`): marked at the origin too, it would be named
        // twice.
        let not_yet = constructing && phi == 0.0;
        let at_the_spin = show.contains(Element::Spin) && at_lock(construction, theta);
        let phi_shown = !(not_yet || at_the_spin);
        path(&mut b, construction, phi, theta, phi_shown);
    }
    if show.contains(Element::Spin) && !(constructing && psi == 0.0) {
        spin(&mut b, construction, phi, theta, psi);
    }
    if show.contains(Element::EulerAxis) {
        euler_axis(&mut b, &axis_angle, axis_labels.texts[6].as_deref());
    }
    if show.contains(Element::FrameC) && axis_angle.axis_defined {
        euler_frame(&mut b, axis_angle.axis, !show.contains(Element::EulerAxis));
    }
    if show.contains(Element::Gimbal) {
        super::gimbal::gimbal(&mut b, construction, [phi, theta, psi]);
    }
    if show.contains(Element::Interpolation) {
        let (from, to) = params.interpolation_ends();
        let moment = params
            .animation
            .filter(|a| a.kind == AnimationKind::Interpolation)
            .map(|a| a.t.clamp(0.0, 1.0));
        super::interpolation_paths::interpolation(&mut b, from, to, moment);
    }
    if let Some(target) = params.ghost {
        // Practice's target: its own mark, t, where primes mean another product or reading.
        ghost_frame_axes(&mut b, &target, [true; 3], TARGET_NAMES);
    }
    // Order matters: A·B beside B·A (the frame), and both products' axis and angle; only
    // while the rotation is B·A (a student who turns the frame has left the comparison).
    let compared = params
        .compose
        .filter(|order| crate::math::max_abs_difference(&order.ba(), &params.rotation) <= 1e-9);
    if let Some(order) = &compared {
        name_primed_points(&mut b, &order.ab());
        if show.contains(Element::Frame) {
            ghost_frame(&mut b, &order.ab());
            // Its labels whole and in the text tone of their hue, even where the sphere hides
            // their points: dimmed over the sphere's tint they fell short of WCAG AA's
            // contrast; the primes, not faintness, tell them apart.
            let count = b.scene.labels.len();
            for label in &mut b.scene.labels[count - 3..] {
                label.color = b.theme.text_tone(label.color);
                label.visible = true;
            }
        }
        if show.contains(Element::EulerAxis) {
            ghost_euler_axis(&mut b, &AxisAngle::from_matrix(&order.ab()));
        }
        // While the two orders play, their caption says what turns (the still says both).
        if params
            .animation
            .is_none_or(|a| a.kind != AnimationKind::Compose)
        {
            b.scene.notes.extend(order.captions());
        }
    }
    if show.contains(Element::Pole) {
        b.marker(Element::Pole, NORTH_POLE, b.theme.ink, 5.0);
        b.label(Element::Pole, NORTH_POLE * 1.09, "N", b.theme.ink, 18.0);
    }
    if show.contains(Element::Q) {
        b.marker(Element::Q, q, b.theme.ink, 5.0);
        b.label(Element::Q, q * 1.08, "Q", b.theme.ink, 18.0);
        b.scene.labels.last_mut().expect("just added").beside_radius = true;
    }
    // The order figure's captions say both products' axis and angle; a gimbal lock of the
    // decomposition is news only where its path or spin is drawn.
    if compared.is_none() || show.contains(Element::Path) || show.contains(Element::Spin) {
        notes(
            &mut b,
            &readout,
            params.construction.sequence(),
            show.contains(Element::EulerAxis),
        );
    }
    if !show.contains(Element::Labels) {
        b.scene.labels.clear();
        b.scene.notes.clear();
    }
    // k and C are not drawn at θₖ = 0, where every axis is right: the legend leaves them out.
    let mut listed = show;
    if !axis_angle.axis_defined {
        listed.set(Element::EulerAxis, false);
        listed.set(Element::FrameC, false);
    }
    let primed = if params.ghost.is_some() {
        Some(super::legend::Primed::Target)
    } else if compared.is_some() && show.contains(Element::Frame) {
        Some(super::legend::Primed::OtherOrder)
    } else if fixed_reading.is_some() && show.contains(Element::Frame) {
        Some(super::legend::Primed::FixedAxes)
    } else {
        None
    };
    b.scene.legend = super::legend::legend(listed, params.construction, &b.theme);
    if let (Some(primed), false) = (primed, b.scene.legend.is_empty()) {
        super::legend::primed_legend(&mut b.scene.legend, primed, &b.theme);
    }
    if show.contains(Element::Body) && !b.scene.legend.is_empty() {
        super::legend::body_legend(&mut b.scene.legend, params.body, &b.theme);
    }
    b.scene
}

/// The labels of the arrows from the origin (base x, y, z, frame n, o, a, Euler's k) where
/// some are one arrow in space (the cosine between them within `EQUAL_IN_SPACE` of 1, as
/// `view_choice::same_direction` says): a = z at gimbal lock, n = y after a quarter turn
/// about z, k = z for a turn about z. Each
/// such group is labelled once, its names joined, the frame's first, then the base axis's,
/// then k: "a = z", "a = z = k". The label goes on the group's base axis (else its frame
/// axis), and a frame axis on a base axis is drawn without its arrowhead, which would sit
/// on the base axis's shaft just short of its own: one arrow, one label.
struct AxisLabels {
    /// x, y, z, n, o, a, k: each one's label, `None` where another carries it.
    texts: [Option<String>; 7],
    /// Whether n, o and a are drawn with their arrowheads.
    frame_heads: [bool; 3],
}

impl AxisLabels {
    fn of(base: bool, frame: bool, r: glam::DMat3, k: Option<DVec3>) -> AxisLabels {
        const NAMES: [&str; 7] = ["x", "y", "z", "n", "o", "a", "k"];
        // Where each is named in a shared label: the frame's axes first.
        const TEXT_ORDER: [usize; 7] = [3, 4, 5, 0, 1, 2, 6];
        let directions = [
            DVec3::X,
            DVec3::Y,
            DVec3::Z,
            r.x_axis,
            r.y_axis,
            r.z_axis,
            k.unwrap_or(DVec3::ZERO),
        ];
        let drawn = [base, base, base, frame, frame, frame, k.is_some()];
        let mut labels = AxisLabels {
            texts: NAMES.map(|name| Some(name.to_string())),
            frame_heads: [true; 3],
        };
        let mut taken = [false; 7];
        // The base axes carry a group's label first, then the frame's, then k.
        for carrier in 0..7 {
            if !drawn[carrier] || taken[carrier] {
                continue;
            }
            let group: Vec<usize> = (carrier..7)
                .filter(|&j| {
                    drawn[j]
                        && !taken[j]
                        && super::view_choice::same_direction(directions[carrier], directions[j])
                })
                .collect();
            for &j in &group {
                taken[j] = true;
                if j != carrier {
                    labels.texts[j] = None;
                }
                if carrier < 3 && (3..6).contains(&j) {
                    labels.frame_heads[j - 3] = false;
                }
            }
            if group.len() > 1 {
                let mut names = group.clone();
                names.sort_by_key(|&j| TEXT_ORDER[j]);
                let text = names.iter().map(|&j| NAMES[j]).collect::<Vec<_>>();
                labels.texts[carrier] = Some(text.join(" = "));
            }
        }
        labels
    }

    /// Where the other reading's frame `primed` has an axis on the frame `r`'s (n′ on n: at
    /// the start, at the end, and on the axis a step turns both about), that axis is drawn
    /// once and its label names both: "n = n′", "a = a′ = z".
    fn name_primes_on(&mut self, r: glam::DMat3, primed: &glam::DMat3) {
        let pairs = [
            ("n", r.x_axis, primed.x_axis),
            ("o", r.y_axis, primed.y_axis),
            ("a", r.z_axis, primed.z_axis),
        ];
        for (name, column, other) in pairs {
            if !super::view_choice::same_direction(column, other) {
                continue;
            }
            for text in self.texts.iter_mut().flatten() {
                let parts: Vec<String> = text
                    .split(" = ")
                    .flat_map(|part| {
                        let mut out = vec![part.to_string()];
                        if part == name {
                            out.push(format!("{name}′"));
                        }
                        out
                    })
                    .collect();
                *text = parts.join(" = ");
            }
        }
    }
}

/// A label's colour: its axis's, or the ink where it names axes of different colours ("a = x"
/// in the order figure: a is coloured as z, x as itself), so that no colour claims both.
fn label_color(text: &str, axis: super::Rgba, ink: super::Rgba) -> super::Rgba {
    let hue = |name: &str| match name.trim_end_matches('′') {
        "x" | "n" => 0,
        "y" | "o" => 1,
        "z" | "a" => 2,
        _ => 3,
    };
    let mut hues = text.split(" = ").map(hue);
    let first = hues.next();
    if hues.all(|h| Some(h) == first) {
        axis
    } else {
        ink
    }
}

/// The other reading's frame n′, o′, a′ (`primed`), as a ghost frame: only its axes that do
/// not lie on the frame `r`'s own (those are named with it, "n = n′").
fn reading_ghost(b: &mut Builder, primed: &glam::DMat3, r: glam::DMat3) {
    let apart = [
        (primed.x_axis, r.x_axis),
        (primed.y_axis, r.y_axis),
        (primed.z_axis, r.z_axis),
    ]
    .map(|(p, own)| !super::view_choice::same_direction(p, own));
    name_primed_points(b, primed);
    ghost_frame_axes(b, primed, apart, PRIMED_NAMES);
}

/// The tips of a primed frame's arrows, named n′, o′, a′ for the annotations.
fn name_primed_points(b: &mut Builder, primed: &glam::DMat3) {
    for (name, column) in [
        ("n′", primed.x_axis),
        ("o′", primed.y_axis),
        ("a′", primed.z_axis),
    ] {
        b.name_point(name, column * FRAME_LENGTH);
    }
}

/// During an animation some elements would tell another story: the composition readings
/// show the frame turning, not the path, and only Euler's theorem shows k.
fn shown_while_animating(params: &Params) -> ElementSet {
    let mut show = params.show;
    if let Some(frame) = params.animation {
        let hidden: &[Element] = match frame.kind {
            AnimationKind::Construction => &[Element::EulerAxis],
            AnimationKind::Intrinsic | AnimationKind::Extrinsic | AnimationKind::Readings => {
                &[Element::Path, Element::Spin, Element::EulerAxis]
            }
            AnimationKind::EulerTheorem => &[Element::Path, Element::Spin],
            AnimationKind::GimbalLock => &[Element::Path, Element::Spin, Element::EulerAxis],
            AnimationKind::Compose => &[Element::Path, Element::Spin, Element::EulerAxis],
            AnimationKind::Interpolation => &[
                Element::Frame,
                Element::Path,
                Element::Spin,
                Element::EulerAxis,
                Element::Gimbal,
            ],
        };
        for e in hidden {
            show.set(*e, false);
        }
        // The story's own element shows while it plays.
        match frame.kind {
            AnimationKind::GimbalLock => show.set(Element::Gimbal, true),
            AnimationKind::Interpolation => show.set(Element::Interpolation, true),
            _ => {}
        }
    }
    show
}

/// The frames after each finished step of an animation, thin and dashed.
fn steps_done(b: &mut Builder, frames: &[glam::DMat3]) {
    if !b.frame_shown {
        return;
    }
    for frame in frames {
        for (column, hex) in [
            (frame.x_axis, palette::X),
            (frame.y_axis, palette::Y),
            (frame.z_axis, palette::Z),
        ] {
            // An axis left on a base axis (a on z after a turn about z) is that axis: drawn
            // faint and dashed over it, it made the solid base axis look dotted.
            if [DVec3::X, DVec3::Y, DVec3::Z]
                .iter()
                .any(|base| column.dot(*base) > 1.0 - 1e-9)
            {
                continue;
            }
            let faint = palette::with_alpha(b.theme.hue(hex), 0.45);
            b.line(
                Element::Frame,
                vec![DVec3::ZERO, column * FRAME_LENGTH],
                faint,
                1.5,
                Some(DASH * 0.5),
            );
        }
    }
}

/// The order figure's other product as a ghost frame: faint, thin and finely dashed,
/// labelled with primes (n′, o′, a′) so it is not taken for the frame itself.
fn ghost_frame(b: &mut Builder, target: &glam::DMat3) {
    ghost_frame_axes(b, target, [true; 3], PRIMED_NAMES);
}

/// The names of a primed frame's axes, and of practice's target's.
const PRIMED_NAMES: [&str; 3] = ["n′", "o′", "a′"];
pub const TARGET_NAMES: [&str; 3] = ["nₜ", "oₜ", "aₜ"];

/// A ghost frame's axes where `drawn` says so, named `names`.
fn ghost_frame_axes(b: &mut Builder, target: &glam::DMat3, drawn: [bool; 3], names: [&str; 3]) {
    for (_, (name, column, hex)) in [
        (names[0], target.x_axis, palette::X),
        (names[1], target.y_axis, palette::Y),
        (names[2], target.z_axis, palette::Z),
    ]
    .into_iter()
    .enumerate()
    .filter(|(i, _)| drawn[*i])
    {
        let faint = palette::with_alpha(b.theme.hue(hex), 0.5);
        b.arrow(
            Element::Frame,
            DVec3::ZERO,
            column * FRAME_LENGTH,
            faint,
            2.0,
            Some(DASH * 0.4),
        );
        // The label whole (WCAG AA's contrast): the primes, not faintness, tell it apart.
        b.label(
            Element::Frame,
            column * (FRAME_LENGTH + 0.1),
            name,
            b.theme.hue(hex),
            16.0,
        );
    }
}

/// The Euler axis k′ of the order figure's other product A·B: faint and finely dashed like
/// its frame, and labelled with a prime.
fn ghost_euler_axis(b: &mut Builder, axis_angle: &AxisAngle) {
    if !axis_angle.axis_defined {
        return;
    }
    let k = axis_angle.axis;
    let color = palette::with_alpha(b.theme.k, 0.5);
    b.line(
        Element::EulerAxis,
        vec![-k * EULER_AXIS_LENGTH, k * EULER_AXIS_LENGTH],
        color,
        2.0,
        Some(DASH * 0.4),
    );
    b.label(
        Element::EulerAxis,
        k * (EULER_AXIS_LENGTH + 0.14),
        "k′",
        b.theme.k,
        16.0,
    );
}

/// The width (points) of the body's outline: a crisp edge over faces drawn with one sample a
/// pixel.
const BODY_OUTLINE_WIDTH: f32 = 1.0;

/// The width (points) of the pale rod along the axis a reading of the product turns about.
const TURNING_ROD_WIDTH: f32 = 5.0;

/// The turn a reading of the product is making: its axis marked, bold and pale, in the
/// colour of its angle, and the arc turned so far with the angle's name and value; the
/// fixed axes' reading's arc, beside the moving one's (`fixed`), on a smaller circle and
/// dotted, as its frame n′, o′, a′ is.
fn turn_in_progress(b: &mut Builder, turning: &super::animation::Turning, fixed: bool) {
    let radius = if fixed {
        FIXED_TURN_RADIUS
    } else {
        TURN_RADIUS
    };
    let hex = [palette::PHI, palette::THETA, palette::PSI][turning.angle_index];
    let name = ["φ", "θ", "ψ"][turning.angle_index];
    let color = b.theme.hue(hex);
    // Short of the axes' tips (1.45) and their labels: at 1.5 the rod ran up into "z".
    b.line(
        Element::Frame,
        vec![-turning.axis * 1.15, turning.axis * 1.15],
        palette::with_alpha(color, 0.45),
        TURNING_ROD_WIDTH,
        None,
    );
    // On the circle the turned arrow's tip runs round (scaled to `radius`), so the arc ends
    // on the arrow: about a fixed axis the arrow need not be perpendicular to it.
    let lift = turning.lift.clamp(-1.0, 1.0);
    let turn = Turn {
        center: turning.axis * lift * radius,
        axis: turning.axis,
        from: turning.from,
        radius: radius * (1.0 - lift * lift).sqrt(),
        angle: turning.angle,
    };
    let (lines, labels) = (b.scene.lines.len(), b.scene.labels.len());
    b.labelled_turn(Element::Frame, turn, name, color, turn.radius + 0.13);
    if fixed {
        // Told apart from the moving reading's arc beside it: dotted, and said in its label.
        for arc in &mut b.scene.lines[lines..] {
            arc.dash = Some(DASH * 0.4);
        }
        for label in &mut b.scene.labels[labels..] {
            label.text.push_str(" (fixed axes)");
        }
    }
}

/// The radius of the arc a reading's turn in progress sweeps; the fixed axes' reading,
/// drawn beside the moving one, sweeps a smaller one.
const TURN_RADIUS: f64 = 0.62;
const FIXED_TURN_RADIUS: f64 = 0.4;

/// The grid's circles are drawn in steps of at least 3°, not the 1° of the figure's own
/// arcs: a 3° chord strays from its circle by 0.034 % of the radius (R(1 − cos 1.5°),
/// 0.15 px on a sphere of radius 437 px), and at 1° the grid alone was 4000 of a figure's
/// 4500 segments, a fifth of a 1600×1200 frame's time. The thick arcs keep 1°: where their
/// segments meet, their anti-aliased rims join more closely.
const FINEST_GRID_STEP_DEG: f64 = 3.0;
/// On smaller views the steps grow while each chord stays within this distance (points) of
/// its circle: a 1600×1200 figure (a sphere of radius 358 px) takes 3.3°, the window's 3D
/// view (880×720, radius 197 px) 4.5°, a third fewer segments than 3°, each of which costs
/// a software rasteriser about 2.7 µs a frame.
const GRID_CHORD_POINTS: f64 = 0.15;
/// And no larger than this, so that the middle of every chord stays above the sphere
/// (1.004 cos 3° > 1), as the lines on it must.
const COARSEST_GRID_STEP_DEG: f64 = 6.0;

/// The grid's step (degrees) on a sphere of `radius` points: the largest whose chords stray
/// from their circle by at most `GRID_CHORD_POINTS` (R(1 − cos(step / 2))), within 3° to 6°.
fn grid_step_for(radius: f64) -> f64 {
    let cosine = 1.0 - GRID_CHORD_POINTS / radius.max(GRID_CHORD_POINTS);
    (2.0 * cosine.acos().to_degrees()).clamp(FINEST_GRID_STEP_DEG, COARSEST_GRID_STEP_DEG)
}

/// 1. Meridians every 30° and circles of latitude every 30°, the equator stronger.
fn grid(b: &mut Builder) {
    let step = b.grid_step_deg;
    let circle = |start, axis| swept_arc_in_steps(start, axis, std::f64::consts::TAU, step);
    let (grid, equator) = (b.theme.grid, b.theme.equator);
    for i in 0..6 {
        let azimuth = (i as f64 * 30.0).to_radians();
        let start = DVec3::new(azimuth.cos(), azimuth.sin(), 0.0) * ON_SPHERE;
        let axis = DVec3::new(-azimuth.sin(), azimuth.cos(), 0.0);
        b.line(Element::Grid, circle(start, axis), grid, 1.0, None);
    }
    for polar_deg in [30.0f64, 60.0, 90.0, 120.0, 150.0] {
        let start = meridian_point(polar_deg.to_radians()) * ON_SPHERE;
        let is_equator = polar_deg == 90.0;
        let (color, width) = if is_equator {
            (equator, 1.8)
        } else {
            (grid, 1.0)
        };
        b.line(Element::Grid, circle(start, DVec3::Z), color, width, None);
    }
}

/// 3. The tip s of the last turn's axis (N for ZYZ, the tip of x for ZYX) carried by θ about
///    y to P = Ry(θ) s (for ZYZ down the meridian to (sin θ, 0, cos θ)), then by φ about z
///    along the latitude (to Q for ZYZ), with θ and φ marked at the origin.
fn path(b: &mut Builder, construction: Construction, phi: f64, theta: f64, with_phi: bool) {
    let (theta_color, phi_color) = (b.theme.hue(palette::THETA), b.theme.hue(palette::PHI));
    let start = construction.carried_axis().unit();
    let p = ry(theta) * start;
    let end = rz(phi) * p;
    b.turning_arc(
        Element::Path,
        swept_arc(start * ABOVE_GRID, DVec3::Y, theta),
        theta_color,
        3.5,
    );
    if with_phi {
        b.turning_arc(
            Element::Path,
            swept_arc(p * ABOVE_GRID, DVec3::Z, phi),
            phi_color,
            3.5,
        );
    }
    b.marker(Element::Path, p, theta_color, 4.0);
    if construction != Construction::Zyz {
        // N and Q mark the ends of the ZYZ path; mark this one's own.
        b.marker(Element::Path, start, b.theme.ink, 4.0);
        b.marker(Element::Path, end, b.theme.ink, 4.0);
    }
    // The angle marks: θ in the x–z plane, φ in the equatorial plane.
    let thin = 1.5;
    b.line(
        Element::Path,
        vec![DVec3::ZERO, p],
        theta_color,
        thin,
        Some(DASH * 0.6),
    );
    b.line(
        Element::Path,
        vec![DVec3::ZERO, end],
        b.theme.construction,
        thin,
        Some(DASH * 0.6),
    );
    let theta_mark = swept_arc(start * 0.32, DVec3::Y, theta);
    b.turning_arc(Element::Path, theta_mark, theta_color, 2.0);
    let mid_theta = ry(theta / 2.0) * start * 0.42;
    b.label(
        Element::Path,
        mid_theta,
        format!("θ = {}", degrees_label(theta)),
        theta_color,
        16.0,
    );

    if !with_phi {
        return;
    }
    let foot = DVec3::new(end.x, end.y, 0.0);
    let meridian_dir = DVec3::new(phi.cos(), phi.sin(), 0.0);
    b.line(
        Element::Path,
        vec![end, foot],
        phi_color,
        thin,
        Some(DASH * 0.6),
    );
    b.line(
        Element::Path,
        vec![DVec3::ZERO, meridian_dir * ON_SPHERE],
        phi_color,
        thin,
        Some(DASH * 0.6),
    );
    let phi_mark = swept_arc(DVec3::X * 0.45, DVec3::Z, phi);
    b.turning_arc(Element::Path, phi_mark, phi_color, 2.0);
    let mid_phi = DVec3::new((phi / 2.0).cos(), (phi / 2.0).sin(), 0.0) * 0.58;
    b.label(
        Element::Path,
        mid_phi,
        format!("φ = {}", degrees_label(phi)),
        phi_color,
        16.0,
    );
}

/// 4. The spin ψ: the last turn, about the axis its first two turns carried (Q for ZYZ, where
///    it is the isotropy subgroup Rz(ψ) of N carried to Q). It is drawn as a curled arrow
///    round that axis just outside the sphere, where no grid line runs under it, from a frame
///    axis before the spin to the same axis after it; `spin_curl` tilts its plane toward the
///    eye where the axis is seen side-on, so the curl never reads as a line.
fn spin(b: &mut Builder, construction: Construction, phi: f64, theta: f64, psi: f64) {
    let color = b.theme.hue(palette::PSI);
    let carried = rz(phi) * ry(theta);
    let axis = carried * construction.carried_axis().unit();
    let before = carried * construction.spin_reference().unit();
    let locked = at_lock(construction, theta);
    // At gimbal lock the spin and the first turn share the pole, and both are drawn there,
    // on the sphere, where the lock happens.
    let (center, radius) = if locked {
        (axis * ON_SPHERE, 0.4)
    } else {
        // A small ψ on a small circle is a stub: the circle grows until the arc is long enough
        // to read, up to half the sphere's radius.
        let radius = if psi == 0.0 {
            0.3
        } else {
            (SPIN_ARC_LENGTH / psi.abs()).clamp(0.3, 0.45)
        };
        (axis * SPIN_OUT, radius)
    };
    let toward_eye = b.camera.toward_eye_from(center);
    let curl = spin_curl(axis, before, toward_eye);
    if !locked && psi != 0.0 {
        // Off the sphere, the whole circle the reference axis's tip runs round, faint: it
        // shows the plane of the turn and how much of it ψ takes.
        b.line(
            Element::Spin,
            circle(center, curl.axis, curl.from, radius),
            palette::with_alpha(color, 0.45),
            1.0,
            None,
        );
    }
    b.line(
        Element::Spin,
        vec![center, center + curl.from * radius],
        color,
        1.5,
        Some(DASH * 0.5),
    );
    let spin = Turn {
        center,
        axis: curl.axis,
        from: curl.from,
        radius,
        angle: psi,
    };
    b.labelled_turn(Element::Spin, spin, "ψ", color, radius + 0.09);
    if locked {
        // Gimbal lock: the axis carried here is ±z, so the first turn (φ about z) turns about
        // it too. Drawn on the spin's own circle, from the axis it starts at to where the
        // spin takes over, the two arcs are seen to add (or cancel) into one turn; its name
        // goes inside the circle, ψ's outside.
        let phi_color = b.theme.hue(palette::PHI);
        let inner = radius;
        let reference = ry(theta) * construction.spin_reference().unit();
        let first = spin_curl(DVec3::Z, reference, toward_eye);
        let first_turn = Turn {
            center,
            axis: first.axis,
            from: first.from,
            radius: inner,
            angle: phi,
        };
        b.labelled_turn(Element::Spin, first_turn, "φ", phi_color, inner - 0.12);
    }
}

/// Whether θ is at one of the construction's gimbal locks, where the first and last turns
/// are about one axis.
fn at_lock(construction: Construction, theta: f64) -> bool {
    construction
        .sequence()
        .lock_angles()
        .iter()
        .any(|lock| (theta - lock).abs() < 1e-9)
}

/// How far out along its axis the spin's curl is drawn: past the sphere, below the head of
/// the frame axis it turns about.
const SPIN_OUT: f64 = 1.2;

/// The length (in the sphere's radii) that the spin's arc is given where the circle allows.
const SPIN_ARC_LENGTH: f64 = 0.32;

/// The least openness (|cos| of the angle between the curl's plane normal and the line of
/// sight) that a curl is drawn with: its ellipse at least half as wide as it is long.
pub(super) const SPIN_OPENNESS: f64 = 0.5;

/// The plane a spin's curl is drawn in: `axis` itself where it is seen open enough, else
/// `axis` tilted toward the eye (at most 30°, and never past the plane of sight, so the curl
/// still turns the way the spin turns), with `from` the reference direction laid into it.
pub(super) struct Curl {
    pub axis: DVec3,
    pub from: DVec3,
}

pub(super) fn spin_curl(axis: DVec3, from: DVec3, toward_eye: DVec3) -> Curl {
    let cos_gamma = axis.dot(toward_eye);
    if cos_gamma.abs() >= SPIN_OPENNESS {
        return Curl { axis, from };
    }
    let across = (toward_eye - axis * cos_gamma)
        .try_normalize()
        .unwrap_or_else(|| any_perpendicular(axis));
    let gamma = cos_gamma.clamp(-1.0, 1.0).acos();
    let wanted = SPIN_OPENNESS.acos();
    // Tilt toward the eye when the axis faces it, away when it faces away: the least tilt.
    let tilt = if cos_gamma >= 0.0 {
        gamma - wanted
    } else {
        (std::f64::consts::PI - wanted) - gamma
    };
    let sign = if cos_gamma >= 0.0 { 1.0 } else { -1.0 };
    let tilted = (axis * tilt.cos() + across * (sign * tilt.sin())).normalize();
    let laid = (from - tilted * from.dot(tilted))
        .try_normalize()
        .unwrap_or_else(|| any_perpendicular(tilted));
    Curl {
        axis: tilted,
        from: laid,
    }
}

/// 5. Euler's axis k through the sphere (an arrowhead on +k), and the great-circle arc that
///    a point perpendicular to k sweeps turning by θ about it, centred on the side that
///    faces the viewer.
fn euler_axis(b: &mut Builder, axis_angle: &AxisAngle, label: Option<&str>) {
    if !axis_angle.axis_defined {
        return;
    }
    let (k, angle) = (axis_angle.axis, axis_angle.angle);
    let color = b.theme.k;
    b.line(
        Element::EulerAxis,
        vec![-k * EULER_AXIS_LENGTH, k * (EULER_AXIS_LENGTH - 0.09)],
        color,
        2.5,
        None,
    );
    b.cone(
        Element::EulerAxis,
        k * (EULER_AXIS_LENGTH + 0.02),
        k,
        color,
        0.11,
    );
    b.marker(Element::EulerAxis, k, color, 3.5);
    b.marker(Element::EulerAxis, -k, color, 3.5);
    if let Some(text) = label {
        b.label(
            Element::EulerAxis,
            k * (EULER_AXIS_LENGTH + 0.14),
            text,
            color,
            18.0,
        );
    }

    let toward_eye = b.camera.eye_direction();
    let facing = (toward_eye - k * toward_eye.dot(k))
        .try_normalize()
        .unwrap_or_else(|| any_perpendicular(k));
    let start = crate::math::axis_angle::rodrigues(k, -angle / 2.0) * facing;
    let arc = swept_arc(start * ABOVE_GRID, k, angle);
    b.turning_arc(Element::EulerAxis, arc, color, 2.5);
    // Past the arc's middle: the middle faces the eye and so lies on k's own image.
    let beside_k = crate::math::axis_angle::rodrigues(k, angle * 0.3) * facing;
    b.label(
        Element::EulerAxis,
        beside_k * 1.13,
        format!("{EULER_TURN} = {}", degrees_label(angle)),
        color,
        16.0,
    );
}

/// Euler's theorem's frame C, dashed: its first two axes, and its third on k unless the
/// Euler axis is drawn already, so that X = C Rz(θ) Cᵀ is seen as the turn Rz(θ) about C's
/// own z. Its axes are labelled as a textbook says them ("x of C"), not "C x".
fn euler_frame(b: &mut Builder, k: DVec3, with_third_axis: bool) {
    let c = crate::math::axis_angle::frame_with_third_column(k);
    let color = palette::with_alpha(b.theme.k, 0.7);
    let mut axes = vec![("x of C", c.x_axis), ("y of C", c.y_axis)];
    if with_third_axis {
        axes.push(("z of C = k", c.z_axis));
    }
    for (name, column) in axes {
        b.arrow(
            Element::FrameC,
            DVec3::ZERO,
            column * FRAME_LENGTH,
            color,
            2.0,
            Some(DASH * 0.7),
        );
        b.label(
            Element::FrameC,
            column * (FRAME_LENGTH + 0.12),
            name,
            color,
            15.0,
        );
    }
}

/// What the formulas cannot say at the singular places, as captions.
/// Euler's theorem's captions go with its element.
fn notes(b: &mut Builder, readout: &Readout, sequence: crate::math::Sequence, euler_axis: bool) {
    for caveat in readout.caveats(sequence) {
        if !euler_axis && matches!(caveat, Caveat::NoAxis | Caveat::HalfTurn) {
            continue;
        }
        b.scene.notes.push(match caveat {
            Caveat::GimbalLock {
                sequence,
                middle,
                lock,
            } => format!(
                "Gimbal lock (θ = {}): Rz(φ) and R{}(ψ) turn about one axis; only {} = {} is fixed",
                degrees_label(middle),
                sequence.axes[2].letter(),
                lock.combination.between("φ", "ψ"),
                degrees_label(lock.value)
            ),
            Caveat::NoAxis => {
                format!("Euler's theorem at {EULER_TURN} = 0: R = I, every axis k works")
            }
            Caveat::HalfTurn => format!(
                "Euler's theorem at {EULER_TURN} = 180°: sin {EULER_TURN} = 0, k from (R + I)/2 = k kᵀ; k and −k both right"
            ),
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::lecture::north_pole_image;
    use crate::scene::Polyline;
    use std::f64::consts::PI;

    #[test]
    fn a_label_naming_axes_of_two_colours_is_in_ink_and_one_colour_keeps_it() {
        use crate::scene::order::Order;
        let deg = f64::to_radians;
        let order = Order {
            a: crate::math::rotation::rz(deg(90.0)),
            b: crate::math::rotation::ry(deg(90.0)),
        };
        let mut params = Params::from_matrix(order.ba());
        params.compose = Some(order);
        let scene = build_scene(&params, 4.0 / 3.0);
        let mixed: Vec<_> = scene
            .labels
            .iter()
            .filter(|l| {
                ["a = x", "n = y", "o = z", "x = a", "y = n", "z = o"].contains(&l.text.as_str())
            })
            .collect();
        assert!(
            !mixed.is_empty(),
            "{:?}",
            scene.labels.iter().map(|l| &l.text).collect::<Vec<_>>()
        );
        let grey = |c: crate::scene::Rgba| c[0] == c[1] && c[1] == c[2];
        for label in mixed {
            assert!(grey(label.color), "{}: {:?}", label.text, label.color);
        }
        // At gimbal lock "a = z" names one colour: it keeps z's.
        let mut locked = Params::from_angles(Construction::Zyz, [deg(30.0), 0.0, deg(60.0)]);
        locked.show.set(Element::EulerAxis, false);
        let scene = build_scene(&locked, 4.0 / 3.0);
        let az = scene
            .labels
            .iter()
            .find(|l| l.text == "a = z" || l.text == "z = a")
            .unwrap_or_else(|| {
                panic!(
                    "{:?}",
                    scene.labels.iter().map(|l| &l.text).collect::<Vec<_>>()
                )
            });
        assert!(!grey(az.color), "{:?}", az.color);
    }

    #[test]
    fn both_readings_draw_the_fixed_axes_frame_primed_and_name_shared_axes_once() {
        let at = |t: f64| {
            let params = Params {
                animation: Some(crate::scene::AnimationFrame {
                    kind: AnimationKind::Readings,
                    t,
                }),
                ..Params::default()
            };
            let scene = build_scene(&params, 4.0 / 3.0);
            let [_, fixed] = super::super::animation::readings(&params, t);
            (scene, fixed.rotation)
        };
        let texts = |scene: &Scene| -> Vec<String> {
            scene.labels.iter().map(|l| l.text.clone()).collect()
        };
        // Mid-way the two frames differ: n′, o′, a′ drawn where the fixed reading has them.
        let (scene, fixed) = at(0.5);
        for (name, column) in [
            ("n′", fixed.x_axis),
            ("o′", fixed.y_axis),
            ("a′", fixed.z_axis),
        ] {
            let named = scene.named_points.iter().find(|p| p.name == name).unwrap();
            assert!((named.world - column * FRAME_LENGTH).length() < 1e-12);
            assert!(texts(&scene).contains(&name.to_string()), "{name}");
        }
        assert_eq!(scene.notes.len(), 2, "{:?}", scene.notes);
        assert!(scene.notes[0].starts_with("moving axes"));
        assert!(scene.notes[1].starts_with("fixed axes"));
        // In the first step both turn about z: a and a′ stay on z, one arrow, one label.
        let (scene, _) = at(0.1);
        let texts = texts(&scene);
        assert!(texts.contains(&"a = a′ = z".to_string()), "{texts:?}");
        assert!(!texts.contains(&"a′".to_string()));
        assert!(texts.contains(&"n′".to_string()));
    }

    #[test]
    fn the_spin_s_curl_is_seen_open_and_turns_the_way_the_spin_turns() {
        let mut worst_tilt: f64 = 0.0;
        for i in 0..40 {
            for j in 0..=20 {
                let (az, el) = (
                    f64::from(i) * 9.0_f64.to_radians(),
                    f64::from(j) * 9.0 - 90.0,
                );
                let axis = DVec3::new(
                    el.to_radians().cos() * az.cos(),
                    el.to_radians().cos() * az.sin(),
                    el.to_radians().sin(),
                );
                let from = any_perpendicular(axis);
                for eye in [DVec3::X, DVec3::new(0.3, -0.5, 0.81).normalize()] {
                    let curl = spin_curl(axis, from, eye);
                    let open = curl.axis.dot(eye).abs();
                    assert!(open >= SPIN_OPENNESS - 1e-9, "{axis} from {eye}: {open}");
                    // Never tilted past the plane of sight: seen from the eye, it still turns
                    // the way a turn about the true axis turns.
                    assert!(curl.axis.dot(eye) * axis.dot(eye) >= 0.0);
                    let tilt = curl.axis.dot(axis).clamp(-1.0, 1.0).acos().to_degrees();
                    worst_tilt = worst_tilt.max(tilt);
                    assert!(curl.from.dot(curl.axis).abs() < 1e-12);
                    assert!((curl.from.length() - 1.0).abs() < 1e-12);
                    if axis.dot(eye).abs() >= SPIN_OPENNESS {
                        assert_eq!(curl.axis, axis, "an open curl keeps its own axis");
                    }
                }
            }
        }
        assert!(worst_tilt <= 30.0 + 1e-9, "{worst_tilt}");
    }

    fn lines_of(scene: &Scene, element: Element) -> Vec<&Polyline> {
        scene
            .lines
            .iter()
            .filter(|l| l.element == element)
            .collect()
    }

    #[test]
    fn the_grid_s_step_keeps_its_chords_within_the_tolerance() {
        let mut last = COARSEST_GRID_STEP_DEG;
        for radius in [1.0, 12.0, 100.0, 152.0, 218.0, 437.0, 2000.0] {
            let step = grid_step_for(radius);
            assert!((FINEST_GRID_STEP_DEG..=COARSEST_GRID_STEP_DEG).contains(&step));
            assert!(step <= last, "finer as the sphere grows");
            last = step;
            let stray = radius * (1.0 - (step / 2.0).to_radians().cos());
            assert!(
                stray <= GRID_CHORD_POINTS + 1e-9 || step == FINEST_GRID_STEP_DEG,
                "radius {radius}: step {step}° strays {stray}"
            );
        }
        assert_eq!(grid_step_for(1.0), COARSEST_GRID_STEP_DEG);
        assert_eq!(grid_step_for(2000.0), FINEST_GRID_STEP_DEG);
    }

    #[test]
    fn a_small_raster_view_draws_a_coarser_grid_and_a_large_one_the_vector_grid() {
        let params = Params::default();
        let grid_segments = |scene: &Scene| -> usize {
            lines_of(scene, Element::Grid)
                .iter()
                .map(|l| l.points.len() - 1)
                .sum()
        };
        let vector = grid_segments(&build_scene(&params, 4.0 / 3.0));
        assert_eq!(vector, 11 * 120);
        assert_eq!(
            grid_segments(&build_raster_scene(&params, 3200.0, 2400.0)),
            vector
        );
        // A 1600×1200 figure's sphere has a radius of 358 px: 109 steps a circle, not 120.
        assert_eq!(
            grid_segments(&build_raster_scene(&params, 1600.0, 1200.0)),
            11 * 109
        );
        // The window's view (880×720 on a 1280×720 screen) and a small figure.
        let window = grid_segments(&build_raster_scene(&params, 880.0, 720.0));
        let small = grid_segments(&build_raster_scene(&params, 400.0, 300.0));
        assert!(window < vector * 3 / 4, "{window} of {vector}");
        assert_eq!(small, 11 * 60);
        // Everything but the grid is the same scene.
        let strip = |mut scene: Scene| {
            scene.lines.retain(|l| l.element != Element::Grid);
            scene
        };
        assert_eq!(
            strip(build_raster_scene(&params, 400.0, 300.0)),
            strip(build_scene(&params, 4.0 / 3.0))
        );
    }

    #[test]
    fn path_arcs_end_where_they_must() {
        let params = Params::default();
        let [phi, theta, _] = params.angles;
        let scene = build_scene(&params, 1.0);
        let arcs = lines_of(&scene, Element::Path);
        let meridian = &arcs[0].points;
        let latitude = &arcs[1].points;
        let lifted = |p: DVec3| p * ABOVE_GRID;
        assert!((meridian[0] - lifted(NORTH_POLE)).length() < 1e-12);
        let p = DVec3::new(theta.sin(), 0.0, theta.cos());
        assert!((*meridian.last().unwrap() - lifted(p)).length() < 1e-12);
        assert!((latitude[0] - lifted(p)).length() < 1e-12);
        let q = north_pole_image(phi, theta);
        assert!((*latitude.last().unwrap() - lifted(q)).length() < 1e-12);
        assert!((q - params.rotation * NORTH_POLE).length() < 1e-15);
        // The meridian stays in the x–z plane; the latitude at height cos θ.
        assert!(meridian.iter().all(|p| p.y.abs() < 1e-12));
        assert!(
            latitude
                .iter()
                .all(|p| (p.z - theta.cos() * ABOVE_GRID).abs() < 1e-12)
        );
    }

    #[test]
    fn euler_axis_is_k() {
        let params = Params::default();
        let k = AxisAngle::from_matrix(&params.rotation).axis;
        let scene = build_scene(&params, 1.0);
        let axis = lines_of(&scene, Element::EulerAxis)[0];
        let direction = (axis.points[1] - axis.points[0]).normalize();
        assert!((direction - k).length() < 1e-12);
        let sweep = lines_of(&scene, Element::EulerAxis)
            .into_iter()
            .find(|l| l.points.len() > 10)
            .unwrap();
        // The sweep turns a point perpendicular to k by θ about k.
        let (start, end) = (sweep.points[0], *sweep.points.last().unwrap());
        assert!(start.dot(k).abs() < 1e-12 && end.dot(k).abs() < 1e-12);
        let theta = AxisAngle::from_matrix(&params.rotation).angle;
        assert!((crate::math::axis_angle::rodrigues(k, theta) * start - end).length() < 1e-9);
        let named = |n: &str| {
            scene
                .named_points
                .iter()
                .find(|p| p.name == n)
                .unwrap()
                .world
        };
        assert_eq!(named("k+"), k);
        assert_eq!(named("k-"), -k);
    }

    #[test]
    fn elements_obey_show_and_hide() {
        for &e in Element::ALL {
            let mut params = Params::default();
            params.show.set(e, false);
            let scene = build_scene(&params, 1.0);
            assert!(scene.lines.iter().all(|l| l.element != e), "{e}");
            assert!(scene.markers.iter().all(|m| m.element != e), "{e}");
            assert!(scene.cones.iter().all(|c| c.element != e), "{e}");
            assert!(scene.labels.iter().all(|l| l.element != e), "{e}");
            assert_eq!(scene.sphere.is_none(), e == Element::Sphere);
            assert_eq!(scene.named_points.len(), 11);
        }
        let only_q = Params {
            show: ElementSet::parse_list("q").unwrap(),
            ..Params::default()
        };
        let scene = build_scene(&only_q, 1.0);
        assert!(scene.lines.is_empty() && scene.cones.is_empty() && scene.labels.is_empty());
        assert_eq!(scene.markers.len(), 1);
    }

    #[test]
    fn hidden_labels_are_dimmed_not_dropped() {
        // Seen from below, N is behind the sphere.
        let mut params = Params::default();
        params.camera.elevation_deg = -30.0;
        let scene = build_scene(&params, 1.0);
        let n = scene.labels.iter().find(|l| l.text == "N").unwrap();
        assert!(!n.visible);
        let params = Params::default();
        let scene = build_scene(&params, 1.0);
        assert!(scene.labels.iter().find(|l| l.text == "N").unwrap().visible);
    }

    #[test]
    fn singular_cases_get_notes_and_no_axis() {
        let identity = Params::from_angles(Construction::Zyz, [0.0, 0.0, 0.0]);
        let scene = build_scene(&identity, 1.0);
        assert!(lines_of(&scene, Element::EulerAxis).is_empty());
        assert!(scene.notes.iter().any(|n| n.contains("every axis")));
        assert!(scene.notes.iter().any(|n| n.contains("Gimbal lock")));
        let half_turn = Params::from_matrix(crate::math::rotation::rx(PI));
        let scene = build_scene(&half_turn, 1.0);
        assert!(scene.notes.iter().any(|n| n.contains("180°")));
        assert!(!lines_of(&scene, Element::EulerAxis).is_empty());
    }

    #[test]
    fn tait_bryan_path_carries_x_to_n() {
        let params = Params::from_angles(Construction::Zyx, [0.5, 0.3, 1.0]);
        let scene = build_scene(&params, 1.0);
        let arcs = lines_of(&scene, Element::Path);
        assert!((arcs[0].points[0] - DVec3::X * ABOVE_GRID).length() < 1e-12);
        let n = params.rotation * DVec3::X;
        assert!((*arcs[1].points.last().unwrap() - n * ABOVE_GRID).length() < 1e-12);
        let locked =
            Params::from_angles(Construction::Zyx, [0.5, std::f64::consts::FRAC_PI_2, 1.0]);
        let scene = build_scene(&locked, 1.0);
        assert!(
            scene
                .notes
                .iter()
                .any(|n| n.contains("Gimbal lock (θ = 90°)") && n.contains("φ − ψ"))
        );
    }

    #[test]
    fn animations_draw_the_frame_of_the_moment() {
        use crate::scene::{AnimationFrame, AnimationKind};
        let params = Params {
            animation: Some(AnimationFrame {
                kind: AnimationKind::Intrinsic,
                t: 0.5,
            }),
            ..Params::default()
        };
        let scene = build_scene(&params, 1.0);
        assert!(lines_of(&scene, Element::Path).is_empty());
        assert!(lines_of(&scene, Element::EulerAxis).is_empty());
        assert!(
            scene
                .notes
                .iter()
                .any(|n| n.starts_with("2. about the new axis y"))
        );
        let now = params.animation.unwrap().evaluate(&params).rotation;
        let n_arrow = lines_of(&scene, Element::Frame)
            .into_iter()
            .find(|l| l.width == 3.0)
            .unwrap();
        let direction = (n_arrow.points[1] - n_arrow.points[0]).normalize();
        assert!((direction - now.x_axis).length() < 1e-12);
        // One finished step: its frame drawn faintly, but for its a, left on z.
        assert_eq!(
            lines_of(&scene, Element::Frame)
                .iter()
                .filter(|l| l.width == 1.5)
                .count(),
            2
        );
    }

    #[test]
    fn the_construction_draws_no_turn_before_it_starts() {
        use crate::scene::{AnimationFrame, AnimationKind};
        let at = |t: f64| {
            build_scene(
                &Params {
                    animation: Some(AnimationFrame {
                        kind: AnimationKind::Construction,
                        t,
                    }),
                    ..Params::default()
                },
                1.0,
            )
        };
        let texts = |scene: &Scene| {
            scene
                .labels
                .iter()
                .map(|l| l.text.clone())
                .collect::<Vec<_>>()
        };
        let first = texts(&at(0.1));
        assert!(first.iter().any(|t| t.starts_with("θ = ")), "{first:?}");
        assert!(
            !first
                .iter()
                .any(|t| t.starts_with("φ = ") || t.starts_with("ψ = ")),
            "{first:?}"
        );
        let second = texts(&at(0.5));
        assert!(
            second.iter().any(|t| t.starts_with("φ = "))
                && !second.iter().any(|t| t.starts_with("ψ = "))
        );
        assert!(texts(&at(0.9)).iter().any(|t| t.starts_with("ψ = ")));
    }

    #[test]
    fn euler_frame_c_has_its_third_axis_on_k() {
        let mut params = Params::default();
        let plain = build_scene(&params, 1.0).lines.len();
        params.show.set(Element::FrameC, true);
        let scene = build_scene(&params, 1.0);
        assert_eq!(scene.lines.len(), plain + 2, "C's first two axes");
        params.show.set(Element::EulerAxis, false);
        let alone = build_scene(&params, 1.0);
        assert!(
            alone.labels.iter().any(|l| l.text == "z of C = k"),
            "k drawn as C's z"
        );
        let k = AxisAngle::from_matrix(&params.rotation).axis;
        let c = crate::math::axis_angle::frame_with_third_column(k);
        assert!((c.z_axis - k).length() < 1e-15);
        assert!(scene.labels.iter().any(|l| l.text == "x of C"));
    }

    #[test]
    fn a_finished_step_s_axis_left_on_a_base_axis_is_not_drawn_over_it() {
        use crate::scene::{AnimationFrame, AnimationKind};
        // Intrinsic, in its second step: the first (about z) left a on z.
        let params = Params {
            animation: Some(AnimationFrame {
                kind: AnimationKind::Intrinsic,
                t: 0.5,
            }),
            ..Params::default()
        };
        let now = params.animation.unwrap().evaluate(&params);
        assert!(
            now.steps_done
                .iter()
                .any(|f| f.z_axis.dot(DVec3::Z) > 1.0 - 1e-9),
            "a finished step with a on z"
        );
        let scene = build_scene(&params, 1.0);
        let on_z = scene.lines.iter().filter(|l| {
            l.element == Element::Frame
                && l.dash.is_some()
                && l.points.len() == 2
                && l.points[1].normalize_or_zero().dot(DVec3::Z) > 1.0 - 1e-9
        });
        assert_eq!(on_z.count(), 0, "no faint dashed a over the solid z");
    }

    #[test]
    fn a_reading_of_the_product_marks_its_axis_and_the_angle_so_far() {
        use crate::scene::{AnimationFrame, AnimationKind};
        for (kind, t) in [
            (AnimationKind::Intrinsic, 0.5),
            (AnimationKind::Extrinsic, 0.2),
        ] {
            let params = Params {
                animation: Some(AnimationFrame { kind, t }),
                ..Params::default()
            };
            let scene = build_scene(&params, 1.0);
            let now = params.animation.unwrap().evaluate(&params);
            let turning = now.turning.expect("a turn in progress");
            let marked = scene
                .lines
                .iter()
                .find(|l| l.width == TURNING_ROD_WIDTH)
                .expect("the axis marked");
            let direction = (marked.points[1] - marked.points[0]).normalize();
            assert!((direction - turning.axis).length() < 1e-12, "{kind:?}");
            assert!(
                scene
                    .labels
                    .iter()
                    .any(|l| l.text.starts_with(["φ", "θ", "ψ"][turning.angle_index]))
            );
        }
        // Intrinsic, the second step: about the frame's o after the first turn.
        let params = Params::default();
        let mid = AnimationFrame {
            kind: AnimationKind::Intrinsic,
            t: 0.5,
        }
        .evaluate(&params);
        let o_after_phi = rz(params.angles[0]) * DVec3::Y;
        assert!((mid.turning.unwrap().axis - o_after_phi).length() < 1e-12);
    }

    #[test]
    fn every_number_in_a_figure_has_a_true_minus_sign() {
        // Negative angles everywhere: ZYX with θ < 0, the gimbal, an interpolation, a lock.
        let deg = |d: [f64; 3]| d.map(f64::to_radians);
        let mut figures = vec![
            Params::from_angles(Construction::Zyx, deg([40.0, -60.0, 25.0])),
            Params::from_angles(Construction::Zyx, deg([-10.0, -90.0, 20.0])),
            Params::from_angles(Construction::Zyz, deg([30.0, 0.0, 60.0])),
        ];
        for p in &mut figures {
            p.show = ElementSet::parse_list(
                "sphere,grid,axes,frame,pole,q,path,spin,euler-axis,frame-c,gimbal,interpolation,legend,labels",
            )
            .unwrap();
            p.interpolation_to =
                Some(crate::math::Sequence::ZYX.compose(deg([-120.0, -45.0, -30.0])));
        }
        let mut negative = false;
        for params in &figures {
            let scene = build_scene(params, 4.0 / 3.0);
            let texts = scene
                .labels
                .iter()
                .map(|l| l.text.as_str())
                .chain(scene.notes.iter().map(String::as_str))
                .chain(scene.legend.iter().map(|e| e.text.as_str()));
            for text in texts {
                let (hyphen, minus) = crate::shown::minus_signs(text);
                assert!(!hyphen, "a hyphen for a minus in {text:?}");
                negative |= minus;
            }
        }
        assert!(negative, "the figures show negative numbers");
    }

    #[test]
    fn at_gimbal_lock_each_angle_is_named_once() {
        for (construction, angles) in [
            (Construction::Zyz, [30.0, 0.0, 60.0]),
            (Construction::Zyz, [30.0, 180.0, 60.0]),
            (Construction::Zyx, [30.0, 90.0, 60.0]),
            (Construction::Zyx, [30.0, -90.0, 60.0]),
            (Construction::Zyz, [30.0, 45.0, 60.0]),
        ] {
            let params = Params::from_angles(construction, angles.map(f64::to_radians));
            let scene = build_scene(&params, 4.0 / 3.0);
            let mut texts: Vec<&str> = scene.labels.iter().map(|l| l.text.as_str()).collect();
            texts.sort_unstable();
            let all = texts.len();
            texts.dedup();
            assert_eq!(texts.len(), all, "{construction:?} {angles:?}: {texts:?}");
            for name in ["φ = ", "θ = ", "ψ = "] {
                assert!(
                    texts.iter().any(|t| t.starts_with(name)),
                    "{construction:?} {angles:?}: {name} shown: {texts:?}"
                );
            }
        }
    }
}
