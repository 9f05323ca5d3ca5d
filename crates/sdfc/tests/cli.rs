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
    for dir in ["scenes", "scenes/appendix"] {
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
    assert!(String::from_utf8_lossy(&bad.stderr).contains("<stdin>:1:1"));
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
        let glsl =
            std::fs::read_to_string(format!("{dir}/fragment_shader - Task{i}.glsl")).unwrap();
        let compiled = sdfc(
            &[
                "compile",
                &format!("scenes/task{i}.ron"),
                "--target",
                "glsl330",
            ],
            None,
        );
        assert_eq!(
            glsl.as_bytes(),
            compiled.stdout.as_slice(),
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
    for (args, needle) in [
        (vec!["--accel", "warp"], "unknown acceleration `warp`"),
        (vec!["--accel", "relax=3"], "from 1 to 2"),
        (vec!["--naive", "--accel", "clip"], "cannot be used with"),
    ] {
        let mut all = vec!["compile", "scenes/task1.ron", "--target", "wgsl"];
        all.extend(args.iter());
        let out = sdfc(&all, None);
        assert_ne!(out.status.code(), Some(0), "{args:?}");
        assert!(
            String::from_utf8_lossy(&out.stderr).contains(needle),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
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
