//! What a label must keep off: the boxes of the arrowheads and markers, which a label may
//! never cover, the figure's strokes (the equator among them) and the body's faces, which it
//! may cross only where no spot is free, and the faint grid lines, which it had better not
//! sit on (they are everywhere on the sphere, and the halo lifts a label off them).

use super::rect::Rect;
use crate::scene::camera::pixel_of;
use crate::scene::{Element, FAINT_GRID_WIDTH, Scene};
use glam::DVec3;

/// A segment of a stroke in image coordinates, and how far its ink reaches either side of
/// it (half its width).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub ends: [[f64; 2]; 2],
    pub reach: f64,
}

/// The arrowheads', markers' and strokes' places in one picture, in its units (pixels for
/// the vector back ends, points for the label pass).
#[derive(Clone, Debug, Default)]
pub struct Obstacles {
    pub boxes: Vec<Rect>,
    pub segments: Vec<Segment>,
    /// The faint grid lines' segments.
    pub faint: Vec<Segment>,
    /// The picture, which a label must not leave (`None`: no bound).
    pub area: Option<Rect>,
}

/// The picture the obstacles are found for: its size and top-left corner in its own units,
/// and how many of them make a point.
#[derive(Clone, Copy, Debug)]
pub struct Frame2d {
    pub origin: [f64; 2],
    pub size: [f64; 2],
    pub units_per_point: f64,
}

impl Obstacles {
    /// The obstacles of `scene` as it lands in `frame`.
    pub fn of(scene: &Scene, frame: Frame2d) -> Obstacles {
        let pixel = |p: DVec3| {
            pixel_of(&scene.clip_from_world, p, frame.size[0], frame.size[1])
                .map(|[x, y]| [frame.origin[0] + x, frame.origin[1] + y])
        };
        let mut boxes = Vec::new();
        for cone in &scene.cones {
            let silhouette = super::split::cone_silhouette(cone, pixel).unwrap_or_default();
            if let Some(rect) = Rect::around(silhouette) {
                boxes.push(rect);
            }
        }
        for marker in &scene.markers {
            if let Some(center) = pixel(marker.position) {
                let radius = (f64::from(marker.radius) + 1.5) * frame.units_per_point;
                boxes.push(Rect::from_center_size(center, [2.0 * radius, 2.0 * radius]));
            }
        }
        let segments_of = |faint: bool| {
            scene
                .lines
                .iter()
                .filter(move |line| match line.element {
                    Element::Sphere => false,
                    Element::Grid => (line.width <= FAINT_GRID_WIDTH) == faint,
                    _ => !faint,
                })
                .flat_map(|line| {
                    let reach = f64::from(line.width) / 2.0 * frame.units_per_point;
                    line.points.windows(2).map(move |pair| (pair, reach))
                })
                .filter_map(|(pair, reach)| {
                    Some(Segment {
                        ends: [pixel(pair[0])?, pixel(pair[1])?],
                        reach,
                    })
                })
                .collect()
        };
        // The body's faces: a label on a wing is as hard to read as one on a stroke, so each
        // face counts as its edges and medians (strokes that draw nothing).
        let mut segments: Vec<Segment> = segments_of(false);
        for facet in &scene.facets {
            let [a, b, c] = facet.points;
            let middle = |p: DVec3, q: DVec3| (p + q) / 2.0;
            for (p, q) in [
                (a, b),
                (b, c),
                (c, a),
                (a, middle(b, c)),
                (b, middle(c, a)),
                (c, middle(a, b)),
            ] {
                if let (Some(p), Some(q)) = (pixel(p), pixel(q)) {
                    segments.push(Segment {
                        ends: [p, q],
                        reach: 0.0,
                    });
                }
            }
        }
        Obstacles {
            boxes,
            segments,
            faint: segments_of(true),
            area: Some(Rect::from_min_size(frame.origin, frame.size)),
        }
    }

    /// Only what lies within `region` (for a label's search, most of the figure is far away).
    pub fn within(&self, region: &Rect) -> Obstacles {
        Obstacles {
            boxes: self
                .boxes
                .iter()
                .filter(|b| b.intersects(region))
                .copied()
                .collect(),
            segments: near(&self.segments, region),
            faint: near(&self.faint, region),
            area: self.area,
        }
    }

    /// How many boxes `rect` covers.
    pub fn boxes_covered(&self, rect: &Rect) -> usize {
        self.boxes.iter().filter(|b| b.intersects(rect)).count()
    }

    /// The length of stroke whose ink runs through `rect`.
    pub fn stroke_length_in(&self, rect: &Rect) -> f64 {
        length_in(&self.segments, rect)
    }

    /// The length of stroke whose ink runs through `inner`, and through `outer` (which holds
    /// `inner`), in one pass: a segment beside `outer` is passed over once.
    pub fn stroke_lengths_in(&self, inner: &Rect, outer: &Rect) -> [f64; 2] {
        let mut lengths = [0.0, 0.0];
        for segment in self.segments.iter().filter(|s| s.may_reach(outer)) {
            let in_outer = clipped_length(&segment.ends, &outer.expand(segment.reach));
            if in_outer > 0.0 && segment.may_reach(inner) {
                lengths[0] += clipped_length(&segment.ends, &inner.expand(segment.reach));
            }
            lengths[1] += in_outer;
        }
        lengths
    }

    /// The length of faint grid line whose ink runs through `rect`.
    pub fn faint_length_in(&self, rect: &Rect) -> f64 {
        length_in(&self.faint, rect)
    }
}

