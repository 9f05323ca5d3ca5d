// sdfc runtime prelude (GLSL, shared by every dialect), generated from prelude.wgsl by
// crates/sdfc-codegen/src/prelude/translate.rs: do not edit; change prelude.wgsl and run
// `UPDATE_PRELUDE=1 cargo test -p sdfc-codegen prelude`. Each `// @item NAME` section is
// emitted only when the generated code uses NAME.

// @item Sample
/// A distance with the surface that produced it.
struct Sample {
    float d;
    vec3 albedo;
    float ambient;
    float diffuse;
    float specular;
    float shininess;
    float reflectance;
};

// @item FOOTPRINT_X
/// The step on the shaded surface to where the next pixel's ray across meets it, for
/// texture filtering; zero where nothing is filtered.
vec3 FOOTPRINT_X = vec3(0.0);

// @item FOOTPRINT_Y
/// The same step to where the next pixel's ray down meets the surface.
vec3 FOOTPRINT_Y = vec3(0.0);

// @item sd_sphere
float sd_sphere(vec3 p, float r) {
    return length(p) - r;
}

// @item sd_box
/// The exact ("linear") box of half-extents h.
float sd_box(vec3 p, vec3 h) {
    vec3 q = abs(p) - h;
    return length(max(q, vec3(0.0))) + min(max(q.x, max(q.y, q.z)), 0.0);
}

// @item sd_cheap_box
/// The tick's non-linear box: a bound, not the distance, off the faces.
float sd_cheap_box(vec3 p, vec3 h) {
    vec3 q = abs(p) - h;
    return max(q.x, max(q.y, q.z));
}

// @item sd_round_box
float sd_round_box(vec3 p, vec3 h, float r) {
    return sd_box(p, h - vec3(r)) - r;
}

// @item sd_plane
float sd_plane(vec3 p, vec3 n, float offset) {
    return dot(p, n) - offset;
}

// @item sd_torus
/// A torus around the y axis; other axes swizzle p first.
float sd_torus(vec3 p, float major, float minor) {
    return length(vec2(length(p.xz) - major, p.y)) - minor;
}

// @item sd_cylinder
float sd_cylinder(vec3 p, float r, float h) {
    vec2 d = abs(vec2(length(p.xz), p.y)) - vec2(r, h);
    return min(max(d.x, d.y), 0.0) + length(max(d, vec2(0.0)));
}

// @item sd_capsule
float sd_capsule(vec3 p, float r, float h) {
    vec3 q = vec3(p.x, p.y - clamp(p.y, -h, h), p.z);
    return length(q) - r;
}

// @item sd_ellipsoid
/// A bound (exact only for spheres): |p / r| - 1 scaled by the smallest radius.
float sd_ellipsoid(vec3 p, vec3 r) {
    return (length(p / r) - 1.0) * min(r.x, min(r.y, r.z));
}

// @item sd_octahedron
/// The exact regular octahedron with vertices s from the centre on the axes (iq's exact
/// sdOctahedron): the face plane's distance where the nearest point is on a face, else the
/// nearest edge's.
float sd_octahedron(vec3 p_in, float s) {
    vec3 p = abs(p_in);
    float m = p.x + p.y + p.z - s;
    vec3 q = p;
    if (3.0 * p.x < m) {
        q = p;
    } else if (3.0 * p.y < m) {
        q = p.yzx;
    } else if (3.0 * p.z < m) {
        q = p.zxy;
    } else {
        return m * 0.57735027;
    }
    float k = clamp(0.5 * (q.z - q.y + s), 0.0, s);
    return length(vec3(q.x, q.y - s + k, q.z - k));
}

// @item sd_hex_prism
/// The exact hexagonal prism along y, inradius r, half-length h, corners along x (iq's
/// sdHexPrism with its z axis as y); other axes swizzle p first.
float sd_hex_prism(vec3 p, float r, float h) {
    vec3 k = vec3(-0.8660254, 0.5, 0.57735027);
    vec3 a = abs(p);
    vec2 c = a.xz;
    c = c - 2.0 * min(dot(k.xy, c), 0.0) * k.xy;
    vec2 side = c - vec2(clamp(c.x, -k.z * r, k.z * r), r);
    vec2 d = vec2(length(side) * sign(c.y - r), a.y - h);
    return min(max(d.x, d.y), 0.0) + length(max(d, vec2(0.0)));
}

// @item sd_segment
/// The exact capsule of radius r around the segment from a to b (iq's sdCapsule); a sphere
/// where a = b, whose h is then 0.
float sd_segment(vec3 p, vec3 a, vec3 b, float r) {
    vec3 pa = p - a;
    vec3 ba = b - a;
    float h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-30), 0.0, 1.0);
    return length(pa - ba * h) - r;
}

// @item sd_cylinder_between
/// The exact capped cylinder of radius r from cap centre a to cap centre b, a != b (iq's
/// arbitrary sdCappedCylinder): squared distances scaled by |b - a|², one square root.
float sd_cylinder_between(vec3 p, vec3 a, vec3 b, float r) {
    vec3 ba = b - a;
    vec3 pa = p - a;
    float baba = dot(ba, ba);
    float paba = dot(pa, ba);
    float x = length(pa * baba - ba * paba) - r * baba;
    float y = abs(paba - baba * 0.5) - baba * 0.5;
    float x2 = x * x;
    float y2 = y * y * baba;
    float d = (x > 0.0 ? x2 : 0.0) + (y > 0.0 ? y2 : 0.0);
    if (max(x, y) < 0.0) {
        d = -min(x2, y2);
    }
    return sign(d) * sqrt(abs(d)) / baba;
}

// @item sd_capped_cone
/// The exact frustum along y of half-length h, radius r1 at -h and r2 at +h (iq's
/// sdCappedCone); other axes swizzle p first.
float sd_capped_cone(vec3 p, float h, float r1, float r2) {
    vec2 q = vec2(length(p.xz), p.y);
    vec2 k1 = vec2(r2, h);
    vec2 k2 = vec2(r2 - r1, 2.0 * h);
    vec2 ca = vec2(q.x - min(q.x, q.y < 0.0 ? r1 : r2), abs(q.y) - h);
    vec2 cb = q - k1 + k2 * clamp(dot(k1 - q, k2) / dot(k2, k2), 0.0, 1.0);
    float s = cb.x < 0.0 && ca.y < 0.0 ? -1.0 : 1.0;
    return s * sqrt(min(dot(ca, ca), dot(cb, cb)));
}

// @item sd_cone
/// The exact cone with its tip at the origin and its base at y = -h, half-angle of sine s and
/// cosine c (iq's exact sdCone(p, c, h)); other axes swizzle p first.
float sd_cone(vec3 p, float s, float c, float h) {
    vec2 q = h * vec2(s / c, -1.0);
    vec2 w = vec2(length(p.xz), p.y);
    vec2 a = w - q * clamp(dot(w, q) / dot(q, q), 0.0, 1.0);
    vec2 b = w - q * vec2(clamp(w.x / q.x, 0.0, 1.0), 1.0);
    float k = sign(q.y);
    float d = min(dot(a, a), dot(b, b));
    float inside = max(k * (w.x * q.y - w.y * q.x), k * (w.y - q.y));
    return sqrt(d) * sign(inside);
}

