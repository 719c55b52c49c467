//! The texts' measures and rules that `placement` builds on: the captions broken into lines
//! that fit, the room they take, the legend's sizes, and the side a label beside a radius
//! takes.

use super::font::FontMetrics;
pub use super::rect::Rect;
use crate::scene::Scene;
use crate::scene::camera::pixel_of;

/// How far a label's halo reaches beyond its glyphs, in points, in every format.
pub const HALO_REACH: f64 = 1.0;

/// The captions' text size, margin from the corner and line spacing, in points.
pub const CAPTION_SIZE: f64 = 14.0;
pub(crate) const CAPTION_MARGIN: [f64; 2] = [14.0, 12.0];
const CAPTION_LINE: f64 = 20.0;

/// The captions (the scene's notes) as lines in the top-left corner, each fitting a picture
/// `width` points wide: broken after a clause (`:`, `;`, `,`) where one fits, so that
/// formulas stay whole, else at spaces. Every line with its top-left corner, in points.
pub fn caption_lines(notes: &[String], width: f64) -> Vec<(String, [f64; 2])> {
    let metrics = FontMetrics::get();
    let room = (width - 2.0 * CAPTION_MARGIN[0]).max(CAPTION_SIZE * 8.0);
    let fits = |line: &str| metrics.width(line, CAPTION_SIZE) <= room;
    let mut lines: Vec<String> = Vec::new();
    for note in notes {
        let mut line = String::new();
        for clause in clauses(note) {
            let longer = join(&line, clause);
            if fits(&longer) {
                line = longer;
                continue;
            }
            if !line.is_empty() {
                lines.push(std::mem::take(&mut line));
            }
            // A clause too long for a line of its own is broken at spaces.
            for word in clause.split(' ') {
                let longer = join(&line, word);
                if fits(&longer) || line.is_empty() {
                    line = longer;
                } else {
                    lines.push(std::mem::replace(&mut line, word.to_string()));
                }
            }
        }
        lines.push(line);
    }
    lines
        .into_iter()
        .enumerate()
        .map(|(i, line)| {
            let top = CAPTION_MARGIN[1] + CAPTION_LINE * i as f64;
            (line, [CAPTION_MARGIN[0], top])
        })
        .collect()
}

/// How much of a picture `size` points large the captions of `notes` take from its top, as
/// a fraction of its height: their lines, their margin and a gap below, so that a still
/// figure can leave them room (`Scene::leave_room_above`). 0 without captions.
pub fn caption_room(notes: &[String], size: [f64; 2]) -> f64 {
    let lines = caption_lines(notes, size[0]);
    let Some((_, [_, last_top])) = lines.last() else {
        return 0.0;
    };
    let gap = CAPTION_MARGIN[1];
    (last_top + CAPTION_SIZE * 1.25 + gap) / size[1]
}

/// Shrinks a still figure of `pixels` at `scale` pixels per point so that its captions
/// have the top band to themselves (the PNG and the vector formats call this alike).
pub fn make_room_for_captions(scene: &mut Scene, pixels: [u32; 2], scale: f32) {
    let size = pixels.map(|side| f64::from(side) / f64::from(scale));
    scene.leave_room_above(caption_room(&scene.notes, size));
}

/// The legend's text size and line spacing, in points.
pub const LEGEND_SIZE: f64 = 12.0;
pub(crate) const LEGEND_LINE: f64 = 16.0;

/// `text` cut after each ": ", "; " and ", " (the mark kept, the space dropped).
fn clauses(text: &str) -> Vec<&str> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, _) in text.match_indices([':', ';', ',']) {
        if text[i + 1..].starts_with(' ') {
            out.push(&text[start..=i]);
            start = i + 2;
        }
    }
    out.push(&text[start..]);
    out
}

fn join(line: &str, piece: &str) -> String {
    if line.is_empty() {
        piece.to_string()
    } else {
        format!("{line} {piece}")
    }
}

/// An offset that moves a label of `size` off the radius through its anchor, to the side
/// away from the middle of a view of `width × height`.
pub fn beside_offset(
    scene: &Scene,
    anchor: glam::DVec3,
    width: f64,
    height: f64,
    size: [f64; 2],
) -> [f64; 2] {
    let (Some(o), Some(p)) = (
        pixel_of(&scene.clip_from_world, glam::DVec3::ZERO, width, height),
        pixel_of(&scene.clip_from_world, anchor, width, height),
    ) else {
        return [0.0, 0.0];
    };
    let (dx, dy) = (p[0] - o[0], p[1] - o[1]);
    let length = dx.hypot(dy);
    if length < 1e-9 {
        return [0.0, 0.0];
    }
    let mut side = [-dy / length, dx / length];
    if side[0] < 0.0 {
        side = [-side[0], -side[1]];
    }
    let reach = size[0] * 0.5 + 6.0;
    [side[0] * reach, side[1] * reach]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn captions_break_after_clauses_to_fit_the_picture() {
        let note =
            "Gimbal lock (θ = 0°): Rz(φ) and Rz(ψ) turn about one axis; only φ + ψ = 90° is fixed";
        let notes = [note.to_string(), "θ = 0".to_string()];
        let wide = caption_lines(&notes, 2000.0);
        assert_eq!(wide.len(), 2, "{wide:?}");
        assert_eq!(wide[0].0, note);
        let narrow = caption_lines(&notes, 400.0);
        assert!(narrow.len() >= 3, "{narrow:?}");
        let metrics = FontMetrics::get();
        for (line, [x, _]) in &narrow {
            assert!(
                x + metrics.width(line, CAPTION_SIZE) <= 400.0 - 14.0 + 1e-9,
                "{line}"
            );
        }
        let words = |s: &str| s.split_whitespace().map(str::to_string).collect::<Vec<_>>();
        let joined: Vec<String> = narrow.iter().flat_map(|(l, _)| words(l)).collect();
        assert_eq!(joined, words(&notes.join(" ")), "no word lost");
        let first: Vec<&str> = narrow[..3].iter().map(|(l, _)| l.as_str()).collect();
        assert_eq!(
            first,
            [
                "Gimbal lock (θ = 0°):",
                "Rz(φ) and Rz(ψ) turn about one axis;",
                "only φ + ψ = 90° is fixed"
            ],
            "broken after clauses, the formulas whole"
        );
        let tops: Vec<f64> = narrow.iter().map(|(_, [_, y])| *y).collect();
        assert!(
            tops.windows(2).all(|w| w[1] > w[0]),
            "one under another: {tops:?}"
        );
    }
}
