//! From the classroom to the notes: the panel's `eulerlab render …` command draws what the
//! window shows. The printed command is parsed as the shell and clap parse it, resolves to
//! the same parameters, opens the same view with `eulerlab view`, and, run, writes a PNG
//! whose provenance holds the same rotation and camera.

mod common;
use clap::Parser;
use eulerlab::cli::{Cli, Command, view_state};
use eulerlab::math::max_abs_difference;
use eulerlab::scene::{Background, Construction, Element, Params};
use eulerlab::ui::PanelState;
use eulerlab::ui::reproduce::{render_command, render_command_as_typed};

/// Views found in class: odd angles from the sliders, another camera, elements hidden.
fn views() -> Vec<(Params, &'static str)> {
    let mut turned = Params::from_angles(
        Construction::Zyx,
        [37.284615384615385f64, -12.5, 301.0].map(f64::to_radians),
    );
    turned.camera.azimuth_deg = -40.25;
    turned.camera.elevation_deg = 35.5;
    turned.camera.distance = 9.0;
    turned.show.set(Element::Grid, false);
    turned.show.set(Element::Gimbal, true);
    turned.background = Background::Dark;
    let mut matrix =
        Params::from_matrix(eulerlab::math::rotation::rx(0.3) * eulerlab::math::rotation::rz(1.1));
    matrix.angles = [0.0; 3]; // as the matrix mode leaves them: not the rotation's angles
    matrix.show.set(Element::Interpolation, true);
    matrix.interpolation_from = eulerlab::math::rotation::ry(0.4);
    vec![
        (Params::default(), "800x600"),
        (turned, "1600x1200"),
        (matrix, "640x480"),
    ]
}

fn words(command: &str) -> Vec<String> {
    common::shell_words(command)
}

fn assert_same_view(a: &Params, b: &Params, command: &str) {
    assert!(
        max_abs_difference(&a.rotation, &b.rotation) < 1e-9,
        "{command}"
    );
    assert_eq!(a.camera, b.camera, "{command}");
    assert_eq!(a.show, b.show, "{command}");
    assert_eq!(a.background, b.background, "{command}");
    assert!(
        max_abs_difference(&a.interpolation_from, &b.interpolation_from) < 1e-12,
        "{command}"
    );
}

#[test]
fn the_printed_command_resolves_to_the_same_parameters_in_render_and_view() {
    for (params, size) in views() {
        let command = render_command(&params, size);
        let words = words(&command);
        assert_eq!(words[..2], ["eulerlab", "render"], "{command}");
        let Some(Command::Render(args)) = Cli::try_parse_from(&words).unwrap().command else {
            panic!("{command}")
        };
        let spec = args.figure.resolve().unwrap();
        assert_same_view(&params, &spec.params, &command);
        assert_eq!(args.figure.size.as_deref(), Some(size));
        // `view` takes the same flags (all but the output).
        let mut view = words.clone();
        view[1] = "view".into();
        view.truncate(view.len() - 2);
        let Some(Command::View(args)) = Cli::try_parse_from(&view).unwrap().command else {
            panic!("{view:?}")
        };
        let state: PanelState = view_state(&args.figure).unwrap();
        assert_same_view(&params, &state.params, &command);
        assert_eq!(state.screenshot_size, size);
    }
}

#[test]
fn the_printed_command_run_writes_that_figure() {
    let dir = tempfile::tempdir().unwrap();
    let (params, _) = views().remove(1);
    let command = render_command(&params, "200x150");
    let args: Vec<String> = words(&command)[1..].to_vec();
    let out = common::eulerlab_in(dir.path(), &args);
    assert!(out.status.success(), "{command}: {}", common::stderr(&out));
    let written = common::png_params(&dir.path().join("figure.png"));
    let rotation: [[f64; 3]; 3] = serde_json::from_value(written["rotation"].clone()).unwrap();
    let rotation = eulerlab::math::from_rows(rotation);
    assert!(
        max_abs_difference(&rotation, &params.rotation) < 1e-9,
        "{command}"
    );
    assert_eq!(written["camera"]["azimuth_deg"], -40.25);
    assert_eq!(written["camera"]["distance"], 9.0);
    assert_eq!(written["background"], "dark");
    assert!(written["show"].as_str().unwrap().contains("gimbal"));
}

