//! # sdfc: signed-distance-field scenes to ray-marching shaders
//!
//! sdfc reads a scene written in [RON](https://github.com/ron-rs/ron) — shapes, CSG,
//! transforms, materials, lights, cameras — checks it, folds it and corrects its Lipschitz
//! bound, and prints a readable, validated ray-marching shader: WGSL for wgpu/WebGPU, or GLSL
//! for Vulkan (4.50), OpenGL 3.3, WebGL2 (ES 3.00) and Shadertoy. It can also evaluate the
//! scene's distance field at points and render it to an RGBA buffer.
//!
//! ## From zero
//!
//! Add the crate, then go from text to a shader in two calls: [`Scene::parse`] (or
//! [`Scene::load`] for a file) checks the scene, and [`Scene::shader`] compiles it.
//!
//! ```
//! use sdfc::{Options, Scene, Target};
//!
//! let scene = Scene::parse("ball.ron", "Scene(root: Sphere(radius: 1))")?;
//! let wgsl = scene.shader(&Options::new(Target::Wgsl))?;
//! assert!(wgsl.contains("fn fs_main"));
//! # Ok::<(), sdfc::Error>(())
//! ```
//!
//! The language is described in the repository's `docs/language.md`; the generated shader's
//! inputs (a full-screen triangle and one 48-byte uniform block) in `docs/host-interface.md`,
//! and as a Rust type in `Uniforms` (with the `render` feature).
//!
//! ## Errors
//!
//! Every problem in a scene is reported at once, each with its source span. An
//! [`Error::Scene`] holds them as [`Diagnostics`]: data to inspect, or text to print exactly
//! as the `sdfc` command line prints it.
//!
//! ```
//! use sdfc::{ErrorKind, Scene, Style};
//!
//! let err = Scene::parse("bad.ron", "Scene(root: Sphre(radius: 1))").unwrap_err();
//! let diagnostics = err.diagnostics().expect("a scene error");
//! let first = &diagnostics.list()[0];
//! assert_eq!(first.kind, ErrorKind::Schema);
//! assert_eq!(diagnostics.line_col(first), (1, 13));
//! assert!(diagnostics.render(Style::Plain).contains("did you mean `Sphere`?"));
//! ```
//!
//! ## Compiling once, using it many ways
//!
//! [`Scene::compile`] lowers the scene once, with the ray-marching accelerations of your
//! choice ([`Accel`]); the [`Compiled`] scene then prints any target and stage, evaluates the
//! field, and renders.
//!
//! ```
//! use sdfc::{Accel, Scene, Stage, Target};
//!
//! let compiled = Scene::parse("ball.ron", "Scene(root: Sphere(radius: 1))")?.compile(Accel::naive())?;
//! let vertex = compiled.shader(Target::Glsl330, Stage::Vertex)?;
//! assert!(vertex.starts_with("#version 330 core"));
//! let field = compiled.field(0.0);
//! assert_eq!(field.distance([3.0, 0.0, 0.0]), 2.0);
//! # Ok::<(), sdfc::Error>(())
//! ```
//!
//! ## At build time
//!
//! A crate that ships scenes can compile them in its `build.rs` (with `sdfc` as a build
//! dependency, `default-features = false`) and `include_str!` the result; a broken scene then
//! fails the build with its `file:line:column` diagnostics. The repository's
//! `crates/sdfc/examples/user-project` is such a crate, built and tested by sdfc's own tests.
//!
//! ```no_run
//! // build.rs
//! fn main() {
//!     let out = std::env::var("OUT_DIR").unwrap();
//!     println!("cargo::rerun-if-changed=scenes/ball.ron");
//!     let wgsl = sdfc::Scene::load("scenes/ball.ron")
//!         .and_then(|scene| scene.shader(&sdfc::Options::new(sdfc::Target::Wgsl)))
//!         .unwrap_or_else(|e| panic!("\n{e}"));
//!     std::fs::write(format!("{out}/ball.wgsl"), wgsl).unwrap();
//! }
//! ```
//!
//! and in the crate: `const BALL: &str = include_str!(concat!(env!("OUT_DIR"), "/ball.wgsl"));`.
//!
//! ## Reproducible output
//!
//! The generated text depends only on the scene text, the scene's file name and the options:
//! never on the directory it was read from, the path it was given by, or the machine. That is
//! what makes shaders safe to commit and snapshot-test: `sdfc snapshot DIR --out OUT
//! --check` from the command line, or `insta::assert_snapshot!(scene.shader(&options)?)` in
//! your own tests.
//!
//! ## Features
//!
//! - `render` (default, through `cli`): [`Compiled::render`] on the GPU (wgpu) or the CPU,
//!   and the typed uniform block `Uniforms` for hosts that draw the shader themselves.
//! - `cli` and `preview` (default): the `sdfc` binary and its live preview window.
//!
//! A build script that only compiles scenes wants `default-features = false`: it then builds
//! the compiler alone, without wgpu.

