//! A real assistive-technology check: the window, in a D-Bus session of its own with the
//! AT-SPI bus on, read by pyatspi as a screen reader reads it (`tests/data/atspi_probe.py`).
//! The θ slider is found with its value; setting it through AT-SPI (an AccessKit action
//! request) and then pressing Right on the keyboard move the slider, the 3D view's
//! description (in `scene::describe`'s words) and the live region, which AccessKit announces.
//! Without dbus-run-session, the AT-SPI bus, pyatspi, xdotool or a display (DISPLAY, or
//! xvfb-run to make one) it says why and skips; under `EULERLAB_REQUIRE_TOOLS=1` it fails.

mod common;

use eulerlab::scene::describe::describe;
use eulerlab::scene::{Construction, Params, build_scene};
use eulerlab::ui::view_words::{change_words, view_name};
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// The Python that has pyatspi (Debian's, which a pyenv or venv `python3` on the PATH may not
/// be).
fn python_with_pyatspi() -> Option<&'static str> {
    ["/usr/bin/python3", "python3"].into_iter().find(|python| {
        Command::new(python)
            .args(["-c", "import pyatspi"])
            .output()
            .is_ok_and(|o| o.status.success())
    })
}

/// The figure's description for the angles φ, θ, ψ (degrees), as the window's view is drawn.
fn words_for(angles_deg: [f64; 3]) -> (Params, String, String) {
    let params = Params::from_angles(Construction::Zyz, angles_deg.map(f64::to_radians));
    let description = describe(&params, &build_scene(&params, 4.0 / 3.0));
    (params, view_name(&description), description.text)
}

#[test]
fn a_screen_reader_reads_the_theta_slider_and_the_view_as_they_change() {
    let (Some(dbus), Some(_), Some(_)) = (
        common::outside_tool("dbus-run-session", "dbus-daemon"),
        common::outside_tool("xdotool", "xdotool"),
        common::outside_tool("/usr/libexec/at-spi-bus-launcher", "at-spi2-core"),
    ) else {
        return;
    };
    let Some(python) = python_with_pyatspi() else {
        return common::skip_or_fail(
            "python3 cannot import pyatspi (apt-get install python3-pyatspi)",
        );
    };
    // The window needs a display: the one the tests run under (CI's xvfb-run), else one of
    // its own.
    let xvfb = std::env::var_os("DISPLAY").is_none();
    if xvfb && common::outside_tool("xvfb-run", "xvfb").is_none() {
        return;
    }

    let dir = tempfile::tempdir().unwrap();
    let report = dir.path().join("report.json");
    // The AT-SPI bus's socket goes under XDG_RUNTIME_DIR: a folder of this run's own, so that
    // two runs at once (or a desktop's own bus) never meet.
    let runtime = dir.path().join("runtime");
    std::fs::create_dir(&runtime).unwrap();
    std::fs::set_permissions(
        &runtime,
        std::os::unix::fs::PermissionsExt::from_mode(0o700),
    )
    .unwrap();
    let probe = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/atspi_probe.py");
    let mut command = Command::new(dbus);
    command.arg("--");
    if xvfb {
        command.args(["xvfb-run", "-a", "-s", "-screen 0 1600x1000x24 -noreset"]);
    }
    command
        .arg(python)
        .arg(&probe)
        .arg("--report")
        .arg(&report)
        .arg(env!("CARGO_BIN_EXE_eulerlab"))
        .args(["view", "--zyz", "30,45,60", "--window-size", "1024x640"])
        .env("XDG_RUNTIME_DIR", &runtime)
        // GTK's and Qt's switches for the bridge, should anything read them; AccessKit reads
        // the bus's org.a11y.Status, which the probe sets.
        .env("NO_AT_BRIDGE", "0")
        .env("QT_LINUX_ACCESSIBILITY_ALWAYS_ON", "1")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped());
    let started = Instant::now();
    let mut child = command.spawn().expect("dbus-run-session runs");
    // The probe gives up by itself after a minute a step; this is the last resort.
    let limit = Duration::from_secs(300);
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > limit {
            child.kill().ok();
            break;
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    let out = child.wait_with_output().unwrap();
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&report).unwrap_or_else(|e| {
        panic!(
            "the probe wrote no report ({e}) in {:?}:\n{log}",
            started.elapsed()
        )
    });
    let seen: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(seen["ok"], true, "{text}\n{log}");
    println!("the probe took {:?}:\n{text}", started.elapsed());

    let steps = seen["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 3, "{text}");
    let expected = [
        ("opened", [30.0, 45.0, 60.0]),
        ("Value.SetCurrentValue(50.0)", [30.0, 50.0, 60.0]),
        ("key Right", [30.0, 51.0, 60.0]),
    ];
    for (step, (name, angles)) in steps.iter().zip(expected) {
        assert_eq!(step["step"], name, "{text}");
        assert_eq!(step["slider"]["name"], "θ", "{name}");
        assert_eq!(
            step["unnamed"],
            serde_json::json!([]),
            "{name}: every control has a name a screen reader says"
        );
        let value = step["slider"]["value"].as_f64().unwrap();
        assert!((value - angles[1]).abs() < 1e-9, "{name}: θ = {value}");
        let (_, view, description) = words_for(angles);
        assert_eq!(step["view"]["name"], view.as_str(), "{name}");
        assert_eq!(
            step["view"]["description"],
            description.as_str(),
            "{name}: the view in the figures' own words"
        );
    }
    // The live region says the last change, and AccessKit announced each change.
    let (before, ..) = words_for([30.0, 50.0, 60.0]);
    let (after, ..) = words_for([30.0, 51.0, 60.0]);
    let change = change_words(&before, &after).unwrap();
    assert!(change.starts_with("θ = 51°; Q moves to ("), "{change}");
    assert_eq!(steps[2]["live"]["text"], change.as_str(), "{text}");
    let announced: Vec<&str> = steps[2]["announcements"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|a| a.as_str())
        .collect();
    assert!(announced.contains(&change.as_str()), "{announced:?}");
    assert!(
        announced
            .iter()
            .any(|a| a.starts_with("θ = 50°; Q moves to")),
        "the value set through AT-SPI announced too: {announced:?}"
    );
}

