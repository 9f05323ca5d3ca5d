//! `sdfc preview`: the window compiles its scene at start and after every save through the
//! same load → compile → generate sequence, acceleration options and diagnostics as every
//! other command.

use std::sync::Arc;

use sdfc::{Accel, Stage, Target};
use sdfc_preview::scene::{self, Compiled, Presets};

use crate::diagnostics::Failure;

/// Opens the preview window on `file`, with shaders compiled with `accel`.
pub fn run(file: &str, width: u32, height: u32, accel: Accel) -> Result<(), Failure> {
    let compile: scene::Compiler = Arc::new(move |path: &str| compile(path, accel));
    sdfc_preview::run(file, width, height, compile).map_err(|e| Failure::Plain(e.to_string()))
}

/// Reads, checks, lowers and generates the scene at `path` for the window.
fn compile(path: &str, accel: Accel) -> Result<Compiled, scene::Failure> {
    // A missing or unreadable file is often an editor's save in progress: no text, so the
    // next event for the name retries.
    let scene = sdfc::Scene::load(path).map_err(|e| failure(e, None))?;
    let source = scene.source().to_string();
    let made = scene.compile(accel).and_then(|compiled| {
        let wgsl = compiled.shader(Target::Wgsl, Stage::Fragment)?;
        Ok((compiled, wgsl))
    });
    let (compiled, wgsl) = made.map_err(|e| failure(e, Some(&source)))?;
    Ok(Compiled {
        name: compiled.name().to_string(),
        wgsl,
        grid: compiled.grid_data(),
        presets: Presets::new(compiled.default_camera(), |name| compiled.camera(name)),
        source,
    })
}

/// `e` as the window reports it: the text every command prints, and its first line.
fn failure(e: sdfc::Error, source: Option<&str>) -> scene::Failure {
    let source = e
        .diagnostics()
        .map(|d| d.source())
        .or(source)
        .map(str::to_string);
    let f = Failure::from(e);
    scene::Failure {
        report: f.render(),
        summary: f.summary(),
        source,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &std::path::Path, name: &str, text: &[u8]) -> String {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    }

    #[test]
    fn a_good_scene_gives_wgsl_and_presets() {
        let dir = tempfile::tempdir().unwrap();
        let text = "Scene(name: \"cube\", root: Box(half_size: 1))";
        let p = write(dir.path(), "cube.ron", text.as_bytes());
        let c = compile(&p, Accel::default()).unwrap();
        assert_eq!(c.name, "cube");
        assert_eq!(c.source, text);
        assert!(c.wgsl.contains("fn fs_main"));
        // The front preset sits on +Z, the top one on +Y.
        assert!(c.presets.front.position[2] > 0.0);
        assert!(c.presets.top.position[1] > 0.0);
    }

    #[test]
    fn the_accelerations_reach_the_shader() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(dir.path(), "ball.ron", b"Scene(root: Sphere(radius: 1))");
        let wgsl = |list: &str| compile(&p, list.parse().unwrap()).unwrap().wgsl;
        assert!(wgsl("clip").contains("fn scene_span"));
        assert!(!wgsl("none").contains("fn scene_span"));
    }

    #[test]
    fn a_typo_names_line_and_column() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "bad.ron",
            b"Scene(\n    root: Sphre(radius: 1),\n)\n",
        );
        let f = compile(&p, Accel::default()).unwrap_err();
        assert!(f.report.contains(&format!("{p}:2:11:")), "{}", f.report);
        assert!(f.summary.starts_with("2:11: "), "{}", f.summary);
        assert!(f.source.is_some());
    }

    #[test]
    fn missing_and_empty_files_are_failures_not_panics() {
        let dir = tempfile::tempdir().unwrap();
        let missing = dir.path().join("gone.ron");
        let f = compile(&missing.to_string_lossy(), Accel::default()).unwrap_err();
        assert!(f.report.starts_with("error: cannot read"), "{}", f.report);
        assert!(f.source.is_none());
        let empty = write(dir.path(), "empty.ron", b"");
        let f = compile(&empty, Accel::default()).unwrap_err();
        assert!(f.report.starts_with("error: "), "{}", f.report);
        let binary = write(dir.path(), "bin.ron", &[0xff, 0xfe, 0x00]);
        assert!(compile(&binary, Accel::default()).is_err());
    }
}
