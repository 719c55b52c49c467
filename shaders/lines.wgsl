// Thick anti-aliased lines and round markers, one instance per segment: the segment is
// projected to pixels, covered by a screen-aligned quad one pixel wider than the line, and
// each fragment's coverage is its distance to the segment. The ends of a polyline are round
// caps; inside it, segments meet end to end without overlapping (an overlap would blend the
// anti-aliased rim of one segment into the body of the next, and beads would show). A
// marker is a segment of zero length, capped at both ends: a disc. A segment lying on the
// sphere (both ends at one radius just above it) takes the depth of that sphere along each
// fragment's ray (`depth_on_sphere`), so the sphere never shows through its edges. An edge
// of a lit surface's outline (an arrowhead's: `normal` not zero) is lit like the surface, and
// its coverage ramps from half a pixel outside the outline to half a pixel inside, where the
// surface, drawn after it, takes over: the surface's edge is then anti-aliased by its own
// coverage, with no multisampling.

// `Globals`, `globals`, `pixel_ray` and `depth_along` come from include/globals.wgsl.

struct Segment {
    @location(0) p0: vec3<f32>,
    @location(1) p1: vec3<f32>,
    @location(2) color: vec4<f32>,
    // x: half width (pixels); y: dash length (world units, 0 = solid);
    // z: distance along the polyline at p0; w: world length of the segment.
    @location(3) style: vec4<f32>,
    // x: 1 for a round cap at p0, y: 1 for a round cap at p1.
    @location(4) caps: vec2<f32>,
    // The polyline's points before p0 and after p1 (p0 and p1 themselves at its ends).
    @location(5) before: vec3<f32>,
    @location(6) after: vec3<f32>,
    // The normal of the surface whose outline this edge is, or zero for a line.
    @location(7) normal: vec3<f32>,
    // The side of the sphere the element lies on as a whole, or 0 (`depth_on_its_side`).
    @location(8) sphere_side: f32,
};

struct VertexOutput {
    @builtin(position) position: vec4<f32>,
    @location(0) color: vec4<f32>,
    @location(1) @interpolate(flat) a: vec2<f32>,
    @location(2) @interpolate(flat) b: vec2<f32>,
    @location(3) @interpolate(flat) style: vec4<f32>,
    @location(4) @interpolate(flat) caps: vec2<f32>,
    // The radius of the sphere the segment lies on (just above the unit sphere), or 0.
    @location(5) @interpolate(flat) on_sphere: f32,
    // For an edge of a surface's outline: x 1 (0 for a line), y the side of the edge's line
    // (along its left normal, +1 or -1) that the surface lies on.
    @location(6) @interpolate(flat) edge: vec2<f32>,
    // For such an edge, at a capped corner (the tip): the normal of the line through that
    // corner that halves it (the sum of the two sides' directions); the pixels on this
    // side's side of that line are this side's. Zero at a joined end.
    @location(7) @interpolate(flat) corner_split: vec4<f32>,
    @location(8) @interpolate(flat) sphere_side: f32,
};

struct Fragment {
    @location(0) color: vec4<f32>,
    @builtin(frag_depth) depth: f32,
};

// Curves drawn on the sphere (both ends at one radius, just above it, below
// HIGHEST_ON_SPHERE of include/globals.wgsl).
const LOWEST_ON_SPHERE: f32 = 1.0;
// Their radius is taken to 1/1024 (the layers above the sphere lie 1/250 apart).
const SPHERE_RADIUS_STEPS: f32 = 1024.0;

// A bend sharper than this (the cosine of half the turn) keeps the square end: its halving
// line would reach far beyond the line's width.
const SHARPEST_HALVED_BEND: f32 = 0.5;

// The offset, per unit of the line's half width, from a joint to the edge of its quad along
// the line that halves the bend there: `normal` is this segment's, `neighbour` the other
// segment's direction in pixels (either way along the polyline: only its line matters).
fn bend_halving(normal: vec2<f32>, neighbour: vec2<f32>) -> vec2<f32> {
    let length = length(neighbour);
    if length < 1e-4 {
        return normal;
    }
    var other = vec2<f32>(-neighbour.y, neighbour.x) / length;
    if dot(other, normal) < 0.0 {
        other = -other;
    }
    let halving = normalize(normal + other);
    let cosine = dot(halving, normal);
    if cosine < SHARPEST_HALVED_BEND {
        return normal;
    }
    return halving / cosine;
}

