//! Practice mode driven as a student drives it, through egui_kittest: an exercise solved with
//! the sliders, a wrong answer and its feedback, hints one at a time, a gimbal-lock target
//! accepted along its family, bad typed input, Reveal, and the score.

mod common;
use common::shows;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use eulerlab::practice::{Exercise, Kind};
use eulerlab::ui::practice::PracticeState;
use eulerlab::ui::{PanelState, panel};

fn harness(kind: Kind, seed: u64) -> Harness<'static, PanelState> {
    Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(520.0, 1400.0))
        .build_ui_state(
            |ui, state: &mut PanelState| panel(state, ui),
            PanelState::practising(PracticeState::new(&[kind], seed)),
        )
}

fn current(harness: &Harness<'_, PanelState>) -> Exercise {
    harness
        .state()
        .practice
        .as_ref()
        .unwrap()
        .session
        .current
        .clone()
}

/// Moves the practice on to its next exercise, as the Next button does.
fn skip(harness: &mut Harness<'_, PanelState>) {
    harness.get_by_label("Next").click();
    harness.run();
}

fn set_sliders(harness: &mut Harness<'_, PanelState>, degrees: [f64; 3]) {
    for (name, value) in ["φ", "θ", "ψ"].into_iter().zip(degrees) {
        harness
            .get_by_role_and_label(Role::Slider, name)
            .set_value_accesskit(value);
        harness.run();
    }
}

fn type_into(harness: &mut Harness<'_, PanelState>, field: &str, text: &str) {
    let node = harness.get_by_role_and_label(Role::TextInput, field);
    node.focus();
    node.type_text(text);
    harness.run();
}

#[test]
fn find_the_angles_is_solved_with_the_sliders_and_scored() {
    let mut harness = harness(Kind::FindAngles, 11);
    let Exercise::FindAngles { angles, .. } = current(&harness) else {
        panic!()
    };
    assert!(shows(
        &harness,
        "until the frame n, o, a lies on the faint target frame"
    ));
    assert!(
        harness.state().shown().ghost.is_some(),
        "the target is drawn as a ghost"
    );
    harness.run();
    assert!(
        shows(&harness, "apart (the angle of the one turn"),
        "live feedback from the start"
    );
    let deg = angles.map(f64::to_degrees);
    set_sliders(&mut harness, [deg[0] + 15.0, deg[1], deg[2]]);
    assert!(!harness.state().practice.as_ref().unwrap().session.solved);
    set_sliders(&mut harness, deg);
    assert!(shows(&harness, "Solved: the frames agree"), "solved");
    assert!(shows(&harness, "Score: 1 solved of 1 (0 hints)"));
    skip(&mut harness);
    assert!(shows(&harness, "no. 2"));
    assert!(shows(&harness, "Score: 1 solved of 2 (0 hints)"));
}

#[test]
fn a_gimbal_lock_target_is_accepted_along_its_family() {
    let mut harness = harness(Kind::FindAngles, 11);
    for _ in 0..eulerlab::practice::FIRST_DEGENERATE {
        skip(&mut harness);
    }
    let Exercise::FindAngles {
        angles,
        construction,
        degenerate,
        ..
    } = current(&harness)
    else {
        panic!()
    };
    assert!(
        degenerate.is_some(),
        "the third exercise is degenerate on purpose"
    );
    let deg = angles.map(f64::to_degrees);
    // Either φ + δ with ψ − δ or with ψ + δ keeps the frame; try both, as a student might.
    let mut solved_along = false;
    for sign in [-1.0, 1.0] {
        let phi = (deg[0] + 40.0).rem_euclid(360.0);
        let psi = (deg[2] + sign * 40.0).rem_euclid(360.0);
        set_sliders(&mut harness, [phi, deg[1], psi]);
        if harness.state().practice.as_ref().unwrap().session.solved {
            solved_along = true;
            break;
        }
    }
    assert!(solved_along, "{construction:?} {deg:?}");
    assert!(
        shows(&harness, "The target is at gimbal lock"),
        "the feedback says why"
    );
    assert!(shows(&harness, "is fixed, and every φ, ψ with that"));
}

