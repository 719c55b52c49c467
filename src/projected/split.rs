//! The geometry of the flat picture: which points the sphere's front surface covers, where a
//! polyline crosses from behind it to in front, the sphere's outline and gradient, and the
//! silhouette of an arrowhead.

use super::{GradientStop, Point2, Shape, ShapeKind};
use crate::scene::{Camera, Cone, Element, Projection, Rgba};
use glam::DVec3;

/// Whether the unit sphere's front surface lies between the eye and `p`: `p` is inside the
/// sphere, or the sphere is in front of it. Points on the near surface are not covered.
pub fn behind_front_surface(camera: &Camera, p: DVec3) -> bool {
    p.length() < 1.0 - 1e-9 || camera.sphere_hides(p)
}

/// How finely a segment is sampled for crossings: a straight segment can pass behind the
/// sphere and out again between its ends (an axis through the whole sphere).
const PROBE_STEP: f64 = 0.02;

/// The polyline cut into runs that are all covered or all uncovered, each run ending where
/// the next begins (the crossing found by bisection, to 1e-6 of the probe step).
pub fn runs(points: &[DVec3], covered: impl Fn(DVec3) -> bool) -> Vec<(bool, Vec<DVec3>)> {
    let mut out: Vec<(bool, Vec<DVec3>)> = Vec::new();
    let Some(&first) = points.first() else {
        return out;
    };
    let mut state = covered(first);
    let mut current = vec![first];
    for pair in points.windows(2) {
        let (start, end) = (pair[0], pair[1]);
        let probes = ((end - start).length() / PROBE_STEP)
            .ceil()
            .clamp(1.0, 500.0) as usize;
        for i in 0..probes {
            let a = start.lerp(end, i as f64 / probes as f64);
            let b = start.lerp(end, (i + 1) as f64 / probes as f64);
            if covered(b) == state {
                continue;
            }
            let (mut low, mut high) = (0.0, 1.0);
            for _ in 0..20 {
                let mid = (low + high) / 2.0;
                if covered(a.lerp(b, mid)) == state {
                    low = mid;
                } else {
                    high = mid;
                }
            }
            let crossing = a.lerp(b, (low + high) / 2.0);
            current.push(crossing);
            out.push((state, std::mem::replace(&mut current, vec![crossing])));
            state = !state;
        }
        current.push(end);
    }
    if current.len() >= 2 {
        out.push((state, current));
    }
    out
}

/// The length of a polyline in the image.
pub fn length(points: &[Point2]) -> f64 {
    points
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum()
}

/// The convex hull of `points` (Andrew's monotone chain), counter-clockwise in the image.
fn convex_hull(mut points: Vec<Point2>) -> Vec<Point2> {
    points.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    points.dedup();
    if points.len() < 3 {
        return points;
    }
    let cross = |o: Point2, a: Point2, b: Point2| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut hull: Vec<Point2> = Vec::with_capacity(points.len() * 2);
    for pass in 0..2 {
        let start = hull.len();
        let ordered: Box<dyn Iterator<Item = &Point2>> = if pass == 0 {
            Box::new(points.iter())
        } else {
            Box::new(points.iter().rev())
        };
        for &p in ordered {
            while hull.len() >= start + 2
                && cross(hull[hull.len() - 2], hull[hull.len() - 1], p) <= 0.0
            {
                hull.pop();
            }
            hull.push(p);
        }
        hull.pop();
    }
    hull
}

/// An arrowhead's outline in the image: the hull of its apex and its base circle.
pub fn cone_silhouette(
    cone: &Cone,
    pixel: impl Fn(DVec3) -> Option<Point2>,
) -> Option<Vec<Point2>> {
    let axis = (cone.apex - cone.base).try_normalize()?;
    let u = crate::scene::geometry::any_perpendicular(axis);
    let v = axis.cross(u);
    const SIDES: usize = 32;
    let mut points = vec![pixel(cone.apex)?];
    for i in 0..SIDES {
        let a = std::f64::consts::TAU * i as f64 / SIDES as f64;
        points.push(pixel(
            cone.base + (u * a.cos() + v * a.sin()) * cone.radius,
        )?);
    }
    let hull = convex_hull(points);
    (hull.len() >= 3).then_some(hull)
}

