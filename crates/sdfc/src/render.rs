//! `sdfc render` and `sdfc tasks`: choosing the device, the camera, and writing the files.

use sdfc_ir::{Camera, Program};
use sdfc_render::gpu::{Gpu, ShaderPath};
use sdfc_render::{Image, Request, View};

use rayon::prelude::*;

use crate::cli::{DeviceArg, RenderTargetArg, ViewArg};
use crate::diagnostics::Failure;

/// Where images are rendered, chosen once per command.
pub enum Device {
    /// A wgpu adapter.
    Gpu(Box<Gpu>),
    /// The CPU renderer.
    Cpu,
}

impl Device {
    /// Opens the device `arg` asks for, saying on stderr which one it is.
    pub fn open(arg: DeviceArg) -> Result<Device, Failure> {
        if arg == DeviceArg::Cpu {
            eprintln!(
                "sdfc: rendering on the CPU renderer ({} threads)",
                rayon_threads()
            );
            return Ok(Device::Cpu);
        }
        match Gpu::new() {
            Ok(gpu) => {
                eprintln!("sdfc: rendering on {}", gpu.describe());
                Ok(Device::Gpu(Box::new(gpu)))
            }
            Err(e) if arg == DeviceArg::Auto => {
                eprintln!(
                    "sdfc: {e}; rendering on the CPU renderer instead ({} threads)",
                    rayon_threads()
                );
                Ok(Device::Cpu)
            }
            Err(e) => Err(Failure::Plain(format!(
                "{e} (use --device cpu to render without a GPU)"
            ))),
        }
    }

    /// Builds what renders `program`: the GPU pipelines (slow for large scenes on a software
    /// adapter, so it reports progress after a second), or the CPU renderer.
    pub fn prepare<'a>(
        &'a self,
        program: &'a Program,
        path: ShaderPath,
    ) -> Result<Prepared<'a>, Failure> {
        match self {
            Device::Gpu(gpu) => {
                let why = gpu.is_software().then_some(
                    "a software adapter compiles the shader on the CPU, longer for larger scenes",
                );
                let p = crate::progress::stage("building the GPU pipelines", why, || {
                    gpu.prepare(program, path)
                })
                .map_err(|e| Failure::Plain(e.to_string()))?;
                Ok(Prepared::Gpu(
                    Box::new(p),
                    gpu.describe(),
                    gpu.is_software(),
                ))
            }
            Device::Cpu => Ok(Prepared::Cpu(program)),
        }
    }

    /// Renders one shaded image of `program`.
    pub fn render(
        &self,
        program: &Program,
        req: &Request,
        path: ShaderPath,
    ) -> Result<Image, Failure> {
        Ok(self.prepare(program, path)?.frame(req, None)?.0)
    }
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Parses a point flag: `X,Y,Z` or `"X Y Z"`.
pub fn parse_point(flag: &str, text: &str) -> Result<[f32; 3], Failure> {
    crate::point::parse(text).map_err(|(col, why)| {
        Failure::Plain(format!(
            "{flag} expects three finite numbers `X,Y,Z`, found `{text}` ({why} at column {col})"
        ))
    })
}

/// The camera the flags ask for.
pub fn camera(
    program: &Program,
    name: Option<&str>,
    position: Option<&str>,
    target: Option<&str>,
    fov: Option<f32>,
) -> Result<Camera, Failure> {
    let mut cam = match name {
        Some(n) => program.camera(n).ok_or_else(|| {
            let names: Vec<&str> = program.cameras.iter().map(|(n, _)| n.as_str()).collect();
            Failure::Plain(format!(
                "no camera named `{n}`; the cameras are {}",
                names.join(", ")
            ))
        })?,
        None => program.cameras[program.screenshot_camera].1,
    };
    if let Some(p) = position {
        cam.position = parse_point("--camera-position", p)?;
    }
    if let Some(t) = target {
        cam.target = parse_point("--camera-target", t)?;
    }
    if let Some(f) = fov {
        if !(f > 0.0 && f < 180.0) {
            return Err(Failure::Plain(format!(
                "--fov must be between 0 and 180 degrees, found {f}"
            )));
        }
        cam.fov_y = f.to_radians();
    }
    if cam.position == cam.target {
        return Err(Failure::Plain(
            "the camera's position equals its target; it has no direction to look in".into(),
        ));
    }
    Ok(cam)
}

