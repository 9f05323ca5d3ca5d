//! Opening a device: which backends are tried, which adapter is asked for, and the features
//! and limits requested. The headless renderer and the preview window share this policy, so
//! the two cannot drift apart.

use std::sync::Arc;

use crate::RenderError;

/// An open device and its queue, with what the adapter says about itself.
#[derive(Debug, Clone)]
pub struct Core {
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// The adapter it was opened on.
    pub adapter: wgpu::Adapter,
    /// The adapter's name, backend and kind.
    pub info: wgpu::AdapterInfo,
}

/// The backends to try, in order: the ones `WGPU_BACKEND` names, else Vulkan (lavapipe
/// included), Metal and DX12, then OpenGL only when none of those can draw.
pub fn backends() -> Vec<wgpu::Backends> {
    match wgpu::Backends::from_env() {
        Some(b) => vec![b],
        None => vec![wgpu::Backends::PRIMARY, wgpu::Backends::GL],
    }
}

/// The first success of `open` over [`backends`], or every backend's reason joined.
pub fn first_backend<T>(
    open: impl FnMut(wgpu::Backends) -> Result<T, RenderError>,
) -> Result<T, RenderError> {
    first_of(backends(), open)
}

/// The first success of `open` over `tries`: an error other than a missing adapter (a
/// device or surface refused) if there was one, else every missing adapter's reason.
fn first_of<T>(
    tries: Vec<wgpu::Backends>,
    mut open: impl FnMut(wgpu::Backends) -> Result<T, RenderError>,
) -> Result<T, RenderError> {
    let mut why = vec![];
    for backends in tries {
        match open(backends) {
            Ok(t) => return Ok(t),
            Err(e) => why.push(e),
        }
    }
    // A device that would not open, or a surface refused, says more than another backend's
    // missing adapter.
    if let Some(i) = why
        .iter()
        .position(|e| !matches!(e, RenderError::NoAdapter(_)))
    {
        return Err(why.swap_remove(i));
    }
    let reasons: Vec<String> = why
        .iter()
        .map(|e| match e {
            RenderError::NoAdapter(s) => s.clone(),
            other => other.to_string(),
        })
        .collect();
    Err(RenderError::NoAdapter(reasons.join("; ")))
}

impl Core {
    /// Opens a device on `instance`'s best adapter (hardware first, then software such as
    /// lavapipe), one that can draw to `surface` where there is one to draw to.
    pub fn open(
        instance: &wgpu::Instance,
        surface: Option<&wgpu::Surface<'_>>,
    ) -> Result<Core, RenderError> {
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: surface,
            ..Default::default()
        }))
        .map_err(|e| RenderError::NoAdapter(e.to_string()))?;
        // GPU timestamps time the draw itself, where the adapter has them.
        let features = adapter.features() & wgpu::Features::TIMESTAMP_QUERY;
        // The host interface needs one uniform buffer and one colour target: the downlevel
        // limits hold it on every backend (OpenGL included), at the adapter's largest image.
        let limits = wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits());
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("sdfc"),
            required_features: features,
            required_limits: limits,
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        // Errors are collected through error scopes; wgpu's default handler would panic, and
        // nothing sdfc draws may end the program or the window.
        device.on_uncaptured_error(Arc::new(|e: wgpu::Error| eprintln!("wgpu: {e}")));
        Ok(Core {
            info: adapter.get_info(),
            adapter,
            device,
            queue,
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

    /// Whether the device can render into `format` targets.
    pub fn renders(&self, format: wgpu::TextureFormat) -> bool {
        self.adapter
            .get_texture_format_features(format)
            .allowed_usages
            .contains(wgpu::TextureUsages::RENDER_ATTACHMENT)
    }

    /// The largest side of an image the device renders.
    pub fn max_side(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TRIES: [wgpu::Backends; 2] = [wgpu::Backends::PRIMARY, wgpu::Backends::GL];

    /// What [`first_of`] gives when each try answers as `answers` says.
    fn check(answers: [Result<u32, RenderError>; 2]) -> Result<u32, String> {
        let mut answers = answers.into_iter();
        first_of(TRIES.to_vec(), |_| answers.next().unwrap()).map_err(|e| e.to_string())
    }

    fn none(why: &str) -> Result<u32, RenderError> {
        Err(RenderError::NoAdapter(why.into()))
    }

    #[test]
    fn the_first_backend_that_opens_wins() {
        assert_eq!(check([Ok(1), Ok(2)]), Ok(1));
        assert_eq!(check([none("no Vulkan"), Ok(2)]), Ok(2));
    }

    #[test]
    fn a_refusal_says_more_than_a_missing_adapter() {
        let refused = Err(RenderError::Device("out of memory".into()));
        assert_eq!(
            check([refused, none("no GL")]),
            Err("the GPU adapter could not open a device: out of memory".into())
        );
        assert_eq!(
            check([none("no Vulkan"), none("no GL")]),
            Err("no GPU adapter found: no Vulkan; no GL".into())
        );
    }
}
