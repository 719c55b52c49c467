//! The window's text is as crisp as the figures' (issue 25): the 3D labels' halo, in the
//! background's colour, leaves the background round each glyph as it was (no grey ring on
//! white, no light one on the presenter's dark), in the real window on GL and on Vulkan, in
//! the light theme and in presenter mode, as in `render`'s figures; the panel's text (which
//! has no halo) stands on egui's own fill; and the measure is shown to catch what an sRGB
//! frame paints. The numbers are printed: `cargo test --test window_text -- --nocapture`
//! (the real window under `xvfb-run`, or on `DISPLAY`).
//!
//! How it is measured: the same frame twice, with the labels and without (`--hide labels`
//! draws the same 3D picture). The labels' ink is what differs by more than `INK` levels from
//! the background and (off the plain background) from the frame without them; the pixels
//! that are the plain background in the frame without labels and lie 2 to 6 pixels from any
//! ink (past a glyph's own anti-aliasing, through the halo's reach and beyond) must still be
//! the background in the frame with them, within `TOLERANCE` levels.

mod common;

use eulerlab::app::Studio;
use eulerlab::render::GpuContext;
use image::RgbaImage;
use std::path::{Path, PathBuf};
use std::process::Command;

/// A pixel differing from the background by more than this (in some channel) is ink.
const INK: u8 = 96;
/// How far (levels, in any channel) a pixel of the ring may be from the background.
const TOLERANCE: u8 = 2;
/// The ring: pixels of the plain background at least `RING.0` and at most `RING.1` pixels
/// (the larger of the two distances along x and y) from the nearest ink.
const RING: (usize, usize) = (2, 6);

/// What the labels leave round their glyphs where they stand on the plain background.
#[derive(Clone, Copy, Debug)]
struct Ring {
    background: [u8; 3],
    /// Pixels of the labels' ink.
    ink: usize,
    /// Pixels of the plain background in the ring round that ink.
    ring: usize,
    /// The largest difference from the background in the ring (levels, any channel).
    worst: u8,
    /// How many of the ring's pixels differ by more than `TOLERANCE`.
    off: usize,
}

impl std::fmt::Display for Ring {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "background {:?}: {} ink pixels, {} ring pixels ({}–{} px out), the farthest {} levels from the background, {} by more than {TOLERANCE}",
            self.background, self.ink, self.ring, RING.0, RING.1, self.worst, self.off
        )
    }
}

fn rgb(image: &RgbaImage, x: u32, y: u32) -> [u8; 3] {
    let [r, g, b, _] = image.get_pixel(x, y).0;
    [r, g, b]
}

