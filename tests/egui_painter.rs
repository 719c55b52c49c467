//! The window's and the labels' egui painter paints what egui-wgpu's renderer paints: the same
//! frames (text in the bundled font, filled and translucent shapes, a clipped scroll area, an
//! image with nearest filtering) through both, over the same background, pixel for pixel;
//! then a frame with new glyphs (a partial update of the font atlas) and one after the image
//! is freed. Ours draws the panel's opaque background without blending, egui-wgpu blends
//! everything: the two must still agree.

use egui::epaint::textures::TexturesDelta;
use eulerlab::render::egui_painter::{EguiPainter, Screen};
use eulerlab::render::gpu::GpuContext;
use eulerlab::render::offscreen::read_texture;

const SIZE: [u32; 2] = [360, 240];
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
const PIXELS_PER_POINT: f32 = 1.5;

/// One frame of a small UI; `extra` is more text (new glyphs), `image` an image to show.
fn frame_ui(ui: &mut egui::Ui, extra: &str, image: Option<&egui::TextureHandle>) {
    egui::Panel::left("panel")
        .default_size(120.0)
        .show(ui, |ui| {
            ui.heading("Rotation");
            ui.label("φ = 30°, θ = 45°, ψ = 60°");
            ui.label(extra);
            let mut value = 0.4;
            ui.add(egui::Slider::new(&mut value, 0.0..=1.0));
            egui::ScrollArea::vertical()
                .max_height(40.0)
                .show(ui, |ui| {
                    for row in 0..8 {
                        ui.label(format!("row {row}: ‖RᵀR − I‖"));
                    }
                });
        });
    egui::CentralPanel::no_frame().show(ui, |ui| {
        let painter = ui.painter();
        painter.rect_filled(
            egui::Rect::from_min_size(egui::pos2(140.0, 20.0), egui::vec2(60.0, 40.0)),
            6.0,
            egui::Color32::from_rgba_unmultiplied(0, 114, 178, 128),
        );
        painter.circle_stroke(
            egui::pos2(190.0, 100.0),
            30.0,
            egui::Stroke::new(2.5, egui::Color32::from_rgb(213, 94, 0)),
        );
        if let Some(image) = image {
            ui.put(
                egui::Rect::from_min_size(egui::pos2(150.0, 120.0), egui::vec2(64.0, 32.0)),
                egui::Image::new(image).fit_to_exact_size(egui::vec2(64.0, 32.0)),
            );
        }
    });
}

fn input() -> egui::RawInput {
    let mut input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(SIZE[0] as f32, SIZE[1] as f32) / PIXELS_PER_POINT,
        )),
        ..Default::default()
    };
    input
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .native_pixels_per_point = Some(PIXELS_PER_POINT);
    input
}

/// A target cleared to a colour that is not egui's, so blending over it is seen.
fn cleared_target(gpu: &GpuContext) -> wgpu::Texture {
    let texture = eulerlab::app::studio::frame_texture(&gpu.device, FORMAT, SIZE);
    let view = texture.create_view(&Default::default());
    let mut encoder = gpu.device.create_command_encoder(&Default::default());
    eulerlab::render::passes::clearing_pass(&mut encoder, &view, None, None, [0.9, 0.85, 0.7, 1.0]);
    gpu.queue.submit([encoder.finish()]);
    texture
}

struct Painters {
    ours: EguiPainter,
    theirs: egui_wgpu::Renderer,
}

impl Painters {
    /// Paints one frame's output through both; returns (ours, egui-wgpu's) pixels.
    fn paint(
        &mut self,
        gpu: &GpuContext,
        ctx: &egui::Context,
        output: egui::FullOutput,
    ) -> (Vec<u8>, Vec<u8>) {
        let GpuContext { device, queue, .. } = gpu;
        let mut textures: TexturesDelta = output.textures_delta;
        let mut for_theirs = textures.clone();
        let jobs = ctx.tessellate(output.shapes, output.pixels_per_point);
        let screen = Screen {
            size_in_pixels: SIZE,
            pixels_per_point: output.pixels_per_point,
        };
        let ours = cleared_target(gpu);
        let freed = self.ours.set_textures(device, queue, &mut textures);
        self.ours.prepare(device, queue, &jobs, screen);
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let view = ours.create_view(&Default::default());
            let mut pass = eulerlab::render::passes::overlay_pass(&mut encoder, &view, "ours");
            self.ours.paint(&mut pass);
        }
        queue.submit([encoder.finish()]);
        self.ours.free_textures(&freed);

