//! Targets: how the scene code, the prelude and an entry point are assembled per language.

use crate::prelude::{self, Name, Phase};
use crate::print::{self, Lang};
use crate::scene::SceneCode;

/// An output language and host convention.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Target {
    /// WGSL for wgpu and WebGPU: `vs_main` and `fs_main`, one uniform buffer at group 0 binding 0.
    Wgsl,
    /// GLSL 4.50 for Vulkan: the same uniform block at set 0 binding 0.
    Glsl450,
    /// GLSL 3.30 core for OpenGL 3.3 hosts such as the tick's framework: plain uniforms.
    Glsl330,
    /// GLSL ES 3.00 for WebGL2: plain uniforms.
    Glsl300es,
    /// Shadertoy: `mainImage` with `iResolution`, `iTime` and `iMouse`.
    Shadertoy,
}

/// Which shader stage to emit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stage {
    /// The ray marcher.
    Fragment,
    /// The matching full-screen triangle.
    Vertex,
}

impl Target {
    /// Every target.
    pub const ALL: [Target; 5] = [
        Target::Wgsl,
        Target::Glsl450,
        Target::Glsl330,
        Target::Glsl300es,
        Target::Shadertoy,
    ];

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Target::Wgsl => "wgsl",
            Target::Glsl450 => "glsl450",
            Target::Glsl330 => "glsl330",
            Target::Glsl300es => "glsl300es",
            Target::Shadertoy => "shadertoy",
        }
    }

    /// A human description for the header comment.
    pub fn describe(self) -> &'static str {
        match self {
            Target::Wgsl => "WGSL (wgpu / WebGPU)",
            Target::Glsl450 => "GLSL 4.50 (Vulkan)",
            Target::Glsl330 => "GLSL 3.30 core (OpenGL 3.3)",
            Target::Glsl300es => "GLSL ES 3.00 (WebGL2)",
            Target::Shadertoy => "Shadertoy (paste into shadertoy.com)",
        }
    }

    /// Whether shaders for this target walk baked grids through the storage buffer at
    /// binding 2; the others (no storage buffers in GLSL 3.30, WebGL2 or Shadertoy)
    /// evaluate a grid's union flat.
    pub fn reads_grids(self) -> bool {
        matches!(self, Target::Wgsl | Target::Glsl450)
    }

    /// The declaration of the grids' storage buffer, for a target that [reads
    /// grids](Target::reads_grids).
    pub fn grid_binding(self) -> &'static str {
        match self {
            Target::Wgsl => WGSL_GRID_BINDING,
            _ => GLSL450_GRID_BINDING,
        }
    }

    /// The language family.
    pub fn lang(self) -> Lang {
        if self == Target::Wgsl {
            Lang::Wgsl
        } else {
            Lang::Glsl
        }
    }
}

/// What a camera preset and scene name the Shadertoy wrapper needs.
pub struct ShadertoyCamera {
    /// The screenshot camera's eye.
    pub position: [f32; 3],
    /// Its target.
    pub target: [f32; 3],
    /// Its vertical field of view in radians.
    pub fov_y: f32,
}

