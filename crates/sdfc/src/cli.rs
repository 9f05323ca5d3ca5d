//! The command-line interface, declared with clap.

use clap::{Parser, Subcommand, ValueEnum};
use sdfc_ir::Accel;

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
        /// Write to this file instead of standard output (`-` is standard output). A WGSL or
        /// GLSL 4.50 fragment shader of a scene with baked grids (large unions, by default)
        /// also writes the words it reads at binding 2 to OUTPUT.grid.
        #[arg(short, long)]
        output: Option<String>,
        /// Write nothing; exit 0 if EXPECTED holds exactly this output, else print a unified
        /// diff and exit 1.
        #[arg(long, value_name = "EXPECTED", conflicts_with = "output")]
        check: Option<String>,
        #[command(flatten)]
        accel: AccelArgs,
    },
    /// Write (or with --check, verify) the shaders of every scene under a folder: one file per
    /// scene and target, named OUT/<path under DIR without .ron>.wgsl or .<target>.glsl.
    Snapshot {
        /// The folder of scenes: every `.ron` file under it, recursively.
        dir: String,
        /// The folder the shaders go to.
        #[arg(long, value_name = "OUTDIR")]
        out: String,
        /// Targets, comma-separated (default: all five).
        #[arg(long, value_enum, value_delimiter = ',', value_name = "LIST")]
        targets: Vec<TargetArg>,
        /// Write nothing; report each stale, missing or extra file and exit 1 if there is any.
        #[arg(long)]
        check: bool,
        #[command(flatten)]
        accel: AccelArgs,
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
        /// One point, `X Y Z` or `X,Y,Z`; without it, points are read from standard input,
        /// one per line, in either form.
        #[arg(num_args = 1..=3, value_name = "X Y Z", allow_negative_numbers = true)]
        point: Vec<String>,
        #[command(flatten)]
        accel: AccelArgs,
    },

    /// Render a scene to PNG or JPEG (or an animation), on the GPU when there is one, else on
    /// the CPU.
    Render {
        /// The scene file.
        file: String,
        /// The image to write, in the format its extension names: `.png`, `.jpg`/`.jpeg` or
        /// `.gif`; `-` writes PNG to standard output. An animation (`--time-range`,
        /// `--orbit`) goes to `FOLDER/` (numbered PNGs), `.gif` or `.png` (APNG).
        #[arg(short, long)]
        output: String,
        /// Image width in pixels.
        #[arg(long, default_value_t = 640)]
        width: u32,
        /// Image height in pixels.
        #[arg(long, default_value_t = 480)]
        height: u32,
        /// A named camera (default: the scene's screenshot camera).
        #[arg(long, conflicts_with = "camera_position")]
        camera: Option<String>,
        /// Eye position `X,Y,Z` or `"X Y Z"` (instead of a named camera).
        #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
        camera_position: Option<String>,
        /// Point looked at, `X,Y,Z` or `"X Y Z"` (default: the screenshot camera's target).
        #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
        camera_target: Option<String>,
        /// Vertical field of view in degrees (default: the camera's).
        #[arg(long)]
        fov: Option<f32>,
        /// Time in seconds for animated scenes.
        #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
        time: f32,
        /// Shaded image or step-count view.
        #[arg(long, value_enum, default_value = "shaded")]
        view: ViewArg,
        /// The step view's white: this many steps (default: the frame's maximum).
        #[arg(long, value_name = "N")]
        step_scale: Option<f32>,
        /// Render an animation over scene time `START:END` (END excluded, so it loops),
        /// at `--fps` frames per second.
        #[arg(
            long,
            value_name = "START:END",
            allow_hyphen_values = true,
            conflicts_with = "time"
        )]
        time_range: Option<String>,
        /// Frames per second of an animation.
        #[arg(long, value_name = "N", default_value_t = 24)]
        fps: u32,
        /// A turntable: the camera circles its target once over the animation (without
        /// `--time-range`, in `--frames` frames at `--time`).
        #[arg(long)]
        orbit: bool,
        /// Frames of an `--orbit` turn without `--time-range`.
        #[arg(
            long,
            value_name = "N",
            requires = "orbit",
            conflicts_with = "time_range"
        )]
        frames: Option<usize>,
        /// Where to render.
        #[arg(long, value_enum, default_value = "auto")]
        device: DeviceArg,
        /// Which generated shader the GPU runs.
        #[arg(long, value_enum, default_value = "wgsl")]
        target: RenderTargetArg,
        #[command(flatten)]
        accel: AccelArgs,
    },
    /// Open a live preview window that re-renders when the scene file is saved.
    Preview {
        /// The scene file.
        file: String,
        /// Window width in pixels.
        #[arg(long, default_value_t = 960)]
        width: u32,
        /// Window height in pixels.
        #[arg(long, default_value_t = 720)]
        height: u32,
        #[command(flatten)]
        accel: AccelArgs,
    },
    /// Measure frame time and steps per pixel; prints one JSON object per scene.
    Bench {
        /// Scene files.
        #[arg(required = true)]
        files: Vec<String>,
        /// Image width in pixels.
        #[arg(long, default_value_t = 1920)]
        width: u32,
        /// Image height in pixels.
        #[arg(long, default_value_t = 1080)]
        height: u32,
        /// Timed frames per scene (the median is reported).
        #[arg(long, default_value_t = 30)]
        frames: usize,
        /// Where to render (`auto` means the GPU, or an error).
        #[arg(long, value_enum, default_value = "gpu")]
        device: DeviceArg,
        #[command(flatten)]
        accel: AccelArgs,
        /// Benchmark this hand-written WGSL module (host interface: `vs_main`, `fs_main`,
        /// optionally `fs_steps`) instead of the generated shader, with the scene's camera;
        /// with `--accel grid` it reads the scene's baked grids at binding 2.
        #[arg(long, value_name = "FILE.wgsl", conflicts_with = "naive")]
        shader: Option<String>,
        /// The scene time in seconds (animated scenes' bounds and warps depend on it).
        #[arg(long, default_value_t = 0.0)]
        time: f32,
        /// Which GPU pass draws the image: `auto` (a compute kernel where the device runs one,
        /// else the fragment stage), `fragment` (the full-screen triangle, as a window draws
        /// it) or `compute`.
        #[arg(long, value_name = "PASS", default_value = "auto")]
        pass: sdfc_render::gpu::Pass,
    },
    /// Write a watertight triangle mesh of the scene: .stl, .obj, .ply or .glb.
    Mesh(crate::mesh::MeshArgs),
    /// Render the tick's six tasks: TaskN.png and "fragment_shader - TaskN.glsl" (GLSL 3.30).
    Tasks {
        /// Output folder.
        #[arg(long, default_value = "out")]
        out: String,
        /// Folder holding task1.ron ... task6.ron (default: the copies built into sdfc).
        #[arg(long, value_name = "DIR")]
        scenes: Option<String>,
        /// Image width in pixels.
        #[arg(long, default_value_t = 640)]
        width: u32,
        /// Image height in pixels.
        #[arg(long, default_value_t = 480)]
        height: u32,
        /// Where to render.
        #[arg(long, value_enum, default_value = "auto")]
        device: DeviceArg,
        /// Also write the six GLSL files as one zip, as the tick's submission asks.
        #[arg(long)]
        zip: bool,
    },
}

