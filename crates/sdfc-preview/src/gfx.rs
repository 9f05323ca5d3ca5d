//! The window's side of the GPU: the surface, its format and configuration, presenting and
//! the screenshot. The device, the host interface's layout, pipelines, the frame's pass and
//! the readback are sdfc-render's GPU core, shared with headless rendering.

use std::sync::Arc;
use std::time::Duration;

use sdfc_render::gpu::{Core, Interface, Offscreen, UniformBlock, adapter, pass};
use sdfc_render::uniforms::Uniforms;
use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

use crate::PreviewError;

/// How long a screenshot may wait for the GPU before it is given up: the window's event loop
/// waits with it.
const READBACK_TIMEOUT: Duration = Duration::from_secs(30);

/// Builds render pipelines for generated WGSL; cheap to clone and usable from any thread.
#[derive(Debug, Clone)]
pub struct Factory {
    interface: Interface,
    format: wgpu::TextureFormat,
}

impl Factory {
    /// The window's surface format, which [`Factory::build`] targets by default.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// A pipeline that draws the full-screen triangle of `wgsl` into `format` targets; wgpu's
    /// complaints come back as text.
    pub fn build(
        &self,
        wgsl: &str,
        format: wgpu::TextureFormat,
    ) -> Result<wgpu::RenderPipeline, String> {
        self.interface.wgsl(wgsl, format).map_err(|e| e.to_string())
    }

    /// A uniform block whose binding 2 holds `grid`, the baked grids' words of the scene
    /// the pipelines draw; wgpu's complaints and the device's limits come back as text.
    pub fn bindings(&self, grid: &[u32]) -> Result<UniformBlock, String> {
        self.interface.bindings(grid).map_err(|e| e.to_string())
    }
}

impl Factory {
    /// A factory on a headless device (lavapipe in CI), for tests of the reload worker;
    /// `None`, saying why, only where `SDFC_ALLOW_NO_GPU=1` lets a test skip.
    #[cfg(test)]
    pub(crate) fn headless() -> Option<Factory> {
        let opened = adapter::first_backend(|backends| {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends,
                ..wgpu::InstanceDescriptor::new_without_display_handle()
            });
            Core::open(&instance, None)
        });
        match opened {
            Ok(core) => Some(Factory {
                interface: Interface::new(&core.device),
                format: wgpu::TextureFormat::Rgba8Unorm,
            }),
            Err(e) => {
                let allowed = std::env::var("SDFC_ALLOW_NO_GPU").is_ok_and(|v| v == "1")
                    && std::env::var_os("CI").is_none();
                assert!(allowed, "{e}: the test needs a GPU adapter (lavapipe)");
                eprintln!("skipping: {e}");
                None
            }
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
    core: Core,
    config: wgpu::SurfaceConfiguration,
    uniforms: UniformBlock,
    factory: Factory,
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
        adapter::first_backend(|backends| {
            let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
                backends,
                ..wgpu::InstanceDescriptor::new_with_display_handle(Box::new(
                    event_loop.owned_display_handle(),
                ))
            });
            let surface = instance
                .create_surface(window.clone())
                .map_err(|e| gpu(format!("cannot create a surface: {e}")))?;
            let core = Core::open(&instance, Some(&surface))?;
            Gfx::configured(instance, surface, core, window.clone())
        })
        .map_err(|e| PreviewError::Gpu(e.to_string()))
    }

    /// The state for `core` drawing to `surface`, once the surface accepts a configuration.
    fn configured(
        instance: wgpu::Instance,
        surface: wgpu::Surface<'static>,
        core: Core,
        window: Arc<Window>,
    ) -> Result<Gfx, sdfc_render::RenderError> {
        let caps = surface.get_capabilities(&core.adapter);
        let format = PREFERRED
            .into_iter()
            .find(|f| caps.formats.contains(f))
            .or_else(|| caps.formats.first().copied())
            .ok_or_else(|| gpu("the surface supports no format on this adapter".into()))?;
        let size = window.inner_size();
        let max = core.max_side();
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
        let scope = core.device.push_error_scope(wgpu::ErrorFilter::Validation);
        surface.configure(&core.device, &config);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(gpu(format!("cannot configure the window's surface: {e}")));
        }
        let interface = Interface::new(&core.device);
        Ok(Gfx {
            window,
            instance,
            surface,
            uniforms: interface.uniforms(),
            factory: Factory { interface, format },
            core,
            config,
            configured: true,
        })
    }

    /// Draws from now on with `block` (made by this window's [`Factory::bindings`]), the
    /// bindings of a scene whose grid words differ from the last one's.
    pub fn rebind(&mut self, block: UniformBlock) {
        self.uniforms = block;
    }

    /// The window drawn into.
    pub fn window(&self) -> &Window {
        &self.window
    }

    /// A pipeline builder for this device and surface.
    pub fn factory(&self) -> Factory {
        self.factory.clone()
    }

    /// The adapter, for the log ("Vulkan: llvmpipe (LLVM 15.0.6, 256 bits) \[software\]").
    pub fn adapter(&self) -> String {
        self.core.describe()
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
        let max = self.core.max_side();
        self.config.width = width.min(max);
        self.config.height = height.min(max);
        self.configure();
    }

    /// Applies the configuration, remembering whether wgpu accepted it.
    fn configure(&mut self) {
        let device = &self.core.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        self.surface.configure(device, &self.config);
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
        self.core.queue.present(frame);
        if suboptimal {
            self.configure();
        }
        Drawn::Presented
    }

    /// Records and submits one draw into `view`, and the copy of `copy`'s texture after it.
    fn encode(
        &self,
        pipeline: &wgpu::RenderPipeline,
        view: &wgpu::TextureView,
        u: &Uniforms,
        copy: Option<&Offscreen>,
    ) {
        self.uniforms.write(&self.core.queue, u);
        let mut enc = self
            .core
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("sdfc preview"),
            });
        pass::draw(&mut enc, view, pipeline, &self.uniforms, None);
        if let Some(target) = copy {
            target.copy(&mut enc);
        }
        self.core.queue.submit([enc.finish()]);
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
        let device = &self.core.device;
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let target = Offscreen::new(device, width, height, format);
        self.encode(pipeline, &target.view(), u, Some(&target));
        let rgba = target.read(device, Some(READBACK_TIMEOUT));
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(e.to_string());
        }
        let mut rgba = rgba.map_err(|e| e.to_string())?;
        if matches!(
            format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            bgra_to_rgba(&mut rgba);
        }
        Ok(rgba)
    }
}

/// A GPU error of the preview's own (a surface refused).
fn gpu(reason: String) -> sdfc_render::RenderError {
    sdfc_render::RenderError::Gpu(reason)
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
