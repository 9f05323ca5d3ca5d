//! What each subcommand does.

use std::io::{BufRead, Write};

use glam::Vec3;
use sdfc_ir::eval::Frame;

use sdfc_render::gpu::ShaderPath;
use sdfc_render::{Request, View};

use crate::cli::{Cli, Command};
use crate::diagnostics::Failure;
use crate::output;
use crate::progress;
use crate::render;

/// Loads and lowers a scene file with the default accelerations.
pub fn compile_file(path: &str) -> Result<sdfc_ir::Program, Failure> {
    compile_with(path, sdfc_ir::Accel::default())
}

/// Says on stderr, where `program` has baked grids and `target` has no storage buffers
/// (GLSL 3.30, ES 3.00, Shadertoy), that its shader evaluates those unions flat: the same
/// picture, but its code grows with the instances.
fn flat_for_target(program: &sdfc_ir::Program, target: sdfc::Target) {
    if !program.grids.is_empty() && !target.reads_grids() {
        let instances: usize = program.grids.iter().map(|(_, g)| g.children.len()).sum();
        eprintln!(
            "sdfc: note: {} has no storage buffers, so this shader evaluates the {instances}              baked-grid instances as a flat union (its code grows with them); `--target wgsl`              and `glsl450` walk the grid",
            target.name()
        );
    }
}

/// Where `sdfc compile -o OUT` writes the baked grids' words: `OUT.grid`.
fn grid_path(output: &str) -> String {
    format!("{output}.grid")
}

/// Writes the baked grids' words (raw little-endian `u32`s, docs/host-interface.md) next to
/// a WGSL or GLSL 4.50 fragment shader written to `output`, since those shaders read them at
/// binding 2; for standard output, says on stderr how to get them. The other targets (and
/// the vertex stage) evaluate the union flat and read no words.
fn write_grid(
    compiled: &sdfc::Compiled,
    options: &sdfc::Options,
    output: Option<&str>,
) -> Result<(), Failure> {
    let reads_grid = options.stage == sdfc::Stage::Fragment && options.target.reads_grids();
    if !reads_grid {
        return Ok(());
    }
    let words = compiled.grid_data();
    if words.is_empty() {
        return Ok(());
    }
    match output {
        Some(path) if !output::is_stdout(output) => {
            let bytes: Vec<u8> = words.iter().flat_map(|w| w.to_le_bytes()).collect();
            output::write_bytes(Some(&grid_path(path)), &bytes)
        }
        _ => {
            eprintln!(
                "sdfc: note: the shader reads the baked grids' data ({} words) from a storage \
                 buffer at binding 2, which was not written: `-o OUT` writes it to `OUT.grid` \
                 (docs/host-interface.md, \"Baked grids\")",
                words.len()
            );
            Ok(())
        }
    }
}

/// Loads and lowers a scene file with the accelerations `accel`.
pub fn compile_with(path: &str, accel: sdfc_ir::Accel) -> Result<sdfc_ir::Program, Failure> {
    Ok(sdfc::Scene::load(path)?.compile(accel)?.into_program())
}

/// `--time` as given, refused unless it is a finite number of seconds.
pub fn finite_time(time: f32) -> Result<f32, Failure> {
    if time.is_finite() {
        Ok(time)
    } else {
        Err(Failure::Plain(format!(
            "--time must be a finite number, found {time}"
        )))
    }
}

