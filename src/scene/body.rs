//! The `body` element: a solid model fixed to the rotated frame (an aircraft or the
//! lecture's gripper), its vertices R times the model's, so that the picture says what the
//! frame's axes mean for a thing that turns. Built in code: a few dozen flat triangles.
//!
//! The models, in their own frame (x, y, z become n, o, a under R), about the origin:
//! - aircraft: a robot's body axes (x forward, y left, z up, as ROS's REP 103 has them, in
//!   these z-up figures): nose along x, left wing along y, the fin up along z; ZYX φ, θ, ψ
//!   are its yaw, pitch and roll, a negative θ raising the nose;
//! - gripper: the lecture's hand, the approach a (z) between the two fingers, which point
//!   along it and slide along o (y); n = o × a.

use super::palette::{self, Theme};
use super::{Element, Rgba};
use glam::{DMat3, DVec3};

/// Which model the `body` element shows.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, strum::VariantArray, strum::IntoStaticStr,
)]
#[strum(serialize_all = "kebab-case")]
pub enum BodyModel {
    #[default]
    Aircraft,
    Gripper,
}

impl BodyModel {
    /// Every model, in the order the panel lists them.
    pub const ALL: &'static [BodyModel] = <BodyModel as strum::VariantArray>::VARIANTS;

    /// The name on the command line, in scene files and lessons.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The named point at its front, for `--annotations`: the aircraft's nose, the
    /// gripper's tip (between the fingertips, on a).
    pub fn point_name(self) -> &'static str {
        match self {
            BodyModel::Aircraft => "nose",
            BodyModel::Gripper => "tip",
        }
    }

    /// That point in the model's frame (before R), in world units.
    pub fn point(self) -> DVec3 {
        match self {
            // Just inside the nose cone's tip, so that its pixel is the body's.
            BodyModel::Aircraft => DVec3::X * (NOSE * 0.93) * BODY_SCALE,
            BodyModel::Gripper => DVec3::Z * FINGER_END * BODY_SCALE,
        }
    }

    /// The legend's lines for it: which axis is which.
    pub fn legend(self) -> &'static [&'static str] {
        match self {
            BodyModel::Aircraft => &[
                "aircraft: nose along n (x), left wing along o (y), fin along a (z)",
                "ZYX φ, θ, ψ: yaw, pitch, roll; here θ < 0 raises the nose",
                "aerospace books put z down and the right wing on y: there θ > 0 does",
            ],
            BodyModel::Gripper => {
                &["gripper: fingers along the approach a, sliding along o, n = o × a"]
            }
        }
    }
}

impl std::fmt::Display for BodyModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for BodyModel {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        BodyModel::ALL
            .iter()
            .copied()
            .find(|m| m.name() == s.trim())
            .ok_or_else(|| {
                format!(
                    "unknown body '{}' (known: {})",
                    crate::shown::shown_text(s.trim()),
                    BodyModel::ALL
                        .iter()
                        .map(|m| m.name())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            })
    }
}

/// One flat triangle of a solid, in world space, its normal pointing out of the solid
/// (its points counter-clockwise seen from outside).
#[derive(Clone, Debug, PartialEq)]
pub struct Facet {
    pub points: [DVec3; 3],
    pub normal: DVec3,
    pub color: Rgba,
    pub element: Element,
}

impl Facet {
    pub fn centroid(&self) -> DVec3 {
        (self.points[0] + self.points[1] + self.points[2]) / 3.0
    }
}

/// A flat convex face of a solid: the triangles of one quad or fan joined, for the vector
/// figures (no seam between them there).
#[derive(Clone, Debug, PartialEq)]
pub struct Face {
    pub points: Vec<DVec3>,
    pub normal: DVec3,
    pub color: Rgba,
    pub element: Element,
}

impl Face {
    pub fn centroid(&self) -> DVec3 {
        self.points.iter().copied().sum::<DVec3>() / self.points.len().max(1) as f64
    }
}

