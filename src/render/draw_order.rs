//! The order of the 3D pass's draws: farthest first, each arrowhead's outline right before
//! its fill, and arrowheads that nothing drawn between them overlaps on screen gathered into
//! one outline draw and one fill draw (each draw call costs on wgpu's GL backend: 37 draws
//! for the lecture's figure took 7 % of a dragged frame there). And the box on screen that
//! all of it lies in, outside which the view holds only its background.

use super::gpu_data::{MeshVertex, SegmentInstance};
use glam::{DMat4, DVec2, DVec3};
use std::ops::Range;

/// What the 3D pass draws, in the order it draws it.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SceneDraws {
    pub segments: Vec<SegmentInstance>,
    pub cone_vertices: Vec<MeshVertex>,
    pub steps: Vec<DrawStep>,
    /// Where every pixel they draw lies (an arrowhead's fill lies inside its outline).
    pub painted: ScreenBox,
}

/// One draw call of the 3D pass.
#[derive(Clone, Debug, PartialEq)]
pub enum DrawStep {
    /// These instances of `SceneDraws::segments`, marking the stencil with `mark` where they
    /// draw: 0 for lines and markers, the arrowheads' mark (1 to 255) for their outlines.
    Segments { instances: Range<u32>, mark: u8 },
    /// These vertices of `SceneDraws::cone_vertices`: arrowheads' fills, drawn right after
    /// their outlines, where the stencil is not their `mark`.
    Cone { vertices: Range<u32>, mark: u8 },
}

/// One thing to sort by its distance from the eye.
pub enum Drawn {
    /// Segments drawn together, in this order.
    Segments(Vec<SegmentInstance>),
    /// An arrowhead: its outline, then its fill.
    Cone(Vec<SegmentInstance>, Vec<MeshVertex>),
}

/// A rectangle of the view in pixels (y down), or the whole plane for what cannot be
/// projected (a point behind the eye).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScreenBox {
    min: DVec2,
    max: DVec2,
}

impl Default for ScreenBox {
    /// The empty box.
    fn default() -> ScreenBox {
        ScreenBox {
            min: DVec2::splat(f64::INFINITY),
            max: DVec2::splat(f64::NEG_INFINITY),
        }
    }
}

impl ScreenBox {
    const EVERYWHERE: ScreenBox = ScreenBox {
        min: DVec2::splat(f64::NEG_INFINITY),
        max: DVec2::splat(f64::INFINITY),
    };

    /// The smallest box holding both.
    pub fn union(&self, other: &ScreenBox) -> ScreenBox {
        ScreenBox {
            min: self.min.min(other.min),
            max: self.max.max(other.max),
        }
    }

    /// The whole pixels of a view of `size` that this box touches, as x, y, width, height
    /// (nothing: width and height 0).
    pub fn pixels_within(&self, size: [u32; 2]) -> [u32; 4] {
        let limit = DVec2::new(f64::from(size[0]), f64::from(size[1]));
        let min = self.min.floor().clamp(DVec2::ZERO, limit);
        let max = self.max.ceil().clamp(DVec2::ZERO, limit).max(min);
        let [x0, y0, x1, y1] = [min.x, min.y, max.x, max.y].map(|v| v as u32);
        [x0, y0, x1 - x0, y1 - y0]
    }

    pub fn overlaps(&self, other: &ScreenBox) -> bool {
        self.min.x <= other.max.x
            && other.min.x <= self.max.x
            && self.min.y <= other.max.y
            && other.min.y <= self.max.y
    }

    /// Whether the segment from `a` to `b`, widened by `reach` on every side, meets this box
    /// (the box is widened instead, and the segment clipped to it, Liang–Barsky).
    fn meets_segment(&self, a: DVec2, b: DVec2, reach: f64) -> bool {
        let (min, max) = (self.min - reach, self.max + reach);
        let d = b - a;
        let (mut enter, mut leave) = (0.0f64, 1.0f64);
        for (p, q) in [
            (-d.x, a.x - min.x),
            (d.x, max.x - a.x),
            (-d.y, a.y - min.y),
            (d.y, max.y - a.y),
        ] {
            if p == 0.0 {
                if q < 0.0 {
                    return false;
                }
            } else {
                let t = q / p;
                if p < 0.0 {
                    enter = enter.max(t);
                } else {
                    leave = leave.min(t);
                }
            }
        }
        enter <= leave
    }
}

/// Where world points land in a view, for the boxes.
pub struct Projection {
    pub clip_from_world: DMat4,
    pub size: [u32; 2],
}

impl Projection {
    fn pixel(&self, p: [f32; 3]) -> Option<DVec2> {
        let clip = self.clip_from_world * DVec3::from(p.map(f64::from)).extend(1.0);
        (clip.w > 1e-9).then(|| {
            let ndc = clip.truncate().truncate() / clip.w;
            let size = DVec2::new(f64::from(self.size[0]), f64::from(self.size[1]));
            DVec2::new((ndc.x + 1.0) / 2.0, (1.0 - ndc.y) / 2.0) * size
        })
    }

