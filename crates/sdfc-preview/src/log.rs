//! Timing lines on standard error, on only when `SDFC_PREVIEW_LOG=1`: the reload latency
//! (file event to the first frame on screen with the new pipeline) and its parts.

use std::sync::OnceLock;
use std::time::Duration;

/// The environment variable that turns the log on.
pub const ENV: &str = "SDFC_PREVIEW_LOG";

/// Whether the log is on (read once).
pub fn enabled() -> bool {
    static ON: OnceLock<bool> = OnceLock::new();
    *ON.get_or_init(|| std::env::var_os(ENV).is_some_and(|v| v != "0" && !v.is_empty()))
}

/// Prints `message` with the log's prefix when the log is on.
pub fn line(message: impl FnOnce() -> String) {
    if enabled() {
        eprintln!("[sdfc preview] {}", message());
    }
}

/// A duration in milliseconds with one decimal, for log lines.
pub fn ms(d: Duration) -> String {
    format!("{:.1} ms", d.as_secs_f64() * 1000.0)
}