#[test]
fn a_wrong_matrix_reading_gets_feedback_and_hints_come_one_at_a_time() {
    let mut harness = harness(Kind::ReadMatrix, 5);
    let aa = eulerlab::math::AxisAngle::from_matrix(&current(&harness).rotation());
    let theta = aa.angle.to_degrees();
    type_into(&mut harness, "θₖ", &format!("{}", (theta + 20.0).round()));
    type_into(&mut harness, "k", "1, 0, 0");
    harness.get_by_label("Check").click();
    harness.run();
    assert!(shows(&harness, "is too large"), "wrong θₖ");
    assert!(!shows(&harness, "Hint 1:"));
    harness.get_by_label("Hint (0 of 2)").click();
    harness.run();
    assert!(shows(&harness, "Hint 1: The trace gives the angle"));
    assert!(!shows(&harness, "Hint 2:"));
    harness.get_by_label("Hint (1 of 2)").click();
    harness.run();
    assert!(shows(&harness, "Hint 2:"));
    assert!(shows(&harness, "(2 hints)"));
    // Now the right answer.
    let state = harness.state_mut().practice.as_mut().unwrap();
    state.angle_text = format!("{theta}");
    state.axis_text = aa.axis.to_array().map(|v| v.to_string()).join(", ");
    harness.run();
    harness.get_by_label("Check").click();
    harness.run();
    assert!(shows(&harness, "Solved: θₖ and k are right."));
}

#[test]
fn bad_typed_input_names_the_field_and_reveal_gives_the_answer() {
    let mut harness = harness(Kind::PredictQ, 2);
    type_into(&mut harness, "Q", "0.5, north, 1");
    harness.get_by_label("Check").click();
    harness.run();
    assert!(shows(&harness, "Q: 'north' is not a number"));
    assert!(
        !harness
            .state()
            .shown()
            .show
            .contains(eulerlab::scene::Element::Q),
        "Q hidden"
    );
    harness.get_by_label("Reveal").click();
    harness.run();
    assert!(shows(&harness, "Answer: Q = ("));
    assert!(
        harness
            .state()
            .shown()
            .show
            .contains(eulerlab::scene::Element::Q),
        "Q shown"
    );
    let mut harness = harness_read_matrix_bad();
    assert!(shows(&harness, "θₖ: expected 1 number ("));
    harness.run();
}

fn harness_read_matrix_bad() -> Harness<'static, PanelState> {
    let mut harness = harness(Kind::ReadMatrix, 5);
    type_into(&mut harness, "θₖ", "1, 2");
    harness.get_by_label("Check").click();
    harness.run();
    harness
}

/// Every text the panel shows now, and the captions of the figure it draws.
fn everything_read(harness: &Harness<'_, PanelState>) -> Vec<String> {
    use egui_kittest::kittest::NodeT;
    let mut texts: Vec<String> = harness
        .query_all_by_label_contains("")
        .filter_map(|node| {
            let node = node.accesskit_node();
            node.value().or(node.label())
        })
        .collect();
    let scene = eulerlab::scene::build_scene(&harness.state().shown(), 4.0 / 3.0);
    texts.extend(scene.notes.iter().cloned());
    texts.extend(scene.labels.iter().map(|l| l.text.clone()));
    texts
}

#[test]
fn read_the_matrix_and_predict_q_state_nothing_of_the_answer_until_solved() {
    use eulerlab::math::AxisAngle;
    use eulerlab::scene::AnimationKind;
    use eulerlab::shown::{degrees_label, fixed};
    for kind in [Kind::ReadMatrix, Kind::PredictQ] {
        for seed in [1, 2024] {
            let mut harness = harness(kind, seed);
            // A student who plays every story and opens every section first.
            harness
                .state_mut()
                .animation
                .play(&AnimationKind::ALL, true);
            harness
                .state_mut()
                .params
                .show
                .set(eulerlab::scene::Element::Interpolation, true);
            harness.run();
            let e = current(&harness);
            let answer: Vec<String> = match &e {
                Exercise::ReadMatrix { matrix, .. } => {
                    let aa = AxisAngle::from_matrix(matrix);
                    vec![
                        degrees_label(aa.angle),
                        format!("{:.2}°", aa.angle.to_degrees()),
                        format!("({}, {}", fixed(aa.axis.x, 2), fixed(aa.axis.y, 2)),
                    ]
                }
                _ => {
                    let q = e.rotation().z_axis;
                    vec![format!("({}, {}", fixed(q.x, 2), fixed(q.y, 2))]
                }
            };
            let texts = everything_read(&harness);
            for digits in &answer {
                let digits = eulerlab::shown::true_minus(digits);
                let said = texts.iter().find(|t| t.contains(&digits));
                assert!(said.is_none(), "{kind:?} seed {seed}: {digits} in {said:?}");
            }
            assert!(
                harness.state().shown().animation.is_none(),
                "no story plays"
            );
            // Once revealed, they come back.
            harness.get_by_label("Reveal").click();
            harness.run();
            assert!(
                shows(&harness, "Animation"),
                "{kind:?}: the animation section is back"
            );
        }
    }
}

