//! Scene files: a batch of named figures in TOML, each with the options of `render` (shared
//! defaults at the top of the file). A bad figure is reported with its name and line, and
//! the others are still rendered.
//!
//! ```toml
//! size = "800x600"          # defaults for every figure
//!
//! [[figure]]
//! name = "north-pole-path"  # written as north-pole-path.png
//! zyz = "30,45,60"
//! format = "pdf"            # or png (the default), svg, tikz, gif; also at the top
//! hide = ["euler-axis", "spin"]
//! annotations = true        # also north-pole-path.json
//! ```

use super::figure::{Destination, FinishedFigure, LazyRenderer, render_figure};
use crate::figure_format::OutputFormat;
use crate::figure_options::{FigureOptions, FigureSpec};
use crate::render::FigureRenderer;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// What is wrong with the file as a whole (nothing can be rendered).
#[derive(Debug, thiserror::Error)]
#[error("{path} line {line}: {message}")]
pub struct SceneFileError {
    pub path: String,
    pub line: usize,
    pub message: String,
}

/// One `[[figure]]` table: its name, where it starts, and its options or what is wrong.
#[derive(Debug)]
pub struct FigureEntry {
    pub name: String,
    pub line: usize,
    pub annotations: bool,
    pub options: Result<FigureOptions, String>,
}

#[derive(Debug)]
pub struct SceneFile {
    pub figures: Vec<FigureEntry>,
}

fn line_at(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

/// The line where `key = ` first starts a line, for errors in the shared defaults.
fn line_of_key(text: &str, key: &str) -> usize {
    text.lines()
        .position(|l| {
            l.trim_start()
                .strip_prefix(key)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        })
        .map_or(1, |i| i + 1)
}

/// The message of a deserialisation error, on one line, with scene-file key names rather
/// than flags.
fn one_line(message: &str) -> String {
    let first = message
        .lines()
        .find(|l| !l.trim().is_empty())
        .unwrap_or(message)
        .trim();
    first.strip_prefix("--").unwrap_or(first).to_string()
}

fn options_from(table: toml::Table) -> Result<FigureOptions, String> {
    let options: FigureOptions = toml::Value::Table(table)
        .try_into()
        .map_err(|e: toml::de::Error| one_line(e.message()))?;
    if let Some(key) = options.unknown.keys().next() {
        return Err(format!("unknown key '{key}'"));
    }
    Ok(options)
}

fn valid_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
        && !name.starts_with('.')
}

impl SceneFile {
    /// Parses a scene file. `path` names it in errors.
    pub fn parse(path: &str, text: &str) -> Result<SceneFile, SceneFileError> {
        let error = |line, message: String| SceneFileError {
            path: path.to_string(),
            line,
            message,
        };
        let mut table: toml::Table = toml::from_str(text).map_err(|e| {
            let line = e.span().map_or(1, |s| line_at(text, s.start));
            error(line, one_line(e.message()))
        })?;
        #[derive(serde::Deserialize)]
        struct Figures {
            #[serde(default)]
            figure: Vec<toml::Spanned<toml::Table>>,
        }
        let figures: Figures = toml::from_str(text).map_err(|e| {
            error(
                1,
                format!(
                    "'figure' must be an array of tables ([[figure]]): {}",
                    one_line(e.message())
                ),
            )
        })?;
        table.remove("figure");
        let default_annotations = match table.remove("annotations") {
            None => false,
            Some(toml::Value::Boolean(b)) => b,
            Some(_) => {
                return Err(error(
                    line_of_key(text, "annotations"),
                    "annotations must be true or false".into(),
                ));
            }
        };
        let defaults = options_from(table).map_err(|message| {
            let key = message.split('\'').nth(1).unwrap_or("");
            error(
                line_of_key(text, key),
                format!("in the shared defaults: {message}"),
            )
        })?;
        if figures.figure.is_empty() {
            return Err(error(
                1,
                "no figures: add [[figure]] tables, each with a name".into(),
            ));
        }
        let mut seen = BTreeSet::new();
        let entries = figures
            .figure
            .into_iter()
            .enumerate()
            .map(|(index, spanned)| {
                let line = line_at(text, spanned.span().start);
                let mut table = spanned.into_inner();
                let name = match table.remove("name") {
                    Some(toml::Value::String(name)) => name,
                    _ => format!("#{}", index + 1),
                };
                let annotations = table.remove("annotations");
                let options = (|| {
                    if !valid_name(&name) {
                        return Err("each figure needs a name of letters, digits, '-', '_' or '.' (it names the file)".to_string());
                    }
                    if !seen.insert(name.clone()) {
                        return Err(format!("the name '{name}' is used twice"));
                    }
                    let annotations = match annotations {
                        None => default_annotations,
                        Some(toml::Value::Boolean(b)) => b,
                        Some(_) => return Err("annotations must be true or false".into()),
                    };
                    let options = options_from(table)?.over(&defaults);
                    Ok((options, annotations))
                })();
                FigureEntry {
                    name,
                    line,
                    annotations: options.as_ref().is_ok_and(|(_, a)| *a),
                    options: options.map(|(o, _)| o),
                }
            })
            .collect();
        Ok(SceneFile { figures: entries })
    }
}

