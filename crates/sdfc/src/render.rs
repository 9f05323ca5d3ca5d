//! `sdfc render` and `sdfc tasks`: choosing the device, the camera, and writing the files.

use sdfc_ir::{Camera, Program};
use sdfc_render::gpu::{Gpu, ShaderPath};
use sdfc_render::{Image, Request, View};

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

    /// Renders one image of `program`.
    pub fn render(
        &self,
        program: &Program,
        req: &Request,
        path: ShaderPath,
    ) -> Result<Image, Failure> {
        let fail = |e: sdfc_render::RenderError| Failure::Plain(e.to_string());
        match self {
            Device::Gpu(gpu) => gpu
                .prepare(program, path)
                .and_then(|p| p.render(req))
                .map_err(fail),
            Device::Cpu => {
                let max = 16384;
                if req.width == 0 || req.height == 0 || req.width > max || req.height > max {
                    return Err(fail(sdfc_render::RenderError::Size {
                        width: req.width,
                        height: req.height,
                        max,
                    }));
                }
                Ok(sdfc_render::cpu::render(program, req))
            }
        }
    }
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Parses `X,Y,Z`.
pub fn parse_point(flag: &str, text: &str) -> Result<[f32; 3], Failure> {
    let parts: Vec<Result<f32, _>> = text.split(',').map(|s| s.trim().parse::<f32>()).collect();
    match parts.as_slice() {
        [Ok(x), Ok(y), Ok(z)] if x.is_finite() && y.is_finite() && z.is_finite() => {
            Ok([*x, *y, *z])
        }
        _ => Err(Failure::Plain(format!(
            "{flag} expects three finite numbers `X,Y,Z`, found `{text}`"
        ))),
    }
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
        "{what}: {}x{} in {:.1} ms on {}; steps per pixel: mean {:.1}, max {}",
        img.width,
        img.height,
        img.seconds * 1e3,
        img.device,
        img.stats.mean,
        img.stats.max
    )
}
