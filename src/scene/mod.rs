//! The scene: what the user controls (`Params`) turned into primitives in world space (a
//! `Scene`), with no GPU in sight, so that every figure can be checked without one.

pub mod animation;
pub mod animation_frame;
pub mod body;
pub mod body_outline;
pub mod build;
mod builder;
pub mod camera;
pub mod construction;
pub mod describe;
pub mod elements;
pub mod geometry;
pub mod gimbal;
pub mod interpolation_paths;
mod legend;
pub mod order;
pub mod palette;
pub mod params;
pub mod view_choice;

pub use animation_frame::{AnimationFrame, AnimationKind};
pub use body::{BodyModel, Facet};
pub use build::{build_raster_scene, build_scene};
pub use camera::{Camera, Projection};
pub use construction::Construction;
pub use elements::{Element, ElementSet};
pub use params::{Background, Params};

use glam::{DMat4, DVec3};

/// An RGBA colour, linear, straight alpha.
pub type Rgba = [f32; 4];

/// A polyline in world space, drawn with a constant width in pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Polyline {
    pub points: Vec<DVec3>,
    pub color: Rgba,
    /// Width in points (pixels at scale 1).
    pub width: f32,
    /// Dash length in world units (dash and gap alike); `None` draws it solid.
    pub dash: Option<f32>,
    pub element: Element,
}

/// A round marker at a point, drawn with a radius in pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct Marker {
    pub position: DVec3,
    pub color: Rgba,
    /// Radius in points.
    pub radius: f32,
    pub element: Element,
}

/// A solid cone (an arrowhead) from the centre of its base to its apex.
#[derive(Clone, Debug, PartialEq)]
pub struct Cone {
    pub base: DVec3,
    pub apex: DVec3,
    pub radius: f64,
    pub color: Rgba,
    pub element: Element,
}

/// A text label anchored at a world point; the text is set beside the point, away from
/// the centre of the view.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    pub anchor: DVec3,
    pub text: String,
    pub color: Rgba,
    /// Font size in points.
    pub size: f32,
    /// False when the unit sphere hides the anchor from the eye: drawn dimmed.
    pub visible: bool,
    /// Set beside the anchor, off the line from the origin through it (for Q, whose radius
    /// carries the frame's arrow a).
    pub beside_radius: bool,
    pub element: Element,
}

/// A named point of the figure, for `--annotations`.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedPoint {
    pub name: &'static str,
    pub world: DVec3,
}

/// Markers sit this far towards the eye, so that lines ending on them do not cut them.
pub const MARKER_LIFT: f64 = 0.03;

/// The symbol of Euler's turn angle about k in a figure, θ with a subscript k: the ZYZ and
/// ZYX middle angle is θ too, and both can be in one picture (the lecture writes both θ).
pub const EULER_TURN: &str = "θₖ";
/// The most a label whose point the sphere hides is dimmed: to this opacity, where its text
/// keeps `palette::TEXT_CONTRAST` against the background that way.
pub const HIDDEN_LABEL_ALPHA: f32 = 0.4;
/// How far from the origin anything a figure draws reaches, in units of the sphere's
/// radius: the Euler axis's tip (the longest arrow), its label beyond it aside.
pub const FIGURE_REACH: f64 = builder::EULER_AXIS_LENGTH;
/// The halo's opacity under a label of opacity 1, the least any format draws it with (the
/// PNG's and the window's 0.9, the vector formats' 0.85).
pub const HALO_OPACITY: f32 = 0.85;
/// The grid's faint lines are at most this wide (points); the equator, wider and darker,
/// counts as a stroke.
pub const FAINT_GRID_WIDTH: f32 = 1.0;
/// The most of a picture's height its captions' band (or its legend's) may take: a picture
/// too small for them keeps the rest for the figure.
pub const MOST_ROOM_LEFT: f64 = 0.4;

/// Everything a frame draws, in world space, for one aspect ratio.
#[derive(Clone, Debug, PartialEq)]
pub struct Scene {
    pub clip_from_world: DMat4,
    pub eye: DVec3,
    pub background: Rgba,
    /// The translucent unit sphere's colour and opacity, when shown.
    pub sphere: Option<Rgba>,
    pub lines: Vec<Polyline>,
    pub markers: Vec<Marker>,
    pub cones: Vec<Cone>,
    /// The `body` element's flat triangles, drawn under every line (`scene::body`).
    pub facets: Vec<Facet>,
    pub labels: Vec<Label>,
    /// Captions for the corner of the figure: what the lecture's formulas cannot say here
    /// (gimbal lock, an undefined axis).
    pub notes: Vec<String>,
    pub named_points: Vec<NamedPoint>,
    /// The colour of the captions.
    pub text_color: Rgba,
    /// The legend's lines, for the lower corner (the `legend` element).
    pub legend: Vec<LegendEntry>,
}

