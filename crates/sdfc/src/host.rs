//! wgpu building blocks for a program that draws the generated WGSL with a device of its own
//! (the `render` feature; the program must use sdfc's wgpu version): the host interface's
//! layout, uniform buffer and pipelines, the frame's render pass, and an offscreen target
//! read back as rows of pixels. They are the core that `sdfc render` and the preview window
//! draw with; `examples/embed_wgpu.rs` uses them.
//!
//! A program with baked grids (`grid` in its [`Accel`](crate::Accel)) has WGSL and GLSL 4.50
//! shaders that also read a read-only storage buffer of `u32` words at group 0, binding 2:
//! make the bindings with [`Interface::bindings`] and the words of
//! [`Compiled::grid_data`](crate::Compiled::grid_data) (empty for a program without grids,
//! whose shaders declare no binding 2; [`Interface::uniforms`] is that case). The layout and
//! the limits are in docs/host-interface.md, "Baked grids (binding 2)".

pub use sdfc_render::RenderError;
pub use sdfc_render::gpu::pass::draw;
pub use sdfc_render::gpu::pipeline::GRID_BINDING;
pub use sdfc_render::gpu::{Interface, Offscreen, UniformBlock};
