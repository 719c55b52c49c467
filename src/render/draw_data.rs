//! The scene as the GPU takes it: segment instances for lines and markers, triangles for the
//! arrowheads, the octagon the sphere is drawn on, and the uniforms. Pure, so tested without a GPU.

use super::draw_order::{self, Drawn, Projection, SceneDraws};
use super::gpu_data::{
    Globals, MeshVertex, SIDE_COVERED, SIDE_IN_FRONT, SIDE_MARKER_COVERED, SIDE_MARKER_IN_FRONT,
    SIDE_OWN_DEPTH, SIDE_UNDER_ALL, SegmentInstance, SphereCorner,
};
use crate::scene::{Cone, MARKER_LIFT, Polyline, Scene};
use glam::{DMat4, DVec3};

fn f32x3(v: DVec3) -> [f32; 3] {
    v.as_vec3().to_array()
}

/// Where a view lies in its target, in pixels, and how many pixels a point is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewRect {
    pub origin: [u32; 2],
    pub size: [u32; 2],
    pub pixels_per_point: f32,
}

impl ViewRect {
    /// A view filling a target of `width × height`.
    pub fn whole(width: u32, height: u32, pixels_per_point: f32) -> ViewRect {
        ViewRect {
            origin: [0, 0],
            size: [width, height],
            pixels_per_point,
        }
    }
}

/// The uniforms for a view at `view` in its framebuffer.
pub fn globals(scene: &Scene, view: ViewRect) -> Globals {
    let ([width, height], origin, pixels_per_point) =
        (view.size, view.origin, view.pixels_per_point);
    let m: DMat4 = scene.clip_from_world;
    Globals {
        clip_from_world: m.as_mat4().to_cols_array_2d(),
        eye: scene.eye.as_vec3().extend(1.0).to_array(),
        sphere_color: scene.sphere.unwrap_or([0.0; 4]),
        viewport: [width as f32, height as f32, pixels_per_point, 0.0],
        origin: [origin[0] as f32, origin[1] as f32, 0.0, 0.0],
        world_from_clip: m.inverse().as_mat4().to_cols_array_2d(),
    }
}

