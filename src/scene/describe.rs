//! A figure in words: its short title and a plain-text description of what it draws, in the
//! words of the construction drawn, for the alt text of every format (SVG `<title>` and
//! `<desc>`, the PNG's `Description`, the annotations, a TikZ comment).

use super::construction::Construction;
use super::elements::Element;
use super::order::{Order, axis_angle_text};
use super::params::Params;
use super::{EULER_TURN, Scene};
use crate::math::rotation::{ry, rz};
use crate::math::{AxisAngle, Caveat, Readout};
use crate::shown::{degrees_label, fixed, true_minus};
use glam::DVec3;

/// What a figure says about itself in words.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Description {
    /// One line: the angles, e.g. "ZYZ Euler angles φ = 30°, θ = 45°, ψ = 60°".
    pub title: String,
    /// What the figure draws, sentence by sentence, naming only what is drawn.
    pub text: String,
}

/// The figure of `params`, drawn as `scene`, in words: only the elements drawn are named,
/// and the path and the spin are told as the construction draws them (N to Q for ZYZ, the
/// tip of x to n for ZYX), with gimbal lock and Euler's theorem's singular turns said.
pub fn describe(params: &Params, scene: &Scene) -> Description {
    let show = |e: Element| params.show.contains(e);
    let construction = params.construction;
    let sequence = construction.sequence();
    let [phi, theta, psi] = params.angles;
    let (phi_t, theta_t, psi_t) = (degrees_label(phi), degrees_label(theta), degrees_label(psi));
    let kind = match construction {
        Construction::Zyz => "ZYZ Euler angles",
        Construction::Zyx => "ZYX Tait–Bryan angles",
    };
    let angles = format!("{kind} φ = {phi_t}, θ = {theta_t}, ψ = {psi_t}");
    let readout = Readout::of(&params.rotation);
    let q = params.rotation * crate::math::lecture::NORTH_POLE;

    let mut items = Vec::new();
    match (
        scene.sphere.is_some() && show(Element::Sphere),
        show(Element::Grid),
    ) {
        (true, true) => {
            items.push("the unit sphere with its meridians and circles of latitude".into())
        }
        (true, false) => items.push("the unit sphere".to_string()),
        (false, true) => items.push("the sphere's meridians and circles of latitude".into()),
        (false, false) => {}
    }
    if show(Element::Axes) {
        items.push("the base axes x, y, z".into());
    }
    if show(Element::Pole) {
        items.push("the north pole N".into());
    }
    if show(Element::Q) {
        items.push(format!("its image Q = R N = {}", vector(q)));
    }
    let mut sentences = vec![if show(Element::Frame) {
        items.push(format!("the frame n, o, a rotated by the {angles}"));
        capitalized(&joined(&items))
    } else if items.is_empty() {
        format!("The rotation with the {angles}")
    } else {
        format!(
            "{}, for the rotation with the {angles}",
            capitalized(&joined(&items))
        )
    }];

    if show(Element::Path) {
        let (from, to) = construction.carried_point();
        let end = rz(phi) * ry(theta) * construction.carried_axis().unit();
        let at = if construction == Construction::Zyz && show(Element::Q) {
            String::new()
        } else {
            format!(" = {}", vector(end))
        };
        // At ZYZ θ = 0 or 180° the pole stays on the z axis, where the turn about z by φ
        // cannot move it.
        if construction == Construction::Zyz && theta.sin().abs() < 1e-9 {
            let first = if theta.cos() > 0.0 {
                format!("θ = {theta_t} leaves {from} where it is")
            } else {
                format!("θ = {theta_t} takes {from} to the south pole")
            };
            sentences.push(format!(
                "{first}, on the z axis, where the turn about z by φ = {phi_t} does not move it: {to} = {}",
                vector(end)
            ));
        } else {
            sentences.push(format!(
                "The path carries {from} to {to}{at}: θ = {theta_t} takes {}, then φ = {phi_t} takes it {}",
                construction.theta_words(),
                construction.phi_words()
            ));
        }
    }
    if show(Element::Spin) {
        sentences.push(format!("ψ = {psi_t} is {}", construction.psi_words()));
    }
    let caveats = readout.caveats(sequence);
    for caveat in &caveats {
        if let Caveat::GimbalLock { lock, middle, .. } = caveat {
            sentences.push(format!(
                "Gimbal lock at θ = {}: Rz(φ) and R{}(ψ) turn about one axis, so only {} = {} is fixed",
                degrees_label(*middle),
                sequence.axes[2].letter(),
                lock.combination.between("φ", "ψ"),
                degrees_label(lock.value)
            ));
        }
    }
    let axis_angle = readout.axis_angle;
    if show(Element::EulerAxis) {
        let turn = degrees_label(axis_angle.angle);
        sentences.push(if caveats.contains(&Caveat::NoAxis) {
            format!("No turn ({EULER_TURN} = {turn}): R = I, so every axis k works for Euler's theorem")
        } else if caveats.contains(&Caveat::HalfTurn) {
            format!(
                "Euler's axis k = {}, a half turn {EULER_TURN} = {turn}: sin {EULER_TURN} = 0, k comes from (R + I)/2 = k kᵀ, and k and −k are both right",
                vector(axis_angle.axis)
            )
        } else {
            format!(
                "Euler's axis k = {}, turn {EULER_TURN} = {turn}",
                vector(axis_angle.axis)
            )
        });
    }
    if show(Element::FrameC) && axis_angle.axis_defined {
        sentences.push(format!(
            "Euler's theorem's frame C, dashed, has its third axis on k: R = C Rz({EULER_TURN}) Cᵀ"
        ));
    }
    if show(Element::Gimbal) {
        sentences
            .push("Three nested gimbal rings, one per angle: φ outer, θ middle, ψ inner".into());
    }
    if show(Element::Interpolation) {
        sentences.push(
            "The paths the tips of the frame's axes trace from A to B under slerp, linear ZYZ angles and linear ZYX angles".into(),
        );
    }
    // Order matters: both products, in the captions' words and numbers, while the figure's
    // rotation is B·A (as the scene draws the ghost A·B only then).
    if let Some(order) = params
        .compose
        .filter(|order| crate::math::max_abs_difference(&order.ba(), &params.rotation) <= 1e-9)
    {
        sentences.push(compose_sentence(&order, show(Element::Frame)));
    }
    if !scene.legend.is_empty() {
        sentences.push("A legend says what each colour and line style means".into());
    }
    Description {
        title: angles,
        text: sentences.join(". ") + ".",
    }
}

