//! What comes in (the mirror of `export/`, what goes out): the rotation as typed, the options
//! of a figure, scene files; all parsed and validated here, with one typed error that names
//! the flag, key or field at fault.

pub mod figure_options;
pub mod print_width;
pub mod rotation;
pub mod scene_file;

use crate::math::MatrixError;
use crate::math::euler::SequenceError;
pub use crate::shown::{shown_number, shown_text};

pub use figure_options::{FigureOptions, FigureSpec, parse_size};
pub use rotation::{AngleUnit, ResolvedRotation, RotationArgs, RotationText, TypedAngles};
pub use scene_file::{FigureEntry, SceneFile};

/// Where options were typed, which decides the names errors give them: `--scale` on the
/// command line, `scale` in a scene file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Origin {
    #[default]
    CommandLine,
    SceneFile,
}

impl Origin {
    /// The name of the option `key` (a scene-file key, e.g. `axis-angle`) as typed here.
    pub fn name(self, key: &str) -> String {
        match self {
            Origin::CommandLine => format!("--{key}"),
            Origin::SceneFile => key.to_string(),
        }
    }
}

/// What is wrong with something typed. Each names the input (`label`: the flag, the scene
/// key or the panel field) and the problem, on one line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputError {
    #[error("{label}: '{token}' is not a number")]
    NotANumber { label: String, token: String },
    #[error("{label}: '{token}' is not finite")]
    NotFinite { label: String, token: String },
    #[error(
        "{label}: expected {expected} {} ({names}), found {found}",
        if *expected == 1 { "number" } else { "numbers" }
    )]
    Count {
        label: String,
        expected: usize,
        names: &'static str,
        found: usize,
    },
    #[error("{label}: expected 3 rows separated by ';', found {found}")]
    MatrixRows { label: String, found: usize },
    #[error("{label}: row {row} has {found} entries, expected 3")]
    MatrixRow {
        label: String,
        row: usize,
        found: usize,
    },
    #[error("{label}: {reason}")]
    Matrix { label: String, reason: MatrixError },
    #[error("{label}: expected SEQ:A,B,C such as ZXZ:30,45,60")]
    EulerForm { label: String },
    #[error("{label}: {reason}")]
    Sequence {
        label: String,
        reason: SequenceError,
    },
    #[error("{label}: the axis is zero; give a direction such as 0,0,1")]
    ZeroAxis { label: String },
    #[error("{label}: the quaternion is zero; give one such as 1,0,0,0")]
    ZeroQuaternion { label: String },
    #[error("{label}: {message}")]
    Invalid { label: String, message: String },
    #[error(
        "no rotation given: use one of --matrix, --zyz, --zyx, --euler, --axis-angle, --quaternion"
    )]
    Missing,
    #[error("{first} and {second} both give a rotation: give only one")]
    TwoRotations { first: String, second: String },
    #[error("{first} has no effect with {second}: leave one out")]
    NoEffect { first: String, second: String },
    #[error("unknown key '{key}'")]
    UnknownKey { key: String },
    /// A scene file that is not TOML, or not the shape of one (toml's own message).
    #[error("{message}")]
    SceneSyntax { message: String },
    #[error("no figures: add [[figure]] tables, each with a name")]
    NoFigures,
    #[error(
        "each figure needs a name of letters, digits, '-', '_' or '.', at most 100 of them (it names the file)"
    )]
    FigureName,
    #[error("the name '{name}' is used twice")]
    NameTwice { name: String },
    #[error("in the shared defaults: {0}")]
    SharedDefaults(Box<InputError>),
    #[error("{path} line {line}: {error}")]
    InFile {
        path: String,
        line: usize,
        error: Box<InputError>,
    },
    /// A lesson file's problem, at its line where it has one, as compilers write it
    /// (`MY.toml:12: …`), so an editor can jump there.
    #[error("{path}{}: {error}", .line.map_or(String::new(), |l| format!(":{l}")))]
    AtLine {
        path: String,
        line: Option<usize>,
        error: Box<InputError>,
    },
}

impl InputError {
    pub(crate) fn invalid(label: impl Into<String>, message: impl Into<String>) -> InputError {
        InputError::Invalid {
            label: label.into(),
            message: message.into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_where_they_were_typed() {
        assert_eq!(Origin::CommandLine.name("axis-angle"), "--axis-angle");
        assert_eq!(Origin::SceneFile.name("axis-angle"), "axis-angle");
    }
}
