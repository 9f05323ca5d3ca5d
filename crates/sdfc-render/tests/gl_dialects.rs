//! The GLSL 3.30 core, ES 3.00 and Shadertoy shaders draw the CPU renderer's picture. Each
//! task scene's fragment shader and its full-screen-triangle vertex shader run on Mesa's
//! OpenGL (llvmpipe in CI) in a surfaceless EGL context, fed the uniforms
//! docs/host-interface.md documents (Shadertoy's own for its target); the pixels read back
//! must match the CPU image within the GPU/CPU tolerance. (WGSL and GLSL 4.50 are drawn
//! through wgpu in gpu_vs_cpu.rs.)

mod common;

use sdfc_codegen::{Stage, Target};
use sdfc_render::compare::compare;
use sdfc_render::{View, cpu};

use host::{Api, Gl};

/// What a machine without Mesa's EGL and OpenGL drivers is missing.
const INSTALL: &str =
    "needs Mesa's EGL and OpenGL (install libegl1 libgl1-mesa-dri libgles2 libegl-mesa0)";

/// Opens `api`, or `None` where the missing-device rule allows skipping.
fn open(api: Api) -> Option<Gl> {
    match Gl::new(api) {
        Ok(gl) => Some(gl),
        Err(e) => {
            common::skip_without(&e, &format!("the {api:?} rendering test"), INSTALL);
            None
        }
    }
}

/// Renders every task scene's `api` shaders, shaded and in the step view, and checks each
/// picture against the CPU renderer's.
fn check(api: Api) {
    let Some(gl) = open(api) else { return };
    for i in 1..=6 {
        let scene = format!("scenes/task{i}.ron");
        let p = common::program(&scene);
        let source = |stage| sdfc_codegen::generate(&p, api.target(), stage).unwrap();
        let program = gl
            .program(&source(Stage::Vertex), &source(Stage::Fragment))
            .unwrap_or_else(|e| panic!("{scene} {api:?}: {e}"));
        for view in [View::Shaded, View::Steps] {
            let req = common::request(&p, 96, 72, 0.4, view);
            let image = gl.draw(&program, &req);
            let reference = cpu::render(&p, &req);
            let d = compare(&image, &reference.rgba);
            assert!(d.within_tolerance(), "{scene} {view:?} {api:?}: {d:?}");
        }
    }
}

/// What Shadertoy wraps a shader in (WebGL2): its inputs before `mainImage`, and a `main`
/// that calls it for each pixel after.
const SHADERTOY_BEFORE: &str = "#version 300 es
precision highp float;
precision highp int;
uniform vec3 iResolution;
uniform float iTime;
uniform vec4 iMouse;
out vec4 shadertoy_colour;
";
const SHADERTOY_AFTER: &str = "
void main() {
    mainImage(shadertoy_colour, gl_FragCoord.xy);
}
";

#[test]
fn shadertoy_renders_the_cpu_picture_as_shadertoy_runs_it() {
    let Some(gl) = open(Api::Gles3) else { return };
    for i in 1..=6 {
        let scene = format!("scenes/task{i}.ron");
        let p = common::program(&scene);
        let image = sdfc_codegen::generate(&p, Target::Shadertoy, Stage::Fragment).unwrap();
        let vertex = sdfc_codegen::generate(&p, Target::Glsl300es, Stage::Vertex).unwrap();
        let program = gl
            .program(
                &vertex,
                &format!("{SHADERTOY_BEFORE}{image}{SHADERTOY_AFTER}"),
            )
            .unwrap_or_else(|e| panic!("{scene} Shadertoy: {e}"));
        // Its camera is the scene's screenshot camera while the mouse is up (iMouse zero).
        let req = common::request(&p, 96, 72, 0.4, View::Shaded);
        let d = compare(&gl.draw(&program, &req), &cpu::render(&p, &req).rgba);
        assert!(d.within_tolerance(), "{scene} Shadertoy: {d:?}");
    }
}

#[test]
fn glsl330_renders_the_cpu_picture_on_desktop_gl() {
    check(Api::Gl33);
}

#[test]
fn glsl300es_renders_the_cpu_picture_on_gles() {
    check(Api::Gles3);
}

/// A headless OpenGL host: EGL without a window system, one framebuffer per draw.
mod host {
    use glow::HasContext;
    use khronos_egl as egl;
    use sdfc_codegen::Target;
    use sdfc_render::Request;

