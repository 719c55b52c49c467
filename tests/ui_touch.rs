//! The 3D view on a touch screen (an interactive whiteboard), through egui_kittest: the
//! events are the ones egui-winit sends for fingers (each finger as a touch, the first one
//! also as the pointer), so one finger orbits and two fingers pinch to zoom without orbiting;
//! and the panel on a phone, where a swipe up or down that starts on a slider scrolls the
//! panel and leaves the angle, and a swipe along it moves the angle; after the first finger
//! the hints and the help name the gestures, and the sliders grow to a finger's height.

mod common;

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

#[test]
fn a_finger_that_rests_before_moving_still_orbits() {
    let mut harness = harness();
    let before = harness.state().params.camera;
    finger(&mut harness, 0, TouchPhase::Start, pos2(400.0, 300.0));
    // Held still for a second and a half (the harness steps a quarter second): longer than
    // egui's press-and-hold for a context menu, which the view has none of.
    for _ in 0..6 {
        harness.step();
    }
    for i in 1..=10 {
        let x = 400.0 + 10.0 * i as f32;
        finger(&mut harness, 0, TouchPhase::Move, pos2(x, 300.0));
    }
    finger(&mut harness, 0, TouchPhase::End, pos2(500.0, 300.0));
    let turned = before.azimuth_deg - harness.state().params.camera.azimuth_deg;
    assert!((turned - 40.0).abs() < 1e-6, "azimuth turned {turned}°");
}

/// The panel alone, as tall as a phone's sheet under the view: it scrolls.
fn panel_harness() -> Harness<'static, PanelState> {
    Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(390.0, 420.0))
        .build_ui_state(
            |ui, state: &mut PanelState| eulerlab::ui::panel(state, ui),
            PanelState::default(),
        )
}

/// θ's slider rail as the panel last drew it.
fn theta_rail(harness: &Harness<'_, PanelState>) -> egui::Rect {
    eulerlab::ui::rotation_editor::slider_rail(&harness.ctx, 1).expect("θ's slider is drawn")
}

/// One finger from `start`, moved by `by` in ten steps, then lifted.
fn swipe(harness: &mut Harness<'_, PanelState>, start: Pos2, by: egui::Vec2) {
    finger(harness, 0, TouchPhase::Start, start);
    for i in 1..=10 {
        finger(harness, 0, TouchPhase::Move, start + by * (i as f32 / 10.0));
    }
    finger(harness, 0, TouchPhase::End, start + by);
}

#[test]
fn a_swipe_up_that_starts_on_a_slider_scrolls_the_panel_and_leaves_the_angle() {
    let mut harness = panel_harness();
    harness.run();
    let theta = harness.state().params.angles[1];
    let rail = theta_rail(&harness);
    // Three quarters along θ's rail, far from its handle at 45°: a press there on a slider
    // moves the handle to the finger.
    let start = egui::pos2(rail.left() + 0.75 * rail.width(), rail.center().y);
    swipe(&mut harness, start, egui::vec2(4.0, -150.0));
    harness.run();
    assert_eq!(
        harness.state().params.angles[1],
        theta,
        "θ kept as it was: {:.3}°",
        harness.state().params.angles[1].to_degrees()
    );
    let scrolled = rail.top() - theta_rail(&harness).top();
    assert!(
        (100.0..=160.0).contains(&scrolled),
        "the panel scrolled with the finger: {scrolled} points of its 150"
    );
}

#[test]
fn a_swipe_along_a_slider_moves_its_angle() {
    let mut harness = panel_harness();
    harness.run();
    let rail = theta_rail(&harness);
    let start = egui::pos2(rail.left() + 0.25 * rail.width(), rail.center().y);
    swipe(&mut harness, start, egui::vec2(0.5 * rail.width(), 3.0));
    harness.run();
    let theta = harness.state().params.angles[1].to_degrees();
    assert!(
        theta > 90.0,
        "θ followed the finger from its handle at 45°: {theta:.3}°"
    );
    assert_eq!(
        theta_rail(&harness).top(),
        rail.top(),
        "the panel did not scroll"
    );
}

#[test]
fn a_touch_screen_gets_finger_sized_sliders_and_hints_and_help_for_fingers() {
    let mut harness = Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(520.0, 900.0))
        .build_ui_state(
            |ui, state: &mut PanelState| {
                // As the studio does before each frame.
                eulerlab::ui::touch::notice_fingers(ui.ctx());
                eulerlab::ui::panel(state, ui);
                let mut open = true;
                eulerlab::ui::help_window(ui.ctx(), &mut open, true);
            },
            PanelState::default(),
        );
    harness.run();
    let keys_hint = "Left / Right nudge θ by 1°";
    let finger_hint = "A finger along a slider moves its angle";
    assert!(common::shows(&harness, keys_hint));
    assert!(!common::shows(&harness, finger_hint));
    assert!(
        theta_rail(&harness).height() < 24.0,
        "the mouse's rows stay as they were"
    );
    // A tap on an empty corner of the panel: the first finger says it is a touch screen.
    finger(&mut harness, 0, TouchPhase::Start, pos2(515.0, 895.0));
    finger(&mut harness, 0, TouchPhase::End, pos2(515.0, 895.0));
    harness.run();
    assert!(common::shows(&harness, finger_hint));
    assert!(!common::shows(&harness, keys_hint));
    let height = theta_rail(&harness).height();
    assert!(height >= 24.0, "a slider's row is {height} points high");
    for (gesture, what) in eulerlab::ui::touch::GESTURES {
        assert!(common::shows(&harness, gesture), "the help names {gesture}");
        assert!(common::shows(&harness, what), "the help says {what}");
    }
    assert!(common::shows(&harness, "Touch, keyboard and mouse"));
}

#[test]
fn a_swipe_up_as_a_browser_sends_it_leaves_the_angle() {
    // A browser hands egui the press (`pointerdown`) a frame before the touch; the page says
    // beforehand that a finger made it.
    let mut harness = panel_harness();
    harness.run();
    let theta = harness.state().params.angles[1];
    let rail = theta_rail(&harness);
    let start = egui::pos2(rail.left() + 0.75 * rail.width(), rail.center().y);
    eulerlab::ui::touch::note_press(&harness.ctx, true);
    harness.event(Event::PointerMoved(start));
    harness.event(Event::PointerButton {
        pos: start,
        button: egui::PointerButton::Primary,
        pressed: true,
        modifiers: egui::Modifiers::NONE,
    });
    harness.step();
    assert_eq!(harness.state().params.angles[1], theta, "the press alone");
    swipe(&mut harness, start, egui::vec2(4.0, -150.0));
    harness.run();
    assert_eq!(harness.state().params.angles[1], theta, "the swipe");
}
