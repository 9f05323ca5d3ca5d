//! Whether there is a display to open a window on, checked before winit is asked.

use crate::PreviewError;

/// Fails with [`PreviewError::NoDisplay`] when the environment names no X11 or Wayland display.
pub fn check() -> Result<(), PreviewError> {
    check_env(|name| std::env::var_os(name))
}

/// [`check`] over any environment, for tests.
pub fn check_env(var: impl Fn(&str) -> Option<std::ffi::OsString>) -> Result<(), PreviewError> {
    // Only the free Unixes find their display through the environment; macOS and Windows
    // always have one.
    if !cfg!(all(
        unix,
        not(target_os = "macos"),
        not(target_os = "android")
    )) {
        return Ok(());
    }
    let set = |name: &str| var(name).is_some_and(|v| !v.is_empty());
    if set("DISPLAY") || set("WAYLAND_DISPLAY") {
        Ok(())
    } else {
        Err(PreviewError::NoDisplay(
            "neither DISPLAY nor WAYLAND_DISPLAY is set".into(),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::OsString;

    #[test]
    fn no_display_variables_is_an_error_that_suggests_render() {
        let e = check_env(|_| None).unwrap_err();
        assert!(e.to_string().contains("sdfc render"), "{e}");
        let empty = check_env(|_| Some(OsString::new()));
        assert!(empty.is_err());
    }

    #[test]
    fn either_variable_is_enough() {
        let x11 = |n: &str| (n == "DISPLAY").then(|| OsString::from(":0"));
        let wl = |n: &str| (n == "WAYLAND_DISPLAY").then(|| OsString::from("wayland-0"));
        assert!(check_env(x11).is_ok());
        assert!(check_env(wl).is_ok());
    }
}
