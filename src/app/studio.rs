//! One frame of the window, independent of the window: the egui pass (panel, 3D view, help,
//! shortcuts) and its painting onto any texture view. The window paints it onto its surface;
//! the frame benchmark and the window screenshot onto offscreen textures.
//!
//! For a screen reader the studio keeps each frame's news (what a change of the rotation
//! did, practice's feedback, a lesson step, `ui::announcements`) in a polite live region, and
//! the view describes itself (`ViewPane`).

use super::view_input::{shortcuts, view_area_input};
use super::view_pane::ViewPane;
use crate::export::figure::{Destination, render_figure};
use crate::figure_format::OutputFormat;
use crate::input::figure_options::{FigureOptions, FigureSpec, parse_size};
use crate::render::egui_painter::{EguiPainter, Screen};
use crate::render::{FigureRenderer, GpuContext};
use crate::ui::announcements::Announcer;
use crate::ui::view_words::announce;
use crate::ui::{PanelState, help_window, panel};
use std::path::PathBuf;

/// A texture that a whole frame can be painted onto offscreen and read back from (the
/// window's screenshot, the frame benchmark, tests).
pub fn frame_texture(
    device: &wgpu::Device,
    format: wgpu::TextureFormat,
    size: [u32; 2],
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some("offscreen frame"),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    })
}

