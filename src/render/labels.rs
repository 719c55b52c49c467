//! Text labels, drawn with egui's painter: the window paints them over its 3D view with its
//! own painter, the headless path runs a private egui pass over the rendered image, and both
//! call `paint_labels`, so the window and the PNG share one text path.

use crate::scene::{Rgba, Scene, camera::pixel_of};
use egui::{Color32, FontId, Pos2, Rect};

/// A linear RGBA colour as egui's sRGB colour.
pub fn color32(c: Rgba) -> Color32 {
    let [r, g, b, a] = crate::scene::palette::srgb8(c);
    Color32::from_rgba_unmultiplied(r, g, b, a)
}

/// Opacity of a label the sphere hides.
const HIDDEN_ALPHA: f32 = 0.4;

/// Paints a laid-out text with its top-left corner at `at` and a halo in `halo`, so it
/// reads over lines.
fn haloed_galley(
    painter: &egui::Painter,
    at: Pos2,
    galley: std::sync::Arc<egui::Galley>,
    size: f32,
    color: Color32,
    halo: Color32,
) {
    let reach = (size / 12.0).max(1.0);
    for (dx, dy) in [
        (-1.0, 0.0),
        (1.0, 0.0),
        (0.0, -1.0),
        (0.0, 1.0),
        (-0.7, -0.7),
        (0.7, -0.7),
        (-0.7, 0.7),
        (0.7, 0.7),
    ] {
        painter.galley_with_override_text_color(
            at + egui::vec2(dx, dy) * reach,
            galley.clone(),
            halo,
        );
    }
    painter.galley(at, galley, color);
}

/// Where a label of `size` goes: centred on its anchor if that space is free, else the
/// nearest free spot around it (labels never cover each other).
fn free_spot(center: Pos2, size: egui::Vec2, placed: &[Rect]) -> Rect {
    let step = size.y * 0.8;
    let rings = [(0.0, 0.0)].into_iter().chain((1..=3).flat_map(|ring| {
        [
            (0.0, -1.0),
            (1.0, 0.0),
            (0.0, 1.0),
            (-1.0, 0.0),
            (1.0, -1.0),
            (1.0, 1.0),
            (-1.0, 1.0),
            (-1.0, -1.0),
        ]
        .map(|(x, y)| (x * ring as f32, y * ring as f32))
    }));
    let mut first = None;
    for (dx, dy) in rings {
        let rect = Rect::from_center_size(
            center + egui::vec2(dx * (size.x * 0.5 + step * 0.5), dy * step),
            size,
        );
        first.get_or_insert(rect);
        if !placed.iter().any(|p| p.expand(1.0).intersects(rect)) {
            return rect;
        }
    }
    first.unwrap_or(Rect::from_center_size(center, size))
}

/// An offset (points) that moves a label off the radius through its anchor, to the side
/// away from the middle of the view.
fn beside_offset(scene: &Scene, anchor: glam::DVec3, rect: Rect, size: egui::Vec2) -> egui::Vec2 {
    let (w, h) = (rect.width() as f64, rect.height() as f64);
    let (Some(o), Some(p)) = (
        pixel_of(&scene.clip_from_world, glam::DVec3::ZERO, w, h),
        pixel_of(&scene.clip_from_world, anchor, w, h),
    ) else {
        return egui::Vec2::ZERO;
    };
    let radial = egui::vec2((p[0] - o[0]) as f32, (p[1] - o[1]) as f32).normalized();
    let mut side = egui::vec2(-radial.y, radial.x);
    if side.x < 0.0 {
        side = -side;
    }
    side * (size.x * 0.5 + 6.0)
}

