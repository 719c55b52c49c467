// egui's triangles (the panel, the labels) into a plain, gamma-encoded target, blended as egui
// means them: premultiplied sRGB colours times the texture's texel, over what is there.
// egui-wgpu's own shader keeps a second, software-filtered texture path behind a uniform
// branch; software rasterisers (llvmpipe, lavapipe) run both sides of it for every
// fragment, which made the panel cost 3–4× what it does with this one.

struct EguiScreen {
    // The frame's size in points (egui's vertices are in points).
    size_in_points: vec2<f32>,
    unused: vec2<f32>,
};

@group(0) @binding(1) var<uniform> egui_screen: EguiScreen;
@group(1) @binding(0) var image: texture_2d<f32>;
@group(1) @binding(1) var image_sampler: sampler;

struct Varyings {
    @builtin(position) position: vec4<f32>,
    @location(0) uv: vec2<f32>,
    // Premultiplied, sRGB-encoded, 0..1.
    @location(1) color: vec4<f32>,
};

@vertex
fn vs_main(
    @location(0) point: vec2<f32>,
    @location(1) uv: vec2<f32>,
    @location(2) color: vec4<f32>,
) -> Varyings {
    var out: Varyings;
    out.position = vec4<f32>(
        2.0 * point.x / egui_screen.size_in_points.x - 1.0,
        1.0 - 2.0 * point.y / egui_screen.size_in_points.y,
        0.0,
        1.0,
    );
    out.uv = uv;
    out.color = color;
    return out;
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    return in.color * textureSample(image, image_sampler, in.uv);
}

// For triangles egui paints in one opaque colour on the atlas's white texel: the colour
// alone, drawn without blending, which is what `fs_main` blends to there.
@fragment
fn fs_opaque(in: Varyings) -> @location(0) vec4<f32> {
    return in.color;
}
