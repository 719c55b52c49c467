//! Text labels, drawn with egui's painter: the window paints them over its 3D view with its
//! own painter, the headless path runs a private egui pass over the rendered image, and both
//! call `paint_labels`, so the window and the PNG share one text path.

use super::egui_painter::{EguiPainter, Screen};
use crate::projected::layout::Rect as Rect2;
use crate::projected::obstacles::Frame2d;
use crate::projected::placement::{LEADER_OPACITY, LEADER_WIDTH, place_texts};
use crate::projected::symbols::italic_runs;
use crate::scene::{Rgba, Scene};
use egui::{Color32, FontId, Pos2, Rect};
use std::sync::Arc;

/// A linear RGBA colour as egui's sRGB colour.
pub fn color32(c: Rgba) -> Color32 {
    let [r, g, b, a] = crate::scene::palette::srgb8(c);
    Color32::from_rgba_unmultiplied(r, g, b, a)
}

/// `text` laid out on one line at `size` points, its symbols in italic (`prose`: a caption
/// or the legend, where "a" is the article), in `Color32::PLACEHOLDER` for the painter to
/// colour.
fn set_text(painter: &egui::Painter, text: &str, size: f32, prose: bool) -> Arc<egui::Galley> {
    let mut job = egui::text::LayoutJob::default();
    for (run, italic) in italic_runs(text, prose) {
        let family = if italic {
            super::fonts::italic()
        } else {
            egui::FontFamily::Proportional
        };
        job.append(
            run,
            0.0,
            egui::TextFormat::simple(FontId::new(size, family), Color32::PLACEHOLDER),
        );
    }
    painter.layout_job(job)
}

/// Paints a text laid out in `Color32::PLACEHOLDER` with its top-left corner at `at`, in
/// `color`, over a thin halo in `halo` (the background's colour), so it reads over lines
/// and the halo stays a crisp edge rather than a blur. The halo is the text shifted one point
/// left, right, up and down: it reaches 1 pt along the axes and 0.7 pt along the diagonals.
/// Four more copies on the diagonals looked the same, zoomed, at 1× and at `--scale 2`, and
/// cost 12 ms of a 1600×1200 figure's 66 on lavapipe (egui draws every copy's glyphs).
fn haloed_galley(
    painter: &egui::Painter,
    at: Pos2,
    galley: Arc<egui::Galley>,
    color: Color32,
    halo: Color32,
) {
    for (dx, dy) in [(-1.0, 0.0), (1.0, 0.0), (0.0, -1.0), (0.0, 1.0)] {
        painter.galley_with_override_text_color(
            at + egui::vec2(dx, dy) * HALO_REACH,
            galley.clone(),
            halo,
        );
    }
    painter.galley_with_override_text_color(at, galley, color);
}

/// How far a label's halo reaches beyond its glyphs, in points (the vector formats' too).
const HALO_REACH: f32 = crate::projected::layout::HALO_REACH as f32;

fn to_egui(rect: Rect2) -> Rect {
    Rect::from_min_max(
        Pos2::new(rect.min[0] as f32, rect.min[1] as f32),
        Pos2::new(rect.max[0] as f32, rect.max[1] as f32),
    )
}

fn to_pos([x, y]: [f64; 2]) -> Pos2 {
    Pos2::new(x as f32, y as f32)
}

/// Paints the scene's captions, legend and labels into `rect` (points), where the 3D view
/// lies, where `placement` puts them (as the vector formats put them): each galley centred
/// in its box, leader lines first.
pub fn paint_labels(painter: &egui::Painter, scene: &Scene, rect: Rect) {
    let background = scene.halo_color();
    let halo = |alpha: f32| color32([background[0], background[1], background[2], 0.9 * alpha]);
    let frame = Frame2d {
        origin: [f64::from(rect.min.x), f64::from(rect.min.y)],
        size: [f64::from(rect.width()), f64::from(rect.height())],
        units_per_point: 1.0,
    };
    let placed = place_texts(scene, frame);
    for text in &placed {
        let look = text.look(scene);
        if let Some([a, b]) = text.leader {
            let mut ink = look.color;
            ink[3] *= LEADER_OPACITY;
            painter.line_segment(
                [to_pos(a), to_pos(b)],
                egui::Stroke::new(LEADER_WIDTH as f32, color32(ink)),
            );
        }
    }
    for text in &placed {
        let look = text.look(scene);
        let galley = set_text(painter, &text.text, text.size as f32, text.is_prose());
        let at = to_egui(text.rect).center() - galley.size() / 2.0;
        haloed_galley(painter, at, galley, color32(look.color), halo(look.alpha));
    }
}

