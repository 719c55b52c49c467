//! The page's app: the window's studio UI (`eulerlab::app::studio::studio_ui`, the same
//! panel, keys and view), its 3D view drawn by the same `ViewPane` and renderer into a
//! picture that egui shows as an image, and what only a page does: downloads instead of
//! files, the browser's full screen, and a snapshot of itself for the browser tests.

use crate::browser;
use eframe::egui_wgpu;
use eulerlab::app::studio::{before_frame, studio_ui, view_figure};
use eulerlab::app::view_pane::ViewPane;
use eulerlab::export::ExportError;
use eulerlab::export::figure::RendererSource;
use eulerlab::figure_format::OutputFormat;
use eulerlab::render::offscreen::texture;
use eulerlab::render::{COLOR_FORMAT, FigureRenderer, GpuContext};
use eulerlab::ui::PanelState;
use eulerlab::ui::page::download_name;
use std::cell::RefCell;

thread_local! {
    /// The page's state as `page_state()` tells it, written each frame.
    static SNAPSHOT: RefCell<String> = RefCell::new("{}".into());
}

thread_local! {
    /// A download asked for from outside the panel (`download()`), taken at the next frame.
    static ASKED: RefCell<Option<String>> = const { RefCell::new(None) };
    /// The app's egui context, to wake it from outside.
    static CONTEXT: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
    /// Back or Forward changed the page's address since the last frame.
    static RETURNED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// A press on the page, by a finger or not, told to egui before the press itself.
pub fn pressed(by_finger: bool) {
    CONTEXT.with(|c| {
        if let Some(ctx) = c.borrow().as_ref() {
            eulerlab::ui::touch::note_press(ctx, by_finger);
        }
    });
}

/// Back or Forward changed the page's address: the next frame opens it.
pub fn returned() {
    RETURNED.with(|r| r.set(true));
    wake();
}

/// Asks the app for a download of `format` at its next frame, and wakes it.
pub fn ask_download(format: String) {
    ASKED.with(|a| *a.borrow_mut() = Some(format));
    wake();
}

/// Asks the app for a frame (the page changed something it draws from).
pub fn wake() {
    CONTEXT.with(|c| {
        if let Some(ctx) = c.borrow().as_ref() {
            ctx.request_repaint();
        }
    });
}

/// The last frame's snapshot, as JSON.
pub fn snapshot() -> String {
    SNAPSHOT.with(|s| s.borrow().clone())
}

/// The figure renderer for the PNG download, made on the first one (the vector formats need
/// none).
struct PageFigures {
    render_state: egui_wgpu::RenderState,
    renderer: Option<FigureRenderer>,
}

impl RendererSource for PageFigures {
    fn get(&mut self) -> Result<&mut FigureRenderer, ExportError> {
        let state = &self.render_state;
        Ok(self
            .renderer
            .get_or_insert_with(|| FigureRenderer::new(gpu_of(state)).answering_later()))
    }
}

fn gpu_of(state: &egui_wgpu::RenderState) -> GpuContext {
    GpuContext::from_device(
        state.adapter.clone(),
        state.device.clone(),
        state.queue.clone(),
    )
}

pub struct WebApp {
    state: PanelState,
    pane: ViewPane,
    announcer: eulerlab::ui::announcements::Announcer,
    last_time: Option<f64>,
    gpu: GpuContext,
    render_state: egui_wgpu::RenderState,
    /// The view's picture as egui knows it, and which of the pane's textures it is (0: none
    /// yet, the id held by a blank texture, so that the first frame's egui pass can show the
    /// picture its 3D pass then draws).
    picture: (egui::TextureId, u64),
    figures: PageFigures,
    /// Whether the page asked the browser for full screen.
    fullscreen: bool,
    frames: u64,
    /// When the first frame showing the 3D view was drawn (ms since the page began).
    first_frame_ms: Option<f64>,
    /// When the app was made (ms since the page began).
    made_ms: f64,
    /// The last frame's egui pass and its 3D view's drawing (ms of the page's thread).
    timings: [f64; 2],
    /// The address bar, kept on the link of what the page shows.
    address_bar: eulerlab::ui::page::AddressBar,
    /// The canvas the page draws on.
    canvas: web_sys::HtmlCanvasElement,
}

impl WebApp {
    pub fn new(
        cc: &eframe::CreationContext<'_>,
        state: PanelState,
        canvas: web_sys::HtmlCanvasElement,
    ) -> Result<WebApp, Box<dyn std::error::Error + Send + Sync>> {
        browser::mark("eulerlab: graphics started");
        let step = state.step_index();
        let render_state = cc
            .wgpu_render_state
            .clone()
            .ok_or("eframe started without a wgpu device")?;
        eulerlab::app::studio::set_up_style(&cc.egui_ctx);
        if browser::touch_screen() {
            eulerlab::ui::touch::mark_touch_screen(&cc.egui_ctx);
        }
        CONTEXT.with(|c| *c.borrow_mut() = Some(cc.egui_ctx.clone()));
        let gpu = gpu_of(&render_state);
        let pane = ViewPane::new(&gpu, render_state.target_format, gpu.default_sample_count());
        let blank = texture(
            &gpu.device,
            "no view picture yet",
            [1, 1],
            1,
            COLOR_FORMAT,
            wgpu::TextureUsages::TEXTURE_BINDING,
            &[],
        );
        let picture = render_state.renderer.write().register_native_texture(
            &gpu.device,
            &blank.create_view(&Default::default()),
            wgpu::FilterMode::Nearest,
        );
        Ok(WebApp {
            state,
            pane,
            announcer: Default::default(),
            last_time: None,
            gpu,
            figures: PageFigures {
                render_state: render_state.clone(),
                renderer: None,
            },
            render_state,
            picture: (picture, 0),
            fullscreen: false,
            frames: 0,
            first_frame_ms: None,
            made_ms: browser::now_ms(),
            timings: [0.0; 2],
            address_bar: eulerlab::ui::page::AddressBar::new(browser::href(), step),
            canvas,
        })
    }

    /// Back or Forward brought the page to another of its addresses: it opens what that
    /// address says, as a visit to it would (the page's own place and downloads kept).
    fn open_the_address_returned_to(&mut self) {
        if !RETURNED.with(|r| r.replace(false)) {
            return;
        }
        match eulerlab::link::state_of_query(&browser::query(), browser::clock_seed()) {
            Ok(mut opened) => {
                opened.page = self.state.page.take();
                self.state = opened;
                browser::show_note("");
            }
            Err(error) => browser::note_bad_link(&error),
        }
        self.address_bar =
            eulerlab::ui::page::AddressBar::new(browser::href(), self.state.step_index());
    }

    /// Draws the view's picture for this frame and hands it to egui, under the id this
    /// frame's egui pass already shows (again when the view's size made a new texture).
    fn draw_view(&mut self, ctx: &egui::Context) {
        let ppp = ctx.pixels_per_point();
        let screen = ctx.content_rect();
        let size = [
            (screen.width() * ppp).round() as u32,
            (screen.height() * ppp).round() as u32,
        ];
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        let drawn = self.pane.draw_picture(&self.gpu, &mut encoder, size);
        self.gpu.queue.submit([encoder.finish()]);
        let (Some(drawn), Some(view)) = (drawn, self.pane.picture()) else {
            return;
        };
        let (id, generation) = self.picture;
        if generation != drawn.generation {
            self.render_state
                .renderer
                .write()
                .update_egui_texture_from_wgpu_texture(
                    &self.render_state.device,
                    view,
                    wgpu::FilterMode::Nearest,
                    id,
                );
            self.picture = (id, drawn.generation);
        }
    }

    /// The address bar says the link of what the page shows, once it has held still: a
    /// reload, a bookmark or a phone's Share then gives the view in use.
    fn follow_in_the_address_bar(&mut self, ctx: &egui::Context, now: f64) {
        let Some(page) = &self.state.page else {
            return;
        };
        let link = eulerlab::ui::page::link(&self.state, &page.address);
        let (write, again) = self.address_bar.follow(link, self.state.step_index(), now);
        if let Some(address) = write {
            browser::write_address(&address.url, address.new_entry);
        }
        if let Some(seconds) = again {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(seconds));
        }
    }

    /// The download asked for (a button, or S for the PNG), offered by the browser.
    fn downloads(&mut self, ctx: &egui::Context) {
        if let Some(name) = ASKED.with(|a| a.borrow_mut().take()) {
            match name.parse::<OutputFormat>() {
                Ok(format) if format != OutputFormat::Gif => {
                    if let Some(page) = &mut self.state.page {
                        page.download = Some(format);
                    }
                }
                _ => {
                    self.state.status = Some(format!(
                        "download: '{name}' is not one of png, svg, pdf, tikz"
                    ))
                }
            }
            ctx.request_repaint();
        }
        let asked = std::mem::take(&mut self.state.screenshot_requested)
            .then_some(OutputFormat::Png)
            .or_else(|| self.state.page.as_mut().and_then(|p| p.download.take()));
        let Some(format) = asked else {
            return;
        };
        let name = download_name(format);
        let figure = view_figure(
            &self.state,
            &mut self.figures,
            format,
            std::path::Path::new(&name),
        );
        if let Err(e) = &figure
            && e.still_coming()
        {
            // Asked again at the next frame, until the GPU has answered.
            if let Some(page) = &mut self.state.page {
                page.download = Some(format);
            }
            self.state.status = Some(format!("preparing {name}…"));
            ctx.request_repaint();
            return;
        }
        let bytes = figure.map_err(|e| format!("{e:#}")).and_then(|figure| {
            figure
                .encoded()
                .map(|b| b.into_owned())
                .map_err(|e| format!("{e:#}"))
        });
        let mime = match format {
            OutputFormat::Png => "image/png",
            OutputFormat::Svg => "image/svg+xml",
            OutputFormat::Pdf => "application/pdf",
            OutputFormat::Gif => "image/gif",
            OutputFormat::Tikz => "application/x-tex",
        };
        let offered = bytes
            .and_then(|bytes| browser::download(&bytes, &name, mime).map_err(|e| format!("{e:?}")));
        self.state.status = Some(match offered {
            Ok(()) => format!("downloaded {name}"),
            Err(e) => format!("download failed: {e}"),
        });
    }

    fn write_snapshot(&self, ctx: &egui::Context) {
        let slider_rails: Vec<Option<[f32; 4]>> = (0..3)
            .map(|i| {
                eulerlab::ui::rotation_editor::slider_rail(ctx, i)
                    .map(|r| [r.min.x, r.min.y, r.max.x, r.max.y])
            })
            .collect();
        let view_rect =
            eulerlab::app::view_input::view_area(ctx).map(|r| [r.min.x, r.min.y, r.max.x, r.max.y]);
        let params = &self.state.params;
        let q = params.rotation.col(2);
        let snapshot = serde_json::json!({
            "construction": format!("{:?}", params.construction),
            "angles_deg": params.angles.map(f64::to_degrees),
            "q": [q.x, q.y, q.z],
            "view": [params.camera.azimuth_deg, params.camera.elevation_deg],
            "step": self.state.step_index().map(|i| i + 1),
            "presenter": self.state.presenter.on,
            "practice": self.state.practice.is_some(),
            "status": self.state.status,
            "description": self.pane.description().map(|d| d.text.clone()),
            "frames": self.frames,
            "first_frame_ms": self.first_frame_ms,
            "made_ms": self.made_ms,
            "ui_and_view_ms": self.timings,
            "adapter": self.gpu.describe(),
            "backend": format!("{:?}", self.gpu.adapter.get_info().backend),
            "pixels_per_point": ctx.pixels_per_point(),
            "slider_rails": slider_rails,
            "view_rect": view_rect,
        });
        SNAPSHOT.with(|s| *s.borrow_mut() = snapshot.to_string());
    }
}

