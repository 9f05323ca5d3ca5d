//! What the GPU integration tests share. Each test binary uses part of it.
#![allow(dead_code)]

use sdfc_render::gpu::Gpu;

/// The GPU (lavapipe in CI), or `None` where [`skip_without_gpu`] allows skipping `what`.
pub fn gpu(what: &str) -> Option<Gpu> {
    match Gpu::new() {
        Ok(g) => Some(g),
        Err(e) => {
            skip_without_gpu(&e, what);
            None
        }
    }
}

/// Called when no GPU adapter could be opened (`error`): the test may then skip `what` only
/// with `SDFC_ALLOW_NO_GPU=1`, and never under CI, where every GPU test runs on lavapipe; any
/// other time it fails here.
pub fn skip_without_gpu(error: &dyn std::fmt::Display, what: &str) {
    let allowed = std::env::var("SDFC_ALLOW_NO_GPU").is_ok_and(|v| v == "1")
        && std::env::var_os("CI").is_none();
    assert!(
        allowed,
        "{error}: {what} needs a GPU adapter (install mesa-vulkan-drivers for lavapipe)"
    );
    eprintln!("skipping {what}: {error}");
}