/// Why the screenshot button wrote nothing.
#[derive(Debug, thiserror::Error)]
pub enum ScreenshotError {
    #[error(transparent)]
    Size(#[from] crate::input::InputError),
    #[error(transparent)]
    Figure(#[from] crate::export::ExportError),
}

impl ScreenshotError {
    /// Whether the figure is only still on its way back from the GPU (a renderer that does
    /// not wait, the web page's): asked for again at a later frame, it comes.
    pub fn still_coming(&self) -> bool {
        matches!(
            self,
            ScreenshotError::Figure(crate::export::ExportError::Render(
                crate::render::RenderError::NotYetRead
            ))
        )
    }
}

/// The egui pass of one frame, ready to paint.
pub struct UiFrame {
    jobs: Vec<egui::ClippedPrimitive>,
    screen: Screen,
    /// The textures egui frees once this frame is painted.
    freed: Vec<egui::TextureId>,
    pub platform_output: egui::PlatformOutput,
    /// How soon egui wants the next frame.
    pub repaint_delay: std::time::Duration,
    pub quit: bool,
    /// Whether the window should be full screen (F11, presenter mode).
    pub fullscreen: bool,
}

pub struct Studio {
    pub state: PanelState,
    pub ctx: egui::Context,
    pub figures: FigureRenderer,
    egui_painter: EguiPainter,
    pane: ViewPane,
    last_time: Option<f64>,
    /// Where the screenshot button writes (the current directory by default).
    pub screenshot_dir: PathBuf,
    /// The live region: what it heard last frame and the last news ("θ = 46°; Q moves to
    /// (0.62, 0.36, 0.69)").
    pub announcer: Announcer,
}

/// The window's fonts and looks, light (the default) and dark (presenter mode's), on `ctx`:
/// shared with the tests that measure what the panel paints.
pub fn set_up_style(ctx: &egui::Context) {
    crate::render::fonts::install(ctx);
    ctx.set_theme(egui::Theme::Light);
    // The interface scale is the presenter's (Ctrl+= and so on, in view_input).
    ctx.options_mut(|o| o.zoom_with_keyboard = false);
    for theme in [egui::Theme::Light, egui::Theme::Dark] {
        ctx.style_mut_of(theme, |style| {
            for font in style.text_styles.values_mut() {
                font.size *= 1.1;
            }
        });
    }
    // Every text keeps WCAG AA's 4.5:1 (tests/contrast.rs): egui's weak grey (hints, the
    // fields' examples) is 2.9:1 on its light panel, a disabled button's text (the first
    // step's Previous, which says there is none before) 2.6:1, its error red 4.0:1 on light
    // and 4.3:1 on dark, its warning orange (practice's "not yet") 2.8:1 on light.
    for theme in [egui::Theme::Light, egui::Theme::Dark] {
        ctx.style_mut_of(theme, |style| {
            let visuals = &mut style.visuals;
            visuals.disabled_alpha = 0.85;
            if theme == egui::Theme::Light {
                visuals.weak_text_color = Some(egui::Color32::from_gray(100));
                visuals.error_fg_color = egui::Color32::from_rgb(190, 0, 0);
                visuals.warn_fg_color = egui::Color32::from_rgb(165, 70, 0);
            } else {
                visuals.error_fg_color = egui::Color32::from_rgb(255, 120, 120);
            }
        });
    }
    // An unchecked box, an unchecked radio button and a slider's rail are painted in the
    // widgets' bg_fill: egui's is 1.18:1 against its panel. WCAG 1.4.11 asks 3:1 of a
    // control's boundary (tests/contrast.rs measures it).
    for (theme, [inactive, hovered, active]) in [
        (egui::Theme::Light, [140, 125, 110]),
        (egui::Theme::Dark, [110, 125, 140]),
    ] {
        ctx.style_mut_of(theme, |style| {
            let widgets = &mut style.visuals.widgets;
            widgets.inactive.bg_fill = egui::Color32::from_gray(inactive);
            widgets.hovered.bg_fill = egui::Color32::from_gray(hovered);
            widgets.active.bg_fill = egui::Color32::from_gray(active);
        });
    }
    // A text field is painted in the text-edit colour, 1.05:1 against the panel, with no
    // outline until it has the focus: its boundary gets an outline of 3:1 and more (the
    // buttons, which share the style, get it too).
    // The line between the panel and the view is the splitter, a Tab stop: egui draws it,
    // and the separators, in a grey of 1.75:1; 3:1 and more, as for any control's boundary.
    for (theme, outline, line) in [
        (egui::Theme::Light, 118, 140),
        (egui::Theme::Dark, 130, 110),
    ] {
        ctx.style_mut_of(theme, |style| {
            let widgets = &mut style.visuals.widgets;
            widgets.inactive.bg_stroke = egui::Stroke::new(1.0, egui::Color32::from_gray(outline));
            widgets.noninteractive.bg_stroke.color = egui::Color32::from_gray(line);
        });
    }
    // The dark theme is presenter mode's: near-white text, not egui's grey, for contrast
    // on a projector.
    ctx.style_mut_of(egui::Theme::Dark, |style| {
        style.visuals.override_text_color = Some(egui::Color32::from_gray(236));
    });
}

/// Before a frame's egui pass, on the window and on the web page alike: the animation
/// moved on to `now` (seconds; `last_time` keeps the frame before's), the interface's
/// scale and its theme set (presenter mode's dark one).
pub fn before_frame(
    state: &mut PanelState,
    ctx: &egui::Context,
    last_time: &mut Option<f64>,
    now: Option<f64>,
) {
    if let (Some(now), Some(before)) = (now, *last_time) {
        state.animation.advance((now - before).clamp(0.0, 0.25));
    }
    *last_time = now;
    crate::ui::touch::notice_fingers(ctx);
    if ctx.zoom_factor() != state.presenter.ui_scale {
        ctx.set_zoom_factor(state.presenter.ui_scale);
    }
    // In presenter mode the panel goes dark with the view, for contrast on a projector.
    let theme = if state.presenter.on {
        egui::Theme::Dark
    } else {
        egui::Theme::Light
    };
    if ctx.theme() != theme {
        ctx.set_theme(theme);
    }
}

/// A frame's egui content, on the window and on the web page alike: the panel, the 3D view
/// (`under_view` paints first in its rectangle: the web page's picture of it), the help,
/// the shortcuts, and the live region saying the frame's news. Returns whether the
/// user asked to quit.
/// The window's title, in its title bar and to a screen reader.
pub const WINDOW_TITLE: &str = "eulerlab — Euler angles and Euler's theorem (ME/SE 740, lecture 9)";

pub fn studio_ui(
    state: &mut PanelState,
    pane: &mut ViewPane,
    announcer: &mut Announcer,
    ui: &mut egui::Ui,
    under_view: impl FnOnce(&egui::Painter, egui::Rect),
) -> bool {
    // The window's node in the accessibility tree is named as its title bar is.
    ui.ctx()
        .accesskit_node_builder(egui::accesskit_root_id(), |node| {
            node.set_label(WINDOW_TITLE)
        });
    let screen = ui.max_rect();
    if is_upright(screen.size()) {
        panel_below(state, ui, screen.height());
    } else if !state.presenter.panel_hidden {
        // Presenter mode's panel has its own width, in its larger points: about two
        // fifths of a 1280-pixel screen at the presenter's scale.
        let (id, width) = if state.presenter.on {
            ("panel (presenter)", 290.0)
        } else {
            ("panel", 400.0)
        };
        arrows_move_the_splitter(ui, id);
        egui::Panel::left(id)
            .resizable(true)
            .default_size(width)
            .size_range(200.0..=width.max(600.0))
            .show(ui, |ui| panel(state, ui));
    }
    egui::CentralPanel::no_frame().show(ui, |ui| {
        let rect = ui.max_rect();
        under_view(ui.painter(), rect);
        view_area_input(state, ui, rect);
        pane.show(ui, rect, &state.shown());
    });
    let ctx = ui.ctx().clone();
    ring_the_focus(&ctx);
    let in_page = state.page.is_some();
    help_window(&ctx, &mut state.show_help, in_page);
    let quit = shortcuts(state, &ctx).quit;
    // After the keys, so that the region says this frame's news in this frame.
    if let Some(text) = announcer.hear(state) {
        announce(&ctx, text);
    }
    quit
}

/// An outline round whatever has the keyboard's focus (WCAG 2.4.7), over egui's own marks:
/// a section's header only darkened its text (1.9:1), the panel's splitter showed nothing.
/// In the selection's stroke, 3:1 and more against the panel in both themes, two points out.
fn ring_the_focus(ctx: &egui::Context) {
    let Some(focused) = ctx.memory(|m| m.focused()) else {
        return;
    };
    let Some(response) = ctx.read_response(focused) else {
        return;
    };
    let rect = response.interact_rect;
    if !rect.is_positive() {
        return;
    }
    let stroke = ctx.global_style().visuals.selection.stroke;
    let stroke = egui::Stroke::new(stroke.width.max(2.0), stroke.color);
    ctx.layer_painter(egui::LayerId::new(
        egui::Order::Foreground,
        egui::Id::unique("focus ring"),
    ))
    .rect_stroke(rect.expand(2.0), 3.0, stroke, egui::StrokeKind::Outside);
}

/// The arrow keys move the splitter of the panel `id` (shown next in `ui`) while it has the
/// focus: egui makes it a Tab stop that only a screen reader's increment and decrement
/// move. Right and Up widen the panel, Left and Down narrow it, as those requests do.
fn arrows_move_the_splitter(ui: &egui::Ui, id: &str) {
    use egui::accesskit::{Action, ActionRequest, TreeId};
    // egui's own naming of a panel's resize handle (`containers::panel`).
    let splitter = ui.scope_id().with(id).with("__resize");
    let ctx = ui.ctx();
    if !ctx.memory(|m| m.has_focus(splitter)) {
        return;
    }
    for (key, action) in [
        (egui::Key::ArrowRight, Action::Increment),
        (egui::Key::ArrowUp, Action::Increment),
        (egui::Key::ArrowLeft, Action::Decrement),
        (egui::Key::ArrowDown, Action::Decrement),
    ] {
        while ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, key)) {
            let request = ActionRequest {
                action,
                target_tree: TreeId::ROOT,
                target_node: splitter.accesskit_id(),
                data: None,
            };
            ctx.input_mut(|i| i.events.push(egui::Event::AccessKitActionRequest(request)));
        }
    }
}

