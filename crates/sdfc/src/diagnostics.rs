//! Renders errors once, at the edge: rustc-style snippets with file:line:column.

use codespan_reporting::diagnostic::{Diagnostic as Report, Label};
use codespan_reporting::files::SimpleFile;
use codespan_reporting::term::{
    self,
    termcolor::{ColorChoice, StandardStream},
};
use sdfc_scene::{Diagnostic, LoadError, Span};

/// Everything that can make a command fail.
#[derive(Debug)]
pub enum Failure {
    /// A scene that could not be loaded.
    Load(Box<LoadError>),
    /// A scene problem found after loading (lowering), with its source.
    Scene {
        path: String,
        source: String,
        diagnostic: Box<Diagnostic>,
    },
    /// A problem that is not about a scene's text (bad output path, stdin line, compiler bug).
    Plain(String),
}

impl Failure {
    /// Prints the failure to standard error.
    pub fn report(&self) {
        match self {
            Failure::Load(e) => match e.as_ref() {
                LoadError::Scene {
                    path,
                    source_text,
                    diagnostics,
                } => {
                    for d in diagnostics {
                        emit(path, source_text, d);
                    }
                }
                other => eprintln!("error: {other}"),
            },
            Failure::Scene {
                path,
                source,
                diagnostic,
            } => emit(path, source, diagnostic),
            Failure::Plain(msg) => eprintln!("error: {msg}"),
        }
    }
}

/// Clips a span to its first line, so a many-line node underlines only its head.
fn first_line(source: &str, span: Span) -> std::ops::Range<usize> {
    let start = span.start.min(source.len());
    let end = span.end.clamp(start, source.len());
    let end = source[start..end].find('\n').map_or(end, |i| start + i);
    start..end.max(start)
}

fn emit(path: &str, source: &str, d: &Diagnostic) {
    let (line, col) = d.span.line_col(source);
    // The first line is greppable on its own: path:line:column: message.
    let mut report = Report::error().with_message(format!("{path}:{line}:{col}: {}", d.message));
    let label = Label::primary((), first_line(source, d.span));
    report = report.with_labels(vec![match &d.label {
        Some(l) => label.with_message(l.clone()),
        None => label,
    }]);
    if let Some(h) = &d.help {
        report = report.with_notes(vec![format!("help: {h}")]);
    }
    let file = SimpleFile::new(path, source);
    let writer = StandardStream::stderr(if std::env::var_os("NO_COLOR").is_some() {
        ColorChoice::Never
    } else {
        ColorChoice::Auto
    });
    let config = term::Config::default();
    if term::emit(&mut writer.lock(), &config, &file, &report).is_err() {
        eprintln!("error: {path}:{line}:{col}: {}", d.message);
    }
}