impl eframe::App for WebApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if browser::fit_canvas_to_device_pixels(&self.canvas) {
            // Laid out at the canvas's true size from the next frame on: the panel's first
            // size is taken from the screen it first meets.
            ctx.request_repaint();
            return;
        }
        let began = browser::now_ms();
        let now = ctx.input(|i| i.time);
        self.open_the_address_returned_to();
        before_frame(&mut self.state, &ctx, &mut self.last_time, Some(now));
        let (shown, _) = self.picture;
        studio_ui(
            &mut self.state,
            &mut self.pane,
            &mut self.announcer,
            ui,
            |painter, rect| {
                let whole = egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
                painter.image(shown, rect, whole, egui::Color32::WHITE);
            },
        );
        let drawing = browser::now_ms();
        self.draw_view(&ctx);
        self.timings = [drawing - began, browser::now_ms() - drawing];
        self.downloads(&ctx);
        self.follow_in_the_address_bar(&ctx, now);
        if self.state.animation.playing {
            ctx.request_repaint();
        }
        if self.state.presenter.fullscreen != self.fullscreen {
            self.fullscreen = self.state.presenter.fullscreen;
            browser::set_fullscreen(self.fullscreen);
        }
        self.frames += 1;
        // The picture this frame's egui pass shows is in place once its 3D pass drew one.
        if self.picture.1 != 0 && self.first_frame_ms.is_none() {
            self.first_frame_ms = Some(browser::now_ms());
        }
        self.write_snapshot(&ctx);
    }

    fn clear_color(&self, _visuals: &egui::Visuals) -> [f32; 4] {
        [1.0; 4]
    }
}
