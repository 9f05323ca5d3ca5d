// Tick Appendix C: "gratuitous torus abuse", the animated twisted torus, with the tick's
// hand-tuned Lipschitz divisor 5, exactly as the tick writes it. The yardstick for sdfc's
// automatic correction of scenes/appendix/twisted_torus.ron (`sdfc bench --shader`).
// Hand-written reference ray marcher, written to sdfc's host interface
// (docs/host-interface.md): vs_main, fs_main and fs_steps (primary-ray steps in .x).

struct Uniforms {
    resolution: vec2<f32>,
    time: f32,
    view_mode: i32,
    camera_position: vec3<f32>,
    fov_y: f32,
    camera_target: vec3<f32>,
    _pad: f32,
}

@group(0) @binding(0) var<uniform> u: Uniforms;

const MAX_STEPS: i32 = 800;
const MAX_DIST: f32 = 100.0;
const HIT_EPS: f32 = 0.001;
const NORMAL_EPS: f32 = 0.001;

const LIGHT_POS: vec3<f32> = vec3<f32>(6.0, 10.0, 8.0);

// ---- distance functions ----

const PI: f32 = 3.14159265;

fn torus(p: vec3<f32>, R: f32, r: f32) -> f32 {
    let q = vec2<f32>(length(p.xz) - R, p.y);
    return length(q) - r;
}

fn twistedTorus(pt_in: vec3<f32>, R: f32, r: f32) -> f32 {
    let t = sin(u.time) * ((R + r) * (R + r) - pt_in.x * pt_in.x) * PI / 8.0;
    let pt = vec3<f32>(
        pt_in.x,
        pt_in.y * cos(t) + pt_in.z * sin(t),
        -pt_in.y * sin(t) + pt_in.z * cos(t));
    return torus(pt, R, r) / 5.0;
}

fn map(p: vec3<f32>) -> f32 {
    return twistedTorus(p, 3.0, 1.0);
}

// ---- sky (the same procedural clouds as sdfc's prelude) ----

fn hash2(x: i32, y: i32) -> f32 {
    var h = (u32(x) * 1597334677u) ^ (u32(y) * 3812015801u);
    h = (h ^ (h >> 16u)) * 2246822519u;
    h = h ^ (h >> 13u);
    return f32(h >> 8u) / 16777215.0;
}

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

// ---- camera, marching, shading ----

fn get_ray(frag: vec2<f32>) -> vec3<f32> {
    let fwd = normalize(u.camera_target - u.camera_position);
    var right = cross(fwd, vec3<f32>(0.0, 1.0, 0.0));
    if (length(right) < 1e-4) {
        right = cross(fwd, vec3<f32>(0.0, 0.0, sign(fwd.y)));
    }
    right = normalize(right);
    let up = cross(right, fwd);
    let uv = vec2<f32>(2.0 * frag.x - u.resolution.x, u.resolution.y - 2.0 * frag.y) / u.resolution.y;
    return normalize(fwd + tan(0.5 * u.fov_y) * (uv.x * right + uv.y * up));
}

struct Hit {
    t: f32,
    steps: i32,
    hit: bool,
}

fn raymarch(ro: vec3<f32>, rd: vec3<f32>) -> Hit {
    var t = 0.0;
    var steps = 0;
    var hit = false;
    for (var i = 0; i < MAX_STEPS; i = i + 1) {
        steps = i + 1;
        let d = map(ro + rd * t);
        if (d < HIT_EPS) {
            hit = true;
            break;
        }
        t = t + d;
        if (t > MAX_DIST) {
            break;
        }
    }
    return Hit(t, steps, hit);
}

fn calc_normal(p: vec3<f32>) -> vec3<f32> {
    let e = vec2<f32>(NORMAL_EPS, 0.0);
    return normalize(vec3<f32>(
        map(p + e.xyy) - map(p - e.xyy),
        map(p + e.yxy) - map(p - e.yxy),
        map(p + e.yyx) - map(p - e.yyx),
    ));
}

fn shade(p: vec3<f32>, n: vec3<f32>, v: vec3<f32>) -> vec3<f32> {
    let albedo = vec3<f32>(1.0, 0.55, 0.3);
    let to_light = LIGHT_POS - p;
    let l = normalize(to_light);
    var col = 0.1 * albedo;
    let diff = max(dot(n, l), 0.0);
    if (diff > 0.0) {
        let h = normalize(l + v);
        let spec = 1.0 * pow(max(dot(n, h), 0.0), 128.0);
        col = col + albedo * diff + vec3<f32>(spec);
    }
    return col;
}

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(xy * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let ro = u.camera_position;
    let rd = get_ray(frag.xy);
    let h = raymarch(ro, rd);
    if (u.view_mode == 1) {
        let g = clamp(f32(h.steps) / 256.0, 0.0, 1.0);
        return vec4<f32>(g, g, g, 1.0);
    }
    if (!h.hit) {
        return vec4<f32>(sky(rd), 1.0);
    }
    let p = ro + rd * h.t;
    let col = shade(p, calc_normal(p), -rd);
    return vec4<f32>(clamp(col, vec3<f32>(0.0), vec3<f32>(1.0)), 1.0);
}

@fragment
fn fs_steps(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let h = raymarch(u.camera_position, get_ray(frag.xy));
    return vec4<f32>(f32(h.steps), 0.0, 0.0, 1.0);
}
