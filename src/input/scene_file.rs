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

use super::{FigureOptions, InputError};
use std::collections::BTreeSet;

/// One `[[figure]]` table: its name, where it starts, and its options or what is wrong.
#[derive(Debug)]
pub struct FigureEntry {
    pub name: String,
    pub line: usize,
    pub annotations: bool,
    pub options: Result<FigureOptions, InputError>,
}

#[derive(Debug)]
pub struct SceneFile {
    pub figures: Vec<FigureEntry>,
}

/// The line (from 1) that byte `offset` of `text` is on.
pub(crate) fn line_at(text: &str, offset: usize) -> usize {
    let before = &text.as_bytes()[..offset.min(text.len())];
    before.iter().filter(|&&b| b == b'\n').count() + 1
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

/// toml's message, on one line.
pub(crate) fn syntax(error: &toml::de::Error) -> InputError {
    let message = error.message();
    let first = message
        .lines()
        .find(|l| !l.trim().is_empty())
        .unwrap_or(message)
        .trim();
    InputError::SceneSyntax {
        message: crate::shown::cut_to(first, 200),
    }
}

fn options_of(table: toml::Table) -> Result<FigureOptions, toml::de::Error> {
    toml::Value::Table(table).try_into()
}

/// A table's options, or what is wrong with them and the key at fault (found by reading
/// the keys one at a time, where the table as a whole does not read).
fn options_from(table: toml::Table) -> Result<FigureOptions, (Option<String>, InputError)> {
    match options_of(table.clone()) {
        Ok(options) => match options.unknown.keys().next() {
            Some(key) => Err((
                Some(key.clone()),
                InputError::UnknownKey {
                    key: super::shown_text(key),
                },
            )),
            None => Ok(options),
        },
        Err(whole) => {
            let culprit = table.iter().find_map(|(key, value)| {
                let alone = toml::Table::from_iter([(key.clone(), value.clone())]);
                options_of(alone).err().map(|e| (key.clone(), e))
            });
            Err(match culprit {
                Some((key, error)) => {
                    let message = syntax(&error).to_string();
                    (Some(key.clone()), InputError::invalid(key, message))
                }
                None => (None, syntax(&whole)),
            })
        }
    }
}

/// The longest figure name: it names a file, with its extension (most file systems allow
/// 255 bytes).
pub const LONGEST_NAME: usize = 100;

fn valid_name(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= LONGEST_NAME
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c))
        && !name.starts_with('.')
}

fn annotations_flag(value: Option<toml::Value>, default: bool) -> Result<bool, InputError> {
    match value {
        None => Ok(default),
        Some(toml::Value::Boolean(b)) => Ok(b),
        Some(_) => Err(InputError::invalid("annotations", "give true or false")),
    }
}

