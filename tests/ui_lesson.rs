//! Lesson mode driven as a teacher and a student drive it, through egui_kittest: every step's
//! content and scene, the navigation buttons and keys (a clicker's PageDown / PageUp, Right /
//! Left, Home / End; past the last step it stays there), a rotation changed inside a step,
//! and the student's own rotation coming back after a step with its own.

mod common;
use common::shows;
use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use eulerlab::lesson::Lesson;
use eulerlab::scene::{AnimationKind, Element, Params};
use eulerlab::ui::PanelState;

/// The panel and the window's key handling, as the window runs them.
fn harness(index: usize) -> Harness<'static, PanelState> {
    Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(520.0, 1600.0))
        .build_ui_state(
            |ui, state: &mut PanelState| {
                let ctx = ui.ctx().clone();
                eulerlab::app::view_input::shortcuts(state, &ctx);
                eulerlab::ui::panel(state, ui);
            },
            PanelState::in_lesson(Lesson::built_in(), index, Params::default()),
        )
}

#[test]
fn every_step_shows_its_content_and_sets_its_scene() {
    let lesson = Lesson::built_in();
    for (i, step) in lesson.steps.iter().enumerate() {
        let harness = harness(i);
        assert!(
            shows(&harness, &format!("step {} of {}: ", i + 1, lesson.len())),
            "step {}",
            i + 1
        );
        assert!(shows(&harness, &step.title), "{}", step.title);
        // The formula in its parts, each whole (never broken inside an expression).
        for part in eulerlab::ui::lesson::formula_parts(&step.formula) {
            assert!(shows(&harness, part), "{part}");
        }
        let first_words: String = step.text.chars().take(30).collect();
        assert!(shows(&harness, &first_words), "{first_words}");
        let state = harness.state();
        // The step's elements, and its body where it has one.
        let mut shown = step.show;
        if step.body.is_some() {
            shown.set(eulerlab::scene::Element::Body, true);
        }
        assert_eq!(state.params.show, shown, "{}", step.title);
        assert_eq!(state.params.camera.azimuth_deg, step.view.0);
        assert_eq!(state.params.camera.elevation_deg, step.view.1);
        match step.animate {
            Some(kind) => {
                assert!(
                    state.animation.playing && state.animation.kind == kind,
                    "{}",
                    step.title
                )
            }
            None => assert!(!state.animation.active, "{}", step.title),
        }
        if let Some(r) = step.rotation {
            assert!(eulerlab::math::max_abs_difference(&state.params.rotation, &r) < 1e-12);
        }
    }
    // The live numbers of the first step follow the frame on screen: N itself as the
    // construction starts, and Q for the lecture's example once it has finished.
    let mut first = harness(0);
    assert!(shows(&first, "Q = Rz(φ) Ry(θ) N = (0.000, 0.000, 1.000)"));
    first
        .state_mut()
        .animation
        .advance(eulerlab::ui::animation::RUN_SECONDS * 2.0);
    first.run();
    assert!(shows(&first, "Q = Rz(φ) Ry(θ) N = (0.612, 0.354, 0.707)"));
    let index = |title: &str| {
        lesson
            .steps
            .iter()
            .position(|s| s.title.starts_with(title))
            .unwrap()
    };
    // The Tait–Bryan step says the lecture's range cannot reach its rotation.
    let zyx = index("Tait–Bryan");
    assert!(shows(&harness(zyx), "does not reach this rotation"));
    assert!(shows(&harness(zyx), "yaw φ = 0.00°, pitch θ ="));
    assert_eq!(
        harness(zyx).state().shown().construction,
        eulerlab::scene::Construction::Zyx
    );
    let gimbal = index("Gimbal lock");
    assert_eq!(
        gimbal,
        index("Getting the angles back") + 1,
        "right after ZYZ"
    );
    assert!(
        harness(gimbal)
            .state()
            .shown()
            .show
            .contains(Element::Gimbal)
    );
    assert_eq!(
        harness(gimbal).state().animation.kind,
        AnimationKind::GimbalLock
    );
}

#[test]
fn clicker_keys_and_buttons_walk_the_steps_and_stop_at_the_ends() {
    let mut harness = harness(0);
    let step = |h: &Harness<'_, PanelState>| h.state().step_index().unwrap();
    harness.key_press(egui::Key::PageDown);
    harness.run();
    assert_eq!(step(&harness), 1);
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    assert_eq!(step(&harness), 2);
    harness.key_press(egui::Key::PageUp);
    harness.run();
    assert_eq!(step(&harness), 1);
    harness.key_press(egui::Key::ArrowLeft);
    harness.run();
    assert_eq!(step(&harness), 0);
    harness.key_press(egui::Key::PageUp);
    harness.run();
    assert_eq!(step(&harness), 0, "before the first step it stays");
    harness.key_press(egui::Key::End);
    harness.run();
    let last = Lesson::built_in().len() - 1;
    assert_eq!(step(&harness), last);
    harness.key_press(egui::Key::PageDown);
    harness.run();
    assert_eq!(step(&harness), last, "past the last step it stays");
    assert!(shows(&harness, &format!("step {0} of {0}: ", last + 1)));
    harness.key_press(egui::Key::Home);
    harness.run();
    assert_eq!(step(&harness), 0);
    harness.get_by_label("Next ▶").click();
    harness.run();
    assert_eq!(step(&harness), 1);
    harness.get_by_label("◀ Previous").click();
    harness.run();
    assert_eq!(step(&harness), 0);
}