/// Which accelerations to compile in.
#[derive(Debug, Clone, clap::Args)]
pub struct AccelArgs {
    /// The yardstick: plain sphere tracing, fixed epsilon, every node evaluated, central
    /// differences, full shadow rays (the same as `--accel none`).
    #[arg(long, conflicts_with = "accel")]
    pub naive: bool,
    /// Accelerations to use, comma-separated: `bounds`, `clip`, `cone` or `cone=F`, `relax`
    /// or `relax=F`, `tetra`, `shadow`, `grid`; or `all` or `none`.
    #[arg(long, value_name = "LIST", default_value_t = Accel::default())]
    pub accel: Accel,
}

impl AccelArgs {
    /// The accelerations asked for.
    pub fn get(&self) -> Accel {
        if self.naive {
            Accel::naive()
        } else {
            self.accel
        }
    }
}

/// `--view`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum ViewArg {
    /// Lit surfaces and sky.
    Shaded,
    /// Steps per pixel: black none, white the frame's maximum (or `--step-scale`).
    Steps,
}

/// `--device`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DeviceArg {
    /// The GPU if wgpu finds one (hardware or software Vulkan), else the CPU renderer.
    Auto,
    /// The GPU, or an error.
    Gpu,
    /// The CPU renderer.
    Cpu,
}

/// `--target` of `render`.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum RenderTargetArg {
    /// The WGSL shader.
    Wgsl,
    /// The GLSL 4.50 shader, through wgpu's GLSL front end.
    Glsl450,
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
