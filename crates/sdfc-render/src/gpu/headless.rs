//! Headless rendering with wgpu: the generated WGSL (or GLSL 4.50 through naga) drawn as one
//! full-screen triangle into an offscreen target, read back row by row.

use std::borrow::Cow;

use sdfc_codegen::{Stage, Target};
use sdfc_ir::Program;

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

/// An open GPU device.
pub struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
}

const COLOR: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Primary-ray steps in red, shadow-ray steps in green.
const STEPS: wgpu::TextureFormat = wgpu::TextureFormat::Rg32Float;

impl Gpu {
    /// Opens the best adapter wgpu finds (hardware first, then software such as lavapipe).
    pub fn new() -> Result<Gpu, RenderError> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY),
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        // GPU timestamps time the draw itself, where the adapter has them.
        let features = adapter.features() & wgpu::Features::TIMESTAMP_QUERY;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("sdfc"),
            required_features: features,
            required_limits: wgpu::Limits::default().using_resolution(adapter.limits()),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        // Errors are collected through error scopes; never let wgpu's default handler panic.
        device.on_uncaptured_error(std::sync::Arc::new(|e: wgpu::Error| eprintln!("wgpu: {e}")));
        Ok(Gpu {
            device,
            queue,
            info: adapter.get_info(),
        })
    }

    /// The adapter and backend, for the user ("Vulkan: llvmpipe (LLVM 15) \[software\]").
    pub fn describe(&self) -> String {
        let kind = match self.info.device_type {
            wgpu::DeviceType::Cpu => " [software]",
            wgpu::DeviceType::DiscreteGpu => " [discrete GPU]",
            wgpu::DeviceType::IntegratedGpu => " [integrated GPU]",
            wgpu::DeviceType::VirtualGpu => " [virtual GPU]",
            wgpu::DeviceType::Other => "",
        };
        format!("{}: {}{kind}", self.info.backend, self.info.name)
    }

    /// Whether frames can be timed with GPU timestamp queries.
    pub fn has_timestamps(&self) -> bool {
        self.device
            .features()
            .contains(wgpu::Features::TIMESTAMP_QUERY)
    }

    /// Whether the adapter is a software rasteriser.
    pub fn is_software(&self) -> bool {
        self.info.device_type == wgpu::DeviceType::Cpu
    }

    fn module(
        &self,
        label: &str,
        source: wgpu::ShaderSource<'_>,
    ) -> Result<wgpu::ShaderModule, RenderError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let m = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source,
            });
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(RenderError::Gpu(format!("{label}: {e}"))),
            None => Ok(m),
        }
    }

    /// Builds the pipelines for `program`.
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
        let wgsl = sdfc_codegen::generate_with_steps(program)?;
        let wgsl_module = self.module("sdfc wgsl", wgpu::ShaderSource::Wgsl(Cow::Owned(wgsl)))?;
        match path {
            ShaderPath::Wgsl => self.pipelines(
                (&wgsl_module, "vs_main"),
                (&wgsl_module, "fs_main"),
                Some(&wgsl_module),
            ),
            ShaderPath::Glsl450 => {
                let frag = sdfc_codegen::generate(program, Target::Glsl450, Stage::Fragment)?;
                let vert = sdfc_codegen::generate(program, Target::Glsl450, Stage::Vertex)?;
                let fs = self.module(
                    "sdfc glsl450 fragment",
                    wgpu::ShaderSource::Glsl {
                        shader: Cow::Owned(frag),
                        stage: wgpu::naga::ShaderStage::Fragment,
                        defines: &[],
                    },
                )?;
                let vs = self.module(
                    "sdfc glsl450 vertex",
                    wgpu::ShaderSource::Glsl {
                        shader: Cow::Owned(vert),
                        stage: wgpu::naga::ShaderStage::Vertex,
                        defines: &[],
                    },
                )?;
                self.pipelines((&vs, "main"), (&fs, "main"), Some(&wgsl_module))
            }
        }
    }

    /// Builds the pipelines for a WGSL module written by hand to the host interface
    /// (`vs_main`, `fs_main` and, where present, `fs_steps`); `path` names it in errors.
    pub fn prepare_wgsl(&self, source: &str, path: &str) -> Result<Prepared<'_>, RenderError> {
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
        let m = self.module(path, wgpu::ShaderSource::Wgsl(Cow::Borrowed(source)))?;
        self.pipelines((&m, "vs_main"), (&m, "fs_main"), steps.then_some(&m))
    }

    /// The colour pipeline and, where `steps` has an `fs_steps` entry, the step pipeline.
    fn pipelines(
        &self,
        (vs, vs_entry): (&wgpu::ShaderModule, &str),
        (fs, fs_entry): (&wgpu::ShaderModule, &str),
        steps: Option<&wgpu::ShaderModule>,
    ) -> Result<Prepared<'_>, RenderError> {
        let bgl = self
            .device
            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("sdfc uniforms"),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                }],
            });
        let layout = self
            .device
            .create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: None,
                bind_group_layouts: &[Some(&bgl)],
                immediate_size: 0,
            });
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = |vs: &wgpu::ShaderModule,
                        vs_entry: &str,
                        fs: &wgpu::ShaderModule,
                        fs_entry: &str,
                        format: wgpu::TextureFormat| {
            self.device
                .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some("sdfc"),
                    layout: Some(&layout),
                    vertex: wgpu::VertexState {
                        module: vs,
                        entry_point: Some(vs_entry),
                        compilation_options: Default::default(),
                        buffers: &[],
                    },
                    primitive: wgpu::PrimitiveState::default(),
                    depth_stencil: None,
                    multisample: wgpu::MultisampleState::default(),
                    fragment: Some(wgpu::FragmentState {
                        module: fs,
                        entry_point: Some(fs_entry),
                        compilation_options: Default::default(),
                        targets: &[Some(wgpu::ColorTargetState {
                            format,
                            blend: None,
                            write_mask: wgpu::ColorWrites::ALL,
                        })],
                    }),
                    multiview_mask: None,
                    cache: None,
                })
        };
        let color = pipeline(vs, vs_entry, fs, fs_entry, COLOR);
        let steps = steps.map(|m| pipeline(m, "vs_main", m, "fs_steps", STEPS));
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(format!("pipeline: {e}")));
        }
        let uniforms = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sdfc uniforms"),
            size: std::mem::size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("sdfc uniforms"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        Ok(Prepared {
            gpu: self,
            color,
            steps,
            shadows: false,
            uniforms,
            bind,
        })
    }
}

