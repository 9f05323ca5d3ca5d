//! `sdfc compile --check` and `sdfc snapshot`: committed shaders checked against the compiler
//! from the command line, and generated text that is the same from any directory and path.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn sdfc_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sdfc"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("sdfc runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A fresh folder for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sdfc-snapshot-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

const BALL: &str = "Scene(root: Sphere(radius: 1))\n";
const BOX: &str = "Scene(root: Box(half_size: 1))\n";

/// A folder of scenes: `ball.ron` and `nested/box.ron`.
fn scenes(dir: &Path) -> PathBuf {
    let scenes = dir.join("scenes");
    std::fs::create_dir_all(scenes.join("nested")).unwrap();
    std::fs::write(scenes.join("ball.ron"), BALL).unwrap();
    std::fs::write(scenes.join("nested/box.ron"), BOX).unwrap();
    scenes
}

#[test]
fn compile_check_passes_silently_on_identical_output_and_diffs_otherwise() {
    let dir = scratch("check");
    std::fs::write(dir.join("ball.ron"), BALL).unwrap();
    let out = sdfc_in(&dir, &["compile", "ball.ron", "--target", "glsl330"]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    std::fs::write(dir.join("ball.glsl"), &out.stdout).unwrap();

    let same = sdfc_in(
        &dir,
        &[
            "compile",
            "ball.ron",
            "--target",
            "glsl330",
            "--check",
            "ball.glsl",
        ],
    );
    assert_eq!(same.status.code(), Some(0), "{}", text(&same.stderr));
    assert!(same.stdout.is_empty() && same.stderr.is_empty());

    std::fs::write(dir.join("ball.ron"), BALL.replace("radius: 1", "radius: 2")).unwrap();
    let changed = sdfc_in(
        &dir,
        &[
            "compile",
            "ball.ron",
            "--target",
            "glsl330",
            "--check",
            "ball.glsl",
        ],
    );
    assert_eq!(changed.status.code(), Some(1));
    let diff = text(&changed.stdout);
    assert!(
        diff.starts_with("--- ball.glsl\n+++ ball.ron --target glsl330\n@@ "),
        "{diff}"
    );
    assert!(
        diff.lines()
            .any(|l| l.starts_with('-') && !l.starts_with("---")),
        "{diff}"
    );
    assert!(
        diff.lines()
            .any(|l| l.starts_with('+') && !l.starts_with("+++")),
        "{diff}"
    );
    let err = text(&changed.stderr);
    assert!(
        err.contains("error: `ball.glsl` is not what sdfc compiles from `ball.ron`"),
        "{err}"
    );

    let missing = sdfc_in(
        &dir,
        &[
            "compile", "ball.ron", "--target", "wgsl", "--check", "no.wgsl",
        ],
    );
    assert_eq!(missing.status.code(), Some(1));
    assert!(
        text(&missing.stderr).starts_with("error: cannot read `no.wgsl`"),
        "{}",
        text(&missing.stderr)
    );
    assert!(!text(&missing.stderr).contains("panicked"));
}

#[test]
fn the_same_scene_gives_the_same_bytes_from_any_directory_and_path() {
    let dir = scratch("paths");
    std::fs::create_dir_all(dir.join("a/b")).unwrap();
    std::fs::write(dir.join("a/b/ball.ron"), BALL).unwrap();
    let absolute = dir.join("a/b/ball.ron").to_string_lossy().into_owned();
    let runs = [
        (dir.clone(), "a/b/ball.ron".to_string()),
        (dir.join("a/b"), "ball.ron".to_string()),
        (dir.join("a/b"), "./../b/ball.ron".to_string()),
        (PathBuf::from(ROOT), absolute.clone()),
    ];
    for target in ["wgsl", "glsl450", "glsl330", "glsl300es", "shadertoy"] {
        let outputs: Vec<Vec<u8>> = runs
            .iter()
            .map(|(cwd, path)| {
                let out = sdfc_in(cwd, &["compile", path, "--target", target]);
                assert!(out.status.success(), "{}", text(&out.stderr));
                out.stdout
            })
            .collect();
        assert!(
            outputs.windows(2).all(|w| w[0] == w[1]),
            "{target} differs between {runs:?}"
        );
        let shader = text(&outputs[0]);
        assert!(shader.contains("from ball.ron (\"ball\")"), "{shader}");
        assert!(
            !shader.contains(&*dir.to_string_lossy()),
            "{target} names the folder"
        );
    }
}

#[test]
fn snapshot_writes_one_file_per_scene_and_target_and_check_accepts_them() {
    let dir = scratch("write");
    let scenes = scenes(&dir);
    let out = sdfc_in(
        &dir,
        &[
            "snapshot",
            "scenes",
            "--out",
            "shaders",
            "--targets",
            "wgsl,glsl330",
        ],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let mut written: Vec<String> = [
        "ball.wgsl",
        "ball.glsl330.glsl",
        "nested/box.wgsl",
        "nested/box.glsl330.glsl",
    ]
    .into_iter()
    .filter(|f| dir.join("shaders").join(f).is_file())
    .map(String::from)
    .collect();
    written.sort();
    assert_eq!(written.len(), 4, "{written:?}");
    // Each file is exactly what `compile` prints for that scene and target.
    let compiled = sdfc_in(
        &scenes,
        &["compile", "nested/box.ron", "--target", "glsl330"],
    );
    assert_eq!(
        std::fs::read(dir.join("shaders/nested/box.glsl330.glsl")).unwrap(),
        compiled.stdout
    );

    let check = sdfc_in(
        &dir,
        &[
            "snapshot",
            "scenes",
            "--out",
            "shaders",
            "--targets",
            "wgsl,glsl330",
            "--check",
        ],
    );
    assert_eq!(check.status.code(), Some(0), "{}", text(&check.stderr));
    assert!(check.stdout.is_empty());
    assert!(
        text(&check.stderr).contains("4 files up to date"),
        "{}",
        text(&check.stderr)
    );

    // Every target by default.
    let all = sdfc_in(&dir, &["snapshot", "scenes", "--out", "all"]);
    assert!(all.status.success(), "{}", text(&all.stderr));
    for f in [
        "ball.wgsl",
        "ball.glsl450.glsl",
        "ball.glsl330.glsl",
        "ball.glsl300es.glsl",
        "ball.shadertoy.glsl",
    ] {
        assert!(dir.join("all").join(f).is_file(), "no {f}");
    }
}

#[test]
fn snapshot_check_reports_each_stale_missing_and_extra_file() {
    let dir = scratch("stale");
    let scenes = scenes(&dir);
    let args = [
        "snapshot",
        "scenes",
        "--out",
        "shaders",
        "--targets",
        "wgsl",
    ];
    assert!(sdfc_in(&dir, &args).status.success());
    // A scene edited since, a shader deleted, a scene that no longer exists.
    std::fs::write(
        scenes.join("ball.ron"),
        BALL.replace("radius: 1", "radius: 3"),
    )
    .unwrap();
    std::fs::remove_file(dir.join("shaders/nested/box.wgsl")).unwrap();
    std::fs::write(dir.join("shaders/gone.wgsl"), "// an old scene's shader\n").unwrap();
    let before: Vec<u8> = std::fs::read(dir.join("shaders/ball.wgsl")).unwrap();

    let check = sdfc_in(&dir, &[&args[..], &["--check"]].concat());
    assert_eq!(check.status.code(), Some(1));
    let err = text(&check.stderr);
    let shaders = Path::new("shaders");
    for line in [
        format!(
            "stale: {} (from {})",
            shaders.join("ball.wgsl").display(),
            Path::new("scenes/ball.ron").display()
        ),
        format!("missing: {}", shaders.join("nested/box.wgsl").display()),
        format!("extra: {}", shaders.join("gone.wgsl").display()),
        "error: 3 snapshot files are out of date".to_string(),
    ] {
        assert!(err.contains(&line), "no {line:?} in\n{err}");
    }
    let diff = text(&check.stdout);
    assert!(
        diff.contains("--- shaders/ball.wgsl\n+++ scenes/ball.ron --target wgsl\n@@"),
        "{diff}"
    );
    // --check writes nothing.
    assert_eq!(
        std::fs::read(dir.join("shaders/ball.wgsl")).unwrap(),
        before
    );
    assert!(!dir.join("shaders/nested/box.wgsl").exists());

    // Writing brings back the stale and missing files, and names the extra one.
    let write = sdfc_in(&dir, &args);
    assert!(write.status.success(), "{}", text(&write.stderr));
    assert!(
        text(&write.stderr).contains("warning: extra file"),
        "{}",
        text(&write.stderr)
    );
    std::fs::remove_file(dir.join("shaders/gone.wgsl")).unwrap();
    let again = sdfc_in(&dir, &[&args[..], &["--check"]].concat());
    assert_eq!(again.status.code(), Some(0), "{}", text(&again.stderr));
}

#[test]
fn snapshot_reports_a_broken_scene_with_its_location_and_fails() {
    let dir = scratch("broken");
    let scenes = scenes(&dir);
    std::fs::write(
        scenes.join("bad.ron"),
        "Scene(\n  root: Sphre(radius: 1),\n)\n",
    )
    .unwrap();
    for extra in [&[][..], &["--check"][..]] {
        let out = sdfc_in(
            &dir,
            &[&["snapshot", "scenes", "--out", "shaders"][..], extra].concat(),
        );
        assert_eq!(out.status.code(), Some(1));
        let err = text(&out.stderr);
        assert!(err.contains("bad.ron:2:9: unknown name `Sphre`"), "{err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    // The good scenes were still written.
    assert!(dir.join("shaders/ball.wgsl").is_file());
    let missing = sdfc_in(&dir, &["snapshot", "nowhere", "--out", "shaders"]);
    assert_eq!(missing.status.code(), Some(1));
    assert!(
        text(&missing.stderr).contains("error: cannot read `nowhere`"),
        "{}",
        text(&missing.stderr)
    );
}