/// The view flag as a render view.
pub fn view(v: ViewArg) -> View {
    match v {
        ViewArg::Shaded => View::Shaded,
        ViewArg::Steps => View::Steps,
    }
}

/// The render target flag as a shader path.
pub fn shader(t: RenderTargetArg) -> ShaderPath {
    match t {
        RenderTargetArg::Wgsl => ShaderPath::Wgsl,
        RenderTargetArg::Glsl450 => ShaderPath::Glsl450,
    }
}

/// The one-line report of a render.
pub fn summary(what: &str, img: &Image) -> String {
    format!(
        "{what}: {}x{} in {:.1} ms on {}; steps per pixel: mean {:.2}, max {}",
        img.width,
        img.height,
        img.seconds * 1e3,
        img.device,
        img.stats.mean,
        img.stats.max
    )
}

/// A scene ready to render frame after frame.
pub enum Prepared<'a> {
    /// GPU pipelines, the adapter's description and whether it is a software one.
    Gpu(Box<sdfc_render::gpu::Prepared<'a>>, String, bool),
    /// The CPU renderer.
    Cpu(&'a Program),
}

/// The largest side the CPU renderer accepts.
const CPU_MAX_SIDE: u32 = 16384;

impl Prepared<'_> {
    /// What makes a frame slow here, said when one takes over a second.
    pub fn why_slow(&self) -> Option<&'static str> {
        match self {
            Prepared::Gpu(_, _, true) => Some(
                "a software adapter compiles the shader when it first draws it, once for the picture and once for the step counts, which takes minutes for thousands of shapes; `--device cpu --accel clip,relax,tetra,shadow,bounds` is then faster",
            ),
            Prepared::Gpu(..) => None,
            Prepared::Cpu(program) if !program.accel.bounds => Some(
                "every step evaluates every shape; `--accel clip,relax,tetra,shadow,bounds` skips the far ones",
            ),
            Prepared::Cpu(_) => None,
        }
    }

    /// Renders `req`; a step view is drawn here from the per-pixel step counts with white at
    /// `step_scale` steps, or at the frame's maximum, and the scale used is returned.
    pub fn frame(
        &self,
        req: &Request,
        step_scale: Option<f32>,
    ) -> Result<(Image, Option<f32>), Failure> {
        let fail = |e: sdfc_render::RenderError| Failure::Plain(e.to_string());
        if let Prepared::Cpu(_) = self
            && (req.width == 0
                || req.height == 0
                || req.width > CPU_MAX_SIDE
                || req.height > CPU_MAX_SIDE)
        {
            return Err(fail(sdfc_render::RenderError::Size {
                width: req.width,
                height: req.height,
                max: CPU_MAX_SIDE,
            }));
        }
        if req.view == View::Shaded {
            let img = match self {
                Prepared::Gpu(p, ..) => p.render(req).map_err(fail)?,
                Prepared::Cpu(program) => sdfc_render::cpu::render(program, req),
            };
            return Ok((img, None));
        }
        let start = std::time::Instant::now();
        let (counts, device) = match self {
            Prepared::Gpu(p, device, _) => (p.step_counts(req).map_err(fail)?, device.clone()),
            Prepared::Cpu(program) => {
                let r = sdfc_render::cpu::Renderer::new(program, req.time);
                let w = req.width as usize;
                let counts: Vec<f32> = (0..w * req.height as usize)
                    .into_par_iter()
                    .map(|i| {
                        let frag = glam::Vec2::new((i % w) as f32 + 0.5, (i / w) as f32 + 0.5);
                        r.shade_pixel(frag, req).1
                    })
                    .collect();
                let device = format!("CPU renderer ({} threads)", rayon::current_num_threads());
                (counts, device)
            }
        };
        let seconds = start.elapsed().as_secs_f64();
        let stats = sdfc_render::StepStats::of(&counts);
        let scale = step_scale.unwrap_or(stats.max.max(1) as f32);
        Ok((
            Image {
                width: req.width,
                height: req.height,
                rgba: step_grey(&counts, scale),
                stats,
                device,
                seconds,
            },
            Some(scale),
        ))
    }
}

