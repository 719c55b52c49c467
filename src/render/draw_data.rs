//! The scene as the GPU takes it: segment instances for lines and markers, triangles for the
//! arrowheads, the octagon the sphere is drawn on, and the uniforms. Pure, so tested without a GPU.

use crate::scene::{Cone, MARKER_LIFT, Scene};
use bytemuck::{Pod, Zeroable};
use glam::{DMat4, DVec3};

/// One segment of a thick line (or a round marker, when `p0 == p1`); see `lines.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct SegmentInstance {
    pub p0: [f32; 3],
    pub p1: [f32; 3],
    pub color: [f32; 4],
    /// Half width (pixels), dash length (world, 0 = solid), distance along the line at p0,
    /// world length of the segment.
    pub style: [f32; 4],
    /// 1 where the segment ends its polyline (a round cap), 0 where the next one goes on.
    pub caps: [f32; 2],
    /// The polyline's point before `p0` and after `p1` (`p0` and `p1` themselves at its
    /// ends): where it goes on, the quads of two segments meet on the line that halves
    /// their bend, so that neither a gap nor an overlap is left between them.
    pub before: [f32; 3],
    pub after: [f32; 3],
}

/// A corner of the octagon the sphere is drawn on, and the centre of the circle it lies
/// around; see `sphere.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct SphereCorner {
    pub position: [f32; 3],
    pub centre: [f32; 3],
}

/// A vertex of a lit mesh; see `mesh.wgsl`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub color: [f32; 4],
}

/// The uniforms every shader reads.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct Globals {
    pub clip_from_world: [[f32; 4]; 4],
    pub eye: [f32; 4],
    pub sphere_color: [f32; 4],
    /// Width and height in pixels, pixels per point, unused.
    pub viewport: [f32; 4],
    /// Where the view starts in its framebuffer (pixels), unused, unused.
    pub origin: [f32; 4],
    /// The inverse of `clip_from_world`: a pixel's ray, for lines that lie on the sphere.
    pub world_from_clip: [[f32; 4]; 4],
}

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

/// Segments for every polyline, then the arrowheads' outlines, then every marker (an outline
/// in the background colour under each, so points read on top of lines).
pub fn segments(scene: &Scene, pixels_per_point: f32) -> Vec<SegmentInstance> {
    let mut out = Vec::new();
    for line in &scene.lines {
        let half_width = line.width * pixels_per_point / 2.0;
        let dash = line.dash.unwrap_or(0.0);
        let mut along = 0.0f32;
        let last = line.points.len().saturating_sub(2);
        for (i, pair) in line.points.windows(2).enumerate() {
            let length = (pair[1] - pair[0]).length() as f32;
            // Dashes end square at every segment, so every segment is capped in a dashed line.
            let capped = |end: bool| f32::from(u8::from(end || dash > 0.0));
            let before = if i > 0 { line.points[i - 1] } else { pair[0] };
            let after = line.points.get(i + 2).copied().unwrap_or(pair[1]);
            out.push(SegmentInstance {
                p0: f32x3(pair[0]),
                p1: f32x3(pair[1]),
                color: line.color,
                style: [half_width, dash, along, length],
                caps: [capped(i == 0), capped(i == last)],
                before: f32x3(before),
                after: f32x3(after),
            });
            along += length;
        }
    }
    out.extend(cone_outlines(scene));
    let outline = scene.halo_color();
    for marker in &scene.markers {
        let toward_eye = (scene.eye - marker.position).normalize_or_zero();
        let p = f32x3(marker.position + toward_eye * MARKER_LIFT);
        for (color, radius) in [
            (outline, marker.radius + 1.5),
            (marker.color, marker.radius),
        ] {
            out.push(SegmentInstance {
                p0: p,
                p1: p,
                color,
                style: [radius * pixels_per_point, 0.0, 0.0, 0.0],
                caps: [1.0, 1.0],
                before: p,
                after: p,
            });
        }
    }
    // Farthest first: where two lines cross, the nearer one's anti-aliased fringe then
    // blends over the farther one, rather than its depth cutting a notch into it. (The sort
    // is stable: a marker stays over its own outline.)
    let eye = f32x3(scene.eye);
    out.sort_by(|a, b| squared_distance(b, eye).total_cmp(&squared_distance(a, eye)));
    out
}

/// The squared distance from `eye` to the middle of `segment`.
fn squared_distance(segment: &SegmentInstance, eye: [f32; 3]) -> f32 {
    (0..3)
        .map(|i| ((segment.p0[i] + segment.p1[i]) / 2.0 - eye[i]).powi(2))
        .sum()
}

/// The sides of an arrowhead's mesh.
const CONE_SIDES: usize = 24;

/// An arrowhead's axis (base to apex), height, and the directions from its base's centre to
/// its rim's points, shared by its mesh and its outline; none for a cone of no height.
fn cone_rim(cone: &Cone) -> Option<(DVec3, f64, [DVec3; CONE_SIDES])> {
    let axis = (cone.apex - cone.base).try_normalize()?;
    let u = crate::scene::geometry::any_perpendicular(axis);
    let v = axis.cross(u);
    let rim = std::array::from_fn(|i| {
        let a = std::f64::consts::TAU * i as f64 / CONE_SIDES as f64;
        u * a.cos() + v * a.sin()
    });
    Some((axis, (cone.apex - cone.base).length(), rim))
}

