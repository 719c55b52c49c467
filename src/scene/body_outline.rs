//! The body's outline as the eye sees it: its silhouette, its creases (box edges, a wing's
//! rim) and the borders between its colours, each edge kept only where no nearer face of
//! the body hides it. Drawn as thin lines, it gives the solid a crisp, anti-aliased edge in
//! every format (a software rasteriser draws the faces with one sample a pixel, so their own
//! edges step), and it tells the label placement where the body lies.

use super::body::Facet;
use glam::DVec3;
use std::collections::HashMap;

/// Two faces that meet at more than this angle (degrees) meet at a crease the outline
/// draws: a box's edges and a wing's rim, not the 45° between the fuselage's eight sides.
const CREASE_DEG: f64 = 50.0;
/// Points along each edge at which its visibility is tested.
const SAMPLES: usize = 16;

/// The visible runs of the outline's edges of `facets` (closed solids, wound outward), seen
/// from where `toward_eye` points at each point: each run a straight piece of one edge.
pub fn outline(facets: &[Facet], toward_eye: impl Fn(DVec3) -> DVec3) -> Vec<[DVec3; 2]> {
    let facing: Vec<bool> = facets
        .iter()
        .map(|f| f.normal.dot(toward_eye(f.centroid())) > 0.0)
        .collect();
    let mut runs = Vec::new();
    for (ends, sharing) in edges(facets) {
        let drawn = match sharing.as_slice() {
            [only] => facing[*only],
            [a, b] => {
                let (fa, fb) = (&facets[*a], &facets[*b]);
                let silhouette = facing[*a] != facing[*b];
                let front = facing[*a] && facing[*b];
                let crease = fa.normal.dot(fb.normal) < CREASE_DEG.to_radians().cos();
                silhouette || (front && (crease || fa.color != fb.color))
            }
            _ => false,
        };
        if drawn {
            runs.extend(visible_runs(ends, facets, &facing, &toward_eye));
        }
    }
    runs
}

/// An edge's two ends, rounded, in order: the same for both facets that share it.
type EdgeKey = ([i64; 3], [i64; 3]);
/// An edge and the facets that share it.
type SharedEdge = ([DVec3; 2], Vec<usize>);

/// Every edge of `facets` with the facets that share it.
fn edges(facets: &[Facet]) -> Vec<SharedEdge> {
    let key = |p: DVec3| (p * 1e7).round().as_i64vec3().to_array();
    let mut by_ends: HashMap<EdgeKey, SharedEdge> = HashMap::new();
    let mut order = Vec::new();
    for (i, facet) in facets.iter().enumerate() {
        for k in 0..3 {
            let (p, q) = (facet.points[k], facet.points[(k + 1) % 3]);
            let (kp, kq) = (key(p), key(q));
            let id = if kp <= kq { (kp, kq) } else { (kq, kp) };
            by_ends
                .entry(id)
                .or_insert_with(|| {
                    order.push(id);
                    ([p, q], Vec::new())
                })
                .1
                .push(i);
        }
    }
    order
        .into_iter()
        .filter_map(|id| by_ends.remove(&id))
        .collect()
}

/// The pieces of the edge `ends` that no front face of the body hides.
fn visible_runs(
    [p, q]: [DVec3; 2],
    facets: &[Facet],
    facing: &[bool],
    toward_eye: &impl Fn(DVec3) -> DVec3,
) -> Vec<[DVec3; 2]> {
    let seen: Vec<bool> = (0..SAMPLES)
        .map(|i| {
            let at = p.lerp(q, (i as f64 + 0.5) / SAMPLES as f64);
            let eye = toward_eye(at);
            !facets
                .iter()
                .zip(facing)
                .any(|(f, &front)| front && hides(f, at, eye))
        })
        .collect();
    let mut runs = Vec::new();
    let mut start = None;
    for (i, &visible) in seen.iter().chain([&false]).enumerate() {
        match (visible, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                let t = |k: usize| k as f64 / SAMPLES as f64;
                runs.push([p.lerp(q, t(s)), p.lerp(q, t(i))]);
                start = None;
            }
            _ => {}
        }
    }
    runs
}

/// Whether `facet` lies between `point` and the eye, along `toward_eye` (Möller–Trumbore):
/// a hit farther than a hair from the point, so the faces at the edge itself do not count.
fn hides(facet: &Facet, point: DVec3, toward_eye: DVec3) -> bool {
    let [a, b, c] = facet.points;
    let (e1, e2) = (b - a, c - a);
    let h = toward_eye.cross(e2);
    let det = e1.dot(h);
    if det.abs() < 1e-12 {
        return false;
    }
    let s = point - a;
    let u = s.dot(h) / det;
    if !(0.0..=1.0).contains(&u) {
        return false;
    }
    let qv = s.cross(e1);
    let v = toward_eye.dot(qv) / det;
    if v < 0.0 || u + v > 1.0 {
        return false;
    }
    e2.dot(qv) / det > 1e-6
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::BodyModel;
    use crate::scene::body::model;
    use crate::scene::palette::Theme;

    #[test]
    fn a_box_seen_from_a_corner_shows_its_six_outline_edges_and_three_inner_ones() {
        // The gripper's wrist alone: a box. From along (1, 1, 1) three faces show; their
        // outline is a hexagon (6 edges) and the three edges where they meet (creases).
        let facets: Vec<Facet> = model(BodyModel::Gripper, &Theme::light(false))
            .into_iter()
            .take(12)
            .collect();
        let runs = outline(&facets, |_| DVec3::ONE.normalize());
        let length: f64 = runs.iter().map(|[a, b]| a.distance(*b)).sum();
        let edges: f64 = {
            // 0.26 × 0.26 × 0.45 in model units, scaled.
            let s = crate::scene::body::BODY_SCALE;
            let (x, y, z) = (0.26 * s, 0.26 * s, 0.45 * s);
            2.0 * (x + y + z) + (x + y + z)
        };
        assert!((length - edges).abs() < 1e-9, "{length} against {edges}");
        // Seen from behind the other way, the far edges take their place: the same length.
        let back = outline(&facets, |_| -DVec3::ONE.normalize());
        let back_length: f64 = back.iter().map(|[a, b]| a.distance(*b)).sum();
        assert!((back_length - edges).abs() < 1e-9);
    }

    #[test]
    fn an_edge_behind_a_nearer_face_is_not_drawn() {
        // The aircraft seen from below (−z, away from its fin): the edges on its back lie
        // behind the wings and the fuselage and are left out.
        let facets = model(BodyModel::Aircraft, &Theme::light(false));
        let from_below = |_| -DVec3::Z;
        let runs = outline(&facets, from_below);
        assert!(!runs.is_empty());
        for [a, b] in &runs {
            let mid = (*a + *b) / 2.0;
            let hidden = facets
                .iter()
                .filter(|f| f.normal.dot(-DVec3::Z) > 0.0)
                .any(|f| hides(f, mid, -DVec3::Z));
            assert!(!hidden, "{mid} is hidden yet drawn");
        }
    }
}
