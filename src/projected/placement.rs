//! Where a figure's texts go, decided once for every format (the PNG's label pass, the
//! window, SVG, PDF, TikZ and the annotations' boxes): the captions in the top-left corner,
//! the legend in the corner no stroke crosses, and each label at the spot nearest its point
//! that no stroke, arrowhead, marker or other text lies under, with a thin leader line back
//! to its point where that spot is far.

use super::font::FontMetrics;
use super::layout::{self, CAPTION_SIZE, HALO_REACH, LEGEND_SIZE, beside_offset};
use super::obstacles::{Frame2d, Obstacles, Segment};
use super::rect::Rect;
use crate::scene::camera::pixel_of;
use crate::scene::{Element, Rgba, Scene};

/// What a placed text is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A line of the captions (the scene's notes, broken to fit).
    Caption,
    /// A line of the legend: `scene.legend[index]`.
    Legend,
    /// `scene.labels[index]`.
    Label,
}

/// A text where it goes, in the frame's units (points unless the frame says otherwise).
#[derive(Clone, Debug, PartialEq)]
pub struct PlacedText {
    pub role: Role,
    /// The legend entry's or label's index in the scene (a caption's line number).
    pub index: usize,
    pub text: String,
    /// Its size in points.
    pub size: f64,
    /// The box around its glyphs: one line of the bundled font at `size`, as wide as the
    /// text's advance.
    pub rect: Rect,
    /// A thin line from near the box to near the label's point, where the label sits far
    /// from it.
    pub leader: Option<[[f64; 2]; 2]>,
}

/// How a placed text is drawn, the same in every format.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    /// The element it belongs to (captions belong to `labels`).
    pub element: Element,
    /// Its colour, its opacity included (straight alpha).
    pub color: Rgba,
    /// How far it is dimmed (a label whose point the sphere hides, `Scene::label_alpha`):
    /// its halo takes this too.
    pub alpha: f32,
}

impl PlacedText {
    /// Its look in `scene`, the scene it was placed for.
    pub fn look(&self, scene: &Scene) -> Look {
        let (element, color, alpha) = match self.role {
            Role::Caption => (Element::Labels, scene.text_color, 1.0),
            Role::Legend => (Element::Legend, scene.legend[self.index].color, 1.0),
            Role::Label => {
                let label = &scene.labels[self.index];
                (label.element, label.color, scene.label_alpha(label))
            }
        };
        Look {
            element,
            color: [color[0], color[1], color[2], color[3] * alpha],
            alpha,
        }
    }

    /// Whether it is prose (a caption, a legend line), where "a" is the article.
    pub fn is_prose(&self) -> bool {
        self.role != Role::Label
    }
}

/// The box of `text` set at `size`, in points.
pub fn text_extent(text: &str, size: f64) -> [f64; 2] {
    let metrics = FontMetrics::get();
    [metrics.width(text, size), metrics.line_height(size)]
}

/// Every text of `scene` as it lands in `frame`: captions, then the legend, then the labels
/// in the scene's order, each placed clear of those before it.
pub fn place_texts(scene: &Scene, frame: Frame2d) -> Vec<PlacedText> {
    let unit = frame.units_per_point;
    let mut obstacles = Obstacles::of(scene, frame);
    let mut out: Vec<PlacedText> = Vec::new();
    let to_frame = |[x, y]: [f64; 2]| [frame.origin[0] + x * unit, frame.origin[1] + y * unit];
    let size_points = frame.size.map(|s| s / unit);
    for (index, (line, corner)) in layout::caption_lines(&scene.notes, size_points[0])
        .into_iter()
        .enumerate()
    {
        let extent = text_extent(&line, CAPTION_SIZE).map(|s| s * unit);
        out.push(PlacedText {
            role: Role::Caption,
            index,
            rect: Rect::from_min_size(to_frame(corner), extent),
            size: CAPTION_SIZE,
            text: line,
            leader: None,
        });
    }
    let captions: Vec<Rect> = out.iter().map(|t| t.rect).collect();
    let entries: Vec<&str> = scene.legend.iter().map(|e| e.text.as_str()).collect();
    let lines = layout::legend_lines(&entries, size_points[0]);
    let texts: Vec<&str> = lines.iter().map(|(line, _)| line.as_str()).collect();
    for ((line, entry), corner) in lines
        .iter()
        .zip(legend_corners(&texts, frame, &obstacles, &captions))
    {
        let extent = text_extent(line, LEGEND_SIZE).map(|s| s * unit);
        out.push(PlacedText {
            role: Role::Legend,
            index: *entry,
            rect: Rect::from_min_size(corner, extent),
            size: LEGEND_SIZE,
            text: line.clone(),
            leader: None,
        });
    }
    for (index, label) in scene.labels.iter().enumerate() {
        let Some(anchor) = pixel_of(
            &scene.clip_from_world,
            label.anchor,
            frame.size[0],
            frame.size[1],
        )
        .map(|[x, y]| [frame.origin[0] + x, frame.origin[1] + y]) else {
            continue;
        };
        let size = f64::from(label.size);
        let extent = text_extent(&label.text, size).map(|s| s * unit);
        let mut center = anchor;
        if label.beside_radius {
            let [dx, dy] = beside_offset(
                scene,
                label.anchor,
                size_points[0],
                size_points[1],
                extent.map(|s| s / unit),
            );
            center = [center[0] + dx * unit, center[1] + dy * unit];
        }
        let placed: Vec<Rect> = out.iter().map(|t| t.rect).collect();
        let spot = best_spot(center, anchor, extent, &placed, &obstacles, unit);
        if let Some(leader) = spot.leader {
            obstacles.segments.push(Segment {
                ends: leader,
                reach: LEADER_WIDTH * unit / 2.0,
            });
        }
        out.push(PlacedText {
            role: Role::Label,
            index,
            text: label.text.clone(),
            size,
            rect: spot.rect,
            leader: spot.leader,
        });
    }
    out
}

