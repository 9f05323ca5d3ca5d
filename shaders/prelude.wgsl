// sdfc runtime prelude (WGSL). Each `// @item NAME` section is emitted only when the
// generated code uses NAME, so shaders carry no dead code. prelude.glsl is derived from it.

// @item Sample
/// A distance with the surface that produced it.
struct Sample {
    d: f32,
    albedo: vec3<f32>,
    ambient: f32,
    diffuse: f32,
    specular: f32,
    shininess: f32,
    reflectance: f32,
}

// @item FOOTPRINT_X
/// The step on the shaded surface to where the next pixel's ray across meets it, for
/// texture filtering; zero where nothing is filtered.
var<private> FOOTPRINT_X: vec3<f32> = vec3<f32>(0.0);

// @item FOOTPRINT_Y
/// The same step to where the next pixel's ray down meets the surface.
var<private> FOOTPRINT_Y: vec3<f32> = vec3<f32>(0.0);

// @item sd_sphere
fn sd_sphere(p: vec3<f32>, r: f32) -> f32 {
    return length(p) - r;
}

// @item sd_box
/// The exact ("linear") box of half-extents h.
fn sd_box(p: vec3<f32>, h: vec3<f32>) -> f32 {
    let q = abs(p) - h;
    return length(max(q, vec3<f32>(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// @item sd_cheap_box
/// The tick's non-linear box: a bound, not the distance, off the faces.
fn sd_cheap_box(p: vec3<f32>, h: vec3<f32>) -> f32 {
    let q = abs(p) - h;
    return max(q.x, max(q.y, q.z));
}

// @item sd_round_box
fn sd_round_box(p: vec3<f32>, h: vec3<f32>, r: f32) -> f32 {
    return sd_box(p, h - vec3<f32>(r)) - r;
}

// @item sd_plane
fn sd_plane(p: vec3<f32>, n: vec3<f32>, offset: f32) -> f32 {
    return dot(p, n) - offset;
}

// @item sd_torus
/// A torus around the y axis; other axes swizzle p first.
fn sd_torus(p: vec3<f32>, major: f32, minor: f32) -> f32 {
    return length(vec2<f32>(length(p.xz) - major, p.y)) - minor;
}

// @item sd_cylinder
fn sd_cylinder(p: vec3<f32>, r: f32, h: f32) -> f32 {
    let d = abs(vec2<f32>(length(p.xz), p.y)) - vec2<f32>(r, h);
    return min(max(d.x, d.y), 0.0) + length(max(d, vec2<f32>(0.0)));
}

// @item sd_capsule
fn sd_capsule(p: vec3<f32>, r: f32, h: f32) -> f32 {
    let q = vec3<f32>(p.x, p.y - clamp(p.y, -h, h), p.z);
    return length(q) - r;
}

// @item sd_ellipsoid
/// A bound (exact only for spheres): |p / r| - 1 scaled by the smallest radius.
fn sd_ellipsoid(p: vec3<f32>, r: vec3<f32>) -> f32 {
    return (length(p / r) - 1.0) * min(r.x, min(r.y, r.z));
}

// @item sd_octahedron
/// The exact regular octahedron with vertices s from the centre on the axes (iq's exact
/// sdOctahedron): the face plane's distance where the nearest point is on a face, else the
/// nearest edge's.
fn sd_octahedron(p_in: vec3<f32>, s: f32) -> f32 {
    let p = abs(p_in);
    let m = p.x + p.y + p.z - s;
    var q = p;
    if (3.0 * p.x < m) {
        q = p;
    } else if (3.0 * p.y < m) {
        q = p.yzx;
    } else if (3.0 * p.z < m) {
        q = p.zxy;
    } else {
        return m * 0.57735027;
    }
    let k = clamp(0.5 * (q.z - q.y + s), 0.0, s);
    return length(vec3<f32>(q.x, q.y - s + k, q.z - k));
}

// @item sd_hex_prism
/// The exact hexagonal prism along y, inradius r, half-length h, corners along x (iq's
/// sdHexPrism with its z axis as y); other axes swizzle p first.
fn sd_hex_prism(p: vec3<f32>, r: f32, h: f32) -> f32 {
    let k = vec3<f32>(-0.8660254, 0.5, 0.57735027);
    let a = abs(p);
    var c = a.xz;
    c = c - 2.0 * min(dot(k.xy, c), 0.0) * k.xy;
    let side = c - vec2<f32>(clamp(c.x, -k.z * r, k.z * r), r);
    let d = vec2<f32>(length(side) * sign(c.y - r), a.y - h);
    return min(max(d.x, d.y), 0.0) + length(max(d, vec2<f32>(0.0)));
}

// @item sd_segment
/// The exact capsule of radius r around the segment from a to b (iq's sdCapsule); a sphere
/// where a = b, whose h is then 0.
fn sd_segment(p: vec3<f32>, a: vec3<f32>, b: vec3<f32>, r: f32) -> f32 {
    let pa = p - a;
    let ba = b - a;
    let h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-30), 0.0, 1.0);
    return length(pa - ba * h) - r;
}

// @item sd_cylinder_between
/// The exact capped cylinder of radius r from cap centre a to cap centre b, a != b (iq's
/// arbitrary sdCappedCylinder): squared distances scaled by |b - a|², one square root.
fn sd_cylinder_between(p: vec3<f32>, a: vec3<f32>, b: vec3<f32>, r: f32) -> f32 {
    let ba = b - a;
    let pa = p - a;
    let baba = dot(ba, ba);
    let paba = dot(pa, ba);
    let x = length(pa * baba - ba * paba) - r * baba;
    let y = abs(paba - baba * 0.5) - baba * 0.5;
    let x2 = x * x;
    let y2 = y * y * baba;
    var d = select(0.0, x2, x > 0.0) + select(0.0, y2, y > 0.0);
    if (max(x, y) < 0.0) {
        d = -min(x2, y2);
    }
    return sign(d) * sqrt(abs(d)) / baba;
}

// @item sd_capped_cone
/// The exact frustum along y of half-length h, radius r1 at -h and r2 at +h (iq's
/// sdCappedCone); other axes swizzle p first.
fn sd_capped_cone(p: vec3<f32>, h: f32, r1: f32, r2: f32) -> f32 {
    let q = vec2<f32>(length(p.xz), p.y);
    let k1 = vec2<f32>(r2, h);
    let k2 = vec2<f32>(r2 - r1, 2.0 * h);
    let ca = vec2<f32>(q.x - min(q.x, select(r2, r1, q.y < 0.0)), abs(q.y) - h);
    let cb = q - k1 + k2 * clamp(dot(k1 - q, k2) / dot(k2, k2), 0.0, 1.0);
    let s = select(1.0, -1.0, cb.x < 0.0 && ca.y < 0.0);
    return s * sqrt(min(dot(ca, ca), dot(cb, cb)));
}

// @item sd_cone
/// The exact cone with its tip at the origin and its base at y = -h, half-angle of sine s and
/// cosine c (iq's exact sdCone(p, c, h)); other axes swizzle p first.
fn sd_cone(p: vec3<f32>, s: f32, c: f32, h: f32) -> f32 {
    let q = h * vec2<f32>(s / c, -1.0);
    let w = vec2<f32>(length(p.xz), p.y);
    let a = w - q * clamp(dot(w, q) / dot(q, q), 0.0, 1.0);
    let b = w - q * vec2<f32>(clamp(w.x / q.x, 0.0, 1.0), 1.0);
    let k = sign(q.y);
    let d = min(dot(a, a), dot(b, b));
    let inside = max(k * (w.x * q.y - w.y * q.x), k * (w.y - q.y));
    return sqrt(d) * sign(inside);
}

// @item sd_round_cone
/// The exact hull of spheres r1 at the origin and r2 at y = h, h > |r1 - r2| (iq's
/// sdRoundCone); other axes swizzle p first.
fn sd_round_cone(p: vec3<f32>, r1: f32, r2: f32, h: f32) -> f32 {
    let b = (r1 - r2) / h;
    let a = sqrt(1.0 - b * b);
    let q = vec2<f32>(length(p.xz), p.y);
    let k = dot(q, vec2<f32>(-b, a));
    if (k < 0.0) {
        return length(q) - r1;
    }
    if (k > a * h) {
        return length(q - vec2<f32>(0.0, h)) - r2;
    }
    return dot(q, vec2<f32>(a, b)) - r1;
}

// @item sd_box_frame
/// The exact frame of the box of half-extents b: its edges as bars of width t (iq's
/// sdBoxFrame with e = t / 2), the nearest of the three sets of parallel bars.
fn sd_box_frame(p_in: vec3<f32>, b: vec3<f32>, t: f32) -> f32 {
    let e = 0.5 * t;
    let p = abs(p_in) - b;
    let q = abs(p + vec3<f32>(e)) - vec3<f32>(e);
    let dx = length(max(vec3<f32>(p.x, q.y, q.z), vec3<f32>(0.0))) + min(max(p.x, max(q.y, q.z)), 0.0);
    let dy = length(max(vec3<f32>(q.x, p.y, q.z), vec3<f32>(0.0))) + min(max(q.x, max(p.y, q.z)), 0.0);
    let dz = length(max(vec3<f32>(q.x, q.y, p.z), vec3<f32>(0.0))) + min(max(q.x, max(q.y, p.z)), 0.0);
    return min(min(dx, dy), dz);
}

// @item sd_tri_prism
/// The exact equilateral triangular prism along y, half-length h, corners r from the axis with
/// one at z = r: iq's sdEquilateralTriangle (half-side r sqrt(3) / 2, his y as z) extruded by
/// his opExtrusion (his sdTriPrism is the same solid as a bound); other axes swizzle p first.
fn sd_tri_prism(p: vec3<f32>, r: f32, h: f32) -> f32 {
    let k = 1.7320508;
    let s = 0.8660254 * r;
    var q = vec2<f32>(abs(p.x) - s, p.z + 0.5 * r);
    if (q.x + k * q.y > 0.0) {
        q = vec2<f32>(q.x - k * q.y, -k * q.x - q.y) * 0.5;
    }
    let e = vec2<f32>(q.x - clamp(q.x, -2.0 * s, 0.0), q.y);
    let d = -length(e) * sign(e.y);
    let w = vec2<f32>(d, abs(p.y) - h);
    return min(max(w.x, w.y), 0.0) + length(max(w, vec2<f32>(0.0)));
}

// @item sd_capped_torus
/// The exact torus arc around y: the ring of radius ra in the xz plane, tube radius rb, within
/// the half-angle of sine s and cosine c of +z either way, with round ends (iq's
/// sdCappedTorus, his xy as xz; the floor at 0 keeps rounding from a NaN); other axes swizzle
/// p first.
fn sd_capped_torus(p: vec3<f32>, s: f32, c: f32, ra: f32, rb: f32) -> f32 {
    let q = vec2<f32>(abs(p.x), p.z);
    var k = length(q);
    if (c * q.x > s * q.y) {
        k = dot(q, vec2<f32>(s, c));
    }
    return sqrt(max(dot(p, p) + ra * ra - 2.0 * ra * k, 0.0)) - rb;
}

// @item sd_link
/// The exact chain link in the xy plane stretched along y: half rings of radius r1 at y = ±le
/// joined by straight bars, tube r2 (iq's sdLink); other axes swizzle p first.
fn sd_link(p: vec3<f32>, le: f32, r1: f32, r2: f32) -> f32 {
    let q = vec3<f32>(p.x, max(abs(p.y) - le, 0.0), p.z);
    return length(vec2<f32>(length(q.xy) - r1, q.z)) - r2;
}

// @item sd_pyramid
/// The exact pyramid on the unit square centred on the origin in the xz plane, apex at
/// (0, h, 0): iq's sdPyramid, mended below the base (the distance to the base square) and
/// inside (never above the base plane's -y); other axes swizzle p first.
fn sd_pyramid(p: vec3<f32>, h: f32) -> f32 {
    if (p.y < 0.0) {
        let b = max(abs(p.xz) - vec2<f32>(0.5), vec2<f32>(0.0));
        return length(vec3<f32>(b.x, p.y, b.y));
    }
    let m2 = h * h + 0.25;
    var w = abs(p.xz);
    if (w.y > w.x) {
        w = w.yx;
    }
    w = w - vec2<f32>(0.5);
    let q = vec3<f32>(w.y, h * p.y - 0.5 * w.x, h * w.x + 0.5 * p.y);
    let s = max(-q.x, 0.0);
    let t = clamp((q.y - 0.5 * w.y) / (m2 + 0.25), 0.0, 1.0);
    let a = m2 * (q.x + s) * (q.x + s) + q.y * q.y;
    let b = m2 * (q.x + 0.5 * t) * (q.x + 0.5 * t) + (q.y - m2 * t) * (q.y - m2 * t);
    var d2 = min(a, b);
    if (min(q.y, -q.x * m2 - q.y * 0.5) > 0.0) {
        d2 = 0.0;
    }
    let d = sqrt((d2 + q.z * q.z) / m2) * sign(max(q.z, -p.y));
    return max(d, -p.y);
}

// @item sd_gyroid
/// A distance bound to the gyroid shell of period `period` and width t: |g(w p)| / (w sqrt(3))
/// - t / 2 with w = 2 pi / period and g(q) = sin qx cos qy + sin qy cos qz + sin qz cos qx,
/// whose gradient is at most sqrt(3) long (rounded up here).
fn sd_gyroid(p: vec3<f32>, period: f32, t: f32) -> f32 {
    let w = 6.2831855 / period;
    let q = p * w;
    let g = sin(q.x) * cos(q.y) + sin(q.y) * cos(q.z) + sin(q.z) * cos(q.x);
    return abs(g) / (w * 1.7320509) - 0.5 * t;
}

// @item sd_circle
/// The exact disc of radius r in the xy plane (iq's sdCircle). This and the items below it
/// to the extrusion are the 2D shapes: exact distances in the xy plane that ignore z.
fn sd_circle(p: vec3<f32>, r: f32) -> f32 {
    return length(p.xy) - r;
}

// @item sd_rect
/// The exact rectangle of half-extents (hx, hy) in the xy plane (iq's 2D sdBox).
fn sd_rect(p: vec3<f32>, hx: f32, hy: f32) -> f32 {
    let d = abs(p.xy) - vec2<f32>(hx, hy);
    return length(max(d, vec2<f32>(0.0))) + min(max(d.x, d.y), 0.0);
}

// @item sd_round_rect
/// The exact rectangle of outer half-extents (hx, hy), corners rounded by r (iq's
/// sdRoundedBox with one radius).
fn sd_round_rect(p: vec3<f32>, hx: f32, hy: f32, r: f32) -> f32 {
    let q = abs(p.xy) - vec2<f32>(hx, hy) + vec2<f32>(r);
    return min(max(q.x, q.y), 0.0) + length(max(q, vec2<f32>(0.0))) - r;
}

// @item polygon_start
/// Where sd_polygon's unrolled fold starts: the squared distance to the first point (x0, y0)
/// and the sign +1.
fn polygon_start(p: vec3<f32>, x0: f32, y0: f32) -> vec2<f32> {
    let w = p.xy - vec2<f32>(x0, y0);
    return vec2<f32>(dot(w, w), 1.0);
}

// @item polygon_edge
/// One edge of iq's sdPolygon, from (xi, yi) to (xj, yj): the least squared distance so far
/// (acc.x) and the sign (acc.y), flipped where the edge crosses the ray from p (winding).
fn polygon_edge(p: vec3<f32>, xi: f32, yi: f32, xj: f32, yj: f32, acc: vec2<f32>) -> vec2<f32> {
    let vi = vec2<f32>(xi, yi);
    let e = vec2<f32>(xj, yj) - vi;
    let w = p.xy - vi;
    let b = w - e * clamp(dot(w, e) / dot(e, e), 0.0, 1.0);
    let k = select(0.0, 1.0, p.y >= yi) + select(0.0, 1.0, p.y < yj) + select(0.0, 1.0, e.x * w.y > e.y * w.x);
    var s = acc.y;
    if (k == 0.0 || k == 3.0) {
        s = -s;
    }
    return vec2<f32>(min(acc.x, dot(b, b)), s);
}

// @item polygon_end
/// The signed distance from sd_polygon's fold.
fn polygon_end(acc: vec2<f32>) -> f32 {
    return acc.y * sqrt(acc.x);
}

// @item sd_star
/// The exact star of n spikes with tips r out, one along +y (iq's sdStar, m from 2 to n).
fn sd_star(p: vec3<f32>, r: f32, n: f32, m: f32) -> f32 {
    let an = 3.1415927 / n;
    let en = 3.1415927 / m;
    let acs = vec2<f32>(cos(an), sin(an));
    let ecs = vec2<f32>(cos(en), sin(en));
    let x = atan2(p.x, p.y);
    let period = 2.0 * an;
    let bn = x - period * floor(x / period) - an;
    var q = length(p.xy) * vec2<f32>(cos(bn), abs(sin(bn)));
    q = q - r * acs;
    q = q + ecs * clamp(-dot(q, ecs), 0.0, r * acs.y / ecs.y);
    return length(q) * sign(q.x);
}

// @item sd_arc
/// The exact arc of radius ra opening about +y by a radians each way, rb thick either side
/// (iq's sdArc with sc = (sin a, cos a)).
fn sd_arc(p: vec3<f32>, a: f32, ra: f32, rb: f32) -> f32 {
    let sc = vec2<f32>(sin(a), cos(a));
    let q = vec2<f32>(abs(p.x), p.y);
    if (sc.y * q.x > sc.x * q.y) {
        return length(q - sc * ra) - rb;
    }
    return abs(length(q) - ra) - rb;
}

// @item op_extrude
/// A 2D distance d extruded from z = -h to z = h (iq's opExtrusion): exact where d is.
fn op_extrude(d: f32, z: f32, h: f32) -> f32 {
    let w = vec2<f32>(d, abs(z) - h);
    return min(max(w.x, w.y), 0.0) + length(max(w, vec2<f32>(0.0)));
}

// @item smooth_min
/// Polynomial smooth minimum: x = distance, y = blend factor (1 = all a).
fn smooth_min(a: f32, b: f32, k: f32) -> vec2<f32> {
    if (k <= 0.0) {
        return select(vec2<f32>(b, 0.0), vec2<f32>(a, 1.0), a < b);
    }
    let h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    return vec2<f32>(mix(b, a, h) - k * h * (1.0 - h), h);
}

// @item smooth_min_cubic
/// iq's cubic smooth minimum, his k being k / 4: x = distance, y = blend factor (1 = all a).
fn smooth_min_cubic(a: f32, b: f32, k: f32) -> vec2<f32> {
    if (k <= 0.0) {
        return select(vec2<f32>(b, 0.0), vec2<f32>(a, 1.0), a < b);
    }
    let w = 1.5 * k;
    let h = max(w - abs(a - b), 0.0) / w;
    let m = h * h * h * 0.5;
    let s = m * w * (1.0 / 3.0);
    return select(vec2<f32>(b - s, m), vec2<f32>(a - s, 1.0 - m), a < b);
}

// @item smooth_min_exp
/// iq's exponential smooth minimum, his k being k / 4, in a form that stays finite far away:
/// x = distance, y = blend factor (1 = all a).
fn smooth_min_exp(a: f32, b: f32, k: f32) -> vec2<f32> {
    if (k <= 0.0) {
        return select(vec2<f32>(b, 0.0), vec2<f32>(a, 1.0), a < b);
    }
    let q = 0.25 * k;
    let e = exp2(-abs(a - b) / q);
    let d = min(a, b) - q * log2(1.0 + e);
    let w = 1.0 / (1.0 + e);
    return select(vec2<f32>(d, 1.0 - w), vec2<f32>(d, w), a < b);
}

// @item sample_blend
/// Two samples blended by a smooth minimum m (distance, factor) of sa * a.d and sb * b.d.
fn sample_blend(a: Sample, b: Sample, m: vec2<f32>, sa: f32) -> Sample {
    let h = m.y;
    return Sample(
        sa * m.x,
        mix(b.albedo, a.albedo, h),
        mix(b.ambient, a.ambient, h),
        mix(b.diffuse, a.diffuse, h),
        mix(b.specular, a.specular, h),
        mix(b.shininess, a.shininess, h),
        mix(b.reflectance, a.reflectance, h),
    );
}

// @item op_xor
/// Exactly one of two shapes.
fn op_xor(a: f32, b: f32) -> f32 {
    return max(min(a, b), -max(a, b));
}

// @item op_union_chamfer
/// hg_sdf's fOpUnionChamfer.
fn op_union_chamfer(a: f32, b: f32, r: f32) -> f32 {
    return min(min(a, b), (a - r + b) * sqrt(0.5));
}

// @item op_intersection_chamfer
/// hg_sdf's fOpIntersectionChamfer.
fn op_intersection_chamfer(a: f32, b: f32, r: f32) -> f32 {
    return max(max(a, b), (a + r + b) * sqrt(0.5));
}

// @item op_difference_chamfer
/// hg_sdf's fOpDifferenceChamfer.
fn op_difference_chamfer(a: f32, b: f32, r: f32) -> f32 {
    return op_intersection_chamfer(a, -b, r);
}

// @item op_union_stairs
/// hg_sdf's fOpUnionStairs (paniq's version); mod spelled out as in mod_f.
fn op_union_stairs(a: f32, b: f32, r: f32, n: f32) -> f32 {
    let s = r / n;
    let u = b - r;
    let w = u - a + s;
    let m = w - 2.0 * s * floor(w / (2.0 * s));
    return min(min(a, b), 0.5 * (u + a + abs(m - s)));
}

// @item op_union_columns
/// hg_sdf's fOpUnionColumns, evaluated everywhere (hg's shortcut outside a, b < r jumps).
fn op_union_columns(a: f32, b: f32, r: f32, n: f32) -> f32 {
    let column = r * 1.4142135 / ((n - 1.0) * 2.0 + 1.4142135);
    var x = (a + b) * sqrt(0.5);
    var y = (b - a) * sqrt(0.5);
    x = x - 1.4142135 / 2.0 * r;
    x = x + column * 1.4142135;
    if (n - 2.0 * floor(n / 2.0) == 1.0) {
        y = y + column;
    }
    let size = column * 2.0;
    let w = y + column;
    y = w - size * floor(w / size) - column;
    let result = sqrt(x * x + y * y) - column;
    return min(min(min(result, x), a), b);
}

// @item op_groove
/// hg_sdf's fOpGroove.
fn op_groove(a: f32, b: f32, ra: f32, rb: f32) -> f32 {
    return max(a, min(a + ra, rb - abs(b)));
}

// @item op_tongue
/// hg_sdf's fOpTongue.
fn op_tongue(a: f32, b: f32, ra: f32, rb: f32) -> f32 {
    return min(a, max(a - ra, abs(b) - rb));
}

// @item op_pipe
/// hg_sdf's fOpPipe.
fn op_pipe(a: f32, b: f32, r: f32) -> f32 {
    return sqrt(a * a + b * b) - r;
}

// @item op_engrave
/// hg_sdf's fOpEngrave.
fn op_engrave(a: f32, b: f32, r: f32) -> f32 {
    return max(a, (a + r - abs(b)) * sqrt(0.5));
}

// @item mod_f
/// mod(x, y) = x - y * floor(x / y), spelled out so every dialect agrees.
fn mod_f(x: f32, y: f32) -> f32 {
    return x - y * floor(x / y);
}

// @item repeat_axis
/// One coordinate folded into the cell of size s centred on 0 (s = 0: unchanged).
fn repeat_axis(x: f32, s: f32) -> f32 {
    if (s <= 0.0) {
        return x;
    }
    return x - s * round(x / s);
}

// @item repeat_limited_axis
/// One coordinate folded into the nearest of n cells of size s centred on 0.
fn repeat_limited_axis(x: f32, s: f32, n: f32) -> f32 {
    if (n <= 1.0) {
        return x;
    }
    let c = (n - 1.0) * 0.5;
    let id = clamp(round(x / s + c), 0.0, n - 1.0);
    return x - s * (id - c);
}

// @item repeat_near
/// A cell-local coordinate q (cell size s) seen from the neighbouring cell on its side,
/// whose copy may be nearer when the repeated shape is not mirror-symmetric.
fn repeat_near(q: f32, s: f32) -> f32 {
    return q - s * sign(q);
}

// @item repeat_limited_near
/// Coordinate x seen from the neighbouring one of n cells of size s on its side (clamped to
/// the row, so the ends add no copies).
fn repeat_limited_near(x: f32, s: f32, n: f32) -> f32 {
    let c = (n - 1.0) * 0.5;
    let id = clamp(round(x / s + c), 0.0, n - 1.0);
    let other = clamp(id + sign(x - s * (id - c)), 0.0, n - 1.0);
    return x - s * (other - c);
}

// @item nearer_point
/// Of two points with their distances, the nearer one (a on ties).
fn nearer_point(a: vec3<f32>, da: f32, b: vec3<f32>, db: f32) -> vec3<f32> {
    return select(b, a, da <= db);
}

// @item rotate_2d
/// Rotates (x, y) by angle radians.
fn rotate_2d(q: vec2<f32>, angle: f32) -> vec2<f32> {
    let c = cos(angle);
    let s = sin(angle);
    return vec2<f32>(c * q.x - s * q.y, s * q.x + c * q.y);
}

// @item shear_norm
/// The largest singular value of [[d, a], [0, 1]] (x) and its derivative along s (y), for
/// d = d0 + d1 s and a = (alpha + beta s)(rho + s): how much a warp can stretch space
/// within s of a point.
fn shear_norm(s: f32, d0: f32, d1: f32, alpha: f32, beta: f32, rho: f32) -> vec2<f32> {
    let d = d0 + d1 * s;
    let x = alpha + beta * s;
    let a = x * (rho + s);
    let da = beta * (rho + s) + x;
    let big = d * d + a * a + 1.0;
    let q = sqrt(max(big * big - 4.0 * d * d, 1e-12));
    let g = sqrt((big + q) * 0.5);
    let dg2 = d * d1 * (1.0 + (big - 2.0) / q) + a * da * (1.0 + big / q);
    return vec2<f32>(g, dg2 / (2.0 * g));
}

// @item warp_bound
/// A warped distance d made a valid, 1-Lipschitz bound: the step s (with d's sign) that
/// solves s * lc * G(s) = |d|, G the warp's stretch within s (shear_norm). Newton's method
/// from above stays above the root; |d| / G(upper) is below it, so rays never overshoot.
fn warp_bound(d: f32, lc: f32, d0: f32, d1: f32, alpha: f32, beta: f32, rho: f32) -> f32 {
    let dd = abs(d);
    var s = dd / (lc * shear_norm(0.0, d0, d1, alpha, beta, rho).x);
    var g = lc * shear_norm(s, d0, d1, alpha, beta, rho);
    for (var i = 0; i < 4; i++) {
        let next = s - (s * g.x - dd) / (g.x + s * g.y);
        let gn = lc * shear_norm(next, d0, d1, alpha, beta, rho);
        if (next * gn.x < dd) {
            break;
        }
        s = next;
        g = gn;
    }
    return sign(d) * dd / g.x;
}

// @item elongate_point
/// The point an elongation's child sees: p moved towards the origin by up to h on each axis
/// (iq's max(abs(p) - h, 0) with p's signs kept).
fn elongate_point(p: vec3<f32>, h: vec3<f32>) -> vec3<f32> {
    return p - clamp(p, -h, h);
}

// @item elongate_distance
/// An elongation's distance from its child's d at p: inside the box -h..h a child that
/// contains its origin gains iq's min(max(q.x, max(q.y, q.z)), 0), q = abs(p) - h.
fn elongate_distance(d: f32, p: vec3<f32>, h: vec3<f32>) -> f32 {
    let q = abs(p) - h;
    return select(d, d + min(max(q.x, max(q.y, q.z)), 0.0), d < 0.0);
}

// @item mirror_plane
/// p reflected across the plane dot(p, n) = d (n of unit length) where it lies below it.
fn mirror_plane(p: vec3<f32>, n: vec3<f32>, d: f32) -> vec3<f32> {
    return p - 2.0 * min(dot(p, n) - d, 0.0) * n;
}

// @item repeat_mirrored_axis
/// One coordinate folded into the cell of size s centred on 0, mirrored in every odd cell so
/// that the fold is continuous (s = 0: unchanged); hg_sdf's pModMirror1 negated.
fn repeat_mirrored_axis(x: f32, s: f32) -> f32 {
    if (s <= 0.0) {
        return x;
    }
    let c = floor(x / s + 0.5);
    return (x - s * c) * (1.0 - 2.0 * mod_f(c, 2.0));
}

// @item polar_fold
/// A point of the plane turned by a multiple of 360 / n degrees into the sector centred on
/// its first axis, |angle| <= 180 / n (hg_sdf's pModPolar; n = 1: unchanged).
fn polar_fold(q: vec2<f32>, n: f32) -> vec2<f32> {
    if (n <= 1.0) {
        return q;
    }
    let angle = 6.2831855 / n;
    let a = mod_f(atan2(q.y, q.x) + angle * 0.5, angle) - angle * 0.5;
    return vec2<f32>(cos(a), sin(a)) * length(q);
}

// @item polar_near
/// A folded point q seen from the neighbouring one of n sectors on its side, whose copy may
/// be nearer when the repeated shape is not mirror-symmetric about its sector's centre.
fn polar_near(q: vec2<f32>, n: f32) -> vec2<f32> {
    let angle = -6.2831855 / n * sign(q.y);
    let c = cos(angle);
    let s = sin(angle);
    return vec2<f32>(c * q.x - s * q.y, s * q.x + c * q.y);
}

// @item grid_word
/// Word i of the baked grids' storage buffer read as a float (docs/host-interface.md).
fn grid_word(i: i32) -> f32 {
    return bitcast<f32>(grid_data[i]);
}

// @item grid_instance
/// The exact distance at p of baked instance `item`, whose record follows word r. kinds is
/// its grid's constant record form: 0 where all are balls (5 words: centre, radius, material
/// code), 1 otherwise (17 words: three rows of the rigid map into its frame, half sizes,
/// rounding, material code; a ball is a box of no size rounded by its radius). One form per
/// grid keeps the walk free of a branch on each instance's kind.
fn grid_instance(r: i32, item: u32, p: vec3<f32>, kinds: i32) -> f32 {
    if (kinds == 0) {
        let w = r + 5 * i32(item);
        let c = vec3<f32>(grid_word(w), grid_word(w + 1), grid_word(w + 2));
        return length(p - c) - grid_word(w + 3);
    }
    let w = r + 17 * i32(item);
    let q = vec3<f32>(
        dot(vec3<f32>(grid_word(w), grid_word(w + 1), grid_word(w + 2)), p) + grid_word(w + 3),
        dot(vec3<f32>(grid_word(w + 4), grid_word(w + 5), grid_word(w + 6)), p) + grid_word(w + 7),
        dot(vec3<f32>(grid_word(w + 8), grid_word(w + 9), grid_word(w + 10)), p) + grid_word(w + 11)
    );
    let h = vec3<f32>(grid_word(w + 12), grid_word(w + 13), grid_word(w + 14));
    return sd_box(q, h) - grid_word(w + 15);
}

// @item grid_nearest
/// Baked grid g's field at p (its block starts at word g; lo, cell, res, records and kinds
/// are its constants): the nearest instance listed in the
/// cell of q, p's nearest point of the grid, carried out by sqrt(d^2 + |p - q|^2) beyond the
/// grid, so it never exceeds the flat union's distance. y is that instance's material code
/// (its material plus 1, or 0 where it takes its union's), the last word of its record.
fn grid_nearest(p: vec3<f32>, g: i32, lo: vec3<f32>, cell: f32, res: vec3<f32>, records: i32, kinds: i32) -> vec2<f32> {
    let n = vec3<i32>(res);
    let q = clamp(p, lo, lo + res * cell);
    let c = clamp(vec3<i32>(floor((q - lo) / cell)), vec3<i32>(0), n - vec3<i32>(1));
    let k = g + 8 + c.x + n.x * (c.y + n.y * c.z);
    let items = g + 9 + n.x * n.y * n.z;
    let r = g + records;
    let end = i32(grid_data[k + 1]);
    var best = 3.0e38;
    var nearest = 0u;
    for (var i = i32(grid_data[k]); i < end; i = i + 1) {
        let item = grid_data[items + i];
        let d = grid_instance(r, item, q, kinds);
        if (d < best) {
            best = d;
            nearest = item;
        }
    }
    let e = length(p - q);
    if (e > 0.0) {
        best = sqrt(best * best + e * e);
    }
    let code = grid_data[r + select(17 * i32(nearest) + 16, 5 * i32(nearest) + 4, kinds == 0)];
    return vec2<f32>(best, f32(code));
}

// @item grid_distance
/// Baked grid g's field at p: grid_nearest's distance alone.
fn grid_distance(p: vec3<f32>, g: i32, lo: vec3<f32>, cell: f32, res: vec3<f32>, records: i32, kinds: i32) -> f32 {
    return grid_nearest(p, g, lo, cell, res, records, kinds).x;
}

// @item sample_union
fn sample_union(a: Sample, b: Sample) -> Sample {
    if (b.d < a.d) {
        return b;
    }
    return a;
}

// @item sample_intersection
fn sample_intersection(a: Sample, b: Sample) -> Sample {
    if (b.d > a.d) {
        return b;
    }
    return a;
}

// @item sample_difference
fn sample_difference(a: Sample, b: Sample) -> Sample {
    if (-b.d > a.d) {
        var s = b;
        s.d = -b.d;
        return s;
    }
    return a;
}

// @item sample_smooth
/// Smooth blend of two samples; sa and sb (±1) turn the minimum into the other operations.
fn sample_smooth(a: Sample, b: Sample, k: f32, sa: f32, sb: f32) -> Sample {
    let m = smooth_min(sa * a.d, sb * b.d, k);
    let h = m.y;
    return Sample(
        sa * m.x,
        mix(b.albedo, a.albedo, h),
        mix(b.ambient, a.ambient, h),
        mix(b.diffuse, a.diffuse, h),
        mix(b.specular, a.specular, h),
        mix(b.shininess, a.shininess, h),
        mix(b.reflectance, a.reflectance, h),
    );
}

// @item with_distance
fn with_distance(s: Sample, d: f32) -> Sample {
    var r = s;
    r.d = d;
    return r;
}

// @item distance_bands
/// Task 3's texture: colour bands every `period`, a line of `width` every `every`.
fn distance_bands(d: f32, c0: vec3<f32>, c1: vec3<f32>, period: f32, every: f32, width: f32, line: vec3<f32>) -> vec3<f32> {
    if (mod_f(d, every) < width) {
        return line;
    }
    return mix(c0, c1, mod_f(d, period) / period);
}

// @item ramp_integral
/// The integral from 0 to x of the ramp mod(s, period) / period.
fn ramp_integral(x: f32, period: f32) -> f32 {
    let r = mod_f(x, period);
    return floor(x / period) * period * 0.5 + r * r / (2.0 * period);
}

// @item line_integral
/// The integral from 0 to x of the lines: 1 where mod(s, every) < width, else 0.
fn line_integral(x: f32, every: f32, width: f32) -> f32 {
    return floor(x / every) * width + min(mod_f(x, every), width);
}

// @item distance_bands_filtered
/// `distance_bands` averaged over the distances [d - w / 2, d + w / 2] a pixel spans: the
/// ramp's and the lines' means from their integrals; below a footprint the float
/// differences cannot resolve, `distance_bands` itself.
fn distance_bands_filtered(d: f32, w: f32, c0: vec3<f32>, c1: vec3<f32>, period: f32, every: f32, width: f32, line: vec3<f32>) -> vec3<f32> {
    if (w <= 0.0001 * (1.0 + abs(d))) {
        return distance_bands(d, c0, c1, period, every, width, line);
    }
    let a = d - 0.5 * w;
    let b = d + 0.5 * w;
    let ramp = (ramp_integral(b, period) - ramp_integral(a, period)) / w;
    let cover = (line_integral(b, every, width) - line_integral(a, every, width)) / w;
    return mix(mix(c0, c1, ramp), line, cover);
}

// @item checker
fn checker(p: vec3<f32>, size: f32, a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    let c = floor(p / size);
    if (mod_f(c.x + c.y + c.z, 2.0) < 0.5) {
        return a;
    }
    return b;
}

// @item square_mean
/// The mean of the square wave (1 on even cells, -1 on odd ones) over [x - w / 2,
/// x + w / 2], from its integral; the wave itself under a thousandth of a cell.
fn square_mean(x: f32, w: f32) -> f32 {
    if (w < 0.001) {
        return 1.0 - 2.0 * mod_f(floor(x), 2.0);
    }
    return 2.0 * (abs(fract(0.5 * (x - 0.5 * w)) - 0.5) - abs(fract(0.5 * (x + 0.5 * w)) - 0.5)) / w;
}

// @item checker_filtered
/// `checker` averaged over a footprint of extent `extent` on each axis (the pixel's: the
/// sum of its two sides' absolute values): the box filter of each axis's square wave,
/// multiplied (Inigo Quilez, "Filtering the checkerboard pattern"); with no extent,
/// `checker` itself.
fn checker_filtered(p: vec3<f32>, extent: vec3<f32>, size: f32, a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {
    let w = extent / size;
    let q = p / size;
    let f = square_mean(q.x, w.x) * square_mean(q.y, w.y) * square_mean(q.z, w.z);
    return mix(b, a, 0.5 + 0.5 * f);
}

// @item hash2
/// Integer hash of a lattice point to [0, 1]; identical on every GPU and on the CPU.
fn hash2(x: i32, y: i32) -> f32 {
    var h = (u32(x) * 1597334677u) ^ (u32(y) * 3812015801u);
    h = (h ^ (h >> 16u)) * 2246822519u;
    h = h ^ (h >> 13u);
    return f32(h >> 8u) / 16777215.0;
}

// @item value_noise
fn value_noise(p: vec2<f32>) -> f32 {
    let i = floor(p);
    let f = p - i;
    let u = f * f * (vec2<f32>(3.0) - 2.0 * f);
    let x = i32(i.x);
    let y = i32(i.y);
    let a = hash2(x, y);
    let b = hash2(x + 1, y);
    let c = hash2(x, y + 1);
    let d = hash2(x + 1, y + 1);
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

// @item sky
/// A procedural cloudy blue sky, from the horizon's haze to a deeper blue overhead.
fn sky(rd: vec3<f32>) -> vec3<f32> {
    let up = clamp(rd.y, 0.0, 1.0);
    var col = mix(vec3<f32>(0.72, 0.82, 0.94), vec3<f32>(0.22, 0.45, 0.85), sqrt(up));
    if (rd.y > 0.0) {
        let uv = rd.xz / (rd.y + 0.2) * 2.0;
        var n = 0.0;
        var amp = 0.5;
        var q = uv;
        for (var i = 0; i < 4; i = i + 1) {
            n = n + amp * value_noise(q);
            q = q * 2.03 + vec2<f32>(17.1, 9.3);
            amp = amp * 0.5;
        }
        let cover = smoothstep(0.45, 0.8, n) * smoothstep(0.0, 0.25, rd.y);
        col = mix(col, vec3<f32>(1.0), cover);
    } else {
        col = mix(col, vec3<f32>(0.55, 0.6, 0.65), clamp(-rd.y * 4.0, 0.0, 1.0));
    }
    return col;
}

// @item box_span
/// The part (t_in, t_out) of the ray ro + t rd, 0 <= t <= MAX_DISTANCE, inside the box
/// lo..hi; t_in > t_out when the ray misses it.
fn box_span(ro: vec3<f32>, rd: vec3<f32>, lo: vec3<f32>, hi: vec3<f32>) -> vec2<f32> {
    var span = vec2<f32>(0.0, MAX_DISTANCE);
    for (var i = 0; i < 3; i = i + 1) {
        if (abs(rd[i]) < 1e-9) {
            if (ro[i] < lo[i] || ro[i] > hi[i]) {
                return vec2<f32>(1.0, 0.0);
            }
        } else {
            let a = (lo[i] - ro[i]) / rd[i];
            let b = (hi[i] - ro[i]) / rd[i];
            span = vec2<f32>(max(span.x, min(a, b)), min(span.y, max(a, b)));
        }
    }
    return span;
}

// @item box_floor
/// The least excess over the box lo..hi of ro + t' rd, divided by t', for t' in t..end.
/// Each side's excess, a + s t', gives a / t' + s, monotonic in t', so its least value is at
/// t or end; the excess is the largest side's.
fn box_floor(ro: vec3<f32>, rd: vec3<f32>, t: f32, end: f32, lo: vec3<f32>, hi: vec3<f32>) -> f32 {
    let a = lo - ro;
    let b = ro - hi;
    let it = 1.0 / t;
    let ie = 1.0 / end;
    let near = max(min(a * it, a * ie) - rd, min(b * it, b * ie) + rd);
    return max(near.x, max(near.y, near.z));
}

// @item plane_floor
/// The lesser of f and the least value of the plane's field dot(p, n) - d divided by t',
/// for t' in t..end.
fn plane_floor(f: f32, ro: vec3<f32>, rd: vec3<f32>, t: f32, end: f32, n: vec3<f32>, d: f32) -> f32 {
    let a = dot(ro, n) - d;
    return min(f, min(a * (1.0 / t), a * (1.0 / end)) + dot(rd, n));
}

// @item empty_span
/// The span of a ray that meets nothing to march.
fn empty_span() -> vec2<f32> {
    return vec2<f32>(1.0, 0.0);
}

// @item plane_hit
/// The nearer of t and where the ray comes within HIT_EPSILON / 2 of the solid below the
/// plane dot(p, n) = d, as a march would stop (0 when it starts inside).
fn plane_hit(t: f32, ro: vec3<f32>, rd: vec3<f32>, n: vec3<f32>, d: f32) -> f32 {
    let height = dot(ro, n) - d;
    if (height <= 0.0) {
        return 0.0;
    }
    let along = dot(rd, n);
    if (along < 0.0) {
        return min(t, max(height - 0.5 * HIT_EPSILON, 0.0) / -along);
    }
    return t;
}

// @item camera_ray
/// The unit ray through pixel `frag` (top-left origin, pixel centres at .5) of a look-at
/// camera with world up +Y and vertical field of view `fov_y`.
fn camera_ray(frag: vec2<f32>, resolution: vec2<f32>, eye: vec3<f32>, look_at: vec3<f32>, fov_y: f32) -> vec3<f32> {
    let forward = normalize(look_at - eye);
    var right = cross(forward, vec3<f32>(0.0, 1.0, 0.0));
    if (length(right) < 1e-4) {
        // Looking straight up or down: keep +X to the right.
        right = cross(forward, vec3<f32>(0.0, 0.0, sign(forward.y)));
    }
    right = normalize(right);
    let up = cross(right, forward);
    let ndc = vec2<f32>(2.0 * frag.x - resolution.x, resolution.y - 2.0 * frag.y) / resolution.y;
    let h = tan(0.5 * fov_y);
    return normalize(forward + h * (ndc.x * right + ndc.y * up));
}

// @item apply_fog
/// Exponential fog: what is left of `col` seen through distance `t` of fog of `density`
/// (Beer-Lambert), the rest the fog's colour.
fn apply_fog(col: vec3<f32>, t: f32, density: f32, fog_color: vec3<f32>) -> vec3<f32> {
    return mix(col, fog_color, 1.0 - exp(-density * t));
}

// @item surface_step
/// Where the neighbouring pixel's ray `rd2` from the eye meets the tangent plane of the hit
/// p (normal n), as a step from p: one side of the pixel's footprint (ray differentials).
/// No longer than the eye's distance, so grazing rays keep a finite footprint.
fn surface_step(eye: vec3<f32>, p: vec3<f32>, n: vec3<f32>, rd2: vec3<f32>) -> vec3<f32> {
    let reach = length(p - eye);
    let s = eye + rd2 * (dot(n, p - eye) / min(dot(n, rd2), -0.000001)) - p;
    let l = length(s);
    if (l > reach) {
        return s * (reach / l);
    }
    return s;
}

// @item tonemap_reinhard
/// Reinhard's tone curve, x / (1 + x) per channel.
fn tonemap_reinhard(col: vec3<f32>) -> vec3<f32> {
    let c = max(col, vec3<f32>(0.0));
    return c / (vec3<f32>(1.0) + c);
}

// @item tonemap_aces
/// Narkowicz's 2015 fit of the ACES filmic tone curve, per channel, clamped to 0..1.
fn tonemap_aces(col: vec3<f32>) -> vec3<f32> {
    let c = max(col, vec3<f32>(0.0));
    let curve = (c * (2.51 * c + vec3<f32>(0.03))) / (c * (2.43 * c + vec3<f32>(0.59)) + vec3<f32>(0.14));
    return clamp(curve, vec3<f32>(0.0), vec3<f32>(1.0));
}

// @item srgb_encode
/// The sRGB transfer curve (IEC 61966-2-1) from linear light to display values, per channel.
fn srgb_encode(col: vec3<f32>) -> vec3<f32> {
    let lo = col * 12.92;
    let hi = 1.055 * pow(max(col, vec3<f32>(0.0031308)), vec3<f32>(1.0 / 2.4)) - vec3<f32>(0.055);
    return mix(hi, lo, step(col, vec3<f32>(0.0031308)));
}

// @item aa_offset
/// Sample i of n in a pixel, as an offset from its centre: x in n even steps, y by the
/// golden ratio, so no two samples share a row or a column (n = 1: the centre itself).
fn aa_offset(i: i32, n: i32) -> vec2<f32> {
    let k = f32(i);
    return vec2<f32>((k + 0.5) / f32(n) - 0.5, fract(0.5 + k * 0.618034) - 0.5);
}

// @phase scene
// Everything below calls the generated sdf_scene.

// @item march @naive
/// Sphere tracing: x = distance travelled (negative on a miss), y = steps taken.
fn march(ro: vec3<f32>, rd: vec3<f32>) -> vec2<f32> {
    var t = 0.0;
    for (var i = 0; i < MAX_STEPS; i = i + 1) {
        let d = sdf_scene(ro + rd * t);
        if (d < HIT_EPSILON) {
            return vec2<f32>(t, f32(i + 1));
        }
        t = t + d;
        if (t > MAX_DISTANCE) {
            return vec2<f32>(-1.0, f32(i + 1));
        }
    }
    return vec2<f32>(-1.0, f32(MAX_STEPS));
}

// @item march @fast
/// Sphere tracing between entering and leaving the bound of the scene's non-plane parts
/// (`scene_span`), stopping at the nearest plane (`scene_planes`, met exactly), and hitting
/// once the distance is below `cone * t` (PIXEL_CONE; or HIT_EPSILON if larger). With RELAX
/// above 1 each step is over-relaxed by the factor a locally planar surface allows, estimated
/// from the last two distances (Bálint and Valasek 2018; at most RELAX), and kept only where
/// the unbounding spheres of its two ends overlap, so no surface is stepped over; otherwise
/// the plain step is taken instead (Keinert et al. 2014). The rejected sample's own sphere is
/// free space too: once the plain steps' spheres reach it, the march goes on from it instead
/// of stepping through it again. x = distance travelled (negative on a miss), y = steps taken.
fn march(ro: vec3<f32>, rd: vec3<f32>, cone: f32) -> vec2<f32> {
    let plane = scene_planes(ro, rd);
    let span = scene_span(ro, rd);
    let end = min(span.y, plane);
    var t = span.x;
    // The factor of the step that led to t; 0 after a fallback, whose next step is plain.
    var omega = 1.0;
    var last_t = t;
    var last_d = 0.0;
    // The last rejected sample, (t, d); d < 0: none, or one too near a surface to go on from.
    var gap = vec2<f32>(0.0, -1.0);
    var steps = 1;
    if (t <= end) {
        for (var i = 0; i < MAX_STEPS; i = i + 1) {
            steps = i + 1;
            var d = sdf_scene(ro + rd * t);
            let hit = max(HIT_EPSILON, cone * t);
            if (omega > 1.0 && (d < 0.0 || d + last_d < t - last_t)) {
                // The unbounding spheres no longer overlap: take the plain step instead.
                gap = vec2<f32>(t, select(-1.0, d, d >= hit));
                t = last_t + last_d;
                omega = 0.0;
                continue;
            }
            if (d < hit) {
                return vec2<f32>(t, f32(steps));
            }
            if (gap.y > 0.0 && t + d >= gap.x - gap.y) {
                if (t < gap.x && t + d < gap.x + gap.y) {
                    // This sphere reaches the rejected sample's: the ray is free up to its far
                    // side, so step on from there, estimating the slope between the two.
                    last_t = t;
                    last_d = d;
                    t = gap.x;
                    d = gap.y;
                    omega = 1.0;
                }
                gap.y = -1.0;
            }
            var w = 1.0;
            if (RELAX > 1.0 && i > 0 && omega > 0.0) {
                // Along a plane the distance changes by `slope` per unit, and the largest
                // step whose end sphere still overlaps this one is 2d / (1 - slope).
                let slope = clamp((d - last_d) / (t - last_t), -1.0, 0.999);
                w = min(1.0 + 0.9 * (2.0 / (1.0 - slope) - 1.0), RELAX);
            }
            last_t = t;
            last_d = d;
            omega = w;
            t = t + w * d;
            if (t > end) {
                if (w > 1.0) {
                    // Past the end by an over-relaxed step, unverified: take the plain one.
                    t = last_t + last_d;
                    omega = 0.0;
                    if (t <= end) {
                        continue;
                    }
                }
                break;
            }
        }
        if (t <= end) {
            return vec2<f32>(-1.0, f32(MAX_STEPS));
        }
    }
    if (plane <= MAX_DISTANCE) {
        return vec2<f32>(plane, f32(steps));
    }
    return vec2<f32>(-1.0, f32(steps));
}
// @item scene_normal @central
/// The surface normal by central differences of the field.
fn scene_normal(p: vec3<f32>) -> vec3<f32> {
    let e = vec2<f32>(NORMAL_EPSILON, 0.0);
    return normalize(vec3<f32>(
        sdf_scene(p + e.xyy) - sdf_scene(p - e.xyy),
        sdf_scene(p + e.yxy) - sdf_scene(p - e.yxy),
        sdf_scene(p + e.yyx) - sdf_scene(p - e.yyx),
    ));
}

// @item scene_normal @tetra
/// The surface normal from four samples at the corners of a tetrahedron (two fewer field
/// evaluations than central differences).
fn scene_normal(p: vec3<f32>) -> vec3<f32> {
    let k = vec2<f32>(1.0, -1.0);
    let e = NORMAL_EPSILON;
    return normalize(
        k.xyy * sdf_scene(p + k.xyy * e) + k.yyx * sdf_scene(p + k.yyx * e)
            + k.yxy * sdf_scene(p + k.yxy * e) + k.xxx * sdf_scene(p + k.xxx * e),
    );
}

// @item count_shadow_step @uncounted
/// The statistics hook: the step-statistics build counts each shadow-ray step here.
fn count_shadow_step() {
}

// @item count_shadow_step @counted
/// Step statistics: the shadow-ray steps this invocation took.
var<private> SHADOW_STEPS_TAKEN: f32 = 0.0;

/// The statistics hook: counts one shadow-ray step.
fn count_shadow_step() {
    SHADOW_STEPS_TAKEN = SHADOW_STEPS_TAKEN + 1.0;
}

// @item shadow_ray
/// A hard shadow: all or nothing.
const SHADOW_HARD: i32 = 0;
/// The lecture's soft shadow: the smallest k * h / t seen along the shadow ray.
const SHADOW_SOFT: i32 = 1;
/// The 2018 soft shadow, which estimates the closest approach between samples.
const SHADOW_SOFT_IMPROVED: i32 = 2;

/// How much of the light at maxt along rd reaches ro (0 = none), for a shadow of kind
/// SHADOW_HARD, SHADOW_SOFT or SHADOW_SOFT_IMPROVED (sharpness k). Every call passes its
/// kind as a constant and SHADOW_EXIT is one, so each call compiles to one plain loop.
/// With SHADOW_EXIT (the fast lights), planes block the light, a soft shadow stops once
/// fully dark, and a hard one stops where it leaves the scene's bound, beyond which nothing
/// blocks the light. A soft one does not stop there: passing beside the bound, k * h / t
/// still falls, and that is the penumbra. It stops where scene_floor shows that no later
/// sample can lower it, which leaves its value as it was.
fn shadow_ray(ro: vec3<f32>, rd: vec3<f32>, maxt: f32, k: f32, kind: i32) -> f32 {
    var end = maxt;
    if (SHADOW_EXIT) {
        if (scene_planes(ro, rd) < maxt) {
            return 0.0;
        }
        if (kind == SHADOW_HARD) {
            end = min(maxt, scene_span(ro, rd).y);
        }
    }
    var res = 1.0;
    var t = SHADOW_START;
    var ph = 1e20;
    for (var i = 0; i < SHADOW_STEPS; i = i + 1) {
        if (t >= end) {
            break;
        }
        count_shadow_step();
        let h = sdf_scene(ro + rd * t);
        if (h < HIT_EPSILON) {
            return 0.0;
        }
        if (kind == SHADOW_SOFT) {
            res = min(res, k * h / t);
        } else if (kind == SHADOW_SOFT_IMPROVED) {
            // The closest approach between this sample and the previous one, ph back, is
            // put y back from here at distance d. Where the field grows fast (y > ph, as on
            // a ray moving straight away from a surface or an edge) that point fell behind
            // the previous sample at almost distance 0, which the samples contradict: a dark
            // spot on a lit surface. Clamped to the previous sample, d >= ph there and
            // t - y > 0.
            let y = min(h * h / (2.0 * ph), ph);
            let d = sqrt(max(h * h - y * y, 0.0));
            res = min(res, k * d / (t - y));
            ph = h;
        }
        if (SHADOW_EXIT && res < SHADOW_DARK) {
            return 0.0;
        }
        if (SHADOW_EXIT && kind != SHADOW_HARD) {
            // No later sample can lower res: each is at least k * f (the 2018 estimate at
            // least 1 / sqrt(2) of that), and far enough not to hit.
            let f = scene_floor(ro, rd, t, end);
            let share = select(0.70710677, 1.0, kind == SHADOW_SOFT);
            if (k * share * f >= res && f * t >= HIT_EPSILON) {
                break;
            }
        }
        t = t + h;
    }
    return clamp(res, 0.0, 1.0);
}

// @item blinn_phong
/// Diffuse plus Blinn-Phong specular for unit normal n, view v and light direction l.
fn blinn_phong(n: vec3<f32>, v: vec3<f32>, l: vec3<f32>, s: Sample) -> vec3<f32> {
    let diff = max(dot(n, l), 0.0);
    if (diff <= 0.0) {
        return vec3<f32>(0.0);
    }
    let h = normalize(l + v);
    let spec = pow(max(dot(n, h), 0.0), s.shininess);
    return s.albedo * (s.diffuse * diff) + vec3<f32>(s.specular * spec);
}

// @item spot_cone
/// 1 inside the cone, 0 outside, smooth across the soft edge.
fn spot_cone(to_light: vec3<f32>, direction: vec3<f32>, cos_outer: f32, cos_inner: f32) -> f32 {
    return smoothstep(cos_outer, cos_inner, dot(-to_light, direction));
}

// @item sky_light
/// Diffuse light from the whole sky above (a hemisphere light): full on a surface facing
/// up, half on a wall, none facing straight down.
fn sky_light(n: vec3<f32>, s: Sample) -> vec3<f32> {
    return s.albedo * (s.diffuse * (0.5 + 0.5 * n.y));
}

// @item ambient_occlusion
/// Ambient occlusion (Inigo Quilez's calcAO, "the classic 5-tap SDF AO"): the field at five
/// points 0.01 to 0.01 + radius along the normal, where an unoccluded open surface would
/// read their height; what is missing, each tap weighted 0.95 times the last, darkens by
/// `strength`. 1 = open, 0 = fully occluded.
fn ambient_occlusion(p: vec3<f32>, n: vec3<f32>, radius: f32, strength: f32) -> f32 {
    var occ = 0.0;
    var weight = 1.0;
    for (var i = 0; i < 5; i = i + 1) {
        let h = 0.01 + radius * f32(i) / 4.0;
        let d = sdf_scene(p + n * h);
        occ = occ + (h - d) * weight;
        weight = weight * 0.95;
    }
    return clamp(1.0 - strength * occ, 0.0, 1.0);
}

// @item primary_hit @naive
/// The primary ray's march, as `shade_pixel` marches it: x = distance (negative on a
/// miss), y = steps.
fn primary_hit(eye: vec3<f32>, rd: vec3<f32>, fov_y: f32, resolution: vec2<f32>) -> vec2<f32> {
    return march(eye, rd);
}

// @item primary_hit @fast
/// The primary ray's march, as `shade_pixel` marches it: x = distance (negative on a
/// miss), y = steps.
fn primary_hit(eye: vec3<f32>, rd: vec3<f32>, fov_y: f32, resolution: vec2<f32>) -> vec2<f32> {
    return march(eye, rd, PIXEL_CONE * tan(0.5 * fov_y) / resolution.y);
}

// @item bounce_hit @naive
/// A mirror ray's march from a surface: x = distance (negative on a miss), y = steps.
fn bounce_hit(ro: vec3<f32>, rd: vec3<f32>) -> vec2<f32> {
    return march(ro, rd);
}

// @item bounce_hit @fast
/// A mirror ray's march from a surface: x = distance (negative on a miss), y = steps.
fn bounce_hit(ro: vec3<f32>, rd: vec3<f32>) -> vec2<f32> {
    return march(ro, rd, 0.0);
}

// @phase lights
// Everything below calls the generated scene_lights and scene_background.

// @item shade_pixel @naive @plain
/// The colour of the ray through `frag`: shaded surface, sky, or the step count.
fn shade_pixel(frag: vec2<f32>, resolution: vec2<f32>, eye: vec3<f32>, look_at: vec3<f32>, fov_y: f32, view_mode: i32) -> vec4<f32> {
    let rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    let hit = march(eye, rd);
    if (view_mode == 1) {
        let g = clamp(hit.y / STEP_VIEW_SCALE, 0.0, 1.0);
        return vec4<f32>(g, g, g, 1.0);
    }
    if (hit.x < 0.0) {
        return vec4<f32>(scene_background(rd), 1.0);
    }
    let p = eye + rd * hit.x;
    let n = scene_normal(p);
    let s = sample_scene(p);
    let col = s.albedo * s.ambient + scene_lights(p, n, -rd, s);
    return vec4<f32>(clamp(col, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}

// @item shade_pixel @fast @plain
/// The colour of the ray through `frag`: shaded surface, sky, or the step count.
fn shade_pixel(frag: vec2<f32>, resolution: vec2<f32>, eye: vec3<f32>, look_at: vec3<f32>, fov_y: f32, view_mode: i32) -> vec4<f32> {
    let rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    let hit = march(eye, rd, PIXEL_CONE * tan(0.5 * fov_y) / resolution.y);
    if (view_mode == 1) {
        let g = clamp(hit.y / STEP_VIEW_SCALE, 0.0, 1.0);
        return vec4<f32>(g, g, g, 1.0);
    }
    if (hit.x < 0.0) {
        return vec4<f32>(scene_background(rd), 1.0);
    }
    let p = eye + rd * hit.x;
    let n = scene_normal(p);
    let s = sample_scene(p);
    let col = s.albedo * s.ambient + scene_lights(p, n, -rd, s);
    return vec4<f32>(clamp(col, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}

// @item pixel_steps @naive
/// The primary ray's step count at `frag`, for step statistics.
fn pixel_steps(frag: vec2<f32>, resolution: vec2<f32>, eye: vec3<f32>, look_at: vec3<f32>, fov_y: f32) -> f32 {
    return march(eye, camera_ray(frag, resolution, eye, look_at, fov_y)).y;
}

// @item pixel_steps @fast
/// The primary ray's step count at `frag`, for step statistics.
fn pixel_steps(frag: vec2<f32>, resolution: vec2<f32>, eye: vec3<f32>, look_at: vec3<f32>, fov_y: f32) -> f32 {
    let rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    return march(eye, rd, PIXEL_CONE * tan(0.5 * fov_y) / resolution.y).y;
}

// @item reflected_color
/// What a mirror at p (normal n) shows of the ray rd arriving there: the scene along the
/// reflected ray, lit as the plain shading lights it (no further bounce), or the sky.
fn reflected_color(p: vec3<f32>, n: vec3<f32>, rd: vec3<f32>) -> vec3<f32> {
    let r = reflect(rd, n);
    let o = p + n * SHADOW_START;
    let hit = bounce_hit(o, r);
    if (hit.x < 0.0) {
        return scene_background(r);
    }
    let q = o + r * hit.x;
    let nq = scene_normal(q);
    let s = sample_scene(q);
    return s.albedo * s.ambient + scene_lights(q, nq, -r, s);
}

// @item mirror_bounce
/// `col` with the mirror image mixed in by `reflectance`; the reflection's textures are not
/// filtered.
fn mirror_bounce(col: vec3<f32>, p: vec3<f32>, n: vec3<f32>, rd: vec3<f32>, reflectance: f32) -> vec3<f32> {
    if (reflectance <= 0.0) {
        return col;
    }
    FOOTPRINT_X = vec3<f32>(0.0);
    FOOTPRINT_Y = vec3<f32>(0.0);
    return mix(col, reflected_color(p, n, rd), reflectance);
}

// @phase finish
// Everything below calls the generated scene_mirror.

// @item finished_color
/// The colour of one ray of a scene with finishing settings (docs/rendering.md, "Finishing
/// the picture"): the plain shading with the ambient term occluded and textures filtered
/// over the footprint that the neighbouring pixels' rays rdx and rdy mark out, the mirror
/// bounce, then the scene's fog and output transform (exposure, tone curve, sRGB),
/// clamped to 0..1.
fn finished_color(eye: vec3<f32>, rd: vec3<f32>, t: f32, rdx: vec3<f32>, rdy: vec3<f32>) -> vec3<f32> {
    if (t < 0.0) {
        return clamp(scene_output(scene_background(rd)), vec3<f32>(0.0), vec3<f32>(1.0));
    }
    let p = eye + rd * t;
    let n = scene_normal(p);
    FOOTPRINT_X = scene_footprint(eye, p, n, rdx);
    FOOTPRINT_Y = scene_footprint(eye, p, n, rdy);
    let s = sample_scene(p);
    let lit = s.albedo * (s.ambient * scene_occlusion(p, n)) + scene_lights(p, n, -rd, s);
    let col = scene_mirror(lit, p, n, rd, s.reflectance);
    return clamp(scene_output(scene_fog(col, t)), vec3<f32>(0.0), vec3<f32>(1.0));
}

// @item shade_pixel @finished
/// The colour of the pixel at `frag` of a scene with finishing settings, or its step count.
fn shade_pixel(frag: vec2<f32>, resolution: vec2<f32>, eye: vec3<f32>, look_at: vec3<f32>, fov_y: f32, view_mode: i32) -> vec4<f32> {
    let rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    let hit = primary_hit(eye, rd, fov_y, resolution);
    if (view_mode == 1) {
        let g = clamp(hit.y / STEP_VIEW_SCALE, 0.0, 1.0);
        return vec4<f32>(g, g, g, 1.0);
    }
    if (AA_SAMPLES == 1) {
        let rdx = camera_ray(frag + vec2<f32>(1.0, 0.0), resolution, eye, look_at, fov_y);
        let rdy = camera_ray(frag + vec2<f32>(0.0, 1.0), resolution, eye, look_at, fov_y);
        return vec4<f32>(finished_color(eye, rd, hit.x, rdx, rdy), 1.0);
    }
    // Supersampling: the mean of AA_SAMPLES finished rays spread over the pixel.
    var col = vec3<f32>(0.0);
    for (var i = 0; i < AA_SAMPLES; i = i + 1) {
        let f = frag + aa_offset(i, AA_SAMPLES);
        let ray = camera_ray(f, resolution, eye, look_at, fov_y);
        let rdx = camera_ray(f + vec2<f32>(1.0, 0.0), resolution, eye, look_at, fov_y);
        let rdy = camera_ray(f + vec2<f32>(0.0, 1.0), resolution, eye, look_at, fov_y);
        col = col + finished_color(eye, ray, primary_hit(eye, ray, fov_y, resolution).x, rdx, rdy);
    }
    return vec4<f32>(col / f32(AA_SAMPLES), 1.0);
}
