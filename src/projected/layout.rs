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

/// `text` in lines that fit `room` points at `size`: broken after a clause (`:`, `;`, `,`)
/// where one fits, so that formulas stay whole, else at spaces.
fn broken(text: &str, size: f64, room: f64) -> Vec<String> {
    let metrics = FontMetrics::get();
    let fits = |line: &str| metrics.width(line, size) <= room;
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for clause in clauses(text) {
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
    lines
}

/// The room a line of text has across a picture `width` points wide, inside the margins.
fn line_room(width: f64, size: f64) -> f64 {
    (width - 2.0 * CAPTION_MARGIN[0]).max(size * 8.0)
}

/// The captions (the scene's notes) as lines in the top-left corner, each fitting a picture
/// `width` points wide (`broken`). Every line with its top-left corner, in points.
pub fn caption_lines(notes: &[String], width: f64) -> Vec<(String, [f64; 2])> {
    let room = line_room(width, CAPTION_SIZE);
    notes
        .iter()
        .flat_map(|note| broken(note, CAPTION_SIZE, room))
        .enumerate()
        .map(|(i, line)| {
            let top = CAPTION_MARGIN[1] + CAPTION_LINE * i as f64;
            (line, [CAPTION_MARGIN[0], top])
        })
        .collect()
}

/// The legend's entries as lines that fit a picture `width` points wide, each with the
/// index of its entry (whose colour it takes).
pub fn legend_lines(entries: &[&str], width: f64) -> Vec<(String, usize)> {
    let room = line_room(width, LEGEND_SIZE);
    entries
        .iter()
        .enumerate()
        .flat_map(|(i, entry)| {
            broken(entry, LEGEND_SIZE, room)
                .into_iter()
                .map(move |l| (l, i))
        })
        .collect()
}

/// The height of `lines` legend lines, in points.
pub fn legend_height(lines: usize) -> f64 {
    LEGEND_SIZE * 1.2 + LEGEND_LINE * lines.saturating_sub(1) as f64
}

/// How much of a picture `size` points large the captions of `notes` take from its top, as
/// a fraction of its height: their lines, their margin and a gap below, so that a still
/// figure can leave them room (`Scene::leave_room`). 0 without captions.
pub fn caption_room(notes: &[String], size: [f64; 2]) -> f64 {
    let lines = caption_lines(notes, size[0]);
    let Some((_, [_, last_top])) = lines.last() else {
        return 0.0;
    };
    let gap = CAPTION_MARGIN[1];
    (last_top + CAPTION_SIZE * 1.25 + gap) / size[1]
}

/// How much the legend of `entries` takes from the bottom of a picture `size` points large,
/// as a fraction of its height (its lines, its margin and a gap above). 0 without one.
pub fn legend_room(entries: &[&str], size: [f64; 2]) -> f64 {
    let lines = legend_lines(entries, size[0]).len();
    if lines == 0 {
        return 0.0;
    }
    (legend_height(lines) + 2.0 * CAPTION_MARGIN[1]) / size[1]
}

/// Shrinks a still figure of `pixels` at `scale` pixels per point so that its captions
/// have the top band and its legend the bottom band to themselves (the PNG and the vector
/// formats call this alike). The legend takes first what the figure leaves free below it.
pub fn make_room_for_captions(scene: &mut Scene, pixels: [u32; 2], scale: f32) {
    let size = pixels.map(|side| f64::from(side) / f64::from(scale));
    scene.leave_room(caption_room(&scene.notes, size), 0.0);
    let entries: Vec<&str> = scene.legend.iter().map(|e| e.text.as_str()).collect();
    let legend = legend_room(&entries, size);
    if legend > 0.0 {
        let free = free_below(scene, size);
        if legend > free {
            scene.leave_room(0.0, (legend - free) / (1.0 - free));
        }
    }
}

/// A label's room below its anchor, in points, when working out what a figure leaves free.
pub const LABEL_ROOM: f64 = 22.0;

/// The fraction of a picture `size` points large that lies below everything `scene` draws
/// (its labels given a line's room below their anchors).
fn free_below(scene: &Scene, size: [f64; 2]) -> f64 {
    let y = |p: glam::DVec3| pixel_of(&scene.clip_from_world, p, size[0], size[1]).map(|[_, y]| y);
    let drawn = scene
        .lines
        .iter()
        .flat_map(|l| l.points.iter().copied())
        .chain(scene.cones.iter().flat_map(|c| [c.base, c.apex]))
        .chain(scene.markers.iter().map(|m| m.position))
        .filter_map(y);
    let labels = scene
        .labels
        .iter()
        .filter_map(|l| y(l.anchor))
        .map(|y| y + LABEL_ROOM);
    let lowest = drawn.chain(labels).fold(0.0, f64::max);
    ((size[1] - lowest) / size[1]).clamp(0.0, 1.0)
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
