//! The CPU renderer: the prelude's march, normals, shadows, lighting, sky and step view in
//! Rust, over the folded IR, in parallel. It is the fallback without a GPU and the oracle the
//! GPU images are tested against.

pub mod sky;

use glam::{Vec2, Vec3};
use rayon::prelude::*;
use sdfc_ir::eval::{Frame, Surface};
use sdfc_ir::{Background, LightKind, MarchConstants, Program, Shadow};

use crate::{Image, Request, StepStats, View, camera};

/// Renders `req` on the CPU.
pub fn render(program: &Program, req: &Request) -> Image {
    let start = std::time::Instant::now();
    let r = Renderer {
        program,
        frame: Frame::new(program, req.time),
        k: program.march_constants(),
    };
    let (w, h) = (req.width as usize, req.height as usize);
    let pixels: Vec<([f32; 4], f32)> = (0..w * h)
        .into_par_iter()
        .map(|i| {
            let frag = Vec2::new((i % w) as f32 + 0.5, (i / w) as f32 + 0.5);
            r.shade_pixel(frag, req)
        })
        .collect();
    let mut rgba = Vec::with_capacity(w * h * 4);
    for (c, _) in &pixels {
        rgba.extend(c.iter().map(|&v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8));
    }
    let steps: Vec<f32> = pixels.iter().map(|&(_, s)| s).collect();
    Image {
        width: req.width,
        height: req.height,
        rgba,
        stats: StepStats::of(&steps),
        device: format!("CPU renderer ({} threads)", rayon::current_num_threads()),
        seconds: start.elapsed().as_secs_f64(),
    }
}

/// The per-pixel pipeline, one definition of each formula.
pub struct Renderer<'a> {
    program: &'a Program,
    frame: Frame<'a>,
    k: MarchConstants,
}

impl<'a> Renderer<'a> {
    /// A renderer of `program` at `time`.
    pub fn new(program: &'a Program, time: f32) -> Self {
        Renderer {
            program,
            frame: Frame::new(program, time),
            k: program.march_constants(),
        }
    }

    fn sdf(&self, p: Vec3) -> f32 {
        self.frame.distance(p)
    }

    /// Sphere tracing: (distance travelled or -1 on a miss, steps taken).
    pub fn march(&self, ro: Vec3, rd: Vec3) -> (f32, f32) {
        let s = self.program.settings;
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

    /// The normal by central differences.
    pub fn normal(&self, p: Vec3) -> Vec3 {
        let e = self.k.normal_epsilon;
        let (x, y, z) = (Vec3::X * e, Vec3::Y * e, Vec3::Z * e);
        Vec3::new(
            self.sdf(p + x) - self.sdf(p - x),
            self.sdf(p + y) - self.sdf(p - y),
            self.sdf(p + z) - self.sdf(p - z),
        )
        .normalize()
    }

    /// How much of a light at distance `maxt` along `rd` reaches `ro` (0 = fully shadowed).
    pub fn shadow(&self, mode: Shadow, ro: Vec3, rd: Vec3, maxt: f32) -> f32 {
        let eps = self.program.settings.epsilon;
        let mut res = 1.0f32;
        let mut t = self.k.shadow_start;
        let mut ph = 1e10f32;
        for _ in 0..self.k.shadow_steps {
            if t >= maxt {
                break;
            }
            let h = self.sdf(ro + rd * t);
            if h < eps {
                return 0.0;
            }
            match mode {
                Shadow::None | Shadow::Hard => {}
                Shadow::Soft { k, improved: false } => res = res.min(k * h / t),
                Shadow::Soft { k, improved: true } => {
                    let y = h * h / (2.0 * ph);
                    let d = (h * h - y * y).max(0.0).sqrt();
                    res = res.min(k * d / (t - y).max(0.0));
                    ph = h;
                }
            }
            t += h;
        }
        if matches!(mode, Shadow::Hard) {
            1.0
        } else {
            res.clamp(0.0, 1.0)
        }
    }

    fn blinn_phong(n: Vec3, v: Vec3, l: Vec3, s: &Surface) -> Vec3 {
        let diff = n.dot(l).max(0.0);
        if diff <= 0.0 {
            return Vec3::ZERO;
        }
        let h = (l + v).normalize();
        let spec = n.dot(h).max(0.0).powf(s.shininess);
        s.albedo * (s.diffuse * diff) + Vec3::splat(s.specular * spec)
    }

    /// Diffuse and specular light from every light, with shadows.
    pub fn lights(&self, p: Vec3, n: Vec3, v: Vec3, s: &Surface) -> Vec3 {
        let mut c = Vec3::ZERO;
        for light in &self.program.lights {
            let (l, maxt, cone) = match &light.kind {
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
                    let x = (-l).dot(Vec3::from(*direction));
                    let t = ((x - cos_outer) / (cos_inner - cos_outer)).clamp(0.0, 1.0);
                    (l, to.length(), t * t * (3.0 - 2.0 * t))
                }
                LightKind::Directional { direction } => (
                    -Vec3::from(*direction),
                    self.program.settings.max_distance,
                    1.0,
                ),
            };
            let mut term = Vec3::from(light.color) * Self::blinn_phong(n, v, l, s) * cone;
            if light.shadow != Shadow::None {
                term *= self.shadow(light.shadow, p + n * self.k.shadow_bias, l, maxt);
            }
            c += term;
        }
        c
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

    /// The colour of the ray through `frag` and its primary step count.
    pub fn shade_pixel(&self, frag: Vec2, req: &Request) -> ([f32; 4], f32) {
        let cam = req.camera;
        let eye = Vec3::from(cam.position);
        let rd = camera::ray(
            frag,
            Vec2::new(req.width as f32, req.height as f32),
            eye,
            Vec3::from(cam.target),
            cam.fov_y,
        );
        let (t, steps) = self.march(eye, rd);
        if req.view == View::Steps {
            let g = (steps / self.k.step_view_scale).clamp(0.0, 1.0);
            return ([g, g, g, 1.0], steps);
        }
        if t < 0.0 {
            let b = self.background(rd);
            return ([b.x, b.y, b.z, 1.0], steps);
        }
        let p = eye + rd * t;
        let n = self.normal(p);
        let s = self.frame.sample(p).surface;
        let col = (s.albedo * s.ambient + self.lights(p, n, -rd, &s)).clamp(Vec3::ZERO, Vec3::ONE);
        ([col.x, col.y, col.z, 1.0], steps)
    }
}
