//! The spanned value tree the parser produces.

use crate::span::{Span, Spanned};

/// One RON value with the span it covers.
#[derive(Debug, Clone, PartialEq)]
pub struct Value {
    /// What the value is.
    pub kind: ValueKind,
    /// The whole value's source range.
    pub span: Span,
}

/// The shapes a RON value can take.
#[derive(Debug, Clone, PartialEq)]
pub enum ValueKind {
    /// A number, kept as f64 so range checks can see values outside f32.
    Number(f64),
    /// A string literal after escape processing; `raw_offsets` is true when every character
    /// maps 1:1 onto the source (no escapes), so offsets inside the string are exact.
    Str { text: String, exact: bool },
    /// `true` or `false`.
    Bool(bool),
    /// A bare identifier such as `None`, `Y` or `Sky`.
    Ident(String),
    /// `Name(...)` or `(...)`: a struct, tuple, or enum variant with its payload.
    Struct {
        name: Option<Spanned<String>>,
        body: Body,
    },
    /// `[a, b, ...]`.
    List(Vec<Value>),
    /// `{k: v, ...}`.
    Map(Vec<(Value, Value)>),
}

/// The inside of a parenthesised value.
#[derive(Debug, Clone, PartialEq)]
pub enum Body {
    /// `(a: 1, b: 2)`.
    Named(Vec<(Spanned<String>, Value)>),
    /// `(1, 2, 3)` (also `()`).
    Tuple(Vec<Value>),
}

impl Value {
    /// The span a diagnostic about this value as a whole should underline: a struct's name or
    /// opening parenthesis rather than its whole (possibly many-line) body.
    pub fn head_span(&self) -> Span {
        match &self.kind {
            ValueKind::Struct { name: Some(n), .. } => n.span,
            ValueKind::Struct { name: None, .. } | ValueKind::List(_) | ValueKind::Map(_) => {
                Span::new(self.span.start, self.span.start + 1)
            }
            _ => self.span,
        }
    }

    /// A short description for "expected X, found Y" messages.
    pub fn describe(&self) -> String {
        match &self.kind {
            ValueKind::Number(n) => format!("the number {n}"),
            ValueKind::Str { text, .. } => format!("the string {text:?}"),
            ValueKind::Bool(b) => format!("`{b}`"),
            ValueKind::Ident(i) => format!("`{i}`"),
            ValueKind::Struct { name: Some(n), .. } => format!("`{}(...)`", n.value),
            ValueKind::Struct {
                name: None,
                body: Body::Named(_),
            } => "a `(field: value)` struct".into(),
            ValueKind::Struct {
                name: None,
                body: Body::Tuple(items),
            } => {
                format!(
                    "a tuple of {} element{}",
                    items.len(),
                    if items.len() == 1 { "" } else { "s" }
                )
            }
            ValueKind::List(_) => "a list".into(),
            ValueKind::Map(_) => "a map".into(),
        }
    }
}