/// One line of the legend, in the colour it explains.
#[derive(Clone, Debug, PartialEq)]
pub struct LegendEntry {
    pub text: String,
    pub color: Rgba,
}

impl Scene {
    /// Shrinks the picture so that its top `above` and its bottom `below` of the height
    /// (each at most `MOST_ROOM_LEFT`) are left free, for the captions and the legend. A
    /// transform after the projection, so every format and every label (all placed through
    /// `clip_from_world`) moves with it.
    pub fn leave_room(&mut self, above: f64, below: f64) {
        let (above, below) = (
            above.clamp(0.0, MOST_ROOM_LEFT),
            below.clamp(0.0, MOST_ROOM_LEFT),
        );
        if above + below == 0.0 {
            return;
        }
        // The view's top edge comes down to 1 − 2·above and its bottom edge up to −1 + 2·below.
        self.scale_and_shift(1.0 - above - below, below - above);
    }

    /// Scales the picture by `s` about its centre, then moves it up by `t` (in units of
    /// half its height): a point at clip y goes to s·y + t, at clip x to s·x.
    pub fn scale_and_shift(&mut self, s: f64, t: f64) {
        let change = DMat4::from_cols(
            glam::DVec4::new(s, 0.0, 0.0, 0.0),
            glam::DVec4::new(0.0, s, 0.0, 0.0),
            glam::DVec4::new(0.0, 0.0, 1.0, 0.0),
            glam::DVec4::new(0.0, t, 0.0, 1.0),
        );
        self.clip_from_world = change * self.clip_from_world;
    }

    /// Whether the view is orthographic (clip w the same everywhere).
    pub fn is_orthographic(&self) -> bool {
        self.clip_from_world.row(3).truncate().length() < 1e-12
    }

    /// The unit vector from `point` along its line of sight toward the eye: toward the eye
    /// itself in perspective, against the view's depth in an orthographic view.
    pub fn toward_eye_from(&self, point: DVec3) -> DVec3 {
        if self.is_orthographic() {
            // Clip z grows away from the eye.
            -self.clip_from_world.inverse().col(2).truncate().normalize()
        } else {
            (self.eye - point).normalize_or_zero()
        }
    }

    /// The opacity `label` is drawn with: whole where its point is seen; where the sphere
    /// hides it, dimmed (to say so) only as far as its text keeps its contrast:
    /// `palette::TEXT_CONTRAST` against the background, and WCAG AA's 4.5:1 where the
    /// faint grid lies under it, seen through its halo (which is dimmed with the text).
    pub fn label_alpha(&self, label: &Label) -> f32 {
        if label.visible {
            return 1.0;
        }
        let rgb = |c: Rgba| {
            let [r, g, b, _] = palette::srgb8(c);
            [r, g, b]
        };
        let (ink, background) = (rgb(label.color), rgb(self.halo_color()));
        // The grid's own tone: no faint line under a halo is further from the background.
        let grid = self
            .lines
            .iter()
            .find(|l| l.element == Element::Grid && l.width <= FAINT_GRID_WIDTH)
            .map(|l| rgb(l.color));
        let readable = |alpha: f32| {
            let shown = palette::over_srgb(ink, alpha, background);
            palette::contrast_ratio(shown, background) >= palette::TEXT_CONTRAST
                && grid.is_none_or(|grid| {
                    let ground = palette::over_srgb(background, HALO_OPACITY * alpha, grid);
                    let shown = palette::over_srgb(ink, alpha, ground);
                    palette::contrast_ratio(shown, ground) >= palette::WCAG_AA_TEXT
                })
        };
        (0..=30)
            .map(|step| HIDDEN_LABEL_ALPHA + (1.0 - HIDDEN_LABEL_ALPHA) * step as f32 / 30.0)
            .find(|alpha| readable(*alpha))
            .unwrap_or(1.0)
    }

    /// The colour of the ring under each marker and of the labels' halo: the background's,
    /// or white on a transparent one.
    pub fn halo_color(&self) -> Rgba {
        if self.background[3] > 0.0 {
            self.background
        } else {
            [1.0, 1.0, 1.0, 1.0]
        }
    }
}
