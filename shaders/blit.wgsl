// Puts a picture (the window's 3D view, drawn in linear light into an sRGB texture) into the
// frame, pixel for pixel: a triangle that covers the viewport, each fragment loading the texel
// under it. Used instead of a texture copy, which many surfaces (wgpu's GL ones among them) do
// not allow. `fs_main` is for sRGB frames, which encode as they store; `fs_encode_srgb` for
// plain ones (egui's own choice), which store what they are given.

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

// The texel under `uv`, in linear light.
fn texel_at(uv: vec2<f32>) -> vec4<f32> {
    let size = vec2<f32>(textureDimensions(picture));
    let texel = vec2<i32>(min(floor(uv * size), size - 1.0));
    return textureLoad(picture, texel, 0);
}

@fragment
fn fs_main(in: Varyings) -> @location(0) vec4<f32> {
    return texel_at(in.uv);
}

// The sRGB transfer function, channel by channel: above the linear toe, a degree-5
// polynomial in √x, fitted to 1.055 x^(1/2.4) − 0.055 (within 0.09 of a level over
// 0.0031308..1, so every byte read from the picture is written back unchanged). `pow`
// costs llvmpipe a log and an exp per channel: 2 ms of a 1280×720 frame.
fn encode_srgb(linear: vec3<f32>) -> vec3<f32> {
    let low = linear * 12.92;
    let t = sqrt(linear);
    let high = -0.040107451 + t * (1.517923 + t * (-1.4024956 + t * (2.0308325
        + t * (-1.6227846 + t * 0.51695871))));
    return select(high, low, linear <= vec3<f32>(0.0031308));
}

@fragment
fn fs_encode_srgb(in: Varyings) -> @location(0) vec4<f32> {
    let linear = texel_at(in.uv);
    return vec4<f32>(encode_srgb(clamp(linear.rgb, vec3<f32>(0.0), vec3<f32>(1.0))), linear.a);
}
