//! The command line as a user sees it: exit codes, stdout and stderr.

use std::process::{Command, Output, Stdio};

fn sdfc(args: &[&str], stdin: Option<&str>) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_sdfc"));
    cmd.args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .env("NO_COLOR", "1");
    cmd.stdin(if stdin.is_some() {
        Stdio::piped()
    } else {
        Stdio::null()
    })
    .stdout(Stdio::piped())
    .stderr(Stdio::piped());
    let mut child = cmd.spawn().expect("sdfc runs");
    if let Some(input) = stdin {
        use std::io::Write;
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
    }
    child.wait_with_output().unwrap()
}

/// What `sdfc compile scenes/taskN.ron --target glsl330` prints: the file `sdfc tasks` writes.
fn task_glsl(i: usize) -> Vec<u8> {
    let scene = format!("scenes/task{i}.ron");
    sdfc(&["compile", &scene, "--target", "glsl330"], None).stdout
}

fn scratch(name: &str, text: &[u8]) -> String {
    let dir = std::env::temp_dir().join(format!("sdfc-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// A broken scene fails with exit 1 and names `file:line:col` and `needle` on stderr.
fn check_error(name: &str, text: &str, line_col: &str, needle: &str) {
    let path = scratch(name, text.as_bytes());
    for args in [
        vec!["check", &path],
        vec!["compile", &path, "--target", "wgsl"],
        vec!["eval", &path, "0", "0", "0"],
    ] {
        let out = sdfc(&args, None);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
        assert!(
            err.contains(&format!("{path}:{line_col}")),
            "{args:?}: no {path}:{line_col} in\n{err}"
        );
        assert!(err.contains(needle), "{args:?}: no {needle:?} in\n{err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn check_accepts_every_committed_scene_silently() {
    let mut files = vec![];
    for dir in ["scenes", "scenes/appendix", "scenes/examples"] {
        for e in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../../").to_string() + dir)
            .unwrap()
        {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "ron") {
                files.push(format!(
                    "{dir}/{}",
                    p.file_name().unwrap().to_string_lossy()
                ));
            }
        }
    }
    let args: Vec<&str> = std::iter::once("check")
        .chain(files.iter().map(String::as_str))
        .collect();
    let out = sdfc(&args, None);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.stdout.is_empty() && out.stderr.is_empty());
}

#[test]
fn errors_name_the_file_line_and_column() {
    check_error(
        "typo.ron",
        "Scene(\n    root: Sphre(radius: 1),\n)",
        "2:11",
        "did you mean `Sphere`",
    );
    check_error(
        "neg.ron",
        "Scene(root: Sphere(radius: -1))",
        "1:28",
        "greater than 0",
    );
    check_error(
        "expr.ron",
        "Scene(root: Sphere(radius: \"1 + foo\"))",
        "1:33",
        "unknown variable `foo`",
    );
    check_error(
        "trunc.ron",
        "Scene(root: Union([Sphere(radius: 1)",
        "1:19",
        "never closed",
    );
    check_error("empty.ron", "", "1:1", "empty");
    check_error(
        "cell.ron",
        "Scene(root: Repeat(period: 4, child: Sphere(radius: 3)))",
        "1:28",
        "half the period",
    );
    check_error(
        "warp.ron",
        "Scene(root: Twist(rate: 90, child: Plane()))",
        "1:13",
        "bounded shape",
    );
    check_error(
        "taper.ron",
        "Scene(root: Taper(base: 1, rate: 2, child: Box(half_size: 1)))",
        "1:13",
        "taper factor",
    );
    check_error(
        "time.ron",
        "Scene(root: Sphere(radius: \"sin(time)\"))",
        "1:28",
        "over time",
    );
}

#[test]
fn binary_and_missing_files_are_clear_errors() {
    let bin = scratch("junk.ron", &[0xff, 0xfe, 0x00, 0x42]);
    let out = sdfc(&["check", &bin], None);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("not valid UTF-8"));
    for path in ["does/not/exist.ron", "scenes"] {
        let out = sdfc(&["compile", path, "--target", "wgsl"], None);
        assert_eq!(out.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&out.stderr).contains(path));
    }
}

#[test]
fn compile_writes_stdout_or_a_file_and_is_deterministic() {
    let a = sdfc(
        &["compile", "scenes/task2.ron", "--target", "glsl330"],
        None,
    );
    let b = sdfc(
        &["compile", "scenes/task2.ron", "--target", "glsl330"],
        None,
    );
    assert_eq!(a.status.code(), Some(0));
    assert_eq!(a.stdout, b.stdout);
    let text = String::from_utf8(a.stdout).unwrap();
    assert!(text.starts_with("#version 330 core\n"));
    assert!(text.contains("out vec4 frag_color;"));
    let path = scratch("task2.glsl", b"");
    let out = sdfc(
        &[
            "compile",
            "scenes/task2.ron",
            "--target",
            "glsl330",
            "-o",
            &path,
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
    let bad = sdfc(
        &[
            "compile",
            "scenes/task2.ron",
            "--target",
            "glsl330",
            "-o",
            "/nonexistent-dir/x.glsl",
        ],
        None,
    );
    assert_eq!(bad.status.code(), Some(1));
    assert!(!std::path::Path::new("/nonexistent-dir/x.glsl").exists());
}

#[test]
fn compile_writes_the_baked_grids_words_next_to_wgsl_and_glsl450_shaders() {
    let dir = scratch_dir("grid");
    let scene = "scenes/bench/spheres_100.ron";
    let expected = sdfc::Scene::load(format!("{REPO}/{scene}"))
        .unwrap()
        .compile("grid".parse().unwrap())
        .unwrap()
        .grid_data();
    // A header of 8 words, cell offsets, lists and 16-word records: hundreds of words.
    assert!(expected.len() > 100, "{} words", expected.len());
    let compile = |extra: &[&str]| {
        let mut args = vec!["compile", scene];
        args.extend_from_slice(extra);
        let out = sdfc(&args, None);
        let err = String::from_utf8_lossy(&out.stderr).into_owned();
        assert_eq!(out.status.code(), Some(0), "{args:?}: {err}");
        (out.stdout, err)
    };
    for target in ["wgsl", "glsl450"] {
        let shader = format!("{dir}/spheres.{target}");
        compile(&["--target", target, "--accel", "grid", "-o", &shader]);
        let bytes = std::fs::read(format!("{shader}.grid")).expect("the .grid file");
        let words: Vec<u32> = bytes
            .chunks_exact(4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        assert_eq!(bytes.len(), 4 * words.len());
        assert_eq!(words, expected, "{target}: the words are not grid_data's");
        let (stdout, _) = compile(&["--target", target, "--accel", "grid"]);
        assert_eq!(std::fs::read(&shader).unwrap(), stdout);
    }
    // On standard output there is nowhere to put them: stderr says so and how to get them.
    let (stdout, err) = compile(&["--target", "wgsl", "--accel", "grid", "-o", "-"]);
    assert!(String::from_utf8_lossy(&stdout).contains("fn fs_main"));
    assert!(
        err.contains("binding 2") && err.contains("`-o OUT` writes it to `OUT.grid`"),
        "{err}"
    );
    assert!(!std::path::Path::new("-.grid").exists());
    // No grid, another target or the vertex stage: no words to bind, no file, no note.
    for (name, extra) in [
        ("flat.wgsl", vec!["--target", "wgsl", "--accel", "clip"]),
        ("gl.glsl", vec!["--target", "glsl330", "--accel", "grid"]),
        ("toy.glsl", vec!["--target", "shadertoy", "--accel", "grid"]),
        (
            "vs.glsl",
            vec![
                "--target", "glsl450", "--accel", "grid", "--stage", "vertex",
            ],
        ),
    ] {
        let shader = format!("{dir}/{name}");
        let mut args = extra.clone();
        args.extend_from_slice(&["-o", &shader]);
        let (_, err) = compile(&args);
        assert!(std::path::Path::new(&shader).exists(), "{extra:?}");
        assert!(
            !std::path::Path::new(&format!("{shader}.grid")).exists(),
            "{extra:?} wrote grid data"
        );
        assert!(!err.contains("binding 2"), "{extra:?}: {err}");
    }
}

#[test]
fn vertex_stage_is_a_full_screen_triangle() {
    let out = sdfc(
        &[
            "compile",
            "scenes/task1.ron",
            "--target",
            "glsl330",
            "--stage",
            "vertex",
        ],
        None,
    );
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        text.starts_with("#version 330 core\n") && text.contains("gl_VertexID"),
        "{text}"
    );
    let st = sdfc(
        &[
            "compile",
            "scenes/task1.ron",
            "--target",
            "shadertoy",
            "--stage",
            "vertex",
        ],
        None,
    );
    assert_eq!(st.status.code(), Some(1));
}

#[test]
fn eval_walks_the_baked_grid_under_accel_grid() {
    // Inside the grid (the spheres' cube, side 18.6) the field is the flat union's; far
    // outside it, a bound below it.
    let points = "0 0 0\n1.453 6.917 7.592\n3 -2 5\n-8 8 -8\n60 0 0\n";
    let eval = |accel: &str| -> Vec<f32> {
        let out = sdfc(
            &["eval", "scenes/bench/spheres_100.ron", "--accel", accel],
            Some(points),
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        text.lines().map(|l| l.parse().unwrap()).collect()
    };
    let (flat, grid) = (eval("clip,tetra,shadow"), eval("clip,tetra,shadow,grid"));
    assert_eq!(flat.len(), 5);
    for (f, g) in flat.iter().zip(&grid).take(4) {
        assert!((f - g).abs() < 1e-5, "{flat:?} {grid:?}");
    }
    assert!(grid[1] < 0.0, "inside the first sphere: {grid:?}");
    assert!(
        grid[4] <= flat[4] + 1e-5 && grid[4] > 0.5 * flat[4],
        "{flat:?} {grid:?}"
    );
}

#[test]
fn eval_prints_distances_and_albedo() {
    let one = sdfc(&["eval", "scenes/task1.ron", "3", "0", "0"], None);
    assert_eq!(
        String::from_utf8(one.stdout)
            .unwrap()
            .trim()
            .parse::<f32>()
            .unwrap(),
        2.0
    );
    let many = sdfc(
        &["eval", "scenes/task1.ron"],
        Some("3 0 0\n0 0 0\n\n2 2 0\n"),
    );
    let lines: Vec<f32> = String::from_utf8(many.stdout)
        .unwrap()
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    assert!(
        (lines[0] - 2.0).abs() < 1e-6
            && (lines[1] + 1.0).abs() < 1e-6
            && (lines[2] - 2f32.sqrt()).abs() < 1e-6
    );
    // On Task 3's ground plane the albedo is the band colour; on an object, the default white.
    let albedo = sdfc(
        &["eval", "scenes/task3.ron", "--albedo", "0", "-1", "-10"],
        None,
    );
    let v: Vec<f32> = String::from_utf8(albedo.stdout)
        .unwrap()
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(v.len(), 4);
    assert!(v[0].abs() < 1e-5, "on the plane: {v:?}");
    assert!(
        (v[1] - 0.4).abs() < 1e-5 && v[2] >= 0.4 && v[3] >= 0.4,
        "{v:?}"
    );
    let bad = sdfc(&["eval", "scenes/task1.ron"], Some("1 2\n"));
    assert_eq!(bad.status.code(), Some(1));
    // The column is where the third number should have been.
    assert!(String::from_utf8_lossy(&bad.stderr).contains("<stdin>:1:4"));
}

#[test]
fn render_writes_a_png_and_reports_device_and_steps() {
    for (device, target) in [("cpu", "wgsl"), ("auto", "wgsl"), ("gpu", "glsl450")] {
        if device == "gpu"
            && std::env::var("SDFC_ALLOW_NO_GPU").is_ok_and(|v| v == "1")
            && std::env::var_os("CI").is_none()
        {
            continue;
        }
        let path = scratch(&format!("t1-{device}.png"), b"");
        std::fs::remove_file(&path).unwrap();
        let out = sdfc(
            &[
                "render",
                "scenes/task1.ron",
                "-o",
                &path,
                "--width",
                "64",
                "--height",
                "48",
                "--device",
                device,
                "--target",
                target,
            ],
            None,
        );
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{device}: {err}");
        assert!(err.contains("steps per pixel: mean"), "{err}");
        assert!(
            err.contains(if device == "cpu" {
                "CPU renderer"
            } else {
                "vulkan"
            }) || device == "auto",
            "{err}"
        );
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
    }
    let steps = scratch("steps.png", b"");
    let out = sdfc(
        &[
            "render",
            "scenes/task2.ron",
            "-o",
            &steps,
            "--width",
            "32",
            "--height",
            "24",
            "--view",
            "steps",
            "--camera",
            "top",
            "--device",
            "cpu",
        ],
        None,
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn render_rejects_bad_flags_clearly() {
    let path = scratch("never.png", b"");
    std::fs::remove_file(&path).unwrap();
    for (args, needle) in [
        (vec!["--camera", "side"], "no camera named `side`"),
        (vec!["--camera-position", "1,2"], "three finite numbers"),
        (
            vec!["--camera-position", "0,0,0", "--camera-target", "0,0,0"],
            "equals its target",
        ),
        (vec!["--fov", "200"], "between 0 and 180"),
        (vec!["--width", "0"], "not supported"),
    ] {
        let mut all = vec!["render", "scenes/task1.ron", "-o", &path, "--device", "cpu"];
        all.extend(args.iter());
        let out = sdfc(&all, None);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(needle),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            !std::path::Path::new(&path).exists(),
            "{args:?} left a file behind"
        );
    }
    let out = sdfc(
        &[
            "render",
            "scenes/task1.ron",
            "-o",
            "/nonexistent-dir/x.png",
            "--width",
            "8",
            "--height",
            "8",
            "--device",
            "cpu",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent-dir/x.png"));
}

#[test]
fn tasks_writes_six_pngs_six_glsl_files_and_the_zip() {
    let dir = std::env::temp_dir().join(format!("sdfc-tasks-{}", std::process::id()));
    let dir = dir.to_string_lossy().into_owned();
    let out = sdfc(
        &[
            "tasks", "--out", &dir, "--width", "48", "--height", "36", "--zip",
        ],
        None,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    for i in 1..=6 {
        assert!(err.contains(&format!("[{i}/6]")), "{err}");
        assert!(
            std::fs::read(format!("{dir}/Task{i}.png"))
                .unwrap()
                .starts_with(b"\x89PNG")
        );
        let glsl = std::fs::read(format!("{dir}/fragment_shader - Task{i}.glsl")).unwrap();
        assert_eq!(
            glsl,
            task_glsl(i),
            "task {i}: the GLSL file is not `sdfc compile --target glsl330`"
        );
    }
    let zip = std::fs::read(format!("{dir}/fragment_shaders.zip")).unwrap();
    assert!(zip.starts_with(b"PK\x03\x04"));
    assert_eq!(
        zip.windows(22)
            .filter(|w| w.starts_with(b"fragment_shader - Task"))
            .count(),
        12,
        "six local and six central entries"
    );
}

#[test]
fn oversized_and_huge_inputs_get_a_limit_or_a_result_never_a_crash() {
    // A file over the 16 MiB limit is refused before it is read.
    let big = scratch("big.ron", &vec![b' '; 17 << 20]);
    let out = sdfc(&["check", &big], None);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("limited to"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // A union of a million references compiles (duplicates fold to one child).
    let refs = vec!["Ref(\"s\")"; 1_000_000].join(",");
    let huge = scratch(
        "huge.ron",
        format!("Scene(defs: {{\"s\": Sphere(radius: 1)}}, root: Union([{refs}]))").as_bytes(),
    );
    let out = sdfc(&["eval", &huge, "3", "0", "0"], None);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(String::from_utf8_lossy(&out.stdout).trim(), "2");
}

#[test]
fn acceleration_flags_change_the_shader_and_bad_ones_are_clear_errors() {
    let compile = |extra: &[&str]| {
        let mut args = vec!["compile", "scenes/task4.ron", "--target", "wgsl"];
        args.extend(extra);
        let out = sdfc(&args, None);
        assert_eq!(out.status.code(), Some(0), "{extra:?}");
        String::from_utf8(out.stdout).unwrap()
    };
    let fast = compile(&[]);
    assert!(fast.contains("fn scene_span") && fast.contains("fn scene_planes"));
    let naive = compile(&["--naive"]);
    assert!(!naive.contains("scene_span") && !naive.contains("RELAX"));
    assert_eq!(naive, compile(&["--accel", "none"]));
    let bvh = compile(&["--accel", "clip,bounds"]);
    assert!(bvh.contains("fn scene_span"));
    // Every command that compiles a scene reads the flags the same way, the preview too.
    let commands: [&[&str]; 4] = [
        &["compile", "scenes/task1.ron", "--target", "wgsl"],
        &["render", "scenes/task1.ron", "-o", "-"],
        &["bench", "scenes/task1.ron"],
        &["preview", "scenes/task1.ron"],
    ];
    for (args, needle) in [
        (
            vec!["--accel", "warp"],
            "unknown acceleration `warp`; expected bounds, clip, cone, cone=F, relax, relax=F, tetra, shadow, grid, all or none",
        ),
        (vec!["--accel", "relax=3"], "from 1 to 2"),
        (vec!["--naive", "--accel", "clip"], "cannot be used with"),
    ] {
        for command in commands {
            let mut all = command.to_vec();
            all.extend(args.iter());
            let out = sdfc(&all, None);
            assert_eq!(out.status.code(), Some(1), "{all:?}");
            assert!(
                String::from_utf8_lossy(&out.stderr).contains(needle),
                "{all:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }
    let broken = scratch("broken.wgsl", b"fn fs_main( {");
    let out = sdfc(
        &[
            "bench",
            "scenes/task1.ron",
            "--shader",
            &broken,
            "--device",
            "cpu",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("needs --device gpu"));
    // On the GPU (lavapipe in CI), naga's message names the file, line and column.
    let out = sdfc(
        &[
            "bench",
            "scenes/task1.ron",
            "--shader",
            &broken,
            "--width",
            "8",
            "--height",
            "8",
            "--frames",
            "1",
        ],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("broken.wgsl:1:"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = sdfc(
        &["bench", "scenes/task1.ron", "--shader", "/nonexistent.wgsl"],
        None,
    );
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot read `/nonexistent.wgsl`"));
}

#[test]
fn bench_draws_through_the_pass_asked_for_and_says_which() {
    let bench = |pass: &str| {
        sdfc(
            &[
                "bench",
                "scenes/task2.ron",
                "--width",
                "16",
                "--height",
                "12",
                "--frames",
                "1",
                "--pass",
                pass,
            ],
            None,
        )
    };
    // lavapipe (in CI) runs compute shaders, so `auto` takes the kernel.
    for (pass, drawn) in [
        ("auto", "compute"),
        ("compute", "compute"),
        ("fragment", "fragment"),
    ] {
        let out = bench(pass);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{pass}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let json = String::from_utf8_lossy(&out.stdout);
        assert!(
            json.contains(&format!("\"pass\":\"{drawn}\"")),
            "{pass}: {json}"
        );
    }
    let out = bench("vertex");
    assert_eq!(out.status.code(), Some(1));
    assert!(
        String::from_utf8_lossy(&out.stderr)
            .contains("unknown pass `vertex`: expected `auto`, `fragment` or `compute`")
    );
}

// ---- Conveniences (issue 11): built-in tasks, -o -, formats, eval, progress, animation,
// ---- the step view's scale.

const REPO: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// `sdfc args` run in folder `dir`.
fn sdfc_in(dir: &str, args: &[&str], env: &[(&str, &str)]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sdfc"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .envs(env.iter().copied())
        .stdin(Stdio::null())
        .output()
        .expect("sdfc runs")
}

/// A fresh empty folder for one test.
fn scratch_dir(name: &str) -> String {
    let dir = std::env::temp_dir().join(format!("sdfc-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir.to_string_lossy().into_owned()
}

/// The devices render tests run on: the CPU renderer and the GPU (lavapipe in CI), which is
/// left out only where a developer without one says so, and never in CI.
fn devices() -> Vec<&'static str> {
    let no_gpu = std::env::var("SDFC_ALLOW_NO_GPU").is_ok_and(|v| v == "1")
        && std::env::var_os("CI").is_none();
    if no_gpu {
        vec!["cpu"]
    } else {
        vec!["cpu", "gpu"]
    }
}

/// Asserts that `out` exited 0, and returns its stderr.
fn ok(out: &Output, what: &str) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(0), "{what}: {err}");
    assert!(!err.contains("panicked"), "{what}: {err}");
    err
}

/// Asserts that `out` failed with exit 1 and `needle` on stderr.
fn fails_with(out: &Output, needle: &str, what: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{what}: {err}");
    assert!(err.contains(needle), "{what}: no {needle:?} in\n{err}");
    assert!(!err.contains("panicked"), "{what}: {err}");
}

/// `sdfc render SCENE -o OUT` at 64x48 on the CPU renderer, plus `extra`.
fn render(scene: &str, out: &str, extra: &[&str]) -> Output {
    render_on("cpu", scene, out, extra)
}

/// `sdfc render SCENE -o OUT` at 64x48 on `device`, plus `extra`.
fn render_on(device: &str, scene: &str, out: &str, extra: &[&str]) -> Output {
    let mut args = vec![
        "render", scene, "-o", out, "--width", "64", "--height", "48", "--device", device,
    ];
    args.extend(extra);
    sdfc(&args, None)
}

#[test]
fn tasks_run_from_any_folder_on_the_built_in_scenes() {
    let dir = scratch_dir("tasks-anywhere");
    let out = sdfc_in(
        &dir,
        &[
            "tasks", "--out", "out", "--width", "32", "--height", "24", "--device", "cpu",
        ],
        &[],
    );
    ok(&out, "tasks outside the repository");
    for i in 1..=6 {
        assert!(std::path::Path::new(&format!("{dir}/out/Task{i}.png")).exists());
        let glsl = std::fs::read(format!("{dir}/out/fragment_shader - Task{i}.glsl")).unwrap();
        assert_eq!(
            glsl,
            task_glsl(i),
            "the built-in task {i} is scenes/task{i}.ron"
        );
    }
    // `--scenes DIR` still reads the files, and names them in errors.
    let scenes = scratch_dir("tasks-scenes");
    std::fs::write(
        format!("{scenes}/task1.ron"),
        "Scene(root: Sphre(radius: 1))",
    )
    .unwrap();
    let out = sdfc_in(&dir, &["tasks", "--out", "out", "--scenes", &scenes], &[]);
    fails_with(
        &out,
        &format!("{scenes}/task1.ron:1:13"),
        "a broken --scenes folder",
    );
}

#[test]
fn dash_means_standard_output_for_compile_and_render() {
    let dir = scratch_dir("dash");
    let to_file = sdfc(&["compile", "scenes/task2.ron", "--target", "wgsl"], None);
    let dash = sdfc_in(
        REPO,
        &["compile", "scenes/task2.ron", "--target", "wgsl", "-o", "-"],
        &[],
    );
    ok(&dash, "compile -o -");
    assert_eq!(dash.stdout, to_file.stdout);
    let png = render("scenes/task1.ron", "-", &[]);
    let err = ok(&png, "render -o -");
    assert!(png.stdout.starts_with(b"\x89PNG\r\n\x1a\n"), "{err}");
    assert!(err.contains("<stdout>: 64x48"), "{err}");
    assert!(
        !std::path::Path::new(&format!("{REPO}/-")).exists(),
        "a file named `-`"
    );
    // The same picture as -o FILE.png.
    let file = format!("{dir}/t1.png");
    ok(&render("scenes/task1.ron", &file, &[]), "render -o t1.png");
    assert_eq!(std::fs::read(&file).unwrap(), png.stdout);
}

#[test]
fn render_writes_the_format_its_extension_names_or_refuses() {
    let dir = scratch_dir("formats");
    for (name, magic) in [
        ("a.png", &b"\x89PNG"[..]),
        ("a.PNG", b"\x89PNG"),
        ("a.jpg", b"\xff\xd8\xff"),
        ("a.jpeg", b"\xff\xd8\xff"),
        ("a.gif", b"GIF89a"),
    ] {
        let path = format!("{dir}/{name}");
        ok(&render("scenes/task1.ron", &path, &[]), name);
        let bytes = std::fs::read(&path).unwrap();
        assert!(bytes.starts_with(magic), "{name} holds {:?}", &bytes[..4]);
        let img = image::load_from_memory(&bytes).unwrap();
        assert_eq!((img.width(), img.height()), (64, 48), "{name}");
    }
    for name in ["a.bmp", "a.txt", "noext"] {
        let path = format!("{dir}/{name}");
        fails_with(
            &render("scenes/task1.ron", &path, &[]),
            "cannot tell which image format",
            name,
        );
        assert!(!std::path::Path::new(&path).exists(), "{name} was written");
    }
    fails_with(
        &render("scenes/task1.ron", &format!("{dir}/"), &[]),
        "is a folder",
        "a still image into a folder",
    );
}

#[test]
fn points_are_x_y_z_or_x_comma_y_comma_z_everywhere() {
    let eval = |args: &[&str], stdin: Option<&str>| {
        let mut all = vec!["eval", "scenes/task1.ron"];
        all.extend(args);
        let out = sdfc(&all, stdin);
        ok(&out, &format!("{args:?}"));
        String::from_utf8(out.stdout).unwrap()
    };
    for args in [
        &["3", "0", "0"][..],
        &["3,0,0"],
        &["3, 0, 0"],
        &["3 0 0"],
        &["3,", "0", "0"],
    ] {
        assert_eq!(eval(args, None), "2\n", "{args:?}");
    }
    assert_eq!(eval(&["-3", "0", "0"], None), "2\n");
    assert_eq!(eval(&["--", "-3,0,0"], None), "2\n");
    assert_eq!(eval(&[], Some("3 0 0\n3,0,0\n 3 , 0 ,0 \n")), "2\n2\n2\n");
    let bad = sdfc(&["eval", "scenes/task1.ron", "3,0"], None);
    fails_with(
        &bad,
        "the point `3,0`: expected three numbers",
        "two numbers",
    );
    // render's camera flags take both forms too: the same picture either way.
    let commas = render("scenes/task1.ron", "-", &["--camera-position", "4,3,5"]);
    let spaces = render("scenes/task1.ron", "-", &["--camera-position", "4 3 5"]);
    ok(&commas, "commas");
    ok(&spaces, "spaces");
    assert_eq!(commas.stdout, spaces.stdout);
    let default = render("scenes/task1.ron", "-", &[]);
    assert_ne!(commas.stdout, default.stdout, "the flag moved the camera");
}

#[test]
fn eval_streams_results_and_reports_each_bad_line_in_place() {
    let out = sdfc(
        &["eval", "scenes/task1.ron"],
        Some("3 0 0\n1 x 3\n3,0,0\n\n2, 2, 0\n1 2\n4 0 0\n"),
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let lines: Vec<f32> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    assert_eq!(
        lines,
        [2.0, 2.0, 2f32.sqrt(), 3.0],
        "the good lines' results are kept"
    );
    for needle in [
        "<stdin>:2:3: expected a finite number, found `x`",
        "<stdin>:6:4: expected three numbers",
        "2 of 6 input lines",
    ] {
        assert!(err.contains(needle), "no {needle:?} in\n{err}");
    }
}

#[test]
fn the_step_view_is_scaled_to_the_frames_maximum_or_a_given_scale() {
    let dir = scratch_dir("steps");
    for device in devices() {
        let path = format!("{dir}/steps-{device}.png");
        let steps = |extra: &[&str]| {
            let mut args = vec![
                "render",
                "scenes/task4.ron",
                "-o",
                &path,
                "--width",
                "64",
                "--height",
                "48",
                "--device",
                device,
                "--view",
                "steps",
            ];
            args.extend(extra);
            let err = ok(&sdfc(&args, None), &format!("{device} {extra:?}"));
            let grey = image::open(&path).unwrap().to_luma8();
            (err, *grey.iter().max().unwrap())
        };
        let (err, brightest) = steps(&[]);
        let max = err.split("max ").nth(1).unwrap().trim().to_string();
        assert!(
            err.contains(&format!("white is {max} steps (the frame's maximum")),
            "{device}: {err}"
        );
        assert_eq!(brightest, 255, "{device}: the slowest pixel is white");
        let (err, brightest) = steps(&["--step-scale", "100000"]);
        assert!(
            err.contains("white is 100000 steps (--step-scale)"),
            "{err}"
        );
        assert!(brightest < 5, "{device}: {brightest}");
    }
    for (args, needle) in [
        (
            &["--view", "steps", "--step-scale", "0"][..],
            "positive number of steps",
        ),
        (&["--step-scale", "8"], "add --view steps"),
    ] {
        fails_with(
            &render("scenes/task4.ron", &format!("{dir}/x.png"), args),
            needle,
            &format!("{args:?}"),
        );
    }
}

#[test]
fn slow_stages_say_so_in_plain_lines_and_quick_ones_stay_quiet() {
    let dir = scratch_dir("progress");
    let path = format!("{dir}/p.png");
    for device in devices() {
        let args = [
            "render",
            "scenes/task1.ron",
            "-o",
            &path,
            "--width",
            "16",
            "--height",
            "12",
            "--device",
            device,
        ];
        let quick = ok(&sdfc_in(REPO, &args, &[]), "quick");
        assert!(!quick.contains("..."), "{device}: {quick}");
        // SDFC_PROGRESS_AFTER_MS=0 treats every stage as slow.
        let slow = ok(
            &sdfc_in(REPO, &args, &[("SDFC_PROGRESS_AFTER_MS", "0")]),
            "slow",
        );
        let mut needles = vec![
            "sdfc: compiling the scene...\n",
            "sdfc: compiling the scene: done in ",
            "sdfc: rendering: done in ",
        ];
        needles.push(if device == "cpu" {
            "sdfc: rendering... (every step evaluates every shape"
        } else {
            "sdfc: building the GPU pipelines"
        });
        for needle in needles {
            assert!(slow.contains(needle), "{device}: no {needle:?} in\n{slow}");
        }
        assert!(
            !slow.contains('\r') && !slow.contains('\x1b'),
            "terminal codes in\n{slow:?}"
        );
    }
}

#[test]
fn animations_go_to_numbered_pngs_a_gif_or_an_apng() {
    let dir = scratch_dir("anim");
    // A torus tipping over as time runs.
    let scene = scratch(
        "tipping.ron",
        br#"Scene(root: Rotate(axis: (1, 0, 0), degrees: "time * 90", child: Torus(major: 2, minor: 0.5)))"#,
    );
    let anim_on = |device: &str, out: &str| {
        let args = ["--time-range", "0:0.5", "--fps", "8"];
        render_on(device, &scene, out, &args)
    };
    let anim = |out: &str| anim_on("cpu", out);
    for device in devices() {
        let frames = format!("{dir}/{device}-frames/");
        let err = ok(&anim_on(device, &frames), "frames");
        assert!(err.contains("frame 4/4 (time 0.375 s)"), "{err}");
        let read = |i: usize| std::fs::read(format!("{frames}frame_{i:04}.png")).unwrap();
        assert_ne!(read(0), read(3), "{device}: time moves the torus");
        assert!(!std::path::Path::new(&format!("{frames}frame_0004.png")).exists());
    }
    let gif = format!("{dir}/a.gif");
    ok(&anim(&gif), "gif");
    let decoder =
        image::codecs::gif::GifDecoder::new(std::io::Cursor::new(std::fs::read(&gif).unwrap()))
            .unwrap();
    use image::AnimationDecoder;
    assert_eq!(decoder.into_frames().count(), 4);
    let apng = format!("{dir}/a.png");
    ok(&anim(&apng), "apng");
    let bytes = std::fs::read(&apng).unwrap();
    let actl = bytes
        .windows(4)
        .position(|w| w == b"acTL")
        .expect("an APNG");
    assert_eq!(
        &bytes[actl + 4..actl + 8],
        &4u32.to_be_bytes(),
        "four frames"
    );
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("sdfc-tmp"))
        .collect();
    assert!(left.is_empty(), "temporary files left behind: {left:?}");
    // A step-view animation keeps the first frame's scale, so it does not flicker.
    let steps = ok(
        &render(
            &scene,
            &format!("{dir}/steps/"),
            &["--time-range", "0:0.25", "--fps", "8", "--view", "steps"],
        ),
        "step-view animation",
    );
    assert!(
        steps.contains("steps (the first frame's maximum"),
        "{steps}"
    );
    // A turntable without a time range: --frames views around the target.
    let turn = format!("{dir}/turn/");
    ok(
        &render("scenes/task2.ron", &turn, &["--orbit", "--frames", "3"]),
        "orbit",
    );
    let read = |i: usize| std::fs::read(format!("{turn}frame_{i:04}.png")).unwrap();
    assert_ne!(read(0), read(1), "the camera moved");
    for (out, args, needle) in [
        (
            "a.jpg",
            &["--time-range", "0:1"][..],
            "JPEG holds one picture",
        ),
        ("-", &["--orbit"], "cannot go to standard output"),
        ("b.gif", &["--time-range", "2:1"], "END must be after START"),
        ("b.gif", &["--time-range", "soon"], "expects `START:END`"),
        (
            "b.gif",
            &["--time-range", "0:1", "--fps", "0"],
            "--fps must be from 1",
        ),
        (
            "b.gif",
            &["--orbit", "--frames", "0"],
            "--frames must be from 1",
        ),
        (
            "b.gif",
            &["--time-range", "0:1", "--time", "3"],
            "cannot be used with",
        ),
        ("b.gif", &["--frames", "3"], "--orbit"),
    ] {
        let path = if out == "-" {
            out.to_string()
        } else {
            format!("{dir}/{out}")
        };
        fails_with(
            &render("scenes/task1.ron", &path, args),
            needle,
            &format!("{out} {args:?}"),
        );
        assert!(
            out == "-" || !std::path::Path::new(&path).exists(),
            "{out} was written"
        );
    }
}
