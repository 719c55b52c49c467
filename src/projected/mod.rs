//! The figure as a flat picture: `Scene` + camera → 2D primitives in image coordinates
//! (pixels, x right, y down, from the top-left corner), in painting order, each line split
//! where it passes behind the sphere. Pure (no GPU): the SVG, PDF and TikZ writers are thin
//! back ends over it, and the annotations take their points from it.
//!
//! Painting order, which stands in for the GPU's depth test:
//! 1. what the sphere's front surface covers (inside it or behind it), element by element;
//! 2. the translucent sphere, a radial gradient that thickens towards its outline, so what
//!    lies behind it shows through dimmed exactly where the PNG dims it;
//! 3. what is in front, element by element (strokes, then arrowheads, then markers);
//! 4. the labels and captions, each with a halo in the background's colour.

pub mod font;
pub mod layout;
pub mod obstacles;
pub mod placement;
pub mod rect;
pub(crate) mod split;
pub mod symbols;

use crate::scene::camera::pixel_of;
use crate::scene::{Camera, Element, MARKER_LIFT, Rgba, Scene};
use font::FontMetrics;
use glam::DVec3;
use layout::Rect;

/// A point in the image, in pixels.
pub type Point2 = [f64; 2];

/// A dash pattern: dashes and gaps of one length (pixels), starting `offset` pixels into
/// the pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dash {
    pub length: f64,
    pub offset: f64,
}

/// One colour stop of the sphere's radial gradient: `offset` 0 at the centre, 1 at the
/// outline; the colour's alpha is the stop's opacity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GradientStop {
    pub offset: f64,
    pub color: Rgba,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ShapeKind {
    /// An open polyline stroked `width` pixels wide: round caps and joins when solid, butt
    /// caps when dashed (as the PNG cuts its dashes).
    Stroke {
        points: Vec<Point2>,
        width: f64,
        dash: Option<Dash>,
    },
    /// A filled convex polygon: an arrowhead's silhouette.
    Polygon { points: Vec<Point2> },
    /// A filled disc: a marker, or the ring in the background's colour under it.
    Disc { center: Point2, radius: f64 },
    /// The unit sphere: its outline (closed) and a radial gradient about `center`.
    Sphere {
        outline: Vec<Point2>,
        center: Point2,
        radius: f64,
        stops: Vec<GradientStop>,
    },
}

/// A primitive with the element it belongs to and its colour (linear, straight alpha).
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    pub element: Element,
    /// Covered by the sphere's front surface: painted before the sphere.
    pub behind_sphere: bool,
    pub color: Rgba,
    pub kind: ShapeKind,
}

/// A line of text: a label beside its point, or a caption in the corner.
#[derive(Clone, Debug, PartialEq)]
pub struct Text {
    pub text: String,
    /// The element the label belongs to (captions belong to `labels`).
    pub element: Element,
    pub caption: bool,
    /// The box it is laid out in; the text is centred in it (labels) or starts at its left
    /// edge (captions), on `baseline`.
    pub rect: Rect,
    pub baseline: f64,
    /// Font size in pixels.
    pub size: f64,
    pub color: Rgba,
    /// The halo's colour (the background's), with its opacity.
    pub halo: Rgba,
    /// The halo's stroke width in pixels (it reaches half of it beyond the glyphs).
    pub halo_width: f64,
}

impl Text {
    /// Where the text starts, on its baseline.
    pub fn start(&self) -> Point2 {
        if self.caption {
            [self.rect.min[0], self.baseline]
        } else {
            let width = FontMetrics::get().width(&self.text, self.size);
            [self.rect.center()[0] - width / 2.0, self.baseline]
        }
    }
}

/// A named point of the figure (N, Q, k+, …) where it lands in the image.
#[derive(Clone, Debug, PartialEq)]
pub struct ProjectedPoint {
    pub name: &'static str,
    pub world: DVec3,
    pub pixel: Point2,
    /// False when the unit sphere hides the point.
    pub visible: bool,
}

/// A cone (an arrowhead) is its line's colour times this, in linear light, so its faces
/// read as solid.
pub const CONE_SHADE: f32 = 0.85;

/// The figure as 2D primitives in painting order.
#[derive(Clone, Debug, PartialEq)]
pub struct Projected {
    pub width: f64,
    pub height: f64,
    /// Linear RGBA; alpha 0 for a transparent background.
    pub background: Rgba,
    pub shapes: Vec<Shape>,
    pub texts: Vec<Text>,
    pub points: Vec<ProjectedPoint>,
}

