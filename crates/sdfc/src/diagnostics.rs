//! Renders errors once, at the edge: rustc-style snippets with file:line:column.

use codespan_reporting::diagnostic::{Diagnostic as Report, Label};
use codespan_reporting::files::SimpleFile;
use codespan_reporting::term::{
    self,
    termcolor::{ColorChoice, StandardStream},
};
use sdfc_scene::{Diagnostic, LoadError, Span};
use std::io::IsTerminal;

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
                    eprintln!("{}", summary(path, diagnostics.len()));
                }
                other => eprintln!("error: {other}"),
            },
            Failure::Scene {
                path,
                source,
                diagnostic,
            } => {
                emit(path, source, diagnostic);
                eprintln!("{}", summary(path, 1));
            }
            Failure::Plain(msg) => eprintln!("error: {msg}"),
        }
    }
}

/// The closing line after a file's diagnostics, as rustc writes it.
fn summary(path: &str, count: usize) -> String {
    format!(
        "error: could not compile `{path}` due to {count} previous error{}",
        if count == 1 { "" } else { "s" }
    )
}

/// Whether diagnostics on standard error are coloured: `NO_COLOR` (any non-empty value) turns
/// colour off, else `CLICOLOR_FORCE` (non-empty and not `0`) turns it on, else colour only
/// when standard error is a terminal, so `2> file` gets plain text.
fn color_choice() -> ColorChoice {
    let set = |name: &str| std::env::var_os(name).filter(|v| !v.is_empty());
    choose_color(
        set("NO_COLOR").is_some(),
        set("CLICOLOR_FORCE").is_some_and(|v| v != "0"),
        std::io::stderr().is_terminal(),
    )
}

/// [`color_choice`]'s rule, apart from the environment so it can be tested.
fn choose_color(no_color: bool, force: bool, terminal: bool) -> ColorChoice {
    if no_color {
        ColorChoice::Never
    } else if force {
        ColorChoice::Always
    } else if terminal {
        // Auto still honours TERM=dumb.
        ColorChoice::Auto
    } else {
        ColorChoice::Never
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
    let writer = StandardStream::stderr(color_choice());
    let config = term::Config::default();
    if term::emit(&mut writer.lock(), &config, &file, &report).is_err() {
        eprintln!("error: {path}:{line}:{col}: {}", d.message);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colour_only_on_a_terminal_unless_the_environment_says_otherwise() {
        // (NO_COLOR set, CLICOLOR_FORCE set, stderr a terminal) → choice
        let cases = [
            ((false, false, true), ColorChoice::Auto),
            ((false, false, false), ColorChoice::Never),
            ((false, true, false), ColorChoice::Always),
            ((true, false, true), ColorChoice::Never),
            ((true, true, true), ColorChoice::Never),
        ];
        for ((no_color, force, terminal), want) in cases {
            assert_eq!(
                choose_color(no_color, force, terminal),
                want,
                "NO_COLOR={no_color} CLICOLOR_FORCE={force} terminal={terminal}"
            );
        }
    }

    #[test]
    fn the_summary_counts_like_rustc() {
        assert_eq!(
            summary("a.ron", 1),
            "error: could not compile `a.ron` due to 1 previous error"
        );
        assert_eq!(
            summary("a.ron", 3),
            "error: could not compile `a.ron` due to 3 previous errors"
        );
    }
}
