//! What a label must keep off: the boxes of the arrowheads and markers, which a label may
//! never cover, and the figure's strokes, which it had better not cross (the sphere's grid
//! aside: it is everywhere, faint, and the halo lifts a label off it).

use super::rect::Rect;
use crate::scene::camera::pixel_of;
use crate::scene::{Element, Scene};
use glam::DVec3;

/// A segment of a stroke in image coordinates, with how much it shows: its width in points
/// times its opacity, over a solid 2.5-point line's (a faint dotted guide weighs little).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    pub ends: [[f64; 2]; 2],
    pub weight: f64,
}

/// The arrowheads', markers' and strokes' places in one picture, in its units (pixels for
/// the vector back ends, points for the label pass).
#[derive(Clone, Debug, Default)]
pub struct Obstacles {
    pub boxes: Vec<Rect>,
    pub segments: Vec<Segment>,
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
        let segments = scene
            .lines
            .iter()
            .filter(|line| !matches!(line.element, Element::Grid | Element::Sphere))
            .flat_map(|line| {
                let weight = f64::from(line.width) * f64::from(line.color[3]) / 2.5;
                line.points.windows(2).map(move |pair| (pair, weight))
            })
            .filter_map(|(pair, weight)| {
                Some(Segment {
                    ends: [pixel(pair[0])?, pixel(pair[1])?],
                    weight,
                })
            })
            .collect();
        Obstacles {
            boxes,
            segments,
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
            segments: self
                .segments
                .iter()
                .filter(|s| Rect::around(s.ends).is_some_and(|b| b.intersects(region)))
                .copied()
                .collect(),
            area: self.area,
        }
    }

    /// How many boxes `rect` covers.
    pub fn boxes_covered(&self, rect: &Rect) -> usize {
        self.boxes.iter().filter(|b| b.intersects(rect)).count()
    }

    /// The length of stroke that runs through `rect`, each segment by its weight.
    pub fn stroke_length_in(&self, rect: &Rect) -> f64 {
        self.segments
            .iter()
            .map(|segment| segment.weight * clipped_length(&segment.ends, rect))
            .sum()
    }
}

/// The length of `segment` inside `rect` (Liang–Barsky clipping).
fn clipped_length([a, b]: &[[f64; 2]; 2], rect: &Rect) -> f64 {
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
        let grid_segments: usize = scene
            .lines
            .iter()
            .filter(|l| l.element == Element::Grid)
            .map(|l| l.points.len() - 1)
            .sum();
        let all_segments: usize = scene.lines.iter().map(|l| l.points.len() - 1).sum();
        assert_eq!(obstacles.segments.len(), all_segments - grid_segments);
    }
}