/// The scene code and the prelude items it needs, in dependency order, for one language.
/// `roots` names prelude items wanted beyond what the scene code calls.
pub fn body(lang: Lang, code: &SceneCode, roots: &[Name]) -> Result<String, print::NonFinite> {
    let mut generated_early = String::new();
    for f in &code.early {
        generated_early.push_str(&print::function(lang, f)?);
        generated_early.push('\n');
    }
    let mut generated_late = String::new();
    for f in &code.late {
        generated_late.push_str(&print::function(lang, f)?);
        generated_late.push('\n');
    }
    let mut generated_finish = String::new();
    for f in &code.finish {
        generated_finish.push_str(&print::function(lang, f)?);
        generated_finish.push('\n');
    }
    let mut all_generated = format!("{generated_early}{generated_late}{generated_finish}");
    for root in [Name::ShadePixel].iter().chain(roots) {
        all_generated.push(' ');
        all_generated.push_str(root.as_str());
    }
    let items = prelude::needed(lang, &all_generated, &code.variants);
    let section = |phase: Phase| {
        let mut s = String::new();
        for i in items.iter().filter(|i| i.phase == phase) {
            s.push_str(&i.text);
            s.push('\n');
        }
        s
    };
    let mut out = String::new();
    for c in &code.consts {
        out.push_str(&print::constant(lang, c)?);
    }
    out.push_str("\n// ---- runtime prelude: primitives, operators, textures, sky ----\n\n");
    out.push_str(&section(Phase::Early));
    out.push_str("// ---- the scene ----\n\n");
    out.push_str(&generated_early);
    out.push_str("// ---- runtime prelude: marching, normals, shadows, lighting ----\n\n");
    out.push_str(&section(Phase::Scene));
    out.push_str("// ---- the scene's lights and background ----\n\n");
    out.push_str(&generated_late);
    out.push_str("// ---- runtime prelude: the pixel ----\n\n");
    out.push_str(&section(Phase::Lights));
    if !code.finish.is_empty() {
        out.push_str("// ---- the scene's mirror ----\n\n");
        out.push_str(&generated_finish);
        out.push_str("// ---- runtime prelude: the finished pixel ----\n\n");
        out.push_str(&section(Phase::Finish));
    }
    Ok(out)
}

/// The WGSL uniform block, documented in docs/host-interface.md.
pub const WGSL_UNIFORMS: &str = "\
// Host interface (docs/host-interface.md): one uniform buffer, 48 bytes.
struct Uniforms {
    resolution: vec2<f32>,      // viewport size in pixels
    time: f32,                  // seconds
    view_mode: i32,             // 0 shaded, 1 step count
    camera_position: vec3<f32>, // eye
    fov_y: f32,                 // vertical field of view, radians
    camera_target: vec3<f32>,   // point looked at
    _pad: f32,
}

@group(0) @binding(0) var<uniform> u: Uniforms;
";

/// The WGSL storage buffer of the baked grids' words (crates/sdfc-codegen/src/grid.rs).
pub const WGSL_GRID_BINDING: &str = "
// The baked grids' words (docs/host-interface.md, \"Baked grids\"): bound by the host.
@group(0) @binding(2) var<storage, read> grid_data: array<u32>;
";

/// The GLSL 4.50 storage block of the baked grids' words.
pub const GLSL450_GRID_BINDING: &str = "
// The baked grids' words (docs/host-interface.md, \"Baked grids\"): bound by the host.
layout(std430, set = 0, binding = 2) readonly buffer GridData {
    uint grid_data[];
};
";

/// WGSL entry points.
pub const WGSL_ENTRIES: &str = "\
// A full-screen triangle from the vertex index: no vertex buffers.
@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(xy * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return shade_pixel(frag.xy, u.resolution, u.camera_position, u.camera_target, u.fov_y, u.view_mode);
}
";

/// The step-statistics entry point appended by [`crate::generate_with_steps`].
pub const WGSL_STEPS_ENTRY: &str = "
// Step statistics for an Rg32Float target: the primary ray's steps in red, and in green the
// steps of the shadow rays that shading the pixel traced (prelude item count_shadow_step).
@fragment
fn fs_steps(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    let steps = pixel_steps(frag.xy, u.resolution, u.camera_position, u.camera_target, u.fov_y);
    let colour = shade_pixel(frag.xy, u.resolution, u.camera_position, u.camera_target, u.fov_y, 0);
    return vec4<f32>(steps, SHADOW_STEPS_TAKEN, colour.a - 1.0, 1.0);
}
";

/// The GLSL 4.50 uniform block: the same fields and layout as WGSL's.
pub const GLSL450_UNIFORMS: &str = "\
// Host interface (docs/host-interface.md): one std140 uniform block, 48 bytes.
layout(std140, set = 0, binding = 0) uniform Uniforms {
    vec2 u_resolution;      // viewport size in pixels
    float u_time;           // seconds
    int u_view_mode;        // 0 shaded, 1 step count
    vec3 u_camera_position; // eye
    float u_fov_y;          // vertical field of view, radians
    vec3 u_camera_target;   // point looked at
};