/// Every polyline's segments, every arrowhead, every marker (an outline in the background
/// colour under each, so points read on top of lines), farthest from the eye first: where
/// two lines cross, the nearer one's anti-aliased fringe then blends over the farther one,
/// rather than its depth cutting a notch into it. An arrowhead's outline blends its edge
/// over whatever lies behind it and marks its own pixels in the stencil; its fill, drawn
/// straight after, then covers only the pixels more than half a pixel inside the outline,
/// so its edge is anti-aliased by its coverage alone, with no multisampling. (An arrowhead
/// may wait for the next one past lines that do not overlap it: `draw_order::assemble`.)
///
/// Where the picture would otherwise rest on a tie of depths, it rests on a fixed order: a
/// line that lies on or ends on a line before it (a gimbal's bold arc on its ring, a spoke
/// on the ring it ends at) is lifted toward the eye along its lines of sight (its picture
/// unchanged) and so drawn over that line, as the vector path paints it after it. And each
/// marker and arrowhead lies on one side of the sphere as a whole, decided as the vector
/// path decides it (`covered_by_sphere`): in front, it is drawn whole over the sphere and
/// the lines on it (a marker over every line), covered, it is dimmed all over
/// (`depth_on_its_side` in the shaders).
pub fn scene_draws(scene: &Scene, view: ViewRect) -> SceneDraws {
    let pixels_per_point = view.pixels_per_point;
    let eye = scene.eye;
    let mut drawn: Vec<(f64, Drawn)> = Vec::new();
    let levels = rider_levels(&scene.lines);
    for (line, &level) in scene.lines.iter().zip(&levels) {
        let lift = RIDER_LIFT * f64::from(level);
        let lifted = |p: DVec3| {
            if level == 0 {
                p
            } else {
                p + scene.toward_eye_from(p) * lift
            }
        };
        let half_width = line.width * pixels_per_point / 2.0;
        let dash = line.dash.unwrap_or(0.0);
        let mut along = 0.0f32;
        let last = line.points.len().saturating_sub(2);
        // The stretch of segments on the sphere's near or far side that goes on.
        let mut stretch: Option<(bool, Vec<(f64, SegmentInstance)>)> = None;
        for (i, pair) in line.points.windows(2).enumerate() {
            let length = (pair[1] - pair[0]).length() as f32;
            let capped = |end: bool| f32::from(u8::from(end));
            let before = if i > 0 { line.points[i - 1] } else { pair[0] };
            let after = line.points.get(i + 2).copied().unwrap_or(pair[1]);
            let segment = SegmentInstance {
                p0: f32x3(lifted(pair[0])),
                p1: f32x3(lifted(pair[1])),
                color: line.color,
                style: [half_width, dash, along, length],
                caps: [capped(i == 0), capped(i == last)],
                before: f32x3(lifted(before)),
                after: f32x3(lifted(after)),
                normal: [0.0; 3],
                sphere_side: SIDE_OWN_DEPTH,
            };
            along += length;
            let middle = lifted((pair[0] + pair[1]) / 2.0);
            let distance = middle.distance_squared(eye);
            let side = on_sphere(pair[0], pair[1])
                .then(|| middle.dot(scene.toward_eye_from(middle)) > 0.0);
            let goes_on = stretch.as_ref().is_some_and(|(near, segments)| {
                Some(*near) == side && segments.len() < STRETCH_SEGMENTS
            });
            if !goes_on {
                drawn.extend(stretch.take().map(|(_, segments)| sorted_stretch(segments)));
            }
            match side {
                Some(near) => stretch
                    .get_or_insert((near, Vec::new()))
                    .1
                    .push((distance, segment)),
                None => drawn.push((distance, Drawn::Segments(vec![segment]))),
            }
        }
        drawn.extend(stretch.map(|(_, segments)| sorted_stretch(segments)));
    }
    for cone in &scene.cones {
        let middle = (cone.apex + cone.base) / 2.0;
        let side = sphere_side(scene, middle);
        // Lifted with its shaft or arc, whose end lies on its axis: else the line, lifted
        // over a line it lies on, pokes through the arrowhead's narrow tip.
        let level = scene
            .lines
            .iter()
            .zip(&levels)
            .filter(|(line, _)| {
                line.points.last().is_some_and(|end| {
                    distance_to_polyline(*end, &[cone.base, cone.apex]) < ON_LINE
                })
            })
            .map(|(_, level)| *level)
            .max()
            .unwrap_or(0);
        let lift = RIDER_LIFT * f64::from(level);
        let lifted = |p: [f32; 3]| {
            let p = DVec3::from(p.map(f64::from));
            f32x3(p + scene.toward_eye_from(p) * lift)
        };
        let mut outline = cone_outline(scene, cone, side);
        let mut fill = cone_triangles(cone, side);
        if level > 0 {
            for edge in &mut outline {
                for p in [
                    &mut edge.p0,
                    &mut edge.p1,
                    &mut edge.before,
                    &mut edge.after,
                ] {
                    *p = lifted(*p);
                }
            }
            for vertex in &mut fill {
                vertex.position = lifted(vertex.position);
            }
        }
        // Sorted at its nearer end, so drawn after the segments of its own line that run
        // along it under it (an arc runs on to the tip): their fringes stay under it.
        let nearer_end = cone
            .apex
            .distance_squared(eye)
            .min(cone.base.distance_squared(eye));
        drawn.push((nearer_end, Drawn::Cone(outline, fill)));
    }
    if let Some(body) = body_triangles(scene) {
        // Drawn first, under everything: as the vector path paints it.
        drawn.push((f64::INFINITY, body));
    }
    let outline = scene.halo_color();
    for marker in &scene.markers {
        let lifted = marker.position + scene.toward_eye_from(marker.position) * MARKER_LIFT;
        let p = f32x3(lifted);
        let named = scene
            .named_points
            .iter()
            .any(|n| n.world.distance(marker.position) < 1e-9);
        let side = match (named, covered_by_sphere(scene, lifted)) {
            (true, true) => SIDE_MARKER_COVERED,
            (true, false) => SIDE_MARKER_IN_FRONT,
            (false, true) => SIDE_COVERED,
            (false, false) => SIDE_IN_FRONT,
        };
        for (color, radius) in [
            (outline, marker.radius + 1.5),
            (marker.color, marker.radius),
        ] {
            drawn.push((
                lifted.distance_squared(eye),
                Drawn::Segments(vec![SegmentInstance {
                    p0: p,
                    p1: p,
                    color,
                    style: [radius * pixels_per_point, 0.0, 0.0, 0.0],
                    caps: [1.0, 1.0],
                    before: p,
                    after: p,
                    normal: [0.0; 3],
                    sphere_side: side,
                }]),
            ));
        }
    }
    // The sort is stable: a marker stays over its own ring.
    drawn.sort_by(|a, b| b.0.total_cmp(&a.0));
    let projection = Projection {
        clip_from_world: scene.clip_from_world,
        size: view.size,
    };
    let mut draws = draw_order::assemble(drawn.into_iter().map(|(_, d)| d).collect(), &projection);
    if scene.sphere.is_some() {
        // `sphere.wgsl` moves each corner this far out, and its rim fades within them.
        let corners = sphere_fan(scene).into_iter();
        let sphere = projection.points_box(corners.map(|c| (c.position, SPHERE_CORNER_PUSH + 2.0)));
        draws.painted = draws.painted.union(&sphere);
    }
    draws
}

/// The body's triangles that face the eye, farthest first, each lit flat with its face's
/// normal, all at the far plane's depth (`SIDE_UNDER_ALL`): each covers those drawn before
/// it (its solids are convex, so this is its own depth order), and every line, marker and
/// the sphere is drawn over it, as the vector path paints them over its faces. No outline
/// (its edges are not anti-aliased but where the sphere's rim lies over them).
fn body_triangles(scene: &Scene) -> Option<Drawn> {
    if scene.facets.is_empty() {
        return None;
    }
    let mut seen: Vec<(f64, &crate::scene::Facet)> = scene
        .facets
        .iter()
        .filter(|f| f.normal.dot(scene.toward_eye_from(f.centroid())) > 0.0)
        .map(|f| (f.centroid().distance_squared(scene.eye), f))
        .collect();
    seen.sort_by(|a, b| b.0.total_cmp(&a.0));
    let fill = seen
        .into_iter()
        .flat_map(|(_, f)| {
            f.points.map(|p| MeshVertex {
                position: f32x3(p),
                normal: f32x3(f.normal),
                color: f.color,
                sphere_side: SIDE_UNDER_ALL,
            })
        })
        .collect();
    Some(Drawn::Cone(Vec::new(), fill))
}

