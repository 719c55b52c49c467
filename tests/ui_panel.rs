//! The panel driven as a person drives it, through egui_kittest (no GPU, no window): moving a
//! slider changes the rotation and the readouts, a bad matrix shows its message and keeps
//! the rotation, switching modes keeps the rotation, and gimbal lock is announced at θ = 0.

mod common;
use common::shows;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use eulerlab::math::max_abs_difference;
use eulerlab::ui::{InputMode, PanelState, panel};

/// Whether some widget shows text containing `text` (a label and its text run may both).
fn harness() -> Harness<'static, PanelState> {
    harness_of(eulerlab::scene::Params::default())
}

/// The panel opened on `params`.
fn harness_of(params: eulerlab::scene::Params) -> Harness<'static, PanelState> {
    Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(520.0, 1400.0))
        .build_ui_state(
            |ui, state: &mut PanelState| panel(state, ui),
            PanelState::new(params),
        )
}

/// Opens (or closes) the panel's Euler's theorem section, as a click on its header does.
fn toggle_euler_theorem(harness: &mut Harness<'_, PanelState>) {
    harness
        .get_by_label(eulerlab::ui::EULER_THEOREM_SECTION)
        .click();
    // Two frames: the click, then the section drawn open (or closed).
    harness.run();
}

#[test]
fn moving_a_slider_changes_the_rotation_and_the_readouts() {
    let mut harness = harness();
    toggle_euler_theorem(&mut harness);
    let before = harness.state().params.rotation;
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "θ")
        .set_value_accesskit(10.0);
    harness.run();
    let state = harness.state();
    assert!((state.params.angles[1].to_degrees() - 10.0).abs() < 1e-9);
    assert!(max_abs_difference(&state.params.rotation, &before) > 0.1);
    assert!(
        shows(&harness, "ZYZ: φ = 30.00°, θ = 10.00°, ψ = 60.00°"),
        "ZYZ: φ = 30.00°, θ = 10.00°, ψ = 60.00°"
    );
    assert!(
        shows(&harness, "cos θₖ = (tr X − 1)/2"),
        "cos θₖ = (tr X − 1)/2"
    );
    assert!(
        shows(&harness, "Left / Right nudge θ by 1°"),
        "which angle the arrow keys nudge"
    );
}

#[test]
fn gimbal_lock_is_announced_at_theta_zero() {
    let mut harness = harness();
    assert!(!shows(&harness, "Gimbal lock"));
    harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "θ")
        .set_value_accesskit(0.0);
    harness.run();
    assert!(
        shows(
            &harness,
            "Gimbal lock at θ = 0.00°: only φ + ψ = 90.00° is fixed"
        ),
        "Gimbal lock at θ = 0.00°: only φ + ψ = 90.00° is fixed"
    );
    assert!(
        shows(&harness, "Here Q = ±N"),
        "the isotropy step notes it too"
    );
}

#[test]
fn an_exact_zero_difference_reads_0_not_0_0e0() {
    // At the identity T = I = Rz(0) exactly, and C Rz(θₖ) Cᵀ = X = I exactly.
    let identity =
        eulerlab::scene::Params::from_angles(eulerlab::scene::Construction::Zyz, [0.0; 3]);
    let mut harness = harness_of(identity);
    toggle_euler_theorem(&mut harness);
    assert!(shows(&harness, "max |T − Rz(ψ)| = 0"));
    assert!(shows(&harness, "max |C Rz(θₖ) Cᵀ − X| = 0"));
    assert!(!shows(&harness, "0.0e0"), "an exact zero in e-notation");
    // A difference that rounding leaves is still shown as one.
    let mut harness = self::harness();
    toggle_euler_theorem(&mut harness);
    assert!(!shows(&harness, "0.0e0"));
}

#[test]
fn a_bad_matrix_shows_its_message_and_keeps_the_rotation() {
    let mut harness = harness();
    let before = harness.state().params.rotation;
    {
        let state = harness.state_mut();
        let mut params = state.params;
        state.editor.set_mode(InputMode::Matrix, &mut params);
        state.params = params;
    }
    harness.run();
    let field = harness.get_by_role(egui::accesskit::Role::MultilineTextInput);
    field.focus();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness
        .get_by_role(egui::accesskit::Role::MultilineTextInput)
        .type_text("1 0 0; 0 1 0; 0 0 -1");
    harness.run();
    assert!(shows(&harness, "reflection"), "reflection");
    assert_eq!(harness.state().params.rotation, before);

    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness
        .get_by_role(egui::accesskit::Role::MultilineTextInput)
        .type_text("0 -1 0; 1 0 0; 0 0 1");
    harness.run();
    assert!(!shows(&harness, "reflection"));
    let r = harness.state().params.rotation;
    assert!((r.x_axis.y - 1.0).abs() < 1e-12, "Rz(90°) typed: {r:?}");
}