/// Runs one command line.
pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Command::Check { files } => {
            // Report every broken file, fail at the end.
            let mut broken = 0;
            let mut last = None;
            for f in &files {
                if let Err(e) = compile_file(f) {
                    broken += 1;
                    if let Some(previous) = last.replace(e) {
                        previous.report();
                    }
                }
            }
            match last {
                None => Ok(()),
                Some(e) if files.len() == 1 => Err(e),
                Some(e) => {
                    e.report();
                    Err(Failure::Plain(format!("{broken} of {} scene files have errors", files.len())))
                }
            }
        }
        Command::Compile {
            file,
            target,
            stage,
            output,
            check,
            accel,
        } => {
            let accel = accel.get();
            let options = sdfc::Options::new(target.into())
                .stage(stage.into())
                .accel(accel);
            if options.target == sdfc::Target::Shadertoy && options.stage == sdfc::Stage::Vertex {
                return Err(Failure::Plain(
                    "Shadertoy has no vertex stage: compile the fragment shader and paste it alone"
                        .into(),
                ));
            }
            let compiled = sdfc::Scene::load(&file)?.compile(options.accel)?;
            if options.stage == sdfc::Stage::Fragment {
                flat_for_target(compiled.program(), options.target);
            }
            let text = compiled.shader(options.target, options.stage)?;
            match check {
                Some(expected) => crate::snapshot::check_one(&expected, &text, &file, options.target),
                None => {
                    // The words first: a shader on disk is never newer than its grid data.
                    write_grid(&compiled, &options, output.as_deref())?;
                    output::write(output.as_deref(), &text)
                }
            }
        }
        Command::Snapshot {
            dir,
            out,
            targets,
            check,
            accel,
        } => {
            let accel = accel.get();
            let mut chosen: Vec<sdfc::Target> = vec![];
            for t in targets.into_iter().map(sdfc::Target::from) {
                // `--targets wgsl,wgsl` asks for one file, not two reports of it.
                if !chosen.contains(&t) {
                    chosen.push(t);
                }
            }
            let targets = if chosen.is_empty() {
                sdfc::Target::ALL.to_vec()
            } else {
                chosen
            };
            crate::snapshot::run(&dir, &out, &targets, check, accel)
        }
        Command::Eval {
            file,
            time,
            albedo,
            point,
            accel,
        } => {
            let time = finite_time(time)?;
            let program = compile_with(&file, accel.get())?;
            let frame = Frame::new(&program, time);
            let line = |p: Vec3| {
                let s = frame.sample(p);
                let d = frame.distance(p);
                if albedo {
                    format!(
                        "{} {} {} {}",
                        d, s.surface.albedo.x, s.surface.albedo.y, s.surface.albedo.z
                    )
                } else {
                    format!("{d}")
                }
            };
            if !point.is_empty() {
                let text = point.join(" ");
                let p = crate::point::parse(&text).map_err(|(_, why)| {
                    Failure::Plain(format!("the point `{text}`: {why}"))
                })?;
                return output::write(None, &format!("{}\n", line(Vec3::from(p))));
            }
            // Each result is printed as soon as it is computed, so a bad line costs only its
            // own result, and a pipe sees results as they come.
            let mut out = std::io::stdout().lock();
            let (mut bad, mut points) = (0usize, 0usize);
            for (i, l) in std::io::stdin().lock().lines().enumerate() {
                let l =
                    l.map_err(|e| Failure::Plain(format!("cannot read standard input: {e}")))?;
                if l.trim().is_empty() {
                    continue;
                }
                points += 1;
                match crate::point::parse(&l) {
                    Ok(p) => writeln!(out, "{}", line(Vec3::from(p)))
                        .and_then(|_| out.flush())
                        .map_err(|e| {
                            Failure::Plain(format!("cannot write to standard output: {e}"))
                        })?,
                    Err((col, why)) => {
                        bad += 1;
                        Failure::Plain(format!("<stdin>:{}:{col}: {why}", i + 1)).report();
                    }
                }
            }
            if bad > 0 {
                return Err(Failure::Plain(format!(
                    "{bad} of {points} input lines are not points `x y z` and have no result"
                )));
            }
            Ok(())
        }
        Command::Render {
            file,
            output,
            width,
            height,
            camera,
            camera_position,
            camera_target,
            fov,
            time,
            view,
            step_scale,
            time_range,
            fps,
            orbit,
            frames,
            device,
            target,
            accel,
        } => {
            let time = finite_time(time)?;
            if let Some(s) = step_scale {
                if !(s.is_finite() && s > 0.0) {
                    return Err(Failure::Plain(format!(
                        "--step-scale must be a positive number of steps, found {s}"
                    )));
                }
                if !matches!(view, crate::cli::ViewArg::Steps) {
                    return Err(Failure::Plain(
                        "--step-scale sets the step view's white; add --view steps".into(),
                    ));
                }
            }
            // Everything the flags can get wrong is checked before the (possibly slow) render.
            let times = render::times(time, time_range.as_deref(), fps, orbit, frames)?;
            let dest = crate::images::destination(&output, times.is_some())?;
            let accel = accel.get();
            let program =
                progress::stage("compiling the scene", None, || compile_with(&file, accel))?;
            let cam = render::camera(
                &program,
                camera.as_deref(),
                camera_position.as_deref(),
                camera_target.as_deref(),
                fov,
            )?;
            let dev = render::Device::open(device)?;
            let prepared = dev.prepare(&program, render::shader(target))?;
            let view = render::view(view);
            let shown = if output == "-" { "<stdout>" } else { output.as_str() };
            let Some(times) = times else {
                let req = Request {
                    width,
                    height,
                    camera: cam,
                    time,
                    view,
                };
                let (img, scale) =
                    progress::stage("rendering", prepared.why_slow(), || {
                        prepared.frame(&req, step_scale)
                    })?;
                crate::images::write_still(&dest, &img)?;
                if let Some(s) = scale {
                    render::report_step_scale(s, step_scale.is_some(), "the frame's maximum");
                }
                eprintln!("{}", render::summary(shown, &img));
                return Ok(());
            };
            let counter = progress::Frames::new(times.len());
            let mut scale = step_scale;
            let mut anim =
                crate::images::Animation::create(&dest, times.len(), (width, height), fps)?;
            let mut summary = render::Totals::default();
            for (k, &t) in times.iter().enumerate() {
                let req = Request {
                    width,
                    height,
                    camera: if orbit {
                        render::orbit(cam, k, times.len())
                    } else {
                        cam
                    },
                    time: t,
                    view,
                };
                // Every frame of a step view shares the first frame's scale, so the
                // animation does not flicker.
                let (img, used) = prepared.frame(&req, scale)?;
                scale = scale.or(used);
                counter.done(k, t);
                anim.push(&img, fps)?;
                summary.add(&img);
            }
            let what = anim.finish()?;
            if let Some(s) = scale {
                render::report_step_scale(s, step_scale.is_some(), "the first frame's maximum");
            }
            eprintln!("{}", summary.line(&what, fps));
            Ok(())
        }
        Command::Bench { files, width, height, frames, device, accel, shader, time, pass } => {
            let time = finite_time(time)?;
            let accel = accel.get();
            let shader = match &shader {
                Some(path) => Some(crate::bench::HandWritten::read(path)?),
                None => None,
            };
            for file in &files {
                let program = compile_with(file, accel)?;
                let req = Request { width, height, camera: program.cameras[program.screenshot_camera].1, time, view: View::Shaded };
                let m = crate::bench::measure(file, &program, shader.as_ref(), &req, frames, (device, pass))?;
                output::write(None, &format!("{}\n", m.json()))?;
            }
            Ok(())
        }
        #[cfg(feature = "preview")]
        Command::Preview { file, width, height, accel } => crate::preview::run(&file, width, height, accel.get()),
        #[cfg(not(feature = "preview"))]
        Command::Preview { .. } => Err(Failure::Plain("this sdfc was built without the `preview` feature; rebuild with default features, or use `sdfc render`".into())),
        Command::Mesh(args) => crate::mesh::run(args),
        Command::Tasks {
            out,
            scenes,
            width,
            height,
            device,
            zip,
        } => {
            std::fs::create_dir_all(&out)
                .map_err(|e| Failure::Plain(format!("cannot create `{out}`: {e}")))?;
            let dev = render::Device::open(device)?;
            let mut glsl_files = vec![];
            for i in 1..=6 {
                let program = match &scenes {
                    Some(dir) => compile_file(&format!("{dir}/task{i}.ron"))?,
                    None => {
                        let (path, text) = crate::scenes::TASKS[i - 1];
                        crate::scenes::compile(path, text)?
                    }
                };
                let glsl = sdfc_codegen::generate(
                    &program,
                    sdfc_codegen::Target::Glsl330,
                    sdfc_codegen::Stage::Fragment,
                )
                .map_err(|e| Failure::Plain(e.to_string()))?;
                let glsl_name = format!("fragment_shader - Task{i}.glsl");
                output::write(Some(&format!("{out}/{glsl_name}")), &glsl)?;
                let cam = program.cameras[program.screenshot_camera].1;
                let req = Request {
                    width,
                    height,
                    camera: cam,
                    time: 0.0,
                    view: View::Shaded,
                };
                let img = dev.render(&program, &req, ShaderPath::Wgsl)?;
                let png = format!("{out}/Task{i}.png");
                sdfc_render::png::write(&img, &png).map_err(|e| Failure::Plain(e.to_string()))?;
                eprintln!("[{i}/6] {}", render::summary(&png, &img));
                glsl_files.push((glsl_name, glsl.into_bytes()));
            }
            if zip {
                let path = format!("{out}/fragment_shaders.zip");
                let bytes = crate::zip::archive(&glsl_files);
                std::fs::write(&path, bytes)
                    .map_err(|e| Failure::Plain(format!("cannot write `{path}`: {e}")))?;
                eprintln!("wrote {path}");
            }
            Ok(())
        }
    }
}