/// The segments whose ink may reach into `region`.
fn near(segments: &[Segment], region: &Rect) -> Vec<Segment> {
    segments
        .iter()
        .filter(|s| Rect::around(s.ends).is_some_and(|b| b.expand(s.reach).intersects(region)))
        .copied()
        .collect()
}

/// How much of `segments` runs through `rect`, each widened by its ink's reach.
fn length_in(segments: &[Segment], rect: &Rect) -> f64 {
    segments
        .iter()
        .filter(|segment| segment.may_reach(rect))
        .map(|segment| clipped_length(&segment.ends, &rect.expand(segment.reach)))
        .sum()
}

impl Segment {
    /// Whether its ink's box meets `rect` (a quick test before clipping: most segments
    /// near a label lie wholly beside each spot tried for it).
    fn may_reach(&self, rect: &Rect) -> bool {
        let [a, b] = self.ends;
        (0..2).all(|axis| {
            a[axis].min(b[axis]) - self.reach <= rect.max[axis]
                && a[axis].max(b[axis]) + self.reach >= rect.min[axis]
        })
    }
}

/// The length of `segment` inside `rect` (Liang–Barsky clipping).
pub(crate) fn clipped_length([a, b]: &[[f64; 2]; 2], rect: &Rect) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let (mut enter, mut leave) = (0.0_f64, 1.0_f64);
    for axis in 0..2 {
        if d[axis].abs() < 1e-12 {
            if a[axis] < rect.min[axis] || a[axis] > rect.max[axis] {
                return 0.0;
            }
            continue;
        }
        let t0 = (rect.min[axis] - a[axis]) / d[axis];
        let t1 = (rect.max[axis] - a[axis]) / d[axis];
        enter = enter.max(t0.min(t1));
        leave = leave.min(t0.max(t1));
    }
    if leave <= enter {
        return 0.0;
    }
    // Pixel coordinates: no overflow for `hypot` to guard against, and this runs for every
    // stroke segment under every candidate place of every label.
    (leave - enter) * (d[0] * d[0] + d[1] * d[1]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_counts_only_the_part_inside_the_box() {
        let rect = Rect {
            min: [0.0, 0.0],
            max: [10.0, 10.0],
        };
        assert!((clipped_length(&[[-5.0, 5.0], [15.0, 5.0]], &rect) - 10.0).abs() < 1e-9);
        assert!((clipped_length(&[[5.0, 5.0], [5.0, 50.0]], &rect) - 5.0).abs() < 1e-9);
        assert_eq!(clipped_length(&[[-5.0, -1.0], [15.0, -1.0]], &rect), 0.0);
        let diagonal = clipped_length(&[[-10.0, -10.0], [20.0, 20.0]], &rect);
        assert!((diagonal - 200f64.sqrt()).abs() < 1e-9);
        // A diagonal that passes by a corner, inside neither slab where the other is.
        assert_eq!(clipped_length(&[[-5.0, 4.0], [4.0, -5.0]], &rect), 0.0);
    }

    /// The quick box test and the one pass over two boxes give what clipping every
    /// segment against each box gives, for boxes all over the lecture's figure.
    #[test]
    fn the_quick_tests_change_no_length() {
        let scene = crate::scene::build_scene(&crate::scene::Params::default(), 4.0 / 3.0);
        let frame = Frame2d {
            origin: [0.0, 0.0],
            size: [800.0, 600.0],
            units_per_point: 1.0,
        };
        let obstacles = Obstacles::of(&scene, frame);
        let clipped_all = |rect: &Rect| -> f64 {
            obstacles
                .segments
                .iter()
                .map(|s| clipped_length(&s.ends, &rect.expand(s.reach)))
                .sum()
        };
        let mut crossed = 0;
        for (x, y) in
            (0..40).flat_map(|i| (0..30).map(move |j| (20.0 * f64::from(i), 20.0 * f64::from(j))))
        {
            let inner = Rect::from_min_size([x, y], [37.0, 14.0]);
            let outer = inner.expand(3.0);
            let [a, b] = obstacles.stroke_lengths_in(&inner, &outer);
            assert_eq!(a, clipped_all(&inner), "{inner:?}");
            assert_eq!(b, clipped_all(&outer), "{outer:?}");
            assert_eq!(obstacles.stroke_length_in(&inner), a);
            crossed += usize::from(a > 0.0);
        }
        assert!(crossed > 100, "{crossed} boxes crossed by strokes");
    }

    #[test]
    fn the_lecture_example_has_its_arrowheads_markers_and_strokes() {
        let params = crate::scene::Params::default();
        let scene = crate::scene::build_scene(&params, 4.0 / 3.0);
        let frame = Frame2d {
            origin: [0.0, 0.0],
            size: [800.0, 600.0],
            units_per_point: 1.0,
        };
        let obstacles = Obstacles::of(&scene, frame);
        assert_eq!(
            obstacles.boxes.len(),
            scene.cones.len() + scene.markers.len()
        );
        let segments = |keep: &dyn Fn(&crate::scene::Polyline) -> bool| -> usize {
            scene
                .lines
                .iter()
                .filter(|l| keep(l))
                .map(|l| l.points.len() - 1)
                .sum()
        };
        let faint = |l: &crate::scene::Polyline| l.element == Element::Grid && l.width <= 1.0;
        let equator = |l: &crate::scene::Polyline| l.element == Element::Grid && l.width > 1.0;
        let sphere = |l: &crate::scene::Polyline| l.element == Element::Sphere;
        assert!(segments(&equator) > 0, "the equator counts as a stroke");
        assert_eq!(obstacles.faint.len(), segments(&faint));
        assert_eq!(
            obstacles.segments.len(),
            segments(&|l| !faint(l) && !sphere(l))
        );
    }
}