/// A node's name as a screen reader has it: its label, or the text of the nodes that label
/// it (a slider is labelled by its text).
fn name_in(update: &egui::accesskit::TreeUpdate, node: &egui::accesskit::Node) -> String {
    if let Some(label) = node.label() {
        return label.to_string();
    }
    node.labelled_by()
        .iter()
        .filter_map(|id| update.nodes.iter().find(|(n, _)| n == id))
        .filter_map(|(_, n)| n.label().or(n.value()))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The node of `role` whose name starts with `name`, in a frame's AccessKit tree.
fn node_named<'a>(
    update: &'a egui::accesskit::TreeUpdate,
    role: egui::accesskit::Role,
    name: &str,
) -> Option<(egui::accesskit::NodeId, &'a egui::accesskit::Node)> {
    update
        .nodes
        .iter()
        .find(|(_, n)| n.role() == role && name_in(update, n).starts_with(name))
        .map(|(id, n)| (*id, n))
}

/// One frame of the studio with these input events; its whole AccessKit tree.
fn frame(
    studio: &mut eulerlab::app::Studio,
    events: Vec<egui::Event>,
) -> egui::accesskit::TreeUpdate {
    let size = egui::vec2(1024.0, 640.0);
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
        events,
        ..Default::default()
    };
    let mut frame = studio.run_ui(input, [1024, 640]);
    frame
        .platform_output
        .accesskit_update
        .take()
        .expect("a tree each frame while AccessKit is on")
}

/// The same tree without a platform in between: the studio's frames, AccessKit on as the
/// window turns it on when a screen reader asks, an action request and a key press as the
/// window passes them on. Needs an adapter (Mesa's software ones do), not AT-SPI.
#[test]
fn the_studios_tree_has_the_view_in_words_and_says_what_changed() {
    use egui::accesskit::{Action, ActionData, ActionRequest, Live, Role, TreeId};
    let gpu = eulerlab::render::GpuContext::headless().expect("an adapter");
    let mut studio = eulerlab::app::Studio::new(
        gpu,
        wgpu::TextureFormat::Rgba8Unorm,
        eulerlab::ui::PanelState::default(),
    );
    studio.ctx.enable_accesskit();
    let tree = frame(&mut studio, Vec::new());
    let (_, view, description) = words_for([30.0, 45.0, 60.0]);
    let (_, node) = node_named(&tree, Role::Image, "3D view").expect("the view's node");
    assert_eq!(node.label(), Some(view.as_str()));
    assert_eq!(node.description(), Some(description.as_str()));
    assert_eq!(
        studio.view_description().map(|d| d.text.as_str()),
        Some(description.as_str())
    );
    assert!(
        node.bounds().is_some_and(|b| b.x0 > 100.0),
        "beside the panel"
    );
    assert!(
        !tree.nodes.iter().any(|(_, n)| n.role() == Role::Status),
        "no live region before a change"
    );

    // A screen reader sets θ's slider to 50.
    let (slider, _) = node_named(&tree, Role::Slider, "θ").expect("the θ slider");
    let set = egui::Event::AccessKitActionRequest(ActionRequest {
        action: Action::SetValue,
        target_tree: TreeId::ROOT,
        target_node: slider,
        data: Some(ActionData::NumericValue(50.0)),
    });
    frame(&mut studio, vec![set]);
    let tree = frame(&mut studio, Vec::new());
    let (_, view, description) = words_for([30.0, 50.0, 60.0]);
    let (_, node) = node_named(&tree, Role::Image, "3D view").unwrap();
    assert_eq!(node.label(), Some(view.as_str()));
    assert_eq!(node.description(), Some(description.as_str()));

    // Right nudges θ by 1°: the live region says so in the frame of the key.
    let right = egui::Event::Key {
        key: egui::Key::ArrowRight,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    };
    let tree = frame(&mut studio, vec![right]);
    let (before, ..) = words_for([30.0, 50.0, 60.0]);
    let (after, view, description) = words_for([30.0, 51.0, 60.0]);
    let change = change_words(&before, &after).unwrap();
    let (_, live) = node_named(&tree, Role::Status, "θ = 51°").expect("the live region");
    assert_eq!(live.label(), Some(change.as_str()));
    assert_eq!(live.live(), Some(Live::Polite));
    assert_eq!(studio.announcer.said.as_deref(), Some(change.as_str()));
    // The view, drawn before the keys are read, says it from the next frame on.
    let tree = frame(&mut studio, Vec::new());
    let (_, node) = node_named(&tree, Role::Image, "3D view").unwrap();
    assert_eq!(node.label(), Some(view.as_str()));
    assert_eq!(node.description(), Some(description.as_str()));
}