/// The sphere's opacity where its surface faces the eye by `facing` (1 at the centre of the
/// disc, 0 at the outline), as `mesh.wgsl` shades it: thicker towards the rim.
fn sphere_alpha(alpha: f32, facing: f64) -> f32 {
    let rim = (1.0 - facing).powf(2.5) as f32;
    (alpha * (0.55 + 1.6 * rim)).clamp(0.0, 0.9)
}

/// The sphere as seen from the eye: the circle where the lines of sight touch it, projected,
/// and a radial gradient of the shader's rim-weighted opacity.
pub fn sphere_shape(
    camera: &Camera,
    color: Rgba,
    pixel: impl Fn(DVec3) -> Option<Point2>,
) -> Shape {
    let toward_eye = camera.eye_direction();
    let (center, radius) = match camera.projection {
        Projection::Perspective { .. } => {
            // The eye sits at distance d from the origin (the target is just above it).
            let d = camera.eye().length();
            (camera.eye() / (d * d), (1.0 - 1.0 / (d * d)).sqrt())
        }
        Projection::Orthographic { .. } => (DVec3::ZERO, 1.0),
    };
    let axis = match camera.projection {
        Projection::Perspective { .. } => camera.eye().normalize(),
        Projection::Orthographic { .. } => toward_eye,
    };
    let u = crate::scene::geometry::any_perpendicular(axis);
    let v = axis.cross(u);
    const STEPS: usize = 180;
    let outline: Vec<Point2> = (0..STEPS)
        .filter_map(|i| {
            let a = std::f64::consts::TAU * i as f64 / STEPS as f64;
            pixel(center + (u * a.cos() + v * a.sin()) * radius)
        })
        .collect();
    let n = outline.len().max(1) as f64;
    let middle = [
        outline.iter().map(|p| p[0]).sum::<f64>() / n,
        outline.iter().map(|p| p[1]).sum::<f64>() / n,
    ];
    let disc_radius = outline
        .iter()
        .map(|p| (p[0] - middle[0]).hypot(p[1] - middle[1]))
        .sum::<f64>()
        / n;
    let stops = (0..=16)
        .map(|i| {
            let offset = i as f64 / 16.0;
            let facing = (1.0 - offset * offset).max(0.0).sqrt();
            // The lit colour: a little brighter where the surface faces the eye.
            let light = (0.75 + 0.28 * facing) as f32;
            GradientStop {
                offset,
                color: [
                    (color[0] * light).min(1.0),
                    (color[1] * light).min(1.0),
                    (color[2] * light).min(1.0),
                    sphere_alpha(color[3], facing),
                ],
            }
        })
        .collect();
    Shape {
        element: Element::Sphere,
        behind_sphere: false,
        color,
        kind: ShapeKind::Sphere {
            outline,
            center: middle,
            radius: disc_radius,
            stops,
        },
    }
}

/// The sphere's colour and opacity `s` of the way from its centre to its outline.
fn gradient_at(stops: &[GradientStop], s: f64) -> Rgba {
    let s = s.clamp(0.0, 1.0);
    let after = stops
        .iter()
        .position(|g| g.offset >= s)
        .unwrap_or(stops.len() - 1);
    if after == 0 {
        return stops[0].color;
    }
    let (a, b) = (stops[after - 1], stops[after]);
    let t = ((s - a.offset) / (b.offset - a.offset).max(1e-12)) as f32;
    std::array::from_fn(|i| a.color[i] + (b.color[i] - a.color[i]) * t)
}

/// A representative point of a shape, for the sphere's opacity over it.
fn middle_of(shape: &Shape) -> Option<Point2> {
    let points: &[Point2] = match &shape.kind {
        ShapeKind::Stroke { points, .. } | ShapeKind::Polygon { points } => points,
        ShapeKind::Disc { center, .. } => std::slice::from_ref(center),
        ShapeKind::Sphere { .. } => return None,
    };
    let n = points.len().max(1) as f64;
    Some([
        points.iter().map(|p| p[0]).sum::<f64>() / n,
        points.iter().map(|p| p[1]).sum::<f64>() / n,
    ])
}

