//! naga validation: no shader leaves sdfc-codegen without passing naga's front end and
//! validator. A failure here is a compiler bug, reported with the generated source location.

use naga::valid::{Capabilities, ValidationFlags, Validator};

/// Why naga rejected generated code.
#[derive(Debug, thiserror::Error)]
#[error("internal compiler error: the generated {language} failed naga validation\n{details}")]
pub struct ValidationError {
    /// "WGSL" or "GLSL".
    pub language: &'static str,
    /// naga's message with the generated source location.
    pub details: String,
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
    let module = naga::front::wgsl::parse_str(source).map_err(|e| ValidationError {
        language: "WGSL",
        details: e.emit_to_string_with_path(source, path),
    })?;
    validator().validate(&module).map_err(|e| ValidationError {
        language: "WGSL",
        details: e.emit_to_string_with_path(source, path),
    })?;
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
            ValidationError {
                language: "GLSL",
                details,
            }
        })?;
    validator().validate(&module).map_err(|e| ValidationError {
        language: "GLSL",
        details: e.emit_to_string_with_path(source, "generated.glsl"),
    })?;
    Ok(module)
}
