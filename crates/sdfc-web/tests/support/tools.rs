//! The programs the browser test runs, and the rule for when they are missing: like the GPU
//! tests' rule (crates/sdfc-render/tests/common), it may skip only when asked to outside CI.

use std::path::{Path, PathBuf};
use std::process::Command;

/// Where Debian's `chromium` package puts the browser.
pub const CHROMIUM: &str = "/usr/bin/chromium";

/// The workspace root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .unwrap()
        .to_path_buf()
}

/// What is missing for building the site and driving the browser, in words; empty when
/// everything is there.
pub fn missing() -> Vec<String> {
    let mut missing = Vec::new();
    let runs = |program: &str, arg: &str| {
        Command::new(program)
            .arg(arg)
            .output()
            .is_ok_and(|o| o.status.success())
    };
    if !Path::new(CHROMIUM).exists() {
        missing.push(format!("{CHROMIUM} (apt-get install chromium)"));
    }
    if !runs("node", "--version") || !runs("npm", "--version") {
        missing.push("node and npm (apt-get install nodejs npm)".into());
    }
    if !runs("wasm-bindgen", "--version") {
        missing.push(
            "wasm-bindgen (cargo install wasm-bindgen-cli --version =<Cargo.lock's> --locked)"
                .into(),
        );
    }
    let targets = Command::new("rustup")
        .args(["target", "list", "--installed"])
        .output();
    if !targets.is_ok_and(|o| String::from_utf8_lossy(&o.stdout).contains("wasm32-unknown-unknown"))
    {
        missing.push("the wasm32 target (rustup target add wasm32-unknown-unknown)".into());
    }
    missing
}

/// Called when `missing` is not empty: the test may skip `what` only with
/// `SDFC_ALLOW_NO_BROWSER=1`, and never under CI (where .ci/run installs everything); any other
/// time it fails here.
pub fn skip_without_browser(missing: &[String], what: &str) {
    let allowed = std::env::var("SDFC_ALLOW_NO_BROWSER").is_ok_and(|v| v == "1")
        && std::env::var_os("CI").is_none();
    assert!(
        allowed,
        "{what} needs {} (SDFC_ALLOW_NO_BROWSER=1 skips it outside CI)",
        missing.join(", ")
    );
    eprintln!("skipping {what}: missing {}", missing.join(", "));
}

/// Builds the site with the README's command into `out`, with a target folder of its own
/// (a nested cargo must not wait on the lock of the `cargo test` that runs it).
pub fn build_site(out: &Path) -> Result<(), String> {
    let target = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("web-target");
    let output = Command::new("sh")
        .arg(root().join("web/build.sh"))
        .arg(out)
        .current_dir(root())
        .env("CARGO_TARGET_DIR", &target)
        .env("CARGO", env!("CARGO"))
        .env_remove("CARGO_BUILD_TARGET_DIR")
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        .output()
        .map_err(|e| format!("cannot run web/build.sh: {e}"))?;
    if output.status.success() {
        Ok(())
    } else {
        Err(format!(
            "web/build.sh failed:\n{}",
            String::from_utf8_lossy(&output.stderr)
        ))
    }
}
