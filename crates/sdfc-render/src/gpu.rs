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
const STEPS: wgpu::TextureFormat = wgpu::TextureFormat::R32Float;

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
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("sdfc"),
            required_features: wgpu::Features::empty(),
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

    /// The adapter and backend, for the user ("Vulkan: llvmpipe (LLVM 15) [software]").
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
        let wgsl = sdfc_codegen::generate_with_steps(program)?;
        let wgsl_module = self.module("sdfc wgsl", wgpu::ShaderSource::Wgsl(Cow::Owned(wgsl)))?;
        let (color_vs, color_fs, vs_entry, fs_entry) = match path {
            ShaderPath::Wgsl => (None, None, "vs_main", "fs_main"),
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
                (Some(vs), Some(fs), "main", "main")
            }
        };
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
        let color = pipeline(
            color_vs.as_ref().unwrap_or(&wgsl_module),
            vs_entry,
            color_fs.as_ref().unwrap_or(&wgsl_module),
            fs_entry,
            COLOR,
        );
        let steps = pipeline(&wgsl_module, "vs_main", &wgsl_module, "fs_steps", STEPS);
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
    steps: wgpu::RenderPipeline,
    uniforms: wgpu::Buffer,
    bind: wgpu::BindGroup,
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
                ..Default::default()
            });
            pass.set_pipeline(pipeline);
            pass.set_bind_group(0, &self.bind, &[]);
            pass.draw(0..3, 0..1);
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
        let (tx, rx) = std::sync::mpsc::channel();
        t.readback
            .slice(..)
            .map_async(wgpu::MapMode::Read, move |r| {
                let _ = tx.send(r);
            });
        self.gpu
            .device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Gpu(e.to_string()))?;
        rx.recv()
            .map_err(|e| RenderError::Gpu(e.to_string()))?
            .map_err(|e| RenderError::Gpu(e.to_string()))?;
        let row = (t.width * t.bytes_per_pixel) as usize;
        let mut out = Vec::with_capacity(row * t.height as usize);
        {
            let data = t
                .readback
                .slice(..)
                .get_mapped_range()
                .map_err(|e| RenderError::Gpu(e.to_string()))?;
            for chunk in data.chunks_exact(t.padded_row as usize) {
                out.extend_from_slice(&chunk[..row]);
            }
        }
        t.readback.unmap();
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
        let stats = self.steps(req)?;
        Ok(Image {
            width: req.width,
            height: req.height,
            rgba,
            stats,
            device: self.gpu.describe(),
            seconds,
        })
    }

    /// Per-pixel primary-ray step counts for `req`, and their statistics.
    pub fn step_counts(&self, req: &Request) -> Result<Vec<f32>, RenderError> {
        self.check_size(req.width, req.height)?;
        self.set_uniforms(req);
        let t = self.target(req.width, req.height, STEPS, 4);
        self.draw(&self.steps, &t, true)?;
        let bytes = self.read(&t)?;
        Ok(bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect())
    }

    fn steps(&self, req: &Request) -> Result<StepStats, RenderError> {
        Ok(StepStats::of(&self.step_counts(req)?))
    }

    /// Wall-clock seconds of `frames` timed draws of `req` (after a warm-up), for benchmarks.
    pub fn time_frames(&self, req: &Request, frames: usize) -> Result<Vec<f64>, RenderError> {
        self.check_size(req.width, req.height)?;
        self.set_uniforms(req);
        let color = self.target(req.width, req.height, COLOR, 4);
        self.draw(&self.color, &color, false)?;
        (0..frames)
            .map(|_| {
                let start = std::time::Instant::now();
                self.draw(&self.color, &color, false)?;
                Ok(start.elapsed().as_secs_f64())
            })
            .collect()
    }
}
