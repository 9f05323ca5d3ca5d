//! `sdfc preview`: a live window with an orbit camera, the tick's hotkeys and hot reload that
//! never loses the last good picture.
//!
//! The pieces, each in its own module:
//! - [`scene`] is what the window needs from the file (WGSL and camera presets, or a printable
//!   failure), made by the caller's [`scene::Compiler`];
//! - [`reload`] watches the file's folder and recompiles on a worker thread;
//! - [`gfx`] owns the wgpu surface and the screenshot, over sdfc-render's GPU core;
//! - [`app`] is the winit event handler that ties them to the keyboard and mouse;
//! - [`orbit`], [`keys`], [`title`], [`screenshot`] and [`timing`] are small pure helpers.

pub mod app;
pub mod display;
pub mod gfx;
pub mod keys;
pub mod log;
pub mod orbit;
pub mod reload;
pub mod scene;
pub mod screenshot;
pub mod timing;
pub mod title;

/// Why the preview could not run.
#[derive(Debug, thiserror::Error)]
pub enum PreviewError {
    /// There is no display to open a window on.
    #[error("cannot open a window: {0} (no display? use `sdfc render` to render to PNG instead)")]
    NoDisplay(String),
    /// The scene file did not load at start-up (its diagnostics were already printed).
    #[error("cannot start the preview: {0}")]
    Scene(String),
    /// The scene file's folder could not be watched for changes.
    #[error("cannot watch `{path}` for changes: {reason}")]
    Watch {
        /// The folder.
        path: String,
        /// Why.
        reason: String,
    },
    /// No GPU adapter could draw to the window, or it would not open a device.
    #[error(
        "no GPU can draw to the window: {0} (use `sdfc render --device cpu` to render to PNG instead)"
    )]
    Gpu(String),
    /// The window system or the event loop failed while running.
    #[error("the preview window failed: {0}")]
    Window(String),
}

/// Opens the preview window for the scene at `path`, compiled (at start and after each save)
/// by `compile`, and runs until it is closed.
pub fn run(
    path: &str,
    width: u32,
    height: u32,
    compile: scene::Compiler,
) -> Result<(), PreviewError> {
    // Fail before touching the window system: winit would otherwise report a bare OS error.
    display::check()?;
    if width == 0 || height == 0 {
        return Err(PreviewError::Window(format!(
            "the window size {width}x{height} is empty"
        )));
    }
    app::run(path, width, height, compile)
}
