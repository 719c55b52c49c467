//! An animation as numbered PNG frames and the line that plays them in a LaTeX beamer
//! frame (`\animategraphics` of the `animate` package), for slides that animate in the PDF
//! itself (`render --animate KIND --frames-dir DIR`). The last frame, the still figure, is
//! repeated for the hold, since `\animategraphics` plays at one rate.

use crate::figure_format::AnimationSpec;
use std::path::Path;

/// The file that plays the frames, beside them.
pub const PLAYER: &str = "animation.tex";

/// How many files the frames take: the animation's frames, then the last one again until
/// `hold` seconds have passed at its rate.
pub fn file_count(animation: &AnimationSpec) -> u32 {
    let held = (animation.hold * f64::from(animation.fps)).round() as u32;
    animation.frames + held.saturating_sub(1)
}

/// Frame `index`'s file name: zero-padded to the widest index (at least three digits), as
/// `\animategraphics` reads the names between its first and last.
pub fn file_name(index: u32, count: u32) -> String {
    let width = (count.saturating_sub(1)).to_string().len().max(3);
    format!("frame-{index:0width$}.png")
}

/// The LaTeX that plays the frames in `dir` (as the document that inputs it names the
/// folder): at the animation's rate, looped unless it plays a set number of times, with
/// controls, as wide as the line.
pub fn player(dir: &Path, animation: &AnimationSpec) -> String {
    let count = file_count(animation);
    let stem = |i| file_name(i, count).trim_end_matches(".png").to_string();
    let base = format!("{}/frame-", dir.display()).replace('\\', "/");
    let first = stem(0).trim_start_matches("frame-").to_string();
    let last = stem(count - 1).trim_start_matches("frame-").to_string();
    let looped = if animation.loops == 0 { "loop," } else { "" };
    format!(
        "% eulerlab: {count} frames at {fps} per second for beamer, with \\usepackage{{animate}}:\n% \\input this file inside a frame.\n\\animategraphics[{looped}controls,autoplay,width=\\linewidth]{{{fps}}}{{{base}}}{{{first}}}{{{last}}}\n",
        fps = animation.fps,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::AnimationKind;

    #[test]
    fn the_frames_are_named_for_animategraphics_and_the_last_is_held() {
        let animation = AnimationSpec {
            kind: AnimationKind::Construction,
            frames: 60,
            fps: 20,
            hold: 2.0,
            loops: 0,
        };
        // 60 frames, then the still figure 39 times more: 40 frames of it, 2 s at 20 per s.
        assert_eq!(file_count(&animation), 99);
        assert_eq!(file_name(7, 99), "frame-007.png");
        assert_eq!(file_name(7, 1001), "frame-0007.png");
        let line = player(Path::new("slides/construction"), &animation);
        assert!(
            line.contains("\\animategraphics[loop,controls,autoplay,width=\\linewidth]{20}{slides/construction/frame-}{000}{098}"),
            "{line}"
        );
    }
}
