//! The interpolation element: the paths that the tips of the frame's three axes trace on
//! the sphere from A to B under slerp, linear ZYZ angles and linear ZYX angles, each method
//! in its own colour and line style, labelled with how far it turns in all; and, while the
//! interpolation animation plays, the three frames moving along them together.

use super::builder::{Builder, DASH, FRAME_LENGTH, ON_SPHERE};
use super::elements::Element;
use super::palette;
use crate::math::{Interpolation, Method};
use crate::shown::degrees_label;
use glam::{DMat3, DVec3};

/// Points along each traced path.
const SAMPLES: usize = 121;

/// How a method's path is drawn: its hue, its dash (`None`: solid), its name in the legend
/// and the word for its line style.
pub fn method_style(method: Method) -> (u32, Option<f32>, &'static str, &'static str) {
    match method {
        Method::Slerp => (palette::K, None, "slerp", "solid"),
        Method::Zyz => (palette::THETA, Some(DASH), "linear ZYZ", "dashed"),
        Method::Zyx => (palette::PSI, Some(DASH * 0.3), "linear ZYX", "dotted"),
    }
}

/// Draws the paths from `from` to `to`, the two end frames' tips, and the legend as a
/// caption; `moment` (the animation's t) adds the three frames at that moment.
pub(super) fn interpolation(b: &mut Builder, from: DMat3, to: DMat3, moment: Option<f64>) {
    let mut legend = Vec::new();
    for &method in Method::ALL {
        let path = Interpolation::new(from, to, method);
        let (hex, dash, name, style) = method_style(method);
        let color = b.theme.hue(hex);
        let samples = path.samples(SAMPLES);
        for column in 0..3 {
            let tip = |r: &DMat3| r.col(column) * ON_SPHERE;
            let points: Vec<DVec3> = samples.iter().map(|(_, r)| tip(r)).collect();
            let width = if method == Method::Slerp { 3.0 } else { 2.5 };
            b.line(Element::Interpolation, points, color, width, dash);
        }
        let total = path.total_angle();
        // Each path is named at the middle of its `a` trace.
        let middle = samples[SAMPLES / 2].1.z_axis;
        b.label(
            Element::Interpolation,
            middle * 1.1,
            format!("{name}: {}", degrees_label(total)),
            color,
            14.0,
        );
        legend.push(format!("{name} ({style}) {}", degrees_label(total)));
        if let Some(t) = moment {
            moving_frame(b, &path.at(t), color, dash);
        }
    }
    let ink = b.theme.ink;
    for (name, end) in [("A", from), ("B", to)] {
        for column in 0..3 {
            b.marker(
                Element::Interpolation,
                end.col(column) * ON_SPHERE,
                ink,
                3.5,
            );
        }
        b.label(Element::Interpolation, end.z_axis * 1.2, name, ink, 16.0);
    }
    b.scene.notes.push(format!(
        "From A to B, how far each way turns: {}; slerp's is the angle of AᵀB, the least",
        legend.join(", ")
    ));
}

/// One method's frame at a moment of the animation, in the method's colour and style.
fn moving_frame(b: &mut Builder, r: &DMat3, color: super::Rgba, dash: Option<f32>) {
    for column in 0..3 {
        b.arrow(
            Element::Interpolation,
            DVec3::ZERO,
            r.col(column) * FRAME_LENGTH,
            color,
            2.5,
            dash,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Params, build_scene};

    #[test]
    fn paths_run_from_a_to_b_for_each_method() {
        let mut params = Params::default();
        params.show.set(Element::Interpolation, true);
        let scene = build_scene(&params, 1.0);
        let paths: Vec<_> = scene
            .lines
            .iter()
            .filter(|l| l.element == Element::Interpolation)
            .collect();
        assert_eq!(paths.len(), 9);
        for (i, path) in paths.iter().enumerate() {
            let column = i % 3;
            let start = DMat3::IDENTITY.col(column) * ON_SPHERE;
            let end = params.rotation.col(column) * ON_SPHERE;
            assert!((path.points[0] - start).length() < 1e-12, "{i}");
            assert!((*path.points.last().unwrap() - end).length() < 1e-12, "{i}");
        }
        let legend = scene
            .notes
            .iter()
            .find(|n| n.starts_with("From A to B"))
            .expect("a legend");
        assert!(legend.contains("slerp (solid) 98.4°"), "{legend}");
        assert!(legend.contains("linear ZYZ (dashed)") && legend.contains("linear ZYX (dotted)"));
    }
}