impl SceneFile {
    /// Parses a scene file. `path` names it in errors, each of which gives its line.
    pub fn parse(path: &str, text: &str) -> Result<SceneFile, InputError> {
        let at = |line, error: InputError| InputError::InFile {
            path: path.to_string(),
            line,
            error: Box::new(error),
        };
        let mut table: toml::Table = toml::from_str(text).map_err(|e| {
            let line = e.span().map_or(1, |s| line_at(text, s.start));
            at(line, syntax(&e))
        })?;
        #[derive(serde::Deserialize)]
        struct Figures {
            #[serde(default)]
            figure: Vec<toml::Spanned<toml::Table>>,
        }
        let figures: Figures = toml::from_str(text).map_err(|e| {
            at(
                line_of_key(text, "figure"),
                InputError::invalid(
                    "figure",
                    format!("must be an array of tables ([[figure]]): {}", syntax(&e)),
                ),
            )
        })?;
        table.remove("figure");
        let default_annotations = annotations_flag(table.remove("annotations"), false)
            .map_err(|e| at(line_of_key(text, "annotations"), e))?;
        let defaults = options_from(table).map_err(|(key, error)| {
            let line = key.map_or(1, |key| line_of_key(text, &key));
            at(line, InputError::SharedDefaults(Box::new(error)))
        })?;
        if figures.figure.is_empty() {
            return Err(at(1, InputError::NoFigures));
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
                    Some(toml::Value::String(name)) if valid_name(&name) => Ok(name),
                    _ => Err(InputError::FigureName),
                };
                let shown_name = name.clone().unwrap_or_else(|_| format!("#{}", index + 1));
                let annotations = table.remove("annotations");
                let options = name.and_then(|name| {
                    if !seen.insert(name.clone()) {
                        return Err(InputError::NameTwice { name });
                    }
                    let annotations = annotations_flag(annotations, default_annotations)?;
                    let options = options_from(table).map_err(|(_, e)| e)?.over(&defaults);
                    Ok((options, annotations))
                });
                FigureEntry {
                    name: shown_name,
                    line,
                    annotations: options.as_ref().is_ok_and(|(_, a)| *a),
                    options: options.map(|(o, _)| o),
                }
            })
            .collect();
        Ok(SceneFile { figures: entries })
    }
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

    fn line_of(error: &InputError) -> usize {
        match error {
            InputError::InFile { line, .. } => *line,
            other => panic!("not located: {other}"),
        }
    }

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
    }

    #[test]
    fn file_level_errors_have_a_line() {
        let err = SceneFile::parse("s.toml", "size = \"1x1\"\n[[figure]\nname = 3\n").unwrap_err();
        assert_eq!(line_of(&err), 2, "{err}");
        assert_eq!(err.to_string().lines().count(), 1);
        let err = SceneFile::parse("s.toml", "size = \"1x1\"\n").unwrap_err();
        assert!(err.to_string().contains("no figures"));
        let err =
            SceneFile::parse("s.toml", "\nbogus = 1\n[[figure]]\nname = \"a\"\n").unwrap_err();
        assert_eq!(line_of(&err), 2);
        assert!(err.to_string().contains("unknown key 'bogus'"), "{err}");
    }

    #[test]
    fn a_default_of_the_wrong_type_names_its_key_and_line() {
        let text = "view = \"1,2\"\n\nsize = 3\n[[figure]]\nname = \"a\"\n";
        let err = SceneFile::parse("s.toml", text).unwrap_err();
        assert_eq!(line_of(&err), 3, "{err}");
        assert!(
            err.to_string()
                .starts_with("s.toml line 3: in the shared defaults: size: "),
            "{err}"
        );
        let text = "[[figure]]\nname = \"a\"\nscale = \"big\"\n";
        let file = SceneFile::parse("s.toml", text).unwrap();
        let err = file.figures[0].options.as_ref().unwrap_err().to_string();
        assert!(err.starts_with("scale: "), "{err}");
    }

    #[test]
    fn names_must_be_file_names_and_unique() {
        let text = "[[figure]]\nname = \"a/b\"\n[[figure]]\nname = \"x\"\n[[figure]]\nname = \"x\"\n[[figure]]\nzyz = \"1,2,3\"\n";
        let file = SceneFile::parse("s.toml", text).unwrap();
        assert_eq!(
            file.figures[0].options.as_ref().unwrap_err(),
            &InputError::FigureName
        );
        assert!(file.figures[1].options.is_ok());
        assert!(
            file.figures[2]
                .options
                .as_ref()
                .unwrap_err()
                .to_string()
                .contains("twice")
        );
        assert_eq!(file.figures[3].name, "#4");
        assert!(file.figures[3].options.is_err());
        let long = format!("[[figure]]\nname = \"{}\"\n", "a".repeat(LONGEST_NAME + 1));
        let file = SceneFile::parse("s.toml", &long).unwrap();
        assert_eq!(file.figures[0].name, "#1");
        assert_eq!(
            file.figures[0].options.as_ref().unwrap_err(),
            &InputError::FigureName
        );
    }
}