/// Below this width (in points), on a screen taller than it is wide, the panel goes under
/// the view: a phone held upright, where a panel beside the view left no room for it.
pub const UPRIGHT_WIDTH: f32 = 700.0;

/// The share of an upright screen the panel takes at most: the view keeps the rest.
pub const UPRIGHT_PANEL_SHARE: f32 = 0.45;

/// The buttons that show and hide the panel under the view.
pub const HIDE_PANEL: &str = "▾ Hide the panel";
pub const SHOW_PANEL: &str = "▴ Show the panel";

/// Whether a screen of `size` points is laid out upright: the view on top, the panel below.
pub fn is_upright(size: egui::Vec2) -> bool {
    size.x < UPRIGHT_WIDTH && size.y > size.x
}

/// The panel on an upright screen: under the view, at most `UPRIGHT_PANEL_SHARE` of its
/// `height`, scrolled on its own (a drag there never moves the view), with a button that
/// shows and hides it (F9, which does the same, needs a keyboard).
fn panel_below(state: &mut PanelState, ui: &mut egui::Ui, height: f32) {
    let open = !state.presenter.panel_hidden;
    arrows_move_the_splitter(ui, "panel (upright)");
    // Two panels, so that the open one keeps the size it was dragged to while hidden.
    let bar = if open {
        egui::Panel::bottom("panel (upright)")
            .resizable(true)
            .default_size(height * UPRIGHT_PANEL_SHARE)
            .size_range(80.0..=height * UPRIGHT_PANEL_SHARE)
    } else {
        let button = ui.spacing().interact_size.y;
        egui::Panel::bottom("panel (upright, hidden)").exact_size(button + 12.0)
    };
    bar.show(ui, |ui| {
        let label = if open { HIDE_PANEL } else { SHOW_PANEL };
        if ui.button(label).clicked() {
            state.presenter.panel_hidden = open;
        }
        if open {
            panel(state, ui);
        }
    });
}

