//! The panel's "Order matters" section driven through egui_kittest (no GPU): both products of
//! the two typed rotations with their axis and angle, the checkbox drawing both in the view
//! (the rotation becomes BA, the ghost AB), a bad SPEC's message, and an edit of the
//! rotation elsewhere leaving the comparison.

mod common;
use common::shows;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use eulerlab::math::max_abs_difference;
use eulerlab::ui::order::ORDER_SECTION;
use eulerlab::ui::{PanelState, panel};
use glam::DMat3;

fn harness() -> Harness<'static, PanelState> {
    let mut harness = Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(520.0, 2400.0))
        .build_ui_state(
            |ui, state: &mut PanelState| panel(state, ui),
            PanelState::default(),
        );
    harness.get_by_label(ORDER_SECTION).click();
    harness.run();
    harness
}

#[test]
fn both_products_are_shown_and_drawn() {
    let mut harness = harness();
    assert!(shows(&harness, "θₖ = 120° about k = (0.577, 0.577, 0.577)"));
    assert!(shows(
        &harness,
        "θₖ = 120° about k = (−0.577, 0.577, 0.577)"
    ));
    assert!(shows(&harness, "AB ≠ BA: the order matters."));
    assert_eq!(harness.state().params.compose, None);
    harness
        .get_by_label_contains("draw both in the view")
        .click();
    harness.run();
    let (a, b) = (
        DMat3::from_rotation_z(90f64.to_radians()),
        DMat3::from_rotation_y(90f64.to_radians()),
    );
    let params = harness.state().params;
    let order = params.compose.expect("both drawn");
    assert!(max_abs_difference(&order.a, &a) < 1e-12);
    assert!(max_abs_difference(&order.b, &b) < 1e-12);
    assert!(max_abs_difference(&params.rotation, &(b * a)) < 1e-12);
    // A bad SPEC says why; the view keeps the last good comparison.
    let field = harness.get_by_role_and_label(egui::accesskit::Role::TextInput, "B");
    field.focus();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness
        .get_by_role_and_label(egui::accesskit::Role::TextInput, "B")
        .type_text("axis-angle:0,0,0,90");
    harness.run();
    assert!(shows(&harness, "B:"), "B's message");
    assert!(harness.state().params.compose.is_some());
    // Another B that commutes with A: the view follows the field.
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness
        .get_by_role_and_label(egui::accesskit::Role::TextInput, "B")
        .type_text("axis-angle:0,0,1,45");
    harness.run();
    harness.run();
    assert!(shows(&harness, "Here A and B commute: AB = BA."));
    let params = harness.state().params;
    let rz135 = DMat3::from_rotation_z(135f64.to_radians());
    assert!(max_abs_difference(&params.rotation, &rz135) < 1e-12);
    // The rotation edited elsewhere: the comparison is left.
    harness.state_mut().params = params.with_matrix(DMat3::IDENTITY);
    harness.run();
    assert_eq!(harness.state().params.compose, None);
}

#[test]
fn the_notes_command_writes_the_comparison_as_typed() {
    let mut harness = harness();
    harness
        .get_by_label_contains("draw both in the view")
        .click();
    harness.run();
    harness
        .get_by_label("For the notes: the render command")
        .click();
    harness.run();
    let state = harness.state();
    let command = eulerlab::ui::reproduce::render_command_as_typed(
        &state.params,
        &state.screenshot_size,
        (&state.order.a, &state.order.b),
        state.editor.unit,
    );
    assert!(
        command.starts_with(
            "eulerlab render --compose axis-angle:0,0,1,90 --then axis-angle:0,1,0,90 --view"
        ),
        "{command}"
    );
    assert!(shows(&harness, &command), "the panel shows {command}");
}