// @item sd_round_cone
/// The exact hull of spheres r1 at the origin and r2 at y = h, h > |r1 - r2| (iq's
/// sdRoundCone); other axes swizzle p first.
float sd_round_cone(vec3 p, float r1, float r2, float h) {
    float b = (r1 - r2) / h;
    float a = sqrt(1.0 - b * b);
    vec2 q = vec2(length(p.xz), p.y);
    float k = dot(q, vec2(-b, a));
    if (k < 0.0) {
        return length(q) - r1;
    }
    if (k > a * h) {
        return length(q - vec2(0.0, h)) - r2;
    }
    return dot(q, vec2(a, b)) - r1;
}

// @item sd_box_frame
/// The exact frame of the box of half-extents b: its edges as bars of width t (iq's
/// sdBoxFrame with e = t / 2), the nearest of the three sets of parallel bars.
float sd_box_frame(vec3 p_in, vec3 b, float t) {
    float e = 0.5 * t;
    vec3 p = abs(p_in) - b;
    vec3 q = abs(p + vec3(e)) - vec3(e);
    float dx = length(max(vec3(p.x, q.y, q.z), vec3(0.0))) + min(max(p.x, max(q.y, q.z)), 0.0);
    float dy = length(max(vec3(q.x, p.y, q.z), vec3(0.0))) + min(max(q.x, max(p.y, q.z)), 0.0);
    float dz = length(max(vec3(q.x, q.y, p.z), vec3(0.0))) + min(max(q.x, max(q.y, p.z)), 0.0);
    return min(min(dx, dy), dz);
}

// @item sd_tri_prism
/// The exact equilateral triangular prism along y, half-length h, corners r from the axis with
/// one at z = r: iq's sdEquilateralTriangle (half-side r sqrt(3) / 2, his y as z) extruded by
/// his opExtrusion (his sdTriPrism is the same solid as a bound); other axes swizzle p first.
float sd_tri_prism(vec3 p, float r, float h) {
    float k = 1.7320508;
    float s = 0.8660254 * r;
    vec2 q = vec2(abs(p.x) - s, p.z + 0.5 * r);
    if (q.x + k * q.y > 0.0) {
        q = vec2(q.x - k * q.y, -k * q.x - q.y) * 0.5;
    }
    vec2 e = vec2(q.x - clamp(q.x, -2.0 * s, 0.0), q.y);
    float d = -length(e) * sign(e.y);
    vec2 w = vec2(d, abs(p.y) - h);
    return min(max(w.x, w.y), 0.0) + length(max(w, vec2(0.0)));
}

// @item sd_capped_torus
/// The exact torus arc around y: the ring of radius ra in the xz plane, tube radius rb, within
/// the half-angle of sine s and cosine c of +z either way, with round ends (iq's
/// sdCappedTorus, his xy as xz; the floor at 0 keeps rounding from a NaN); other axes swizzle
/// p first.
float sd_capped_torus(vec3 p, float s, float c, float ra, float rb) {
    vec2 q = vec2(abs(p.x), p.z);
    float k = length(q);
    if (c * q.x > s * q.y) {
        k = dot(q, vec2(s, c));
    }
    return sqrt(max(dot(p, p) + ra * ra - 2.0 * ra * k, 0.0)) - rb;
}

// @item sd_link
/// The exact chain link in the xy plane stretched along y: half rings of radius r1 at y = ±le
/// joined by straight bars, tube r2 (iq's sdLink); other axes swizzle p first.
float sd_link(vec3 p, float le, float r1, float r2) {
    vec3 q = vec3(p.x, max(abs(p.y) - le, 0.0), p.z);
    return length(vec2(length(q.xy) - r1, q.z)) - r2;
}

// @item sd_pyramid
/// The exact pyramid on the unit square centred on the origin in the xz plane, apex at
/// (0, h, 0): iq's sdPyramid, mended below the base (the distance to the base square) and
/// inside (never above the base plane's -y); other axes swizzle p first.
float sd_pyramid(vec3 p, float h) {
    if (p.y < 0.0) {
        vec2 b = max(abs(p.xz) - vec2(0.5), vec2(0.0));
        return length(vec3(b.x, p.y, b.y));
    }
    float m2 = h * h + 0.25;
    vec2 w = abs(p.xz);
    if (w.y > w.x) {
        w = w.yx;
    }
    w = w - vec2(0.5);
    vec3 q = vec3(w.y, h * p.y - 0.5 * w.x, h * w.x + 0.5 * p.y);
    float s = max(-q.x, 0.0);
    float t = clamp((q.y - 0.5 * w.y) / (m2 + 0.25), 0.0, 1.0);
    float a = m2 * (q.x + s) * (q.x + s) + q.y * q.y;
    float b = m2 * (q.x + 0.5 * t) * (q.x + 0.5 * t) + (q.y - m2 * t) * (q.y - m2 * t);
    float d2 = min(a, b);
    if (min(q.y, -q.x * m2 - q.y * 0.5) > 0.0) {
        d2 = 0.0;
    }
    float d = sqrt((d2 + q.z * q.z) / m2) * sign(max(q.z, -p.y));
    return max(d, -p.y);
}

// @item sd_gyroid
/// A distance bound to the gyroid shell of period `period` and width t: |g(w p)| / (w sqrt(3))
/// - t / 2 with w = 2 pi / period and g(q) = sin qx cos qy + sin qy cos qz + sin qz cos qx,
/// whose gradient is at most sqrt(3) long (rounded up here).
float sd_gyroid(vec3 p, float period, float t) {
    float w = 6.2831855 / period;
    vec3 q = p * w;
    float g = sin(q.x) * cos(q.y) + sin(q.y) * cos(q.z) + sin(q.z) * cos(q.x);
    return abs(g) / (w * 1.7320509) - 0.5 * t;
}

// @item sd_circle
/// The exact disc of radius r in the xy plane (iq's sdCircle). This and the items below it
/// to the extrusion are the 2D shapes: exact distances in the xy plane that ignore z.
float sd_circle(vec3 p, float r) {
    return length(p.xy) - r;
}

// @item sd_rect
/// The exact rectangle of half-extents (hx, hy) in the xy plane (iq's 2D sdBox).
float sd_rect(vec3 p, float hx, float hy) {
    vec2 d = abs(p.xy) - vec2(hx, hy);
    return length(max(d, vec2(0.0))) + min(max(d.x, d.y), 0.0);
}

// @item sd_round_rect
/// The exact rectangle of outer half-extents (hx, hy), corners rounded by r (iq's
/// sdRoundedBox with one radius).
float sd_round_rect(vec3 p, float hx, float hy, float r) {
    vec2 q = abs(p.xy) - vec2(hx, hy) + vec2(r);
    return min(max(q.x, q.y), 0.0) + length(max(q, vec2(0.0))) - r;
}

// @item polygon_start
/// Where sd_polygon's unrolled fold starts: the squared distance to the first point (x0, y0)
/// and the sign +1.
vec2 polygon_start(vec3 p, float x0, float y0) {
    vec2 w = p.xy - vec2(x0, y0);
    return vec2(dot(w, w), 1.0);
}

