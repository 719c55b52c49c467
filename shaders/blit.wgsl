// Puts a still picture (the window's cached 3D view) into the frame, pixel for pixel: a
// triangle that covers the viewport, each fragment loading the texel under it. Used instead
// of a texture copy, which many surfaces (wgpu's GL ones among them) do not allow.

@group(0) @binding(1) var picture: texture_2d<f32>;

struct Varyings {
    @builtin(position) position: vec4<f32>,
    // 0..1 across the viewport, y down.
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> Varyings {
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: Varyings;
    out.position = vec4<f32>(corner * 2.0 - 1.0, 0.0, 1.0);
    out.uv = vec2<f32>(corner.x, 1.0 - corner.y);
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(picture));
    let texel = vec2<i32>(min(floor(in.uv * size), size - 1.0));
    return textureLoad(picture, texel, 0);
}
