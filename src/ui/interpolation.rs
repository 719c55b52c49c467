//! The panel's interpolation section: A (where the paths start) set from the rotation in
//! hand, B the rotation itself, how far each method turns, and the animation of the three.

use super::AnimationState;
use crate::math::interpolation::angle_between;
use crate::math::{Interpolation, Method};
use crate::scene::interpolation_paths::method_style;
use crate::scene::{AnimationKind, Element, Params};
use crate::shown::degrees_label;
use glam::DMat3;

pub fn interpolation_ui(ui: &mut egui::Ui, params: &mut Params, animation: &mut AnimationState) {
    let (from, to) = params.interpolation_ends();
    let a = if from == DMat3::IDENTITY {
        "A is the identity".to_string()
    } else {
        format!(
            "A is {} from the identity",
            degrees_label(angle_between(&DMat3::IDENTITY, &from))
        )
    };
    ui.label(format!("{a}; B is the rotation above."));
    ui.horizontal(|ui| {
        if ui.button("A = this rotation").clicked() {
            params.interpolation_from = params.rotation;
        }
        if ui.button("A = identity").clicked() {
            params.interpolation_from = DMat3::IDENTITY;
        }
    });
    for &method in Method::ALL {
        let (_, _, name, style) = method_style(method);
        let total = Interpolation::new(from, to, method).total_angle();
        ui.label(format!("{name} ({style}): turns {}", degrees_label(total)));
    }
    ui.horizontal(|ui| {
        let mut shown = params.show.contains(Element::Interpolation);
        if ui.checkbox(&mut shown, "show the paths").changed() {
            params.show.set(Element::Interpolation, shown);
        }
        if ui.button("Play A → B").clicked() {
            params.show.set(Element::Interpolation, true);
            animation.play(&[AnimationKind::Interpolation], false);
        }
    });
}
