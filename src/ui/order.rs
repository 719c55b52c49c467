//! The panel's "Order matters" section: two rotations A and B typed as SPECs, their two
//! products BA ("A then B" about the fixed axes) and AB ("A then B" about the moving axes)
//! with their matrices and axis-angle, and a checkbox to draw both in the view.

use super::RotationEditor;
use super::readouts::{Columns, matrix_grid};
use super::structure::section;
use crate::input::rotation::resolve_spec;
use crate::math::AxisAngle;
use crate::scene::Params;
use crate::scene::order::{Order, axis_angle_text};
use glam::DMat3;

/// The section's title.
pub const ORDER_SECTION: &str = "Order matters";

/// The two rotations as typed.
#[derive(Clone, Debug, PartialEq)]
pub struct OrderState {
    pub a: String,
    pub b: String,
}

impl Default for OrderState {
    fn default() -> Self {
        OrderState {
            a: "axis-angle:0,0,1,90".into(),
            b: "axis-angle:0,1,0,90".into(),
        }
    }
}

/// Whether `a` and `b` agree to 1e-9 in every entry.
fn same(a: &DMat3, b: &DMat3) -> bool {
    crate::math::max_abs_difference(a, b) <= 1e-9
}

/// The section, collapsed at first. Drawing both products lasts while the rotation is their
/// BA: a rotation edited elsewhere leaves the comparison.
pub fn order_section(
    ui: &mut egui::Ui,
    state: &mut OrderState,
    params: &mut Params,
    editor: &mut RotationEditor,
) {
    if params
        .compose
        .is_some_and(|order| !same(&params.rotation, &order.ba()))
    {
        params.compose = None;
    }
    section(
        ui,
        egui::CollapsingHeader::new(ORDER_SECTION).default_open(false),
        |ui| order_ui(ui, state, params, editor),
    );
}

fn order_ui(
    ui: &mut egui::Ui,
    state: &mut OrderState,
    params: &mut Params,
    editor: &mut RotationEditor,
) {
    ui.label(
        "A then B about the fixed axes x, y, z is BA: the left action, B∘(A∘m) = (BA)∘m. \
         A then B about the moving axes is AB.",
    );
    ui.label(
        "Write each as SEQ:a,b,c (ZYZ:30,45,60; lower case about the fixed axes), \
         axis-angle:…, quaternion:… or matrix:…, angles in the editor's unit (degrees or \
         radians).",
    );
    let mut parsed = [None, None];
    for (i, (name, text)) in [("A", &mut state.a), ("B", &mut state.b)]
        .into_iter()
        .enumerate()
    {
        ui.horizontal(|ui| {
            let label = ui.label(name);
            ui.add(egui::TextEdit::singleline(text).desired_width(220.0))
                .labelled_by(label.id);
        });
        match resolve_spec(name, text, editor.unit) {
            Ok(m) => parsed[i] = Some(m),
            Err(e) => {
                ui.colored_label(ui.visuals().warn_fg_color, e.to_string());
            }
        }
    }
    let (Some(a), Some(b)) = (parsed[0], parsed[1]) else {
        return;
    };
    let order = Order { a, b };
    for (name, table, columns, m) in [
        (
            "BA = A then B about the fixed axes (n, o, a)",
            "BA",
            Columns::NOA,
            order.ba(),
        ),
        (
            "AB = A then B about the moving axes (n′, o′, a′)",
            "AB",
            Columns::Frame(["n′", "o′", "a′"]),
            order.ab(),
        ),
    ] {
        ui.label(name);
        matrix_grid(ui, table, &m, columns);
        ui.label(axis_angle_text(&AxisAngle::from_matrix(&m)));
    }
    ui.label(if order.commutes() {
        "Here A and B commute: AB = BA."
    } else {
        "AB ≠ BA: the order matters."
    });
    let mut drawn = params.compose.is_some();
    let toggled = ui
        .checkbox(
            &mut drawn,
            "draw both in the view (BA as n, o, a, in place of the rotation; AB as n′, o′, a′)",
        )
        .changed();
    // While drawn, the view follows the fields as they are typed.
    if (toggled || drawn) && (params.compose != Some(order) || !drawn) {
        if drawn {
            *params = params.with_matrix(order.ba());
            params.compose = Some(order);
            editor.sync_from(params);
        } else {
            params.compose = None;
        }
    }
}
