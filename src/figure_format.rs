//! Which file a figure becomes: PNG, SVG, PDF, TikZ or GIF, from `--format` or the output's
//! extension; and an animation's kind, frame count and rate.

use crate::scene::AnimationKind;
use std::path::Path;

/// A figure's file format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum OutputFormat {
    /// Raster, through the GPU renderer (an animated PNG with `--animate`).
    Png,
    /// Vector: the projected figure, no GPU.
    Svg,
    Pdf,
    /// A `tikzpicture` (`.tex`).
    Tikz,
    /// Raster with a 256-colour palette, for animations.
    Gif,
}

pub const KNOWN_FORMATS: &str = "png, svg, pdf, tikz, gif";
pub const KNOWN_EXTENSIONS: &str = ".png, .svg, .pdf, .tex, .gif";

impl OutputFormat {
    pub const ALL: [OutputFormat; 5] = [
        OutputFormat::Png,
        OutputFormat::Svg,
        OutputFormat::Pdf,
        OutputFormat::Tikz,
        OutputFormat::Gif,
    ];

    pub fn name(self) -> &'static str {
        match self {
            OutputFormat::Png => "png",
            OutputFormat::Svg => "svg",
            OutputFormat::Pdf => "pdf",
            OutputFormat::Tikz => "tikz",
            OutputFormat::Gif => "gif",
        }
    }

    /// The file extension, without its dot.
    pub fn extension(self) -> &'static str {
        match self {
            OutputFormat::Tikz => "tex",
            other => other.name(),
        }
    }

    /// Drawn from the projected figure, without a GPU.
    pub fn is_vector(self) -> bool {
        matches!(
            self,
            OutputFormat::Svg | OutputFormat::Pdf | OutputFormat::Tikz
        )
    }

    /// The format a path's extension names.
    pub fn from_path(path: &Path) -> Result<OutputFormat, String> {
        let extension = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match extension.as_deref() {
            Some(ext) => OutputFormat::ALL
                .into_iter()
                .find(|f| f.extension() == ext)
                .ok_or_else(|| {
                    format!(
                        "unknown extension '.{}' (known: {KNOWN_EXTENSIONS}; or give --format {KNOWN_FORMATS})",
                        crate::shown::shown_text(ext)
                    )
                }),
            None => Err(format!(
                "'{}' has no extension (known: {KNOWN_EXTENSIONS}; or give --format {KNOWN_FORMATS})",
                crate::shown::shown_path(path)
            )),
        }
    }
}

impl std::str::FromStr for OutputFormat {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        OutputFormat::ALL
            .into_iter()
            .find(|f| f.name() == s.trim())
            .ok_or_else(|| {
                format!(
                    "unknown format '{}' (known: {KNOWN_FORMATS})",
                    crate::shown::shown_text(s)
                )
            })
    }
}

/// The names `--animate` and `--play` take.
pub const KNOWN_ANIMATIONS: &str =
    "construction, intrinsic, extrinsic, readings, euler-turn, gimbal-lock, interpolation, compose";

/// The animations `--animate` names.
pub fn parse_animation_kind(name: &str) -> Result<AnimationKind, String> {
    match name.trim() {
        "construction" => Ok(AnimationKind::Construction),
        "intrinsic" => Ok(AnimationKind::Intrinsic),
        "extrinsic" => Ok(AnimationKind::Extrinsic),
        "readings" => Ok(AnimationKind::Readings),
        "euler-turn" => Ok(AnimationKind::EulerTheorem),
        "gimbal-lock" => Ok(AnimationKind::GimbalLock),
        "interpolation" => Ok(AnimationKind::Interpolation),
        "compose" => Ok(AnimationKind::Compose),
        other => Err(format!(
            "unknown animation '{}' (known: {KNOWN_ANIMATIONS})",
            crate::shown::shown_text(other)
        )),
    }
}

/// The name `--animate` takes for an animation.
pub fn animation_name(kind: AnimationKind) -> &'static str {
    match kind {
        AnimationKind::Construction => "construction",
        AnimationKind::Intrinsic => "intrinsic",
        AnimationKind::Extrinsic => "extrinsic",
        AnimationKind::Readings => "readings",
        AnimationKind::EulerTheorem => "euler-turn",
        AnimationKind::GimbalLock => "gimbal-lock",
        AnimationKind::Interpolation => "interpolation",
        AnimationKind::Compose => "compose",
    }
}

/// An animated figure: which story, how many frames, how fast.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct AnimationSpec {
    #[serde(serialize_with = "serialize_kind")]
    pub kind: AnimationKind,
    pub frames: u32,
    pub fps: u32,
    /// Seconds the last frame stays: where the story's point is, before it starts over.
    pub hold: f64,
    /// How many times it plays; 0 for ever.
    pub loops: u32,
}

fn serialize_kind<S: serde::Serializer>(kind: &AnimationKind, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(animation_name(*kind))
}

pub const DEFAULT_FRAMES: u32 = 60;
pub const DEFAULT_FPS: u32 = 20;
pub const MAX_FRAMES: u32 = 1000;
pub const DEFAULT_HOLD_SECONDS: f64 = 2.0;
pub const MAX_HOLD_SECONDS: f64 = 60.0;

/// How an animation's frames are timed: each 1/fps s, the last `hold` s, played `loops`
/// times (0: for ever).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timing {
    pub fps: u32,
    pub hold: f64,
    pub loops: u32,
}

impl AnimationSpec {
    pub fn timing(&self) -> Timing {
        Timing {
            fps: self.fps,
            hold: self.hold,
            loops: self.loops,
        }
    }
}

impl AnimationSpec {
    /// The moment of frame `index`: evenly from the start (t = 0) to the end; the last frame
    /// is the still figure (`None`), without the animation's caption.
    pub fn moment(&self, index: u32) -> Option<crate::scene::AnimationFrame> {
        let last = self.frames.saturating_sub(1);
        (index < last).then(|| crate::scene::AnimationFrame {
            kind: self.kind,
            t: f64::from(index) / f64::from(last),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_from_extensions_and_names() {
        assert_eq!(
            OutputFormat::from_path(Path::new("a/b.PDF")),
            Ok(OutputFormat::Pdf)
        );
        assert_eq!(
            OutputFormat::from_path(Path::new("fig.tex")),
            Ok(OutputFormat::Tikz)
        );
        assert!(
            OutputFormat::from_path(Path::new("fig.jpg"))
                .unwrap_err()
                .contains(".jpg")
        );
        assert!(
            OutputFormat::from_path(Path::new("fig"))
                .unwrap_err()
                .contains("no extension")
        );
        assert_eq!("tikz".parse::<OutputFormat>(), Ok(OutputFormat::Tikz));
        assert!("tex".parse::<OutputFormat>().is_err());
        for f in OutputFormat::ALL {
            assert_eq!(f.name().parse::<OutputFormat>(), Ok(f));
        }
    }

    #[test]
    fn frames_run_from_the_start_to_the_still_figure() {
        let spec = AnimationSpec {
            kind: AnimationKind::Construction,
            frames: 5,
            fps: 10,
            hold: 2.0,
            loops: 0,
        };
        assert_eq!(spec.moment(0).unwrap().t, 0.0);
        assert_eq!(spec.moment(3).unwrap().t, 0.75);
        assert_eq!(spec.moment(4), None);
        for kind in AnimationKind::ALL {
            assert_eq!(parse_animation_kind(animation_name(kind)), Ok(kind));
        }
    }
}
