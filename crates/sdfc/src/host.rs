//! wgpu building blocks for a program that draws the generated WGSL with a device of its own
//! (the `render` feature; the program must use sdfc's wgpu version): the host interface's
//! layout, uniform buffer and pipelines, the frame's render pass, and an offscreen target
//! read back as rows of pixels. They are the core that `sdfc render` and the preview window
//! draw with; `examples/embed_wgpu.rs` uses them.

pub use sdfc_render::gpu::pass::draw;
pub use sdfc_render::gpu::{Interface, Offscreen, UniformBlock};