fn difference(a: [u8; 3], b: [u8; 3]) -> u8 {
    (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap()
}

/// Which pixels lie within `r` pixels (along x and along y) of a pixel of `mask`.
fn within(mask: &[bool], width: usize, r: usize) -> Vec<bool> {
    let height = mask.len() / width;
    let mut rows = vec![false; mask.len()];
    for y in 0..height {
        for x in 0..width {
            let (a, b) = (x.saturating_sub(r), (x + r).min(width - 1));
            rows[y * width + x] = (a..=b).any(|i| mask[y * width + i]);
        }
    }
    let mut out = vec![false; mask.len()];
    for y in 0..height {
        let (a, b) = (y.saturating_sub(r), (y + r).min(height - 1));
        for x in 0..width {
            out[y * width + x] = (a..=b).any(|j| rows[j * width + x]);
        }
    }
    out
}

/// The columns of the 3D view: right of the panel, where the top and bottom rows of the
/// frame without labels are the background.
fn view_left(unlabelled: &RgbaImage, background: [u8; 3]) -> u32 {
    let (w, h) = unlabelled.dimensions();
    [0, h - 1]
        .into_iter()
        .map(|y| {
            let mut x = w;
            while x > 0 && rgb(unlabelled, x - 1, y) == background {
                x -= 1;
            }
            x
        })
        .max()
        .unwrap()
        + 2
}

/// The most common colour of the right half of `image`: the 3D view's background.
fn background_of(image: &RgbaImage) -> [u8; 3] {
    let mut counts = std::collections::HashMap::new();
    for y in 0..image.height() {
        for x in image.width() / 2..image.width() {
            *counts.entry(rgb(image, x, y)).or_insert(0usize) += 1;
        }
    }
    counts.into_iter().max_by_key(|&(_, n)| n).unwrap().0
}

/// The ring round the labels of `labelled`, against the same frame without them, in the 3D
/// view (the panel, left of it, is left out; for a figure, all of it).
fn ring(labelled: &RgbaImage, unlabelled: &RgbaImage, whole: bool) -> Ring {
    assert_eq!(labelled.dimensions(), unlabelled.dimensions());
    let background = background_of(unlabelled);
    let left = if whole {
        0
    } else {
        view_left(unlabelled, background)
    };
    let (w, h) = labelled.dimensions();
    let width = (w - left) as usize;
    let pixels = |image: &RgbaImage| -> Vec<[u8; 3]> {
        (0..h)
            .flat_map(|y| (left..w).map(move |x| (x, y)))
            .map(|(x, y)| rgb(image, x, y))
            .collect()
    };
    let (with, without) = (pixels(labelled), pixels(unlabelled));
    let plain: Vec<bool> = without.iter().map(|&p| p == background).collect();
    // The labels' own paint (a glyph, a leader line), on the background or over the
    // picture: far from the background and from what was there.
    let ink: Vec<bool> = (0..with.len())
        .map(|i| {
            difference(with[i], background) > INK
                && (plain[i] || difference(with[i], without[i]) > INK)
        })
        .collect();
    let (near, reach) = (within(&ink, width, RING.0 - 1), within(&ink, width, RING.1));
    let mut out = Ring {
        background,
        ink: ink.iter().filter(|&&i| i).count(),
        ring: 0,
        worst: 0,
        off: 0,
    };
    for i in 0..with.len() {
        if plain[i] && reach[i] && !near[i] {
            let d = difference(with[i], background);
            out.ring += 1;
            out.worst = out.worst.max(d);
            out.off += usize::from(d > TOLERANCE);
        }
    }
    out
}

/// The panel's text, which has no halo: its fill (the most common colour left of the view)
/// and how many pixels of it differ from the fill by more than `INK`.
#[derive(Clone, Copy, Debug)]
struct Panel {
    fill: [u8; 3],
    ink: usize,
}

impl std::fmt::Display for Panel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "panel fill {:?}, {} pixels of text", self.fill, self.ink)
    }
}

fn panel(image: &RgbaImage, unlabelled: &RgbaImage) -> Panel {
    let right = view_left(unlabelled, background_of(unlabelled)).saturating_sub(24);
    let pixels: Vec<[u8; 3]> = (0..image.height())
        .flat_map(|y| (0..right).map(move |x| (x, y)))
        .map(|(x, y)| rgb(image, x, y))
        .collect();
    let mut counts = std::collections::HashMap::new();
    for &p in &pixels {
        *counts.entry(p).or_insert(0usize) += 1;
    }
    let fill = counts.into_iter().max_by_key(|&(_, n)| n).unwrap().0;
    let ink = pixels
        .iter()
        .filter(|&&p| difference(p, fill) > INK)
        .count();
    Panel { fill, ink }
}

/// The fill egui gives the panel in this theme (the presenter's is dark).
fn egui_panel_fill(presenter: bool) -> [u8; 3] {
    let visuals = if presenter {
        egui::Visuals::dark()
    } else {
        egui::Visuals::light()
    };
    let [r, g, b, _] = visuals.panel_fill.to_array();
    [r, g, b]
}

/// The backends to measure on, each with the name `WGPU_BACKEND` gives it; one without an
/// adapter here is skipped with a line (a failure under `EULERLAB_REQUIRE_TOOLS=1`).
fn backends() -> Vec<(&'static str, wgpu::Backends)> {
    [
        ("gl", wgpu::Backends::GL),
        ("vulkan", wgpu::Backends::VULKAN),
    ]
    .into_iter()
    .filter(|&(name, backends)| {
        let found = GpuContext::headless_on(&[backends]).is_ok();
        if !found {
            assert!(
                !common::tools_required(),
                "no {name} adapter (apt-get install mesa-vulkan-drivers libegl-mesa0) and EULERLAB_REQUIRE_TOOLS=1"
            );
            println!(
                "skipped on {name}: no adapter (apt-get install mesa-vulkan-drivers libegl-mesa0)"
            );
        }
        found
    })
    .collect()
}

fn kept(name: &str) -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR")).join(name)
}

