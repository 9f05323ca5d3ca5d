//! A failed check or compile as data for the page: each diagnostic located for the editor,
//! and the whole as the command line prints it.

use serde::Serialize;

/// Why a scene did not compile: what the page lists and underlines.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// One entry per diagnostic, in source order; empty for a non-scene error.
    pub problems: Vec<Problem>,
    /// Exactly what `sdfc check` prints on stderr for the same text (plain, no colour).
    pub text: String,
}

/// One diagnostic, with its position both as the CLI states it and as an editor needs it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Problem {
    /// 1-based line of the span's start.
    pub line: usize,
    /// 1-based column (in characters) of the span's start, as in `file:line:column`.
    pub column: usize,
    /// The span's start as a UTF-16 offset, which is what JavaScript strings index by.
    pub from: usize,
    /// The span's end as a UTF-16 offset.
    pub to: usize,
    /// The family: `syntax`, `schema`, `value`, `expression`, `reference` or `limit`.
    pub kind: &'static str,
    /// What is wrong.
    pub message: String,
    /// The note under the underline (usually what was expected).
    pub label: Option<String>,
    /// How to fix it, when there is a suggestion.
    pub help: Option<String>,
    /// The CLI's first line: `name:line:column: message`.
    pub headline: String,
}

impl Report {
    /// The report for any error of the sdfc library.
    pub fn from_error(error: &sdfc::Error) -> Report {
        let Some(diagnostics) = error.diagnostics() else {
            return Report {
                problems: Vec::new(),
                text: format!("error: {error}\n"),
            };
        };
        let source = diagnostics.source();
        let problems = diagnostics
            .list()
            .iter()
            .map(|d| {
                let (line, column) = diagnostics.line_col(d);
                Problem {
                    line,
                    column,
                    from: utf16_offset(source, d.span.start),
                    to: utf16_offset(source, d.span.end.max(d.span.start)),
                    kind: kind_name(d.kind),
                    message: d.message.clone(),
                    label: d.label.clone(),
                    help: d.help.clone(),
                    headline: format!("{}:{line}:{column}: {}", diagnostics.path(), d.message),
                }
            })
            .collect();
        Report {
            problems,
            text: diagnostics.render(sdfc::Style::Plain),
        }
    }
}

/// The UTF-16 length of `source[..byte]`, with `byte` clamped to a character boundary.
fn utf16_offset(source: &str, byte: usize) -> usize {
    let mut byte = byte.min(source.len());
    while !source.is_char_boundary(byte) {
        byte -= 1;
    }
    source[..byte].encode_utf16().count()
}

/// The lower-case name of a diagnostic family, as docs/errors.md spells them.
fn kind_name(kind: sdfc::ErrorKind) -> &'static str {
    match kind {
        sdfc::ErrorKind::Syntax => "syntax",
        sdfc::ErrorKind::Schema => "schema",
        sdfc::ErrorKind::Value => "value",
        sdfc::ErrorKind::Expression => "expression",
        sdfc::ErrorKind::Reference => "reference",
        sdfc::ErrorKind::Limit => "limit",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utf16_offsets_count_code_units_not_bytes() {
        let check = |source: &str, byte: usize, expected: usize| {
            assert_eq!(
                utf16_offset(source, byte),
                expected,
                "{source:?} at byte {byte}"
            );
        };
        check("abc", 2, 2);
        check("é!", 2, 1);
        check("é!", 1, 0);
        check("🦀x", 4, 2);
        check("ab", 99, 2);
    }
}