/// Paints the scene's labels and notes into `rect` (points), where the 3D view lies.
pub fn paint_labels(painter: &egui::Painter, scene: &Scene, rect: Rect) {
    let background = if scene.background[3] > 0.0 {
        scene.background
    } else {
        [1.0; 4]
    };
    let ink = color32(scene.text_color);
    let halo = |alpha: f32| color32([background[0], background[1], background[2], 0.85 * alpha]);
    let mut placed: Vec<Rect> = Vec::new();
    for (i, note) in scene.notes.iter().enumerate() {
        let galley = painter.layout_no_wrap(note.clone(), FontId::proportional(14.0), ink);
        let at = rect.min + egui::vec2(14.0, 12.0 + 20.0 * i as f32);
        placed.push(Rect::from_min_size(at, galley.size()));
        haloed_galley(painter, at, galley, 14.0, ink, halo(1.0));
    }
    for label in &scene.labels {
        let Some([x, y]) = pixel_of(
            &scene.clip_from_world,
            label.anchor,
            rect.width() as f64,
            rect.height() as f64,
        ) else {
            continue;
        };
        let alpha = if label.visible { 1.0 } else { HIDDEN_ALPHA };
        let color = color32([
            label.color[0],
            label.color[1],
            label.color[2],
            label.color[3] * alpha,
        ]);
        let galley =
            painter.layout_no_wrap(label.text.clone(), FontId::proportional(label.size), color);
        let mut center = rect.min + egui::vec2(x as f32, y as f32);
        if label.beside_radius {
            center += beside_offset(scene, label.anchor, rect, galley.size());
        }
        let spot = free_spot(center, galley.size(), &placed);
        placed.push(spot);
        haloed_galley(painter, spot.min, galley, label.size, color, halo(alpha));
    }
}

/// The headless label pass: a private egui context and renderer that paint the labels onto
/// an already rendered image.
pub struct LabelOverlay {
    context: egui::Context,
    renderer: egui_wgpu::Renderer,
}

impl LabelOverlay {
    pub fn new(device: &wgpu::Device) -> LabelOverlay {
        LabelOverlay {
            context: egui::Context::default(),
            renderer: egui_wgpu::Renderer::new(
                device,
                super::COLOR_FORMAT,
                egui_wgpu::RendererOptions {
                    msaa_samples: 1,
                    depth_stencil_format: None,
                    dithering: false,
                    predictable_texture_filtering: false,
                },
            ),
        }
    }

    /// Records the label pass onto `view` (already holding the 3D image). Returns command
    /// buffers to submit before the encoder's.
    #[allow(clippy::too_many_arguments)]
    pub fn draw(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        scene: &Scene,
        size_in_pixels: [u32; 2],
        pixels_per_point: f32,
    ) -> Vec<wgpu::CommandBuffer> {
        let rect = Rect::from_min_size(
            Pos2::ZERO,
            egui::vec2(size_in_pixels[0] as f32, size_in_pixels[1] as f32) / pixels_per_point,
        );
        let mut input = egui::RawInput {
            screen_rect: Some(rect),
            max_texture_side: Some(device.limits().max_texture_dimension_2d as usize),
            ..Default::default()
        };
        input
            .viewports
            .entry(egui::ViewportId::ROOT)
            .or_default()
            .native_pixels_per_point = Some(pixels_per_point);
        let output = self.context.run_pass(input, |ctx| {
            let painter = ctx.layer_painter(egui::LayerId::background());
            paint_labels(&painter, scene, rect);
        });
        let mut textures = output.textures_delta;
        for (id, deltas) in textures.set.drain() {
            for delta in deltas {
                self.renderer.update_texture(device, queue, id, &delta);
            }
        }
        let jobs = self
            .context
            .tessellate(output.shapes, output.pixels_per_point);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels,
            pixels_per_point: output.pixels_per_point,
        };
        let commands = self
            .renderer
            .update_buffers(device, queue, encoder, &jobs, &screen);
        {
            let mut pass = super::passes::overlay_pass(encoder, view, "labels");
            self.renderer.render(&mut pass, &jobs, &screen);
        }
        for id in textures.free.drain() {
            self.renderer.free_texture(&id);
        }
        commands
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_move_aside_rather_than_overlap() {
        let size = egui::vec2(30.0, 16.0);
        let first = free_spot(Pos2::new(100.0, 100.0), size, &[]);
        assert_eq!(first.center(), Pos2::new(100.0, 100.0));
        let second = free_spot(Pos2::new(104.0, 102.0), size, &[first]);
        assert!(!second.expand(1.0).intersects(first));
        assert!(second.center().distance(Pos2::new(104.0, 102.0)) < 40.0);
    }

    #[test]
    fn colours_convert_to_srgb() {
        assert_eq!(color32([1.0, 0.0, 0.0, 1.0]), Color32::from_rgb(255, 0, 0));
        assert_eq!(
            color32([0.5, 0.5, 0.5, 1.0]),
            Color32::from_rgb(188, 188, 188)
        );
    }
}