// The unit vector from `start` to `end` (zero where they meet), computed the same way by each
// side of a corner, so that both find the same line between their pixels.
fn direction(start: vec2<f32>, end: vec2<f32>) -> vec2<f32> {
    let d = end - start;
    let length = length(d);
    if length < 1e-4 {
        return vec2<f32>(0.0);
    }
    return d / length;
}

fn to_pixels(clip: vec4<f32>) -> vec2<f32> {
    let ndc = clip.xy / clip.w;
    return vec2<f32>((ndc.x * 0.5 + 0.5) * globals.viewport.x, (0.5 - ndc.y * 0.5) * globals.viewport.y);
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32, segment: Segment) -> VertexOutput {
    // The quad as a strip of two triangles: four vertices an instance, not six.
    var corners = array<vec2<f32>, 4>(
        vec2<f32>(0.0, -1.0), vec2<f32>(0.0, 1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
    );
    let corner = corners[index];
    let c0 = globals.clip_from_world * vec4<f32>(segment.p0, 1.0);
    let c1 = globals.clip_from_world * vec4<f32>(segment.p1, 1.0);
    let a = to_pixels(c0);
    let b = to_pixels(c1);
    let along = b - a;
    let len = length(along);
    var dir = vec2<f32>(1.0, 0.0);
    if len > 1e-4 {
        dir = along / len;
    }
    let normal = vec2<f32>(-dir.y, dir.x);
    let reach = segment.style.x + 1.0;
    let cap = mix(segment.caps.x, segment.caps.y, corner.x);
    let outline_edge = dot(segment.normal, segment.normal) > 0.0;
    // The neighbours in pixels, projected only where they are used (vertex work is a large
    // share of a frame on a software rasteriser): an outline's edge needs both, a line's
    // vertex at a joint the one on its own side.
    var before = a;
    var after = b;
    if outline_edge || (cap < 0.5 && corner.x < 0.5) {
        before = to_pixels(globals.clip_from_world * vec4<f32>(segment.before, 1.0));
    }
    if outline_edge || (cap < 0.5 && corner.x > 0.5) {
        after = to_pixels(globals.clip_from_world * vec4<f32>(segment.after, 1.0));
    }
    // Where the polyline goes on, this end of the quad lies on the line that halves the bend
    // (the next segment's quad starts on the same line), not square across the segment.
    var across = normal;
    if cap < 0.5 && len > 1e-4 {
        var neighbour = b - after;
        if corner.x < 0.5 {
            neighbour = before - a;
        }
        across = bend_halving(normal, neighbour);
    }
    let pixel = mix(a, b, corner.x) + dir * (corner.x * 2.0 - 1.0) * reach * cap + across * corner.y * reach;
    let depth = mix(c0.z / c0.w, c1.z / c1.w, corner.x);
    var out: VertexOutput;
    out.position = vec4<f32>(
        pixel.x / globals.viewport.x * 2.0 - 1.0,
        1.0 - pixel.y / globals.viewport.y * 2.0,
        depth,
        1.0,
    );
    out.color = segment.color;
    out.edge = vec2<f32>(0.0);
    out.corner_split = vec4<f32>(0.0);
    if outline_edge {
        let world = mix(segment.p0, segment.p1, corner.x);
        let to_eye = normalize(globals.eye.xyz - world);
        let lit = diffuse_light(normalize(segment.normal), to_eye, key_light(to_eye));
        out.color = vec4<f32>(segment.color.rgb * (0.35 + lit), segment.color.a);
        // The outline is convex: its next corner lies on the surface's side of this edge.
        var inside = dot(after - a, normal);
        if abs(inside) < 1e-4 {
            inside = dot(before - a, normal);
        }
        out.edge = vec2<f32>(1.0, select(-1.0, 1.0, inside >= 0.0));
        if segment.caps.x > 0.5 {
            out.corner_split = vec4<f32>(direction(before, a) + dir, out.corner_split.zw);
        }
        if segment.caps.y > 0.5 {
            out.corner_split = vec4<f32>(out.corner_split.xy, dir + direction(b, after));
        }
    }
    out.a = a;
    out.b = b;
    out.style = segment.style;
    out.caps = segment.caps;
    out.sphere_side = segment.sphere_side;
    let r0 = length(segment.p0);
    let r1 = length(segment.p1);
    out.on_sphere = 0.0;
    if abs(r0 - r1) < 1e-3 && r0 > LOWEST_ON_SPHERE && r0 < HIGHEST_ON_SPHERE && len > 1e-4 {
        // Rounded, so that lines on one sphere (their ends' radii differ in the last bits)
        // take the very same depth at a pixel: where they overlap, the one drawn later then
        // blends over the other, rather than the two cutting into each other pixel by pixel.
        out.on_sphere = round(0.5 * (r0 + r1) * SPHERE_RADIUS_STEPS) / SPHERE_RADIUS_STEPS;
    }
    return out;
}

// A line on the sphere takes, at each fragment, the depth where the fragment's own ray meets
// the sphere it lies on (the crossing nearer the centre line's depth), not the one flat depth
// of its centre line: across a wide line the sphere's surface rises towards the eye, and would
// otherwise show through the line's edge. Where the ray misses that sphere (beyond the outline)
// the flat depth stays.
fn depth_on_sphere(pixel: vec2<f32>, radius: f32, flat_depth: f32) -> f32 {
    let ray = pixel_ray(pixel);
    let crossings = sphere_crossings(ray, radius);
    if crossings.z == 0.0 {
        return flat_depth;
    }
    let front = depth_along(ray, crossings.x);
    let back = depth_along(ray, crossings.y);
    return select(back, front, abs(front - flat_depth) <= abs(back - flat_depth));
}

// How much of a pixel at `along` (world units along the line) a dash covers: dashes and gaps
// of `dash` each, starting with a dash; anti-aliased across each end by the distance to it in
// pixels (`pixels_per_unit` along the segment).
fn dash_coverage(along: f32, dash: f32, pixels_per_unit: f32) -> f32 {
    let phase = fract(along / (2.0 * dash));
    var inside = min(phase, 0.5 - phase);
    if phase > 0.5 {
        inside = -min(phase - 0.5, 1.0 - phase);
    }
    return clamp(0.5 + inside * 2.0 * dash * pixels_per_unit, 0.0, 1.0);
}

// The coverage of a pixel at `p` by the surface whose outline edge this is: its signed
// distance from the outline (positive inside) plus half a pixel, so 1 from half a pixel
// inside. Outside, the distance is to the edge itself (round around a corner); inside, to
// the edge's line (the quads' split along the halving lines gives each pixel its nearer
// edge). At a capped corner, the pixels past the halving line are the other side's.
fn outline_coverage(in: VertexOutput, p: vec2<f32>) -> f32 {
    let before_split = in.caps.x > 0.5 && dot(p - in.a, in.corner_split.xy) < 0.0;
    let after_split = in.caps.y > 0.5 && dot(p - in.b, in.corner_split.zw) >= 0.0;
    if before_split || after_split {
        return -1.0;
    }
    let ab = in.b - in.a;
    let t = clamp(dot(p - in.a, ab) / max(dot(ab, ab), 1e-6), 0.0, 1.0);
    let across = dot(p - in.a, vec2<f32>(-ab.y, ab.x)) * in.edge.y / max(length(ab), 1e-6);
    var signed = across;
    if across < 0.0 {
        signed = -length(p - (in.a + ab * t));
    }
    if signed > 0.5 {
        return -1.0;
    }
    return signed + 0.5;
}

@fragment
fn fs_main(in: VertexOutput) -> Fragment {
    let p = in.position.xy - globals.origin.xy;
    if in.edge.x > 0.5 {
        let coverage = outline_coverage(in, p);
        if coverage <= 0.0 {
            discard;
        }
        var out: Fragment;
        out.color = vec4<f32>(in.color.rgb, in.color.a * min(coverage, 1.0));
        out.depth = depth_on_its_side(p, in.position.z, in.sphere_side);
        return out;
    }
    let ab = in.b - in.a;
    // Past a capped end the distance is to the end point (a round cap); past an open end it
    // stays the distance to the line, and the quad's edge (resolved per sample by MSAA)
    // hands the pixel over to the next segment.
    var t = dot(p - in.a, ab) / max(dot(ab, ab), 1e-6);
    if in.caps.x > 0.5 {
        t = max(t, 0.0);
    }
    if in.caps.y > 0.5 {
        t = min(t, 1.0);
    }
    let distance = length(p - (in.a + ab * t));
    var coverage = clamp(in.style.x + 0.5 - distance, 0.0, 1.0);
    let dash = in.style.y;
    if dash > 0.0 {
        // Past an open end `t` runs on, as the dashes do into the next segment.
        coverage *= dash_coverage(in.style.z + t * in.style.w, dash, length(ab) / max(in.style.w, 1e-6));
    }
    if coverage <= 0.0 {
        discard;
    }
    var out: Fragment;
    out.color = vec4<f32>(in.color.rgb, in.color.a * coverage);
    out.depth = in.position.z;
    if in.on_sphere > 0.0 {
        out.depth = depth_on_sphere(p, in.on_sphere, in.position.z);
    }
    out.depth = depth_on_its_side(p, out.depth, in.sphere_side);
    return out;
}
