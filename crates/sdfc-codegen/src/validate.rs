//! naga validation: no shader leaves sdfc-codegen without passing naga's front end and
//! validator. A failure here is a compiler bug, reported with the generated source location.

use naga::valid::{Capabilities, ValidationFlags, Validator};

/// Why no shader could be generated: naga rejected it (a compiler bug), or it cannot be
/// written at all. The fields stay plain so callers can quote naga's details.
#[derive(Debug, thiserror::Error)]
#[error("{}", self.message())]
pub struct ValidationError {
    /// "WGSL" or "GLSL".
    pub language: &'static str,
    /// naga's message with the generated source location, or what cannot be written.
    pub details: String,
    /// Which kind of failure this is.
    pub kind: ErrorKind,
}

/// The kinds of [`ValidationError`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ErrorKind {
    /// naga rejected the generated code: a compiler bug.
    Invalid,
    /// The target cannot have the stage asked for.
    Unsupported,
    /// A number the shader needs is infinite or NaN, which no shader literal can say: the
    /// scene's values, or what the compiler derives from them, exceed 32-bit floats.
    NonFinite(f32),
}

impl ValidationError {
    /// A failure of naga's front end or validator on generated `language` code.
    pub fn invalid(language: &'static str, details: String) -> Self {
        ValidationError {
            language,
            details,
            kind: ErrorKind::Invalid,
        }
    }

    fn message(&self) -> String {
        match self.kind {
            ErrorKind::Invalid => format!(
                "internal compiler error: the generated {} failed naga validation\n{}",
                self.language, self.details
            ),
            ErrorKind::Unsupported | ErrorKind::NonFinite(_) => self.details.clone(),
        }
    }
}

impl From<crate::print::NonFinite> for ValidationError {
    fn from(e: crate::print::NonFinite) -> Self {
        ValidationError {
            language: "shader",
            details: format!(
                "the shader would need the number {}, which is not a finite 32-bit float: a value in the scene is too large (32-bit floats end near 3.4e38, and the compiler squares and sums sizes)",
                e.0
            ),
            kind: ErrorKind::NonFinite(e.0),
        }
    }
}

fn validator() -> Validator {
    Validator::new(ValidationFlags::all(), Capabilities::all())
}

/// Parses and validates a generated WGSL module.
pub fn wgsl(source: &str) -> Result<naga::Module, ValidationError> {
    wgsl_at(source, "generated.wgsl")
}

/// Parses and validates a WGSL module read from `path` (named in the messages).
pub fn wgsl_at(source: &str, path: &str) -> Result<naga::Module, ValidationError> {
    let module = naga::front::wgsl::parse_str(source)
        .map_err(|e| ValidationError::invalid("WGSL", e.emit_to_string_with_path(source, path)))?;
    validator()
        .validate(&module)
        .map_err(|e| ValidationError::invalid("WGSL", e.emit_to_string_with_path(source, path)))?;
    Ok(module)
}

/// Parses and validates a GLSL 4.50 shader of `stage`.
pub fn glsl(source: &str, stage: naga::ShaderStage) -> Result<naga::Module, ValidationError> {
    let mut frontend = naga::front::glsl::Frontend::default();
    let module = frontend
        .parse(&naga::front::glsl::Options::from(stage), source)
        .map_err(|e| {
            let details = e
                .errors
                .iter()
                .map(|err| {
                    let at = err.location(source).map_or(String::new(), |l| {
                        format!("generated.glsl:{}:{}: ", l.line_number, l.line_position)
                    });
                    format!("{at}{:?}", err.kind)
                })
                .collect::<Vec<_>>()
                .join("\n");
            ValidationError::invalid("GLSL", details)
        })?;
    validator().validate(&module).map_err(|e| {
        ValidationError::invalid("GLSL", e.emit_to_string_with_path(source, "generated.glsl"))
    })?;
    Ok(module)
}
