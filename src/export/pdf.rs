//! PDF: the projected figure as a one-page PDF (krilla), the page the figure's size at
//! 96 pixels to the inch (a pixel is 0.75 pt, as in CSS and SVG), text kept as text in an
//! embedded subset of the bundled font so it can be searched and copied. The file is tagged
//! PDF/UA-1 (krilla's validator checks it as it writes): the drawing, labels included, is one
//! `Figure` structure element whose alternate text is the figure's description, the
//! background an artifact; the document's title is the description's title, its language
//! English.

use super::provenance::Provenance;
use crate::input::print_width::PrintWidth;
use crate::projected::font::{FONT_BYTES, FontMetrics, ITALIC_FONT_BYTES};
use crate::projected::{Projected, Shape, ShapeKind, Text};
use crate::scene::Rgba;
use crate::scene::palette::srgb8;
use krilla::color::rgb;
use krilla::configure::{Accessibility, ConfigurationBuilder};
use krilla::destination::XyzDestination;
use krilla::geom::{Path, PathBuilder, Point, Rect, Transform};
use krilla::metadata::Metadata;
use krilla::num::NormalizedF32;
use krilla::outline::{Outline, OutlineNode};
use krilla::page::PageSettings;
use krilla::paint::{
    Fill, FillRule, LineCap, LineJoin, RadialGradient, SpreadMethod, Stop, Stroke, StrokeDash,
};
use krilla::surface::Surface;
use krilla::tagging::{Artifact, ArtifactType, BBox, ContentTag, Tag, TagGroup, TagTree};
use krilla::text::{Font, TextDirection};
use krilla::{Document, SerializeSettings};

/// Points per pixel: the figure's pixels at 96 to the inch.
pub const POINTS_PER_PIXEL: f64 = 0.75;

/// The document's language (the catalog's `/Lang` and the structure tree's): the
/// descriptions and the labels are English.
pub const LANGUAGE: &str = "en";

/// The title and the alternate text of a figure that has no description (no lecture figure
/// lacks one; a caller that has none still gets a conforming file).
const UNDESCRIBED: (&str, &str) = ("eulerlab figure", "A figure drawn by eulerlab.");

/// Why the PDF could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PdfError {
    #[error("the figure's size {0}x{1} is not a PDF page size")]
    PageSize(f64, f64),
    #[error("the bundled font could not be loaded")]
    Font,
    #[error("PDF writing failed: {0:?}")]
    Write(krilla::error::KrillaError),
    #[error("the PDF/UA-1 configuration was refused: {0:?}")]
    Configuration(krilla::configure::ConfigurationError),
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

/// krilla's settings for a tagged PDF/UA-1 file (PDF 1.7, XMP metadata with
/// `pdfuaid:part` 1): `Document::finish` refuses a document the validator finds wanting
/// (no title, no language, a figure without alternate text, no outline, a glyph without
/// its Unicode text, …).
fn ua1_settings() -> Result<SerializeSettings, PdfError> {
    let configuration = ConfigurationBuilder::new()
        .with_accessibility_validator(Accessibility::UA1)
        .finish()
        .map_err(PdfError::Configuration)?;
    Ok(SerializeSettings {
        configuration,
        enable_tagging: true,
        ..SerializeSettings::default()
    })
}

