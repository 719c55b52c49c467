//! The real window: under a display (CI runs the tests under Xvfb) it renders its frames with
//! the panel and the view, saves the whole window and closes; without one it says so in one
//! line, points to `eulerlab render`, and exits with status 1.

mod common;

use std::process::Command;

fn eulerlab() -> Command {
    Command::new(env!("CARGO_BIN_EXE_eulerlab"))
}

#[test]
fn without_a_display_it_says_so_and_points_to_render() {
    let out = eulerlab()
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("no display") && err.contains("eulerlab render"),
        "{err}"
    );
}

#[test]
fn bad_view_flags_are_input_errors() {
    assert_input_errors(&[
        (&["view", "--zyz", "1,2"][..], "--zyz"),
        (&["view", "--window-size", "0x10"], "--window-size"),
        (
            &[
                "view",
                "--screenshot",
                "/nonexistent-dir/w.png",
                "--exit-after-frames",
                "1",
            ],
            "does not exist",
        ),
        (&["view", "--screenshot", "w.png"], "--exit-after-frames"),
        (
            &["view", "--play", "spin"],
            "--play: unknown animation 'spin'",
        ),
        (&["view", "--repeat"], "--play"),
        // What only render uses is refused, not silently dropped.
        (&["view", "--scale", "2"], "--scale: goes with render"),
        (&["view", "--msaa", "4"], "--msaa: goes with render"),
        (&["view", "--width", "8cm"], "--width: goes with render"),
        (&["view", "--format", "svg"], "--format: goes with render"),
    ]);
}

/// Each command fails as bad input must: status 2 and one line on stderr naming what is
/// wrong (checked before any window opens, so without a display too).
fn assert_input_errors(cases: &[(&[&str], &str)]) {
    for (args, needle) in cases {
        let out = eulerlab()
            .env_remove("DISPLAY")
            .args(*args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
    }
}

/// Opens the real window with `args` at `size`, lets it draw `frames` frames, and returns the
/// screenshot it saves, kept as `target/tmp/NAME`.
fn window_screenshot(args: &[&str], size: &str, frames: u32, name: &str) -> image::RgbaImage {
    let png = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let out = eulerlab()
        .args(args)
        .args([
            "--window-size",
            size,
            "--exit-after-frames",
            &frames.to_string(),
        ])
        .arg("--screenshot")
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    image::open(&png).unwrap().to_rgba8()
}

/// Whether there is a display to open `what` on; without one it says why (and fails under
/// `EULERLAB_REQUIRE_TOOLS=1`, where CI runs the tests under Xvfb).
fn display_for(what: &str) -> bool {
    if std::env::var_os("DISPLAY").is_some() {
        return true;
    }
    assert!(
        !common::tools_required(),
        "no DISPLAY, and EULERLAB_REQUIRE_TOOLS=1: run the tests under Xvfb"
    );
    println!("no DISPLAY: {what} is not opened (run under xvfb-run -a -s -noreset)");
    false
}

/// Opens the real window on `backend` (as `WGPU_BACKEND` names it), lets it draw its
/// frames, and checks the screenshot it saves: kept as `target/tmp/window-BACKEND.png`.
fn open_the_window_on(backend: &str) -> image::RgbaImage {
    let png =
        std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("window-{backend}.png"));
    common::window_screenshot(eulerlab(), backend, &[], (1024, 640), 5, &png);
    let bytes = std::fs::read(&png).unwrap();
    image::load_from_memory(&bytes).unwrap().to_rgba8()
}

/// What a window screenshot must show: the panel's text on the left, the sphere in the view.
fn assert_panel_and_view(image: &image::RgbaImage) {
    assert_eq!(
        (image.width(), image.height()),
        (1024, 640),
        "physical size at scale 1"
    );
    common::assert_panel_and_sphere(image, 300, (700, 330));
}

/// Under a display the window opens on GL and on Vulkan (each backend wgpu offers here) and
/// draws the same picture on both; a display that cannot be opened fails the test. Without
/// any display (a plain `cargo test`), what is checked instead is the no-display message.
#[test]
fn the_window_opens_on_gl_and_on_vulkan_and_saves_what_it_draws() {
    if std::env::var_os("DISPLAY").is_none() {
        assert!(
            !common::tools_required(),
            "no DISPLAY, and EULERLAB_REQUIRE_TOOLS=1: run the tests under Xvfb (xvfb-run -a -s -noreset cargo test)"
        );
        println!(
            "no DISPLAY: the real window is not opened (run under xvfb-run -a -s -noreset, as .ci/run does); checking the no-display message instead"
        );
        without_a_display_it_says_so_and_points_to_render();
        return;
    }
    let mut screenshots = Vec::new();
    for (backend, backends) in [
        ("gl", wgpu::Backends::GL),
        ("vulkan", wgpu::Backends::VULKAN),
    ] {
        if eulerlab::render::GpuContext::headless_on(&[backends]).is_err() {
            assert!(
                !common::tools_required(),
                "no {backend} adapter (apt-get install mesa-vulkan-drivers libegl-mesa0) and EULERLAB_REQUIRE_TOOLS=1"
            );
            println!(
                "skipped on {backend}: no adapter (apt-get install mesa-vulkan-drivers libegl-mesa0)"
            );
            continue;
        }
        let image = open_the_window_on(backend);
        assert_panel_and_view(&image);
        screenshots.push(image);
    }
    assert!(
        !screenshots.is_empty(),
        "a display, but no backend to draw on"
    );
    if let [a, b] = &screenshots[..] {
        let off = a
            .pixels()
            .zip(b.pixels())
            .filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > 32))
            .count();
        assert!(
            off * 200 < (a.width() * a.height()) as usize,
            "GL and Vulkan windows differ in {off} pixels"
        );
    }
}