#![deny(missing_docs)]
// The guide's build.rs example shows the `fn main` a build script must have.
#![allow(clippy::needless_doctest_main)]

#[cfg(feature = "render")]
mod drawing;
#[cfg(feature = "render")]
pub mod host;
mod report;

use std::path::Path;

pub use report::{Diagnostics, Style};
pub use sdfc_codegen::{Stage, Target};
pub use sdfc_ir::{Accel, Camera};
pub use sdfc_scene::{Diagnostic, ErrorKind, LoadError, Span};

#[cfg(feature = "render")]
pub use drawing::{Device, Image, RenderError, RenderOptions, Uniforms, View};

/// What to compile a scene into: the target, the stage and the accelerations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Options {
    /// The shading language and host convention.
    pub target: Target,
    /// The fragment (ray-marching) or vertex (full-screen triangle) shader.
    pub stage: Stage,
    /// The ray-marching accelerations compiled in.
    pub accel: Accel,
}

impl Options {
    /// The fragment shader for `target`, with the default accelerations.
    pub fn new(target: Target) -> Options {
        Options {
            target,
            stage: Stage::Fragment,
            accel: Accel::default(),
        }
    }

    /// These options for `stage`.
    pub fn stage(self, stage: Stage) -> Options {
        Options { stage, ..self }
    }

    /// These options with the accelerations `accel`.
    pub fn accel(self, accel: Accel) -> Options {
        Options { accel, ..self }
    }
}

impl Default for Options {
    /// The WGSL fragment shader with the default accelerations.
    fn default() -> Options {
        Options::new(Target::Wgsl)
    }
}

/// Why a scene could not be loaded, compiled or rendered.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The scene file could not be read (missing, a directory, no permission) or is larger
    /// than sdfc reads; never [`LoadError::Scene`], which is [`Error::Scene`].
    #[error(transparent)]
    Read(LoadError),
    /// The scene's text is wrong; every problem found, with spans.
    #[error("{0}")]
    Scene(Diagnostics),
    /// The target cannot express what was asked (Shadertoy has no vertex stage), or, a
    /// compiler bug, the generated shader failed validation.
    #[error("{0}")]
    Shader(String),
    /// Rendering failed (no GPU, a bad image size).
    #[cfg(feature = "render")]
    #[error(transparent)]
    Render(#[from] RenderError),
}

impl Error {
    /// The scene's diagnostics, when the error is about its text.
    pub fn diagnostics(&self) -> Option<&Diagnostics> {
        match self {
            Error::Scene(d) => Some(d),
            _ => None,
        }
    }
}

impl From<sdfc_scene::LoadError> for Error {
    fn from(e: sdfc_scene::LoadError) -> Error {
        match e {
            sdfc_scene::LoadError::Scene {
                path,
                source_text,
                diagnostics,
            } => Error::Scene(Diagnostics::new(&path, &source_text, diagnostics)),
            other => Error::Read(other),
        }
    }
}

/// A parsed and checked scene, with its text kept for diagnostics.
#[derive(Debug, Clone)]
pub struct Scene {
    loaded: sdfc_scene::Loaded,
}

impl Scene {
    /// Parses and checks scene text; `name` (usually the file's path) names it in diagnostics,
    /// and its file name in the generated shader's comments.
    ///
    /// ```
    /// let scene = sdfc::Scene::parse("shapes/ball.ron", "Scene(name: \"Ball\", root: Sphere(radius: 1))")?;
    /// assert_eq!(scene.name(), "Ball");
    /// # Ok::<(), sdfc::Error>(())
    /// ```
    pub fn parse(name: &str, text: &str) -> Result<Scene, Error> {
        Scene::from_bytes(name, text.as_bytes())
    }

    /// Parses and checks scene bytes (invalid UTF-8 is a diagnostic, not a panic).
    pub fn from_bytes(name: &str, bytes: &[u8]) -> Result<Scene, Error> {
        Ok(Scene {
            loaded: sdfc_scene::from_bytes(name, bytes)?,
        })
    }

    /// Reads, parses and checks the scene file at `path`.
    pub fn load(path: impl AsRef<Path>) -> Result<Scene, Error> {
        let path = path.as_ref().to_string_lossy();
        Ok(Scene {
            loaded: sdfc_scene::load(&path)?,
        })
    }

    /// The scene's display name: its `name` field, else the file stem.
    pub fn name(&self) -> String {
        self.loaded.name()
    }

