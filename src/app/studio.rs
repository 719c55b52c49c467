//! One frame of the window, independent of the window: the egui pass (panel, 3D view, help,
//! shortcuts) and its painting onto any texture view. The window paints it onto its surface;
//! the frame benchmark and the window screenshot onto offscreen textures.

use super::view_input::{orbit, shortcuts, zoom};
use crate::export::atomic::write_atomically;
use crate::export::figure::provenance;
use crate::export::png::{PARAMS_KEY, encode_png};
use crate::figure_options::{FigureOptions, FigureSpec, parse_size};
use crate::render::labels::paint_labels;
use crate::render::view3d::View3d;
use crate::render::{DEFAULT_SAMPLE_COUNT, FigureRenderer, GpuContext};
use crate::ui::{PanelState, help_window, panel};
use std::path::PathBuf;

/// The texture the view's image is copied into for egui.
fn display_texture(device: &wgpu::Device, width: u32, height: u32) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some("view for egui"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    })
}

/// The egui pass of one frame, ready to paint.
pub struct UiFrame {
    jobs: Vec<egui::ClippedPrimitive>,
    screen: egui_wgpu::ScreenDescriptor,
    /// The 3D pass, submitted before the first painting.
    view_commands: Option<wgpu::CommandBuffer>,
    pub platform_output: egui::PlatformOutput,
    /// How soon egui wants the next frame.
    pub repaint_delay: std::time::Duration,
    pub quit: bool,
}

pub struct Studio {
    pub state: PanelState,
    pub ctx: egui::Context,
    pub figures: FigureRenderer,
    egui_renderer: egui_wgpu::Renderer,
    view: View3d,
    /// The view's image as egui samples it: a plain Rgba8Unorm copy of the sRGB target
    /// (egui takes texture values as already gamma-encoded), and its egui id.
    display: Option<(wgpu::Texture, egui::TextureId)>,
    last_time: Option<f64>,
    pub background: egui::Color32,
}

impl Studio {
    /// A studio on `gpu`, painting onto textures of `output_format`.
    pub fn new(gpu: GpuContext, output_format: wgpu::TextureFormat, state: PanelState) -> Studio {
        let egui_renderer = egui_wgpu::Renderer::new(
            &gpu.device,
            output_format,
            egui_wgpu::RendererOptions {
                msaa_samples: 1,
                depth_stencil_format: None,
                dithering: true,
                predictable_texture_filtering: false,
            },
        );
        let view = View3d::new(&gpu.device, DEFAULT_SAMPLE_COUNT);
        let ctx = egui::Context::default();
        ctx.set_theme(egui::Theme::Light);
        ctx.style_mut_of(egui::Theme::Light, |style| {
            for font in style.text_styles.values_mut() {
                font.size *= 1.1;
            }
        });
        Studio {
            state,
            ctx,
            figures: FigureRenderer::new(gpu),
            egui_renderer,
            view,
            display: None,
            last_time: None,
            background: egui::Color32::from_gray(248),
        }
    }

