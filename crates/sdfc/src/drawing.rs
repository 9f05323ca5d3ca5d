//! Rendering a compiled scene to an RGBA buffer, on the GPU or the CPU (the `render` feature).

pub use sdfc_render::uniforms::Uniforms;
pub use sdfc_render::{Image, RenderError, View};

use crate::{Camera, Compiled, Error};

/// Where [`Compiled::render`] draws.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Device {
    /// The GPU if wgpu finds one (hardware, or software Vulkan such as lavapipe), else the CPU.
    #[default]
    Auto,
    /// A wgpu adapter, or [`RenderError::NoAdapter`].
    Gpu,
    /// sdfc's parallel CPU renderer, which draws the same picture as the shaders.
    Cpu,
}

/// One image to render: its size, viewpoint, moment, view and device.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderOptions {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// The viewpoint; `None` is the scene's screenshot camera.
    pub camera: Option<Camera>,
    /// Scene time in seconds.
    pub time: f32,
    /// The shaded picture or the step-count view.
    pub view: View,
    /// Where to render.
    pub device: Device,
}

impl RenderOptions {
    /// A shaded `width` x `height` image from the screenshot camera at time 0, on
    /// [`Device::Auto`].
    pub fn new(width: u32, height: u32) -> RenderOptions {
        RenderOptions {
            width,
            height,
            camera: None,
            time: 0.0,
            view: View::Shaded,
            device: Device::Auto,
        }
    }

    /// These options on `device`.
    pub fn device(self, device: Device) -> RenderOptions {
        RenderOptions { device, ..self }
    }

    /// These options from `camera`.
    pub fn camera(self, camera: Camera) -> RenderOptions {
        RenderOptions {
            camera: Some(camera),
            ..self
        }
    }

    /// These options at scene time `time`.
    pub fn time(self, time: f32) -> RenderOptions {
        RenderOptions { time, ..self }
    }
}

/// The largest side the CPU renderer draws, so a slip in a size cannot allocate gigabytes.
const CPU_MAX_SIDE: u32 = 16384;

impl Compiled {
    /// Renders one image as `options` say; the pixels are in [`Image::rgba`], RGBA8 with rows
    /// top to bottom.
    ///
    /// ```
    /// use sdfc::{Accel, Device, RenderOptions, Scene};
    ///
    /// let compiled = Scene::parse("ball.ron", "Scene(root: Sphere(radius: 1))")?.compile(Accel::default())?;
    /// let image = compiled.render(&RenderOptions::new(8, 6).device(Device::Cpu))?;
    /// assert_eq!(image.rgba.len(), 8 * 6 * 4);
    /// # Ok::<(), sdfc::Error>(())
    /// ```
    pub fn render(&self, options: &RenderOptions) -> Result<Image, Error> {
        let request = sdfc_render::Request {
            width: options.width,
            height: options.height,
            camera: options.camera.unwrap_or_else(|| self.default_camera()),
            time: options.time,
            view: options.view,
        };
        let gpu = match options.device {
            Device::Cpu => None,
            Device::Gpu => Some(sdfc_render::gpu::Gpu::new()?),
            Device::Auto => sdfc_render::gpu::Gpu::new().ok(),
        };
        match gpu {
            Some(gpu) => Ok(gpu
                .prepare(&self.program, sdfc_render::gpu::ShaderPath::Wgsl)?
                .render(&request)?),
            None => {
                let sides = 1..=CPU_MAX_SIDE;
                if !(sides.contains(&options.width) && sides.contains(&options.height)) {
                    return Err(Error::Render(RenderError::Size {
                        width: options.width,
                        height: options.height,
                        max: CPU_MAX_SIDE,
                    }));
                }
                Ok(sdfc_render::cpu::render(&self.program, &request))
            }
        }
    }

    /// The uniform block the generated shaders read, filled for `options` (the device is
    /// ignored): what a host that draws the shader itself writes to its buffer.
    ///
    /// ```
    /// use sdfc::{Accel, RenderOptions, Scene};
    ///
    /// let compiled = Scene::parse("ball.ron", "Scene(root: Sphere(radius: 1))")?.compile(Accel::default())?;
    /// let uniforms = compiled.uniforms(&RenderOptions::new(640, 480));
    /// assert_eq!(uniforms.resolution, [640.0, 480.0]);
    /// assert_eq!(std::mem::size_of_val(&uniforms), 48);
    /// # Ok::<(), sdfc::Error>(())
    /// ```
    pub fn uniforms(&self, options: &RenderOptions) -> Uniforms {
        Uniforms::new(&sdfc_render::Request {
            width: options.width,
            height: options.height,
            camera: options.camera.unwrap_or_else(|| self.default_camera()),
            time: options.time,
            view: options.view,
        })
    }
}
