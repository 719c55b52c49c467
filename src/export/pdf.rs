//! PDF: the projected figure as a one-page PDF (krilla), the page the figure's size at
//! 96 pixels to the inch (a pixel is 0.75 pt, as in CSS and SVG), text kept as text in an
//! embedded subset of the bundled font so it can be searched and copied.

use super::provenance::Provenance;
use crate::input::print_width::PrintWidth;
use crate::projected::font::{FONT_BYTES, FontMetrics, ITALIC_FONT_BYTES};
use crate::projected::{Projected, Shape, ShapeKind, Text};
use crate::scene::Rgba;
use crate::scene::palette::srgb8;
use krilla::Document;
use krilla::color::rgb;
use krilla::geom::{Path, PathBuilder, Point, Rect, Transform};
use krilla::num::NormalizedF32;
use krilla::page::PageSettings;
use krilla::paint::{
    Fill, FillRule, LineCap, LineJoin, RadialGradient, SpreadMethod, Stop, Stroke, StrokeDash,
};
use krilla::surface::Surface;
use krilla::text::{Font, TextDirection};

/// Points per pixel: the figure's pixels at 96 to the inch.
pub const POINTS_PER_PIXEL: f64 = 0.75;

/// Why the PDF could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PdfError {
    #[error("the figure's size {0}x{1} is not a PDF page size")]
    PageSize(f64, f64),
    #[error("the bundled font could not be loaded")]
    Font,
    #[error("PDF writing failed: {0:?}")]
    Write(krilla::error::KrillaError),
}

fn color(c: Rgba) -> rgb::Color {
    let [r, g, b, _] = srgb8(c);
    rgb::Color::new(r, g, b)
}

fn opacity(value: f32) -> NormalizedF32 {
    NormalizedF32::new(value.clamp(0.0, 1.0)).unwrap_or(NormalizedF32::ONE)
}

fn fill(c: Rgba) -> Fill {
    Fill {
        paint: color(c).into(),
        opacity: opacity(c[3]),
        rule: FillRule::NonZero,
    }
}

fn polyline(points: &[[f64; 2]], closed: bool) -> Option<Path> {
    let mut builder = PathBuilder::new();
    for (i, p) in points.iter().enumerate() {
        let (x, y) = (p[0] as f32, p[1] as f32);
        if i == 0 {
            builder.move_to(x, y);
        } else {
            builder.line_to(x, y);
        }
    }
    if closed {
        builder.close();
    }
    builder.finish()
}

/// A circle as four cubic Béziers.
fn circle(center: [f64; 2], radius: f64) -> Option<Path> {
    let ([cx, cy], r) = ([center[0] as f32, center[1] as f32], radius as f32);
    let k = 0.552_284_8 * r;
    let mut b = PathBuilder::new();
    b.move_to(cx + r, cy);
    b.cubic_to(cx + r, cy + k, cx + k, cy + r, cx, cy + r);
    b.cubic_to(cx - k, cy + r, cx - r, cy + k, cx - r, cy);
    b.cubic_to(cx - r, cy - k, cx - k, cy - r, cx, cy - r);
    b.cubic_to(cx + k, cy - r, cx + r, cy - k, cx + r, cy);
    b.close();
    b.finish()
}

fn draw_shape(surface: &mut Surface, shape: &Shape) {
    match &shape.kind {
        ShapeKind::Stroke {
            points,
            width,
            dash,
        } => {
            let Some(path) = polyline(points, false) else {
                return;
            };
            surface.set_fill(None);
            surface.set_stroke(Some(Stroke {
                paint: color(shape.color).into(),
                width: *width as f32,
                miter_limit: 4.0,
                line_cap: if dash.is_some() {
                    LineCap::Butt
                } else {
                    LineCap::Round
                },
                line_join: LineJoin::Round,
                opacity: opacity(shape.color[3]),
                dash: dash.map(|d| StrokeDash {
                    array: vec![d.length as f32, d.length as f32],
                    offset: d.offset as f32,
                }),
            }));
            surface.draw_path(&path);
            surface.set_stroke(None);
        }
        ShapeKind::Polygon { points } => {
            if let Some(path) = polyline(points, true) {
                surface.set_fill(Some(fill(shape.color)));
                surface.draw_path(&path);
            }
        }
        ShapeKind::Disc { center, radius } => {
            if let Some(path) = circle(*center, *radius) {
                surface.set_fill(Some(fill(shape.color)));
                surface.draw_path(&path);
            }
        }
        ShapeKind::Sphere {
            outline,
            center,
            radius,
            stops,
        } => {
            let Some(path) = polyline(outline, true) else {
                return;
            };
            let gradient = RadialGradient {
                fx: center[0] as f32,
                fy: center[1] as f32,
                fr: 0.0,
                cx: center[0] as f32,
                cy: center[1] as f32,
                cr: *radius as f32,
                transform: Transform::default(),
                spread_method: SpreadMethod::Pad,
                stops: stops
                    .iter()
                    .map(|s| Stop {
                        offset: opacity(s.offset as f32),
                        color: color(s.color).into(),
                        opacity: opacity(s.color[3]),
                    })
                    .collect(),
                anti_alias: true,
            };
            surface.set_fill(Some(Fill {
                paint: gradient.into(),
                opacity: NormalizedF32::ONE,
                rule: FillRule::NonZero,
            }));
            surface.draw_path(&path);
        }
    }
}

