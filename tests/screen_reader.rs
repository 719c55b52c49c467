//! A real assistive-technology check: the window, in a D-Bus session of its own with the
//! AT-SPI bus on, read by pyatspi as a screen reader reads it (`tests/data/atspi_probe.py`).
//! The θ slider is found with its value; setting it through AT-SPI (an AccessKit action
//! request) and then pressing Right on the keyboard move the slider, the 3D view's
//! description (in `scene::describe`'s words) and the live region, which AccessKit announces.
//! A second probe walks practice (one exercise of each kind, solved after a wrong answer), the
//! lesson, Esc on each kind of control and Tab below the window's edge.
//! Without dbus-run-session, the AT-SPI bus, pyatspi, xdotool or a display (DISPLAY, or
//! xvfb-run to make one) it says why and skips; under `EULERLAB_REQUIRE_TOOLS=1` it fails.

mod common;

use common::{node_named, studio_frame};
use eulerlab::lesson::Lesson;
use eulerlab::math::AxisAngle;
use eulerlab::math::lecture::NORTH_POLE;
use eulerlab::math::rotation::{ry, rz};
use eulerlab::practice::{Exercise, Kind, exercise};
use eulerlab::scene::describe::describe;
use eulerlab::scene::{Construction, Params, build_scene};
use eulerlab::ui::view_words::{change_words, view_name};
use std::path::Path;
use std::process::Command;
use std::time::{Duration, Instant};

