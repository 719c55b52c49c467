// The translucent unit sphere, drawn on an octagon around its outline: each fragment finds
// where its own ray meets the sphere, so the outline is the true sphere's at every size, and
// is anti-aliased by how far (in pixels) the ray passes inside or outside it. The opacity
// rises towards the outline, so the outline reads on a slide while what is behind the
// sphere still shows through. Only its front is drawn: the depth of that point is written
// for the depth test, and lines in front of the sphere (those on it lie just above it) keep
// their colour.

// `Globals`, `globals`, the pixel rays, `depth_along` and the lights come from
// include/globals.wgsl.

struct Corner {
    // A corner of the octagon around the circle where the lines of sight graze the sphere.
    @location(0) position: vec3<f32>,
    // That circle's centre.
    @location(1) centre: vec3<f32>,
};

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    // The world points at depth 0 and 1 under this point of the view: affine in the view's
    // coordinates, so interpolated they are the pixel's own (clip w is 1 at every corner).
    @location(0) near: vec4<f32>,
    @location(1) far: vec4<f32>,
};

struct Fragment {
    @location(0) color: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

// How far (pixels) each corner moves outwards, so the octagon's edges clear the anti-aliased
// rim, which ends half a pixel past the outline.
const CORNER_PUSH_PIXELS: f32 = 2.5;

@vertex
fn vs_main(corner: Corner) -> VertexOutput {
    let clip = globals.clip_from_world * vec4<f32>(corner.position, 1.0);
    let middle = globals.clip_from_world * vec4<f32>(corner.centre, 1.0);
    let ndc = clip.xy / clip.w;
    let half_viewport = 0.5 * globals.viewport.xy;
    let outward = normalize((ndc - middle.xy / middle.w) * half_viewport);
    let widened = ndc + outward * CORNER_PUSH_PIXELS / half_viewport;
    var out: VertexOutput;
    // Depth is written by the fragment; the octagon only has to lie inside the clip volume.
    out.position = vec4<f32>(widened, 0.5, 1.0);
    out.near = near_point(widened);
    out.far = far_point(out.near);
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> Fragment {
    let ray = ray_between(in.near, in.far);
    let length_squared = dot(ray.direction, ray.direction);
    // The ray's point nearest the centre, and how far inside the sphere it passes (negative
    // outside). Near the outline that changes linearly across pixels, so its value over its
    // change per pixel is the distance in pixels.
    let nearest_t = -dot(ray.origin, ray.direction) / length_squared;
    let nearest = ray.origin + ray.direction * nearest_t;
    let inside = 1.0 - length(nearest);
    let per_pixel = length(vec2<f32>(dpdx(inside), dpdy(inside)));
    let coverage = clamp(0.5 + inside / max(per_pixel, 1e-6), 0.0, 1.0);
    if coverage <= 0.0 {
        discard;
    }
    // The front crossing; a ray just outside the outline (its rim) takes the point where it
    // grazes the sphere.
    var t = nearest_t;
    if inside > 0.0 {
        t -= sqrt(max(1.0 - dot(nearest, nearest), 0.0) / length_squared);
    }
    let world = ray.origin + ray.direction * t;
    let n = normalize(world);
    let to_eye = -ray.direction * inverseSqrt(length_squared);
    let key = key_light(to_eye);
    let diffuse = diffuse_light(n, to_eye, key);
    let facing = abs(dot(n, to_eye));
    // Powers by multiplication: a software rasteriser's pow is an exp2 of a log2.
    let away = 1.0 - facing;
    let rim = away * away * sqrt(away);
    let specular = max(dot(reflect(-key, n), to_eye), 0.0);
    let s3 = specular * specular * specular;
    let s6 = s3 * s3;
    let s12 = s6 * s6;
    let highlight = s12 * s12 * 0.35;
    let base = globals.sphere_color;
    var out: Fragment;
    out.color = vec4<f32>(
        base.rgb * (0.75 + 0.35 * diffuse) + vec3<f32>(highlight),
        clamp(base.a * (0.55 + 1.6 * rim), 0.0, 0.9) * coverage,
    );
    out.depth = depth_along(ray, t);
    return out;
}