/// Step counts as grey RGBA: black for none, white from `scale` steps up.
pub fn step_grey(counts: &[f32], scale: f32) -> Vec<u8> {
    counts
        .iter()
        .flat_map(|&n| {
            let g = ((n / scale).clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
            [g, g, g, 255]
        })
        .collect()
}

/// The most frames one animation may have, so that a slip in `--fps` or the range does not
/// start hours of rendering.
pub const MAX_FRAMES: usize = 10_000;

/// The frames' times of an animation, or `None` for a still image: `--time-range START:END`
/// at `fps` (END excluded, so a loop does not repeat its first frame), else with `--orbit`
/// `frames` frames (36 by default) at `time`.
pub fn times(
    time: f32,
    range: Option<&str>,
    fps: u32,
    orbit: bool,
    frames: Option<usize>,
) -> Result<Option<Vec<f32>>, Failure> {
    let plain = |m: String| Err(Failure::Plain(m));
    if !(1..=1000).contains(&fps) {
        return plain(format!("--fps must be from 1 to 1000, found {fps}"));
    }
    let n = match (range, frames) {
        (Some(r), _) => {
            let parse = |s: &str| s.trim().parse::<f32>().ok().filter(|v| v.is_finite());
            let Some((a, b)) = r
                .split_once(':')
                .and_then(|(a, b)| Some((parse(a)?, parse(b)?)))
            else {
                return plain(format!(
                    "--time-range expects `START:END` in seconds, such as `0:2.5`, found `{r}`"
                ));
            };
            if b <= a {
                return plain(format!("--time-range `{r}`: END must be after START"));
            }
            let n = ((b - a) as f64 * fps as f64).round().max(1.0);
            if n > MAX_FRAMES as f64 {
                return plain(format!(
                    "--time-range `{r}` at {fps} fps is {n} frames; the limit is {MAX_FRAMES}"
                ));
            }
            return Ok(Some(
                (0..n as usize).map(|k| a + k as f32 / fps as f32).collect(),
            ));
        }
        (None, Some(n)) => n,
        (None, None) if orbit => 36,
        (None, None) => return Ok(None),
    };
    if !(1..=MAX_FRAMES).contains(&n) {
        return plain(format!(
            "--frames must be from 1 to {MAX_FRAMES}, found {n}"
        ));
    }
    Ok(Some(vec![time; n]))
}

/// `cam` moved `k / n` of a turn around its target, about the vertical axis.
pub fn orbit(cam: Camera, k: usize, n: usize) -> Camera {
    let angle = std::f32::consts::TAU * k as f32 / n.max(1) as f32;
    let (s, c) = angle.sin_cos();
    let t = glam::Vec3::from(cam.target);
    let d = glam::Vec3::from(cam.position) - t;
    let p = t + glam::Vec3::new(d.x * c + d.z * s, d.y, d.z * c - d.x * s);
    Camera {
        position: p.into(),
        ..cam
    }
}

/// Says on stderr which step count the step view drew as white.
pub fn report_step_scale(scale: f32, given: bool, default: &str) {
    if given {
        eprintln!("sdfc: step view: white is {scale} steps (--step-scale)");
    } else {
        eprintln!("sdfc: step view: white is {scale} steps ({default}; --step-scale N sets it)");
    }
}

/// What an animation's frames added up to, for its one-line report.
#[derive(Default)]
pub struct Totals {
    frames: usize,
    size: (u32, u32),
    seconds: f64,
    mean_steps: f64,
    max_steps: u32,
    device: String,
}

impl Totals {
    /// Counts one frame.
    pub fn add(&mut self, img: &Image) {
        self.frames += 1;
        self.size = (img.width, img.height);
        self.seconds += img.seconds;
        self.mean_steps += img.stats.mean;
        self.max_steps = self.max_steps.max(img.stats.max);
        self.device.clone_from(&img.device);
    }

    /// The one-line report of the animation written to `what`.
    pub fn line(&self, what: &str, fps: u32) -> String {
        let n = self.frames.max(1) as f64;
        format!(
            "{what}: {} frames of {}x{} at {fps} fps, {:.1} ms per frame on {}; steps per pixel: mean {:.1}, max {}",
            self.frames,
            self.size.0,
            self.size.1,
            self.seconds * 1e3 / n,
            self.device,
            self.mean_steps / n,
            self.max_steps,
        )
    }
}
