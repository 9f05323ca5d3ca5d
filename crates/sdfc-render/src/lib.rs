//! sdfc's renderers: headless wgpu (WGSL or GLSL 4.50 through naga) and a parallel CPU
//! renderer over the same folded IR, with step statistics, PNG output and image comparison.
//! It knows nothing of RON.

pub mod camera;
pub mod compare;
pub mod cpu;
pub mod gpu;
pub mod png;
pub mod replace;
pub mod uniforms;

use sdfc_ir::Camera;

/// What the image shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum View {
    /// Lit surfaces and the background.
    Shaded,
    /// Primary-ray step counts in grey: black fewest, white at the step view's scale.
    Steps,
}

impl View {
    /// The host interface's `view_mode`.
    pub fn mode(self) -> i32 {
        match self {
            View::Shaded => 0,
            View::Steps => 1,
        }
    }
}

/// One image to render.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Request {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The viewpoint.
    pub camera: Camera,
    /// Seconds, for animated scenes.
    pub time: f32,
    /// Shaded or step view.
    pub view: View,
}

/// Primary-ray step statistics of one image.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepStats {
    /// Mean steps per pixel.
    pub mean: f64,
    /// Most steps any pixel took.
    pub max: u32,
    /// Mean shadow-ray steps per pixel (all lights), where the scene casts shadows.
    pub shadow_mean: Option<f64>,
}

impl StepStats {
    /// Statistics of per-pixel step counts.
    pub fn of(steps: &[f32]) -> StepStats {
        if steps.is_empty() {
            return StepStats::default();
        }
        let sum: f64 = steps.iter().map(|&s| s as f64).sum();
        StepStats {
            mean: sum / steps.len() as f64,
            max: steps.iter().fold(0.0f32, |a, &b| a.max(b)) as u32,
            shadow_mean: None,
        }
    }

    /// With the mean of per-pixel shadow steps, where the scene casts shadows.
    pub fn with_shadows(self, shadows: bool, shadow_steps: &[f32]) -> StepStats {
        StepStats {
            shadow_mean: (shadows && !shadow_steps.is_empty()).then(|| {
                shadow_steps.iter().map(|&s| s as f64).sum::<f64>() / shadow_steps.len() as f64
            }),
            ..self
        }
    }
}

/// Whether any of `program`'s lights casts shadows.
pub fn casts_shadows(program: &sdfc_ir::Program) -> bool {
    program
        .lights
        .iter()
        .any(|l| l.shadow != sdfc_ir::Shadow::None)
}

/// A rendered image.
#[derive(Debug, Clone)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// RGBA8, rows top to bottom.
    pub rgba: Vec<u8>,
    /// Primary-ray steps per pixel.
    pub stats: StepStats,
    /// What rendered it ("Vulkan: llvmpipe ..." or "CPU (8 threads)").
    pub device: String,
    /// Seconds the render itself took (after any warm-up).
    pub seconds: f64,
}

/// Why rendering failed.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No wgpu adapter could be found.
    #[error("no GPU adapter found: {0}")]
    NoAdapter(String),
    /// The adapter refused to create a device.
    #[error("the GPU adapter could not open a device: {0}")]
    Device(String),
    /// The generated shader failed validation (a compiler bug).
    #[error(transparent)]
    Shader(#[from] sdfc_codegen::ValidationError),
    /// A hand-written shader is not valid WGSL or does not follow the host interface.
    #[error("{0}")]
    Interface(String),
    /// wgpu reported an error while building pipelines or rendering.
    #[error("GPU error: {0}")]
    Gpu(String),
    /// The requested size is zero or beyond the device's limits.
    #[error("image size {width}x{height} is not supported (1 to {max} pixels per side)")]
    Size {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The largest side allowed.
        max: u32,
    },
    /// The baked grids' words are larger than one storage-buffer binding on this device.
    #[error(
        "the baked grids' data is {bytes} bytes, more than this device binds as one storage buffer ({limit} bytes); build without `grid` in --accel"
    )]
    GridTooLarge {
        /// The words' size in bytes.
        bytes: u64,
        /// The device's limit in bytes.
        limit: u64,
    },
    /// The program has baked grids, and the device has no storage buffers in fragment
    /// shaders to bind them at binding 2.
    #[error(
        "the program has baked grids, whose data the shaders read from a storage buffer, and this device has no storage buffers in fragment shaders; build without `grid` in --accel"
    )]
    NoGridBinding,
    /// The PNG could not be written.
    #[error("cannot write `{path}`: {reason}")]
    Write {
        /// The path.
        path: String,
        /// Why.
        reason: String,
    },
}
