//! The 3D view in words, for a screen reader: the view's node in the AccessKit tree (an image
//! named by the figure's title, described in the words of the figures' own descriptions,
//! `scene::describe`), and a polite live region saying what the last change of the rotation
//! did ("θ = 46°; Q moves to (0.62, 0.36, 0.69)"), which a screen reader reads out when it
//! changes. Nothing here costs anything while no assistive technology listens: egui builds
//! no tree then.

use crate::math::lecture::NORTH_POLE;
use crate::scene::Params;
use crate::scene::describe::Description;
use crate::shown::{degrees_label, fixed, true_minus};
use egui::accesskit::{Live, Role};

/// The view's accessible name, before the figure's title.
pub const VIEW_NAME: &str = "3D view";

/// The live region's name in the tree (its text is its value).
pub const CHANGE_ID: &str = "eulerlab: what changed";

/// The angles' names, in the order of `Params::angles`.
const ANGLE_NAMES: [&str; 3] = ["φ", "θ", "ψ"];

/// A vector to two decimals with true minus signs, as the descriptions write it:
/// "(0.62, 0.36, 0.69)".
fn vector(v: glam::DVec3) -> String {
    true_minus(&format!(
        "({}, {}, {})",
        fixed(v.x, 2),
        fixed(v.y, 2),
        fixed(v.z, 2)
    ))
}

/// What going from `before` to `after` did to the rotation, in a few words: the angles that
/// changed with their new values, and where Q = R N went ("θ = 46°; Q moves to (0.62, 0.36,
/// 0.69)"). `None` where the rotation is the same (the camera orbiting, a mode switched).
pub fn change_words(before: &Params, after: &Params) -> Option<String> {
    if before.rotation == after.rotation {
        return None;
    }
    let angles: Vec<String> = (0..3)
        .filter(|&i| {
            before.construction != after.construction || before.angles[i] != after.angles[i]
        })
        .map(|i| format!("{} = {}", ANGLE_NAMES[i], degrees_label(after.angles[i])))
        .collect();
    let angles = if angles.is_empty() {
        "R changes".to_string()
    } else {
        angles.join(", ")
    };
    let q = after.rotation * NORTH_POLE;
    let moved = (before.rotation * NORTH_POLE - q).length() > 1e-9;
    Some(if moved {
        format!("{angles}; Q moves to {}", vector(q))
    } else {
        format!("{angles}; Q stays at {}", vector(q))
    })
}

/// The view's accessible name: "3D view: ZYZ Euler angles φ = 30°, θ = 45°, ψ = 60°".
pub fn view_name(description: &Description) -> String {
    format!("{VIEW_NAME}: {}", description.title)
}

/// Gives the view's area `rect` a node in the AccessKit tree: an image named by the figure's
/// title and described by its description. A child `Ui` of `ui` that takes no space and no
/// input (the view's own area keeps its drags and wheel).
pub fn describe_view(ui: &mut egui::Ui, rect: egui::Rect, description: &Description) {
    let name = view_name(description);
    let child = ui.new_child(
        egui::UiBuilder::new()
            .id_salt(VIEW_NAME)
            .max_rect(rect)
            .sense(egui::Sense::empty())
            .accessibility_role(Role::Image)
            .accessibility_label(name),
    );
    ui.ctx().accesskit_node_builder(child.unique_id(), |node| {
        node.set_description(description.text.clone());
        node.set_bounds(super::structure::bounds(rect));
    });
}

/// Gives a control its value as text ("30.00°", "2.10 s of 6.00 s"): a screen reader says
/// that, with its unit, rather than the bare number (29.999999999999996). AccessKit's Linux
/// adapter passes only the number on (AT-SPI's Value), so the text is the description too.
pub fn say_value(ui: &egui::Ui, response: &egui::Response, text: String) {
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_description(text.clone());
        node.set_value(text);
    });
}

/// The polite live region with `text`, what the last change did: a screen reader reads it out
/// each time it changes, without moving the focus. Not drawn: the view and the sliders show
/// it already.
pub fn announce(ctx: &egui::Context, text: &str) {
    ctx.accesskit_node_builder(egui::Id::unique(CHANGE_ID), |node| {
        node.set_role(Role::Status);
        node.set_label(text.to_string());
        node.set_live(Live::Polite);
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::Construction;

    #[test]
    fn a_nudged_angle_says_its_value_and_where_q_goes() {
        let before = Params::default();
        let mut angles = before.angles;
        angles[1] = 46f64.to_radians();
        let after = Params::from_angles(Construction::Zyz, angles);
        assert_eq!(
            change_words(&before, &after).as_deref(),
            Some("θ = 46°; Q moves to (0.62, 0.36, 0.69)")
        );
    }

    #[test]
    fn the_spin_leaves_q_where_it_is_and_the_camera_says_nothing() {
        let before = Params::default();
        let mut angles = before.angles;
        angles[2] = -10f64.to_radians();
        let after = Params::from_angles(Construction::Zyz, angles);
        assert_eq!(
            change_words(&before, &after).as_deref(),
            Some("ψ = −10°; Q stays at (0.61, 0.35, 0.71)")
        );
        let mut orbited = before;
        orbited.camera.azimuth_deg += 10.0;
        assert_eq!(change_words(&before, &orbited), None);
    }
}
