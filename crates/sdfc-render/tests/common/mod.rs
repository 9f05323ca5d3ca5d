//! What the GPU integration tests share.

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