#[test]
fn the_rotation_changes_inside_a_step_and_comes_back_after_a_special_one() {
    // Step 7 (getting the angles back) shows the student's own rotation.
    let mut harness = harness(6);
    harness
        .get_by_role_and_label(Role::Slider, "θ")
        .set_value_accesskit(70.0);
    harness.run();
    assert!(shows(&harness, "θ = 70.00°"), "the live numbers follow");
    let own = harness.state().params.rotation;
    // Steps 8 and 9 have their own rotations (the lecture's example, Ry(−30°)); step 10 has
    // none, so the student's comes back.
    harness.key_press(egui::Key::PageDown);
    harness.run();
    assert!(eulerlab::math::max_abs_difference(&harness.state().params.rotation, &own) > 0.1);
    harness.key_press(egui::Key::PageDown);
    harness.run();
    assert!(eulerlab::math::max_abs_difference(&harness.state().params.rotation, &own) > 0.1);
    harness.key_press(egui::Key::PageDown);
    harness.run();
    assert_eq!(harness.state().step_index(), Some(9));
    assert!(eulerlab::math::max_abs_difference(&harness.state().params.rotation, &own) < 1e-12);
}

#[test]
fn presenter_mode_scales_up_goes_dark_and_f9_hides_the_panel() {
    use eulerlab::ui::lesson::LESSON_TEXT_SIZE;
    let mut harness = harness(0);
    harness.key_press(egui::Key::P);
    harness.run();
    let presenter = harness.state().presenter.clone();
    assert!(presenter.on && presenter.fullscreen);
    assert!(
        LESSON_TEXT_SIZE * presenter.ui_scale >= 24.0,
        "lesson text at least 24 px at the presenter's scale"
    );
    assert_eq!(
        harness.state().params.background,
        eulerlab::scene::Background::Dark,
        "the high-contrast choice"
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Equals);
    harness.run();
    assert!(
        harness.state().presenter.ui_scale > presenter.ui_scale,
        "Ctrl+= larger"
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Minus);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Minus);
    harness.run();
    assert!(
        harness.state().presenter.ui_scale < presenter.ui_scale,
        "Ctrl+− smaller"
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Num0);
    harness.run();
    assert_eq!(
        harness.state().presenter.ui_scale,
        presenter.ui_scale,
        "Ctrl+0 back"
    );
    // The scale stays as the steps change (kept for the session).
    harness.key_press(egui::Key::PageDown);
    harness.run();
    assert_eq!(harness.state().presenter.ui_scale, presenter.ui_scale);
    harness.key_press(egui::Key::F9);
    harness.run();
    assert!(harness.state().presenter.panel_hidden, "F9 hides the panel");
    harness.key_press(egui::Key::F11);
    harness.run();
    assert!(
        !harness.state().presenter.fullscreen,
        "F11 leaves full screen"
    );
    harness.key_press(egui::Key::P);
    harness.run();
    let state = harness.state();
    assert!(!state.presenter.on && !state.presenter.panel_hidden);
    assert_eq!(state.presenter.ui_scale, 1.0);
    assert_eq!(state.params.background, eulerlab::scene::Background::White);
}

#[test]
fn matrices_in_the_lesson_are_grids_not_wrapped_text() {
    // Step 4 (ZYZ) shows T, step 10 (Euler's theorem) shows C, each as a 3×3 grid of numbers
    // as the free panel sets R.
    for (index, name) in [(3, "T ="), (9, "C =")] {
        let mut harness = harness(index);
        harness.state_mut().animation = eulerlab::ui::AnimationState::default();
        harness.run();
        assert!(shows(&harness, name), "{name}");
        assert!(
            !shows(&harness, &format!("{} [", name)),
            "{name}: not a line of text"
        );
        // Nine entries of four decimals, each a label of its own.
        let entry = |label: &str| {
            let label = label.trim();
            label.chars().count() <= 8 && label.split('.').nth(1).is_some_and(|d| d.len() == 4)
        };
        let entries = harness
            .query_all_by_label_contains(".")
            .filter(|n| {
                use egui_kittest::kittest::NodeT;
                let node = n.accesskit_node();
                [node.label(), node.value()]
                    .into_iter()
                    .flatten()
                    .any(|l| entry(&l))
            })
            .count();
        assert!(entries >= 9, "{name}: {entries} entries");
    }
}

#[test]
fn with_reduced_motion_a_step_s_animation_waits_and_keys_step_it() {
    let mut harness = harness(0);
    assert!(
        harness.state().animation.playing,
        "step 1's construction plays by itself"
    );
    harness.state_mut().animation.set_reduced_motion(true);
    harness.run();
    assert!(
        !harness.state().animation.playing,
        "held once reduced motion is asked for"
    );
    // The next step with a story (step 6, both readings) does not start it either.
    for _ in 0..5 {
        harness.key_press(egui::Key::PageDown);
        harness.run();
    }
    let animation = &harness.state().animation;
    assert_eq!(animation.kind, AnimationKind::Readings);
    assert!(
        !animation.playing && !animation.active,
        "waits for Space or a step"
    );
    harness.key_press(egui::Key::Period);
    harness.run();
    let animation = &harness.state().animation;
    assert!(animation.active && !animation.playing);
    assert!(
        (animation.t - eulerlab::ui::animation::STEP).abs() < 1e-12,
        "{}",
        animation.t
    );
    harness.key_press(egui::Key::R);
    harness.run();
    assert!(
        harness.state().animation.reduced_motion,
        "reset keeps the setting"
    );
    harness.key_press(egui::Key::Space);
    harness.run();
    assert!(harness.state().animation.playing, "Space plays it");
}