/// The elements in the order their shapes are painted within a layer.
const PAINT_ORDER: [Element; 10] = [
    Element::Body,
    Element::Grid,
    Element::Axes,
    Element::Frame,
    Element::Path,
    Element::Spin,
    Element::EulerAxis,
    Element::Pole,
    Element::Q,
    Element::Labels,
];

fn paint_rank(shape: &Shape) -> (u8, usize, u8) {
    let layer = match (shape.element, shape.behind_sphere) {
        (Element::Sphere, _) => 1,
        (_, true) => 0,
        (_, false) => 2,
    };
    let element = PAINT_ORDER
        .iter()
        .position(|e| *e == shape.element)
        .unwrap_or(0);
    let kind = match shape.kind {
        ShapeKind::Stroke { .. } | ShapeKind::Sphere { .. } => 0,
        ShapeKind::Polygon { .. } => 1,
        ShapeKind::Disc { .. } => 2,
    };
    (layer, element, kind)
}

struct Projector<'a> {
    scene: &'a Scene,
    camera: &'a Camera,
    width: f64,
    height: f64,
}

impl Projector<'_> {
    fn pixel(&self, p: DVec3) -> Option<Point2> {
        pixel_of(&self.scene.clip_from_world, p, self.width, self.height)
    }

    /// Whether the sphere's front surface lies between the eye and `p`.
    fn covered(&self, p: DVec3) -> bool {
        self.scene.sphere.is_some() && split::behind_front_surface(self.camera, p)
    }
}

/// Projects `scene` (built for `camera` at this aspect) into an image of `width × height`
/// pixels with `pixels_per_point` pixels per point (`--scale`).
pub fn project(
    scene: &Scene,
    camera: &Camera,
    width: u32,
    height: u32,
    pixels_per_point: f64,
) -> Projected {
    let p = Projector {
        scene,
        camera,
        width: f64::from(width),
        height: f64::from(height),
    };
    let mut shapes = Vec::new();
    body_faces(&p, &mut shapes);
    for line in &scene.lines {
        strokes(&p, line, pixels_per_point, &mut shapes);
    }
    for cone in &scene.cones {
        if let Some(points) = split::cone_silhouette(cone, |q| p.pixel(q)) {
            let middle = (cone.base + cone.apex) / 2.0;
            let shade = CONE_SHADE;
            shapes.push(Shape {
                element: cone.element,
                behind_sphere: p.covered(middle),
                color: [
                    cone.color[0] * shade,
                    cone.color[1] * shade,
                    cone.color[2] * shade,
                    cone.color[3],
                ],
                kind: ShapeKind::Polygon { points },
            });
        }
    }
    let outline = scene.halo_color();
    for marker in &scene.markers {
        let toward_eye = (scene.eye - marker.position).normalize_or_zero();
        let lifted = marker.position + toward_eye * MARKER_LIFT;
        let Some(center) = p.pixel(lifted) else {
            continue;
        };
        let behind_sphere = p.covered(lifted);
        for (color, radius) in [
            (outline, marker.radius + 1.5),
            (marker.color, marker.radius),
        ] {
            shapes.push(Shape {
                element: marker.element,
                behind_sphere,
                color,
                kind: ShapeKind::Disc {
                    center,
                    radius: f64::from(radius) * pixels_per_point,
                },
            });
        }
    }
    if let Some(color) = scene.sphere {
        let sphere = split::sphere_shape(camera, color, |q| p.pixel(q));
        for shape in shapes.iter_mut().filter(|s| s.behind_sphere) {
            split::compensate_for_srgb_blending(shape, &sphere);
        }
        shapes.push(sphere);
    }
    shapes.sort_by_key(paint_rank);
    // Leader lines go over the figure, under the texts.
    let (texts, leaders) = texts(&p, pixels_per_point);
    shapes.extend(leaders);
    let points = named_points(scene, camera, width, height);
    Projected {
        width: p.width,
        height: p.height,
        background: scene.background,
        shapes,
        texts,
        points,
    }
}

/// The body's faces that face the eye, farthest first (its solids are convex, so this
/// painting order hides what each hides of itself), flat-shaded as `mesh.wgsl` lights them.
/// They are painted under every line: the body does not hide the frame, Q, the path or k.
fn body_faces(p: &Projector, out: &mut Vec<Shape>) {
    let scene = p.scene;
    let mut faces: Vec<(f64, Shape)> = crate::scene::body::faces(&scene.facets)
        .iter()
        .filter_map(|facet| {
            let centroid = facet.centroid();
            let toward_eye = scene.toward_eye_from(centroid);
            if facet.normal.dot(toward_eye) <= 0.0 {
                return None;
            }
            let points: Option<Vec<Point2>> = facet.points.iter().map(|q| p.pixel(*q)).collect();
            Some((
                centroid.distance_squared(scene.eye),
                Shape {
                    element: facet.element,
                    behind_sphere: p.covered(centroid),
                    color: crate::scene::body::lit(facet.color, facet.normal, toward_eye),
                    kind: ShapeKind::Polygon { points: points? },
                },
            ))
        })
        .collect();
    faces.sort_by(|a, b| b.0.total_cmp(&a.0));
    out.extend(faces.into_iter().map(|(_, shape)| shape));
}

