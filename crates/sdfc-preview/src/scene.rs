//! What the window needs from a scene file: the WGSL module, the scene's name and its camera
//! presets, or a failure already rendered for the terminal. The preview does not compile
//! scenes itself: its caller hands it a [`Compiler`], so the window goes through the same
//! load → compile → generate sequence, options and diagnostics as every other command.

use std::sync::Arc;

use sdfc_ir::Camera;

/// Turns the scene file at a path into what the window draws; called at start-up and, on
/// the reload thread, after every save.
pub type Compiler = Arc<dyn Fn(&str) -> Result<Compiled, Failure> + Send + Sync>;

/// The cameras a scene offers: the tick's three presets and the screenshot camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Presets {
    /// `1`: on the +Z axis (the scene's `front`).
    pub front: Camera,
    /// `2`: on the +Y axis (the scene's `top`).
    pub top: Camera,
    /// `3`: the angled view (the scene's `angled`).
    pub angled: Camera,
    /// Where the window starts: the scene's screenshot camera.
    pub start: Camera,
}

impl Presets {
    /// The presets of a scene whose screenshot camera is `start` and whose cameras are
    /// found by name with `named`; a missing preset is the screenshot camera.
    pub fn new(start: Camera, named: impl Fn(&str) -> Option<Camera>) -> Presets {
        let preset = |name: &str| named(name).unwrap_or(start);
        Presets {
            front: preset("front"),
            top: preset("top"),
            angled: preset("angled"),
            start,
        }
    }
}

/// A scene that compiled: everything the GPU side needs.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The display name (the scene's `name`, else the file stem).
    pub name: String,
    /// The validated WGSL module with `vs_main` and `fs_main`.
    pub wgsl: String,
    /// The words it reads at binding 2 (`sdfc_codegen::grid_data`); empty without grids.
    pub grid: Vec<u32>,
    /// Its cameras.
    pub presets: Presets,
    /// The file's text, to skip rebuilding when a save changed nothing.
    pub source: String,
}

/// A scene that did not compile.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// Every problem, rendered for the terminal (ends with a newline).
    pub report: String,
    /// The first problem on one line, `line:col: message`, for the window title.
    pub summary: String,
    /// The file's text when it could be read, to skip re-reporting an unchanged file.
    pub source: Option<String>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera(x: f32) -> Camera {
        Camera {
            position: [x, 0.0, 0.0],
            target: [0.0; 3],
            fov_y: 1.0,
        }
    }

    #[test]
    fn missing_presets_are_the_screenshot_camera() {
        let p = Presets::new(camera(1.0), |name| (name == "top").then(|| camera(2.0)));
        assert_eq!(p.top, camera(2.0));
        assert_eq!(
            (p.front, p.angled, p.start),
            (camera(1.0), camera(1.0), camera(1.0))
        );
    }
}
