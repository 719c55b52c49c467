//! What leaves the program as files: PNG images with their provenance, SVG, PDF and TikZ
//! figures, animations (APNG, GIF), the annotations of named points, and batches of figures
//! from scene files. Every file is written atomically.

pub mod animation;
pub mod annotations;
pub mod atomic;
pub mod batch;
pub mod figure;
pub mod frame_diff;
pub mod pdf;
pub mod png;
pub mod svg;
pub mod tikz;

/// A number with at most `places` decimals and no trailing zeros, for text formats.
pub fn decimal(value: f64, places: usize) -> String {
    let text = format!("{value:.places$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.')
    } else {
        &text
    };
    if text == "-0" {
        "0".into()
    } else {
        text.into()
    }
}
