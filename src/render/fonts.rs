//! The bundled font for everything egui draws (the panel, and the 3D labels of the window and
//! of the PNG): DejaVu Sans from `assets/fonts/`, the font of the vector figures too. It has
//! the glyphs the lecture's notation needs (‖, ᵀ, −, °, φ, θ, ψ), which egui's own fonts
//! lack; they stay behind it as fallbacks.

use crate::projected::font::{FONT_BYTES, ITALIC_FONT_BYTES};

const NAME: &str = "DejaVu Sans";
const ITALIC_NAME: &str = "DejaVu Sans Oblique";

/// The family the labels set their symbols in (θ, φ, ψ, x, y, z).
pub fn italic() -> egui::FontFamily {
    egui::FontFamily::Name(ITALIC_NAME.into())
}

/// Makes DejaVu Sans the first proportional font of `ctx`, and a fallback of the monospace
/// one (for the signs its own font lacks).
pub fn install(ctx: &egui::Context) {
    let mut fonts = egui::FontDefinitions::default();
    fonts.font_data.insert(
        NAME.into(),
        std::sync::Arc::new(egui::FontData::from_static(FONT_BYTES)),
    );
    fonts
        .families
        .entry(egui::FontFamily::Proportional)
        .or_default()
        .insert(0, NAME.into());
    fonts
        .families
        .entry(egui::FontFamily::Monospace)
        .or_default()
        .push(NAME.into());
    fonts.font_data.insert(
        ITALIC_NAME.into(),
        std::sync::Arc::new(egui::FontData::from_static(ITALIC_FONT_BYTES)),
    );
    fonts
        .families
        .insert(italic(), vec![ITALIC_NAME.into(), NAME.into()]);
    ctx.set_fonts(fonts);
}

#[cfg(test)]
mod tests {
    /// Every sign the panel and the labels write is in the bundled font.
    #[test]
    fn the_font_has_the_lectures_signs() {
        let face = ttf_parser::Face::parse(super::FONT_BYTES, 0).unwrap();
        for c in "‖ᵀ−°φθψ×·≤±→".chars() {
            assert!(face.glyph_index(c).is_some(), "no glyph for {c}");
        }
    }
}