#[test]
fn view_refuses_the_flags_that_only_render_has() {
    for flag in [
        &["--format", "svg"][..],
        &["--animate", "construction"],
        &["--fps", "10"],
    ] {
        let mut words = vec!["eulerlab", "view"];
        words.extend_from_slice(flag);
        let Some(Command::View(args)) = Cli::try_parse_from(&words).unwrap().command else {
            panic!()
        };
        let e = view_state(&args.figure).unwrap_err().to_string();
        assert!(
            e.contains("goes with render, not the window"),
            "{flag:?}: {e}"
        );
    }
}

/// The comparison "Order matters" draws: BA as the rotation, A and B kept.
fn compared(a: glam::DMat3, b: glam::DMat3) -> Params {
    let order = eulerlab::scene::order::Order { a, b };
    let mut params = Params::from_matrix(order.ba());
    params.compose = Some(order);
    params.show = eulerlab::scene::ElementSet::parse_list("sphere,grid,axes,frame,labels").unwrap();
    params
}

fn resolved(command: &str) -> Params {
    let Some(Command::Render(args)) = Cli::try_parse_from(words(command)).unwrap().command else {
        panic!("{command}")
    };
    args.figure.resolve().unwrap().params
}

#[test]
fn a_comparison_is_written_compose_then_with_the_specs_as_typed() {
    use eulerlab::input::AngleUnit;
    use eulerlab::math::rotation::{ry, rz};
    let quarter = std::f64::consts::FRAC_PI_2;
    let params = compared(rz(quarter), ry(quarter));
    let typed = ("axis-angle:0,0,1,90", "ZYZ:0, 90, 0");
    let command = render_command_as_typed(&params, "800x600", typed, AngleUnit::Degrees);
    assert!(
        command.starts_with(
            "eulerlab render --compose axis-angle:0,0,1,90 --then 'ZYZ:0, 90, 0' --view"
        ),
        "{command}"
    );
    assert!(
        !command.contains("--matrix") && !command.contains("--zyz"),
        "{command}"
    );
    assert!(
        !command.contains("--show"),
        "the order figure's elements are its default: {command}"
    );
    let spec = resolved(&command);
    assert_same_view(&params, &spec, &command);
    let (order, typed_order) = (spec.compose.expect("a comparison"), params.compose.unwrap());
    assert!(
        max_abs_difference(&order.a, &typed_order.a) < 1e-12
            && max_abs_difference(&order.b, &typed_order.b) < 1e-12,
        "{command}"
    );

    // In radians, with --radians.
    let typed = (
        "axis-angle:0,0,1,1.5707963267948966",
        "axis-angle:0,1,0,1.5707963267948966",
    );
    let command = render_command_as_typed(&params, "800x600", typed, AngleUnit::Radians);
    assert!(
        command.contains("--radians --compose axis-angle:0,0,1,1.5707963267948966 --then"),
        "{command}"
    );
    assert_same_view(&params, &resolved(&command), &command);

    // Fields typed on since (or the command without the panel) give A and B as matrices.
    for command in [
        render_command_as_typed(
            &params,
            "800x600",
            ("ZYZ:1,2,3", typed.1),
            AngleUnit::Degrees,
        ),
        render_command(&params, "800x600"),
    ] {
        assert!(command.contains("--compose \"matrix:"), "{command}");
        let spec = resolved(&command);
        assert_same_view(&params, &spec, &command);
        assert!(spec.compose.is_some(), "{command}");
    }

    // Elements other than the order figure's are written; a rotation turned away from BA
    // leaves the comparison, and the command writes the rotation.
    let mut more = params;
    more.show.set(Element::EulerAxis, true);
    let command = render_command_as_typed(
        &more,
        "800x600",
        ("axis-angle:0,0,1,90", "axis-angle:0,1,0,90"),
        AngleUnit::Degrees,
    );
    assert!(command.contains("--show "), "{command}");
    assert_same_view(&more, &resolved(&command), &command);
    let mut left = params;
    left.rotation = glam::DMat3::IDENTITY;
    let command = render_command_as_typed(&left, "800x600", typed, AngleUnit::Degrees);
    assert!(!command.contains("--compose"), "{command}");
}