layout(location = 0) out vec4 frag_color;
";

/// Plain uniforms for GLSL 3.30 and ES 3.00.
pub const GLSL_PLAIN_UNIFORMS: &str = "\
// Host interface (docs/host-interface.md).
uniform vec2 u_resolution;      // viewport size in pixels
uniform float u_time;           // seconds
uniform vec3 u_camera_position; // eye
uniform vec3 u_camera_target;   // point looked at
uniform float u_fov_y;          // vertical field of view, radians
uniform int u_view_mode;        // 0 shaded, 1 step count

out vec4 frag_color;
";

/// GLSL 4.50 main: Vulkan's gl_FragCoord already has a top-left origin.
pub const GLSL450_MAIN: &str = "\
void main() {
    frag_color = shade_pixel(gl_FragCoord.xy, u_resolution, u_camera_position, u_camera_target, u_fov_y, u_view_mode);
}
";

/// GLSL 3.30 / ES 3.00 main: OpenGL's gl_FragCoord has a bottom-left origin.
pub const GLSL_GL_MAIN: &str = "\
void main() {
    vec2 frag = vec2(gl_FragCoord.x, u_resolution.y - gl_FragCoord.y);
    frag_color = shade_pixel(frag, u_resolution, u_camera_position, u_camera_target, u_fov_y, u_view_mode);
}
";

/// The Shadertoy globals that stand in for the host interface.
pub const SHADERTOY_GLOBALS: &str = "\
// Shadertoy provides iResolution, iTime and iMouse; these globals carry the host interface.
vec2 u_resolution;
float u_time;
";

/// The Shadertoy entry: the scene's screenshot camera, orbited by dragging the mouse.
pub fn shadertoy_main(cam: &ShadertoyCamera) -> Result<String, print::NonFinite> {
    let v = |a: [f32; 3]| -> Result<String, print::NonFinite> {
        Ok(format!(
            "vec3({}, {}, {})",
            print::float(a[0])?,
            print::float(a[1])?,
            print::float(a[2])?
        ))
    };
    Ok(format!(
        "\
void mainImage(out vec4 fragColor, in vec2 fragCoord) {{
    u_resolution = iResolution.xy;
    u_time = iTime;
    vec3 target = {target};
    vec3 eye = {eye};
    if (iMouse.x > 0.0 || iMouse.y > 0.0) {{
        // Drag to orbit around the target; iMouse at zero keeps the screenshot camera.
        vec3 offset = eye - target;
        float radius = length(offset);
        float yaw = atan(offset.x, offset.z) - 6.2831853 * (iMouse.x / iResolution.x - 0.5);
        float pitch = clamp(asin(offset.y / radius) + 3.1415927 * (iMouse.y / iResolution.y - 0.5), -1.5, 1.5);
        eye = target + radius * vec3(cos(pitch) * sin(yaw), sin(pitch), cos(pitch) * cos(yaw));
    }}
    vec2 frag = vec2(fragCoord.x, iResolution.y - fragCoord.y);
    fragColor = shade_pixel(frag, iResolution.xy, eye, target, {fov}, 0);
}}
",
        target = v(cam.target)?,
        eye = v(cam.position)?,
        fov = print::float(cam.fov_y)?
    ))
}

/// The vertex shader for a GLSL target: a full-screen triangle from the vertex index.
pub fn glsl_vertex(target: Target) -> Option<String> {
    let (version, index) = match target {
        Target::Glsl450 => ("#version 450", "gl_VertexIndex"),
        Target::Glsl330 => ("#version 330 core", "gl_VertexID"),
        Target::Glsl300es => ("#version 300 es", "gl_VertexID"),
        Target::Wgsl | Target::Shadertoy => return None,
    };
    Some(format!(
        "{version}\n// Full-screen triangle for sdfc's fragment shader: draw 3 vertices, no attributes.\nvoid main() {{\n    vec2 xy = vec2(float(({index} << 1) & 2), float({index} & 2));\n    gl_Position = vec4(xy * 2.0 - 1.0, 0.0, 1.0);\n}}\n"
    ))
}
