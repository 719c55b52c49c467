//! Keyboard only: Tab reaches every control of the panel (the free mode, a lesson step, each
//! kind of practice), top to bottom, and the focused one is operated with the keys: the
//! arrows move a focused slider and leave the angle shortcuts alone, Esc lets the focus go;
//! a button that turns off under the focus hands it on; the arrows never move a rotation an
//! exercise gives.

mod common;

use common::CONTROLS;
use egui::accesskit::{NodeId, Role};
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use eulerlab::lesson::Lesson;
use eulerlab::practice::Kind;
use eulerlab::scene::Params;
use eulerlab::ui::practice::PracticeState;
use eulerlab::ui::{PanelState, panel};

fn harness(state: PanelState) -> Harness<'static, PanelState> {
    let mut harness = Harness::builder()
        .with_context_setup(eulerlab::app::studio::set_up_style)
        .with_size(egui::vec2(520.0, 3000.0))
        .build_ui_state(
            |ui, state: &mut PanelState| {
                panel(state, ui);
                // The window's shortcuts, as the studio applies them after the panel.
                let _ = eulerlab::app::view_input::shortcuts(state, ui.ctx());
            },
            state,
        );
    harness.run();
    harness
}

/// The controls' AccessKit ids with their labels and places, in no order.
fn controls(harness: &Harness<'_, PanelState>) -> Vec<(NodeId, String, egui::Rect)> {
    CONTROLS
        .iter()
        .flat_map(|role| harness.query_all(By::new().role(*role)))
        .map(|n| {
            let label = n.accesskit_node().label().unwrap_or_default();
            (n.accesskit_node().locate().0, label, n.rect())
        })
        .collect()
}

/// The controls Tab visits, in the order it visits them, until it comes round again.
fn tab_walk(harness: &mut Harness<'_, PanelState>) -> Vec<NodeId> {
    let mut visited: Vec<NodeId> = Vec::new();
    for _ in 0..300 {
        harness.key_press(egui::Key::Tab);
        harness.run();
        let Some(id) = harness.ctx.memory(|m| m.focused()) else {
            continue;
        };
        let id = id.accesskit_id();
        if visited.first() == Some(&id) {
            break;
        }
        if !visited.contains(&id) {
            visited.push(id);
        }
    }
    visited
}

fn check_walk(state: PanelState, place: &str) {
    let mut harness = harness(state);
    let all = controls(&harness);
    assert!(all.len() >= 5, "{place}: {all:?}");
    let walk = tab_walk(&mut harness);
    let missed: Vec<&String> = all
        .iter()
        .filter(|(id, _, _)| !walk.contains(id))
        .map(|(_, label, _)| label)
        .collect();
    assert!(missed.is_empty(), "{place}: Tab never reaches {missed:?}");
    // Top to bottom: each control Tab reaches lies no higher than the one before, but for
    // the controls of one row.
    let places: Vec<(String, egui::Rect)> = walk
        .iter()
        .filter_map(|id| all.iter().find(|(c, _, _)| c == id))
        .map(|(_, label, rect)| (label.clone(), *rect))
        .collect();
    for pair in places.windows(2) {
        let ((a, ra), (b, rb)) = (&pair[0], &pair[1]);
        assert!(
            rb.top() >= ra.top() - 2.0 || rb.bottom() > ra.top() + 1.0,
            "{place}: Tab goes up from '{a}' ({ra:?}) to '{b}' ({rb:?})"
        );
    }
    println!("{place}: Tab reaches all {} controls in order", all.len());
}

#[test]
fn tab_reaches_every_control_of_the_free_panel_in_order() {
    check_walk(PanelState::default(), "free panel");
}

#[test]
fn tab_reaches_every_control_of_a_lesson_step_and_of_each_practice() {
    check_walk(
        PanelState::in_lesson(Lesson::built_in(), 2, Params::default()),
        "lesson step 3",
    );
    for &kind in Kind::ALL {
        check_walk(
            PanelState::practising(PracticeState::new(&[kind], 7)),
            kind.name(),
        );
    }
}