/// Triangles of every arrowhead: the side, smooth-shaded, and the base disc.
pub fn cone_triangles(scene: &Scene) -> Vec<MeshVertex> {
    let mut out = Vec::with_capacity(scene.cones.len() * CONE_SIDES * 6);
    for cone in &scene.cones {
        let Some((axis, height, rims)) = cone_rim(cone) else {
            continue;
        };
        let rim = |i: usize| rims[i % CONE_SIDES];
        let vertex = |p: DVec3, n: DVec3| MeshVertex {
            position: f32x3(p),
            normal: f32x3(n),
            color: cone.color,
        };
        for i in 0..CONE_SIDES {
            let (r0, r1) = (rim(i), rim(i + 1));
            let side_normal = |r: DVec3| (r * height + axis * cone.radius).normalize();
            let apex_normal = side_normal((r0 + r1).normalize());
            out.push(vertex(cone.base + r0 * cone.radius, side_normal(r0)));
            out.push(vertex(cone.base + r1 * cone.radius, side_normal(r1)));
            out.push(vertex(cone.apex, apex_normal));
            out.push(vertex(cone.base, -axis));
            out.push(vertex(cone.base + r1 * cone.radius, -axis));
            out.push(vertex(cone.base + r0 * cone.radius, -axis));
        }
    }
    out
}

/// A line along each arrowhead's silhouette, so that its edge is anti-aliased by its own
/// coverage without multisampling (half a pixel either side of the edge: the outer half
/// blends the cone into what is behind it). A cone is convex, so its outline on screen is the
/// convex hull of its apex and its rim's points as projected; each hull corner is one of
/// those points, so the hull is drawn between them in the world, lifted toward the eye so
/// that the cone's own surface does not hide it.
fn cone_outlines(scene: &Scene) -> Vec<SegmentInstance> {
    let mut out = Vec::new();
    for cone in &scene.cones {
        let Some((_, _, rim)) = cone_rim(cone) else {
            continue;
        };
        let mut points: Vec<DVec3> = rim.iter().map(|r| cone.base + *r * cone.radius).collect();
        points.push(cone.apex);
        let projected: Option<Vec<glam::DVec2>> = points
            .iter()
            .map(|p| {
                let clip = scene.clip_from_world * p.extend(1.0);
                (clip.w > 1e-9).then(|| clip.truncate().truncate() / clip.w)
            })
            .collect();
        let Some(projected) = projected else {
            continue;
        };
        let hull = convex_hull(&projected);
        let color = [
            cone.color[0] * 0.8,
            cone.color[1] * 0.8,
            cone.color[2] * 0.8,
            cone.color[3],
        ];
        let lifted = |i: usize| {
            let p = points[i];
            f32x3(p + (scene.eye - p).normalize_or_zero() * OUTLINE_LIFT)
        };
        // One closed line: at a corner that turns by a right angle or less (the rim's) the
        // two sides join, each ending on the line that halves the turn; at a sharper one (the
        // tip) each side ends in a round cap.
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
        for k in 0..n {
            out.push(SegmentInstance {
                p0: lifted(at(k)),
                p1: lifted(at(k + 1)),
                color,
                style: [0.5, 0.0, 0.0, 0.0],
                caps: [capped(k), capped(k + 1)],
                before: lifted(at(k + n - 1)),
                after: lifted(at(k + 2)),
            });
        }
    }
    out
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
    let orthographic = scene.clip_from_world.row(3).truncate().length() < 1e-12;
    let (toward_eye, centre, radius) = if orthographic {
        // Clip z grows away from the eye.
        let away_from_eye = scene.clip_from_world.inverse().col(2).truncate();
        (-away_from_eye.normalize(), DVec3::ZERO, 1.0)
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
        let segs = segments(&scene, 2.0);
        let total: usize = scene.lines.iter().map(|l| l.points.len() - 1).sum();
        let outlines = cone_outlines(&scene).len();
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
        let markers: Vec<_> = segs.iter().filter(|m| m.p0 == m.p1).collect();
        assert_eq!(markers.len(), 2 * scene.markers.len());
        assert!(markers.iter().all(|m| m.caps == [1.0, 1.0]));
        // Each marker over its own outline (the sort is stable), all drawn farthest first.
        for pair in markers.chunks(2) {
            assert!(pair[0].style[0] > pair[1].style[0], "outline, then marker");
        }
        let eye = f32x3(scene.eye);
        assert!(
            segs.windows(2)
                .all(|w| squared_distance(&w[0], eye) >= squared_distance(&w[1], eye))
        );
    }

    #[test]
    fn cones_point_from_base_to_apex() {
        let scene = build_scene(&Params::default(), 1.0);
        let tris = cone_triangles(&scene);
        assert_eq!(tris.len(), scene.cones.len() * 24 * 6);
        let apex = scene.cones[0].apex.as_vec3();
        assert!(
            tris.iter()
                .take(144)
                .any(|v| glam::Vec3::from(v.position) == apex)
        );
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
        scene.cones.truncate(1);
        let cone = scene.cones[0].clone();
        let side = cone_outlines(&scene);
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
        let end_on = cone_outlines(&scene);
        assert_eq!(end_on.len(), CONE_SIDES, "end on: the whole rim");
        assert!(!touches_apex(&end_on));
        assert!(
            end_on.iter().all(|s| s.caps == [0.0, 0.0]),
            "a rim joined all round"
        );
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