/// The window's size, and (under `xvfb-run`) its screen's: presenter mode's full screen is
/// then the same size.
const WINDOW: (u32, u32) = (1024, 640);

/// How the real window is opened: on a screen of its own under `xvfb-run` where there is
/// one, else on `DISPLAY`; `None` (with a line saying why) where neither is.
fn display() -> Option<Option<&'static str>> {
    let xvfb = Command::new("sh")
        .args(["-c", "command -v xvfb-run"])
        .output()
        .is_ok_and(|o| o.status.success());
    if xvfb {
        Some(Some("xvfb-run"))
    } else if std::env::var_os("DISPLAY").is_some() {
        Some(None)
    } else {
        common::outside_tool("xvfb-run", "xvfb").map(Some)
    }
}

/// The real window's screenshot on `backend`, with `args` after `view`, and its surface's
/// format (which must be plain: egui blends in it).
fn window_screenshot(
    xvfb: Option<&str>,
    backend: &str,
    args: &[&str],
    name: &str,
) -> (RgbaImage, String) {
    let png = kept(name);
    let eulerlab = env!("CARGO_BIN_EXE_eulerlab");
    let command = match xvfb {
        Some(xvfb) => {
            let mut c = Command::new(xvfb);
            c.args([
                "-a",
                "-s",
                &format!("-screen 0 {}x{}x24 -noreset", WINDOW.0, WINDOW.1),
                eulerlab,
            ]);
            c
        }
        None => Command::new(eulerlab),
    };
    let params = common::window_screenshot(command, backend, args, WINDOW, 8, &png);
    let format = params["format"].as_str().unwrap();
    assert!(
        !format.contains("Srgb"),
        "the window's surface is {format}: egui must paint on a plain one"
    );
    (image::open(&png).unwrap().to_rgba8(), format.to_string())
}

/// The figure's own: `render --zyz 30,45,60` (800×600), light or `--background dark`, with
/// its labels and without, measured as the window is (the reference the window is held to).
fn figure_ring(renderer: &mut eulerlab::render::FigureRenderer, dark: bool) -> Ring {
    let mut options = eulerlab::input::figure_options::FigureOptions::default();
    options.rotation.zyz = Some("30,45,60".into());
    options.background = dark.then(|| "dark".into());
    let mut params = options.resolve().unwrap().params;
    let with = renderer.render(&params, 800, 600, 1.0).unwrap().image;
    params.show.set(eulerlab::scene::Element::Labels, false);
    let without = renderer.render(&params, 800, 600, 1.0).unwrap().image;
    ring(&with, &without, true)
}

/// Issue 25: on GL and on Vulkan, in the light theme and in presenter mode (dark), the real
/// window's 3D labels leave the background round their glyphs as it was, as the figures'
/// do. The numbers are printed (`--nocapture`); the screenshots are kept as
/// `target/tmp/window-text-BACKEND-THEME[-unlabelled].png`.
#[test]
fn the_windows_labels_leave_no_ring_round_their_glyphs_on_gl_and_vulkan_light_and_dark() {
    let Some(xvfb) = display() else {
        return;
    };
    let mut report = Vec::new();
    let mut failed = false;
    for (backend, backends) in backends() {
        let gpu = GpuContext::headless_on(&[backends]).unwrap();
        let mut renderer = eulerlab::render::FigureRenderer::new(gpu);
        for (theme, flags) in [("light", &[][..]), ("presenter", &["--presenter"][..])] {
            let name = format!("window-text-{backend}-{theme}");
            let (with, format) = window_screenshot(xvfb, backend, flags, &format!("{name}.png"));
            let flags_without = [flags, &["--hide", "labels"]].concat();
            let (without, _) = window_screenshot(
                xvfb,
                backend,
                &flags_without,
                &format!("{name}-unlabelled.png"),
            );
            let presenter = theme == "presenter";
            let window = ring(&with, &without, false);
            let figure = figure_ring(&mut renderer, presenter);
            let text = panel(&with, &without);
            report.push(format!(
                "{backend}/{theme}: window ({format}) {window}; {text}"
            ));
            report.push(format!("{backend}/{theme}: figure {figure}"));
            // Enough of each label on the plain background to see a ring, and none; the
            // panel in egui's own fill (an sRGB surface encodes it once more).
            failed |= window.off > 0 || window.ink < 200 || window.ring < 1000 || figure.off > 0;
            failed |= text.fill != egui_panel_fill(presenter);
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(
        !failed,
        "a ring round the window's labels:\n{}",
        report.join("\n")
    );
}

/// One frame of the window's UI on `studio`, painted offscreen onto a frame of `format`.
fn offscreen_frame(studio: &mut Studio, format: wgpu::TextureFormat) -> RgbaImage {
    let size = [WINDOW.0, WINDOW.1];
    let mut image = None;
    // The first frames load the fonts and settle the layout.
    for _ in 0..4 {
        // In points, as egui-winit gives it: the frame's pixels over the interface scale.
        let scale = studio.state.presenter.ui_scale;
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(
                egui::Pos2::ZERO,
                egui::vec2(size[0] as f32, size[1] as f32) / scale,
            )),
            ..Default::default()
        };
        let frame = studio.run_ui(input, size);
        let gpu = &studio.figures.gpu;
        let target = eulerlab::app::studio::frame_texture(&gpu.device, format, size);
        studio.paint(&frame, &target);
        let gpu = &studio.figures.gpu;
        let pixels = eulerlab::render::offscreen::read_texture(
            &gpu.device,
            &gpu.queue,
            &target,
            size[0],
            size[1],
            &mut None,
        )
        .unwrap();
        image = RgbaImage::from_raw(size[0], size[1], pixels);
    }
    image.unwrap()
}

