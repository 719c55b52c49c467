//! One figure to files: render it, encode it with its provenance, write the PNG (and its
//! annotations) atomically. Shared by `render` and scene-file batches.

use super::annotations::Annotations;
use super::atomic::write_atomically;
use super::png::{PARAMS_KEY, encode_png};
use crate::figure_options::{FigureOptions, FigureSpec};
use crate::math::rows_of;
use crate::render::FigureRenderer;
use crate::render::figure::RenderedFigure;
use std::path::{Path, PathBuf};

/// The program and version, as written into every PNG.
pub fn software() -> String {
    format!("eulerlab {}", env!("CARGO_PKG_VERSION"))
}

/// The exact parameters of a figure: the options as given and what they resolved to.
pub fn provenance(options: &FigureOptions, spec: &FigureSpec) -> String {
    let p = &spec.params;
    serde_json::json!({
        "version": env!("CARGO_PKG_VERSION"),
        "options": options,
        "size": [spec.width, spec.height],
        "scale": spec.scale,
        "msaa": spec.msaa,
        "rotation": rows_of(&p.rotation),
        "construction": p.construction,
        "angles_deg": p.angles.map(f64::to_degrees),
        "camera": p.camera,
        "show": p.show.names(),
        "background": p.background,
    })
    .to_string()
}

/// A rendered figure on its way to files: everything the encoder needs, so encoding and
/// writing can run on another thread while the GPU renders the next figure.
pub struct FinishedFigure {
    pub figure: RenderedFigure,
    pub text: [(&'static str, String); 2],
    pub camera: crate::scene::Camera,
    pub png_path: PathBuf,
    pub annotations_path: Option<PathBuf>,
}

/// Renders `spec` (the GPU part of a figure).
pub fn render_figure(
    renderer: &mut FigureRenderer,
    options: &FigureOptions,
    spec: &FigureSpec,
    png_path: &Path,
    annotations_path: Option<&Path>,
) -> anyhow::Result<FinishedFigure> {
    let figure =
        renderer.render_sampled(&spec.params, spec.width, spec.height, spec.scale, spec.msaa)?;
    Ok(FinishedFigure {
        figure,
        text: [
            ("Software", software()),
            (PARAMS_KEY, provenance(options, spec)),
        ],
        camera: spec.params.camera,
        png_path: png_path.to_path_buf(),
        annotations_path: annotations_path.map(Path::to_path_buf),
    })
}

impl FinishedFigure {
    /// Encodes the PNG and writes it (and the annotations) atomically.
    pub fn write(&self) -> anyhow::Result<()> {
        let bytes = encode_png(&self.figure.image, &self.text)?;
        write_atomically(&self.png_path, &bytes)?;
        if let Some(path) = &self.annotations_path {
            let image = &self.figure.image;
            let annotations = Annotations::new(
                &self.figure.scene,
                &self.camera,
                image.width(),
                image.height(),
            );
            write_atomically(path, annotations.to_json().as_bytes())?;
        }
        Ok(())
    }
}

/// Renders `spec` and writes it to `png_path` (and the annotations to `annotations_path`).
pub fn write_figure(
    renderer: &mut FigureRenderer,
    options: &FigureOptions,
    spec: &FigureSpec,
    png_path: &Path,
    annotations_path: Option<&Path>,
) -> anyhow::Result<()> {
    render_figure(renderer, options, spec, png_path, annotations_path)?.write()
}
