//! Typed diagnostics: what is wrong, where, and how to fix it. Rendering happens in the CLI.

use crate::span::Span;

/// The family a diagnostic belongs to; `docs/errors.md` lists examples of each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ErrorKind {
    /// The text is not well-formed RON (brackets, strings, commas, stray characters).
    Syntax,
    /// Well-formed RON that does not fit the scene schema (unknown field, wrong type, missing field).
    Schema,
    /// A value of the right type but outside its allowed range (negative radius, NaN, ...).
    Value,
    /// A problem inside an expression string (syntax, unknown name, arity, constant division by zero).
    Expression,
    /// A name that does not resolve, is defined twice, or refers to itself.
    Reference,
    /// An input beyond one of sdfc's documented size limits.
    Limit,
}

/// One problem found in a scene, located in its source.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{message}")]
pub struct Diagnostic {
    /// Which family of problem this is.
    pub kind: ErrorKind,
    /// The headline: what is wrong.
    pub message: String,
    /// The source range the problem is at.
    pub span: Span,
    /// A short note under the underline (usually what was expected).
    pub label: Option<String>,
    /// A hint on how to fix it ("did you mean ...").
    pub help: Option<String>,
}

impl Diagnostic {
    /// A diagnostic of `kind` at `span`.
    pub fn new(kind: ErrorKind, span: Span, message: impl Into<String>) -> Self {
        Diagnostic {
            kind,
            message: message.into(),
            span,
            label: None,
            help: None,
        }
    }

    /// Adds the note printed under the underline.
    pub fn with_label(mut self, label: impl Into<String>) -> Self {
        self.label = Some(label.into());
        self
    }

    /// Adds a hint on how to fix the problem.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

/// Why a scene file could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    /// The file could not be read (missing, a directory, no permission).
    #[error("cannot read `{path}`: {source}")]
    Io {
        /// The path as given.
        path: String,
        /// The operating system's reason.
        source: std::io::Error,
    },
    /// The file is larger than sdfc reads.
    #[error("`{path}` is {size} bytes; scene files are limited to {limit} bytes")]
    TooLarge {
        /// The path as given.
        path: String,
        /// The file's size.
        size: u64,
        /// The limit, [`crate::MAX_FILE_BYTES`].
        limit: u64,
    },
    /// The file was read but the scene in it is wrong; the source is kept for rendering.
    #[error("{} error(s) in `{path}`", diagnostics.len())]
    Scene {
        /// The path as given.
        path: String,
        /// The text that was parsed (invalid UTF-8 replaced), for rendering snippets.
        source_text: String,
        /// What is wrong, in source order.
        diagnostics: Vec<Diagnostic>,
    },
}
