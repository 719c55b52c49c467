// Lit triangle meshes: the opaque arrowheads, and (with `translucent` set) the unit sphere,
// whose opacity rises towards its silhouette so its outline reads on a slide while what is
// behind it still shows through.

// `Globals` and `globals` come from include/globals.wgsl.

override translucent: bool = false;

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
    if translucent {
        out.color = globals.sphere_color;
    }
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let n = normalize(in.normal);
    let to_eye = normalize(globals.eye.xyz - in.world);
    // A key light from the upper left of the viewer and the headlight.
    let key = normalize(to_eye + vec3<f32>(0.0, 0.0, 0.8));
    let diffuse = 0.55 * max(dot(n, key), 0.0) + 0.25 * max(dot(n, to_eye), 0.0);
    let shade = 0.35 + diffuse;
    if translucent {
        let facing = abs(dot(n, to_eye));
        // Powers by multiplication: a software rasteriser's pow is an exp2 of a log2.
        let away = 1.0 - facing;
        let rim = away * away * sqrt(away);
        let specular = max(dot(reflect(-key, n), to_eye), 0.0);
        let s3 = specular * specular * specular;
        let s6 = s3 * s3;
        let s12 = s6 * s6;
        let highlight = s12 * s12 * 0.35;
        let color = in.color.rgb * (0.75 + 0.35 * diffuse) + vec3<f32>(highlight);
        // Anti-aliased outline without multisampling: a pixel's coverage is 1/2 plus how
        // far (in pixels) its centre lies inside the silhouette, where `facing` falls to
        // zero. Near the silhouette facing grows as the square root of that distance, so
        // facing / fwidth(facing) is twice the distance.
        let inside = 0.5 * facing / max(fwidth(facing), 1e-4);
        let outline = clamp(0.5 + inside, 0.0, 1.0);
        return vec4<f32>(color, clamp(in.color.a * (0.55 + 1.6 * rim), 0.0, 0.9) * outline);
    }
    return vec4<f32>(in.color.rgb * shade, in.color.a);
}