/// Vulkan's window-system layers probe Wayland at start-up and print an error when
/// `XDG_RUNTIME_DIR` is unset (headless, or under a bare Xvfb), though sdfc never needs it;
/// point it at the temporary directory so the user sees only sdfc's own messages. Programs
/// call it first thing in `main`, while they have one thread.
pub fn quiet_wsi_probe() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_none() {
        // SAFETY: called at the start of `main`, before any other thread exists, so nothing
        // reads the environment concurrently.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", std::env::temp_dir()) };
    }
}

/// Pipelines for one program, ready to render many frames.
pub struct Prepared<'g> {
    gpu: &'g Gpu,
    color: wgpu::RenderPipeline,
    steps: Option<wgpu::RenderPipeline>,
    /// Whether the steps entry reports shadow-ray steps (generated shaders of scenes with
    /// shadows).
    shadows: bool,
    uniforms: wgpu::Buffer,
    bind: wgpu::BindGroup,
}

/// Two timestamps around a render pass, resolved and read back.
struct Timer {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    readback: wgpu::Buffer,
}

impl Timer {
    fn new(device: &wgpu::Device) -> Timer {
        let buffer = |usage| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("sdfc timestamps"),
                size: 16,
                usage,
                mapped_at_creation: false,
            })
        };
        Timer {
            queries: device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("sdfc timestamps"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            }),
            resolve: buffer(wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC),
            readback: buffer(wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST),
        }
    }
}

/// An offscreen target and its readback buffer.
struct Target2d {
    texture: wgpu::Texture,
    readback: wgpu::Buffer,
    padded_row: u32,
    width: u32,
    height: u32,
    bytes_per_pixel: u32,
}