    /// `EGL_PLATFORM_SURFACELESS_MESA`: a display without a window system.
    const PLATFORM_SURFACELESS: egl::Enum = 0x31DD;

    /// Which OpenGL the context speaks.
    #[derive(Debug, Clone, Copy)]
    pub enum Api {
        /// Desktop OpenGL 3.3 core, for GLSL 3.30.
        Gl33,
        /// OpenGL ES 3.0, for GLSL ES 3.00.
        Gles3,
    }

    impl Api {
        /// The target whose shaders this API runs.
        pub fn target(self) -> Target {
            match self {
                Api::Gl33 => Target::Glsl330,
                Api::Gles3 => Target::Glsl300es,
            }
        }
    }

    /// A current EGL context and its GL functions.
    pub struct Gl {
        egl: egl::DynamicInstance<egl::EGL1_5>,
        display: egl::Display,
        context: egl::Context,
        gl: glow::Context,
    }

    impl Gl {
        /// Loads libEGL, opens Mesa's surfaceless display and makes an `api` context current
        /// on this thread.
        pub fn new(api: Api) -> Result<Gl, String> {
            // SAFETY: loading libEGL runs its initialisers, which the system library keeps
            // sound; the instance owns the library for as long as it is used.
            let egl = unsafe { egl::DynamicInstance::<egl::EGL1_5>::load_required() }
                .map_err(|e| format!("cannot load libEGL 1.5: {e}"))?;
            // SAFETY: the surfaceless platform takes no native display.
            let display = unsafe {
                egl.get_platform_display(
                    PLATFORM_SURFACELESS,
                    egl::DEFAULT_DISPLAY,
                    &[egl::ATTRIB_NONE],
                )
            }
            .map_err(|e| {
                format!("no surfaceless EGL display (EGL_MESA_platform_surfaceless): {e}")
            })?;
            egl.initialize(display)
                .map_err(|e| format!("eglInitialize: {e}"))?;
            let (renderable, bind, version) = match api {
                Api::Gl33 => (
                    egl::OPENGL_BIT,
                    egl::OPENGL_API,
                    vec![
                        egl::CONTEXT_MAJOR_VERSION,
                        3,
                        egl::CONTEXT_MINOR_VERSION,
                        3,
                        egl::CONTEXT_OPENGL_PROFILE_MASK,
                        egl::CONTEXT_OPENGL_CORE_PROFILE_BIT,
                        egl::NONE,
                    ],
                ),
                Api::Gles3 => (
                    egl::OPENGL_ES3_BIT,
                    egl::OPENGL_ES_API,
                    vec![
                        egl::CONTEXT_MAJOR_VERSION,
                        3,
                        egl::CONTEXT_MINOR_VERSION,
                        0,
                        egl::NONE,
                    ],
                ),
            };
            egl.bind_api(bind)
                .map_err(|e| format!("eglBindAPI({api:?}): {e}"))?;
            let config = egl
                .choose_first_config(
                    display,
                    &[
                        egl::SURFACE_TYPE,
                        egl::PBUFFER_BIT,
                        egl::RENDERABLE_TYPE,
                        renderable,
                        egl::RED_SIZE,
                        8,
                        egl::GREEN_SIZE,
                        8,
                        egl::BLUE_SIZE,
                        8,
                        egl::ALPHA_SIZE,
                        8,
                        egl::NONE,
                    ],
                )
                .map_err(|e| format!("eglChooseConfig: {e}"))?
                .ok_or_else(|| format!("no EGL config renders {api:?}"))?;
            let context = egl
                .create_context(display, config, None, &version)
                .map_err(|e| format!("no {api:?} context: {e}"))?;
            // Surfaceless (EGL_KHR_surfaceless_context): every draw goes to a framebuffer
            // object.
            egl.make_current(display, None, None, Some(context))
                .map_err(|e| format!("eglMakeCurrent: {e}"))?;
            // SAFETY: the context is current on this thread, and the pointers are the
            // driver's entry points for it.
            let gl = unsafe {
                glow::Context::from_loader_function(|name| {
                    egl.get_proc_address(name)
                        .map_or(std::ptr::null(), |f| f as *const _)
                })
            };
            Ok(Gl {
                egl,
                display,
                context,
                gl,
            })
        }