/// The PNG blends the translucent sphere over what it covers in linear light; SVG and PDF
/// viewers blend in sRGB, where the same opacity darkens far less. So a covered shape gets
/// the colour that, under the sphere blended in sRGB, shows what the PNG shows there.
pub fn compensate_for_srgb_blending(shape: &mut Shape, sphere: &Shape) {
    let ShapeKind::Sphere {
        center,
        radius,
        stops,
        ..
    } = &sphere.kind
    else {
        return;
    };
    let Some(at) = middle_of(shape) else {
        return;
    };
    let s = (at[0] - center[0]).hypot(at[1] - center[1]) / radius.max(1e-9);
    let layer = gradient_at(stops, s);
    let alpha = layer[3].clamp(0.0, 0.95);
    for (channel, sphere) in shape.color.iter_mut().zip(layer).take(3) {
        let seen = srgb_encode((1.0 - alpha) * *channel + alpha * sphere);
        let under = (seen - alpha * srgb_encode(sphere)) / (1.0 - alpha);
        *channel = crate::scene::palette::srgb_to_linear(under.clamp(0.0, 1.0));
    }
}

fn srgb_encode(linear: f32) -> f32 {
    crate::scene::palette::linear_to_srgb(linear)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_segment_that_passes_behind_and_out_again_is_cut_twice() {
        let points = vec![DVec3::new(-2.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0)];
        let runs = runs(&points, |p| p.x.abs() < 1.0);
        assert_eq!(runs.len(), 3);
        assert_eq!(
            runs.iter().map(|r| r.0).collect::<Vec<_>>(),
            [false, true, false]
        );
        assert!((runs[0].1.last().unwrap().x + 1.0).abs() < 1e-5);
        assert_eq!(runs[0].1.last(), runs[1].1.first());
        assert!((runs[1].1.last().unwrap().x - 1.0).abs() < 1e-5);
    }

    #[test]
    fn hull_of_a_square_with_an_inner_point() {
        let hull = convex_hull(vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [1.0, 1.0],
            [0.0, 1.0],
            [0.5, 0.5],
        ]);
        assert_eq!(hull.len(), 4);
        assert!(!hull.contains(&[0.5, 0.5]));
    }

    #[test]
    fn a_covered_black_line_looks_as_the_png_blends_it() {
        let camera = Camera::default();
        let sphere = sphere_shape(&camera, [0.6, 0.65, 0.8, 0.3], |p| {
            Some([p.x * 100.0, p.y * 100.0])
        });
        let ShapeKind::Sphere { center, stops, .. } = &sphere.kind else {
            unreachable!()
        };
        let mut line = Shape {
            element: Element::Axes,
            behind_sphere: true,
            color: [0.0, 0.0, 0.0, 1.0],
            kind: ShapeKind::Disc {
                center: *center,
                radius: 1.0,
            },
        };
        compensate_for_srgb_blending(&mut line, &sphere);
        let layer = gradient_at(stops, 0.0);
        let a = layer[3];
        // sRGB blending of the compensated colour under the sphere …
        let shown = (1.0 - a) * srgb_encode(line.color[0]) + a * srgb_encode(layer[0]);
        // … equals linear blending of black under it.
        let wanted = srgb_encode(a * layer[0]);
        assert!((shown - wanted).abs() < 1e-4, "{shown} {wanted}");
        assert!(line.color[0] > 0.0, "lightened, as the PNG shows it");
    }

    #[test]
    fn the_sphere_thickens_towards_its_outline() {
        assert!(sphere_alpha(0.3, 1.0) < sphere_alpha(0.3, 0.2));
        assert!(sphere_alpha(1.0, 0.0) <= 0.9);
    }

    #[test]
    fn inside_and_behind_are_covered_the_near_surface_is_not() {
        let camera = Camera::default();
        let toward = camera.eye_direction();
        assert!(behind_front_surface(&camera, DVec3::ZERO));
        assert!(behind_front_surface(&camera, -toward * 1.004));
        assert!(!behind_front_surface(&camera, toward * 1.004));
        assert!(!behind_front_surface(&camera, toward * 3.0));
    }
}
