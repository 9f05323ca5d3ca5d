//! sdfc on wgpu. One core serves the headless renderer ([`Gpu`]) and the preview window
//! (which adds only its surface): [`adapter`] opens the device, [`pipeline`] holds the host
//! interface's layout and builds pipelines, [`pass`] records a frame (or
//! [`compute`] runs it as a kernel), [`readback`] brings
//! pixels back and [`timer`] times passes.

pub mod adapter;
pub mod compute;
mod headless;
pub mod pass;
pub mod pipeline;
pub mod readback;
pub mod timer;

pub use adapter::Core;
pub use compute::Pass;
pub use headless::{Gpu, Prepared, ShaderPath};
pub use pipeline::{Interface, UniformBlock};
pub use readback::Offscreen;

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
