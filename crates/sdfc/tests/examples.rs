//! The examples run, not only build: each one's work is called here as a test.

// The example's `main` is its binary's entry point, unused here.
#[allow(dead_code)]
#[path = "../examples/embed_wgpu.rs"]
mod embed_wgpu;

#[test]
fn the_wgpu_embedding_example_draws_what_the_cpu_renderer_draws() {
    let drew = embed_wgpu::run().unwrap();
    // Like every GPU test: missing an adapter fails unless SDFC_ALLOW_NO_GPU=1, never under CI.
    let allowed = std::env::var("SDFC_ALLOW_NO_GPU").is_ok_and(|v| v == "1")
        && std::env::var_os("CI").is_none();
    assert!(
        drew || allowed,
        "no GPU adapter: GPU tests need one (install mesa-vulkan-drivers for lavapipe)"
    );
}
