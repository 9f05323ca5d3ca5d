//! sdfc as a user's build dependency: a copy of examples/user-project, outside this workspace,
//! depends on the `sdfc` library by path, compiles its scene in build.rs and passes an
//! `insta` snapshot of the shader; after an edit to the scene, the snapshot catches it.

use std::path::{Path, PathBuf};
use std::process::Command;

const CRATE: &str = env!("CARGO_MANIFEST_DIR");

/// Copies the example project's files (not a `target/` someone built there) into `to`.
fn copy_project(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for entry in std::fs::read_dir(from).unwrap() {
        let entry = entry.unwrap();
        let name = entry.file_name();
        if name == "target" || name == "Cargo.lock" {
            continue;
        }
        if entry.file_type().unwrap().is_dir() {
            copy_project(&entry.path(), &to.join(&name));
        } else {
            std::fs::copy(entry.path(), to.join(&name)).unwrap();
        }
    }
}

/// `cargo test` in the project, offline: the workspace's lock file pins the versions already
/// downloaded, and a target folder of its own under this workspace's target keeps reruns
/// incremental. Without sdfc's default features it builds only the compiler, not wgpu.
fn cargo_test(project: &Path) -> std::process::Output {
    let target = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("user-project-target");
    Command::new(env!("CARGO"))
        .args(["test", "--offline", "--quiet"])
        .current_dir(project)
        .env("CARGO_TARGET_DIR", &target)
        // A mismatch must fail, never be accepted or leave a .snap.new behind.
        .env("INSTA_UPDATE", "no")
        .env("INSTA_FORCE_PASS", "0")
        .env_remove("CARGO_BUILD_TARGET_DIR")
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .output()
        .expect("cargo runs")
}

#[test]
fn a_users_build_script_compiles_a_scene_and_insta_checks_the_shader() {
    let project = std::env::temp_dir().join(format!("sdfc-user-project-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&project);
    copy_project(&Path::new(CRATE).join("examples/user-project"), &project);
    let manifest = project.join("Cargo.toml");
    let text = std::fs::read_to_string(&manifest).unwrap();
    let by_path = format!("path = {:?}", CRATE);
    std::fs::write(&manifest, text.replace("path = \"../..\"", &by_path)).unwrap();
    std::fs::copy(
        Path::new(CRATE).join("../../Cargo.lock"),
        project.join("Cargo.lock"),
    )
    .unwrap();

    // The reviewed snapshot: what the library compiles from the same scene.
    let scene = project.join("scenes/ball.ron");
    let wgsl = sdfc::Scene::load(&scene)
        .and_then(|s| s.shader(&sdfc::Options::new(sdfc::Target::Wgsl)))
        .unwrap();
    let snapshots = project.join("tests/snapshots");
    std::fs::create_dir_all(&snapshots).unwrap();
    std::fs::write(
        snapshots.join("shaders__ball_wgsl.snap"),
        format!("---\nsource: tests/shaders.rs\nexpression: user_shaders::BALL_WGSL\n---\n{wgsl}"),
    )
    .unwrap();

    let out = cargo_test(&project);
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(out.status.success(), "the user's cargo test failed:\n{log}");

    // A larger ball is a different shader: build.rs reruns and the snapshot fails.
    let text = std::fs::read_to_string(&scene).unwrap();
    std::fs::write(&scene, text.replace("radius: 1", "radius: 2")).unwrap();
    let out = cargo_test(&project);
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        !out.status.success(),
        "a changed scene passed the snapshot:\n{log}"
    );
    assert!(
        log.contains("ball_wgsl"),
        "the failure names the snapshot:\n{log}"
    );

    // A broken scene fails the user's build with the scene's file:line:column.
    std::fs::write(&scene, "Scene(root: Sphre(radius: 1))").unwrap();
    let out = cargo_test(&project);
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        log.contains("scenes/ball.ron:1:13: unknown name `Sphre`"),
        "{log}"
    );
    let _ = std::fs::remove_dir_all(&project);
}
