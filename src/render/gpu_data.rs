//! The data the shaders read, laid out as they read it (`#[repr(C)]`, `Pod`): segment
//! instances, sphere corners, mesh vertices and the uniforms. Filled by `draw_data`, ordered
//! by `draw_order`, uploaded by the renderer.

use bytemuck::{Pod, Zeroable};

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
    /// Zero for a line. For an edge of a lit surface's outline (an arrowhead's): the
    /// surface's normal there; the edge is then lit like the surface, and its coverage ramps
    /// across the edge from outside the outline to half a pixel inside it, where the surface
    /// itself takes over.
    pub normal: [f32; 3],
    /// Which side of the sphere the element this belongs to lies on as a whole (`SIDE_*`):
    /// a line's pixels are each as near as their own depth makes them.
    pub sphere_side: f32,
}

/// Each pixel at its own depth: a line, whose parts are split by the depth test where it
/// passes behind the sphere (as the vector path splits its strokes).
pub const SIDE_OWN_DEPTH: f32 = 0.0;
/// The whole element in front of the sphere and of every line lying on it (a marker, an
/// arrowhead the sphere does not cover): undimmed, and whole over those lines, as the vector
/// path paints it after them.
pub const SIDE_IN_FRONT: f32 = 1.0;
/// The whole element behind the sphere's front surface (covered by it: dimmed everywhere
/// the sphere lies over it), but over the lines on the sphere's far side.
pub const SIDE_COVERED: f32 = -1.0;
/// A marker the sphere does not cover: over everything drawn before it and after it (but
/// the markers after it), the sphere included, as the vector path paints the named points
/// over every stroke: whole over the lines that end at it or pass through it.
pub const SIDE_MARKER_IN_FRONT: f32 = 2.0;
/// A marker the sphere covers: just behind the sphere's front surface, so dimmed all over,
/// and over everything else the sphere covers (as the vector path paints it over the covered
/// strokes), under everything in front of the sphere.
pub const SIDE_MARKER_COVERED: f32 = -2.0;

/// Under everything (the body's faces): at the far plane's depth, so every line, marker and
/// the sphere drawn after it lies over it; its faces come in painting order.
pub const SIDE_UNDER_ALL: f32 = 3.0;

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
    /// As `SegmentInstance::sphere_side`: the arrowhead's side of the sphere.
    pub sphere_side: f32,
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