#[test]
fn the_typed_fields_examples_fit_their_fields() {
    use eulerlab::ui::practice::{FIELD_WIDTH, angle_example};
    let harness = harness(Kind::ReadMatrix, 1);
    for unit in [
        eulerlab::shown::AngleUnit::Degrees,
        eulerlab::shown::AngleUnit::Radians,
    ] {
        let example = angle_example(unit);
        let font = egui::TextStyle::Body.resolve(&harness.ctx.style_of(egui::Theme::Light));
        let width = harness.ctx.fonts_mut(|f| {
            f.layout_no_wrap(example.to_string(), font, egui::Color32::BLACK)
                .size()
                .x
        });
        // The field's inner margin is 4 points a side.
        assert!(
            width <= FIELD_WIDTH - 8.0,
            "{example}: {width} of {FIELD_WIDTH}"
        );
    }
}

#[test]
fn find_the_angles_gives_the_target_in_numbers_too() {
    let mut harness = harness(Kind::FindAngles, 11);
    let Exercise::FindAngles { target, .. } = current(&harness) else {
        panic!()
    };
    harness
        .get_by_label_contains("The target in numbers")
        .click();
    harness.run();
    // Each entry of the target's matrix, as printed, is in the tree.
    for column in [target.x_axis, target.y_axis, target.z_axis] {
        for v in column.to_array() {
            let text = eulerlab::shown::fixed(v, 4);
            assert!(shows(&harness, text.trim_start_matches('-')), "{text}");
        }
    }
}

#[test]
fn a_field_with_bad_input_is_marked_invalid_with_its_error() {
    use egui_kittest::kittest::NodeT;
    let mut harness = harness(Kind::PredictQ, 1);
    type_into(&mut harness, "Q", "1, two, 3");
    harness.get_by_label("Check").click();
    harness.run();
    let field = harness.get_by_role_and_label(Role::TextInput, "Q");
    let node = field.accesskit_node();
    assert_eq!(node.data().invalid(), Some(egui::accesskit::Invalid::True));
    assert!(
        node.description().is_some_and(|d| d.contains("two")),
        "{:?}",
        node.description()
    );
}

#[test]
fn the_focus_stays_where_the_student_is_after_return_check_and_next() {
    let mut harness = harness(Kind::PredictQ, 1);
    // Return in the field checks the answer and keeps the focus there.
    type_into(&mut harness, "Q", "0, 0, 1");
    harness.key_press(egui::Key::Enter);
    harness.run();
    assert!(
        harness
            .state()
            .practice
            .as_ref()
            .unwrap()
            .session
            .feedback
            .is_some(),
        "Return checked it"
    );
    assert!(
        harness
            .get_by_role_and_label(Role::TextInput, "Q")
            .is_focused(),
        "the focus stays in the field"
    );
    // Check and Next pressed from the keyboard keep the focus, though the texts around
    // them change (the feedback, the next exercise's prompt).
    for button in ["Check", "Next", "Next"] {
        harness.get_by_label(button).focus();
        harness.run();
        harness.key_press(egui::Key::Enter);
        harness.run();
        harness.run();
        assert!(
            harness.get_by_label(button).is_focused(),
            "{button} keeps the focus"
        );
    }
    assert_eq!(harness.state().practice.as_ref().unwrap().session.index, 2);
}