/// A leader line's width in points, and its opacity over the label's colour.
pub const LEADER_WIDTH: f64 = 0.8;
pub const LEADER_OPACITY: f32 = 0.75;

/// A label farther than this (points, between its box and its point) gets a leader line.
const LEADER_GAP: f64 = 12.0;
/// What a leader line costs a spot, in points of moving: a label beside its point is better.
const LEADER_COST: f64 = 18.0;
/// What a stroke passing within `CLEARANCE` of a label's halo costs for each point of its
/// length: a label had better not touch a line either.
const NEAR_COST: f64 = 1.5;
const CLEARANCE: f64 = 2.5;
/// What a faint grid line under a label costs for each point of its length.
const FAINT_COST: f64 = 0.4;
/// What any other stroke under a label costs: more than any move within the search.
const STROKE: f64 = 1e4;
/// What covering an arrowhead, a marker or another text, or leaving the picture, costs.
const FORBIDDEN: f64 = 1e6;

/// How far from where it belongs (points, between the box's edge and that place) a label is
/// tried, nearest first; beyond the last a label stays on whatever spot crossed least.
const DISTANCES: [f64; 12] = [
    0.0, 3.0, 7.0, 12.0, 18.0, 25.0, 33.0, 43.0, 55.0, 70.0, 88.0, 110.0,
];

struct Spot {
    rect: Rect,
    leader: Option<[[f64; 2]; 2]>,
}