#[test]
fn switching_modes_in_the_panel_keeps_the_rotation() {
    let mut harness = harness();
    let before = harness.state().params.rotation;
    for title in [
        "Axis and angle",
        "ZYX Tait–Bryan angles",
        "Any of the 24 conventions",
        "Matrix",
        "ZYZ Euler angles",
    ] {
        harness
            .get_by_role_and_label(egui::accesskit::Role::ComboBox, "input")
            .click();
        harness.run();
        harness.get_by_label(title).click();
        harness.run();
        let state = harness.state();
        assert_eq!(state.editor.mode.title(), title);
        let gap = max_abs_difference(&state.params.rotation, &before);
        assert!(
            gap < 1e-12,
            "{title}: {gap:e} {:?}",
            state.params.angles.map(f64::to_degrees)
        );
    }
}

/// The shortcuts alone on the default state; a quit is written into the status.
fn shortcuts_harness() -> Harness<'static, PanelState> {
    Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(egui::vec2(400.0, 300.0))
        .build_ui_state(
            |ui, state: &mut PanelState| {
                let ctx = ui.ctx().clone();
                let actions = eulerlab::app::view_input::shortcuts(state, &ctx);
                if actions.quit {
                    state.status = Some("quit".into());
                }
            },
            PanelState::default(),
        )
}

#[test]
fn keyboard_shortcuts_drive_the_state() {
    let mut harness = shortcuts_harness();
    harness.key_press(egui::Key::Space);
    harness.run();
    assert!(harness.state().animation.playing);
    harness.key_press(egui::Key::Num2);
    harness.run();
    assert_eq!(
        harness.state().params.camera.elevation_deg,
        90.0,
        "2: the top view"
    );
    let theta = harness.state().params.angles[1];
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    assert!(
        (harness.state().params.angles[1] - theta - 1f64.to_radians()).abs() < 1e-12,
        "→ nudges θ by 1°"
    );
    // Two presses in one frame (12 ms apart) are two degrees, not one.
    harness.key_press(egui::Key::ArrowRight);
    harness.key_press(egui::Key::ArrowRight);
    harness.step();
    assert!(
        (harness.state().params.angles[1] - theta - 3f64.to_radians()).abs() < 1e-12,
        "no press is lost: {}",
        harness.state().params.angles[1].to_degrees()
    );
    harness.key_press(egui::Key::R);
    harness.run();
    assert_eq!(
        harness.state().params,
        eulerlab::scene::Params::default(),
        "R resets"
    );
    // Esc backs out and never quits: the help overlay closes, full screen is left, and a
    // second and third Esc with nothing left to back out of do nothing.
    harness.key_press(egui::Key::H);
    harness.run();
    assert!(harness.state().show_help);
    harness.state_mut().presenter.fullscreen = true;
    harness.key_press(egui::Key::Escape);
    harness.run();
    assert!(!harness.state().show_help, "Esc closes the help");
    assert!(harness.state().presenter.fullscreen, "one thing at a time");
    harness.key_press(egui::Key::Escape);
    harness.run();
    assert!(
        !harness.state().presenter.fullscreen,
        "Esc leaves full screen"
    );
    for _ in 0..2 {
        harness.key_press(egui::Key::Escape);
        harness.run();
    }
    assert_ne!(
        harness.state().status.as_deref(),
        Some("quit"),
        "Esc never quits"
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Q);
    harness.run();
    assert_eq!(
        harness.state().status.as_deref(),
        Some("quit"),
        "Ctrl+Q quits"
    );
}

#[test]
fn single_key_shortcuts_can_be_turned_off_and_a_reset_undone() {
    let mut harness = shortcuts_harness();
    // A student's own rotation, then a stray R: Ctrl+Z brings it back.
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    let own = harness.state().params;
    assert_ne!(own, eulerlab::scene::Params::default());
    harness.key_press(egui::Key::R);
    harness.run();
    assert_eq!(harness.state().params, eulerlab::scene::Params::default());
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(harness.state().params, own, "Ctrl+Z undoes the reset");
    // With single keys off, R, S, P, H, Space and 2 do nothing; the arrows still nudge.
    harness.state_mut().single_keys = false;
    for key in [
        egui::Key::R,
        egui::Key::S,
        egui::Key::P,
        egui::Key::H,
        egui::Key::Space,
        egui::Key::Num2,
    ] {
        harness.key_press(key);
        harness.run();
    }
    let state = harness.state();
    assert_eq!(state.params, own, "R and 2 left it alone");
    assert!(!state.screenshot_requested && !state.presenter.on && !state.show_help);
    assert!(!state.animation.playing);
    harness.key_press(egui::Key::ArrowRight);
    harness.run();
    assert_ne!(harness.state().params, own, "the arrows still work");
}

#[test]
fn the_interpolation_section_sets_a_and_plays_the_three_ways() {
    let mut harness = harness();
    harness
        .get_by_label("From A to B: slerp and Euler angles")
        .click();
    harness.run();
    assert!(shows(&harness, "A is the identity"));
    assert!(shows(&harness, "slerp (solid): turns 98.4°"));
    let rotation = harness.state().params.rotation;
    harness.get_by_label("A = this rotation").click();
    harness.run();
    assert_eq!(harness.state().params.interpolation_from, rotation);
    assert!(shows(&harness, "slerp (solid): turns 0°"), "A = B: no turn");
    harness.get_by_label("A = identity").click();
    harness.run();
    harness.get_by_label("Play A → B").click();
    harness.run();
    let state = harness.state();
    assert!(state.animation.playing);
    assert_eq!(
        state.animation.kind,
        eulerlab::scene::AnimationKind::Interpolation
    );
    assert!(
        state
            .shown()
            .show
            .contains(eulerlab::scene::Element::Interpolation)
    );
}

