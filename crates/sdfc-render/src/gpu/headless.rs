//! Headless rendering: the generated WGSL (or GLSL 4.50 through naga) drawn as one
//! full-screen triangle into an offscreen target and read back, with step counts and
//! frame timings.

use std::borrow::Cow;

use sdfc_codegen::{Stage, Target};
use sdfc_ir::Program;

use super::adapter::{self, Core};
use super::compute::{self, Kernel, Pass};
use super::pipeline::{Entry, Interface, UniformBlock};
use super::readback::{self, Offscreen};
use super::{pass, timer::Timer};
use crate::uniforms::Uniforms;
use crate::{Image, RenderError, Request, StepStats};

/// Which generated shader draws the colour image.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShaderPath {
    /// The WGSL target.
    Wgsl,
    /// The GLSL 4.50 target, through wgpu's GLSL front end.
    Glsl450,
}

/// An open GPU device, without a window.
pub struct Gpu {
    core: Core,
    interface: Interface,
    /// Whether the device runs the colour image as a compute kernel.
    compute: bool,
}

const COLOR: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Primary-ray steps in red, shadow-ray steps in green.
const STEPS: wgpu::TextureFormat = wgpu::TextureFormat::Rg32Float;
/// Targets the fragment pass draws into.
const DRAWN: wgpu::TextureUsages = wgpu::TextureUsages::RENDER_ATTACHMENT;
/// Headless draws wait as long as the GPU takes: a software adapter compiles a scene of
/// thousands of shapes for minutes on its first draw, and there is no window to keep alive.
const WAIT: Option<std::time::Duration> = None;

