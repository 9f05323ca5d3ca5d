//! One scene file turned into what the window needs: the WGSL module, the scene's name and its
//! camera presets; or a failure already rendered as rustc-style text for the terminal.

use std::io::IsTerminal;

use codespan_reporting::diagnostic::{Diagnostic as Report, Label};
use codespan_reporting::files::SimpleFile;
use codespan_reporting::term::{self, termcolor};
use sdfc_ir::Camera;
use sdfc_scene::{Diagnostic, LoadError, Span};

/// The cameras a scene offers: the tick's three presets and the screenshot camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Presets {
    /// `1`: on the +Z axis (the scene's `front`).
    pub front: Camera,
    /// `2`: on the +Y axis (the scene's `top`).
    pub top: Camera,
    /// `3`: the angled view (the scene's `angled`).
    pub angled: Camera,
    /// Where the window starts: the scene's screenshot camera.
    pub start: Camera,
}

/// A scene that compiled: everything the GPU side needs.
#[derive(Debug, Clone)]
pub struct Compiled {
    /// The display name (the scene's `name`, else the file stem).
    pub name: String,
    /// The validated WGSL module with `vs_main` and `fs_main`.
    pub wgsl: String,
    /// Its cameras.
    pub presets: Presets,
    /// The file's text, to skip rebuilding when a save changed nothing.
    pub source: String,
}

/// A scene that did not compile.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// Every problem, rendered for the terminal (ends with a newline).
    pub report: String,
    /// The first problem on one line, `line:col: message`, for the window title.
    pub summary: String,
    /// The file's text when it could be read, to skip re-reporting an unchanged file.
    pub source: Option<String>,
}

/// Reads, checks, lowers and generates the scene at `path`.
pub fn compile(path: &str) -> Result<Compiled, Failure> {
    let loaded = sdfc_scene::load(path).map_err(|e| from_load(&e))?;
    let program = sdfc_ir::compile(&loaded).map_err(|d| Failure {
        report: render(&loaded.path, &loaded.source, std::slice::from_ref(&d)),
        summary: summary(&loaded.source, &d),
        source: Some(loaded.source.clone()),
    })?;
    let plain = |message: String| Failure {
        report: format!("error: {}: {message}\n", loaded.path),
        summary: first_line(&message).to_string(),
        source: Some(loaded.source.clone()),
    };
    let wgsl = sdfc_codegen::generate(
        &program,
        sdfc_codegen::Target::Wgsl,
        sdfc_codegen::Stage::Fragment,
    )
    .map_err(|e| plain(e.to_string()))?;
    let start = program
        .cameras
        .get(program.screenshot_camera)
        .map(|(_, c)| *c)
        .ok_or_else(|| plain("the scene has no screenshot camera (a compiler bug)".into()))?;
    let preset = |name: &str| program.camera(name).unwrap_or(start);
    Ok(Compiled {
        name: program.name.clone(),
        wgsl,
        presets: Presets {
            front: preset("front"),
            top: preset("top"),
            angled: preset("angled"),
            start,
        },
        source: loaded.source,
    })
}

fn from_load(e: &LoadError) -> Failure {
    match e {
        LoadError::Scene {
            path,
            source_text,
            diagnostics,
        } => Failure {
            report: render(path, source_text, diagnostics),
            summary: diagnostics
                .first()
                .map_or_else(|| e.to_string(), |d| summary(source_text, d)),
            source: Some(source_text.clone()),
        },
        // A missing or unreadable file: often an editor's save in progress; the next event
        // for the name retries.
        other => Failure {
            report: format!("error: {other}\n"),
            summary: other.to_string(),
            source: None,
        },
    }
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or("")
}

/// `line:col: message` of a diagnostic.
fn summary(source: &str, d: &Diagnostic) -> String {
    let (line, col) = d.span.line_col(source);
    format!("{line}:{col}: {}", d.message)
}

/// Clips a span to its first line, so a many-line node underlines only its head.
fn head(source: &str, span: Span) -> std::ops::Range<usize> {
    let start = span.start.min(source.len());
    let end = span.end.clamp(start, source.len());
    let end = source
        .get(start..end)
        .and_then(|s| s.find('\n'))
        .map_or(end, |i| start + i);
    start..end
}

/// Renders diagnostics the way the CLI does: `error: path:line:col: message`, then a snippet.
pub fn render(path: &str, source: &str, diagnostics: &[Diagnostic]) -> String {
    let colour = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
    let mut buffer = if colour {
        termcolor::Buffer::ansi()
    } else {
        termcolor::Buffer::no_color()
    };
    let file = SimpleFile::new(path, source);
    let config = term::Config::default();
    let mut text = String::new();
    for d in diagnostics {
        let (line, col) = d.span.line_col(source);
        let first = format!("{path}:{line}:{col}: {}", d.message);
        let label = Label::primary((), head(source, d.span));
        let label = match &d.label {
            Some(l) => label.with_message(l.clone()),
            None => label,
        };
        let mut report = Report::error()
            .with_message(first.clone())
            .with_labels(vec![label]);
        if let Some(h) = &d.help {
            report = report.with_notes(vec![format!("help: {h}")]);
        }
        buffer.clear();
        if term::emit(&mut buffer, &config, &file, &report).is_ok() {
            text.push_str(&String::from_utf8_lossy(buffer.as_slice()));
        } else {
            // The snippet could not be drawn (a span past the end?): the line alone still
            // names the place.
            text.push_str(&format!("error: {first}\n"));
            if let Some(h) = &d.help {
                text.push_str(&format!("  = help: {h}\n"));
            }
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn write(dir: &std::path::Path, name: &str, text: &str) -> String {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p.to_string_lossy().into_owned()
    }

    #[test]
    fn a_good_scene_gives_wgsl_and_presets() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "cube.ron",
            "Scene(name: \"cube\", root: Box(half_size: 1))",
        );
        let c = compile(&p).unwrap();
        assert_eq!(c.name, "cube");
        assert!(c.wgsl.contains("fn fs_main"));
        // The front preset sits on +Z, the top one on +Y.
        assert!(c.presets.front.position[2] > 0.0);
        assert!(c.presets.top.position[1] > 0.0);
    }

    #[test]
    fn a_typo_names_line_and_column() {
        let dir = tempfile::tempdir().unwrap();
        let p = write(
            dir.path(),
            "bad.ron",
            "Scene(\n    root: Sphre(radius: 1),\n)\n",
        );
        let f = compile(&p).unwrap_err();
        assert!(f.report.contains(&format!("{p}:2:11:")), "{}", f.report);
        assert!(f.summary.starts_with("2:11: "), "{}", f.summary);
        assert!(f.source.is_some());
    }

    #[test]
    fn missing_and_empty_files_are_failures_not_panics() {
        let dir = tempfile::tempdir().unwrap();
        let missing = dir.path().join("gone.ron");
        let f = compile(&missing.to_string_lossy()).unwrap_err();
        assert!(f.report.starts_with("error: cannot read"), "{}", f.report);
        assert!(f.source.is_none());
        let empty = write(dir.path(), "empty.ron", "");
        let f = compile(&empty).unwrap_err();
        assert!(f.report.starts_with("error: "), "{}", f.report);
        let binary = dir.path().join("bin.ron");
        std::fs::write(&binary, [0xff, 0xfe, 0x00]).unwrap();
        assert!(compile(&binary.to_string_lossy()).is_err());
    }
}