/// The order figure's sentence: B·A ("A then B" about the fixed axes) as the frame n, o, a and
/// A·B (about the moving axes) as the primed frame n′, o′, a′, each with its axis and angle as
/// the captions say them, and whether they agree.
fn compose_sentence(order: &Order, frame_drawn: bool) -> String {
    let (ba, ab) = (
        axis_angle_text(&AxisAngle::from_matrix(&order.ba())),
        axis_angle_text(&AxisAngle::from_matrix(&order.ab())),
    );
    let verdict = if order.commutes() {
        "A and B commute, AB = BA"
    } else {
        "AB ≠ BA"
    };
    if frame_drawn {
        format!(
            "BA (A then B about the fixed axes) is the frame n, o, a: {ba}; AB (A then B about the moving axes) is the primed frame n′, o′, a′: {ab}; {verdict}"
        )
    } else {
        format!(
            "BA (A then B about the fixed axes): {ba}; AB (A then B about the moving axes): {ab}; {verdict}"
        )
    }
}

/// A vector to two decimals with true minus signs: "(0.61, −0.35, 0.71)".
fn vector(v: DVec3) -> String {
    true_minus(&format!(
        "({}, {}, {})",
        fixed(v.x, 2),
        fixed(v.y, 2),
        fixed(v.z, 2)
    ))
}

/// "a, b and c".
fn joined(items: &[String]) -> String {
    match items {
        [] => String::new(),
        [only] => only.clone(),
        [first @ .., last] => format!("{} and {last}", first.join(", ")),
    }
}