/// Whether the unit sphere's front surface lies between the eye and `p` (`p` inside the
/// sphere, or the sphere in front of it), as the vector path decides it
/// (`projected::split::behind_front_surface`); never without a sphere.
pub fn covered_by_sphere(scene: &Scene, p: DVec3) -> bool {
    if scene.sphere.is_none() {
        return false;
    }
    if p.length() < 1.0 - 1e-9 {
        return true;
    }
    // A point on `p`'s line of sight outside the sphere, on the eye's side: the eye, or in an
    // orthographic view a point far enough along the line toward it.
    let origin = if scene.is_orthographic() {
        p + scene.toward_eye_from(p) * (p.length() + 2.0)
    } else {
        scene.eye
    };
    crate::scene::camera::sphere_between(origin, p)
}

/// The side of the sphere an element at `p` (a marker's lifted point, an arrowhead's
/// middle) lies on as a whole.
fn sphere_side(scene: &Scene, p: DVec3) -> f32 {
    if covered_by_sphere(scene, p) {
        SIDE_COVERED
    } else {
        SIDE_IN_FRONT
    }
}

/// How far (world units) a line is lifted toward the eye over each line it lies on or ends
/// on: far less than anything else in the figure lies apart in depth where it meets another
/// line (markers are lifted 0.03, arrowheads' outlines 0.01).
const RIDER_LIFT: f64 = 0.004;

/// How near (world units) a point must be to a line to lie on it: well above the gap
/// between a circle and the chords it is drawn with (2e-4 at the gimbal's rings), well below
/// the lines' widths (about 0.01 at the sphere for a line of 2 points).
const ON_LINE: f64 = 1e-3;

/// For each line, how many lines it lies over: 0 for a line that lies on or ends on no line
/// before it, else one more than the most of those. Lines on the sphere keep their radius
/// (it gives their depth there: `lines.wgsl`), and take no part.
fn rider_levels(lines: &[Polyline]) -> Vec<u32> {
    let mut levels = vec![0u32; lines.len()];
    let eligible: Vec<Option<(DVec3, DVec3)>> = lines
        .iter()
        .map(|line| {
            let on = line.points.windows(2).any(|w| on_sphere(w[0], w[1]));
            let first = *line.points.first()?;
            let bounds = line
                .points
                .iter()
                .fold((first, first), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
            (!on).then_some(bounds)
        })
        .collect();
    for (j, rider) in lines.iter().enumerate() {
        if eligible[j].is_none() || rider.points.len() < 2 {
            continue;
        }
        let ends = [rider.points[0], rider.points[rider.points.len() - 1]];
        for (i, host) in lines[..j].iter().enumerate() {
            let Some((lo, hi)) = eligible[i] else {
                continue;
            };
            let near_box = |p: DVec3| p.cmpge(lo - ON_LINE).all() && p.cmple(hi + ON_LINE).all();
            let touches = ends
                .iter()
                .any(|&p| near_box(p) && distance_to_polyline(p, &host.points) < ON_LINE);
            if touches {
                levels[j] = levels[j].max(levels[i] + 1);
            }
        }
    }
    levels
}

/// The distance from `p` to the nearest point of the polyline through `points`.
fn distance_to_polyline(p: DVec3, points: &[DVec3]) -> f64 {
    points
        .windows(2)
        .map(|w| {
            let d = w[1] - w[0];
            let t = ((p - w[0]).dot(d) / d.length_squared().max(1e-300)).clamp(0.0, 1.0);
            p.distance(w[0] + d * t)
        })
        .fold(f64::INFINITY, f64::min)
}

/// How far (pixels) `sphere.wgsl` moves each corner of the sphere's octagon outwards.
const SPHERE_CORNER_PUSH: f64 = 2.5;

/// Lines whose ends lie at one radius this close above the unit sphere lie on it (as
/// `lines.wgsl` takes them).
const ON_SPHERE_RADII: std::ops::Range<f64> = 1.0..1.02;

/// The most segments sorted as one stretch.
const STRETCH_SEGMENTS: usize = 16;

/// Whether a segment lies on the sphere: both ends at one radius just above it.
fn on_sphere(p0: DVec3, p1: DVec3) -> bool {
    let (r0, r1) = (p0.length(), p1.length());
    (r0 - r1).abs() < 1e-3 && ON_SPHERE_RADII.contains(&r0)
}

/// A stretch of a line on one side of the sphere, sorted as one: at its segments' mean
/// distance. Lines on one sphere meet at one depth, so which of two overlapping lines there
/// is drawn over the other is the order of drawing alone; sorted segment by segment, two
/// such lines would take turns, and the one on top would change at every segment.
fn sorted_stretch(segments: Vec<(f64, SegmentInstance)>) -> (f64, Drawn) {
    let mean = segments.iter().map(|(d, _)| d).sum::<f64>() / segments.len().max(1) as f64;
    (
        mean,
        Drawn::Segments(segments.into_iter().map(|(_, s)| s).collect()),
    )
}

/// The sides of an arrowhead's mesh.
const CONE_SIDES: usize = 24;

/// An arrowhead's shape: its axis (base to apex), height, and the directions from its
/// base's centre to its rim's points, shared by its mesh and its outline.
struct ConeShape<'a> {
    cone: &'a Cone,
    axis: DVec3,
    height: f64,
    rim: [DVec3; CONE_SIDES],
}

