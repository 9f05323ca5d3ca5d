//! The examples run, not only build: each `main` is called here as a test.

#[path = "../examples/embed_wgpu.rs"]
mod embed_wgpu;

#[test]
fn the_wgpu_embedding_example_draws_what_the_cpu_renderer_draws() {
    embed_wgpu::main().unwrap();
}
