//! One figure to files: render it, encode it with its provenance, write the PNG (and its
//! annotations) atomically. Shared by `render` and scene-file batches.

use super::annotations::Annotations;
use super::atomic::write_atomically;
use super::png::{PARAMS_KEY, encode_png};
use crate::figure_options::{FigureOptions, FigureSpec};
use crate::math::rows_of;
use crate::render::FigureRenderer;
use std::path::Path;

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

/// Renders `spec` and writes it to `png_path` (and the annotations to `annotations_path`).
pub fn write_figure(
    renderer: &mut FigureRenderer,
    options: &FigureOptions,
    spec: &FigureSpec,
    png_path: &Path,
    annotations_path: Option<&Path>,
) -> anyhow::Result<()> {
    let figure =
        renderer.render_sampled(&spec.params, spec.width, spec.height, spec.scale, spec.msaa)?;
    let text = [
        ("Software", software()),
        (PARAMS_KEY, provenance(options, spec)),
    ];
    let bytes = encode_png(&figure.image, &text)?;
    write_atomically(png_path, &bytes)?;
    if let Some(path) = annotations_path {
        let annotations =
            Annotations::new(&figure.scene, &spec.params.camera, spec.width, spec.height);
        write_atomically(path, annotations.to_json().as_bytes())?;
    }
    Ok(())
}