/// The window's frame offscreen on `backends`, `presenter` or not, with its labels or not.
fn studio_picture(
    backends: wgpu::Backends,
    format: wgpu::TextureFormat,
    presenter: bool,
    labels: bool,
) -> RgbaImage {
    use clap::Parser;
    let args = ["eulerlab", "view", "--zyz", "30,45,60"];
    let Some(eulerlab::cli::Command::View(view)) =
        eulerlab::cli::Cli::try_parse_from(args).unwrap().command
    else {
        unreachable!()
    };
    let mut state = eulerlab::cli::view_state(&view.figure).unwrap();
    if presenter {
        state.presenter.toggle(&mut state.params);
    }
    state
        .params
        .show
        .set(eulerlab::scene::Element::Labels, labels);
    let gpu = GpuContext::headless_on(&[backends]).unwrap();
    let mut studio = Studio::new(gpu, format, state);
    offscreen_frame(&mut studio, format)
}

/// The measure sees what an sRGB frame does (the surface the window once had, where egui's
/// sRGB blending is done once more in linear light): painted offscreen onto one, the
/// presenter's labels are ringed in a lighter background, and on white their ink fades (a
/// third fewer pixels of it: thin strokes never reach ink); onto the plain frame the window
/// has now, neither, on every backend here (no display needed). The numbers are printed.
#[test]
fn an_srgb_frame_rings_or_fades_the_labels_and_the_plain_one_does_not() {
    use wgpu::TextureFormat::{Rgba8Unorm, Rgba8UnormSrgb};
    let mut report = Vec::new();
    let mut failed = false;
    for (backend, backends) in backends() {
        for presenter in [false, true] {
            let theme = if presenter { "presenter" } else { "light" };
            let [plain, srgb] = [Rgba8Unorm, Rgba8UnormSrgb].map(|format| {
                let with = studio_picture(backends, format, presenter, true);
                let without = studio_picture(backends, format, presenter, false);
                let name = format!("studio-text-{backend}-{theme}-{format:?}");
                with.save(kept(&format!("{name}.png"))).unwrap();
                without
                    .save(kept(&format!("{name}-unlabelled.png")))
                    .unwrap();
                let measured = ring(&with, &without, false);
                let text = panel(&with, &without);
                report.push(format!(
                    "{backend}/{theme} on {format:?}: {measured}; {text}"
                ));
                (measured, text)
            });
            let ([plain, srgb], fill) = ([plain.0, srgb.0], [plain.1.fill, srgb.1.fill]);
            let egui_fill = egui_panel_fill(presenter);
            failed |= plain.off > 0 || plain.ring < 1000 || fill[0] != egui_fill;
            failed |= fill[1] == egui_fill;
            failed |= if presenter {
                srgb.worst <= 16 || srgb.off < 100
            } else {
                5 * srgb.ink > 4 * plain.ink
            };
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(
        !failed,
        "the plain frame rings its labels, or the sRGB frame's ring is not seen:\n{}",
        report.join("\n")
    );
}