#[test]
fn the_render_command_is_shown_and_copied() {
    let mut harness = harness();
    harness
        .get_by_label("For the notes: the render command")
        .click();
    harness.run();
    let expected = eulerlab::ui::reproduce::render_command(&harness.state().params, "1600x1200");
    assert!(
        expected.starts_with("eulerlab render --zyz 30,45,60 --view 25,20"),
        "{expected}"
    );
    assert!(shows(&harness, &expected));
    harness.get_by_label("Copy").click();
    harness.step();
    let copied = harness
        .output()
        .platform_output
        .commands
        .iter()
        .any(|c| matches!(c, egui::OutputCommand::CopyText(t) if *t == expected));
    assert!(copied, "the command is on the clipboard");
    harness.run();
    assert!(shows(&harness, "render command copied"));
}

#[test]
fn acos_against_atan2_shows_the_digits_that_make_the_point() {
    let tiny = eulerlab::scene::Params::from_angles(
        eulerlab::scene::Construction::Zyz,
        [0.0, 1e-6f64.to_radians(), 0.0],
    );
    let mut harness = harness_of(tiny);
    toggle_euler_theorem(&mut harness);
    assert!(
        shows(&harness, "θₖ = 0.0000010000° by atan2"),
        "atan2 keeps θ = 1e-6°"
    );
    assert!(shows(&harness, "by acos: acos is off by"));
    assert!(
        !shows(&harness, "acos is off by 0.0e0"),
        "acos loses digits here, and the panel shows how many"
    );
}

#[test]
fn euler_theorem_s_section_draws_frame_c_while_it_is_open() {
    use eulerlab::scene::Element;
    let mut harness = harness();
    assert!(!harness.state().shown().show.contains(Element::FrameC));
    assert!(
        !shows(&harness, "C has k as its third column"),
        "closed at first"
    );
    toggle_euler_theorem(&mut harness);
    assert!(shows(&harness, "C has k as its third column"));
    let state = harness.state();
    assert!(state.shown().show.contains(Element::FrameC), "C is drawn");
    let scene = eulerlab::scene::build_scene(&state.shown(), 1.0);
    assert!(
        scene.labels.iter().any(|l| l.text == "x of C"),
        "C's axes are in the scene"
    );
    let command = eulerlab::ui::reproduce::render_command(&state.params, "800x600");
    assert!(
        command.contains("frame-c"),
        "the render command draws C too: {command}"
    );
    toggle_euler_theorem(&mut harness);
    assert!(
        !harness.state().shown().show.contains(Element::FrameC),
        "closed: C goes"
    );
}

/// Every label and value on the panel, for a rotation whose readouts are full of negative
/// numbers: a minus sign is U+2212, never the hyphen (issue: "true minus signs").
#[test]
fn panel_numbers_carry_a_true_minus_sign() {
    use egui_kittest::kittest::NodeT;
    let mut harness = harness();
    let zyx = eulerlab::math::Sequence::ZYX.compose([-40f64, -60.0, -25.0].map(f64::to_radians));
    harness.state_mut().params = eulerlab::scene::Params::from_matrix(zyx);
    let mut state = harness.state().clone();
    state.editor.sync_from(&state.params);
    *harness.state_mut() = state;
    harness.run();
    toggle_euler_theorem(&mut harness);
    let mut seen = 0;
    let mut negative = 0;
    for node in harness.query_all_by_label_contains("") {
        let node = node.accesskit_node();
        for text in [node.label(), node.value()].into_iter().flatten() {
            seen += 1;
            let (hyphen, minus) = eulerlab::shown::minus_signs(&text);
            assert!(!hyphen, "a hyphen for a minus in {text:?}");
            negative += usize::from(minus);
        }
    }
    assert!(
        seen > 30 && negative > 5,
        "{seen} texts, {negative} with a negative number"
    );
}

#[test]
fn tab_scrolls_the_focused_control_into_view() {
    use egui_kittest::kittest::Queryable;
    let size = egui::vec2(420.0, 500.0);
    let mut harness = Harness::builder()
        .with_context_setup(eulerlab::render::fonts::install)
        .with_size(size)
        .build_ui_state(
            |ui, state: &mut PanelState| panel(state, ui),
            PanelState::default(),
        );
    harness.run();
    let mut reached = false;
    for _ in 0..80 {
        harness.key_press(egui::Key::Tab);
        harness.run();
        harness.run();
        let button = harness.get_by_label("Reset (R)");
        if button.is_focused() {
            let rect = button.rect();
            assert!(
                rect.min.y >= 0.0 && rect.max.y <= size.y,
                "Reset is focused at {rect:?}, outside the {size:?} panel"
            );
            reached = true;
            break;
        }
    }
    assert!(reached, "Tab reaches Reset");
}