impl ConeShape<'_> {
    /// None for a cone of no height.
    fn of(cone: &Cone) -> Option<ConeShape<'_>> {
        let axis = (cone.apex - cone.base).try_normalize()?;
        let u = crate::scene::geometry::any_perpendicular(axis);
        let v = axis.cross(u);
        let rim = std::array::from_fn(|i| {
            let a = std::f64::consts::TAU * i as f64 / CONE_SIDES as f64;
            u * a.cos() + v * a.sin()
        });
        Some(ConeShape {
            cone,
            axis,
            height: (cone.apex - cone.base).length(),
            rim,
        })
    }

    /// The rim's point in the direction `r` from the base's centre.
    fn rim_point(&self, r: DVec3) -> DVec3 {
        self.cone.base + r * self.cone.radius
    }

    /// The side's normal along the line from the apex to the rim in the direction `r`.
    fn side_normal(&self, r: DVec3) -> DVec3 {
        (r * self.height + self.axis * self.cone.radius).normalize()
    }
}

/// Triangles of one arrowhead: the side, smooth-shaded, and the base disc.
fn cone_triangles(cone: &Cone, sphere_side: f32) -> Vec<MeshVertex> {
    let Some(shape) = ConeShape::of(cone) else {
        return Vec::new();
    };
    let rim = |i: usize| shape.rim[i % CONE_SIDES];
    let vertex = |p: DVec3, n: DVec3| MeshVertex {
        position: f32x3(p),
        normal: f32x3(n),
        color: cone.color,
        sphere_side,
    };
    let mut out = Vec::with_capacity(CONE_SIDES * 6);
    for i in 0..CONE_SIDES {
        let (r0, r1) = (rim(i), rim(i + 1));
        let apex_normal = shape.side_normal((r0 + r1).normalize());
        out.push(vertex(shape.rim_point(r0), shape.side_normal(r0)));
        out.push(vertex(shape.rim_point(r1), shape.side_normal(r1)));
        out.push(vertex(cone.apex, apex_normal));
        out.push(vertex(cone.base, -shape.axis));
        out.push(vertex(shape.rim_point(r1), -shape.axis));
        out.push(vertex(shape.rim_point(r0), -shape.axis));
    }
    out
}

/// The edges of an arrowhead's silhouette, along which `lines.wgsl` ramps its coverage from
/// half a pixel outside to half a pixel inside (the fill, drawn after, covers the rest). A
/// cone is convex, so its outline on screen is the convex hull of its apex and its rim's
/// points as projected; each hull corner is one of those points, so the hull is drawn
/// between them in the world, lifted toward the eye so that the cone's own surface does not
/// hide it. Each edge is lit with the normal of the surface just inside it.
fn cone_outline(scene: &Scene, cone: &Cone, sphere_side: f32) -> Vec<SegmentInstance> {
    let Some(shape) = ConeShape::of(cone) else {
        return Vec::new();
    };
    const APEX: usize = CONE_SIDES;
    let mut points: Vec<DVec3> = shape.rim.iter().map(|r| shape.rim_point(*r)).collect();
    points.push(cone.apex);
    let projected: Option<Vec<glam::DVec2>> = points
        .iter()
        .map(|p| {
            let clip = scene.clip_from_world * p.extend(1.0);
            (clip.w > 1e-9).then(|| clip.truncate().truncate() / clip.w)
        })
        .collect();
    let Some(projected) = projected else {
        return Vec::new();
    };
    let hull = convex_hull(&projected);
    let toward_eye = scene.toward_eye_from(cone.base);
    let base_faces_eye = (-shape.axis).dot(toward_eye) > 0.0;
    // The surface just inside the edge from hull point i to hull point j: along the side
    // when one end is the apex; on the rim, the base where it faces the eye, else the side.
    let edge_normal = |i: usize, j: usize| {
        if i == APEX || j == APEX {
            return shape.side_normal(shape.rim[i.min(j)]);
        }
        if base_faces_eye {
            return -shape.axis;
        }
        let across = toward_eye - shape.axis * toward_eye.dot(shape.axis);
        let middle = (shape.rim[i] + shape.rim[j])
            .try_normalize()
            .or_else(|| across.try_normalize())
            .unwrap_or(shape.rim[i]);
        shape.side_normal(middle)
    };
    let lifted = |i: usize| {
        let p = points[i];
        f32x3(p + scene.toward_eye_from(p) * OUTLINE_LIFT)
    };
    // One closed line: at a corner that turns by a right angle or less (the rim's) the two
    // sides join, each ending on the line that halves the turn; at a sharper one (the tip)
    // each side ends in a round cap, and the two share its pixels along that line too.
    let n = hull.len();
    let at = |k: usize| hull[k % n];
    let joined = |k: usize| {
        let (before, here, after) = (
            projected[at(k + n - 1)],
            projected[at(k)],
            projected[at(k + 1)],
        );
        (here - before).dot(after - here) > 0.0
    };
    let capped = |k: usize| f32::from(u8::from(!joined(k)));
    (0..n)
        .map(|k| SegmentInstance {
            p0: lifted(at(k)),
            p1: lifted(at(k + 1)),
            color: cone.color,
            style: [0.0; 4],
            caps: [capped(k), capped(k + 1)],
            before: lifted(at(k + n - 1)),
            after: lifted(at(k + 2)),
            normal: f32x3(edge_normal(at(k), at(k + 1))),
            sphere_side,
        })
        .collect()
}

/// How far an arrowhead's outline is lifted toward the eye (world units; the arrowheads are
/// about 0.05 across).
const OUTLINE_LIFT: f64 = 0.01;

