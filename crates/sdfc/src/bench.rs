//! `sdfc bench`: frame times and step statistics of one scene, as one JSON object per line.

use sdfc_render::{Request, StepStats, View};

use crate::cli::DeviceArg;
use crate::diagnostics::Failure;
use crate::render::Device;

/// A hand-written WGSL module to benchmark instead of the generated shader.
pub struct HandWritten {
    /// Its path, as given.
    pub path: String,
    /// Its text.
    pub source: String,
}

impl HandWritten {
    /// Reads `path`.
    pub fn read(path: &str) -> Result<HandWritten, Failure> {
        let source = std::fs::read_to_string(path)
            .map_err(|e| Failure::Plain(format!("cannot read `{path}`: {e}")))?;
        Ok(HandWritten {
            path: path.into(),
            source,
        })
    }
}

/// What `sdfc bench` measured.
pub struct Measurement {
    /// The scene file.
    pub scene: String,
    /// What was measured: `generated`, `naive`, `generated LIST` for another acceleration
    /// set (`--accel`'s words), or the shader's path.
    pub shader: String,
    /// The adapter (or CPU renderer) and backend.
    pub device: String,
    /// What drew the image: `compute` or `fragment` on a GPU, `cpu` on the CPU renderer.
    pub pass: &'static str,
    /// Image size.
    pub width: u32,
    /// Image size.
    pub height: u32,
    /// Frame times in milliseconds, in the order measured.
    pub frames_ms: Vec<f64>,
    /// How the frames were timed.
    pub timing: &'static str,
    /// Steps per pixel; `None` for a hand-written shader without `fs_steps`.
    pub steps: Option<StepStats>,
}

impl Measurement {
    /// The JSON line.
    pub fn json(&self) -> String {
        let mut sorted = self.frames_ms.clone();
        sorted.sort_by(f64::total_cmp);
        let median = if sorted.is_empty() {
            0.0
        } else {
            sorted[sorted.len() / 2]
        };
        let esc = |s: &str| s.replace('\\', "\\\\").replace('"', "\\\"");
        let steps = match &self.steps {
            Some(s) => {
                let shadow = s
                    .shadow_mean
                    .map_or(String::new(), |m| format!(",\"mean_shadow_steps\":{m:.3}"));
                format!(
                    "\"mean_steps\":{:.3},\"max_steps\":{}{shadow}",
                    s.mean, s.max
                )
            }
            None => "\"mean_steps\":null,\"max_steps\":null".into(),
        };
        format!(
            "{{\"scene\":\"{}\",\"shader\":\"{}\",\"device\":\"{}\",\"pass\":\"{}\",\"resolution\":[{},{}],\"frames\":{},\"ms_per_frame\":{:.4},\"ms_min\":{:.4},\"ms_max\":{:.4},{steps},\"timing\":\"{}\"}}",
            esc(&self.scene),
            esc(&self.shader),
            esc(&self.device),
            self.pass,
            self.width,
            self.height,
            sorted.len(),
            median,
            sorted.first().copied().unwrap_or(0.0),
            sorted.last().copied().unwrap_or(0.0),
            self.timing,
        )
    }
}

/// How `accel` is named in the output.
pub fn label(accel: &sdfc_ir::Accel) -> String {
    if *accel == sdfc_ir::Accel::default() {
        "generated".into()
    } else if !accel.any() {
        "naive".into()
    } else {
        format!("generated {accel}")
    }
}

/// Measures `frames` frames of `program` (or of `shader`, with the program's camera) at
/// `req` on `device`, drawn by `pass` on a GPU.
pub fn measure(
    scene: &str,
    program: &sdfc_ir::Program,
    shader: Option<&HandWritten>,
    req: &Request,
    frames: usize,
    (device, pass): (DeviceArg, sdfc_render::gpu::Pass),
) -> Result<Measurement, Failure> {
    if frames == 0 {
        return Err(Failure::Plain("--frames must be at least 1".into()));
    }
    let dev = Device::open(if device == DeviceArg::Auto {
        DeviceArg::Gpu
    } else {
        device
    })?;
    let fail = |e: sdfc_render::RenderError| Failure::Plain(e.to_string());
    let name = shader.map_or_else(|| label(&program.accel), |s| s.path.clone());
    match &dev {
        Device::Gpu(gpu) => {
            let prepared = match shader {
                // A hand-written shader of a scene with baked grids walks the same words.
                Some(s) => gpu.prepare_wgsl_with_grid(
                    &s.source,
                    &s.path,
                    &sdfc_codegen::grid_data(program),
                ),
                None => gpu.prepare(program, sdfc_render::gpu::ShaderPath::Wgsl),
            }
            .and_then(|p| p.with_pass(pass))
            .map_err(fail)?;
            let (times, gpu_timed) = prepared.time_frames(req, frames).map_err(fail)?;
            let steps_req = Request {
                view: View::Shaded,
                ..*req
            };
            let steps = if prepared.has_steps() {
                Some(prepared.steps(&steps_req).map_err(fail)?)
            } else {
                None
            };
            Ok(Measurement {
                scene: scene.into(),
                shader: name,
                device: gpu.describe(),
                pass: prepared.pass_name(),
                width: req.width,
                height: req.height,
                frames_ms: times.iter().map(|s| s * 1e3).collect(),
                timing: if gpu_timed {
                    "GPU timestamps around the pass, after one warm-up frame"
                } else {
                    "wall clock per submitted frame, after one warm-up frame"
                },
                steps,
            })
        }
        Device::Cpu => {
            if shader.is_some() {
                return Err(Failure::Plain(
                    "--shader runs a WGSL module, which needs --device gpu".into(),
                ));
            }
            let mut times = vec![];
            let mut stats = StepStats::default();
            let mut device = String::new();
            for _ in 0..frames {
                let img = sdfc_render::cpu::render(program, req);
                times.push(img.seconds * 1e3);
                stats = img.stats;
                device = img.device;
            }
            Ok(Measurement {
                scene: scene.into(),
                shader: name,
                device,
                pass: "cpu",
                width: req.width,
                height: req.height,
                frames_ms: times,
                timing: "wall clock per frame",
                steps: Some(stats),
            })
        }
    }
}
