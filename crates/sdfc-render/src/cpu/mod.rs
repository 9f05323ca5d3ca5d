//! The CPU renderer: the prelude's march, normals, shadows, lighting, sky and step view in
//! Rust, over the folded IR, in parallel. It is the fallback without a GPU and the oracle the
//! GPU images are tested against.

pub mod finish;
pub mod sky;

use std::f32::consts::FRAC_1_SQRT_2;

use glam::{Vec2, Vec3};
use rayon::prelude::*;
use sdfc_ir::eval::{Frame, Surface};
use sdfc_ir::{Background, LightKind, MarchConstants, Program, Shadow};

use crate::{Image, Request, StepStats, View, camera};

/// Renders `req` on the CPU.
pub fn render(program: &Program, req: &Request) -> Image {
    let start = std::time::Instant::now();
    let r = Renderer::new(program, req.time);
    let (w, h) = (req.width as usize, req.height as usize);
    let pixels: Vec<([f32; 4], f32, u32)> = (0..w * h)
        .into_par_iter()
        .map(|i| {
            let frag = Vec2::new((i % w) as f32 + 0.5, (i / w) as f32 + 0.5);
            r.shade_pixel(frag, req)
        })
        .collect();
    let mut rgba = Vec::with_capacity(w * h * 4);
    for (c, _, _) in &pixels {
        rgba.extend(c.iter().map(|&v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8));
    }
    let steps: Vec<f32> = pixels.iter().map(|&(_, s, _)| s).collect();
    let shadow: Vec<f32> = pixels.iter().map(|&(_, _, s)| s as f32).collect();
    Image {
        width: req.width,
        height: req.height,
        rgba,
        stats: StepStats::of(&steps).with_shadows(crate::casts_shadows(program), &shadow),
        device: format!("CPU renderer ({} threads)", rayon::current_num_threads()),
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// The per-pixel pipeline, one definition of each formula.
pub struct Renderer<'a> {
    program: &'a Program,
    frame: Frame<'a>,
    k: MarchConstants,
    /// `Program::span_box`, read by every ray and shadow ray.
    span_box: Option<([f32; 3], [f32; 3])>,
    /// `Program::floor_box`, read by every soft shadow ray.
    floor_box: Option<Option<([f32; 3], [f32; 3])>>,
}

impl<'a> Renderer<'a> {
    /// A renderer of `program` at `time`.
    pub fn new(program: &'a Program, time: f32) -> Self {
        Renderer {
            program,
            frame: Frame::new(program, time),
            k: program.march_constants(),
            span_box: program.span_box(),
            floor_box: program.floor_box(),
        }
    }

    fn sdf(&self, p: Vec3) -> f32 {
        self.frame.distance(p)
    }

    /// The march of the prelude variant the program's accelerations select: (distance
    /// travelled or -1 on a miss, steps taken). `cone` is the pixel footprint per unit of
    /// distance.
    pub fn march(&self, ro: Vec3, rd: Vec3, cone: f32) -> (f32, f32) {
        let s = self.program.settings;
        let a = self.program.accel;
        if a.fast_march() {
            return self.march_fast(ro, rd, a.cone * cone);
        }
        let mut t = 0.0f32;
        for i in 0..s.max_steps {
            let d = self.sdf(ro + rd * t);
            if d < s.epsilon {
                return (t, (i + 1) as f32);
            }
            t += d;
            if t > s.max_distance {
                return (-1.0, (i + 1) as f32);
            }
        }
        (-1.0, s.max_steps as f32)
    }

    /// The prelude's `scene_span`: `box_span` over the program's span box.
    pub fn span(&self, ro: Vec3, rd: Vec3) -> (f32, f32) {
        let Some((lo, hi)) = self.span_box else {
            return (1.0, 0.0);
        };
        box_span(
            ro,
            rd,
            Vec3::from(lo),
            Vec3::from(hi),
            self.program.settings.max_distance,
        )
    }

    /// The prelude's `scene_planes`: where the ray first meets a root plane (1e30: none).
    pub fn planes(&self, ro: Vec3, rd: Vec3) -> f32 {
        let mut t = 1e30f32;
        for &(n, d) in &self.program.planes {
            t = plane_hit(t, ro, rd, Vec3::from(n), d, self.program.settings.epsilon);
            if t == 0.0 {
                // Inside a plane's solid (or touching it): nothing is nearer.
                return 0.0;
            }
        }
        t
    }

    /// The prelude's `scene_floor`: the least `h / t'` the field can give any shadow-ray
    /// sample at `t'` in `t..end` (-1 where the program has no floor).
    pub fn floor(&self, ro: Vec3, rd: Vec3, t: f32, end: f32) -> f32 {
        let Some(floor) = self.floor_box else {
            return -1.0;
        };
        let mut f = match floor {
            Some((lo, hi)) => box_floor(ro, rd, t, end, Vec3::from(lo), Vec3::from(hi)),
            None => 1e30,
        };
        for &(n, d) in &self.program.planes {
            f = plane_floor(f, ro, rd, t, end, Vec3::from(n), d);
        }
        f
    }

    /// The prelude's `march @fast`: clipped to the span and the planes, over-relaxed by the
    /// planar estimate where the overlap test keeps it (going on from a rejected sample once
    /// the plain steps reach its sphere), hitting within the pixel cone.
    fn march_fast(&self, ro: Vec3, rd: Vec3, cone: f32) -> (f32, f32) {
        let s = self.program.settings;
        let relax = self.program.accel.relax;
        let plane = self.planes(ro, rd);
        let span = self.span(ro, rd);
        let end = span.1.min(plane);
        let mut t = span.0;
        // The factor of the step that led to t; 0 after a fallback, whose next step is plain.
        let mut omega = 1.0f32;
        let (mut last_t, mut last_d) = (t, 0.0f32);
        // The last rejected sample, (t, d); d < 0: none, or one too near a surface to go on from.
        let (mut gap_t, mut gap_d) = (0.0f32, -1.0f32);
        let mut steps = 1;
        if t <= end {
            for i in 0..s.max_steps {
                steps = i + 1;
                let mut d = self.sdf(ro + rd * t);
                let hit = s.epsilon.max(cone * t);
                if omega > 1.0 && (d < 0.0 || d + last_d < t - last_t) {
                    (gap_t, gap_d) = (t, if d >= hit { d } else { -1.0 });
                    t = last_t + last_d;
                    omega = 0.0;
                    continue;
                }
                if d < hit {
                    return (t, steps as f32);
                }
                if gap_d > 0.0 && t + d >= gap_t - gap_d {
                    if t < gap_t && t + d < gap_t + gap_d {
                        // This sphere reaches the rejected sample's: go on from its far side.
                        (last_t, last_d) = (t, d);
                        (t, d) = (gap_t, gap_d);
                        omega = 1.0;
                    }
                    gap_d = -1.0;
                }
                let mut w = 1.0f32;
                if relax > 1.0 && i > 0 && omega > 0.0 {
                    let slope = ((d - last_d) / (t - last_t)).clamp(-1.0, 0.999);
                    w = (1.0 + 0.9 * (2.0 / (1.0 - slope) - 1.0)).min(relax);
                }
                last_t = t;
                last_d = d;
                omega = w;
                t += w * d;
                if t > end {
                    if w > 1.0 {
                        t = last_t + last_d;
                        omega = 0.0;
                        if t <= end {
                            continue;
                        }
                    }
                    break;
                }
            }
            if t <= end {
                return (-1.0, s.max_steps as f32);
            }
        }
        if plane <= s.max_distance {
            return (plane, steps as f32);
        }
        (-1.0, steps as f32)
    }

    /// The normal: tetrahedral samples or central differences, as the program selects.
    pub fn normal(&self, p: Vec3) -> Vec3 {
        let e = self.k.normal_epsilon;
        if self.program.accel.tetra {
            let (a, b, c, d) = (
                Vec3::new(1.0, -1.0, -1.0),
                Vec3::new(-1.0, -1.0, 1.0),
                Vec3::new(-1.0, 1.0, -1.0),
                Vec3::new(1.0, 1.0, 1.0),
            );
            return (a * self.sdf(p + a * e)
                + b * self.sdf(p + b * e)
                + c * self.sdf(p + c * e)
                + d * self.sdf(p + d * e))
            .normalize();
        }
        let (x, y, z) = (Vec3::X * e, Vec3::Y * e, Vec3::Z * e);
        Vec3::new(
            self.sdf(p + x) - self.sdf(p - x),
            self.sdf(p + y) - self.sdf(p - y),
            self.sdf(p + z) - self.sdf(p - z),
        )
        .normalize()
    }

    /// How much of a light at distance `maxt` along `rd` reaches `ro` (0 = fully shadowed),
    /// and the steps the shadow ray took: the prelude's `shadow_ray` for each kind of shadow,
    /// with `SHADOW_EXIT` as the program's accelerations set it.
    pub fn shadow(&self, mode: Shadow, ro: Vec3, rd: Vec3, maxt: f32) -> (f32, u32) {
        let eps = self.program.settings.epsilon;
        let exit = self.program.accel.shadow_exit;
        let soft = matches!(mode, Shadow::Soft { .. });
        if exit && self.planes(ro, rd) < maxt {
            return (0.0, 0);
        }
        // Only a hard shadow ray may stop where it leaves the scene's bound: nothing beyond it
        // can block the light, but a soft one's running minimum of k·h/t still falls while it
        // passes beside the bound, and stopping there cut the penumbra (issue 11).
        let end = if exit && !soft {
            maxt.min(self.span(ro, rd).1)
        } else {
            maxt
        };
        let mut res = 1.0f32;
        let mut t = self.k.shadow_start;
        let mut ph = 1e20f32;
        for i in 0..self.k.shadow_steps {
            if t >= end {
                return (Self::shadow_value(mode, res), i);
            }
            let h = self.sdf(ro + rd * t);
            if h < eps {
                return (0.0, i + 1);
            }
            match mode {
                Shadow::None | Shadow::Hard => {}
                Shadow::Soft { k, improved: false } => res = res.min(k * h / t),
                Shadow::Soft { k, improved: true } => {
                    // The closest approach between this sample and the previous one, ph
                    // back, is put y back from here at distance d. Where the field grows fast
                    // (y > ph, as on a ray moving straight away from a surface or an edge)
                    // that point fell behind the previous sample at almost distance 0, which
                    // the samples contradict: a dark spot on a lit surface. Clamped to the
                    // previous sample, d >= ph there and t - y > 0.
                    let y = (h * h / (2.0 * ph)).min(ph);
                    let d = (h * h - y * y).max(0.0).sqrt();
                    res = res.min(k * d / (t - y));
                    ph = h;
                }
            }
            if exit && soft && res < sdfc_ir::SHADOW_DARK {
                return (0.0, i + 1);
            }
            if let Shadow::Soft { k, improved } = mode
                && exit
            {
                // No later sample can lower res: each is at least floor * k (the improved
                // estimate at least 1 / sqrt(2) of that), and far enough not to hit.
                let f = self.floor(ro, rd, t, end);
                let share = if improved { FRAC_1_SQRT_2 } else { 1.0 };
                if k * share * f >= res && f * t >= eps {
                    return (Self::shadow_value(mode, res), i + 1);
                }
            }
            t += h;
        }
        (Self::shadow_value(mode, res), self.k.shadow_steps)
    }

    fn shadow_value(mode: Shadow, res: f32) -> f32 {
        if matches!(mode, Shadow::Hard) {
            1.0
        } else {
            res.clamp(0.0, 1.0)
        }
    }

    /// Diffuse and specular light from every light, with shadows, and the shadow rays'
    /// steps.
    pub fn lights(&self, p: Vec3, n: Vec3, v: Vec3, s: &Surface) -> (Vec3, u32) {
        let mut c = Vec3::ZERO;
        let mut steps = 0;
        for light in &self.program.lights {
            let (l, maxt, cone) = match &light.kind {
                LightKind::Sky => {
                    c += Vec3::from(light.color) * sky_light(n, s) * self.occlusion(p, n);
                    continue;
                }
                LightKind::Point { position } => {
                    let to = Vec3::from(*position) - p;
                    (to / to.length(), to.length(), 1.0)
                }
                LightKind::Spot {
                    position,
                    direction,
                    cos_outer,
                    cos_inner,
                } => {
                    let to = Vec3::from(*position) - p;
                    let l = to / to.length();
                    let cone = spot_cone(l, Vec3::from(*direction), *cos_outer, *cos_inner);
                    (l, to.length(), cone)
                }
                LightKind::Directional { direction } => (
                    -Vec3::from(*direction),
                    self.program.settings.max_distance,
                    1.0,
                ),
            };
            let mut term = Vec3::from(light.color) * blinn_phong(n, v, l, s) * cone;
            // The fast lights skip shadow rays towards lights the surface faces away from.
            let faces = !self.program.accel.shadow_exit || n.dot(l) > 0.0;
            if light.shadow != Shadow::None && faces {
                let (lit, n) = self.shadow(light.shadow, p + n * self.k.shadow_bias, l, maxt);
                term *= lit;
                steps += n;
            }
            c += term;
        }
        (c, steps)
    }

    /// What a ray that hits nothing sees.
    pub fn background(&self, rd: Vec3) -> Vec3 {
        match self.program.background {
            Background::Sky => sky::sky(rd),
            Background::Color(c) => Vec3::from(c),
            Background::Gradient { top, bottom } => {
                Vec3::from(bottom).lerp(Vec3::from(top), rd.y * 0.5 + 0.5)
            }
        }
    }

    /// The colour of the ray through `frag`, its primary step count and its shadow rays'
    /// steps.
    pub fn shade_pixel(&self, frag: Vec2, req: &Request) -> ([f32; 4], f32, u32) {
        if !self.program.settings.finish.is_plain() {
            return self.shade_finished(frag, req);
        }
        let cam = req.camera;
        let eye = Vec3::from(cam.position);
        let rd = camera::ray(
            frag,
            Vec2::new(req.width as f32, req.height as f32),
            eye,
            Vec3::from(cam.target),
            cam.fov_y,
        );
        let cone = (0.5 * cam.fov_y).tan() / req.height as f32;
        let (t, steps) = self.march(eye, rd, cone);
        if req.view == View::Steps {
            let g = (steps / self.k.step_view_scale).clamp(0.0, 1.0);
            return ([g, g, g, 1.0], steps, 0);
        }
        if t < 0.0 {
            let b = self.background(rd);
            return ([b.x, b.y, b.z, 1.0], steps, 0);
        }
        let p = eye + rd * t;
        let n = self.normal(p);
        let s = self.frame.sample(p).surface;
        let (light, shadow_steps) = self.lights(p, n, -rd, &s);
        let col = (s.albedo * s.ambient + light).clamp(Vec3::ZERO, Vec3::ONE);
        ([col.x, col.y, col.z, 1.0], steps, shadow_steps)
    }
}

// The prelude items below are free functions, callable on their own so that
// tests/prelude_twins.rs can check each against the GPU.

/// The prelude's `box_span`: the part `(t_in, t_out)` of the ray `ro + t rd`,
/// `0 <= t <= max_distance`, inside the box `lo..hi`; `t_in > t_out` when it misses.
pub fn box_span(ro: Vec3, rd: Vec3, lo: Vec3, hi: Vec3, max_distance: f32) -> (f32, f32) {
    let mut span = (0.0f32, max_distance);
    for i in 0..3 {
        if rd[i].abs() < 1e-9 {
            if ro[i] < lo[i] || ro[i] > hi[i] {
                return (1.0, 0.0);
            }
        } else {
            let a = (lo[i] - ro[i]) / rd[i];
            let b = (hi[i] - ro[i]) / rd[i];
            span = (span.0.max(a.min(b)), span.1.min(a.max(b)));
        }
    }
    span
}

/// The prelude's `box_floor`: the least excess over the box `lo..hi` of `ro + t' rd`,
/// divided by `t'`, for `t'` in `t..end`. Each side's excess, `a + s t'`, gives `a / t' + s`,
/// monotonic in `t'`, so its least value is at `t` or `end`; the excess is the largest side's.
pub fn box_floor(ro: Vec3, rd: Vec3, t: f32, end: f32, lo: Vec3, hi: Vec3) -> f32 {
    let (a, b) = (lo - ro, ro - hi);
    let (it, ie) = (1.0 / t, 1.0 / end);
    let near = ((a * it).min(a * ie) - rd).max((b * it).min(b * ie) + rd);
    near.max_element()
}

/// The prelude's `plane_floor`: the lesser of `f` and the least value of the plane's field
/// `dot(p, n) - d` divided by `t'`, for `t'` in `t..end`.
pub fn plane_floor(f: f32, ro: Vec3, rd: Vec3, t: f32, end: f32, n: Vec3, d: f32) -> f32 {
    let a = ro.dot(n) - d;
    f.min((a * (1.0 / t)).min(a * (1.0 / end)) + rd.dot(n))
}

/// The prelude's `plane_hit`: the nearer of `t` and where the ray comes within
/// `epsilon / 2` of the solid below the plane `dot(p, n) = d` (0 when it starts inside).
pub fn plane_hit(t: f32, ro: Vec3, rd: Vec3, n: Vec3, d: f32, epsilon: f32) -> f32 {
    let height = ro.dot(n) - d;
    if height <= 0.0 {
        return 0.0;
    }
    let along = rd.dot(n);
    if along < 0.0 {
        return t.min((height - 0.5 * epsilon).max(0.0) / -along);
    }
    t
}

/// The prelude's `blinn_phong`: diffuse plus Blinn-Phong specular for unit normal `n`, view
/// `v` and light direction `l`.
pub fn blinn_phong(n: Vec3, v: Vec3, l: Vec3, s: &Surface) -> Vec3 {
    let diff = n.dot(l).max(0.0);
    if diff <= 0.0 {
        return Vec3::ZERO;
    }
    let h = (l + v).normalize();
    let spec = n.dot(h).max(0.0).powf(s.shininess);
    s.albedo * (s.diffuse * diff) + Vec3::splat(s.specular * spec)
}

/// The prelude's `sky_light`: diffuse light from the sky's hemisphere above.
pub fn sky_light(n: Vec3, s: &Surface) -> Vec3 {
    s.albedo * (s.diffuse * (0.5 + 0.5 * n.y))
}

/// The prelude's `spot_cone`: 1 inside the cone, 0 outside, smooth across the soft edge
/// (`smoothstep(cos_outer, cos_inner, dot(-to_light, direction))`).
pub fn spot_cone(to_light: Vec3, direction: Vec3, cos_outer: f32, cos_inner: f32) -> f32 {
    let x = (-to_light).dot(direction);
    let t = ((x - cos_outer) / (cos_inner - cos_outer)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}
