//! What leaves the program as files: PNG images with their provenance, SVG, PDF and TikZ
//! figures, animations (APNG, GIF), the annotations of named points, and batches of figures
//! from scene files, and practice worksheets (LaTeX, JSON). Every file is written atomically.

pub mod animation;
pub mod annotations;
pub mod atomic;
pub mod batch;
pub mod color_names;
pub mod figure;
pub mod frame_diff;
pub mod frames;
pub mod notebook;
pub mod pdf;
pub mod png;
pub mod provenance;
pub mod svg;
pub mod tikz;
pub mod worksheet;

use crate::render::RenderError;
use std::sync::Arc;

/// Why a figure could not be made or written.
#[derive(Debug, thiserror::Error)]
pub enum ExportError {
    #[error(transparent)]
    Render(#[from] RenderError),
    /// The renderer could not be made for an earlier figure, and is not tried again.
    #[error(transparent)]
    NoRenderer(Arc<RenderError>),
    #[error(transparent)]
    Write(#[from] atomic::WriteError),
    #[error(transparent)]
    Png(#[from] png::EncodeError),
    #[error(transparent)]
    Gif(#[from] animation::GifError),
    #[error(transparent)]
    Pdf(#[from] pdf::PdfError),
    #[error("the animation's encoder stopped")]
    EncoderStopped,
}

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
