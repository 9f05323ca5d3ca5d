//! `sdfc bench`: frame times and step statistics of one scene, as one JSON object per line.

use sdfc_render::{Request, StepStats, View};

use crate::cli::DeviceArg;
use crate::diagnostics::Failure;
use crate::render::Device;

/// What `sdfc bench` measured.
pub struct Measurement {
    /// The scene file.
    pub scene: String,
    /// The adapter (or CPU renderer) and backend.
    pub device: String,
    /// Image size.
    pub width: u32,
    /// Image size.
    pub height: u32,
    /// Frame times in milliseconds, in the order measured.
    pub frames_ms: Vec<f64>,
    /// Primary-ray steps per pixel.
    pub steps: StepStats,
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
        format!(
            "{{\"scene\":\"{}\",\"device\":\"{}\",\"resolution\":[{},{}],\"frames\":{},\"ms_per_frame\":{:.4},\"ms_min\":{:.4},\"ms_max\":{:.4},\"mean_steps\":{:.3},\"max_steps\":{},\"timing\":\"wall clock per submitted frame, after one warm-up frame\"}}",
            esc(&self.scene),
            esc(&self.device),
            self.width,
            self.height,
            sorted.len(),
            median,
            sorted.first().copied().unwrap_or(0.0),
            sorted.last().copied().unwrap_or(0.0),
            self.steps.mean,
            self.steps.max
        )
    }
}

/// Measures `frames` frames of `program` at `req` on `device`.
pub fn measure(
    scene: &str,
    program: &sdfc_ir::Program,
    req: &Request,
    frames: usize,
    device: DeviceArg,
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
    match &dev {
        Device::Gpu(gpu) => {
            let prepared = gpu
                .prepare(program, sdfc_render::gpu::ShaderPath::Wgsl)
                .map_err(fail)?;
            let times = prepared.time_frames(req, frames).map_err(fail)?;
            let steps = StepStats::of(
                &prepared
                    .step_counts(&Request {
                        view: View::Shaded,
                        ..*req
                    })
                    .map_err(fail)?,
            );
            Ok(Measurement {
                scene: scene.into(),
                device: gpu.describe(),
                width: req.width,
                height: req.height,
                frames_ms: times.iter().map(|s| s * 1e3).collect(),
                steps,
            })
        }
        Device::Cpu => {
            let mut times = vec![];
            let mut stats = StepStats::default();
            let mut name = String::new();
            for _ in 0..frames {
                let img = sdfc_render::cpu::render(program, req);
                times.push(img.seconds * 1e3);
                stats = img.stats;
                name = img.device;
            }
            Ok(Measurement {
                scene: scene.into(),
                device: name,
                width: req.width,
                height: req.height,
                frames_ms: times,
                steps: stats,
            })
        }
    }
}
