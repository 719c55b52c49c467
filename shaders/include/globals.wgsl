// The uniforms every 3D shader reads, and the ray through a pixel that they derive from
// them; prefixed to each shader by the renderer (WGSL has no include). `Globals` must match
// `Globals` in src/render/draw_data.rs.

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

// The line of sight through a pixel of the view, from the near plane (depth 0, at t = 0) to
// the far plane (depth 1, at t = 1): the world point origin + t * direction.
struct PixelRay {
    origin: vec3<f32>,
    direction: vec3<f32>,
    // The clip w of the near and far points, for `depth_along`.
    near_w: f32,
    far_w: f32,
};

fn pixel_ray(pixel: vec2<f32>) -> PixelRay {
    let ndc = vec2<f32>(pixel.x / globals.viewport.x * 2.0 - 1.0, 1.0 - pixel.y / globals.viewport.y * 2.0);
    let near = near_point(ndc);
    return ray_between(near, far_point(near));
}

// The homogeneous world points at depth 0 and depth 1 under a point of the view (NDC).
fn near_point(ndc: vec2<f32>) -> vec4<f32> {
    return globals.world_from_clip * vec4<f32>(ndc, 0.0, 1.0);
}

fn far_point(near: vec4<f32>) -> vec4<f32> {
    return near + globals.world_from_clip[2];
}

fn ray_between(near: vec4<f32>, far: vec4<f32>) -> PixelRay {
    var ray: PixelRay;
    ray.origin = near.xyz / near.w;
    ray.direction = far.xyz / far.w - ray.origin;
    ray.near_w = near.w;
    ray.far_w = far.w;
    return ray;
}

// The depth of the point at `t` along a pixel's ray: clip space is linear in the world, so
// that point's clip coordinates are (1 - t) (ndc, 0, 1) / near_w + t (ndc, 1, 1) / far_w,
// with no matrix to apply.
fn depth_along(ray: PixelRay, t: f32) -> f32 {
    let z = t / ray.far_w;
    return z / ((1.0 - t) / ray.near_w + z);
}

// The ray parameters where a pixel's ray enters and leaves the sphere of `radius` about the
// origin (x, y), with z 1; z 0 where it misses that sphere.
fn sphere_crossings(ray: PixelRay, radius: f32) -> vec3<f32> {
    let a = dot(ray.direction, ray.direction);
    let b = 2.0 * dot(ray.origin, ray.direction);
    let c = dot(ray.origin, ray.origin) - radius * radius;
    let discriminant = b * b - 4.0 * a * c;
    if discriminant < 0.0 {
        return vec3<f32>(0.0);
    }
    let root = sqrt(discriminant);
    return vec3<f32>((-b - root) / (2.0 * a), (-b + root) / (2.0 * a), 1.0);
}

// Curves drawn on the sphere lie between its surface and this radius (lines.wgsl).
const HIGHEST_ON_SPHERE: f32 = 1.02;
// How far (world units) an element covered by the sphere is kept behind its front surface.
const COVERED_MARGIN: f32 = 1e-3;

// The depth of a fragment of an element that lies on one side of the sphere as a whole
// (`side`, as `sphere_side` and the SIDE_ constants in src/render/gpu_data.rs). An arrowhead
// in front (1) is brought in front of the sphere and of the lines on it wherever its own
// depth would leave it behind them (straddling the outline), so that it is drawn whole and
// undimmed, as the vector path paints it; a covered one (-1) is kept behind the sphere's
// front surface, so dimmed all over, and in front of the lines on its far side. A marker in
// front (2) lies nearest of all (over every line through it, and over the sphere, which
// rises towards the eye across the disc of a marker near its outline); a covered one (-2)
// just behind the sphere's front surface. 0 keeps the fragment's own depth. `pixel` is in
// the view's pixels.
fn depth_on_its_side(pixel: vec2<f32>, depth: f32, side: f32) -> f32 {
    if abs(side) < 0.5 {
        return depth;
    }
    // Under everything (the body, 3): at the far plane, drawn first in painting order.
    if side > 2.5 {
        return 1.0;
    }
    if side > 1.5 {
        return 0.0;
    }
    let ray = pixel_ray(pixel);
    if side < -1.5 {
        let unit = sphere_crossings(ray, 1.0);
        if unit.z > 0.0 {
            return depth_along(ray, unit.x + COVERED_MARGIN / length(ray.direction));
        }
        return depth;
    }
    if side > 0.5 {
        let top = sphere_crossings(ray, HIGHEST_ON_SPHERE);
        if top.z > 0.0 {
            return min(depth, depth_along(ray, top.x));
        }
        return depth;
    }
    let unit = sphere_crossings(ray, 1.0);
    if unit.z > 0.0 {
        let margin = COVERED_MARGIN / length(ray.direction);
        let nearest = depth_along(ray, unit.x + margin);
        return max(min(depth, depth_along(ray, unit.y - margin)), nearest);
    }
    return depth;
}

// The lights of the lit surfaces (arrowheads, sphere): a key light from the upper left of the
// viewer, and a headlight.
fn key_light(to_eye: vec3<f32>) -> vec3<f32> {
    return normalize(to_eye + vec3<f32>(0.0, 0.0, 0.8));
}

fn diffuse_light(normal: vec3<f32>, to_eye: vec3<f32>, key: vec3<f32>) -> f32 {
    return 0.55 * max(dot(normal, key), 0.0) + 0.25 * max(dot(normal, to_eye), 0.0);
}
