// Lit triangle meshes: the opaque arrowheads. Each is drawn straight after its outline
// (lines.wgsl), which covers its edge's pixels and leaves it those more than half a pixel
// inside.

// `Globals`, `globals` and the lights come from include/globals.wgsl.

struct Vertex {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    // The side of the sphere the arrowhead lies on as a whole (`depth_on_its_side`).
    @location(3) sphere_side: f32,
};

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
    @location(3) @interpolate(flat) sphere_side: f32,
};

struct Fragment {
    @location(0) color: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

@vertex
fn vs_main(v: Vertex) -> VertexOutput {
    var out: VertexOutput;
    out.position = globals.clip_from_world * vec4<f32>(v.position, 1.0);
    out.world = v.position;
    out.normal = v.normal;
    out.color = v.color;
    out.sphere_side = v.sphere_side;
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> Fragment {
    let n = normalize(in.normal);
    let to_eye = normalize(globals.eye.xyz - in.world);
    let key = key_light(to_eye);
    let diffuse = diffuse_light(n, to_eye, key);
    var out: Fragment;
    out.color = vec4<f32>(in.color.rgb * (0.35 + diffuse), in.color.a);
    out.depth = depth_on_its_side(in.position.xy - globals.origin.xy, in.position.z, in.sphere_side);
    return out;
}