/// `facets` with each run of triangles that fan out from one point in one plane, in one
/// colour (a quad's two, a cap's fan), joined into one face.
pub fn faces(facets: &[Facet]) -> Vec<Face> {
    let mut out: Vec<Face> = Vec::new();
    for facet in facets {
        let [a, b, c] = facet.points;
        if let Some(face) = out.last_mut() {
            let same_plane =
                face.normal.dot(facet.normal) > 1.0 - 1e-9 && face.color == facet.color;
            let fans_on = face.points[0] == a && face.points.last() == Some(&b);
            if same_plane && fans_on {
                face.points.push(c);
                continue;
            }
        }
        out.push(Face {
            points: vec![a, b, c],
            normal: facet.normal,
            color: facet.color,
            element: facet.element,
        });
    }
    out
}

/// The model's size: a unit of the model is this much of the world, so the aircraft's
/// half span and the gripper's reach stay well inside the unit sphere, clear of Q and the
/// path on it.
pub const BODY_SCALE: f64 = 0.62;

/// Where the aircraft's nose ends (model units).
const NOSE: f64 = 1.0;
/// Where the gripper's fingers end (model units), along a.
const FINGER_END: f64 = 0.95;

/// The shading a body's colour gets, as the GPU's mesh shader lights it (`mesh.wgsl`): an
/// ambient 0.35, a key light from above the eye and a headlight.
pub fn lit(color: Rgba, normal: DVec3, toward_eye: DVec3) -> Rgba {
    let key = (toward_eye + DVec3::new(0.0, 0.0, 0.8)).normalize_or_zero();
    let diffuse = 0.55 * normal.dot(key).max(0.0) + 0.25 * normal.dot(toward_eye).max(0.0);
    let shade = (0.35 + diffuse) as f32;
    [
        color[0] * shade,
        color[1] * shade,
        color[2] * shade,
        color[3],
    ]
}

/// The model's facets in its own frame (world units, before R).
pub fn model(kind: BodyModel, theme: &Theme) -> Vec<Facet> {
    let mut m = Mesh::default();
    let neutral = body_color(theme);
    match kind {
        BodyModel::Aircraft => aircraft(&mut m, theme, neutral),
        BodyModel::Gripper => gripper(&mut m, theme, neutral),
    }
    m.facets
        .into_iter()
        .map(|f| Facet {
            points: f.points.map(|p| p * BODY_SCALE),
            ..f
        })
        .collect()
}

/// The model carried by `r`: every vertex and normal R times the model's.
pub fn carried(kind: BodyModel, r: DMat3, theme: &Theme) -> Vec<Facet> {
    model(kind, theme)
        .into_iter()
        .map(|f| Facet {
            points: f.points.map(|p| r * p),
            normal: r * f.normal,
            ..f
        })
        .collect()
}

/// A light slate that reads against white and dark backgrounds, under the sphere.
fn body_color(theme: &Theme) -> Rgba {
    let c = theme.hue(0xB7C1CC);
    [c[0], c[1], c[2], 1.0]
}

/// The body's outline: the ink's tone (light on the dark background), a little see-through,
/// yet opaque enough to cover the steps of faces drawn with one sample a pixel.
pub fn outline_color(theme: &Theme) -> Rgba {
    let c = theme.ink;
    [c[0], c[1], c[2], 0.8]
}

/// `hex` mixed halfway to the body's neutral: a part in an axis's colour, paler than the
/// axis, so the axis's own arrow still stands out.
fn tinted(theme: &Theme, hex: u32, neutral: Rgba) -> Rgba {
    let c = theme.hue(hex);
    let mix = |i: usize| c[i] * 0.55 + neutral[i] * 0.45;
    [mix(0), mix(1), mix(2), 1.0]
}