#[test]
fn a_focused_slider_takes_the_arrows_and_esc_lets_it_go() {
    let mut harness = harness(PanelState::default());
    let theta = harness.state().params.rotation;
    // Tab to the first slider.
    let mut on_slider = false;
    for _ in 0..40 {
        harness.key_press(egui::Key::Tab);
        harness.run();
        let focused = harness
            .ctx
            .memory(|m| m.focused())
            .map(|id| id.accesskit_id());
        on_slider = harness
            .query_all(By::new().role(Role::Slider))
            .any(|n| Some(n.accesskit_node().locate().0) == focused);
        if on_slider {
            break;
        }
    }
    assert!(on_slider, "Tab reaches a slider");
    let selected = harness.state().editor.selected;
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    assert_ne!(harness.state().params.rotation, theta, "the slider moved");
    assert_eq!(
        harness.state().editor.selected,
        selected,
        "the angle shortcuts left alone"
    );
    harness.key_press(egui::Key::Escape);
    harness.run();
    assert!(
        harness.ctx.memory(|m| m.focused()).is_none(),
        "Esc lets the focus go"
    );
}

#[test]
fn the_3d_view_s_tab_stop_is_named_and_shows_its_focus() {
    use eulerlab::app::view_input::{VIEW_CONTROLS, view_area_input};
    let mut harness = Harness::builder()
        .with_size(egui::vec2(400.0, 300.0))
        .build_ui_state(
            |ui, state: &mut PanelState| {
                let rect = ui.max_rect();
                view_area_input(state, ui, rect);
            },
            PanelState::default(),
        );
    harness.run();
    let view = harness.get_by_label(VIEW_CONTROLS);
    assert_eq!(view.accesskit_node().role(), Role::Canvas);
    let strokes = |harness: &Harness<'_, PanelState>| {
        harness
            .output()
            .shapes
            .iter()
            .filter(|s| matches!(s.shape, egui::Shape::Rect(ref r) if r.stroke.width >= 3.0))
            .count()
    };
    assert_eq!(strokes(&harness), 0, "no ring without the focus");
    harness.key_press(egui::Key::Tab);
    harness.run();
    assert!(
        harness.get_by_label(VIEW_CONTROLS).is_focused(),
        "Tab reaches the view"
    );
    assert_eq!(strokes(&harness), 1, "a ring shows it has the focus");
}

/// The label of the control with the focus, if one has it.
fn focused_label(harness: &Harness<'_, PanelState>) -> Option<String> {
    let id = harness.ctx.memory(|m| m.focused())?.accesskit_id();
    controls(harness)
        .into_iter()
        .find(|(node, _, _)| *node == id)
        .map(|(_, label, _)| label)
}

#[test]
fn a_button_that_turns_off_under_the_focus_hands_it_to_its_neighbour() {
    // The lesson's Next, pressed at the last step but one; then End from Previous's side.
    let lesson = Lesson::built_in();
    let last = lesson.len() - 1;
    let mut stepping = harness(PanelState::in_lesson(lesson, last - 1, Params::default()));
    stepping.get_by_label("Next ▶").focus();
    stepping.run();
    stepping.key_press(egui::Key::Enter);
    stepping.run();
    assert_eq!(stepping.state().step_index(), Some(last));
    assert_eq!(focused_label(&stepping).as_deref(), Some("◀ Previous"));
    stepping.key_press(egui::Key::Home);
    stepping.run();
    assert_eq!(stepping.state().step_index(), Some(0));
    assert_eq!(focused_label(&stepping).as_deref(), Some("Next ▶"));

    // Hint, pressed until the last hint is shown: the focus goes on to Reveal.
    let mut practice = harness(PanelState::practising(PracticeState::new(
        &[Kind::ReadMatrix],
        3,
    )));
    // The set's first exercise, which the panel shows.
    let hints = eulerlab::practice::exercise(&[Kind::ReadMatrix], 3, 0)
        .hints()
        .len();
    practice.get_by_label_contains("Hint (0 of").focus();
    practice.run();
    for _ in 0..hints {
        practice.key_press(egui::Key::Enter);
        practice.run();
    }
    assert_eq!(
        practice
            .state()
            .practice
            .as_ref()
            .unwrap()
            .session
            .hints_shown,
        hints
    );
    assert_eq!(focused_label(&practice).as_deref(), Some("Reveal"));
}

#[test]
fn the_arrows_leave_a_given_rotation_alone_and_move_the_students_own() {
    for (kind, moves) in [
        (Kind::ReadMatrix, false),
        (Kind::PredictQ, false),
        (Kind::FindAngles, true),
    ] {
        let mut practice = harness(PanelState::practising(PracticeState::new(&[kind], 3)));
        let before = practice.state().params.rotation;
        practice.key_press(egui::Key::ArrowRight);
        practice.run();
        let after = practice.state().params.rotation;
        let moved = eulerlab::math::max_abs_difference(&before, &after) > 1e-6;
        assert_eq!(
            moved, moves,
            "{kind:?}: the arrow moved the rotation: {moved}"
        );
    }
}