    /// Whether any pixel of `segment` may lie in `area`.
    fn segment_meets(&self, segment: &SegmentInstance, area: &ScreenBox) -> bool {
        let reach = f64::from(segment.style[0]) + 2.0;
        match (self.pixel(segment.p0), self.pixel(segment.p1)) {
            (Some(a), Some(b)) => area.meets_segment(a, b, reach),
            _ => true,
        }
    }

    /// The box every pixel of these segments lies in (their quads reach their half width
    /// and one pixel more).
    fn segments_box(&self, segments: &[SegmentInstance]) -> ScreenBox {
        let reached = segments.iter().flat_map(|segment| {
            let reach = f64::from(segment.style[0]) + 2.0;
            [(segment.p0, reach), (segment.p1, reach)]
        });
        self.points_box(reached)
    }

    /// The box holding a square of half side `reach` pixels round each of these points.
    pub fn points_box(&self, points: impl IntoIterator<Item = ([f32; 3], f64)>) -> ScreenBox {
        let mut found = ScreenBox::default();
        for (p, reach) in points {
            let Some(at) = self.pixel(p) else {
                return ScreenBox::EVERYWHERE;
            };
            found.min = found.min.min(at - reach);
            found.max = found.max.max(at + reach);
        }
        found
    }
}

/// `drawn`, sorted farthest first, as draws. An arrowhead waits in a batch while the lines
/// after it in the order do not overlap it on screen (they are drawn first, which changes no
/// pixel), and joins the batch when it overlaps no arrowhead in it (a batch shares one
/// stencil mark, so its outlines must not cross each other's fills).
pub fn assemble(drawn: Vec<Drawn>, projection: &Projection) -> SceneDraws {
    let mut draws = SceneDraws::default();
    let mut batch: Vec<(ScreenBox, Vec<SegmentInstance>, Vec<MeshVertex>)> = Vec::new();
    let mut run_start = 0;
    let mut batches = 0usize;
    for item in drawn {
        match item {
            Drawn::Segments(segments) => {
                let crosses =
                    |area: &ScreenBox| segments.iter().any(|s| projection.segment_meets(s, area));
                if batch.iter().any(|(b, _, _)| crosses(b)) {
                    draws.flush(&mut batch, &mut run_start, &mut batches);
                }
                draws.segments.extend(segments);
            }
            Drawn::Cone(outline, fill) => {
                let area = if outline.is_empty() {
                    ScreenBox::EVERYWHERE
                } else {
                    projection.segments_box(&outline)
                };
                if batch.iter().any(|(b, _, _)| b.overlaps(&area)) {
                    draws.flush(&mut batch, &mut run_start, &mut batches);
                }
                batch.push((area, outline, fill));
            }
        }
    }
    draws.flush(&mut batch, &mut run_start, &mut batches);
    draws.end_segment_run(&mut run_start, 0);
    let fills = draws.cone_vertices.iter().map(|v| (v.position, 2.0));
    draws.painted = projection
        .segments_box(&draws.segments)
        .union(&projection.points_box(fills));
    draws
}

impl SceneDraws {
    /// Draws the lines so far, then the batch's outlines and fills under one mark: marks 1 to
    /// 255 in turn, so a fill only ever meets its own outlines' mark and the 0 of lines, or
    /// the mark of outlines 255 batches before.
    fn flush(
        &mut self,
        batch: &mut Vec<(ScreenBox, Vec<SegmentInstance>, Vec<MeshVertex>)>,
        run_start: &mut u32,
        batches: &mut usize,
    ) {
        if batch.is_empty() {
            return;
        }
        let mark = (*batches % 255 + 1) as u8;
        *batches += 1;
        self.end_segment_run(run_start, 0);
        let first = self.cone_vertices.len() as u32;
        for (_, outline, fill) in batch.drain(..) {
            self.segments.extend(outline);
            self.cone_vertices.extend(fill);
        }
        self.end_segment_run(run_start, mark);
        let end = self.cone_vertices.len() as u32;
        if end > first {
            self.steps.push(DrawStep::Cone {
                vertices: first..end,
                mark,
            });
        }
    }