/// The regular face and the italic one that sets the symbols.
struct Faces {
    upright: Font,
    italic: Font,
}

/// A label run by run, its symbols in the italic face (which has the same advance widths,
/// so the runs sit where the layout measured them).
fn draw_text(surface: &mut Surface, faces: &Faces, text: &Text) {
    let [x, y] = text.start();
    let mut x = x;
    for (run, italic) in crate::projected::symbols::italic_runs(&text.text, text.caption) {
        let font = if italic {
            &faces.italic
        } else {
            &faces.upright
        };
        draw_run(surface, font, text, run, Point::from_xy(x as f32, y as f32));
        x += FontMetrics::get().width(run, text.size);
    }
}

fn draw_run(surface: &mut Surface, font: &Font, text: &Text, run: &str, start: Point) {
    let size = text.size as f32;
    // The halo as outlines under the glyphs, so the text itself is embedded once.
    surface.set_fill(None);
    surface.set_stroke(Some(Stroke {
        paint: color(text.halo).into(),
        width: text.halo_width as f32,
        miter_limit: 4.0,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        opacity: opacity(text.halo[3]),
        dash: None,
    }));
    surface.draw_text(start, font.clone(), size, run, true, TextDirection::Auto);
    surface.set_stroke(None);
    surface.set_fill(Some(fill(text.color)));
    surface.draw_text(start, font.clone(), size, run, false, TextDirection::Auto);
}

/// The figure as PDF bytes, the program as its creator and the parameters (JSON) as its
/// subject.
pub fn pdf_document(
    figure: &Projected,
    provenance: &Provenance,
    width: Option<PrintWidth>,
) -> Result<Vec<u8>, PdfError> {
    // Points per pixel: the page is `width` wide, else the figure's pixels at 96 px/in.
    let k = width.map_or(POINTS_PER_PIXEL, |w| w.big_points() / figure.width.max(1.0));
    let (w, h) = (figure.width * k, figure.height * k);
    let settings = PageSettings::from_wh(w as f32, h as f32)
        .ok_or(PdfError::PageSize(figure.width, figure.height))?;
    let faces = Faces {
        upright: Font::new(FONT_BYTES.into(), 0).ok_or(PdfError::Font)?,
        italic: Font::new(ITALIC_FONT_BYTES.into(), 0).ok_or(PdfError::Font)?,
    };
    let mut document = Document::new();
    document.set_metadata(
        krilla::metadata::Metadata::new()
            .creator(provenance.software.clone())
            .description(provenance.params.clone()),
    );
    {
        let mut page = document.start_page_with(settings);
        let mut surface = page.surface();
        surface.push_transform(&Transform::from_scale(k as f32, k as f32));
        if figure.background[3] > 0.0 {
            let rect = Rect::from_xywh(0.0, 0.0, figure.width as f32, figure.height as f32);
            if let Some(path) = rect.and_then(|r| {
                let mut b = PathBuilder::new();
                b.push_rect(r);
                b.finish()
            }) {
                surface.set_fill(Some(fill(figure.background)));
                surface.draw_path(&path);
            }
        }
        for shape in &figure.shapes {
            draw_shape(&mut surface, shape);
        }
        for text in &figure.texts {
            draw_text(&mut surface, &faces, text);
        }
        surface.pop();
        surface.finish();
        page.finish();
    }
    document.finish().map_err(PdfError::Write)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_figure_is_one_page_of_its_size_with_text() {
        let bytes = pdf_document(
            &crate::projected::lecture_example(),
            &Provenance::for_tests("{}"),
            None,
        )
        .unwrap();
        assert!(bytes.starts_with(b"%PDF-"));
        let text = String::from_utf8_lossy(&bytes);
        assert!(
            text.contains("/MediaBox[0 0 600 450]"),
            "page is 800x600 px at 0.75 pt"
        );
        assert!(text.contains("FontFile2"), "the font is embedded");
    }
}
