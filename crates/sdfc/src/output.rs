//! Writing results: to standard output, or atomically to a file so a failure never leaves a
//! partial output behind.

use std::io::Write;

use crate::diagnostics::Failure;

/// Whether `-o PATH` means standard output: no path, or `-`.
pub fn is_stdout(path: Option<&str>) -> bool {
    matches!(path, None | Some("-"))
}

/// Writes `text` to `path` (through a temporary file renamed into place) or, for no path or
/// `-`, to stdout.
pub fn write(path: Option<&str>, text: &str) -> Result<(), Failure> {
    write_bytes(path, text.as_bytes())
}

/// Writes `bytes` to `path` (through a temporary file renamed into place) or, for no path or
/// `-`, to stdout.
pub fn write_bytes(path: Option<&str>, bytes: &[u8]) -> Result<(), Failure> {
    let path = match path {
        Some(p) if !is_stdout(path) => p,
        _ => {
            let mut out = std::io::stdout().lock();
            return out
                .write_all(bytes)
                .and_then(|_| out.flush())
                .map_err(|e| Failure::Plain(format!("cannot write to standard output: {e}")));
        }
    };
    sdfc_render::replace::Replace::write(path, bytes)
        .map_err(|e| Failure::Plain(format!("cannot write `{path}`: {e}")))
}