// @item polygon_edge
/// One edge of iq's sdPolygon, from (xi, yi) to (xj, yj): the least squared distance so far
/// (acc.x) and the sign (acc.y), flipped where the edge crosses the ray from p (winding).
vec2 polygon_edge(vec3 p, float xi, float yi, float xj, float yj, vec2 acc) {
    vec2 vi = vec2(xi, yi);
    vec2 e = vec2(xj, yj) - vi;
    vec2 w = p.xy - vi;
    vec2 b = w - e * clamp(dot(w, e) / dot(e, e), 0.0, 1.0);
    float k = (p.y >= yi ? 1.0 : 0.0) + (p.y < yj ? 1.0 : 0.0) + (e.x * w.y > e.y * w.x ? 1.0 : 0.0);
    float s = acc.y;
    if (k == 0.0 || k == 3.0) {
        s = -s;
    }
    return vec2(min(acc.x, dot(b, b)), s);
}

// @item polygon_end
/// The signed distance from sd_polygon's fold.
float polygon_end(vec2 acc) {
    return acc.y * sqrt(acc.x);
}

// @item sd_star
/// The exact star of n spikes with tips r out, one along +y (iq's sdStar, m from 2 to n).
float sd_star(vec3 p, float r, float n, float m) {
    float an = 3.1415927 / n;
    float en = 3.1415927 / m;
    vec2 acs = vec2(cos(an), sin(an));
    vec2 ecs = vec2(cos(en), sin(en));
    float x = atan(p.x, p.y);
    float period = 2.0 * an;
    float bn = x - period * floor(x / period) - an;
    vec2 q = length(p.xy) * vec2(cos(bn), abs(sin(bn)));
    q = q - r * acs;
    q = q + ecs * clamp(-dot(q, ecs), 0.0, r * acs.y / ecs.y);
    return length(q) * sign(q.x);
}

// @item sd_arc
/// The exact arc of radius ra opening about +y by a radians each way, rb thick either side
/// (iq's sdArc with sc = (sin a, cos a)).
float sd_arc(vec3 p, float a, float ra, float rb) {
    vec2 sc = vec2(sin(a), cos(a));
    vec2 q = vec2(abs(p.x), p.y);
    if (sc.y * q.x > sc.x * q.y) {
        return length(q - sc * ra) - rb;
    }
    return abs(length(q) - ra) - rb;
}

// @item op_extrude
/// A 2D distance d extruded from z = -h to z = h (iq's opExtrusion): exact where d is.
float op_extrude(float d, float z, float h) {
    vec2 w = vec2(d, abs(z) - h);
    return min(max(w.x, w.y), 0.0) + length(max(w, vec2(0.0)));
}

// @item smooth_min
/// Polynomial smooth minimum: x = distance, y = blend factor (1 = all a).
vec2 smooth_min(float a, float b, float k) {
    if (k <= 0.0) {
        return a < b ? vec2(a, 1.0) : vec2(b, 0.0);
    }
    float h = clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
    return vec2(mix(b, a, h) - k * h * (1.0 - h), h);
}

// @item smooth_min_cubic
/// iq's cubic smooth minimum, his k being k / 4: x = distance, y = blend factor (1 = all a).
vec2 smooth_min_cubic(float a, float b, float k) {
    if (k <= 0.0) {
        return a < b ? vec2(a, 1.0) : vec2(b, 0.0);
    }
    float w = 1.5 * k;
    float h = max(w - abs(a - b), 0.0) / w;
    float m = h * h * h * 0.5;
    float s = m * w * (1.0 / 3.0);
    return a < b ? vec2(a - s, 1.0 - m) : vec2(b - s, m);
}

// @item smooth_min_exp
/// iq's exponential smooth minimum, his k being k / 4, in a form that stays finite far away:
/// x = distance, y = blend factor (1 = all a).
vec2 smooth_min_exp(float a, float b, float k) {
    if (k <= 0.0) {
        return a < b ? vec2(a, 1.0) : vec2(b, 0.0);
    }
    float q = 0.25 * k;
    float e = exp2(-abs(a - b) / q);
    float d = min(a, b) - q * log2(1.0 + e);
    float w = 1.0 / (1.0 + e);
    return a < b ? vec2(d, w) : vec2(d, 1.0 - w);
}

// @item sample_blend
/// Two samples blended by a smooth minimum m (distance, factor) of sa * a.d and sb * b.d.
Sample sample_blend(Sample a, Sample b, vec2 m, float sa) {
    float h = m.y;
    return Sample(
        sa * m.x,
        mix(b.albedo, a.albedo, h),
        mix(b.ambient, a.ambient, h),
        mix(b.diffuse, a.diffuse, h),
        mix(b.specular, a.specular, h),
        mix(b.shininess, a.shininess, h),
        mix(b.reflectance, a.reflectance, h)
    );
}

// @item op_xor
/// Exactly one of two shapes.
float op_xor(float a, float b) {
    return max(min(a, b), -max(a, b));
}

// @item op_union_chamfer
/// hg_sdf's fOpUnionChamfer.
float op_union_chamfer(float a, float b, float r) {
    return min(min(a, b), (a - r + b) * sqrt(0.5));
}

// @item op_intersection_chamfer
/// hg_sdf's fOpIntersectionChamfer.
float op_intersection_chamfer(float a, float b, float r) {
    return max(max(a, b), (a + r + b) * sqrt(0.5));
}

// @item op_difference_chamfer
/// hg_sdf's fOpDifferenceChamfer.
float op_difference_chamfer(float a, float b, float r) {
    return op_intersection_chamfer(a, -b, r);
}

// @item op_union_stairs
/// hg_sdf's fOpUnionStairs (paniq's version); mod spelled out as in mod_f.
float op_union_stairs(float a, float b, float r, float n) {
    float s = r / n;
    float u = b - r;
    float w = u - a + s;
    float m = w - 2.0 * s * floor(w / (2.0 * s));
    return min(min(a, b), 0.5 * (u + a + abs(m - s)));
}

// @item op_union_columns
/// hg_sdf's fOpUnionColumns, evaluated everywhere (hg's shortcut outside a, b < r jumps).
float op_union_columns(float a, float b, float r, float n) {
    float column = r * 1.4142135 / ((n - 1.0) * 2.0 + 1.4142135);
    float x = (a + b) * sqrt(0.5);
    float y = (b - a) * sqrt(0.5);
    x = x - 1.4142135 / 2.0 * r;
    x = x + column * 1.4142135;
    if (n - 2.0 * floor(n / 2.0) == 1.0) {
        y = y + column;
    }
    float size = column * 2.0;
    float w = y + column;
    y = w - size * floor(w / size) - column;
    float result = sqrt(x * x + y * y) - column;
    return min(min(min(result, x), a), b);
}

// @item op_groove
/// hg_sdf's fOpGroove.
float op_groove(float a, float b, float ra, float rb) {
    return max(a, min(a + ra, rb - abs(b)));
}

// @item op_tongue
/// hg_sdf's fOpTongue.
float op_tongue(float a, float b, float ra, float rb) {
    return min(a, max(a - ra, abs(b) - rb));
}

// @item op_pipe
/// hg_sdf's fOpPipe.
float op_pipe(float a, float b, float r) {
    return sqrt(a * a + b * b) - r;
}

