//! The command-line interface, declared with clap.

use clap::{Parser, Subcommand, ValueEnum};

/// sdfc compiles SDF scene files (RON) into ray-marching shaders.
#[derive(Debug, Parser)]
#[command(name = "sdfc", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Parse and check scene files; print nothing and exit 0 when all are fine.
    Check {
        /// Scene files.
        #[arg(required = true)]
        files: Vec<String>,
    },
    /// Compile a scene to shader source (validated by naga).
    Compile {
        /// The scene file.
        file: String,
        /// The shading language and host convention.
        #[arg(long, value_enum)]
        target: TargetArg,
        /// The shader stage.
        #[arg(long, value_enum, default_value = "fragment")]
        stage: StageArg,
        /// Write to this file instead of standard output.
        #[arg(short, long)]
        output: Option<String>,
    },
    /// Evaluate the scene's signed distance (and optionally albedo) at points.
    Eval {
        /// The scene file.
        file: String,
        /// Time in seconds for animated scenes.
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        time: f32,
        /// Also print the albedo: each line is `distance r g b`.
        #[arg(long)]
        albedo: bool,
        /// One point's x y z; without it, points are read from standard input, one per line.
        #[arg(num_args = 3, value_names = ["X", "Y", "Z"], allow_negative_numbers = true)]
        point: Vec<f32>,
    },
}

/// `--target`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum TargetArg {
    /// WGSL for wgpu / WebGPU.
    Wgsl,
    /// GLSL 4.50 for Vulkan.
    Glsl450,
    /// GLSL 3.30 core for OpenGL 3.3.
    Glsl330,
    /// GLSL ES 3.00 for WebGL2.
    Glsl300es,
    /// Shadertoy's mainImage.
    Shadertoy,
}

/// `--stage`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum StageArg {
    /// The ray-marching fragment shader.
    Fragment,
    /// The full-screen-triangle vertex shader.
    Vertex,
}

impl From<TargetArg> for sdfc_codegen::Target {
    fn from(t: TargetArg) -> Self {
        use sdfc_codegen::Target;
        match t {
            TargetArg::Wgsl => Target::Wgsl,
            TargetArg::Glsl450 => Target::Glsl450,
            TargetArg::Glsl330 => Target::Glsl330,
            TargetArg::Glsl300es => Target::Glsl300es,
            TargetArg::Shadertoy => Target::Shadertoy,
        }
    }
}

impl From<StageArg> for sdfc_codegen::Stage {
    fn from(s: StageArg) -> Self {
        match s {
            StageArg::Fragment => sdfc_codegen::Stage::Fragment,
            StageArg::Vertex => sdfc_codegen::Stage::Vertex,
        }
    }
}