/// The label pass's text: a private egui context with the bundled fonts, and the texture
/// changes (the font atlas) its passes made that no painter has taken yet. It needs no
/// device, so a first figure's fonts can load and its glyphs be rasterised while the device
/// starts on another thread.
pub struct LabelText {
    context: egui::Context,
    unpainted: egui::TexturesDelta,
}

/// The label pass's font atlas is at most this wide: the side any device takes (WebGL 2's
/// limit), so a context warmed before its device exists keeps its atlas once it does.
const ATLAS_SIDE: usize = 2048;

impl Default for LabelText {
    fn default() -> Self {
        let context = egui::Context::default();
        super::fonts::install(&context);
        LabelText {
            context,
            unpainted: egui::TexturesDelta::default(),
        }
    }
}

impl Drop for LabelText {
    /// A context warmed for a figure that was never drawn (no device, a size too large)
    /// leaves its atlas unpainted, on purpose.
    fn drop(&mut self) {
        self.unpainted.clear();
    }
}

impl LabelText {
    /// Sets `scene`'s labels once, so that their glyphs are in the atlas when it is drawn.
    pub fn warm_up(&mut self, scene: &Scene, size_in_pixels: [u32; 2], pixels_per_point: f32) {
        let output = self.pass(scene, size_in_pixels, pixels_per_point);
        self.unpainted.append(output.textures_delta);
    }

    /// One egui pass painting `scene`'s labels over a view of `size_in_pixels`.
    fn pass(
        &mut self,
        scene: &Scene,
        size_in_pixels: [u32; 2],
        pixels_per_point: f32,
    ) -> egui::FullOutput {
        let rect = Rect::from_min_size(
            Pos2::ZERO,
            egui::vec2(size_in_pixels[0] as f32, size_in_pixels[1] as f32) / pixels_per_point,
        );
        let mut input = egui::RawInput {
            screen_rect: Some(rect),
            max_texture_side: Some(ATLAS_SIDE),
            ..Default::default()
        };
        input
            .viewports
            .entry(egui::ViewportId::ROOT)
            .or_default()
            .native_pixels_per_point = Some(pixels_per_point);
        self.context.run_pass(input, |ctx| {
            let painter = ctx.layer_painter(egui::LayerId::background());
            paint_labels(&painter, scene, rect);
        })
    }
}

/// The headless label pass: the labels' egui context and a painter that draws them onto an
/// already rendered image.
pub struct LabelOverlay {
    text: LabelText,
    painter: EguiPainter,
}

impl LabelOverlay {
    /// A label pass drawing into views of `format`, with `text`'s context (and its atlas).
    pub fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        text: LabelText,
    ) -> LabelOverlay {
        LabelOverlay {
            text,
            painter: EguiPainter::new(device, format),
        }
    }

    /// Records the label pass onto `view` (already holding the 3D image).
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
    ) {
        let output = self.text.pass(scene, size_in_pixels, pixels_per_point);
        let mut textures = std::mem::take(&mut self.text.unpainted);
        textures.append(output.textures_delta);
        let freed = self.painter.set_textures(device, queue, &mut textures);
        let jobs = self
            .text
            .context
            .tessellate(output.shapes, output.pixels_per_point);
        let screen = Screen {
            size_in_pixels,
            pixels_per_point: output.pixels_per_point,
        };
        self.painter.prepare(device, queue, &jobs, screen);
        {
            let mut pass = super::passes::overlay_pass(encoder, view, "labels");
            self.painter.paint(&mut pass);
        }
        self.painter.free_textures(&freed);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_convert_to_srgb() {
        assert_eq!(color32([1.0, 0.0, 0.0, 1.0]), Color32::from_rgb(255, 0, 0));
        assert_eq!(
            color32([0.5, 0.5, 0.5, 1.0]),
            Color32::from_rgb(188, 188, 188)
        );
    }
}