// @item op_engrave
/// hg_sdf's fOpEngrave.
float op_engrave(float a, float b, float r) {
    return max(a, (a + r - abs(b)) * sqrt(0.5));
}

// @item mod_f
/// mod(x, y) = x - y * floor(x / y), spelled out so every dialect agrees.
float mod_f(float x, float y) {
    return x - y * floor(x / y);
}

// @item repeat_axis
/// One coordinate folded into the cell of size s centred on 0 (s = 0: unchanged).
float repeat_axis(float x, float s) {
    if (s <= 0.0) {
        return x;
    }
    return x - s * roundEven(x / s);
}

// @item repeat_limited_axis
/// One coordinate folded into the nearest of n cells of size s centred on 0.
float repeat_limited_axis(float x, float s, float n) {
    if (n <= 1.0) {
        return x;
    }
    float c = (n - 1.0) * 0.5;
    float id = clamp(roundEven(x / s + c), 0.0, n - 1.0);
    return x - s * (id - c);
}

// @item repeat_near
/// A cell-local coordinate q (cell size s) seen from the neighbouring cell on its side,
/// whose copy may be nearer when the repeated shape is not mirror-symmetric.
float repeat_near(float q, float s) {
    return q - s * sign(q);
}

// @item repeat_limited_near
/// Coordinate x seen from the neighbouring one of n cells of size s on its side (clamped to
/// the row, so the ends add no copies).
float repeat_limited_near(float x, float s, float n) {
    float c = (n - 1.0) * 0.5;
    float id = clamp(roundEven(x / s + c), 0.0, n - 1.0);
    float other = clamp(id + sign(x - s * (id - c)), 0.0, n - 1.0);
    return x - s * (other - c);
}

// @item nearer_point
/// Of two points with their distances, the nearer one (a on ties).
vec3 nearer_point(vec3 a, float da, vec3 b, float db) {
    return da <= db ? a : b;
}

// @item rotate_2d
/// Rotates (x, y) by angle radians.
vec2 rotate_2d(vec2 q, float angle) {
    float c = cos(angle);
    float s = sin(angle);
    return vec2(c * q.x - s * q.y, s * q.x + c * q.y);
}

// @item shear_norm
/// The largest singular value of [[d, a], [0, 1]] (x) and its derivative along s (y), for
/// d = d0 + d1 s and a = (alpha + beta s)(rho + s): how much a warp can stretch space
/// within s of a point.
vec2 shear_norm(float s, float d0, float d1, float alpha, float beta, float rho) {
    float d = d0 + d1 * s;
    float x = alpha + beta * s;
    float a = x * (rho + s);
    float da = beta * (rho + s) + x;
    float big = d * d + a * a + 1.0;
    float q = sqrt(max(big * big - 4.0 * d * d, 1e-12));
    float g = sqrt((big + q) * 0.5);
    float dg2 = d * d1 * (1.0 + (big - 2.0) / q) + a * da * (1.0 + big / q);
    return vec2(g, dg2 / (2.0 * g));
}