/// The outcome of a batch.
#[derive(Debug, Default)]
pub struct BatchReport {
    pub written: Vec<PathBuf>,
    /// One line per failed figure: its name, its line and what is wrong.
    pub failures: Vec<String>,
    pub warnings: Vec<String>,
}

/// Checks every figure's options (no GPU).
pub fn resolve_all(file: &SceneFile) -> Vec<Result<(FigureOptions, FigureSpec), String>> {
    file.figures
        .iter()
        .map(|entry| {
            let options = entry.options.clone()?;
            let spec = options.resolve().map_err(|e| one_line(&e.to_string()))?;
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
    make_renderer: impl FnOnce() -> anyhow::Result<FigureRenderer>,
    mut progress: impl FnMut(&str),
) -> anyhow::Result<BatchReport> {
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
            let rendered = figure.and_then(|(options, spec)| {
                report.warnings.extend(
                    spec.warnings
                        .iter()
                        .map(|w| format!("figure '{}': {w}", entry.name)),
                );
                let format = spec.format.unwrap_or(OutputFormat::Png);
                let path = out_dir.join(format!("{}.{}", entry.name, format.extension()));
                spec.format_for(&path)
                    .map_err(|e| one_line(&e.to_string()))?;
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
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"
size = "400x300"
view = "30,20"

[[figure]]
name = "one"
zyz = "30,45,60"
hide = ["euler-axis", "spin"]

[[figure]]
name = "two"
zyx = "10,90,20"
annotations = true
size = "200x100"
"#;

    #[test]
    fn figures_take_the_shared_defaults() {
        let file = SceneFile::parse("good.toml", GOOD).unwrap();
        assert_eq!(file.figures.len(), 2);
        let one = file.figures[0].options.as_ref().unwrap();
        assert_eq!(one.size.as_deref(), Some("400x300"));
        assert_eq!(one.hide.as_deref(), Some("euler-axis,spin"));
        assert_eq!(file.figures[0].line, 5);
        let two = file.figures[1].options.as_ref().unwrap();
        assert_eq!(two.size.as_deref(), Some("200x100"));
        assert!(file.figures[1].annotations);
        let specs = resolve_all(&file);
        assert!(specs.iter().all(Result::is_ok));
    }

    #[test]
    fn a_bad_figure_is_reported_with_its_line_and_the_rest_stand() {
        let text = "[[figure]]\nname = \"ok\"\n\n[[figure]]\nname = \"bad\"\nzyz = \"1,2\"\n\n[[figure]]\nname = \"typo\"\nszie = \"1x1\"\n";
        let file = SceneFile::parse("s.toml", text).unwrap();
        let resolved = resolve_all(&file);
        assert!(resolved[0].is_ok());
        assert_eq!(
            resolved[1].as_ref().unwrap_err(),
            "zyz: expected 3 numbers (PHI,THETA,PSI), found 2"
        );
        assert_eq!(file.figures[1].line, 4);
        assert_eq!(resolved[2].as_ref().unwrap_err(), "unknown key 'szie'");
    }

    #[test]
    fn file_level_errors_have_a_line() {
        let err = SceneFile::parse("s.toml", "size = \"1x1\"\n[[figure]\nname = 3\n").unwrap_err();
        assert_eq!(err.line, 2, "{err}");
        assert_eq!(err.to_string().lines().count(), 1);
        let err = SceneFile::parse("s.toml", "size = \"1x1\"\n").unwrap_err();
        assert!(err.to_string().contains("no figures"));
        let err =
            SceneFile::parse("s.toml", "\nbogus = 1\n[[figure]]\nname = \"a\"\n").unwrap_err();
        assert_eq!(err.line, 2);
        assert!(err.to_string().contains("unknown key 'bogus'"), "{err}");
    }

    #[test]
    fn names_must_be_file_names_and_unique() {
        let text = "[[figure]]\nname = \"a/b\"\n[[figure]]\nname = \"x\"\n[[figure]]\nname = \"x\"\n[[figure]]\nzyz = \"1,2,3\"\n";
        let file = SceneFile::parse("s.toml", text).unwrap();
        assert!(file.figures[0].options.is_err());
        assert!(file.figures[1].options.is_ok());
        assert!(
            file.figures[2]
                .options
                .as_ref()
                .unwrap_err()
                .contains("twice")
        );
        assert_eq!(file.figures[3].name, "#4");
        assert!(file.figures[3].options.is_err());
    }
}