/// A display that is named but cannot be opened is an error (status 1, one line), not a
/// window test that passes without having opened anything.
#[test]
fn a_display_that_cannot_be_opened_is_an_error() {
    let out = eulerlab()
        .env("DISPLAY", ":93")
        .env_remove("WAYLAND_DISPLAY")
        .args(["view", "--exit-after-frames", "1"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("no display"), "{err}");
}

/// One frame of the window's UI, drawn offscreen (no window needed).
fn studio_frame(studio: &mut eulerlab::app::Studio) {
    let size = [640u32, 400];
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(640.0, 400.0),
        )),
        ..Default::default()
    };
    let frame = studio.run_ui(input, size);
    let target = eulerlab::app::studio::frame_texture(
        &studio.figures.gpu.device,
        wgpu::TextureFormat::Rgba8Unorm,
        size,
    );
    studio.paint(&frame, &target);
}

#[test]
fn the_screenshot_button_writes_the_view_with_provenance() {
    use eulerlab::render::gpu::GpuContext;
    let gpu = GpuContext::headless().expect("an adapter (Mesa's software ones do)");
    let mut studio = eulerlab::app::Studio::new(
        gpu,
        wgpu::TextureFormat::Rgba8Unorm,
        eulerlab::ui::PanelState::default(),
    );
    let dir = tempfile::tempdir().unwrap();
    studio.screenshot_dir = dir.path().to_path_buf();
    studio.state.screenshot_size = "0x5".into();
    studio.state.screenshot_requested = true;
    studio_frame(&mut studio);
    let status = studio.state.status.clone().unwrap();
    assert!(
        status.starts_with("screenshot failed: screenshot size: '0x5' has a zero side"),
        "{status}"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);

    studio.state.screenshot_size = "320x240".into();
    studio.state.screenshot_requested = true;
    studio_frame(&mut studio);
    let path = dir.path().join("eulerlab-screenshot-001.png");
    assert_eq!(
        studio.state.status.as_deref(),
        Some(format!("wrote {}", path.display()).as_str())
    );
    let bytes = std::fs::read(&path).unwrap();
    let image = image::load_from_memory(&bytes).unwrap();
    assert_eq!((image.width(), image.height()), (320, 240));
    let chunks = eulerlab::export::png::read_text_chunks(&bytes).unwrap();
    assert!(chunks.iter().any(|(k, _)| k == "eulerlab:params"));
}

/// `eulerlab practice` opens the window in Practice mode: under a display, a screenshot of
/// each kind, kept as `target/tmp/practice-KIND.png`; without one, the no-display message.
#[test]
fn practice_opens_each_kind_and_saves_what_it_draws() {
    if !display_for("practice's window") {
        return;
    }
    for kind in ["find-angles", "read-matrix", "predict-q"] {
        let args = ["practice", "--kind", kind, "--seed", "3"];
        let image = window_screenshot(&args, "1024x640", 5, &format!("practice-{kind}.png"));
        assert_panel_and_view(&image);
    }
}

#[test]
fn bad_practice_flags_are_input_errors() {
    assert_input_errors(&[
        (
            &["practice", "--kind", "angles"][..],
            "--kind: unknown kind 'angles'",
        ),
        (
            &["practice", "--seed", "abc"][..],
            "--seed: 'abc' is not a whole number",
        ),
        (
            &["practice", "--seed", "-1"][..],
            "--seed: '-1' is not a whole number",
        ),
        (
            &["practice", "--screenshot", "p.png"][..],
            "--exit-after-frames",
        ),
        (
            &["practice", "--window-size", "0x5", "--kind", "all"][..],
            "--window-size",
        ),
    ]);
}

/// `eulerlab lesson --step K` opens the window at step K: under a display, a screenshot of
/// every step, kept as `target/tmp/lesson-K.png`.
#[test]
fn the_lesson_opens_at_every_step_and_saves_what_it_draws() {
    if !display_for("the lesson's window") {
        return;
    }
    for step in 1..=eulerlab::lesson::Lesson::built_in().len() {
        let step_text = step.to_string();
        let plain = ["lesson", "--step", step_text.as_str()];
        let png = format!("lesson-{step}.png");
        assert_panel_and_view(&window_screenshot(&plain, "1024x640", 5, &png));
        // And as a projected slide: presenter mode, full screen on the display.
        let slide = ["lesson", "--step", step_text.as_str(), "--presenter"];
        let png = format!("lesson-{step}-presenter.png");
        let image = window_screenshot(&slide, "1280x800", 8, &png);
        assert!(
            image.width() >= 1280 && image.height() >= 800,
            "{:?}",
            image.dimensions()
        );
        // Dark, with light text in the panel (the high-contrast choice).
        let light_text = (0..image.width() / 3)
            .flat_map(|x| (0..image.height()).map(move |y| (x, y)))
            .filter(|&(x, y)| image.get_pixel(x, y).0[0] > 200)
            .count();
        assert!(
            light_text > 2000,
            "step {step}: {light_text} light pixels in the panel"
        );
    }
}

#[test]
fn bad_lesson_flags_are_input_errors() {
    assert_input_errors(&[
        (
            &["lesson", "--step", "0"][..],
            "--step: '0' is not a step: give 1 to 12",
        ),
        (
            &["lesson", "--step", "99"][..],
            "--step: '99' is not a step: give 1 to 12",
        ),
        (
            &["lesson", "--step", "two"][..],
            "--step: 'two' is not a step",
        ),
        (
            &["lesson", "--slide", "2"][..],
            "unexpected argument '--slide'",
        ),
        (&["lesson", "--zyz", "1,2"][..], "--zyz: expected 3 numbers"),
    ]);
}