/// The text with its first letter in upper case.
fn capitalized(text: &str) -> String {
    let mut chars = text.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{ElementSet, build_scene};
    use glam::DMat3;

    fn described(params: &Params) -> String {
        describe(params, &build_scene(params, 4.0 / 3.0)).text
    }

    /// The lecture's example showing these elements.
    fn showing(list: &str) -> Params {
        Params {
            show: ElementSet::parse_list(list).unwrap(),
            ..Params::default()
        }
    }

    #[test]
    fn the_lecture_example_is_told_as_it_is_drawn() {
        let params = showing("sphere,grid,axes,frame,pole,q,path,spin,euler-axis");
        let d = describe(&params, &build_scene(&params, 4.0 / 3.0));
        assert_eq!(d.title, "ZYZ Euler angles φ = 30°, θ = 45°, ψ = 60°");
        let t = &d.text;
        for part in [
            "φ = 30°, θ = 45°, ψ = 60°",
            "Q = R N = (0.61, 0.35, 0.71)",
            "N down the meridian",
            "the axis through Q",
            "Euler's axis k = (0.13, 0.49, 0.86), turn θₖ = 98.4°",
        ] {
            assert!(t.contains(part), "{part:?} in {t}");
        }
        assert!(!t.contains("Gimbal") && !t.contains("half turn"), "{t}");
    }

    #[test]
    fn only_what_is_drawn_is_named() {
        let params = showing("axes");
        let t = described(&params);
        assert!(t.contains("base axes"), "{t}");
        for absent in [
            "sphere",
            "Q",
            "path",
            "Euler's axis",
            "ψ = 60° is",
            "frame n",
        ] {
            assert!(!t.contains(absent), "{absent:?} in {t}");
        }
    }

    #[test]
    fn zyx_carries_x_to_n_and_spins_about_n() {
        let params =
            Params::from_angles(Construction::Zyx, [30f64, 45.0, 60.0].map(f64::to_radians));
        let mut params = params;
        params.show = ElementSet::parse_list("sphere,axes,frame,path,spin").unwrap();
        let t = described(&params);
        let n = vector(params.rotation.col(0));
        assert!(
            t.contains(&format!("carries x's point on the sphere to n = {n}")),
            "{t}"
        );
        assert!(
            t.contains("the spin about n") && t.contains("ZYX Tait–Bryan"),
            "{t}"
        );
        assert!(!t.contains('Q') && !t.contains("north pole"), "{t}");
    }

    #[test]
    fn gimbal_lock_and_euler_theorems_singular_turns_are_said() {
        let locked =
            Params::from_angles(Construction::Zyz, [30f64, 0.0, 60.0].map(f64::to_radians));
        let t = described(&locked);
        assert!(
            t.contains("Gimbal lock at θ = 0°") && t.contains("φ + ψ = 90°"),
            "{t}"
        );
        let half = Params::from_matrix(crate::math::axis_angle::rodrigues(
            DVec3::ONE.normalize(),
            std::f64::consts::PI,
        ));
        let t = described(&half);
        assert!(
            t.contains("a half turn θₖ = 180°") && t.contains("(0.58, 0.58, 0.58)"),
            "{t}"
        );
        let still = Params::from_matrix(glam::DMat3::IDENTITY);
        assert!(described(&still).contains("No turn (θₖ = 0°)"));
    }

    #[test]
    fn the_order_figure_names_both_products_as_its_captions_do() {
        let order = Order {
            a: rz(90f64.to_radians()),
            b: ry(90f64.to_radians()),
        };
        let mut params = Params::from_matrix(order.ba());
        params.compose = Some(order);
        params.show = ElementSet::parse_list("sphere,grid,axes,frame,labels").unwrap();
        let t = described(&params);
        assert!(
            t.contains(
                "BA (A then B about the fixed axes) is the frame n, o, a: θₖ = 120° about k = (0.577, 0.577, 0.577); AB (A then B about the moving axes) is the primed frame n′, o′, a′: θₖ = 120° about k = (−0.577, 0.577, 0.577); AB ≠ BA."
            ),
            "{t}"
        );
        // Turned away from B·A, the figure no longer compares, and neither do its words.
        params.rotation = DMat3::IDENTITY;
        assert!(!described(&params).contains("AB"));
    }

    #[test]
    fn vectors_take_true_minus_signs() {
        assert_eq!(
            vector(DVec3::new(-0.5, 0.001, -0.0001)),
            "(−0.50, 0.00, 0.00)"
        );
    }
}
