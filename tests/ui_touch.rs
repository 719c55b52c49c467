//! The 3D view on a touch screen (an interactive whiteboard), through egui_kittest: the
//! events are the ones egui-winit sends for fingers (each finger as a touch, the first one
//! also as the pointer), so one finger orbits and two fingers pinch to zoom without orbiting.

use egui::{Event, Pos2, TouchDeviceId, TouchId, TouchPhase, pos2};
use egui_kittest::Harness;
use eulerlab::ui::PanelState;

/// The window's 3D view area filling the harness.
fn harness() -> Harness<'static, PanelState> {
    Harness::builder()
        .with_size(egui::vec2(800.0, 600.0))
        .build_ui_state(
            |ui, state: &mut PanelState| {
                let rect = ui.max_rect();
                eulerlab::app::view_input::view_area_input(state, ui, rect);
            },
            PanelState::default(),
        )
}

/// One finger's event, as egui-winit sends it: the touch, and for the first finger the
/// pointer that it stands for.
fn finger(harness: &mut Harness<'_, PanelState>, id: u64, phase: TouchPhase, pos: Pos2) {
    harness.event(Event::Touch {
        device_id: TouchDeviceId(0),
        id: TouchId(id),
        phase,
        pos,
        force: None,
    });
    if id == 0 {
        harness.event(Event::PointerMoved(pos));
        let pressed = match phase {
            TouchPhase::Start => Some(true),
            TouchPhase::End | TouchPhase::Cancel => Some(false),
            TouchPhase::Move => None,
        };
        if let Some(pressed) = pressed {
            harness.event(Event::PointerButton {
                pos,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: egui::Modifiers::NONE,
            });
        }
    }
    harness.step();
}

#[test]
fn one_finger_orbits_the_camera() {
    let mut harness = harness();
    let before = harness.state().params.camera;
    finger(&mut harness, 0, TouchPhase::Start, pos2(400.0, 300.0));
    for i in 1..=10 {
        let x = 400.0 + 10.0 * i as f32;
        finger(&mut harness, 0, TouchPhase::Move, pos2(x, 300.0));
    }
    finger(&mut harness, 0, TouchPhase::End, pos2(500.0, 300.0));
    let after = harness.state().params.camera;
    // 100 points to the right turns the view 40° (0.4° a point), the scene following the finger.
    let turned = before.azimuth_deg - after.azimuth_deg;
    assert!((turned - 40.0).abs() < 1e-6, "azimuth turned {turned}°");
    assert_eq!(after.elevation_deg, before.elevation_deg);
    assert_eq!(after.distance, before.distance, "one finger does not zoom");
}

#[test]
fn two_fingers_pinch_to_zoom_without_orbiting() {
    let mut harness = harness();
    let before = harness.state().params.camera;
    finger(&mut harness, 0, TouchPhase::Start, pos2(350.0, 300.0));
    finger(&mut harness, 1, TouchPhase::Start, pos2(450.0, 300.0));
    // The fingers spread from 100 to 200 points apart: twice as close.
    for i in 1..=10 {
        let d = 5.0 * i as f32;
        finger(&mut harness, 0, TouchPhase::Move, pos2(350.0 - d, 300.0));
        finger(&mut harness, 1, TouchPhase::Move, pos2(450.0 + d, 300.0));
    }
    finger(&mut harness, 1, TouchPhase::End, pos2(500.0, 300.0));
    finger(&mut harness, 0, TouchPhase::End, pos2(300.0, 300.0));
    let after = harness.state().params.camera;
    let ratio = before.distance / after.distance;
    assert!((ratio - 2.0).abs() < 0.05, "closer by {ratio}×");
    assert_eq!(
        after.azimuth_deg, before.azimuth_deg,
        "the first finger's move is the pinch's, not an orbit"
    );
}