impl Gpu {
    /// Opens the best adapter wgpu finds (hardware first, then software such as lavapipe) that
    /// can render both the picture and the step counts.
    pub fn new() -> Result<Gpu, RenderError> {
        let core = adapter::first_backend(|backends| {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends,
                ..wgpu::InstanceDescriptor::new_without_display_handle()
            });
            let core = Core::open(&instance, None)?;
            // Downlevel OpenGL cannot render float targets: there is no headless GPU there,
            // and `--device auto` goes on to the CPU renderer.
            if !core.renders(STEPS) {
                return Err(RenderError::NoAdapter(format!(
                    "{} cannot render the step counts' {STEPS:?} target",
                    core.describe()
                )));
            }
            Ok(core)
        })?;
        let interface = Interface::new(&core.device);
        let compute = compute::supported(&core.adapter);
        Ok(Gpu {
            core,
            interface,
            compute,
        })
    }

    /// The adapter and backend, for the user ("Vulkan: llvmpipe (LLVM 15) \[software\]").
    pub fn describe(&self) -> String {
        self.core.describe()
    }

    /// Whether frames can be timed with GPU timestamp queries.
    pub fn has_timestamps(&self) -> bool {
        self.core.has_timestamps()
    }

    /// Whether the adapter is a software rasteriser.
    pub fn is_software(&self) -> bool {
        self.core.info.device_type == wgpu::DeviceType::Cpu
    }

    /// Builds the pipelines for `program`, bound to its baked grids' words.
    pub fn prepare(
        &self,
        program: &Program,
        path: ShaderPath,
    ) -> Result<Prepared<'_>, RenderError> {
        let mut prepared = self.prepare_generated(program, path)?;
        prepared.shadows = crate::casts_shadows(program);
        Ok(prepared)
    }

    fn prepare_generated(
        &self,
        program: &Program,
        path: ShaderPath,
    ) -> Result<Prepared<'_>, RenderError> {
        let text = sdfc_codegen::generate_with_steps(program)?;
        let grid = sdfc_codegen::grid_data(program);
        let i = &self.interface;
        let wgsl = i.module("sdfc wgsl", wgpu::ShaderSource::Wgsl(Cow::Borrowed(&text)))?;
        match path {
            ShaderPath::Wgsl => {
                let kernel = self.kernel(&text, "sdfc wgsl")?;
                self.pipelines(
                    (&wgsl, "vs_main"),
                    (&wgsl, "fs_main"),
                    Some(&wgsl),
                    kernel,
                    &grid,
                )
            }
            ShaderPath::Glsl450 => {
                let glsl = |stage: Stage, naga_stage, label| {
                    let text = sdfc_codegen::generate(program, Target::Glsl450, stage)?;
                    let source = wgpu::ShaderSource::Glsl {
                        shader: Cow::Owned(text),
                        stage: naga_stage,
                        defines: &[],
                    };
                    i.module(label, source)
                };
                let fs = glsl(
                    Stage::Fragment,
                    wgpu::naga::ShaderStage::Fragment,
                    "sdfc glsl450 fragment",
                )?;
                let vs = glsl(
                    Stage::Vertex,
                    wgpu::naga::ShaderStage::Vertex,
                    "sdfc glsl450 vertex",
                )?;
                self.pipelines((&vs, "main"), (&fs, "main"), Some(&wgsl), None, &grid)
            }
        }
    }

    /// Builds the pipelines for a WGSL module written by hand to the host interface
    /// (`vs_main`, `fs_main` and, where present, `fs_steps`), with an empty grid at binding
    /// 2; `path` names it in errors.
    pub fn prepare_wgsl(&self, source: &str, path: &str) -> Result<Prepared<'_>, RenderError> {
        self.prepare_wgsl_with_grid(source, path, &[])
    }

    /// [`Gpu::prepare_wgsl`] with `grid` (a program's `sdfc_codegen::grid_data`) bound at
    /// binding 2, for a hand-written module that walks that program's baked grids.
    pub fn prepare_wgsl_with_grid(
        &self,
        source: &str,
        path: &str,
        grid: &[u32],
    ) -> Result<Prepared<'_>, RenderError> {
        let module = sdfc_codegen::validate::wgsl_at(source, path)
            .map_err(|e| RenderError::Interface(e.details))?;
        let has = |name: &str, stage: wgpu::naga::ShaderStage| {
            module
                .entry_points
                .iter()
                .any(|e| e.name == name && e.stage == stage)
        };
        for (name, stage) in [
            ("vs_main", wgpu::naga::ShaderStage::Vertex),
            ("fs_main", wgpu::naga::ShaderStage::Fragment),
        ] {
            if !has(name, stage) {
                return Err(RenderError::Interface(format!(
                    "{path}: the host interface needs a {stage:?} entry point `{name}` (docs/host-interface.md)"
                )));
            }
        }
        let steps = has("fs_steps", wgpu::naga::ShaderStage::Fragment);
        let m = self
            .interface
            .module(path, wgpu::ShaderSource::Wgsl(Cow::Borrowed(source)))?;
        let kernel = self.kernel(source, path)?;
        self.pipelines(
            (&m, "vs_main"),
            (&m, "fs_main"),
            steps.then_some(&m),
            kernel,
            grid,
        )
    }

    /// The compute kernel of a host-interface WGSL module, where the device runs one.
    fn kernel(&self, wgsl: &str, label: &str) -> Result<Option<Kernel>, RenderError> {
        if self.compute {
            Kernel::new(&self.interface, wgsl, label)
        } else {
            Ok(None)
        }
    }

    /// The colour pipeline and, where `steps` has an `fs_steps` entry, the step pipeline,
    /// with `grid` bound at binding 2.
    fn pipelines(
        &self,
        vertex: Entry<'_>,
        fragment: Entry<'_>,
        steps: Option<&wgpu::ShaderModule>,
        kernel: Option<Kernel>,
        grid: &[u32],
    ) -> Result<Prepared<'_>, RenderError> {
        let uniforms = self.interface.bindings(grid)?;
        let color = self.interface.pipeline(vertex, fragment, COLOR)?;
        let steps = steps
            .map(|m| {
                self.interface
                    .pipeline((m, "vs_main"), (m, "fs_steps"), STEPS)
            })
            .transpose()?;
        Ok(Prepared {
            gpu: self,
            color,
            kernel,
            steps,
            shadows: false,
            uniforms,
        })
    }
}

