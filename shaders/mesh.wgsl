// Lit triangle meshes: the opaque arrowheads. Each is drawn straight after its outline
// (lines.wgsl), which covers its edge's pixels and leaves it those more than half a pixel
// inside.

// `Globals`, `globals` and the lights come from include/globals.wgsl.

struct Vertex {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};

@vertex
fn vs_main(v: Vertex) -> VertexOutput {
    var out: VertexOutput;
    out.position = globals.clip_from_world * vec4<f32>(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.color = v.color;
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    let to_eye = normalize(globals.eye.xyz - in.world);
    let key = key_light(to_eye);
    let diffuse = diffuse_light(n, to_eye, key);
    return vec4<f32>(in.color.rgb * (0.35 + diffuse), in.color.a);
}