impl Studio {
    /// A studio on `gpu`, painting onto textures of `output_format`: best a plain one, in
    /// which egui blends as it is designed to (the 3D view is encoded into either).
    pub fn new(gpu: GpuContext, output_format: wgpu::TextureFormat, state: PanelState) -> Studio {
        let egui_painter = EguiPainter::new(&gpu.device, output_format);
        let pane = ViewPane::new(&gpu, output_format, gpu.default_sample_count());
        let ctx = egui::Context::default();
        set_up_style(&ctx);
        Studio {
            state,
            ctx,
            figures: FigureRenderer::new(gpu),
            egui_painter,
            pane,
            last_time: None,
            screenshot_dir: PathBuf::from("."),
            announcer: Announcer::default(),
        }
    }

    /// Runs the UI for one frame of `size_in_pixels`.
    pub fn run_ui(&mut self, raw_input: egui::RawInput, size_in_pixels: [u32; 2]) -> UiFrame {
        before_frame(
            &mut self.state,
            &self.ctx,
            &mut self.last_time,
            raw_input.time,
        );
        let (state, pane, announcer) = (&mut self.state, &mut self.pane, &mut self.announcer);
        let mut quit = false;
        let output = self.ctx.run_ui(raw_input, |ui| {
            quit = studio_ui(state, pane, announcer, ui, |_, _| {});
        });
        if std::mem::take(&mut self.state.screenshot_requested) {
            self.state.status = Some(match self.screenshot() {
                Ok(path) => format!("wrote {}", path.display()),
                Err(e) => format!("screenshot failed: {e:#}"),
            });
        }
        let mut textures = output.textures_delta;
        let freed = self.egui_painter.set_textures(
            &self.figures.gpu.device,
            &self.figures.gpu.queue,
            &mut textures,
        );
        let jobs = self.ctx.tessellate(output.shapes, output.pixels_per_point);
        let repaint_delay = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map_or(std::time::Duration::MAX, |v| v.repaint_delay);
        UiFrame {
            jobs,
            screen: Screen {
                size_in_pixels,
                pixels_per_point: output.pixels_per_point,
            },
            freed,
            platform_output: output.platform_output,
            repaint_delay: if self.state.animation.playing {
                std::time::Duration::ZERO
            } else {
                repaint_delay
            },
            quit,
            fullscreen: self.state.presenter.fullscreen,
        }
    }

    /// The 3D view in words, as its accessible description says it (after a frame).
    pub fn view_description(&self) -> Option<&crate::scene::describe::Description> {
        self.pane.description()
    }

    /// Paints a frame onto `target` (a texture of the output format and the frame's size,
    /// usable as a render attachment): the 3D view first, then the
    /// panel and the labels over it.
    pub fn paint(&mut self, frame: &UiFrame, target_texture: &wgpu::Texture) {
        let gpu = &self.figures.gpu;
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        self.pane.encode(
            gpu,
            &mut encoder,
            target_texture,
            frame.screen.size_in_pixels,
        );
        let target = &target_texture.create_view(&Default::default());
        self.egui_painter
            .prepare(&gpu.device, &gpu.queue, &frame.jobs, frame.screen);
        {
            let mut pass = crate::render::passes::overlay_pass(&mut encoder, target, "panel");
            self.egui_painter.paint(&mut pass);
        }
        gpu.queue.submit([encoder.finish()]);
        self.egui_painter.free_textures(&frame.freed);
    }

    /// Writes the current view as a PNG through the headless path (`render`'s own, with its
    /// provenance), at the panel's size; returns the file written.
    pub fn screenshot(&mut self) -> Result<PathBuf, ScreenshotError> {
        let path = (1..)
            .map(|n| {
                self.screenshot_dir
                    .join(format!("eulerlab-screenshot-{n:03}.png"))
            })
            .find(|p| !p.exists())
            .expect("a free name");
        view_figure(&self.state, &mut self.figures, OutputFormat::Png, &path)?.write()?;
        Ok(path)
    }
}

/// The figure of the view in use, as `render` draws it (with its provenance) in `format` at
/// the panel's size, to be written at `path`: the window's screenshot, the web page's
/// downloads.
pub fn view_figure(
    state: &PanelState,
    figures: &mut impl crate::export::figure::RendererSource,
    format: OutputFormat,
    path: &std::path::Path,
) -> Result<crate::export::figure::FinishedFigure, ScreenshotError> {
    let (width, height) = parse_size("screenshot size", &state.screenshot_size)?;
    let spec = FigureSpec {
        params: state.shown(),
        width,
        height,
        scale: 1.0,
        msaa: None,
        format: None,
        tikz_standalone: false,
        print_width: None,
        animation: None,
        warnings: Vec::new(),
    };
    let to = Destination {
        path,
        format,
        annotations: None,
    };
    Ok(render_figure(
        figures,
        &FigureOptions::default(),
        &spec,
        &to,
        &mut || {},
    )?)
}
