//! The real window: under a display (CI runs the tests under Xvfb) it renders its frames with
//! the panel and the view, saves the whole window and closes; without one it says so in one
//! line, points to `eulerlab render`, and exits with status 1.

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
    for (args, needle) in [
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
    ] {
        let out = eulerlab().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains(needle) && err.lines().count() == 1,
            "{args:?}: {err}"
        );
    }
}

#[test]
fn the_window_renders_its_panel_and_view_and_saves_them() {
    if std::env::var_os("DISPLAY").is_none() {
        eprintln!(
            "no DISPLAY: the window test runs under Xvfb (xvfb-run -a cargo test, as .ci/run does)"
        );
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("window.png");
    let out = eulerlab()
        .args([
            "view",
            "--zyz",
            "30,45,60",
            "--window-size",
            "1024x640",
            "--exit-after-frames",
            "5",
            "--screenshot",
        ])
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let image = image::open(&png).unwrap().to_rgba8();
    assert_eq!(
        (image.width(), image.height()),
        (1024, 640),
        "physical size at scale 1"
    );
    let distinct: std::collections::HashSet<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    assert!(
        distinct.len() > 200,
        "not blank: {} colours",
        distinct.len()
    );
    // The panel: light, with dark text, on the left.
    let dark_in_panel = (0..300)
        .flat_map(|x| (0..640).map(move |y| (x, y)))
        .filter(|&(x, y)| image.get_pixel(x, y).0[0] < 90)
        .count();
    assert!(
        dark_in_panel > 500,
        "panel text: {dark_in_panel} dark pixels"
    );
    // The sphere: its translucent blue-grey tint in the middle of the view, not the background.
    let view_centre = image.get_pixel(700, 330).0;
    assert!(
        view_centre[2] >= view_centre[0] + 3,
        "sphere tint (blue over red) at the view's centre: {view_centre:?}"
    );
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
        wgpu::TextureFormat::Rgba8UnormSrgb,
        size,
    );
    studio.paint(&frame, &target);
}

#[test]
fn the_screenshot_button_writes_the_view_with_provenance() {
    use eulerlab::render::gpu::{GpuContext, Workload};
    let gpu =
        GpuContext::headless(Workload::OneFigure).expect("an adapter (Mesa's software ones do)");
    let mut studio = eulerlab::app::Studio::new(
        gpu,
        wgpu::TextureFormat::Rgba8UnormSrgb,
        eulerlab::ui::PanelState::default(),
    );
    let dir = tempfile::tempdir().unwrap();
    studio.screenshot_dir = dir.path().to_path_buf();
    studio.state.screenshot_size = "0x5".into();
    studio.state.screenshot_requested = true;
    studio_frame(&mut studio);
    let status = studio.state.status.clone().unwrap();
    assert!(
        status.starts_with("screenshot failed: --size: '0x5' has a zero side"),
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
