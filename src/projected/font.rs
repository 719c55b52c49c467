//! The bundled font (DejaVu Sans, `assets/fonts/`): its bytes for the PDF writer, and the
//! metrics the projection lays labels out with, so every vector back end agrees on where
//! text goes.

use std::sync::OnceLock;

/// DejaVu Sans: Latin, Greek and the mathematical signs the labels use (θ, φ, ψ, °, −, ᵀ).
pub static FONT_BYTES: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

/// DejaVu Sans Oblique, the same glyphs slanted and with the same advance widths: the
/// italic of the symbols.
pub static ITALIC_FONT_BYTES: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans-Oblique.ttf");

/// The family name the SVG asks for (with fallbacks).
pub const FONT_FAMILY: &str = "DejaVu Sans, Verdana, sans-serif";

/// Horizontal metrics of the bundled font, in ems.
pub struct FontMetrics {
    face: ttf_parser::Face<'static>,
    units_per_em: f64,
    /// Above the baseline, in ems (positive).
    pub ascender: f64,
    /// Below the baseline, in ems (negative).
    pub descender: f64,
}

impl FontMetrics {
    /// The bundled font's metrics, parsed once.
    pub fn get() -> &'static FontMetrics {
        static METRICS: OnceLock<FontMetrics> = OnceLock::new();
        METRICS.get_or_init(|| {
            let face = ttf_parser::Face::parse(FONT_BYTES, 0).expect("the bundled font parses");
            let units_per_em = f64::from(face.units_per_em());
            FontMetrics {
                ascender: f64::from(face.ascender()) / units_per_em,
                descender: f64::from(face.descender()) / units_per_em,
                face,
                units_per_em,
            }
        })
    }

    /// The advance width of `text` set at `size` (no kerning, as the writers set it).
    pub fn width(&self, text: &str, size: f64) -> f64 {
        let units: f64 = text
            .chars()
            .map(|c| {
                self.face
                    .glyph_index(c)
                    .and_then(|g| self.face.glyph_hor_advance(g))
                    .map_or(0.6 * self.units_per_em, f64::from)
            })
            .sum();
        units / self.units_per_em * size
    }

    /// Whether the font has a glyph for every character of `text`.
    #[cfg(test)]
    fn covers(&self, text: &str) -> bool {
        text.chars()
            .all(|c| c.is_whitespace() || self.face.glyph_index(c).is_some())
    }

    /// The height of a line of text at `size`.
    pub fn line_height(&self, size: f64) -> f64 {
        (self.ascender - self.descender) * size
    }

    /// How far below the middle of a line its baseline lies, at `size`.
    pub fn baseline_below_middle(&self, size: f64) -> f64 {
        (self.ascender + self.descender) / 2.0 * size
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn metrics_are_plausible_and_cover_the_labels() {
        let m = FontMetrics::get();
        assert!(m.ascender > 0.7 && m.ascender < 1.1 && m.descender < 0.0);
        let w = m.width("Q", 18.0);
        assert!(w > 8.0 && w < 18.0, "{w}");
        assert!(m.width("θ = 45°", 16.0) > m.width("θ", 16.0) * 3.0);
        assert!(m.covers("θ φ ψ ° − ‖ ᵀ k x y z n o a N Q"));
    }
}
