//! # sdfc-web: the sdfc compiler in the browser
//!
//! The playground page (`web/`) loads this crate as WebAssembly through wasm-bindgen. It is
//! the `sdfc` library itself (its compiler-only build, without wgpu), so a scene checks,
//! compiles and evaluates in the page exactly as on the command line, with the same
//! diagnostics. Structured results cross into JavaScript as JSON text.
//!
//! From JavaScript:
//!
//! ```js
//! import init, { check, compile } from "./sdfc_web.js";
//! await init();
//! const report = check("ball.ron", "Scene(root: Sphre(radius: 1))"); // JSON text, or undefined
//! const scene = compile("ball.ron", "Scene(root: Sphere(radius: 1))"); // throws the report
//! const glsl = scene.shader("glsl300es", "fragment");
//! ```

#![deny(missing_docs)]

pub mod playground;
pub mod report;

use wasm_bindgen::prelude::*;

/// The report of every problem in the scene text as JSON (see [`report::Report`]), or
/// `undefined` when the scene is fine.
#[wasm_bindgen]
pub fn check(name: &str, text: &str) -> Option<String> {
    playground::check(name, text).map(|r| to_json(&r))
}

/// Compiles the scene text; on failure throws the JSON [`report::Report`] as a string.
#[wasm_bindgen]
pub fn compile(name: &str, text: &str) -> Result<Scene, String> {
    playground::compile(name, text)
        .map(|compiled| Scene { compiled })
        .map_err(|r| to_json(&r))
}

/// The version of sdfc inside, for the page's footer.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// A compiled scene, held in WebAssembly memory until JavaScript frees it.
#[wasm_bindgen]
pub struct Scene {
    compiled: playground::Compiled,
}

#[wasm_bindgen]
impl Scene {
    /// The shader for `target` (`wgsl`, `glsl450`, `glsl330`, `glsl300es`, `shadertoy`) and
    /// `stage` (`fragment`, `vertex`); throws a message for an unknown name or a target
    /// without that stage.
    pub fn shader(&self, target: &str, stage: &str) -> Result<String, String> {
        self.compiled.shader(target, stage)
    }

    /// The scene's display name.
    pub fn name(&self) -> String {
        self.compiled.name().to_string()
    }

    /// The baked grids' words (a `Uint32Array`, empty when the scene has none), which the
    /// `wgsl` shader reads from a storage buffer at group 0, binding 2
    /// (docs/host-interface.md, "Baked grids").
    pub fn grid_data(&self) -> Vec<u32> {
        self.compiled.grid_data()
    }

    /// Every camera (presets first) as a JSON array of `{name, position, target, fov_y}`.
    pub fn cameras(&self) -> String {
        to_json(&self.compiled.cameras())
    }

    /// The screenshot camera as JSON `{name, position, target, fov_y}`.
    pub fn screenshot_camera(&self) -> String {
        to_json(&self.compiled.screenshot_camera())
    }

    /// The signed distance at (`x`, `y`, `z`) at scene time `time`, as `sdfc eval` gives it.
    pub fn distance(&self, x: f32, y: f32, z: f32, time: f32) -> f32 {
        self.compiled.distance([x, y, z], time)
    }

    /// The albedo `[r, g, b]` of the surface nearest (`x`, `y`, `z`), as `sdfc eval --albedo`.
    pub fn albedo(&self, x: f32, y: f32, z: f32, time: f32) -> Vec<f32> {
        self.compiled.albedo([x, y, z], time).to_vec()
    }
}

/// JSON text of plain structs of numbers and text, whose serialisation cannot fail; were it
/// to, the page gets `{"error": ...}` rather than a trap.
fn to_json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string(value)
        .unwrap_or_else(|e| serde_json::json!({ "error": e.to_string() }).to_string())
}