// @item warp_bound
/// A warped distance d made a valid, 1-Lipschitz bound: the step s (with d's sign) that
/// solves s * lc * G(s) = |d|, G the warp's stretch within s (shear_norm). Newton's method
/// from above stays above the root; |d| / G(upper) is below it, so rays never overshoot.
float warp_bound(float d, float lc, float d0, float d1, float alpha, float beta, float rho) {
    float dd = abs(d);
    float s = dd / (lc * shear_norm(0.0, d0, d1, alpha, beta, rho).x);
    vec2 g = lc * shear_norm(s, d0, d1, alpha, beta, rho);
    for (int i = 0; i < 4; i++) {
        float next = s - (s * g.x - dd) / (g.x + s * g.y);
        vec2 gn = lc * shear_norm(next, d0, d1, alpha, beta, rho);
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
vec3 elongate_point(vec3 p, vec3 h) {
    return p - clamp(p, -h, h);
}

// @item elongate_distance
/// An elongation's distance from its child's d at p: inside the box -h..h a child that
/// contains its origin gains iq's min(max(q.x, max(q.y, q.z)), 0), q = abs(p) - h.
float elongate_distance(float d, vec3 p, vec3 h) {
    vec3 q = abs(p) - h;
    return d < 0.0 ? d + min(max(q.x, max(q.y, q.z)), 0.0) : d;
}

// @item mirror_plane
/// p reflected across the plane dot(p, n) = d (n of unit length) where it lies below it.
vec3 mirror_plane(vec3 p, vec3 n, float d) {
    return p - 2.0 * min(dot(p, n) - d, 0.0) * n;
}

// @item repeat_mirrored_axis
/// One coordinate folded into the cell of size s centred on 0, mirrored in every odd cell so
/// that the fold is continuous (s = 0: unchanged); hg_sdf's pModMirror1 negated.
float repeat_mirrored_axis(float x, float s) {
    if (s <= 0.0) {
        return x;
    }
    float c = floor(x / s + 0.5);
    return (x - s * c) * (1.0 - 2.0 * mod_f(c, 2.0));
}

// @item polar_fold
/// A point of the plane turned by a multiple of 360 / n degrees into the sector centred on
/// its first axis, |angle| <= 180 / n (hg_sdf's pModPolar; n = 1: unchanged).
vec2 polar_fold(vec2 q, float n) {
    if (n <= 1.0) {
        return q;
    }
    float angle = 6.2831855 / n;
    float a = mod_f(atan(q.y, q.x) + angle * 0.5, angle) - angle * 0.5;
    return vec2(cos(a), sin(a)) * length(q);
}

// @item polar_near
/// A folded point q seen from the neighbouring one of n sectors on its side, whose copy may
/// be nearer when the repeated shape is not mirror-symmetric about its sector's centre.
vec2 polar_near(vec2 q, float n) {
    float angle = -6.2831855 / n * sign(q.y);
    float c = cos(angle);
    float s = sin(angle);
    return vec2(c * q.x - s * q.y, s * q.x + c * q.y);
}

// @item grid_word
/// Word i of the baked grids' storage buffer read as a float (docs/host-interface.md).
float grid_word(int i) {
    return uintBitsToFloat(grid_data[i]);
}

// @item grid_instance
/// The exact distance at p of baked instance `item`, whose record follows word r. kinds is
/// its grid's constant record form: 0 where all are balls (5 words: centre, radius, material
/// code), 1 otherwise (17 words: three rows of the rigid map into its frame, half sizes,
/// rounding, material code; a ball is a box of no size rounded by its radius). One form per
/// grid keeps the walk free of a branch on each instance's kind.
float grid_instance(int r, uint item, vec3 p, int kinds) {
    if (kinds == 0) {
        int w = r + 5 * int(item);
        vec3 c = vec3(grid_word(w), grid_word(w + 1), grid_word(w + 2));
        return length(p - c) - grid_word(w + 3);
    }
    int w = r + 17 * int(item);
    vec3 q = vec3(
        dot(vec3(grid_word(w), grid_word(w + 1), grid_word(w + 2)), p) + grid_word(w + 3),
        dot(vec3(grid_word(w + 4), grid_word(w + 5), grid_word(w + 6)), p) + grid_word(w + 7),
        dot(vec3(grid_word(w + 8), grid_word(w + 9), grid_word(w + 10)), p) + grid_word(w + 11)
    );
    vec3 h = vec3(grid_word(w + 12), grid_word(w + 13), grid_word(w + 14));
    return sd_box(q, h) - grid_word(w + 15);
}

// @item grid_nearest
/// Baked grid g's field at p (its block starts at word g; lo, cell, res, records and kinds
/// are its constants): the nearest instance listed in the
/// cell of q, p's nearest point of the grid, carried out by sqrt(d^2 + |p - q|^2) beyond the
/// grid, so it never exceeds the flat union's distance. y is that instance's material code
/// (its material plus 1, or 0 where it takes its union's), the last word of its record.
vec2 grid_nearest(vec3 p, int g, vec3 lo, float cell, vec3 res, int records, int kinds) {
    ivec3 n = ivec3(res);
    vec3 q = clamp(p, lo, lo + res * cell);
    ivec3 c = clamp(ivec3(floor((q - lo) / cell)), ivec3(0), n - ivec3(1));
    int k = g + 8 + c.x + n.x * (c.y + n.y * c.z);
    int items = g + 9 + n.x * n.y * n.z;
    int r = g + records;
    int end = int(grid_data[k + 1]);
    float best = 3.0e38;
    uint nearest = 0u;
    for (int i = int(grid_data[k]); i < end; i = i + 1) {
        uint item = grid_data[items + i];
        float d = grid_instance(r, item, q, kinds);
        if (d < best) {
            best = d;
            nearest = item;
        }
    }
    float e = length(p - q);
    if (e > 0.0) {
        best = sqrt(best * best + e * e);
    }
    uint code = grid_data[r + (kinds == 0 ? 5 * int(nearest) + 4 : 17 * int(nearest) + 16)];
    return vec2(best, float(code));
}

// @item grid_distance
/// Baked grid g's field at p: grid_nearest's distance alone.
float grid_distance(vec3 p, int g, vec3 lo, float cell, vec3 res, int records, int kinds) {
    return grid_nearest(p, g, lo, cell, res, records, kinds).x;
}

// @item sample_union
Sample sample_union(Sample a, Sample b) {
    if (b.d < a.d) {
        return b;
    }
    return a;
}

// @item sample_intersection
Sample sample_intersection(Sample a, Sample b) {
    if (b.d > a.d) {
        return b;
    }
    return a;
}

// @item sample_difference
Sample sample_difference(Sample a, Sample b) {
    if (-b.d > a.d) {
        Sample s = b;
        s.d = -b.d;
        return s;
    }
    return a;
}

// @item sample_smooth
/// Smooth blend of two samples; sa and sb (±1) turn the minimum into the other operations.
Sample sample_smooth(Sample a, Sample b, float k, float sa, float sb) {
    vec2 m = smooth_min(sa * a.d, sb * b.d, k);
    float h = m.y;
    return Sample(
        sa * m.x,
        mix(b.albedo, a.albedo, h),
        mix(b.ambient, a.ambient, h),
        mix(b.diffuse, a.diffuse, h),
        mix(b.specular, a.specular, h),
        mix(b.shininess, a.shininess, h),
        mix(b.reflectance, a.reflectance, h)
    );
}

// @item with_distance
Sample with_distance(Sample s, float d) {
    Sample r = s;
    r.d = d;
    return r;
}

// @item distance_bands
/// Task 3's texture: colour bands every `period`, a line of `width` every `every`.
vec3 distance_bands(float d, vec3 c0, vec3 c1, float period, float every, float width, vec3 line) {
    if (mod_f(d, every) < width) {
        return line;
    }
    return mix(c0, c1, mod_f(d, period) / period);
}

// @item ramp_integral
/// The integral from 0 to x of the ramp mod(s, period) / period.
float ramp_integral(float x, float period) {
    float r = mod_f(x, period);
    return floor(x / period) * period * 0.5 + r * r / (2.0 * period);
}

// @item line_integral
/// The integral from 0 to x of the lines: 1 where mod(s, every) < width, else 0.
float line_integral(float x, float every, float width) {
    return floor(x / every) * width + min(mod_f(x, every), width);
}

// @item distance_bands_filtered
/// `distance_bands` averaged over the distances [d - w / 2, d + w / 2] a pixel spans: the
/// ramp's and the lines' means from their integrals; below a footprint the float
/// differences cannot resolve, `distance_bands` itself.
vec3 distance_bands_filtered(float d, float w, vec3 c0, vec3 c1, float period, float every, float width, vec3 line) {
    if (w <= 0.0001 * (1.0 + abs(d))) {
        return distance_bands(d, c0, c1, period, every, width, line);
    }
    float a = d - 0.5 * w;
    float b = d + 0.5 * w;
    float ramp = (ramp_integral(b, period) - ramp_integral(a, period)) / w;
    float cover = (line_integral(b, every, width) - line_integral(a, every, width)) / w;
    return mix(mix(c0, c1, ramp), line, cover);
}

// @item checker
vec3 checker(vec3 p, float size, vec3 a, vec3 b) {
    vec3 c = floor(p / size);
    if (mod_f(c.x + c.y + c.z, 2.0) < 0.5) {
        return a;
    }
    return b;
}

// @item square_mean
/// The mean of the square wave (1 on even cells, -1 on odd ones) over [x - w / 2,
/// x + w / 2], from its integral; the wave itself under a thousandth of a cell.
float square_mean(float x, float w) {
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
vec3 checker_filtered(vec3 p, vec3 extent, float size, vec3 a, vec3 b) {
    vec3 w = extent / size;
    vec3 q = p / size;
    float f = square_mean(q.x, w.x) * square_mean(q.y, w.y) * square_mean(q.z, w.z);
    return mix(b, a, 0.5 + 0.5 * f);
}

// @item hash2
/// Integer hash of a lattice point to [0, 1]; identical on every GPU and on the CPU.
float hash2(int x, int y) {
    uint h = (uint(x) * 1597334677u) ^ (uint(y) * 3812015801u);
    h = (h ^ (h >> 16u)) * 2246822519u;
    h = h ^ (h >> 13u);
    return float(h >> 8u) / 16777215.0;
}

// @item value_noise
float value_noise(vec2 p) {
    vec2 i = floor(p);
    vec2 f = p - i;
    vec2 u = f * f * (vec2(3.0) - 2.0 * f);
    int x = int(i.x);
    int y = int(i.y);
    float a = hash2(x, y);
    float b = hash2(x + 1, y);
    float c = hash2(x, y + 1);
    float d = hash2(x + 1, y + 1);
    return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

// @item sky
/// A procedural cloudy blue sky, from the horizon's haze to a deeper blue overhead.
vec3 sky(vec3 rd) {
    float up = clamp(rd.y, 0.0, 1.0);
    vec3 col = mix(vec3(0.72, 0.82, 0.94), vec3(0.22, 0.45, 0.85), sqrt(up));
    if (rd.y > 0.0) {
        vec2 uv = rd.xz / (rd.y + 0.2) * 2.0;
        float n = 0.0;
        float amp = 0.5;
        vec2 q = uv;
        for (int i = 0; i < 4; i = i + 1) {
            n = n + amp * value_noise(q);
            q = q * 2.03 + vec2(17.1, 9.3);
            amp = amp * 0.5;
        }
        float cover = smoothstep(0.45, 0.8, n) * smoothstep(0.0, 0.25, rd.y);
        col = mix(col, vec3(1.0), cover);
    } else {
        col = mix(col, vec3(0.55, 0.6, 0.65), clamp(-rd.y * 4.0, 0.0, 1.0));
    }
    return col;
}

// @item box_span
/// The part (t_in, t_out) of the ray ro + t rd, 0 <= t <= MAX_DISTANCE, inside the box
/// lo..hi; t_in > t_out when the ray misses it.
vec2 box_span(vec3 ro, vec3 rd, vec3 lo, vec3 hi) {
    vec2 span = vec2(0.0, MAX_DISTANCE);
    for (int i = 0; i < 3; i = i + 1) {
        if (abs(rd[i]) < 1e-9) {
            if (ro[i] < lo[i] || ro[i] > hi[i]) {
                return vec2(1.0, 0.0);
            }
        } else {
            float a = (lo[i] - ro[i]) / rd[i];
            float b = (hi[i] - ro[i]) / rd[i];
            span = vec2(max(span.x, min(a, b)), min(span.y, max(a, b)));
        }
    }
    return span;
}

// @item box_floor
/// The least excess over the box lo..hi of ro + t' rd, divided by t', for t' in t..end.
/// Each side's excess, a + s t', gives a / t' + s, monotonic in t', so its least value is at
/// t or end; the excess is the largest side's.
float box_floor(vec3 ro, vec3 rd, float t, float end, vec3 lo, vec3 hi) {
    vec3 a = lo - ro;
    vec3 b = ro - hi;
    float it = 1.0 / t;
    float ie = 1.0 / end;
    vec3 near = max(min(a * it, a * ie) - rd, min(b * it, b * ie) + rd);
    return max(near.x, max(near.y, near.z));
}

// @item plane_floor
/// The lesser of f and the least value of the plane's field dot(p, n) - d divided by t',
/// for t' in t..end.
float plane_floor(float f, vec3 ro, vec3 rd, float t, float end, vec3 n, float d) {
    float a = dot(ro, n) - d;
    return min(f, min(a * (1.0 / t), a * (1.0 / end)) + dot(rd, n));
}

// @item empty_span
/// The span of a ray that meets nothing to march.
vec2 empty_span() {
    return vec2(1.0, 0.0);
}

// @item plane_hit
/// The nearer of t and where the ray comes within HIT_EPSILON / 2 of the solid below the
/// plane dot(p, n) = d, as a march would stop (0 when it starts inside).
float plane_hit(float t, vec3 ro, vec3 rd, vec3 n, float d) {
    float height = dot(ro, n) - d;
    if (height <= 0.0) {
        return 0.0;
    }
    float along = dot(rd, n);
    if (along < 0.0) {
        return min(t, max(height - 0.5 * HIT_EPSILON, 0.0) / -along);
    }
    return t;
}

// @item camera_ray
/// The unit ray through pixel `frag` (top-left origin, pixel centres at .5) of a look-at
/// camera with world up +Y and vertical field of view `fov_y`.
vec3 camera_ray(vec2 frag, vec2 resolution, vec3 eye, vec3 look_at, float fov_y) {
    vec3 forward = normalize(look_at - eye);
    vec3 right = cross(forward, vec3(0.0, 1.0, 0.0));
    if (length(right) < 1e-4) {
        // Looking straight up or down: keep +X to the right.
        right = cross(forward, vec3(0.0, 0.0, sign(forward.y)));
    }
    right = normalize(right);
    vec3 up = cross(right, forward);
    vec2 ndc = vec2(2.0 * frag.x - resolution.x, resolution.y - 2.0 * frag.y) / resolution.y;
    float h = tan(0.5 * fov_y);
    return normalize(forward + h * (ndc.x * right + ndc.y * up));
}

// @item apply_fog
/// Exponential fog: what is left of `col` seen through distance `t` of fog of `density`
/// (Beer-Lambert), the rest the fog's colour.
vec3 apply_fog(vec3 col, float t, float density, vec3 fog_color) {
    return mix(col, fog_color, 1.0 - exp(-density * t));
}

// @item surface_step
/// Where the neighbouring pixel's ray `rd2` from the eye meets the tangent plane of the hit
/// p (normal n), as a step from p: one side of the pixel's footprint (ray differentials).
/// No longer than the eye's distance, so grazing rays keep a finite footprint.
vec3 surface_step(vec3 eye, vec3 p, vec3 n, vec3 rd2) {
    float reach = length(p - eye);
    vec3 s = eye + rd2 * (dot(n, p - eye) / min(dot(n, rd2), -0.000001)) - p;
    float l = length(s);
    if (l > reach) {
        return s * (reach / l);
    }
    return s;
}

// @item tonemap_reinhard
/// Reinhard's tone curve, x / (1 + x) per channel.
vec3 tonemap_reinhard(vec3 col) {
    vec3 c = max(col, vec3(0.0));
    return c / (vec3(1.0) + c);
}

// @item tonemap_aces
/// Narkowicz's 2015 fit of the ACES filmic tone curve, per channel, clamped to 0..1.
vec3 tonemap_aces(vec3 col) {
    vec3 c = max(col, vec3(0.0));
    vec3 curve = (c * (2.51 * c + vec3(0.03))) / (c * (2.43 * c + vec3(0.59)) + vec3(0.14));
    return clamp(curve, vec3(0.0), vec3(1.0));
}

// @item srgb_encode
/// The sRGB transfer curve (IEC 61966-2-1) from linear light to display values, per channel.
vec3 srgb_encode(vec3 col) {
    vec3 lo = col * 12.92;
    vec3 hi = 1.055 * pow(max(col, vec3(0.0031308)), vec3(1.0 / 2.4)) - vec3(0.055);
    return mix(hi, lo, step(col, vec3(0.0031308)));
}

// @item aa_offset
/// Sample i of n in a pixel, as an offset from its centre: x in n even steps, y by the
/// golden ratio, so no two samples share a row or a column (n = 1: the centre itself).
vec2 aa_offset(int i, int n) {
    float k = float(i);
    return vec2((k + 0.5) / float(n) - 0.5, fract(0.5 + k * 0.618034) - 0.5);
}

// @phase scene
// Everything below calls the generated sdf_scene.

// @item march @naive
/// Sphere tracing: x = distance travelled (negative on a miss), y = steps taken.
vec2 march(vec3 ro, vec3 rd) {
    float t = 0.0;
    for (int i = 0; i < MAX_STEPS; i = i + 1) {
        float d = sdf_scene(ro + rd * t);
        if (d < HIT_EPSILON) {
            return vec2(t, float(i + 1));
        }
        t = t + d;
        if (t > MAX_DISTANCE) {
            return vec2(-1.0, float(i + 1));
        }
    }
    return vec2(-1.0, float(MAX_STEPS));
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
vec2 march(vec3 ro, vec3 rd, float cone) {
    float plane = scene_planes(ro, rd);
    vec2 span = scene_span(ro, rd);
    float end = min(span.y, plane);
    float t = span.x;
    // The factor of the step that led to t; 0 after a fallback, whose next step is plain.
    float omega = 1.0;
    float last_t = t;
    float last_d = 0.0;
    // The last rejected sample, (t, d); d < 0: none, or one too near a surface to go on from.
    vec2 gap = vec2(0.0, -1.0);
    int steps = 1;
    if (t <= end) {
        for (int i = 0; i < MAX_STEPS; i = i + 1) {
            steps = i + 1;
            float d = sdf_scene(ro + rd * t);
            float hit = max(HIT_EPSILON, cone * t);
            if (omega > 1.0 && (d < 0.0 || d + last_d < t - last_t)) {
                // The unbounding spheres no longer overlap: take the plain step instead.
                gap = vec2(t, d >= hit ? d : -1.0);
                t = last_t + last_d;
                omega = 0.0;
                continue;
            }
            if (d < hit) {
                return vec2(t, float(steps));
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
            float w = 1.0;
            if (RELAX > 1.0 && i > 0 && omega > 0.0) {
                // Along a plane the distance changes by `slope` per unit, and the largest
                // step whose end sphere still overlaps this one is 2d / (1 - slope).
                float slope = clamp((d - last_d) / (t - last_t), -1.0, 0.999);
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
            return vec2(-1.0, float(MAX_STEPS));
        }
    }
    if (plane <= MAX_DISTANCE) {
        return vec2(plane, float(steps));
    }
    return vec2(-1.0, float(steps));
}
// @item scene_normal @central
/// The surface normal by central differences of the field.
vec3 scene_normal(vec3 p) {
    vec2 e = vec2(NORMAL_EPSILON, 0.0);
    return normalize(vec3(
        sdf_scene(p + e.xyy) - sdf_scene(p - e.xyy),
        sdf_scene(p + e.yxy) - sdf_scene(p - e.yxy),
        sdf_scene(p + e.yyx) - sdf_scene(p - e.yyx)
    ));
}

// @item scene_normal @tetra
/// The surface normal from four samples at the corners of a tetrahedron (two fewer field
/// evaluations than central differences).
vec3 scene_normal(vec3 p) {
    vec2 k = vec2(1.0, -1.0);
    float e = NORMAL_EPSILON;
    return normalize(
        k.xyy * sdf_scene(p + k.xyy * e) + k.yyx * sdf_scene(p + k.yyx * e)
            + k.yxy * sdf_scene(p + k.yxy * e) + k.xxx * sdf_scene(p + k.xxx * e)
    );
}

// @item count_shadow_step @uncounted
/// The statistics hook: the step-statistics build counts each shadow-ray step here.
void count_shadow_step() {
}

// @item count_shadow_step @counted
/// Step statistics: the shadow-ray steps this invocation took.
float SHADOW_STEPS_TAKEN = 0.0;

/// The statistics hook: counts one shadow-ray step.
void count_shadow_step() {
    SHADOW_STEPS_TAKEN = SHADOW_STEPS_TAKEN + 1.0;
}

// @item shadow_ray
/// A hard shadow: all or nothing.
const int SHADOW_HARD = 0;
/// The lecture's soft shadow: the smallest k * h / t seen along the shadow ray.
const int SHADOW_SOFT = 1;
/// The 2018 soft shadow, which estimates the closest approach between samples.
const int SHADOW_SOFT_IMPROVED = 2;

/// How much of the light at maxt along rd reaches ro (0 = none), for a shadow of kind
/// SHADOW_HARD, SHADOW_SOFT or SHADOW_SOFT_IMPROVED (sharpness k). Every call passes its
/// kind as a constant and SHADOW_EXIT is one, so each call compiles to one plain loop.
/// With SHADOW_EXIT (the fast lights), planes block the light, a soft shadow stops once
/// fully dark, and a hard one stops where it leaves the scene's bound, beyond which nothing
/// blocks the light. A soft one does not stop there: passing beside the bound, k * h / t
/// still falls, and that is the penumbra. It stops where scene_floor shows that no later
/// sample can lower it, which leaves its value as it was.
float shadow_ray(vec3 ro, vec3 rd, float maxt, float k, int kind) {
    float end = maxt;
    if (SHADOW_EXIT) {
        if (scene_planes(ro, rd) < maxt) {
            return 0.0;
        }
        if (kind == SHADOW_HARD) {
            end = min(maxt, scene_span(ro, rd).y);
        }
    }
    float res = 1.0;
    float t = SHADOW_START;
    float ph = 1e20;
    for (int i = 0; i < SHADOW_STEPS; i = i + 1) {
        if (t >= end) {
            break;
        }
        count_shadow_step();
        float h = sdf_scene(ro + rd * t);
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
            float y = min(h * h / (2.0 * ph), ph);
            float d = sqrt(max(h * h - y * y, 0.0));
            res = min(res, k * d / (t - y));
            ph = h;
        }
        if (SHADOW_EXIT && res < SHADOW_DARK) {
            return 0.0;
        }
        if (SHADOW_EXIT && kind != SHADOW_HARD) {
            // No later sample can lower res: each is at least k * f (the 2018 estimate at
            // least 1 / sqrt(2) of that), and far enough not to hit.
            float f = scene_floor(ro, rd, t, end);
            float share = kind == SHADOW_SOFT ? 1.0 : 0.70710677;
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
vec3 blinn_phong(vec3 n, vec3 v, vec3 l, Sample s) {
    float diff = max(dot(n, l), 0.0);
    if (diff <= 0.0) {
        return vec3(0.0);
    }
    vec3 h = normalize(l + v);
    float spec = pow(max(dot(n, h), 0.0), s.shininess);
    return s.albedo * (s.diffuse * diff) + vec3(s.specular * spec);
}

// @item spot_cone
/// 1 inside the cone, 0 outside, smooth across the soft edge.
float spot_cone(vec3 to_light, vec3 direction, float cos_outer, float cos_inner) {
    return smoothstep(cos_outer, cos_inner, dot(-to_light, direction));
}

// @item sky_light
/// Diffuse light from the whole sky above (a hemisphere light): full on a surface facing
/// up, half on a wall, none facing straight down.
vec3 sky_light(vec3 n, Sample s) {
    return s.albedo * (s.diffuse * (0.5 + 0.5 * n.y));
}

// @item ambient_occlusion
/// Ambient occlusion (Inigo Quilez's calcAO, "the classic 5-tap SDF AO"): the field at five
/// points 0.01 to 0.01 + radius along the normal, where an unoccluded open surface would
/// read their height; what is missing, each tap weighted 0.95 times the last, darkens by
/// `strength`. 1 = open, 0 = fully occluded.
float ambient_occlusion(vec3 p, vec3 n, float radius, float strength) {
    float occ = 0.0;
    float weight = 1.0;
    for (int i = 0; i < 5; i = i + 1) {
        float h = 0.01 + radius * float(i) / 4.0;
        float d = sdf_scene(p + n * h);
        occ = occ + (h - d) * weight;
        weight = weight * 0.95;
    }
    return clamp(1.0 - strength * occ, 0.0, 1.0);
}

// @item primary_hit @naive
/// The primary ray's march, as `shade_pixel` marches it: x = distance (negative on a
/// miss), y = steps.
vec2 primary_hit(vec3 eye, vec3 rd, float fov_y, vec2 resolution) {
    return march(eye, rd);
}

// @item primary_hit @fast
/// The primary ray's march, as `shade_pixel` marches it: x = distance (negative on a
/// miss), y = steps.
vec2 primary_hit(vec3 eye, vec3 rd, float fov_y, vec2 resolution) {
    return march(eye, rd, PIXEL_CONE * tan(0.5 * fov_y) / resolution.y);
}

// @item bounce_hit @naive
/// A mirror ray's march from a surface: x = distance (negative on a miss), y = steps.
vec2 bounce_hit(vec3 ro, vec3 rd) {
    return march(ro, rd);
}

// @item bounce_hit @fast
/// A mirror ray's march from a surface: x = distance (negative on a miss), y = steps.
vec2 bounce_hit(vec3 ro, vec3 rd) {
    return march(ro, rd, 0.0);
}

// @phase lights
// Everything below calls the generated scene_lights and scene_background.

// @item shade_pixel @naive @plain
/// The colour of the ray through `frag`: shaded surface, sky, or the step count.
vec4 shade_pixel(vec2 frag, vec2 resolution, vec3 eye, vec3 look_at, float fov_y, int view_mode) {
    vec3 rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    vec2 hit = march(eye, rd);
    if (view_mode == 1) {
        float g = clamp(hit.y / STEP_VIEW_SCALE, 0.0, 1.0);
        return vec4(g, g, g, 1.0);
    }
    if (hit.x < 0.0) {
        return vec4(scene_background(rd), 1.0);
    }
    vec3 p = eye + rd * hit.x;
    vec3 n = scene_normal(p);
    Sample s = sample_scene(p);
    vec3 col = s.albedo * s.ambient + scene_lights(p, n, -rd, s);
    return vec4(clamp(col, vec3(0.0), vec3(1.0)), 1.0);
}

// @item shade_pixel @fast @plain
/// The colour of the ray through `frag`: shaded surface, sky, or the step count.
vec4 shade_pixel(vec2 frag, vec2 resolution, vec3 eye, vec3 look_at, float fov_y, int view_mode) {
    vec3 rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    vec2 hit = march(eye, rd, PIXEL_CONE * tan(0.5 * fov_y) / resolution.y);
    if (view_mode == 1) {
        float g = clamp(hit.y / STEP_VIEW_SCALE, 0.0, 1.0);
        return vec4(g, g, g, 1.0);
    }
    if (hit.x < 0.0) {
        return vec4(scene_background(rd), 1.0);
    }
    vec3 p = eye + rd * hit.x;
    vec3 n = scene_normal(p);
    Sample s = sample_scene(p);
    vec3 col = s.albedo * s.ambient + scene_lights(p, n, -rd, s);
    return vec4(clamp(col, vec3(0.0), vec3(1.0)), 1.0);
}

// @item pixel_steps @naive
/// The primary ray's step count at `frag`, for step statistics.
float pixel_steps(vec2 frag, vec2 resolution, vec3 eye, vec3 look_at, float fov_y) {
    return march(eye, camera_ray(frag, resolution, eye, look_at, fov_y)).y;
}

// @item pixel_steps @fast
/// The primary ray's step count at `frag`, for step statistics.
float pixel_steps(vec2 frag, vec2 resolution, vec3 eye, vec3 look_at, float fov_y) {
    vec3 rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    return march(eye, rd, PIXEL_CONE * tan(0.5 * fov_y) / resolution.y).y;
}

// @item reflected_color
/// What a mirror at p (normal n) shows of the ray rd arriving there: the scene along the
/// reflected ray, lit as the plain shading lights it (no further bounce), or the sky.
vec3 reflected_color(vec3 p, vec3 n, vec3 rd) {
    vec3 r = reflect(rd, n);
    vec3 o = p + n * SHADOW_START;
    vec2 hit = bounce_hit(o, r);
    if (hit.x < 0.0) {
        return scene_background(r);
    }
    vec3 q = o + r * hit.x;
    vec3 nq = scene_normal(q);
    Sample s = sample_scene(q);
    return s.albedo * s.ambient + scene_lights(q, nq, -r, s);
}

// @item mirror_bounce
/// `col` with the mirror image mixed in by `reflectance`; the reflection's textures are not
/// filtered.
vec3 mirror_bounce(vec3 col, vec3 p, vec3 n, vec3 rd, float reflectance) {
    if (reflectance <= 0.0) {
        return col;
    }
    FOOTPRINT_X = vec3(0.0);
    FOOTPRINT_Y = vec3(0.0);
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
vec3 finished_color(vec3 eye, vec3 rd, float t, vec3 rdx, vec3 rdy) {
    if (t < 0.0) {
        return clamp(scene_output(scene_background(rd)), vec3(0.0), vec3(1.0));
    }
    vec3 p = eye + rd * t;
    vec3 n = scene_normal(p);
    FOOTPRINT_X = scene_footprint(eye, p, n, rdx);
    FOOTPRINT_Y = scene_footprint(eye, p, n, rdy);
    Sample s = sample_scene(p);
    vec3 lit = s.albedo * (s.ambient * scene_occlusion(p, n)) + scene_lights(p, n, -rd, s);
    vec3 col = scene_mirror(lit, p, n, rd, s.reflectance);
    return clamp(scene_output(scene_fog(col, t)), vec3(0.0), vec3(1.0));
}

// @item shade_pixel @finished
/// The colour of the pixel at `frag` of a scene with finishing settings, or its step count.
vec4 shade_pixel(vec2 frag, vec2 resolution, vec3 eye, vec3 look_at, float fov_y, int view_mode) {
    vec3 rd = camera_ray(frag, resolution, eye, look_at, fov_y);
    vec2 hit = primary_hit(eye, rd, fov_y, resolution);
    if (view_mode == 1) {
        float g = clamp(hit.y / STEP_VIEW_SCALE, 0.0, 1.0);
        return vec4(g, g, g, 1.0);
    }
    if (AA_SAMPLES == 1) {
        vec3 rdx = camera_ray(frag + vec2(1.0, 0.0), resolution, eye, look_at, fov_y);
        vec3 rdy = camera_ray(frag + vec2(0.0, 1.0), resolution, eye, look_at, fov_y);
        return vec4(finished_color(eye, rd, hit.x, rdx, rdy), 1.0);
    }
    // Supersampling: the mean of AA_SAMPLES finished rays spread over the pixel.
    vec3 col = vec3(0.0);
    for (int i = 0; i < AA_SAMPLES; i = i + 1) {
        vec2 f = frag + aa_offset(i, AA_SAMPLES);
        vec3 ray = camera_ray(f, resolution, eye, look_at, fov_y);
        vec3 rdx = camera_ray(f + vec2(1.0, 0.0), resolution, eye, look_at, fov_y);
        vec3 rdy = camera_ray(f + vec2(0.0, 1.0), resolution, eye, look_at, fov_y);
        col = col + finished_color(eye, ray, primary_hit(eye, ray, fov_y, resolution).x, rdx, rdy);
    }
    return vec4(col / float(AA_SAMPLES), 1.0);
}