    /// Runs the UI for one frame of `size_in_pixels`.
    pub fn run_ui(&mut self, raw_input: egui::RawInput, size_in_pixels: [u32; 2]) -> UiFrame {
        if let (Some(now), Some(before)) = (raw_input.time, self.last_time) {
            self.state
                .animation
                .advance((now - before).clamp(0.0, 0.25));
        }
        self.last_time = raw_input.time;
        let gpu = &self.figures.gpu;
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        let (state, view, egui_renderer, display) = (
            &mut self.state,
            &mut self.view,
            &mut self.egui_renderer,
            &mut self.display,
        );
        let mut quit = false;
        let output = self.ctx.run_ui(raw_input, |ui| {
            egui::Panel::left("panel")
                .resizable(true)
                .default_size(400.0)
                .show(ui, |ui| panel(state, ui));
            egui::CentralPanel::no_frame().show(ui, |ui| {
                let rect = ui.max_rect();
                let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
                if response.dragged_by(egui::PointerButton::Primary) {
                    orbit(state, response.drag_delta());
                }
                if response.hovered() {
                    let scroll = ui.input(|i| i.smooth_scroll_delta.y);
                    if scroll != 0.0 {
                        zoom(state, scroll);
                    }
                }
                let ppp = ui.ctx().pixels_per_point();
                let (w, h) = (
                    (rect.width() * ppp).round() as u32,
                    (rect.height() * ppp).round() as u32,
                );
                if w == 0 || h == 0 {
                    return;
                }
                match view.draw(
                    gpu,
                    &mut encoder,
                    &state.shown(),
                    w,
                    h,
                    ppp,
                    DEFAULT_SAMPLE_COUNT,
                ) {
                    Ok(drawn) => {
                        let target = view.target().expect("drawn");
                        if drawn.new_target || display.is_none() {
                            let texture = display_texture(&gpu.device, w, h);
                            let texture_view = texture.create_view(&Default::default());
                            let id = match display.take() {
                                Some((_, id)) => {
                                    egui_renderer.update_egui_texture_from_wgpu_texture(
                                        &gpu.device,
                                        &texture_view,
                                        wgpu::FilterMode::Linear,
                                        id,
                                    );
                                    id
                                }
                                None => egui_renderer.register_native_texture(
                                    &gpu.device,
                                    &texture_view,
                                    wgpu::FilterMode::Linear,
                                ),
                            };
                            *display = Some((texture, id));
                        }
                        let (texture, id) = display.as_ref().expect("just made");
                        let id = *id;
                        if drawn.rendered || drawn.new_target {
                            let extent = wgpu::Extent3d {
                                width: w,
                                height: h,
                                depth_or_array_layers: 1,
                            };
                            encoder.copy_texture_to_texture(
                                target.resolved.as_image_copy(),
                                texture.as_image_copy(),
                                extent,
                            );
                        }
                        let uv =
                            egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0));
                        ui.painter().image(id, rect, uv, egui::Color32::WHITE);
                        if let Some(scene) = view.scene() {
                            paint_labels(ui.painter(), scene, rect);
                        }
                    }
                    Err(e) => {
                        ui.label(format!("the 3D view cannot be drawn: {e}"));
                    }
                }
            });
            let ctx = ui.ctx().clone();
            help_window(&ctx, &mut state.show_help);
            quit |= shortcuts(state, &ctx).quit;
        });
        if std::mem::take(&mut self.state.screenshot_requested) {
            self.state.status = Some(match self.screenshot() {
                Ok(path) => format!("wrote {}", path.display()),
                Err(e) => format!("screenshot failed: {e:#}"),
            });
        }
        let mut textures = output.textures_delta;
        for (id, deltas) in textures.set.drain() {
            for delta in deltas {
                self.egui_renderer.update_texture(
                    &self.figures.gpu.device,
                    &self.figures.gpu.queue,
                    id,
                    &delta,
                );
            }
        }
        for id in textures.free.drain() {
            self.egui_renderer.free_texture(&id);
        }
        let jobs = self.ctx.tessellate(output.shapes, output.pixels_per_point);
        let repaint_delay = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map_or(std::time::Duration::MAX, |v| v.repaint_delay);
        UiFrame {
            jobs,
            screen: egui_wgpu::ScreenDescriptor {
                size_in_pixels,
                pixels_per_point: output.pixels_per_point,
            },
            view_commands: Some(encoder.finish()),
            platform_output: output.platform_output,
            repaint_delay: if self.state.animation.playing {
                std::time::Duration::ZERO
            } else {
                repaint_delay
            },
            quit,
        }
    }

    /// Paints a frame onto `target` (a texture of the output format, of the frame's size).
    pub fn paint(&mut self, frame: &mut UiFrame, target: &wgpu::TextureView) {
        let GpuContext { device, queue, .. } = &self.figures.gpu;
        let mut encoder = device.create_command_encoder(&Default::default());
        let extra = self.egui_renderer.update_buffers(
            device,
            queue,
            &mut encoder,
            &frame.jobs,
            &frame.screen,
        );
        {
            let [r, g, b, a] = self.background.to_normalized_gamma_f32().map(f64::from);
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("window"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: target,
                        resolve_target: None,
                        depth_slice: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                })
                .forget_lifetime();
            self.egui_renderer
                .render(&mut pass, &frame.jobs, &frame.screen);
        }
        queue.submit(
            frame
                .view_commands
                .take()
                .into_iter()
                .chain(extra)
                .chain([encoder.finish()]),
        );
    }

    /// Writes the current view as a PNG through the headless path, at the panel's size,
    /// with the provenance `render` writes; returns the file written.
    pub fn screenshot(&mut self) -> anyhow::Result<PathBuf> {
        let (width, height) = parse_size(&self.state.screenshot_size)?;
        let params = self.state.shown();
        let spec = FigureSpec {
            params,
            width,
            height,
            scale: 1.0,
            msaa: DEFAULT_SAMPLE_COUNT,
            warnings: Vec::new(),
        };
        let figure =
            self.figures
                .render_sampled(&params, width, height, 1.0, DEFAULT_SAMPLE_COUNT)?;
        let text = [
            ("Software", crate::export::figure::software()),
            (PARAMS_KEY, provenance(&FigureOptions::default(), &spec)),
        ];
        let bytes = encode_png(&figure.image, &text)?;
        let path = (1..)
            .map(|n| PathBuf::from(format!("eulerlab-screenshot-{n:03}.png")))
            .find(|p| !p.exists())
            .expect("a free name");
        write_atomically(&path, &bytes)?;
        Ok(path)
    }
}