/// The indices of the convex hull of `points`, counter-clockwise (Andrew's monotone chain);
/// points on an edge are left out.
fn convex_hull(points: &[glam::DVec2]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| {
        let (p, q) = (points[a], points[b]);
        p.x.total_cmp(&q.x).then(p.y.total_cmp(&q.y))
    });
    if order.len() < 3 {
        return order;
    }
    let turn =
        |o: usize, a: usize, b: usize| (points[a] - points[o]).perp_dot(points[b] - points[o]);
    let mut hull: Vec<usize> = Vec::with_capacity(order.len() + 1);
    for pass in [false, true] {
        let start = hull.len();
        let sequence: Vec<usize> = if pass {
            order.iter().rev().copied().collect()
        } else {
            order.clone()
        };
        for i in sequence {
            while hull.len() >= start + 2
                && turn(hull[hull.len() - 2], hull[hull.len() - 1], i) <= 0.0
            {
                hull.pop();
            }
            hull.push(i);
        }
        hull.pop();
    }
    hull
}

/// The corners of the octagon the sphere is drawn on.
pub const SPHERE_OCTAGON: usize = 8;

/// Triangles (a fan) around the unit sphere's outline as the scene's camera sees it: the
/// octagon around the circle where the lines of sight graze the sphere, in that circle's
/// plane, so its picture holds the outline's and is little larger. `sphere.wgsl` widens it
/// by the anti-aliased rim and finds the sphere along each pixel's ray.
pub fn sphere_fan(scene: &Scene) -> Vec<SphereCorner> {
    // In perspective, the lines of sight from an eye at distance d graze the unit sphere on
    // the circle at 1/d from the centre towards the eye, of radius sqrt(1 - 1/d²); in an
    // orthographic view (clip w the same everywhere) on the great circle across the view.
    let (toward_eye, centre, radius) = if scene.is_orthographic() {
        (scene.toward_eye_from(DVec3::ZERO), DVec3::ZERO, 1.0)
    } else {
        let d = scene.eye.length();
        let toward_eye = scene.eye / d;
        (
            toward_eye,
            toward_eye / d,
            (1.0 - 1.0 / (d * d)).max(0.0).sqrt(),
        )
    };
    let u = crate::scene::geometry::any_perpendicular(toward_eye);
    let v = toward_eye.cross(u);
    let half_turn = std::f64::consts::PI / SPHERE_OCTAGON as f64;
    let corner = |k: usize| {
        let angle = half_turn * (2 * k + 1) as f64;
        SphereCorner {
            position: f32x3(
                centre + (u * angle.cos() + v * angle.sin()) * (radius / half_turn.cos()),
            ),
            centre: f32x3(centre),
        }
    };
    (1..SPHERE_OCTAGON - 1)
        .flat_map(|k| [corner(0), corner(k), corner(k + 1)])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{Params, build_scene};

    #[test]
    fn segments_carry_dash_distance_along_the_line() {
        let scene = build_scene(&Params::default(), 1.0);
        let segs = scene_draws(&scene, ViewRect::whole(800, 600, 2.0)).segments;
        let total: usize = scene.lines.iter().map(|l| l.points.len() - 1).sum();
        let outlines: usize = scene
            .cones
            .iter()
            .map(|c| cone_outline(&scene, c, SIDE_IN_FRONT).len())
            .sum();
        assert_eq!(segs.len(), total + outlines + 2 * scene.markers.len());
        let first = &scene.lines[0];
        let find = |i: usize| {
            let (p0, p1) = (f32x3(first.points[i]), f32x3(first.points[i + 1]));
            segs.iter()
                .find(|s| s.p0 == p0 && s.p1 == p1)
                .expect("the line's segment")
        };
        let (s0, s1) = (find(0), find(1));
        assert_eq!(s0.style[0], first.width);
        assert_eq!(s0.style[2], 0.0);
        assert!((s1.style[2] - s0.style[3]).abs() < 1e-6);
        assert_eq!(s0.caps, [1.0, 0.0]);
        assert_eq!(s0.normal, [0.0; 3], "a line is not lit");
        let markers: Vec<_> = segs.iter().filter(|m| m.p0 == m.p1).collect();
        assert_eq!(markers.len(), 2 * scene.markers.len());
        assert!(markers.iter().all(|m| m.caps == [1.0, 1.0]));
        // Each marker over its own outline (the sort is stable).
        for pair in markers.chunks(2) {
            assert!(pair[0].style[0] > pair[1].style[0], "outline, then marker");
        }
    }

    #[test]
    fn lines_and_markers_are_drawn_farthest_first_each_fill_after_its_outline() {
        use crate::render::draw_order::DrawStep;
        let mut params = Params::default();
        params.show.set(crate::scene::Element::Gimbal, true);
        let scene = build_scene(&params, 4.0 / 3.0);
        let draws = scene_draws(&scene, ViewRect::whole(800, 600, 1.0));
        let eye = scene.eye.as_vec3();
        let from_eye = |p: [f32; 3]| glam::Vec3::from(p).distance_squared(eye);
        let middle = |s: &SegmentInstance| {
            (glam::Vec3::from(s.p0) + glam::Vec3::from(s.p1))
                .to_array()
                .map(|c| c / 2.0)
        };
        let mut distances = Vec::new();
        let (mut segments_drawn, mut vertices_drawn) = (0, 0);
        let mut last_outline_mark = None;
        for step in &draws.steps {
            match step {
                DrawStep::Segments { instances, mark } => {
                    assert_eq!(
                        instances.start, segments_drawn,
                        "every segment once, in order"
                    );
                    segments_drawn = instances.end;
                    let run = &draws.segments[instances.start as usize..instances.end as usize];
                    let outline = run.iter().all(|s| s.normal != [0.0; 3]);
                    let plain = run.iter().all(|s| s.normal == [0.0; 3]);
                    assert!(outline || plain, "outlines are drawn apart from lines");
                    if outline {
                        assert_ne!(*mark, 0, "an outline marks its pixels");
                        last_outline_mark = Some(*mark);
                    } else {
                        assert_eq!(*mark, 0, "lines do not mark an arrowhead's pixels");
                        // (A line's stretches on the sphere are sorted as wholes.)
                        distances.extend(
                            run.iter()
                                .filter(|s| !lies_on_sphere(s))
                                .map(|s| from_eye(middle(s))),
                        );
                    }
                }
                DrawStep::Cone { vertices, mark } => {
                    assert_eq!(
                        vertices.start, vertices_drawn,
                        "every vertex once, in order"
                    );
                    vertices_drawn = vertices.end;
                    assert_eq!(Some(*mark), last_outline_mark.take(), "after its outline");
                }
            }
        }
        assert_eq!(segments_drawn as usize, draws.segments.len());
        assert_eq!(vertices_drawn as usize, draws.cone_vertices.len());
        assert!(scene.cones.len() > 3);
        let batches = draws
            .steps
            .iter()
            .filter(|s| matches!(s, DrawStep::Cone { .. }))
            .count();
        assert!(
            batches < scene.cones.len(),
            "arrowheads gathered into few draws: {batches} for {}",
            scene.cones.len()
        );
        // (Measured here in f32, sorted in f64.)
        assert!(
            distances.windows(2).all(|w| w[0] >= w[1] - 1e-5),
            "farthest first"
        );
    }

    fn lies_on_sphere(s: &SegmentInstance) -> bool {
        let point = |p: [f32; 3]| DVec3::from(p.map(f64::from));
        on_sphere(point(s.p0), point(s.p1))
    }

    #[test]
    fn a_line_on_the_sphere_is_drawn_in_stretches_along_it() {
        // Three paths that meet at A and B, on the sphere: each is drawn in stretches of
        // consecutive segments (up to STRETCH_SEGMENTS, on one side of the sphere), so that
        // where two of them overlap the same one mostly stays on top.
        let mut params = Params::default();
        params.show.set(crate::scene::Element::Interpolation, true);
        params.interpolation_from = glam::DMat3::from_rotation_z(0.3);
        let scene = build_scene(&params, 4.0 / 3.0);
        let draws = scene_draws(&scene, ViewRect::whole(800, 600, 1.0));
        let on: Vec<&SegmentInstance> = draws
            .segments
            .iter()
            .filter(|s| lies_on_sphere(s))
            .collect();
        assert!(on.len() > 500);
        let (mut stretches, mut longest) = (1, 1);
        let mut length = 1;
        for pair in on.windows(2) {
            if pair[0].p1 == pair[1].p0 {
                length += 1;
            } else {
                stretches += 1;
                length = 1;
            }
            longest = longest.max(length);
        }
        assert!(longest >= STRETCH_SEGMENTS, "whole stretches");
        let lines = scene
            .lines
            .iter()
            .filter(|l| on_sphere(l.points[0], l.points[1]))
            .count();
        assert!(
            stretches <= on.len() / STRETCH_SEGMENTS + 3 * lines,
            "{stretches} stretches for {} segments of {lines} lines",
            on.len()
        );
    }

    #[test]
    fn cones_point_from_base_to_apex() {
        let scene = build_scene(&Params::default(), 1.0);
        let tris = cone_triangles(&scene.cones[0], SIDE_IN_FRONT);
        assert_eq!(tris.len(), 24 * 6);
        let apex = scene.cones[0].apex.as_vec3();
        assert!(tris.iter().any(|v| glam::Vec3::from(v.position) == apex));
    }

    #[test]
    fn an_arrowhead_s_outline_is_lit_like_the_surface_just_inside_it() {
        // In every direction of view, the surface inside an edge of the outline is seen,
        // so its normal faces the eye (or grazes it, along the side).
        for view in [[25.0, 20.0], [25.0, -60.0], [200.0, 5.0], [110.0, 80.0]] {
            let mut params = Params::default();
            params.camera.azimuth_deg = view[0];
            params.camera.elevation_deg = view[1];
            let scene = build_scene(&params, 4.0 / 3.0);
            for cone in &scene.cones {
                for edge in cone_outline(&scene, cone, SIDE_IN_FRONT) {
                    let normal = DVec3::from(edge.normal.map(f64::from));
                    assert!((normal.length() - 1.0).abs() < 1e-5);
                    let toward_eye = scene.toward_eye_from(cone.base);
                    assert!(
                        normal.dot(toward_eye) > -0.15,
                        "{view:?}: an edge lit as a surface facing away ({})",
                        normal.dot(toward_eye)
                    );
                    assert_eq!(edge.style[0], 0.0, "an edge, not a line of some width");
                }
            }
        }
    }

    #[test]
    fn an_arrowhead_s_outline_is_its_silhouette() {
        use glam::DVec2;
        let square = [
            DVec2::new(0.0, 0.0),
            DVec2::new(1.0, 0.0),
            DVec2::new(0.5, 0.5),
            DVec2::new(1.0, 1.0),
            DVec2::new(0.0, 1.0),
            DVec2::new(0.5, 0.0),
        ];
        let hull = convex_hull(&square);
        assert_eq!(hull, vec![0, 1, 3, 4], "inside and edge points left out");
        // Seen from the side, a cone's outline runs through its apex and along its rim; seen
        // down its axis (apex toward the eye), the rim alone is the outline.
        let mut scene = build_scene(&Params::default(), 1.0);
        let cone = scene.cones[0].clone();
        let side = cone_outline(&scene, &cone, SIDE_IN_FRONT);
        let apex = cone.apex.as_vec3();
        let touches_apex = |segs: &[SegmentInstance]| {
            segs.iter()
                .any(|s| (glam::Vec3::from(s.p0) - apex).length() < 0.02)
        };
        assert!(side.len() >= 3 && side.len() <= CONE_SIDES + 1);
        assert!(touches_apex(&side), "the apex is a corner of the outline");
        // One closed line: each side starts where the one before ends, and knows its
        // neighbours; the tip is capped, the rim's gentle corners are joined.
        for (k, s) in side.iter().enumerate() {
            let next = &side[(k + 1) % side.len()];
            assert_eq!(s.p1, next.p0);
            assert_eq!(s.after, next.p1);
            assert_eq!(next.before, s.p0);
            assert_eq!(s.caps[1], next.caps[0]);
        }
        let at_apex = |p: [f32; 3]| (glam::Vec3::from(p) - apex).length() < 0.02;
        for s in &side {
            assert_eq!(
                s.caps,
                [at_apex(s.p0), at_apex(s.p1)].map(|a| f32::from(u8::from(a)))
            );
        }
        let axis = (cone.apex - cone.base).normalize();
        scene.eye = cone.apex + axis * 5.0;
        let up = crate::scene::geometry::any_perpendicular(axis);
        scene.clip_from_world = DMat4::perspective_rh(0.5, 1.0, 0.1, 20.0)
            * DMat4::look_at_rh(scene.eye, cone.base, up);
        let end_on = cone_outline(&scene, &cone, SIDE_IN_FRONT);
        assert_eq!(end_on.len(), CONE_SIDES, "end on: the whole rim");
        assert!(!touches_apex(&end_on));
        assert!(
            end_on.iter().all(|s| s.caps == [0.0, 0.0]),
            "a rim joined all round"
        );
    }

    #[test]
    fn what_the_sphere_covers_is_decided_as_the_vector_path_decides_it() {
        for ortho in [false, true] {
            let mut params = Params::default();
            if ortho {
                params.camera.projection = crate::scene::Projection::Orthographic { fov_deg: 27.0 };
            }
            let scene = build_scene(&params, 4.0 / 3.0);
            let mut covered = 0;
            for i in 0..2000 {
                // Points on a spiral through shells from inside the sphere to outside it.
                let t = f64::from(i);
                let radius = 0.9 + 0.4 * (t * 0.618).fract();
                let z = 1.0 - 2.0 * (t + 0.5) / 2000.0;
                let ring = (1.0 - z * z).sqrt();
                let p = DVec3::new(ring * (t * 2.4).cos(), ring * (t * 2.4).sin(), z) * radius;
                let expected = crate::projected::split::behind_front_surface(&params.camera, p);
                assert_eq!(covered_by_sphere(&scene, p), expected, "ortho {ortho}: {p}");
                covered += usize::from(expected);
            }
            assert!(covered > 500 && covered < 1500, "{covered}");
            let mut bare = scene.clone();
            bare.sphere = None;
            assert!(
                !covered_by_sphere(&bare, DVec3::ZERO),
                "no sphere, nothing covered"
            );
        }
    }

    #[test]
    fn markers_and_arrowheads_lie_on_the_side_of_the_sphere_the_vector_path_paints_them() {
        use crate::render::draw_order::DrawStep;
        let mut params = Params::default();
        params.camera.azimuth_deg = -40.0;
        params.camera.elevation_deg = 15.0;
        params.rotation =
            crate::math::axis_angle::rodrigues(DVec3::ONE.normalize(), std::f64::consts::PI);
        let scene = build_scene(&params, 4.0 / 3.0);
        let draws = scene_draws(&scene, ViewRect::whole(800, 600, 1.0));
        let markers: Vec<_> = draws.segments.iter().filter(|s| s.p0 == s.p1).collect();
        assert_eq!(markers.len(), 2 * scene.markers.len());
        // N, Q, k+ and k- are named points; here N and k- are covered.
        let mut sides: Vec<i32> = Vec::new();
        for marker in &scene.markers {
            let lifted = marker.position + scene.toward_eye_from(marker.position) * MARKER_LIFT;
            let drawn = markers.iter().filter(|m| m.p0 == f32x3(lifted));
            let named = scene
                .named_points
                .iter()
                .any(|n| n.world == marker.position);
            let expected = match (named, covered_by_sphere(&scene, lifted)) {
                (true, true) => SIDE_MARKER_COVERED,
                (true, false) => SIDE_MARKER_IN_FRONT,
                (false, true) => SIDE_COVERED,
                (false, false) => SIDE_IN_FRONT,
            };
            assert_eq!(drawn.clone().count(), 2, "its ring and its disc");
            assert!(drawn.clone().all(|m| m.sphere_side == expected));
            sides.push(expected as i32);
        }
        assert!(sides.contains(&-2) && sides.contains(&2), "{sides:?}");
        let lines = draws
            .segments
            .iter()
            .filter(|s| s.p0 != s.p1 && s.normal == [0.0; 3]);
        assert!(lines.clone().all(|s| s.sphere_side == SIDE_OWN_DEPTH));
        // Each arrowhead as a whole: its outline and its fill on the side of its middle, and
        // here some on each side.
        let mut sides = std::collections::BTreeSet::new();
        for step in &draws.steps {
            if let DrawStep::Cone { vertices, .. } = step {
                for v in &draws.cone_vertices[vertices.start as usize..vertices.end as usize] {
                    sides.insert(v.sphere_side as i32);
                }
            }
        }
        for cone in &scene.cones {
            let side = sphere_side(&scene, (cone.apex + cone.base) / 2.0);
            assert!(
                cone_outline(&scene, cone, side)
                    .iter()
                    .all(|s| s.sphere_side == side)
            );
        }
        assert_eq!(sides.into_iter().collect::<Vec<_>>(), [-1, 1]);
    }

    #[test]
    fn a_gimbal_s_arcs_are_lifted_over_their_rings_and_keep_their_picture() {
        let params = Params {
            show: crate::scene::ElementSet::parse_list("sphere,axes,frame,gimbal,grid").unwrap(),
            ..Params::default()
        };
        let scene = build_scene(&params, 4.0 / 3.0);
        let levels = rider_levels(&scene.lines);
        let gimbal: Vec<(usize, &Polyline)> = scene
            .lines
            .iter()
            .enumerate()
            .filter(|(_, l)| l.element == crate::scene::Element::Gimbal)
            .collect();
        // Ring, bold arc, two spokes, for each ring but the inner one (ring, arc). (A ring
        // may start on a frame's arrow, where its mark is, and be lifted over it.)
        let widths: Vec<f32> = gimbal.iter().map(|(_, l)| l.width).collect();
        let ring = widths[0];
        for (k, (i, line)) in gimbal.iter().enumerate() {
            let level = levels[*i];
            if line.width > ring + 2.0 {
                assert!(level > levels[gimbal[k - 1].0], "an arc over its ring");
            }
        }
        for (line, level) in scene.lines.iter().zip(&levels) {
            if line.element == crate::scene::Element::Grid {
                assert_eq!(*level, 0, "lines on the sphere keep their radius");
            }
        }
        // The frame's arrows start on the axes' lines, at the origin: drawn over them.
        let frame = scene
            .lines
            .iter()
            .position(|l| l.element == crate::scene::Element::Frame);
        assert!(levels[frame.unwrap()] > 0);
        // A lifted point lands on the pixel the point lands on.
        let draws = scene_draws(&scene, ViewRect::whole(800, 600, 1.0));
        let (i, arc) = gimbal.iter().find(|(i, _)| levels[*i] > 0).unwrap();
        let p = arc.points[1];
        let lifted = p + scene.toward_eye_from(p) * RIDER_LIFT * f64::from(levels[*i]);
        let drawn = draws
            .segments
            .iter()
            .find(|s| DVec3::from(s.p0.map(f64::from)).distance(lifted) < 1e-6)
            .expect("the arc's segment, lifted");
        let pixel = |q: DVec3| scene.clip_from_world.project_point3(q).truncate();
        let q = DVec3::from(drawn.p0.map(f64::from));
        assert!((pixel(q) - pixel(p)).length() < 1e-6);
    }

    /// Points on the sphere's outline, seen from the scene's eye, project inside the octagon.
    #[test]
    fn the_sphere_octagon_holds_its_outline_in_perspective_and_orthographic_views() {
        for ortho in [false, true] {
            let mut params = Params::default();
            if ortho {
                params.camera.projection = crate::scene::Projection::Orthographic { fov_deg: 27.0 };
            }
            params.camera.distance = 2.5;
            let scene = build_scene(&params, 4.0 / 3.0);
            let fan = sphere_fan(&scene);
            let to_screen = |p: DVec3| scene.clip_from_world.project_point3(p).truncate();
            let corners: Vec<_> = std::iter::once(&fan[0])
                .chain(fan.iter().skip(1).step_by(3))
                .chain(std::iter::once(&fan[fan.len() - 1]))
                .map(|c| to_screen(DVec3::from(c.position.map(f64::from))))
                .collect();
            assert_eq!(corners.len(), SPHERE_OCTAGON);
            // Signed distances from the edges, in NDC (a pixel of a 1600-wide view is 1.25e-3):
            // all of one sign inside the octagon, whichever way round it winds.
            let inside = |p: glam::DVec2| {
                let sides: Vec<f64> = (0..SPHERE_OCTAGON)
                    .map(|i| {
                        let (a, b) = (corners[i], corners[(i + 1) % SPHERE_OCTAGON]);
                        (b - a).perp_dot(p - a) / (b - a).length()
                    })
                    .collect();
                sides.iter().all(|&d| d >= -1e-5) || sides.iter().all(|&d| d <= 1e-5)
            };
            // The outline: for each direction on the screen, the point where a ray from the
            // eye (or along the view, orthographic) grazes the sphere.
            let eye = params.camera.eye();
            let toward_eye = if ortho {
                params.camera.eye_direction()
            } else {
                eye.normalize()
            };
            let u = crate::scene::geometry::any_perpendicular(toward_eye);
            let v = toward_eye.cross(u);
            let d = eye.length();
            let (along, radius) = if ortho {
                (0.0, 1.0)
            } else {
                (1.0 / d, (1.0 - 1.0 / (d * d)).sqrt())
            };
            let mut reach: f64 = 0.0;
            for k in 0..360 {
                let angle = f64::from(k).to_radians();
                let grazed = toward_eye * along + (u * angle.cos() + v * angle.sin()) * radius;
                assert!((grazed.length() - 1.0).abs() < 1e-9);
                if !ortho {
                    assert!(grazed.dot(eye - grazed).abs() < 1e-9, "a tangent");
                }
                assert!(inside(to_screen(grazed)), "ortho {ortho}, {k}°");
                reach = reach.max(to_screen(grazed).length());
            }
            assert!(reach > 0.1, "the outline is on the screen: {reach}");
        }
    }
}