/// The scene's named points in an image of `width × height` (those behind the eye left out).
pub fn named_points(
    scene: &Scene,
    camera: &Camera,
    width: u32,
    height: u32,
) -> Vec<ProjectedPoint> {
    scene
        .named_points
        .iter()
        .filter_map(|n| {
            Some(ProjectedPoint {
                name: n.name,
                world: n.world,
                pixel: pixel_of(
                    &scene.clip_from_world,
                    n.world,
                    f64::from(width),
                    f64::from(height),
                )?,
                visible: !camera.sphere_hides(n.world),
            })
        })
        .collect()
}

/// A polyline as strokes, split where it passes behind the sphere; a dashed one keeps its
/// pattern running across the splits.
fn strokes(p: &Projector, line: &crate::scene::Polyline, ppp: f64, out: &mut Vec<Shape>) {
    let runs = split::runs(&line.points, |q| p.covered(q));
    let projected: Vec<(bool, Vec<Point2>)> = runs
        .into_iter()
        .filter_map(|(covered, points)| {
            let pixels: Option<Vec<Point2>> = points.iter().map(|q| p.pixel(*q)).collect();
            Some((covered, pixels?))
        })
        .collect();
    let screen_length: f64 = projected.iter().map(|(_, run)| split::length(run)).sum();
    let world_length: f64 = line.points.windows(2).map(|w| (w[1] - w[0]).length()).sum();
    let dash_px = line.dash.and_then(|dash| {
        (world_length > 0.0).then(|| f64::from(dash) * screen_length / world_length)
    });
    let mut along = 0.0;
    for (covered, points) in projected {
        let run_length = split::length(&points);
        out.push(Shape {
            element: line.element,
            behind_sphere: covered,
            color: line.color,
            kind: ShapeKind::Stroke {
                width: f64::from(line.width) * ppp,
                dash: dash_px.map(|length| Dash {
                    length,
                    offset: along,
                }),
                points,
            },
        });
        along += run_length;
    }
}

/// The captions, the legend and the labels where `placement` puts them (as the PNG's label
/// pass puts them), in pixels, with the leader lines of labels set far from their points.
fn texts(p: &Projector, ppp: f64) -> (Vec<Text>, Vec<Shape>) {
    let metrics = FontMetrics::get();
    let halo = p.scene.halo_color();
    let frame = obstacles::Frame2d {
        origin: [0.0, 0.0],
        size: [p.width, p.height],
        units_per_point: ppp,
    };
    let mut texts = Vec::new();
    let mut leaders = Vec::new();
    for placed in placement::place_texts(p.scene, frame) {
        let placement::Look {
            element,
            color,
            alpha,
        } = placed.look(p.scene);
        let caption = placed.is_prose();
        if let Some(ends) = placed.leader {
            leaders.push(Shape {
                element: Element::Labels,
                behind_sphere: false,
                color: [
                    color[0],
                    color[1],
                    color[2],
                    color[3] * placement::LEADER_OPACITY,
                ],
                kind: ShapeKind::Stroke {
                    points: ends.to_vec(),
                    width: placement::LEADER_WIDTH * ppp,
                    dash: None,
                },
            });
        }
        let size = placed.size * ppp;
        texts.push(Text {
            text: placed.text,
            element,
            caption,
            rect: placed.rect,
            baseline: placed.rect.center()[1] + metrics.baseline_below_middle(size),
            size,
            color,
            halo: [
                halo[0],
                halo[1],
                halo[2],
                crate::scene::HALO_OPACITY * alpha,
            ],
            halo_width: 2.0 * layout::HALO_REACH * ppp,
        });
    }
    (texts, leaders)
}

/// The lecture's example at 800×600, for the back ends' tests.
#[cfg(test)]
pub fn lecture_example() -> Projected {
    let params = crate::scene::Params::default();
    let scene = crate::scene::build_scene(&params, 4.0 / 3.0);
    project(&scene, &params.camera, 800, 600, 1.0)
}

#[cfg(test)]
mod tests;