fn aircraft(m: &mut Mesh, theme: &Theme, neutral: Rgba) {
    let nose = tinted(theme, palette::X, neutral);
    let left = tinted(theme, palette::Y, neutral);
    // The fuselage: an octagonal tube along x, a cone to the nose, a flat tail end.
    let ring = |x: f64, r: f64| -> Vec<DVec3> {
        (0..8)
            .map(|i| {
                let a = std::f64::consts::TAU * (i as f64 + 0.5) / 8.0;
                DVec3::new(x, r * a.cos(), r * a.sin())
            })
            .collect()
    };
    let (tail, front) = (ring(-0.85, 0.07), ring(0.55, 0.11));
    for i in 0..8 {
        let j = (i + 1) % 8;
        m.quad([tail[i], tail[j], front[j], front[i]], neutral);
        m.tri([front[i], front[j], DVec3::X * NOSE], nose);
    }
    m.fan(&tail.iter().rev().copied().collect::<Vec<_>>(), neutral);
    // The wings, swept back, thin slabs at the fuselage's middle; the left one (+y) in
    // o's colour.
    let wing = |side: f64| {
        [
            DVec3::new(0.22, 0.0, 0.0),
            DVec3::new(-0.12, side * 0.9, 0.0),
            DVec3::new(-0.3, side * 0.9, 0.0),
            DVec3::new(-0.28, 0.0, 0.0),
        ]
    };
    m.slab(&wing(1.0), DVec3::Z * 0.035, left);
    m.slab(&wing(-1.0), DVec3::Z * 0.035, neutral);
    // The tailplane, and the fin standing up along z.
    let tailplane = |side: f64| {
        [
            DVec3::new(-0.62, 0.0, 0.0),
            DVec3::new(-0.8, side * 0.33, 0.0),
            DVec3::new(-0.9, side * 0.33, 0.0),
            DVec3::new(-0.86, 0.0, 0.0),
        ]
    };
    m.slab(&tailplane(1.0), DVec3::Z * 0.025, left);
    m.slab(&tailplane(-1.0), DVec3::Z * 0.025, neutral);
    m.slab(
        &[
            DVec3::new(-0.58, 0.0, 0.05),
            DVec3::new(-0.84, 0.0, 0.36),
            DVec3::new(-0.93, 0.0, 0.36),
            DVec3::new(-0.86, 0.0, 0.05),
        ],
        DVec3::Y * 0.025,
        neutral,
    );
}

fn gripper(m: &mut Mesh, theme: &Theme, neutral: Rgba) {
    let fingers = tinted(theme, palette::Z, neutral);
    // The wrist along −a, the palm across o, two fingers along a sliding along o.
    m.cuboid(
        DVec3::new(-0.13, -0.13, -0.55),
        DVec3::new(0.13, 0.13, -0.1),
        neutral,
    );
    m.cuboid(
        DVec3::new(-0.16, -0.5, -0.1),
        DVec3::new(0.16, 0.5, 0.08),
        neutral,
    );
    for side in [-1.0, 1.0] {
        let (inner, outer): (f64, f64) = (0.26 * side, 0.4 * side);
        m.cuboid(
            DVec3::new(-0.12, inner.min(outer), 0.08),
            DVec3::new(0.12, inner.max(outer), FINGER_END),
            fingers,
        );
    }
}

/// Facets gathered in the model's frame, each normal from its winding.
#[derive(Default)]
struct Mesh {
    facets: Vec<Facet>,
}

impl Mesh {
    /// A triangle, counter-clockwise seen from outside.
    fn tri(&mut self, points: [DVec3; 3], color: Rgba) {
        let normal = (points[1] - points[0])
            .cross(points[2] - points[0])
            .normalize_or_zero();
        self.facets.push(Facet {
            points,
            normal,
            color,
            element: Element::Body,
        });
    }

    fn quad(&mut self, [a, b, c, d]: [DVec3; 4], color: Rgba) {
        self.tri([a, b, c], color);
        self.tri([a, c, d], color);
    }

    /// A convex polygon, counter-clockwise seen from outside, as a fan.
    fn fan(&mut self, points: &[DVec3], color: Rgba) {
        for i in 1..points.len().saturating_sub(1) {
            self.tri([points[0], points[i], points[i + 1]], color);
        }
    }

    /// A convex polygon thickened by `thickness` (half each way along it): its two faces
    /// and the sides between them, each facing out.
    fn slab(&mut self, outline: &[DVec3], thickness: DVec3, color: Rgba) {
        let n = outline.len();
        let centre = outline.iter().copied().sum::<DVec3>() / n as f64;
        let (top, bottom): (Vec<DVec3>, Vec<DVec3>) = outline
            .iter()
            .map(|p| (*p + thickness / 2.0, *p - thickness / 2.0))
            .unzip();
        let winding = (outline[1] - outline[0]).cross(outline[2] - outline[0]);
        let (up, down) = if winding.dot(thickness) > 0.0 {
            (
                top.clone(),
                bottom.iter().rev().copied().collect::<Vec<_>>(),
            )
        } else {
            (top.iter().rev().copied().collect(), bottom.clone())
        };
        self.fan(&up, color);
        self.fan(&down, color);
        for i in 0..n {
            let j = (i + 1) % n;
            self.outward_quad([bottom[i], bottom[j], top[j], top[i]], centre, color);
        }
    }

