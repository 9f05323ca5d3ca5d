//! One frame: the full-screen triangle drawn into a target view, cleared first.

use super::pipeline::UniformBlock;

/// Records a render pass that clears `view` and draws `pipeline`'s triangle with
/// `uniforms`, writing `timestamps` around it where given.
pub fn draw(
    encoder: &mut wgpu::CommandEncoder,
    view: &wgpu::TextureView,
    pipeline: &wgpu::RenderPipeline,
    uniforms: &UniformBlock,
    timestamps: Option<wgpu::RenderPassTimestampWrites<'_>>,
) {
    let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some("sdfc"),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                store: wgpu::StoreOp::Store,
            },
        })],
        timestamp_writes: timestamps,
        ..Default::default()
    });
    pass.set_pipeline(pipeline);
    pass.set_bind_group(0, uniforms.bind_group(), &[]);
    // Three vertices, no buffers: the host interface's full-screen triangle.
    pass.draw(0..3, 0..1);
}
