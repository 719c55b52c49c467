//! A scene file's figures rendered in one go: every good figure is written (each as
//! `NAME.EXT` for its format), a bad one is reported with its name and line, and the GPU
//! renders one figure while a second thread encodes and writes the one before.

use super::figure::{Destination, FinishedFigure, LazyRenderer, render_figure};
use crate::figure_format::OutputFormat;
use crate::input::{FigureOptions, FigureSpec, InputError, Origin, SceneFile};
use crate::render::{FigureRenderer, RenderError};
use std::path::{Path, PathBuf};

/// The outcome of a batch.
#[derive(Debug, Default)]
pub struct BatchReport {
    pub written: Vec<PathBuf>,
    /// One line per failed figure: its name, its line and what is wrong.
    pub failures: Vec<String>,
    pub warnings: Vec<String>,
}

/// Checks every figure's options (no GPU).
pub fn resolve_all(file: &SceneFile) -> Vec<Result<(FigureOptions, FigureSpec), InputError>> {
    file.figures
        .iter()
        .map(|entry| {
            let options = entry.options.clone()?;
            let spec = options.resolve_in(Origin::SceneFile)?;
            Ok((options, spec))
        })
        .collect()
}

/// Renders every good figure of `file` into `out_dir` (each as `NAME.EXT` for its format);
/// `renderer` is made only if some good figure is raster. `progress` is told after each figure. The GPU renders one figure while a
/// second thread encodes and writes the one before.
pub fn render_batch(
    file: &SceneFile,
    out_dir: &Path,
    make_renderer: impl FnOnce() -> Result<FigureRenderer, RenderError>,
    mut progress: impl FnMut(&str),
) -> BatchReport {
    let mut report = BatchReport::default();
    let resolved = resolve_all(file);
    let mut outcomes: Vec<Result<Vec<PathBuf>, String>> = Vec::with_capacity(resolved.len());
    let mut renderer = LazyRenderer::new(make_renderer);
    let (to_writer, finished) = std::sync::mpsc::sync_channel::<(usize, FinishedFigure)>(2);
    let written = std::thread::scope(|scope| {
        let writer = scope.spawn(move || {
            finished
                .into_iter()
                .map(|(index, figure)| {
                    let files = figure.files();
                    (
                        index,
                        figure.write().map(|()| files).map_err(|e| format!("{e:#}")),
                    )
                })
                .collect::<Vec<_>>()
        });
        for (index, (entry, figure)) in file.figures.iter().zip(resolved).enumerate() {
            let rendered = figure
                .map_err(|e| e.to_string())
                .and_then(|(options, spec)| {
                    report.warnings.extend(
                        spec.warnings
                            .iter()
                            .map(|w| format!("figure '{}': {w}", entry.name)),
                    );
                    let format = spec.format.unwrap_or(OutputFormat::Png);
                    let path = out_dir.join(format!("{}.{}", entry.name, format.extension()));
                    spec.format_for(&path, Origin::SceneFile)
                        .map_err(|e| e.to_string())?;
                    let json = entry
                        .annotations
                        .then(|| out_dir.join(format!("{}.json", entry.name)));
                    let to = Destination {
                        path: &path,
                        format,
                        annotations: json.as_deref(),
                    };
                    render_figure(&mut renderer, &options, &spec, &to, &mut || {})
                        .map_err(|e| format!("{e:#}"))
                });
            match rendered {
                Ok(figure) => {
                    outcomes.push(Ok(Vec::new()));
                    if to_writer.send((index, figure)).is_err() {
                        break;
                    }
                }
                Err(message) => outcomes.push(Err(message)),
            }
            progress(&entry.name);
        }
        drop(to_writer);
        writer.join().unwrap_or_default()
    });
    for (index, outcome) in written {
        outcomes[index] = outcome;
    }
    for (entry, outcome) in file.figures.iter().zip(outcomes) {
        match outcome {
            Ok(files) => report.written.extend(files),
            Err(message) => report.failures.push(format!(
                "figure '{}' (line {}): {message}",
                entry.name, entry.line
            )),
        }
    }
    report
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_figure_is_checked_and_a_bad_one_names_its_key() {
        let text = "[[figure]]\nname = \"ok\"\n\n[[figure]]\nname = \"bad\"\nzyz = \"1,2\"\n\n[[figure]]\nname = \"typo\"\nszie = \"1x1\"\n";
        let file = SceneFile::parse("s.toml", text).unwrap();
        let resolved = resolve_all(&file);
        assert!(resolved[0].is_ok());
        assert_eq!(
            resolved[1].as_ref().unwrap_err().to_string(),
            "zyz: expected 3 numbers (PHI,THETA,PSI), found 2"
        );
        assert_eq!(file.figures[1].line, 4);
        assert_eq!(
            resolved[2].as_ref().unwrap_err().to_string(),
            "unknown key 'szie'"
        );
    }
}