/// The figure as PDF bytes, tagged PDF/UA-1: the description's title as the document's
/// title (shown in the viewer's title bar, and the outline's one entry), the description as
/// the alternate text of the one `Figure` that holds everything drawn but the background,
/// the program as its creator and the parameters (JSON) as its subject.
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
    let page_rect = Rect::from_xywh(0.0, 0.0, w as f32, h as f32)
        .ok_or(PdfError::PageSize(figure.width, figure.height))?;
    let faces = Faces {
        upright: Font::new(FONT_BYTES.into(), 0).ok_or(PdfError::Font)?,
        italic: Font::new(ITALIC_FONT_BYTES.into(), 0).ok_or(PdfError::Font)?,
    };
    let (title, alt_text) = match &provenance.description {
        Some(d) => (d.title.clone(), d.text.clone()),
        None => (UNDESCRIBED.0.to_string(), UNDESCRIBED.1.to_string()),
    };
    let mut document = Document::new_with(ua1_settings()?);
    document.set_metadata(
        Metadata::new()
            .title(title.clone())
            .language(LANGUAGE.into())
            .creator(provenance.software.clone())
            .description(provenance.params.clone()),
    );
    let figure_content = {
        let mut page = document.start_page_with(settings);
        let mut surface = page.surface();
        let scale = Transform::from_scale(k as f32, k as f32);
        if figure.background[3] > 0.0 {
            let rect = Rect::from_xywh(0.0, 0.0, figure.width as f32, figure.height as f32);
            if let Some(path) = rect.and_then(|r| {
                let mut b = PathBuilder::new();
                b.push_rect(r);
                b.finish()
            }) {
                // The page's background says nothing: an artifact, outside the structure.
                let background = Artifact::new(ArtifactType::Background, Some(page_rect));
                surface.start_tagged(ContentTag::Artifact(background));
                surface.push_transform(&scale);
                surface.set_fill(Some(fill(figure.background)));
                surface.draw_path(&path);
                surface.pop();
                surface.end_tagged();
            }
        }
        // Everything else, the labels too, is the figure: one unit whose alternate text
        // says what it shows (the labels alone, read out of place, would not).
        let content = surface.start_tagged(ContentTag::Other);
        surface.push_transform(&scale);
        for shape in &figure.shapes {
            draw_shape(&mut surface, shape);
        }
        for text in &figure.texts {
            draw_text(&mut surface, &faces, text);
        }
        surface.pop();
        surface.end_tagged();
        surface.finish();
        page.finish();
        content
    };
    let mut figure_tag =
        TagGroup::new(Tag::Figure(Some(alt_text)).with_bbox(Some(BBox::new(0, page_rect))));
    figure_tag.push(figure_content);
    let mut tree = TagTree::new().with_lang(Some(LANGUAGE.into()));
    tree.push(figure_tag);
    document.set_tag_tree(tree);
    // PDF/UA-1 wants an outline: one entry, the title, at the page's top.
    let mut outline = Outline::new();
    outline.push_child(OutlineNode::new(
        title,
        XyzDestination::new(0, Point::from_xy(0.0, 0.0)),
    ));
    document.set_outline(outline);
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

    #[test]
    fn a_described_figure_is_tagged_pdf_ua_with_its_description_as_alt_text() {
        let provenance = Provenance {
            description: Some(crate::scene::describe::Description {
                title: "ZYZ Euler angles φ = 30°".into(),
                text: "The unit sphere, θ = 45°.".into(),
            }),
            ..Provenance::for_tests("{}")
        };
        let bytes = pdf_document(&crate::projected::lecture_example(), &provenance, None).unwrap();
        let text = String::from_utf8_lossy(&bytes);
        // Text strings outside ASCII are UTF-16BE with a byte order mark, in hex.
        let utf16 = |s: &str| -> String {
            let units = std::iter::once(0xFEFF).chain(s.encode_utf16());
            units.map(|u| format!("{u:04X}")).collect()
        };
        let alt = format!("/Alt<{}>", utf16("The unit sphere, θ = 45°."));
        let figure = text.find("/S/Figure").expect("a Figure structure element");
        let end = figure + text[figure..].find("endobj").unwrap();
        assert!(text[figure..end].contains(&alt), "{}", &text[figure..end]);
        assert_eq!(
            text.matches("/Type/StructElem").count(),
            2,
            "the Document and the Figure in it, no other element"
        );
        assert!(text.contains("/S/Document"));
        assert!(text.contains("/MarkInfo<</Marked true"), "tagged");
        assert!(text.contains("/Lang(en)"), "in English");
        assert!(text.contains(&format!("/Title<{}>", utf16("ZYZ Euler angles φ = 30°"))));
        assert!(
            text.contains("<pdfuaid:part>1</pdfuaid:part>"),
            "claims PDF/UA-1"
        );
        assert!(
            text[figure..end].contains("/BBox[0 0 600 450]"),
            "the Figure covers the page"
        );
    }

    #[test]
    fn an_undescribed_figure_still_conforms() {
        let bytes = pdf_document(
            &crate::projected::lecture_example(),
            &Provenance::for_tests("{}"),
            None,
        )
        .unwrap();
        let text = String::from_utf8_lossy(&bytes);
        assert!(
            text.contains(&format!("/Alt({})", UNDESCRIBED.1)),
            "a fallback"
        );
        assert!(text.contains(&format!("/Title({})", UNDESCRIBED.0)));
    }

    #[test]
    fn the_settings_have_krilla_refuse_what_pdf_ua_forbids() {
        // An untitled document with an undescribed figure: krilla's validator says no. (It
        // does not check the language, which `pdf_document` sets itself.)
        let mut document = Document::new_with(ua1_settings().unwrap());
        let mut page = document.start_page();
        let mut surface = page.surface();
        let id = surface.start_tagged(ContentTag::Other);
        surface.end_tagged();
        surface.finish();
        page.finish();
        let mut figure = TagGroup::new(Tag::Figure(None));
        figure.push(id);
        let mut tree = TagTree::new();
        tree.push(figure);
        document.set_tag_tree(tree);
        let Err(krilla::error::KrillaError::Validation(errors)) = document.finish() else {
            panic!("a PDF/UA-1 document without title or alt text was written");
        };
        let errors: Vec<_> = errors.into_iter().map(|(e, _)| e).collect();
        use krilla::configure::ValidationError as V;
        assert!(errors.contains(&V::NoDocumentTitle), "{errors:?}");
        assert!(errors.contains(&V::MissingAltText(None)), "{errors:?}");
        assert!(errors.contains(&V::MissingDocumentOutline), "{errors:?}");
    }
}
