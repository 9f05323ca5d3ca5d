//! The RON surface syntax: a spanned value tree read from text, before any schema is applied.
//!
//! sdfc reads RON with its own small parser rather than `ron::from_str` because every later
//! diagnostic must point at the exact start of the offending value (and inside expression
//! strings), which needs a span on every node of the tree.

mod lexer;
mod parser;
mod value;

pub use parser::{MAX_DEPTH, parse};
pub use value::{Body, Value, ValueKind};