/// Pipelines for one program, ready to render many frames.
pub struct Prepared<'g> {
    gpu: &'g Gpu,
    color: wgpu::RenderPipeline,
    /// The colour image as a compute kernel; `None` draws it through the fragment stage.
    kernel: Option<Kernel>,
    steps: Option<wgpu::RenderPipeline>,
    /// Whether the steps entry reports shadow-ray steps (generated shaders of scenes with
    /// shadows).
    shadows: bool,
    uniforms: UniformBlock,
}

/// What one frame records: a draw into a target, or the kernel through its bindings.
enum Work<'a> {
    Draw(&'a wgpu::RenderPipeline),
    Kernel(&'a Kernel, wgpu::BindGroup),
}

impl<'g> Prepared<'g> {
    /// The same pipelines with the colour image drawn by `pass`: [`Pass::Compute`] is an
    /// error where the device has no compute shaders or the module's `fs_main` lacks the
    /// host interface's form.
    pub fn with_pass(mut self, pass: Pass) -> Result<Prepared<'g>, RenderError> {
        match pass {
            Pass::Auto => {}
            Pass::Fragment => self.kernel = None,
            Pass::Compute if self.kernel.is_none() => {
                return Err(RenderError::Interface(format!(
                    "{} cannot draw this shader as a compute kernel: it needs compute shaders \
                     with Rgba8Unorm storage textures and an `fs_main(@builtin(position) …) -> \
                     @location(0) vec4<f32>` written in WGSL (--pass fragment draws it)",
                    self.gpu.describe()
                )));
            }
            Pass::Compute => {}
        }
        Ok(self)
    }

    /// The pass that draws the colour image: `"compute"` or `"fragment"`.
    pub fn pass_name(&self) -> &'static str {
        if self.kernel.is_some() {
            "compute"
        } else {
            "fragment"
        }
    }

    /// The colour target for `req` and the work that fills it.
    fn color_frame(&self, req: &Request) -> Result<(Offscreen, Work<'_>), RenderError> {
        match &self.kernel {
            None => Ok((self.start(req, COLOR, DRAWN)?, Work::Draw(&self.color))),
            Some(k) => {
                let storage = wgpu::TextureUsages::STORAGE_BINDING;
                let target = self.start(req, COLOR, storage)?;
                let bind = k.bind(&self.gpu.core.device, &self.uniforms, &target);
                Ok((target, Work::Kernel(k, bind)))
            }
        }
    }

    fn check_size(&self, w: u32, h: u32) -> Result<(), RenderError> {
        let max = self.gpu.core.max_side();
        if w == 0 || h == 0 || w > max || h > max {
            return Err(RenderError::Size {
                width: w,
                height: h,
                max,
            });
        }
        Ok(())
    }

    /// Sets the uniforms for `req` and a target of `format` at its size.
    fn start(
        &self,
        req: &Request,
        format: wgpu::TextureFormat,
        usage: wgpu::TextureUsages,
    ) -> Result<Offscreen, RenderError> {
        self.check_size(req.width, req.height)?;
        self.uniforms
            .write(&self.gpu.core.queue, &Uniforms::new(req));
        let device = &self.gpu.core.device;
        Ok(Offscreen::with_usage(
            device, req.width, req.height, format, usage,
        ))
    }

    /// Runs `work` into `target` (then copies it to its readback buffer when `copy`) and
    /// waits for the GPU; `timer` stamps the pass.
    fn draw(
        &self,
        work: &Work<'_>,
        target: &Offscreen,
        copy: bool,
        timer: Option<&Timer>,
    ) -> Result<(), RenderError> {
        let device = &self.gpu.core.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let mut enc = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("sdfc"),
        });
        match work {
            Work::Draw(pipeline) => pass::draw(
                &mut enc,
                &target.view(),
                pipeline,
                &self.uniforms,
                timer.map(Timer::writes),
            ),
            Work::Kernel(kernel, bind) => kernel.dispatch(
                &mut enc,
                bind,
                target.size(),
                timer.map(Timer::compute_writes),
            ),
        }
        if let Some(t) = timer {
            t.resolve(&mut enc);
        }
        if copy {
            target.copy(&mut enc);
        }
        self.gpu.core.queue.submit([enc.finish()]);
        readback::wait(device, WAIT)?;
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(RenderError::Gpu(e.to_string())),
            None => Ok(()),
        }
    }

    /// Renders `req` (after one untimed warm-up draw) with its step statistics.
    pub fn render(&self, req: &Request) -> Result<Image, RenderError> {
        let (color, work) = self.color_frame(req)?;
        // Software drivers compile shaders on first use: keep that out of the timing.
        self.draw(&work, &color, false, None)?;
        let start = std::time::Instant::now();
        self.draw(&work, &color, true, None)?;
        let seconds = start.elapsed().as_secs_f64();
        let rgba = color.read(&self.gpu.core.device, WAIT)?;
        let stats = match self.steps {
            Some(_) => self.steps(req)?,
            None => StepStats::default(),
        };
        Ok(Image {
            width: req.width,
            height: req.height,
            rgba,
            stats,
            device: self.gpu.describe(),
            seconds,
        })
    }

    /// Whether the shader reports step counts (generated shaders always do).
    pub fn has_steps(&self) -> bool {
        self.steps.is_some()
    }

    /// Per-pixel primary-ray step counts for `req`.
    pub fn step_counts(&self, req: &Request) -> Result<Vec<f32>, RenderError> {
        Ok(self.step_pairs(req)?.into_iter().map(|(p, _)| p).collect())
    }

    /// Per-pixel (primary, shadow) step counts for `req`.
    fn step_pairs(&self, req: &Request) -> Result<Vec<(f32, f32)>, RenderError> {
        let pipeline = self.steps.as_ref().ok_or_else(|| {
            RenderError::Interface("the shader has no `fs_steps` entry point".into())
        })?;
        let t = self.start(req, STEPS, DRAWN)?;
        self.draw(&Work::Draw(pipeline), &t, true, None)?;
        let bytes = t.read(&self.gpu.core.device, WAIT)?;
        let f = |b: &[u8]| f32::from_le_bytes([b[0], b[1], b[2], b[3]]);
        Ok(bytes
            .chunks_exact(8)
            .map(|b| (f(&b[..4]), f(&b[4..])))
            .collect())
    }

    /// Step statistics of `req`: primary rays, and shadow rays where the generated
    /// shader's scene casts shadows (hand-written shaders report primary rays only).
    pub fn steps(&self, req: &Request) -> Result<StepStats, RenderError> {
        let pairs = self.step_pairs(req)?;
        let primary: Vec<f32> = pairs.iter().map(|&(p, _)| p).collect();
        let shadow: Vec<f32> = pairs.iter().map(|&(_, s)| s).collect();
        Ok(StepStats::of(&primary).with_shadows(self.shadows, &shadow))
    }

    /// Seconds of each of `frames` timed draws of `req` (after a warm-up), for benchmarks:
    /// GPU timestamps around the pass where the adapter has them, else the wall
    /// clock from submission to completion. The flag says which.
    pub fn time_frames(
        &self,
        req: &Request,
        frames: usize,
    ) -> Result<(Vec<f64>, bool), RenderError> {
        let (color, work) = self.color_frame(req)?;
        self.draw(&work, &color, false, None)?;
        let core = &self.gpu.core;
        let timer = core
            .has_timestamps()
            .then(|| Timer::new(&core.device, &core.queue));
        let times = (0..frames)
            .map(|_| {
                let start = std::time::Instant::now();
                self.draw(&work, &color, false, timer.as_ref())?;
                let wall = start.elapsed().as_secs_f64();
                match &timer {
                    Some(t) => t.seconds(&core.device, WAIT),
                    None => Ok(wall),
                }
            })
            .collect::<Result<Vec<f64>, RenderError>>()?;
        Ok((times, timer.is_some()))
    }
}
