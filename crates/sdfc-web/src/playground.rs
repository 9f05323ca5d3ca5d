//! What the page asks of the compiler, as plain Rust: the wasm exports in `lib.rs` only
//! convert these to JavaScript values, so the host tests exercise the same code.

use serde::Serialize;

use crate::report::Report;

/// A scene that compiled, kept so the page can print every target from one lowering.
#[derive(Debug, Clone)]
pub struct Compiled {
    compiled: sdfc::Compiled,
}

/// A camera as the host interface takes it (`docs/host-interface.md`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CameraInfo {
    /// The camera's name: a preset (`front`, `top`, `angled`) or one of the scene's.
    pub name: String,
    /// The eye.
    pub position: [f32; 3],
    /// The point looked at.
    pub target: [f32; 3],
    /// Vertical field of view in radians.
    pub fov_y: f32,
}

/// Every problem in the scene text `text` named `name`; `None` when it checks clean.
pub fn check(name: &str, text: &str) -> Option<Report> {
    compile(name, text).err()
}

/// Parses, checks and lowers the scene with the default accelerations, as `sdfc compile`
/// does, so each target prints the CLI's bytes.
pub fn compile(name: &str, text: &str) -> Result<Compiled, Report> {
    sdfc::Scene::parse(name, text)
        .and_then(|scene| scene.compile(sdfc::Accel::default()))
        .map(|compiled| Compiled { compiled })
        .map_err(|e| Report::from_error(&e))
}

/// The target called `name` on the command line (`wgsl`, `glsl300es`, ...).
pub fn target(name: &str) -> Result<sdfc::Target, String> {
    sdfc::Target::ALL
        .into_iter()
        .find(|t| t.name() == name)
        .ok_or_else(|| {
            let names: Vec<_> = sdfc::Target::ALL.iter().map(|t| t.name()).collect();
            format!(
                "unknown target `{name}`: expected one of {}",
                names.join(", ")
            )
        })
}

/// The stage called `name` (`fragment` or `vertex`).
pub fn stage(name: &str) -> Result<sdfc::Stage, String> {
    match name {
        "fragment" => Ok(sdfc::Stage::Fragment),
        "vertex" => Ok(sdfc::Stage::Vertex),
        _ => Err(format!(
            "unknown stage `{name}`: expected `fragment` or `vertex`"
        )),
    }
}

impl Compiled {
    /// The shader for the target and stage named as on the command line.
    pub fn shader(&self, target_name: &str, stage_name: &str) -> Result<String, String> {
        self.compiled
            .shader(target(target_name)?, stage(stage_name)?)
            .map_err(|e| e.to_string())
    }

    /// The scene's display name.
    pub fn name(&self) -> &str {
        self.compiled.name()
    }

    /// The baked grids' words that the `wgsl` shader reads at binding 2.
    pub fn grid_data(&self) -> Vec<u32> {
        self.compiled.grid_data()
    }

    /// Every camera, presets first.
    pub fn cameras(&self) -> Vec<CameraInfo> {
        self.compiled
            .cameras()
            .map(|(name, c)| camera_info(name, c))
            .collect()
    }

    /// The screenshot camera, which `sdfc render` and the embedded view use.
    pub fn screenshot_camera(&self) -> CameraInfo {
        let camera = self.compiled.default_camera();
        let name = self
            .compiled
            .cameras()
            .find(|(_, c)| *c == camera)
            .map_or("screenshot", |(n, _)| n);
        camera_info(name, camera)
    }

    /// The signed distance at `point` and scene time `time`, as `sdfc eval` prints it.
    pub fn distance(&self, point: [f32; 3], time: f32) -> f32 {
        self.compiled.field(time).distance(point)
    }

    /// The albedo of the surface nearest `point`, as `sdfc eval --albedo` prints it.
    pub fn albedo(&self, point: [f32; 3], time: f32) -> [f32; 3] {
        self.compiled.field(time).albedo(point)
    }
}

fn camera_info(name: &str, c: sdfc::Camera) -> CameraInfo {
    CameraInfo {
        name: name.to_string(),
        position: c.position,
        target: c.target,
        fov_y: c.fov_y,
    }
}
