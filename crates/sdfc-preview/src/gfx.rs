//! The GPU side of the window: the wgpu surface and device, the uniform buffer, pipelines
//! built from generated WGSL (on any thread, through [`Factory`]), the per-frame draw and the
//! screenshot readback.

use std::borrow::Cow;
use std::sync::Arc;
use std::time::Duration;

use sdfc_render::uniforms::Uniforms;
use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

use crate::PreviewError;

/// How long a screenshot may wait for the GPU before it is given up.
const READBACK_TIMEOUT: Duration = Duration::from_secs(30);

/// Builds render pipelines for generated WGSL; cheap to clone and usable from any thread.
#[derive(Debug, Clone)]
pub struct Factory {
    device: wgpu::Device,
    layout: wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
}

impl Factory {
    /// The window's surface format, which [`Factory::build`] targets by default.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// A pipeline that draws the full-screen triangle of `wgsl` into `format` targets; wgpu's
    /// complaints come back as text instead of reaching its panicking default handler.
    pub fn build(
        &self,
        wgsl: &str,
        format: wgpu::TextureFormat,
    ) -> Result<wgpu::RenderPipeline, String> {
        // Error scopes are per thread, so the reload worker and the window do not mix theirs.
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("sdfc preview"),
                source: wgpu::ShaderSource::Wgsl(Cow::Owned(wgsl.to_string())),
            });
        let pipeline = self
            .device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("sdfc preview"),
                layout: Some(&self.layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            });
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(e.to_string()),
            None => Ok(pipeline),
        }
    }
}

/// What happened to one frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Drawn {
    /// It is on screen.
    Presented,
    /// The surface was not ready (resized, lost, occluded); try the next frame.
    Skipped,
}

/// The window's GPU state.
pub struct Gfx {
    window: Arc<Window>,
    instance: wgpu::Instance,
    surface: wgpu::Surface<'static>,
    device: wgpu::Device,
    queue: wgpu::Queue,
    config: wgpu::SurfaceConfiguration,
    uniforms: wgpu::Buffer,
    bind: wgpu::BindGroup,
    factory: Factory,
    adapter: String,
    /// Whether the last `configure` was accepted: wgpu treats asking an unconfigured surface
    /// for a frame as fatal, so no frame is asked for until one is.
    configured: bool,
}

/// Surface formats that a screenshot can read back as 8-bit RGBA, best first: plain UNORM
/// shows the shader's output bytes as they are, the same bytes `sdfc render` writes (the
/// shaders do no gamma correction; an sRGB surface would brighten the window).
const PREFERRED: [wgpu::TextureFormat; 4] = [
    wgpu::TextureFormat::Bgra8Unorm,
    wgpu::TextureFormat::Rgba8Unorm,
    wgpu::TextureFormat::Bgra8UnormSrgb,
    wgpu::TextureFormat::Rgba8UnormSrgb,
];

