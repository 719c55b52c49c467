//! What a screen reader is told of the panel: every control the panel draws, in the free
//! mode, every lesson step and every kind of practice, has a role and a non-empty name
//! (egui's AccessKit tree, read through egui_kittest), the sliders carry their values with
//! their units, a matrix is a table (its columns headed n, o, a where they are a frame's),
//! the mode's and the step's titles are headings, and a formula is one text.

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
    // Where AT-SPI drops those (AccessKit's Linux adapter keeps neither a combo box's value
    // nor a section's expanded state), the choice is the description too, and the state the
    // toggle button's pressed state.
    let combos: Vec<_> = harness
        .query_all(By::new().role(Role::ComboBox))
        .map(|n| n.accesskit_node())
        .map(|n| (n.value(), n.description()))
        .collect();
    assert!(combos.len() >= 2, "{combos:?}");
    assert!(
        combos.iter().all(|(v, d)| v.is_some() && v == d),
        "{combos:?}"
    );
    let states: Vec<_> = harness
        .query_all(By::new().role(Role::DisclosureTriangle))
        .map(|n| n.accesskit_node().data().clone())
        .map(|n| (n.is_expanded(), n.toggled()))
        .collect();
    let toggled = |open: bool| {
        Some(if open {
            egui::accesskit::Toggled::True
        } else {
            egui::accesskit::Toggled::False
        })
    };
    assert!(states.len() >= 8, "{states:?}");
    assert!(
        states
            .iter()
            .all(|(open, t)| *t == toggled(open.unwrap_or(false))),
        "{states:?}"
    );
    assert!(states.iter().any(|(open, _)| *open == Some(true)));
}

/// The node of `role` named `name` (its label, or a label's text).
fn named<'t>(
    harness: &'t Harness<'_, PanelState>,
    role: Role,
    name: &str,
) -> egui_kittest::Node<'t> {
    harness
        .query_all(By::new().role(role))
        .find(|n| {
            let node = n.accesskit_node();
            node.label().or(node.value()).as_deref() == Some(name)
        })
        .unwrap_or_else(|| panic!("no {role:?} named {name}"))
}

/// A table's rows as a screen reader walks them: each row's cells, with their roles.
fn table_rows(table: &egui_kittest::Node<'_>) -> Vec<Vec<(Role, String)>> {
    table
        .accesskit_node()
        .children()
        .filter(|row| row.role() == Role::Row)
        .map(|row| {
            row.children()
                .map(|cell| (cell.role(), cell.label().unwrap_or_default()))
                .collect()
        })
        .collect()
}

#[test]
fn r_is_a_table_headed_by_n_o_a_and_the_titles_are_headings() {
    use eulerlab::shown::{fixed, true_minus};
    let free = harness(PanelState::default());
    let heading = named(&free, Role::Heading, "Rotation");
    assert_eq!(heading.accesskit_node().level(), Some(1));

    let rows = table_rows(&named(&free, Role::Table, "R"));
    assert_eq!(rows.len(), 4, "a header row and three rows: {rows:?}");
    let headers: Vec<(Role, String)> = ["n", "o", "a"]
        .map(|h| (Role::ColumnHeader, h.to_string()))
        .into();
    assert_eq!(rows[0], headers);
    let r = free.state().params.rotation;
    for (i, row) in rows[1..].iter().enumerate() {
        let expected: Vec<(Role, String)> = (0..3)
            .map(|j| (Role::Cell, true_minus(&fixed(r.col(j)[i], 4))))
            .collect();
        assert_eq!(*row, expected, "row {}", i + 1);
    }
    // A matrix that is not a rotation's frame has no column headers.
    let plain = table_rows(&named(&free, Role::Table, "T"));
    assert_eq!(plain.len(), 3);
    assert!(plain.iter().flatten().all(|(role, _)| *role == Role::Cell));

    // A lesson step's title is a heading below the lesson's; its formula is one text.
    let lesson = Lesson::built_in();
    for index in [0, 6] {
        let step_panel = harness(state_at(&lesson, index));
        let step = &lesson.steps[index];
        let title = named(&step_panel, Role::Heading, &step.title);
        assert_eq!(title.accesskit_node().level(), Some(2));
        let parts = eulerlab::ui::lesson::formula_parts(&step.formula);
        let whole = parts.join(" ");
        let formula = named(&step_panel, Role::Label, &whole);
        assert_eq!(formula.accesskit_node().children().count(), 0);
        for part in parts.iter().filter(|p| **p != whole) {
            assert!(
                step_panel.query_all(By::new().role(Role::Label)).all(|n| n
                    .accesskit_node()
                    .value()
                    .as_deref()
                    != Some(*part)),
                "step {}: the part '{part}' is read only as part of the formula",
                index + 1
            );
        }
    }
    // Practice's heading, and the target of find the angles as a table headed nₜ, oₜ, aₜ.
    let state = PanelState::practising(PracticeState::new(&[Kind::FindAngles], 7));
    let mut practice = harness(state);
    assert!(practice.query_all(By::new().role(Role::Heading)).any(|n| {
        n.accesskit_node()
            .label()
            .unwrap_or_default()
            .starts_with("Practice: ")
    }));
    practice
        .get_by_label_contains("The target in numbers")
        .click();
    practice.run();
    let rows = table_rows(&named(&practice, Role::Table, "R_target"));
    assert_eq!(
        rows[0].iter().map(|(_, h)| h.as_str()).collect::<Vec<_>>(),
        ["nₜ", "oₜ", "aₜ"]
    );
}

#[test]
fn an_explanation_shows_to_the_keyboard_and_is_the_description() {
    let mut harness = harness(PanelState::default());
    let label = "Reduced motion: nothing plays by itself";
    let explanation = "Space plays the story; , and . step it by a twelfth";
    let check = harness.get_by_role_and_label(Role::CheckBox, label);
    assert_eq!(
        check.accesskit_node().description().as_deref(),
        Some(explanation)
    );
    assert!(
        !common::shows(&harness, explanation),
        "not before the focus"
    );
    check.focus();
    harness.run();
    assert!(
        common::shows(&harness, explanation),
        "shown while the check box has the focus, as to a hovering pointer"
    );
}
