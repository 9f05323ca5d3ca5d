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