impl Prepared<'_> {
    fn check_size(&self, w: u32, h: u32) -> Result<(), RenderError> {
        let max = self.gpu.device.limits().max_texture_dimension_2d;
        if w == 0 || h == 0 || w > max || h > max {
            return Err(RenderError::Size {
                width: w,
                height: h,
                max,
            });
        }
        Ok(())
    }

    fn target(
        &self,
        w: u32,
        h: u32,
        format: wgpu::TextureFormat,
        bytes_per_pixel: u32,
    ) -> Target2d {
        let device = &self.gpu.device;
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("sdfc target"),
            size: wgpu::Extent3d {
                width: w,
                height: h,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        // Rows of a texture copy must be padded to 256 bytes.
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = (w * bytes_per_pixel).div_ceil(align) * align;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sdfc readback"),
            size: (padded_row * h) as u64,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Target2d {
            texture,
            readback,
            padded_row,
            width: w,
            height: h,
            bytes_per_pixel,
        }
    }

    fn draw(
        &self,
        pipeline: &wgpu::RenderPipeline,
        t: &Target2d,
        copy: bool,
    ) -> Result<(), RenderError> {
        self.draw_timed(pipeline, t, copy, None)
    }

    fn draw_timed(
        &self,
        pipeline: &wgpu::RenderPipeline,
        t: &Target2d,
        copy: bool,
        timer: Option<&Timer>,
    ) -> Result<(), RenderError> {
        let device = &self.gpu.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let view = t
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let mut enc = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("sdfc"),
        });
        {
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("sdfc"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                timestamp_writes: timer.map(|t| wgpu::RenderPassTimestampWrites {
                    query_set: &t.queries,
                    beginning_of_pass_write_index: Some(0),
                    end_of_pass_write_index: Some(1),
                }),
                ..Default::default()
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &self.bind, &[]);
            pass.draw(0..3, 0..1);
        }
        if let Some(t) = timer {
            enc.resolve_query_set(&t.queries, 0..2, &t.resolve, 0);
            enc.copy_buffer_to_buffer(&t.resolve, 0, &t.readback, 0, 16);
        }
        if copy {
            enc.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture: &t.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer: &t.readback,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(t.padded_row),
                        rows_per_image: Some(t.height),
                    },
                },
                wgpu::Extent3d {
                    width: t.width,
                    height: t.height,
                    depth_or_array_layers: 1,
                },
            );
        }
        self.gpu.queue.submit([enc.finish()]);
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Gpu(e.to_string()))?;
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(RenderError::Gpu(e.to_string())),
            None => Ok(()),
        }
    }

    fn read(&self, t: &Target2d) -> Result<Vec<u8>, RenderError> {
        let bytes = self.map(&t.readback)?;
        let row = (t.width * t.bytes_per_pixel) as usize;
        let mut out = Vec::with_capacity(row * t.height as usize);
        for chunk in bytes.chunks_exact(t.padded_row as usize) {
            out.extend_from_slice(&chunk[..row]);
        }
        Ok(out)
    }

    /// The contents of a MAP_READ buffer.
    fn map(&self, buffer: &wgpu::Buffer) -> Result<Vec<u8>, RenderError> {
        let (tx, rx) = std::sync::mpsc::channel();
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.gpu
            .device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Gpu(e.to_string()))?;
        rx.recv()
            .map_err(|e| RenderError::Gpu(e.to_string()))?
            .map_err(|e| RenderError::Gpu(e.to_string()))?;
        let out = buffer
            .slice(..)
            .get_mapped_range()
            .map_err(|e| RenderError::Gpu(e.to_string()))?
            .to_vec();
        buffer.unmap();
        Ok(out)
    }

    fn set_uniforms(&self, req: &Request) {
        self.gpu
            .queue
            .write_buffer(&self.uniforms, 0, bytemuck::bytes_of(&Uniforms::new(req)));
    }

    /// Renders `req` (after one untimed warm-up draw) with its step statistics.
    pub fn render(&self, req: &Request) -> Result<Image, RenderError> {
        self.check_size(req.width, req.height)?;
        self.set_uniforms(req);
        let color = self.target(req.width, req.height, COLOR, 4);
        // Software drivers compile shaders on first use: keep that out of the timing.
        self.draw(&self.color, &color, false)?;
        let start = std::time::Instant::now();
        self.draw(&self.color, &color, true)?;
        let seconds = start.elapsed().as_secs_f64();
        let rgba = self.read(&color)?;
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
        self.check_size(req.width, req.height)?;
        self.set_uniforms(req);
        let pipeline = self.steps.as_ref().ok_or_else(|| {
            RenderError::Interface("the shader has no `fs_steps` entry point".into())
        })?;
        let t = self.target(req.width, req.height, STEPS, 8);
        self.draw(pipeline, &t, true)?;
        let bytes = self.read(&t)?;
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
    /// GPU timestamps around the render pass where the adapter has them, else the wall
    /// clock from submission to completion. The flag says which.
    pub fn time_frames(
        &self,
        req: &Request,
        frames: usize,
    ) -> Result<(Vec<f64>, bool), RenderError> {
        self.check_size(req.width, req.height)?;
        self.set_uniforms(req);
        let color = self.target(req.width, req.height, COLOR, 4);
        self.draw(&self.color, &color, false)?;
        let timer = self
            .gpu
            .has_timestamps()
            .then(|| Timer::new(&self.gpu.device));
        let period = self.gpu.queue.get_timestamp_period() as f64;
        let times = (0..frames)
            .map(|_| {
                let start = std::time::Instant::now();
                self.draw_timed(&self.color, &color, false, timer.as_ref())?;
                let wall = start.elapsed().as_secs_f64();
                let Some(t) = &timer else {
                    return Ok(wall);
                };
                let b = self.map(&t.readback)?;
                let at = |i: usize| u64::from_le_bytes(b[i * 8..i * 8 + 8].try_into().unwrap());
                Ok(at(1).saturating_sub(at(0)) as f64 * period * 1e-9)
            })
            .collect::<Result<Vec<f64>, RenderError>>()?;
        Ok((times, timer.is_some()))
    }
}