        /// Compiles and links a vertex and a fragment shader; the error carries the driver's
        /// log.
        pub fn program(&self, vertex: &str, fragment: &str) -> Result<glow::Program, String> {
            let gl = &self.gl;
            // SAFETY: plain GL calls on the current context with objects it created.
            unsafe {
                let program = gl.create_program()?;
                let mut shaders = vec![];
                for (kind, source) in [
                    (glow::VERTEX_SHADER, vertex),
                    (glow::FRAGMENT_SHADER, fragment),
                ] {
                    let shader = gl.create_shader(kind)?;
                    gl.shader_source(shader, source);
                    gl.compile_shader(shader);
                    if !gl.get_shader_compile_status(shader) {
                        return Err(format!(
                            "the driver rejects the shader:\n{}",
                            gl.get_shader_info_log(shader)
                        ));
                    }
                    gl.attach_shader(program, shader);
                    shaders.push(shader);
                }
                gl.link_program(program);
                for s in shaders {
                    gl.detach_shader(program, s);
                    gl.delete_shader(s);
                }
                if !gl.get_program_link_status(program) {
                    return Err(format!(
                        "the program does not link:\n{}",
                        gl.get_program_info_log(program)
                    ));
                }
                Ok(program)
            }
        }

        /// Draws the full-screen triangle with `program` and the host interface's uniforms
        /// for `req`, and reads the picture back as RGBA8 rows from the top.
        pub fn draw(&self, program: &glow::Program, req: &Request) -> Vec<u8> {
            let gl = &self.gl;
            let (w, h) = (req.width as i32, req.height as i32);
            let mut pixels = vec![0u8; (w * h * 4) as usize];
            // SAFETY: plain GL calls on the current context; the read fills `pixels`,
            // which holds exactly w * h RGBA8 pixels (pack alignment 4 divides every row).
            unsafe {
                let fbo = gl.create_framebuffer().unwrap();
                let colour = gl.create_renderbuffer().unwrap();
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(colour));
                gl.renderbuffer_storage(glow::RENDERBUFFER, glow::RGBA8, w, h);
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
                gl.framebuffer_renderbuffer(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::RENDERBUFFER,
                    Some(colour),
                );
                assert_eq!(
                    gl.check_framebuffer_status(glow::FRAMEBUFFER),
                    glow::FRAMEBUFFER_COMPLETE
                );
                // Core profiles draw only with a vertex array bound, even an empty one.
                let vao = gl.create_vertex_array().unwrap();
                gl.bind_vertex_array(Some(vao));
                gl.viewport(0, 0, w, h);
                gl.use_program(Some(*program));
                let at = |name: &str| gl.get_uniform_location(*program, name);
                let c = &req.camera;
                gl.uniform_2_f32(at("u_resolution").as_ref(), w as f32, h as f32);
                gl.uniform_1_f32(at("u_time").as_ref(), req.time);
                gl.uniform_3_f32_slice(at("u_camera_position").as_ref(), &c.position);
                gl.uniform_3_f32_slice(at("u_camera_target").as_ref(), &c.target);
                gl.uniform_1_f32(at("u_fov_y").as_ref(), c.fov_y);
                gl.uniform_1_i32(at("u_view_mode").as_ref(), req.view.mode());
                // Shadertoy's inputs, for its target (no location, no effect, elsewhere).
                gl.uniform_3_f32(at("iResolution").as_ref(), w as f32, h as f32, 1.0);
                gl.uniform_1_f32(at("iTime").as_ref(), req.time);
                gl.uniform_4_f32(at("iMouse").as_ref(), 0.0, 0.0, 0.0, 0.0);
                gl.draw_arrays(glow::TRIANGLES, 0, 3);
                gl.read_pixels(
                    0,
                    0,
                    w,
                    h,
                    glow::RGBA,
                    glow::UNSIGNED_BYTE,
                    glow::PixelPackData::Slice(Some(&mut pixels)),
                );
                assert_eq!(gl.get_error(), glow::NO_ERROR, "a GL call failed");
                gl.delete_vertex_array(vao);
                gl.delete_framebuffer(fbo);
                gl.delete_renderbuffer(colour);
            }
            // GL reads rows from the bottom up.
            let row = (w * 4) as usize;
            pixels.chunks(row).rev().flatten().copied().collect()
        }
    }

    impl Drop for Gl {
        fn drop(&mut self) {
            let _ = self.egl.make_current(self.display, None, None, None);
            let _ = self.egl.destroy_context(self.display, self.context);
            let _ = self.egl.terminate(self.display);
        }
    }
}
