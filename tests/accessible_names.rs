//! What a screen reader is told of the panel: every control the panel draws, in the free
//! mode, every lesson step and every kind of practice, has a role and a non-empty name
//! (egui's AccessKit tree, read through egui_kittest), and the sliders carry their values with
//! their units.

mod common;

use common::CONTROLS;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{By, NodeT, Queryable};
use eulerlab::lesson::Lesson;
use eulerlab::practice::Kind;
use eulerlab::scene::Params;
use eulerlab::ui::practice::PracticeState;
use eulerlab::ui::{PanelState, panel};

fn harness(state: PanelState) -> Harness<'static, PanelState> {
    let mut harness = Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(520.0, 3000.0))
        .build_ui_state(|ui, state: &mut PanelState| panel(state, ui), state);
    harness.run();
    harness
}

/// Every control's role and name, failing on a control without a name.
fn controls(harness: &Harness<'_, PanelState>, place: &str) -> Vec<(Role, String, Option<String>)> {
    let mut seen = Vec::new();
    for role in CONTROLS {
        for node in harness.query_all(By::new().role(role)) {
            let node = node.accesskit_node();
            let name = node.label().unwrap_or_default();
            assert!(
                !name.trim().is_empty(),
                "{place}: a {role:?} without a name"
            );
            seen.push((role, name, node.value()));
        }
    }
    seen
}

#[test]
fn every_control_of_the_free_panel_has_a_name_and_the_sliders_their_values() {
    let seen = controls(&harness(PanelState::default()), "free panel");
    assert!(seen.len() >= 15, "{seen:?}");
    for angle in ["φ", "θ", "ψ"] {
        assert!(
            seen.iter()
                .any(|(role, name, value)| *role == Role::SpinButton
                    && name == angle
                    && value.as_deref().is_some_and(|v| v.ends_with('°'))),
            "{angle} with its value in degrees: {seen:?}"
        );
    }
}

fn state_at(lesson: &Lesson, index: usize) -> PanelState {
    PanelState::in_lesson(lesson.clone(), index, Params::default())
}

#[test]
fn every_control_of_every_lesson_step_has_a_name() {
    let lesson = Lesson::built_in();
    for index in 0..lesson.len() {
        let state = PanelState::in_lesson(lesson.clone(), index, Params::default());
        let seen = controls(&harness(state), &format!("lesson step {}", index + 1));
        let title = &lesson.steps[index].title;
        let said = format!("step {} of {}: {title}", index + 1, lesson.len());
        assert!(
            common::shows(&harness(state_at(&lesson, index)), &said),
            "the step read out as '{said}'"
        );
        for button in ["◀ Previous", "Next ▶"] {
            assert!(
                seen.iter().any(|(_, name, _)| name == button),
                "step {}: {button}",
                index + 1
            );
        }
    }
}

#[test]
fn every_control_of_every_kind_of_practice_has_a_name() {
    for &kind in Kind::ALL {
        let state = PanelState::practising(PracticeState::new(&[kind], 7));
        let seen = controls(&harness(state), kind.name());
        for button in ["Reveal", "Next"] {
            assert!(
                seen.iter().any(|(_, name, _)| name == button),
                "{kind:?}: {button}"
            );
        }
        assert!(
            seen.iter().any(|(_, name, _)| name.starts_with("Hint")),
            "{kind:?}: the hint button"
        );
    }
}

#[test]
fn sliders_say_their_value_with_its_unit_combo_boxes_their_choice_sections_their_state() {
    let harness = harness(PanelState::default());
    let value_of = |role: Role, name: &str| {
        harness
            .query_all(By::new().role(role))
            .map(|n| n.accesskit_node())
            .find(|n| n.label().as_deref() == Some(name))
            .and_then(|n| n.value())
    };
    // The θ slider says "45.00°", not 45 (nor 44.99999999999999).
    assert_eq!(value_of(Role::Slider, "θ").as_deref(), Some("45.00°"));
    // The animation's time slider says seconds.
    let time = value_of(Role::Slider, "time").unwrap_or_default();
    assert!(time.ends_with(" s of 6.00 s"), "{time}");
    // The rotation's input says which it is.
    assert_eq!(
        value_of(Role::ComboBox, "input").as_deref(),
        Some("ZYZ Euler angles")
    );
    // A section says whether it is open.
    let sections: Vec<_> = harness
        .query_all(By::new().label_contains("From A to B"))
        .map(|n| n.accesskit_node().data().is_expanded())
        .collect();
    assert!(sections.contains(&Some(false)), "{sections:?}");
}
