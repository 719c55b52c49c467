// The uniforms every shader reads, prefixed to each shader by the renderer (WGSL has no
// include); it must match `Globals` in src/render/draw_data.rs.

struct Globals {
    clip_from_world: mat4x4<f32>,
    eye: vec4<f32>,
    sphere_color: vec4<f32>,
    // x, y: viewport in pixels; z: pixels per point.
    viewport: vec4<f32>,
    // x, y: where the view starts in the framebuffer (pixels).
    origin: vec4<f32>,
    // The inverse of clip_from_world.
    world_from_clip: mat4x4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;