        let theirs = cleared_target(gpu);
        for (id, deltas) in for_theirs.set.drain() {
            for delta in &deltas {
                self.theirs.update_texture(device, queue, id, delta);
            }
        }
        let descriptor = egui_wgpu::ScreenDescriptor {
            size_in_pixels: SIZE,
            pixels_per_point: output.pixels_per_point,
        };
        let mut encoder = device.create_command_encoder(&Default::default());
        let extra = self
            .theirs
            .update_buffers(device, queue, &mut encoder, &jobs, &descriptor);
        {
            let view = theirs.create_view(&Default::default());
            let mut pass = eulerlab::render::passes::overlay_pass(&mut encoder, &view, "theirs");
            self.theirs.render(&mut pass, &jobs, &descriptor);
        }
        queue.submit(extra.into_iter().chain([encoder.finish()]));
        for id in for_theirs.free.drain() {
            self.theirs.free_texture(&id);
        }
        let read = |t: &wgpu::Texture| {
            read_texture(device, queue, t, SIZE[0], SIZE[1], &mut None).expect("read back")
        };
        (read(&ours), read(&theirs))
    }
}

/// The largest difference of any channel, and how many pixels differ at all.
fn difference(a: &[u8], b: &[u8]) -> (u8, usize) {
    let largest = a
        .iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0);
    let differing = a
        .chunks_exact(4)
        .zip(b.chunks_exact(4))
        .filter(|(x, y)| x != y)
        .count();
    (largest, differing)
}

/// How many pixels differ from the plain background: the frame really has something on it.
fn painted(pixels: &[u8], background: &[u8]) -> usize {
    pixels
        .chunks_exact(4)
        .zip(background.chunks_exact(4))
        .filter(|(x, y)| x != y)
        .count()
}

#[test]
fn paints_what_egui_wgpu_paints() {
    let gpu = GpuContext::headless().expect("an adapter (Mesa's software ones do)");
    println!("adapter: {}", gpu.describe());
    let ctx = egui::Context::default();
    eulerlab::render::fonts::install(&ctx);
    let mut painters = Painters {
        ours: EguiPainter::new(&gpu.device, FORMAT),
        theirs: egui_wgpu::Renderer::new(
            &gpu.device,
            FORMAT,
            egui_wgpu::RendererOptions {
                msaa_samples: 1,
                depth_stencil_format: None,
                dithering: false,
                predictable_texture_filtering: false,
            },
        ),
    };
    let background = read_texture(
        &gpu.device,
        &gpu.queue,
        &cleared_target(&gpu),
        SIZE[0],
        SIZE[1],
        &mut None,
    )
    .unwrap();
    let checker = egui::ColorImage::new(
        [4, 2],
        [0u8, 255, 0, 255, 0, 255, 0, 255]
            .iter()
            .flat_map(|&v| [v, 64, 255 - v, 255])
            .collect::<Vec<u8>>()
            .chunks_exact(4)
            .map(|p| egui::Color32::from_rgba_premultiplied(p[0], p[1], p[2], p[3]))
            .collect(),
    );
    let image = ctx.load_texture("checker", checker, egui::TextureOptions::NEAREST);

    let frames: [(&str, bool); 3] = [
        ("", true),
        ("New glyphs: ÆØÅ ∂ ∇ ∑ «quoted» ½", true),
        ("New glyphs: ÆØÅ ∂ ∇ ∑ «quoted» ½", false),
    ];
    let mut image = Some(image);
    for (index, (extra, show_image)) in frames.into_iter().enumerate() {
        if !show_image {
            image = None; // freed by egui in this frame's output
        }
        let output = ctx.run_ui(input(), |ui| frame_ui(ui, extra, image.as_ref()));
        let partial = output
            .textures_delta
            .set
            .values()
            .flatten()
            .any(|d| d.pos.is_some());
        let (ours, theirs) = painters.paint(&gpu, &ctx, output);
        let (largest, differing) = difference(&ours, &theirs);
        assert!(
            painted(&ours, &background) > 5_000,
            "frame {index}: the frame has little on it"
        );
        assert!(
            painters.ours.opaque_runs() > 0,
            "frame {index}: the panel's background is drawn opaque, unblended"
        );
        assert!(
            largest <= 1 && differing * 1000 <= ours.len() / 4,
            "frame {index}: ours and egui-wgpu's differ by up to {largest} on {differing} pixels"
        );
        if index == 1 {
            assert!(
                partial,
                "frame 1 adds glyphs: a partial update of the atlas"
            );
        }
    }
}