    /// The path or name the scene was read from, as given.
    pub fn path(&self) -> &str {
        &self.loaded.path
    }

    /// The scene's text.
    pub fn source(&self) -> &str {
        &self.loaded.source
    }

    /// Lowers the scene to sdfc's IR with the accelerations `accel`, ready to print, evaluate
    /// and render; fails only on problems the parser cannot see (a limit exceeded by
    /// expansion, say), reported like any other diagnostic.
    pub fn compile(&self, accel: Accel) -> Result<Compiled, Error> {
        let mut program = sdfc_ir::compile_with(&self.loaded, accel).map_err(|d| {
            Error::Scene(Diagnostics::new(
                &self.loaded.path,
                &self.loaded.source,
                vec![d],
            ))
        })?;
        // Generated text names the file alone, so the same scene gives the same bytes from
        // any directory and through any path.
        program.source_path = file_name(&self.loaded.path);
        Ok(Compiled { program })
    }

    /// Compiles the scene into shader source as `options` say.
    pub fn shader(&self, options: &Options) -> Result<String, Error> {
        self.compile(options.accel)?
            .shader(options.target, options.stage)
    }
}

/// The last component of `path` (either separator), which is what generated text names.
fn file_name(path: &str) -> String {
    path.rsplit(['/', '\\']).next().unwrap_or(path).to_string()
}

/// A scene lowered to sdfc's IR: folded, Lipschitz-corrected and bounded.
#[derive(Debug, Clone)]
pub struct Compiled {
    program: sdfc_ir::Program,
}

impl Compiled {
    /// The shader source for `target` and `stage`, validated by naga before it is returned.
    pub fn shader(&self, target: Target, stage: Stage) -> Result<String, Error> {
        if target == Target::Shadertoy && stage == Stage::Vertex {
            return Err(Error::Shader(
                "Shadertoy has no vertex stage: compile the fragment shader and paste it alone"
                    .into(),
            ));
        }
        sdfc_codegen::generate(&self.program, target, stage)
            .map_err(|e| Error::Shader(e.to_string()))
    }

    /// The words of the storage buffer that its WGSL and GLSL 4.50 shaders read at group 0,
    /// binding 2 (docs/host-interface.md, "Baked grids"); empty when it has no baked grids
    /// (`grid` is not in its [`Accel`], or no union was large enough), and then the shaders
    /// declare no binding 2.
    pub fn grid_data(&self) -> Vec<u32> {
        sdfc_codegen::grid_data(&self.program)
    }

    /// The scene's display name.
    pub fn name(&self) -> &str {
        &self.program.name
    }

    /// The scene's cameras by name, the presets (`front`, `top`, `angled`) first.
    pub fn cameras(&self) -> impl Iterator<Item = (&str, Camera)> {
        self.program.cameras.iter().map(|(n, c)| (n.as_str(), *c))
    }

    /// The camera called `name`, if there is one.
    pub fn camera(&self, name: &str) -> Option<Camera> {
        self.program.camera(name)
    }

    /// The scene's screenshot camera, which renders use unless told otherwise.
    pub fn default_camera(&self) -> Camera {
        self.program.cameras[self.program.screenshot_camera].1
    }

    /// The field at scene time `time` (seconds), for evaluating many points.
    pub fn field(&self, time: f32) -> Field<'_> {
        Field {
            frame: sdfc_ir::eval::Frame::new(&self.program, time),
        }
    }

    /// The IR itself, for the `sdfc` binary; not part of the stable API.
    #[doc(hidden)]
    pub fn program(&self) -> &sdfc_ir::Program {
        &self.program
    }

    /// The IR itself, for the `sdfc` binary; not part of the stable API.
    #[doc(hidden)]
    pub fn into_program(self) -> sdfc_ir::Program {
        self.program
    }
}

/// The distance field at one moment, evaluated on the CPU exactly as the shaders do.
pub struct Field<'a> {
    frame: sdfc_ir::eval::Frame<'a>,
}

impl Field<'_> {
    /// The signed distance from `point` to the scene's surface (negative inside).
    pub fn distance(&self, point: [f32; 3]) -> f32 {
        self.frame.distance(point.into())
    }

    /// The albedo (RGB, 0 to 1) of the surface nearest `point`.
    pub fn albedo(&self, point: [f32; 3]) -> [f32; 3] {
        self.frame.sample(point.into()).surface.albedo.into()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_text_names_only_the_file() {
        assert_eq!(file_name("/home/me/scenes/a.ron"), "a.ron");
        assert_eq!(file_name("scenes\\a.ron"), "a.ron");
        assert_eq!(file_name("a.ron"), "a.ron");
    }
}