impl Gfx {
    /// Opens a device that can draw to `window` and configures its surface.
    pub fn new(event_loop: &ActiveEventLoop, window: Arc<Window>) -> Result<Gfx, PreviewError> {
        let env = wgpu::Backends::from_env();
        // Vulkan (lavapipe included) first; OpenGL only when nothing else can draw here.
        let tries = match env {
            Some(b) => vec![b],
            None => vec![wgpu::Backends::PRIMARY, wgpu::Backends::GL],
        };
        let mut why = vec![];
        for backends in tries {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends,
                ..wgpu::InstanceDescriptor::new_with_display_handle(Box::new(
                    event_loop.owned_display_handle(),
                ))
            });
            match Gfx::open(instance, window.clone()) {
                Ok(g) => return Ok(g),
                Err(e) => why.push(e),
            }
        }
        Err(PreviewError::Gpu(why.join("; ")))
    }

    fn open(instance: wgpu::Instance, window: Arc<Window>) -> Result<Gfx, String> {
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| format!("cannot create a surface: {e}"))?;
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            ..Default::default()
        }))
        .map_err(|e| e.to_string())?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("sdfc preview"),
            required_features: wgpu::Features::empty(),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| format!("the adapter would not open a device: {e}"))?;
        // wgpu's default handler panics; nothing the preview does may end the window.
        device.on_uncaptured_error(Arc::new(|e: wgpu::Error| eprintln!("wgpu: {e}")));
        let caps = surface.get_capabilities(&adapter);
        let format = PREFERRED
            .into_iter()
            .find(|f| caps.formats.contains(f))
            .or_else(|| caps.formats.first().copied())
            .ok_or("the surface supports no format on this adapter")?;
        let size = window.inner_size();
        let max = device.limits().max_texture_dimension_2d;
        let config = wgpu::SurfaceConfiguration {
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            color_space: wgpu::SurfaceColorSpace::Auto,
            width: size.width.clamp(1, max),
            height: size.height.clamp(1, max),
            present_mode: wgpu::PresentMode::AutoVsync,
            desired_maximum_frame_latency: 2,
            alpha_mode: caps
                .alpha_modes
                .first()
                .copied()
                .unwrap_or(wgpu::CompositeAlphaMode::Auto),
            view_formats: vec![],
        };
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        surface.configure(&device, &config);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(format!("cannot configure the window's surface: {e}"));
        }
        let bgl = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("sdfc preview uniforms"),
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
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("sdfc preview"),
            bind_group_layouts: &[Some(&bgl)],
            immediate_size: 0,
        });
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sdfc preview uniforms"),
            size: std::mem::size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("sdfc preview uniforms"),
            layout: &bgl,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let info = adapter.get_info();
        Ok(Gfx {
            window,
            instance,
            surface,
            factory: Factory {
                device: device.clone(),
                layout,
                format,
            },
            device,
            queue,
            config,
            uniforms,
            bind,
            adapter: format!("{}: {}", info.backend, info.name),
            configured: true,
        })
    }

    /// The window drawn into.
    pub fn window(&self) -> &Window {
        &self.window
    }

    /// A pipeline builder for this device and surface.
    pub fn factory(&self) -> Factory {
        self.factory.clone()
    }

    /// The adapter, for the log ("Vulkan: llvmpipe (LLVM 15.0.6, 256 bits)").
    pub fn adapter(&self) -> &str {
        &self.adapter
    }

    /// The surface's size in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// Follows the window to a new size (ignoring a minimised, zero-sized one).
    pub fn resize(&mut self, width: u32, height: u32) {
        if width == 0 || height == 0 {
            return;
        }
        let max = self.device.limits().max_texture_dimension_2d;
        self.config.width = width.min(max);
        self.config.height = height.min(max);
        self.configure();
    }

    /// Applies the configuration, remembering whether wgpu accepted it.
    fn configure(&mut self) {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        self.surface.configure(&self.device, &self.config);
        let error = pollster::block_on(scope.pop());
        if let Some(e) = &error
            && self.configured
        {
            // Said once: the window goes on trying each frame.
            eprintln!("warning: the window's surface cannot be configured: {e}");
        }
        self.configured = error.is_none();
    }

    /// Draws one frame with `pipeline` and presents it.
    pub fn draw(&mut self, pipeline: &wgpu::RenderPipeline, u: &Uniforms) -> Drawn {
        if !self.configured {
            self.configure();
            if !self.configured {
                return Drawn::Skipped;
            }
        }
        let (frame, suboptimal) = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(f) => (f, false),
            wgpu::CurrentSurfaceTexture::Suboptimal(f) => (f, true),
            wgpu::CurrentSurfaceTexture::Outdated => {
                self.configure();
                return Drawn::Skipped;
            }
            wgpu::CurrentSurfaceTexture::Lost => {
                // The surface must be made again from the window.
                match self.instance.create_surface(self.window.clone()) {
                    Ok(s) => {
                        self.surface = s;
                        self.configure();
                    }
                    Err(_) => self.configured = false,
                }
                return Drawn::Skipped;
            }
            wgpu::CurrentSurfaceTexture::Timeout
            | wgpu::CurrentSurfaceTexture::Occluded
            | wgpu::CurrentSurfaceTexture::Validation => return Drawn::Skipped,
        };
        let view = frame
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        self.encode(pipeline, &view, u, None);
        self.window.pre_present_notify();
        self.queue.present(frame);
        if suboptimal {
            self.configure();
        }
        Drawn::Presented
    }

    /// Records and submits one draw into `view`, and a copy of `copy`'s texture after it.
    fn encode(
        &self,
        pipeline: &wgpu::RenderPipeline,
        view: &wgpu::TextureView,
        u: &Uniforms,
        copy: Option<(&wgpu::Texture, &wgpu::Buffer, u32)>,
    ) -> wgpu::SubmissionIndex {
        self.queue
            .write_buffer(&self.uniforms, 0, bytemuck::bytes_of(u));
        let mut enc = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("sdfc preview"),
            });
        {
            let mut pass = enc.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("sdfc preview"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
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
        if let Some((texture, buffer, padded_row)) = copy {
            let size = texture.size();
            enc.copy_texture_to_buffer(
                wgpu::TexelCopyTextureInfo {
                    texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                wgpu::TexelCopyBufferInfo {
                    buffer,
                    layout: wgpu::TexelCopyBufferLayout {
                        offset: 0,
                        bytes_per_row: Some(padded_row),
                        rows_per_image: Some(size.height),
                    },
                },
                size,
            );
        }
        self.queue.submit([enc.finish()])
    }

    /// Whether screenshots can reuse the window's pipeline (the surface format reads back as
    /// 8-bit RGBA); otherwise they need one built for [`wgpu::TextureFormat::Rgba8Unorm`].
    pub fn captures_with_window_pipeline(&self) -> bool {
        PREFERRED.contains(&self.config.format)
    }

    /// Renders one frame offscreen at the window's size with `pipeline` and returns it as
    /// RGBA8 rows, top to bottom. `pipeline` must target the surface format when
    /// [`Gfx::captures_with_window_pipeline`], else `Rgba8Unorm`.
    pub fn capture(
        &self,
        pipeline: &wgpu::RenderPipeline,
        u: &Uniforms,
    ) -> Result<Vec<u8>, String> {
        let format = if self.captures_with_window_pipeline() {
            self.config.format
        } else {
            wgpu::TextureFormat::Rgba8Unorm
        };
        let (width, height) = self.size();
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let texture = self.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("sdfc preview screenshot"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        // Rows of a texture copy are padded to 256 bytes.
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let row = width * 4;
        let padded_row = row.div_ceil(align) * align;
        let readback = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sdfc preview readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let index = self.encode(pipeline, &view, u, Some((&texture, &readback, padded_row)));
        let (tx, rx) = std::sync::mpsc::channel();
        readback.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        self.device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(index),
                timeout: Some(READBACK_TIMEOUT),
            })
            .map_err(|e| format!("waiting for the GPU: {e}"))?;
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(e.to_string());
        }
        rx.recv_timeout(READBACK_TIMEOUT)
            .map_err(|e| format!("reading the image back: {e}"))?
            .map_err(|e| format!("reading the image back: {e}"))?;
        let mut rgba = Vec::with_capacity(row as usize * height as usize);
        {
            let data = readback
                .slice(..)
                .get_mapped_range()
                .map_err(|e| format!("reading the image back: {e}"))?;
            for chunk in data.chunks_exact(padded_row as usize) {
                rgba.extend_from_slice(chunk.get(..row as usize).unwrap_or(chunk));
            }
        }
        readback.unmap();
        if matches!(
            format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            bgra_to_rgba(&mut rgba);
        }
        Ok(rgba)
    }
}

/// Swaps blue and red in place.
fn bgra_to_rgba(pixels: &mut [u8]) {
    for p in pixels.chunks_exact_mut(4) {
        p.swap(0, 2);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bgra_becomes_rgba() {
        let mut p = vec![1, 2, 3, 4, 5, 6, 7, 8];
        bgra_to_rgba(&mut p);
        assert_eq!(p, vec![3, 2, 1, 4, 7, 6, 5, 8]);
    }
}