    /// Ends the run of segments that began at `*start` with a draw of them marking `mark`
    /// (none if the run is empty).
    fn end_segment_run(&mut self, start: &mut u32, mark: u8) {
        let end = self.segments.len() as u32;
        if end > *start {
            self.steps.push(DrawStep::Segments {
                instances: *start..end,
                mark,
            });
        }
        *start = end;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn segment(p0: [f32; 3], p1: [f32; 3]) -> SegmentInstance {
        SegmentInstance {
            p0,
            p1,
            color: [1.0; 4],
            style: [1.0, 0.0, 0.0, 0.0],
            caps: [1.0, 1.0],
            before: p0,
            after: p1,
            normal: [0.0; 3],
            sphere_side: 0.0,
        }
    }

    fn cone(at: [f32; 3]) -> Drawn {
        let [x, y, z] = at;
        let mut edge = segment([x - 0.05, y, z], [x + 0.05, y, z]);
        edge.normal = [0.0, 0.0, 1.0];
        let vertex = MeshVertex {
            position: at,
            normal: [0.0, 0.0, 1.0],
            color: [1.0; 4],
            sphere_side: 0.0,
        };
        Drawn::Cone(vec![edge], vec![vertex; 3])
    }

    /// An orthographic view of x, y in [-1, 1] onto 200 × 200 pixels.
    fn projection() -> Projection {
        Projection {
            clip_from_world: DMat4::orthographic_rh(-1.0, 1.0, -1.0, 1.0, -5.0, 5.0),
            size: [200, 200],
        }
    }

    fn steps(draws: &SceneDraws) -> Vec<&'static str> {
        draws
            .steps
            .iter()
            .map(|s| match s {
                DrawStep::Segments { mark: 0, .. } => "lines",
                DrawStep::Segments { .. } => "outlines",
                DrawStep::Cone { .. } => "fills",
            })
            .collect()
    }

    #[test]
    fn arrowheads_apart_from_the_lines_between_them_are_drawn_together() {
        let drawn = vec![
            cone([-0.8, 0.8, 0.0]),
            Drawn::Segments(vec![segment([0.0, -0.5, 0.0], [0.0, 0.5, 0.0])]),
            cone([0.8, 0.8, 0.0]),
            Drawn::Segments(vec![segment([-0.5, -0.8, 0.0], [0.5, -0.8, 0.0])]),
        ];
        let draws = assemble(drawn, &projection());
        assert_eq!(steps(&draws), ["lines", "outlines", "fills"]);
        assert_eq!(draws.segments.len(), 4);
        assert_eq!(draws.cone_vertices.len(), 6);
    }

    #[test]
    fn a_line_over_an_arrowhead_waits_for_it_and_overlapping_arrowheads_take_turns() {
        // The line crosses the first arrowhead: it must be drawn after it.
        let crossing = vec![
            cone([0.0, 0.0, 0.0]),
            Drawn::Segments(vec![segment([-0.5, 0.0, 0.0], [0.5, 0.0, 0.0])]),
        ];
        let draws = assemble(crossing, &projection());
        assert_eq!(steps(&draws), ["outlines", "fills", "lines"]);
        // Two arrowheads on one spot: each with its own mark, in their order.
        let stacked = vec![cone([0.0, 0.0, 0.0]), cone([0.01, 0.0, 0.0])];
        let draws = assemble(stacked, &projection());
        assert_eq!(steps(&draws), ["outlines", "fills", "outlines", "fills"]);
        let marks: Vec<u8> = draws
            .steps
            .iter()
            .map(|s| match s {
                DrawStep::Segments { mark, .. } | DrawStep::Cone { mark, .. } => *mark,
            })
            .collect();
        assert_eq!(marks, [1, 1, 2, 2]);
    }

    #[test]
    fn a_box_covers_the_whole_pixels_it_touches_within_the_view() {
        let touched = ScreenBox {
            min: DVec2::new(-3.2, 5.5),
            max: DVec2::new(10.1, 300.0),
        };
        assert_eq!(touched.pixels_within([100, 200]), [0, 5, 11, 195]);
        assert_eq!(ScreenBox::default().pixels_within([100, 200])[2..], [0, 0]);
        assert_eq!(
            ScreenBox::EVERYWHERE.pixels_within([100, 200]),
            [0, 0, 100, 200]
        );
        // Everything drawn is inside: a line's quad and an arrowhead's fill.
        let draws = assemble(
            vec![
                cone([0.5, 0.5, 0.0]),
                Drawn::Segments(vec![segment([-0.5, 0.0, 0.0], [0.0, 0.0, 0.0])]),
            ],
            &projection(),
        );
        let [x, y, w, h] = draws.painted.pixels_within([200, 200]);
        assert!(
            x <= 48 && x + w >= 152 && y <= 47 && y + h >= 102,
            "{:?}",
            [x, y, w, h]
        );
    }

    #[test]
    fn what_cannot_be_projected_overlaps_everything() {
        let behind = Projection {
            clip_from_world: DMat4::perspective_rh(1.0, 1.0, 0.1, 10.0),
            size: [100, 100],
        };
        // z = +1 is behind a perspective eye at the origin looking down -z.
        let drawn = vec![
            cone([0.0, 0.0, -2.0]),
            Drawn::Segments(vec![segment([5.0, 5.0, 1.0], [6.0, 5.0, 1.0])]),
        ];
        let draws = assemble(drawn, &behind);
        assert_eq!(steps(&draws), ["outlines", "fills", "lines"]);
    }
}