    /// A box between two corners.
    fn cuboid(&mut self, lo: DVec3, hi: DVec3, color: Rgba) {
        let corner = |i: usize| {
            DVec3::new(
                if i & 1 == 0 { lo.x } else { hi.x },
                if i & 2 == 0 { lo.y } else { hi.y },
                if i & 4 == 0 { lo.z } else { hi.z },
            )
        };
        let centre = (lo + hi) / 2.0;
        for face in [
            [0, 2, 6, 4],
            [1, 5, 7, 3],
            [0, 4, 5, 1],
            [2, 3, 7, 6],
            [0, 1, 3, 2],
            [4, 6, 7, 5],
        ] {
            self.outward_quad(face.map(corner), centre, color);
        }
    }

    /// A planar quad, wound to face away from `inside`.
    fn outward_quad(&mut self, mut q: [DVec3; 4], inside: DVec3, color: Rgba) {
        let normal = (q[1] - q[0]).cross(q[2] - q[0]);
        if normal.dot(q[0] - inside) < 0.0 {
            q.reverse();
        }
        self.quad(q, color);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each model is closed solids wound outward: the area-weighted normals sum to zero
    /// and the volume the divergence theorem gives is positive (and each piece's too,
    /// since a piece wound inward would subtract).
    #[test]
    fn the_models_are_closed_and_face_outward() {
        let theme = Theme::light(false);
        for &kind in BodyModel::ALL {
            let facets = model(kind, &theme);
            assert!(
                (20..200).contains(&facets.len()),
                "{kind}: {}",
                facets.len()
            );
            let mut sum = DVec3::ZERO;
            let mut volume = 0.0;
            for f in &facets {
                let [a, b, c] = f.points;
                let doubled = (b - a).cross(c - a);
                assert!(doubled.length() > 1e-9, "{kind}: a degenerate triangle");
                assert!((doubled.normalize() - f.normal).length() < 1e-9);
                sum += doubled;
                volume += a.dot(b.cross(c)) / 6.0;
            }
            assert!(sum.length() < 1e-9, "{kind}: open, {sum}");
            assert!(volume > 0.0, "{kind}: wound inward, {volume}");
        }
    }

    #[test]
    fn the_axes_mean_what_the_lecture_says() {
        let theme = Theme::light(false);
        let extent = |kind, axis: DVec3| {
            model(kind, &theme)
                .iter()
                .flat_map(|f| f.points)
                .map(|p| p.dot(axis))
                .fold(f64::NEG_INFINITY, f64::max)
        };
        // The aircraft: nose farthest along x, wings along ±y, the fin up along z.
        let nose = extent(BodyModel::Aircraft, DVec3::X);
        assert!((nose - NOSE * BODY_SCALE).abs() < 1e-12);
        assert!(extent(BodyModel::Aircraft, DVec3::Y) > 0.5);
        assert!(
            extent(BodyModel::Aircraft, DVec3::Z) > 3.0 * extent(BodyModel::Aircraft, -DVec3::Z)
        );
        assert!(BodyModel::Aircraft.point().normalize().dot(DVec3::X) > 1.0 - 1e-12);
        // The gripper: fingers along a to its tip, spread along o, thin along n.
        let tip = extent(BodyModel::Gripper, DVec3::Z);
        assert!((tip - BodyModel::Gripper.point().z).abs() < 1e-12);
        assert!(extent(BodyModel::Gripper, DVec3::Y) > 1.5 * extent(BodyModel::Gripper, DVec3::X));
        assert_eq!("gripper".parse::<BodyModel>(), Ok(BodyModel::Gripper));
        assert_eq!(
            "boat".parse::<BodyModel>().unwrap_err(),
            "unknown body 'boat' (known: aircraft, gripper)"
        );
    }

    #[test]
    fn quads_and_fans_become_one_face_each() {
        let theme = Theme::light(false);
        let facets = model(BodyModel::Gripper, &theme);
        // Four boxes of six faces.
        assert_eq!(faces(&facets).len(), 24);
        assert!(faces(&facets).iter().all(|f| f.points.len() == 4));
    }
}