/// The first of these Pythons that can run `import` (Debian's has pyatspi, which a pyenv or
/// venv `python3` on the PATH may not; that one may have Pillow, which Debian's lacks).
fn python_that_imports(pythons: [&'static str; 2], import: &str) -> Option<&'static str> {
    pythons.into_iter().find(|python| {
        Command::new(python)
            .args(["-c", import])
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

/// Runs `script` (a probe in `tests/data`) with `args` inside a D-Bus session of its own, with
/// the AT-SPI bus on, on the display the tests have (else one of xvfb-run's); its report and
/// its output. None, having said why, where a tool it needs is missing.
fn run_probe(script: &str, args: &[&std::ffi::OsStr]) -> Option<(serde_json::Value, String)> {
    // One probe at a time: the AT-SPI bus launcher names its bus on the display's root
    // window, so two sessions on one display would meet on one bus.
    static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());
    let _turn = ONE_AT_A_TIME
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let (Some(dbus), Some(_), Some(_)) = (
        common::outside_tool("dbus-run-session", "dbus-daemon"),
        common::outside_tool("xdotool", "xdotool"),
        common::outside_tool("/usr/libexec/at-spi-bus-launcher", "at-spi2-core"),
    ) else {
        return None;
    };
    let Some(python) = python_that_imports(["/usr/bin/python3", "python3"], "import pyatspi")
    else {
        common::skip_or_fail("python3 cannot import pyatspi (apt-get install python3-pyatspi)");
        return None;
    };
    // The window needs a display: the one the tests run under (CI's xvfb-run), else one of
    // its own.
    let xvfb = std::env::var_os("DISPLAY").is_none();
    if xvfb && common::outside_tool("xvfb-run", "xvfb").is_none() {
        return None;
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
    let probe = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(script);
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
        .args(args)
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
    let limit = Duration::from_secs(480);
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
    println!("{script} took {:?}", started.elapsed());
    Some((serde_json::from_str(&text).unwrap(), log))
}

#[test]
fn a_screen_reader_reads_the_theta_slider_and_the_view_as_they_change() {
    let exe = std::ffi::OsStr::new(env!("CARGO_BIN_EXE_eulerlab"));
    let window: Vec<&std::ffi::OsStr> = ["view", "--zyz", "30,45,60", "--window-size", "1024x640"]
        .iter()
        .map(std::ffi::OsStr::new)
        .collect();
    let args: Vec<&std::ffi::OsStr> = std::iter::once(exe).chain(window).collect();
    let Some((seen, log)) = run_probe("atspi_probe.py", &args) else {
        return;
    };
    let text = serde_json::to_string_pretty(&seen).unwrap();
    assert_eq!(seen["ok"], true, "{text}\n{log}");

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
    let tree = studio_frame(&mut studio, [1024.0, 640.0], Vec::new());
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
    studio_frame(&mut studio, [1024.0, 640.0], vec![set]);
    let tree = studio_frame(&mut studio, [1024.0, 640.0], Vec::new());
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
    let tree = studio_frame(&mut studio, [1024.0, 640.0], vec![right]);
    let (before, ..) = words_for([30.0, 50.0, 60.0]);
    let (after, view, description) = words_for([30.0, 51.0, 60.0]);
    let change = change_words(&before, &after).unwrap();
    let (_, live) = node_named(&tree, Role::Status, "θ = 51°").expect("the live region");
    assert_eq!(live.label(), Some(change.as_str()));
    assert_eq!(live.live(), Some(Live::Polite));
    assert_eq!(studio.announcer.said.as_deref(), Some(change.as_str()));
    // The view, drawn before the keys are read, says it from the next frame on.
    let tree = studio_frame(&mut studio, [1024.0, 640.0], Vec::new());
    let (_, node) = node_named(&tree, Role::Image, "3D view").unwrap();
    assert_eq!(node.label(), Some(view.as_str()));
    assert_eq!(node.description(), Some(description.as_str()));
}

/// Of the pixels in a band 3 px either side of a control's edge, how many the focus changes
/// to something that stands 3:1 against the panel, and the length of the edge: a ring one
/// pixel wide all round changes about as many pixels as the edge is long (fewer at rounded
/// corners).
fn focus_ring(focused: &Path, unfocused: &Path, [x, y, w, h]: [i64; 4]) -> (usize, usize) {
    use eulerlab::scene::palette::contrast_ratio;
    let (a, b) = (
        image::open(focused).unwrap().to_rgb8(),
        image::open(unfocused).unwrap().to_rgb8(),
    );
    let inside = |px: i64, py: i64, grow: i64| {
        px >= x - grow && px < x + w + grow && py >= y - grow && py < y + h + grow
    };
    let band: Vec<(u32, u32)> = (y - 3..y + h + 3)
        .flat_map(|py| (x - 3..x + w + 3).map(move |px| (px, py)))
        .filter(|&(px, py)| inside(px, py, 3) && !inside(px, py, -3))
        .map(|(px, py)| (px as u32, py as u32))
        .collect();
    // The panel: the commonest colour of the band without the focus.
    let mut counts = std::collections::HashMap::new();
    for &(px, py) in &band {
        *counts.entry(b.get_pixel(px, py).0).or_insert(0) += 1;
    }
    let panel = counts.into_iter().max_by_key(|(_, n)| *n).unwrap().0;
    let changed = band
        .iter()
        .filter(|&&(px, py)| {
            let (now, was) = (a.get_pixel(px, py).0, b.get_pixel(px, py).0);
            now != was && contrast_ratio(now, panel) >= 3.0
        })
        .count();
    (changed, (2 * (w + h)) as usize)
}

/// A number as the practice window's fields take it: four decimals, an ASCII minus.
fn typed(v: f64) -> String {
    format!("{v:.4}")
}

/// What the walk does in practice with exercise `e`, and what would give its answer away
/// (the texts a sighted student cannot see before solving it).
fn practice_plan(e: &Exercise) -> (serde_json::Value, Vec<String>) {
    use eulerlab::shown::true_minus;
    let heading = format!("Practice: {}", e.kind().title());
    match e {
        Exercise::FindAngles {
            construction,
            target,
            ..
        } => {
            let [phi, theta, psi] = construction
                .sequence()
                .decompose(target)
                .angles
                .map(f64::to_degrees);
            let plan = serde_json::json!({
                "heading": heading,
                "wrong_sliders": { "φ": (phi + 40.0) % 360.0 },
                "sliders": { "φ": phi, "θ": theta, "ψ": psi },
            });
            // The sliders are the student's own: what they say is no secret.
            (plan, Vec::new())
        }
        Exercise::ReadMatrix { matrix, .. } => {
            let answer = AxisAngle::from_matrix(matrix);
            let degrees = answer.angle.to_degrees();
            let k = answer.axis;
            let plan = serde_json::json!({
                "heading": heading,
                "wrong": [["θₖ", format!("{:.0}", degrees - 20.0)], ["k", "1, 0, 0"]],
                "right": [
                    ["θₖ", format!("{degrees:.2}")],
                    ["k", format!("{}, {}, {}", typed(k.x), typed(k.y), typed(k.z))],
                ],
            });
            let secrets = vec![
                format!("{:.0}°", degrees),
                true_minus(&format!("{:.3}, {:.3}", k.x, k.y)),
                true_minus(&format!("{:.2}, {:.2}", k.x, k.y)),
            ];
            (plan, secrets)
        }
        Exercise::PredictQ { phi, theta } => {
            let q = rz(*phi) * ry(*theta) * NORTH_POLE;
            let plan = serde_json::json!({
                "heading": heading,
                "wrong": [["Q", "0, 0, 1"]],
                "right": [["Q", format!("{}, {}, {}", typed(q.x), typed(q.y), typed(q.z))]],
            });
            let secrets = vec![
                true_minus(&format!("{:.2}, {:.2}", q.x, q.y)),
                true_minus(&format!("{:.3}, {:.3}", q.x, q.y)),
            ];
            (plan, secrets)
        }
    }
}

/// The announcements of a step of the report, as strings.
fn strings(value: &serde_json::Value) -> Vec<String> {
    value
        .as_array()
        .map(|a| {
            a.iter()
                .filter_map(|s| s.as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// The whole walk of WCAG 2.1's status messages, keyboard and focus criteria through AT-SPI
/// and the keyboard only (`tests/data/atspi_walk.py`): one exercise of each kind solved, a
/// wrong answer first; the lesson paged; Esc with each kind of control focused; Tab to the
/// controls below the window's edge; the states and value texts a screen reader reads.
#[test]
fn a_screen_reader_user_solves_each_kind_pages_the_lesson_and_keeps_the_window() {
    let exe = env!("CARGO_BIN_EXE_eulerlab");
    let window = |args: &[&str]| {
        let mut command = vec![exe.to_string()];
        command.extend(args.iter().map(|a| a.to_string()));
        command.extend(["--window-size".to_string(), "1280x800".to_string()]);
        command
    };
    let seed = 3;
    let exercises: Vec<Exercise> = (0..3).map(|i| exercise(&[], seed, i)).collect();
    assert_eq!(
        exercises.iter().map(|e| e.kind()).collect::<Vec<_>>(),
        Kind::ALL,
        "one of each kind"
    );
    let (plans, secrets): (Vec<_>, Vec<_>) = exercises.iter().map(practice_plan).unzip();
    let lesson = Lesson::built_in();
    let titles = [&lesson.steps[0].title, &lesson.steps[1].title];
    let tab_to = [
        "Reduced motion: nothing plays by itself",
        "Reset (R)",
        "Help (H)",
        "Screenshot (S)",
    ];
    let plan = serde_json::json!({ "scenarios": [
        {
            "name": "practice",
            "command": window(&["practice", "--seed", &seed.to_string()]),
            "exercises": plans,
        },
        { "name": "lesson", "command": window(&["lesson"]), "titles": titles },
        {
            "name": "escape",
            "command": window(&["view"]),
            "controls": [
                ["slider", "θ"], ["spin button", "θ"], ["push button", "Play"],
                ["radio button", "radians"], ["check box", tab_to[0]],
                ["combo box", "input"], ["toggle button", "Order matters"],
            ],
        },
        { "name": "focus", "command": window(&["view"]), "tab_to": tab_to },
    ]});
    // Pillow's ImageGrab reads the X screen, for the screenshots of the focus ring.
    let pillow = python_that_imports(["python3", "/usr/bin/python3"], "from PIL import ImageGrab");
    let Some(pillow) = pillow else {
        return common::skip_or_fail(
            "no python3 with Pillow for the screenshots (pip install pillow)",
        );
    };
    let shots = tempfile::tempdir().unwrap();
    let mut plan = plan;
    plan["scenarios"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({
            "name": "keyboard",
            "command": window(&["practice", "--seed", &seed.to_string()]),
            "exercises": plans,
            "rings": [["toggle button", "The target in numbers: its matrix [nₜ oₜ aₜ]"]],
            "out": shots.path(),
            "screenshot_python": pillow,
        }));
    let dir = tempfile::tempdir().unwrap();
    let plan_path = dir.path().join("plan.json");
    std::fs::write(&plan_path, plan.to_string()).unwrap();
    let args = [std::ffi::OsStr::new("--plan"), plan_path.as_os_str()];
    let Some((seen, log)) = run_probe("atspi_walk.py", &args) else {
        return;
    };
    let text = serde_json::to_string_pretty(&seen).unwrap();
    assert_eq!(seen["ok"], true, "{text}\n{log}");
    let scenario = |name: &str| &seen["scenarios"][name];

    // Practice: each exercise's heading; feedback and the score heard for a wrong answer and
    // for the right one; the focus kept in the field typed in; the next exercise announced
    // with its prompt; nothing that gives an answer away heard before it is solved.
    let practice = scenario("practice")["exercises"].as_array().unwrap();
    for ((step, e), secrets) in practice.iter().zip(&exercises).zip(&secrets) {
        let title = e.kind().title();
        assert_eq!(step["heading"], format!("Practice: {title}"), "{text}");
        let right = strings(&step["right"]);
        assert!(
            right
                .iter()
                .any(|a| a.starts_with("Solved") && a.contains("Score: ")),
            "{title}: solved and the score heard: {right:?}"
        );
        let wrong = strings(&step["wrong"]);
        assert!(!wrong.is_empty(), "{title}: the wrong answer heard");
        assert!(wrong.iter().all(|a| !a.starts_with("Solved")), "{wrong:?}");
        if !matches!(e, Exercise::FindAngles { .. }) {
            assert!(
                wrong.iter().any(|a| a.contains("Score: ")),
                "{title}: feedback with the score: {wrong:?}"
            );
            assert_eq!(step["wrong_focus_kept"], true, "{title}: the focus stays");
            assert_eq!(step["right_focus_kept"], true, "{title}: the focus stays");
        }
        let before_solved: Vec<String> = strings(&step["before_solved"])
            .into_iter()
            .take_while(|a| !a.starts_with("Solved"))
            .collect();
        for secret in secrets {
            assert!(
                before_solved.iter().all(|a| !a.contains(secret.as_str())),
                "{title}: '{secret}' heard before it was solved: {before_solved:?}"
            );
        }
        let next = strings(&step["next"]);
        assert!(
            next.iter().any(|a| a.starts_with("Exercise ")),
            "{title}: {next:?}"
        );
    }

    // The lesson: each step's title is a heading, and PageDown's new step is heard.
    let paged = scenario("lesson");
    assert_eq!(paged["headings"], serde_json::json!(titles), "{text}");
    let heard = strings(&paged["heard"]);
    let step_two = format!("step 2 of {}: {}", lesson.len(), titles[1]);
    assert!(heard.contains(&step_two), "{heard:?}");

    // Esc never closes the window, whatever has the focus; Ctrl+Q does, with status 0.
    let escape = scenario("escape");
    let kept = escape["escape"].as_array().unwrap();
    assert_eq!(kept.len(), 7, "{text}");
    for control in kept {
        assert_eq!(control["window_stays"], true, "Esc on {control}");
    }
    assert_eq!(escape["ctrl_q_status"], 0, "{text}");

    // Tab brings each control below the window's edge into view as it takes the focus.
    let focus = scenario("focus");
    assert_eq!(focus["not_reached"], serde_json::json!([]), "{text}");
    // The window and the 3D view have names.
    let frame_name = focus["frame"].as_str().unwrap_or_default();
    assert!(
        frame_name.starts_with("eulerlab"),
        "the window: {frame_name:?}"
    );
    assert!(
        focus["view"]
            .as_str()
            .is_some_and(|v| v.starts_with("3D view: ZYZ Euler angles")),
        "{text}"
    );
    let frame: Vec<i64> = serde_json::from_value(focus["window"].clone()).unwrap();
    let reached = focus["controls"].as_array().unwrap();
    assert_eq!(reached.len(), tab_to.len());
    for control in reached {
        let [x, y, w, h]: [i64; 4] = serde_json::from_value(control["extents"].clone()).unwrap();
        assert!(
            x >= frame[0]
                && y >= frame[1]
                && x + w <= frame[0] + frame[2]
                && y + h <= frame[1] + frame[3],
            "{} at {:?} is off the {:?} window",
            control["name"],
            [x, y, w, h],
            frame
        );
    }

    // What a screen reader says of a slider (its value with its unit), a combo box (its
    // choice) and a section (open or not).
    let described = focus["described"].as_array().unwrap();
    let of = |role: &str, name: &str| {
        described
            .iter()
            .find(|d| d["role"] == role && d["name"] == name)
            .unwrap_or_else(|| panic!("no {role} {name}: {text}"))
    };
    assert_eq!(of("slider", "θ")["description"], "45.00°");
    assert_eq!(of("slider", "time")["description"], "0.00 s of 6.00 s");
    assert_eq!(of("combo box", "input")["description"], "ZYZ Euler angles");
    let pressed = |name: &str| {
        of("toggle button", name)["states"]
            .as_array()
            .unwrap()
            .contains(&serde_json::json!("pressed"))
    };
    assert!(pressed("The isotropy step, with numbers"), "open: {text}");
    assert!(!pressed("Order matters"), "closed: {text}");

    // The keyboard alone solves one exercise of each kind (Tab, typing, Return; Tab to Next
    // and Space), and each control it types in shows a focus ring all round.
    let keyboard = scenario("keyboard");
    let solved = keyboard["exercises"].as_array().unwrap();
    assert_eq!(solved.len(), 3, "{text}");
    for (step, e) in solved.iter().zip(&exercises) {
        assert_eq!(step["heading"], format!("Practice: {}", e.kind().title()));
        assert!(
            strings(&step["solved"])
                .iter()
                .any(|a| a.starts_with("Solved")),
            "{text}"
        );
        println!("{}: {} Tab presses", e.kind().title(), step["tabs"]);
        // Return in a slider's number field leaves the focus there.
        let kept = &step["focus_kept_after_return"];
        assert!(
            kept.as_array().unwrap().iter().all(|k| k == true),
            "{}: the focus after Return: {kept}",
            e.kind().title()
        );
    }
    for ring in keyboard["rings"].as_array().unwrap() {
        let at = |key: &str| Path::new(ring[key].as_str().unwrap()).to_path_buf();
        let extents: [i64; 4] = serde_json::from_value(ring["extents"].clone()).unwrap();
        let (changed, edge) = focus_ring(&at("focused"), &at("unfocused"), extents);
        println!(
            "{}: the focus changes {changed} px round an edge of {edge} px",
            ring["name"]
        );
        assert!(
            changed * 5 >= edge * 4,
            "{}: a focus ring of {changed} px round an edge of {edge} px",
            ring["name"]
        );
    }
}