/// The nearest good spot for a box of `extent` that belongs centred on `center`, labelling
/// the point `anchor`.
fn best_spot(
    center: [f64; 2],
    anchor: [f64; 2],
    extent: [f64; 2],
    placed: &[Rect],
    obstacles: &Obstacles,
    unit: f64,
) -> Spot {
    // Sixteen directions, the four sides first, so that of equal moves up, right, down and
    // left win.
    let directions: Vec<f64> = [0.0, 90.0, 180.0, 270.0, 45.0, 135.0, 225.0, 315.0]
        .into_iter()
        .chain((0..8).map(|i| 22.5 + 45.0 * f64::from(i)))
        .map(|deg: f64| (deg - 90.0).to_radians())
        .collect();
    let mut candidates: Vec<(f64, Rect)> = vec![(0.0, Rect::from_center_size(center, extent))];
    for distance in DISTANCES {
        for &angle in &directions {
            let (sin, cos) = angle.sin_cos();
            let support = cos.abs() * extent[0] / 2.0 + sin.abs() * extent[1] / 2.0;
            let reach = distance * unit + support;
            let c = [center[0] + cos * reach, center[1] + sin * reach];
            candidates.push((0.0, Rect::from_center_size(c, extent)));
        }
    }
    let leader_of = |rect: &Rect| -> Option<[[f64; 2]; 2]> {
        let near = nearest_point(rect, anchor);
        let gap = (near[0] - anchor[0]).hypot(near[1] - anchor[1]);
        if gap <= LEADER_GAP * unit {
            return None;
        }
        // From just off the box to just short of the point.
        let [ux, uy] = [(anchor[0] - near[0]) / gap, (anchor[1] - near[1]) / gap];
        let (from, to) = (2.0 * unit, gap - 3.0 * unit);
        Some([
            [near[0] + ux * from, near[1] + uy * from],
            [near[0] + ux * to, near[1] + uy * to],
        ])
    };
    // What a spot costs before looking at the figure: how far it moved, and its leader.
    for (base, rect) in &mut candidates {
        let c = rect.center();
        let moved = (c[0] - center[0]).hypot(c[1] - center[1]) / unit;
        *base = moved
            + if leader_of(rect).is_some() {
                LEADER_COST
            } else {
                0.0
            };
    }
    candidates.sort_by(|a, b| a.0.total_cmp(&b.0));
    let region = Rect::around(candidates.iter().flat_map(|(_, c)| [c.min, c.max]))
        .expect("candidates")
        .expand(4.0 * unit);
    let near = obstacles.within(&region);
    let gap = 2.0 * HALO_REACH * unit;
    let mut best: Option<(f64, Spot)> = None;
    for (base, rect) in candidates {
        if best.as_ref().is_some_and(|(cost, _)| *cost <= base) {
            // Everything after costs at least its base: nothing better is left.
            break;
        }
        let leader = leader_of(&rect);
        let halo = rect.expand(HALO_REACH * unit);
        let outside = near.area.is_some_and(|area| !area.contains(&rect));
        let on_text = placed.iter().any(|p| p.expand(gap).intersects(&rect))
            || leader.is_some_and(|l| placed.iter().any(|p| crosses(&l, p)));
        let forbidden = near.boxes_covered(&halo) + usize::from(outside) + usize::from(on_text);
        let [stroke, near_halo] = near
            .stroke_lengths_in(&halo, &halo.expand(CLEARANCE * unit))
            .map(|length| length / unit);
        let close = near_halo - stroke;
        let faint = near.faint_length_in(&halo) / unit;
        let cost = base
            + FORBIDDEN * forbidden as f64
            + if stroke > 0.0 { STROKE + stroke } else { 0.0 }
            + NEAR_COST * close
            + FAINT_COST * faint;
        if best.as_ref().is_none_or(|(c, _)| cost < *c) {
            best = Some((cost, Spot { rect, leader }));
        }
    }
    best.expect("at least the first candidate").1
}

/// The point of `rect` nearest `p`.
fn nearest_point(rect: &Rect, p: [f64; 2]) -> [f64; 2] {
    [
        p[0].clamp(rect.min[0], rect.max[0]),
        p[1].clamp(rect.min[1], rect.max[1]),
    ]
}

/// Whether the segment `line` passes through `rect`.
fn crosses(line: &[[f64; 2]; 2], rect: &Rect) -> bool {
    super::obstacles::clipped_length(line, rect) > 0.0
        || rect.contains(&Rect::from_min_size(line[0], [0.0, 0.0]))
}

/// The legend's lines, one under another, their top-left corners in the frame: in the first
/// corner of the picture (lower left, lower right, upper right, upper left below the
/// captions) that no stroke, arrowhead or caption crosses, else in the one crossed least.
fn legend_corners(
    texts: &[&str],
    frame: Frame2d,
    obstacles: &Obstacles,
    captions: &[Rect],
) -> Vec<[f64; 2]> {
    if texts.is_empty() {
        return Vec::new();
    }
    let unit = frame.units_per_point;
    let line = layout::LEGEND_LINE * unit;
    let height = layout::legend_height(texts.len()) * unit;
    let width = texts
        .iter()
        .map(|t| text_extent(t, LEGEND_SIZE)[0] * unit)
        .fold(0.0, f64::max);
    let margin = layout::CAPTION_MARGIN.map(|m| m * unit);
    let [x0, y0] = frame.origin;
    let [w, h] = frame.size;
    let below_captions = captions
        .iter()
        .map(|c| c.max[1] + margin[1])
        .fold(y0 + margin[1], f64::max);
    let corners = [
        [x0 + margin[0], y0 + h - margin[1] - height],
        [x0 + w - margin[0] - width, y0 + h - margin[1] - height],
        [x0 + w - margin[0] - width, y0 + margin[1]],
        [x0 + margin[0], below_captions],
    ];
    let cost = |corner: &[f64; 2]| {
        let block = Rect::from_min_size(*corner, [width, height]).expand(HALO_REACH * unit);
        let on_caption = captions.iter().any(|c| c.intersects(&block));
        FORBIDDEN * (obstacles.boxes_covered(&block) + usize::from(on_caption)) as f64
            + obstacles.stroke_length_in(&block)
            + FAINT_COST * obstacles.faint_length_in(&block)
    };
    let corner = corners
        .iter()
        .map(|c| (cost(c), *c))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("four corners")
        .1;
    (0..texts.len())
        .map(|i| [corner[0], corner[1] + line * i as f64])
        .collect()
}
