//! A scene's diagnostics as data, and their rustc-style rendering.

use codespan_reporting::diagnostic::{Diagnostic as Report, Label};
use codespan_reporting::files::SimpleFile;
use codespan_reporting::term::{self, termcolor::Buffer};

use crate::{Diagnostic, Span};

/// Every problem found in one scene, with the text they point into.
///
/// Each [`Diagnostic`] carries its [`Span`] (byte offsets into [`Diagnostics::source`]);
/// [`Diagnostics::line_col`] turns one into a 1-based line and column, and
/// [`Diagnostics::render`] (or `Display`) writes them all as rustc does.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostics {
    path: String,
    source: String,
    list: Vec<Diagnostic>,
}

/// How [`Diagnostics::render`] writes its text.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Style {
    /// Plain text, for files, logs and tests.
    #[default]
    Plain,
    /// ANSI colours, for a terminal.
    Ansi,
}

impl Diagnostics {
    /// The problems `list` found in `source`, which was read from `path`.
    pub(crate) fn new(path: &str, source: &str, list: Vec<Diagnostic>) -> Diagnostics {
        Diagnostics {
            path: path.to_string(),
            source: source.to_string(),
            list,
        }
    }

    /// The scene's path or name, as it was given.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// The scene text the spans point into.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The problems, in source order; never empty.
    pub fn list(&self) -> &[Diagnostic] {
        &self.list
    }

    /// The 1-based line and column (in characters) where `d` starts.
    pub fn line_col(&self, d: &Diagnostic) -> (usize, usize) {
        d.span.line_col(&self.source)
    }

    /// Every diagnostic as a rustc-style snippet, then the closing count line.
    pub fn render(&self, style: Style) -> String {
        let mut out = String::new();
        for d in &self.list {
            out.push_str(&snippet(&self.path, &self.source, d, style));
        }
        out.push_str(&summary(&self.path, self.list.len()));
        out.push('\n');
        out
    }
}

impl std::fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.render(Style::Plain).trim_end())
    }
}

/// The closing line after a file's diagnostics, as rustc writes it.
fn summary(path: &str, count: usize) -> String {
    format!(
        "error: could not compile `{path}` due to {count} previous error{}",
        if count == 1 { "" } else { "s" }
    )
}

/// Clips a span to its first line, so a many-line node underlines only its head.
fn first_line(source: &str, span: Span) -> std::ops::Range<usize> {
    let start = span.start.min(source.len());
    let end = span.end.clamp(start, source.len());
    let end = source[start..end].find('\n').map_or(end, |i| start + i);
    start..end.max(start)
}

/// One diagnostic as a snippet whose first line is greppable alone: `path:line:column: message`.
fn snippet(path: &str, source: &str, d: &Diagnostic, style: Style) -> String {
    let (line, col) = d.span.line_col(source);
    let headline = format!("{path}:{line}:{col}: {}", d.message);
    let label = Label::primary((), first_line(source, d.span));
    let mut report = Report::error()
        .with_message(headline.clone())
        .with_labels(vec![match &d.label {
            Some(l) => label.with_message(l.clone()),
            None => label,
        }]);
    if let Some(h) = &d.help {
        report = report.with_notes(vec![format!("help: {h}")]);
    }
    let file = SimpleFile::new(path, source);
    let mut buffer = match style {
        Style::Plain => Buffer::no_color(),
        Style::Ansi => Buffer::ansi(),
    };
    match term::emit(&mut buffer, &term::Config::default(), &file, &report) {
        Ok(()) => String::from_utf8_lossy(buffer.as_slice()).into_owned(),
        Err(_) => format!("error: {headline}\n"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
