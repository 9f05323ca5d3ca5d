//! The host interface on the GPU: one uniform buffer at group 0, binding 0, seen by both
//! stages, and render pipelines that draw a module's full-screen triangle through it
//! (docs/host-interface.md).

use std::borrow::Cow;

use crate::RenderError;
use crate::uniforms::Uniforms;

/// The layout every sdfc shader is drawn with; cheap to clone and usable from any thread.
#[derive(Debug, Clone)]
pub struct Interface {
    device: wgpu::Device,
    bind_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
}

/// A uniform buffer and the bind group that binds it.
#[derive(Debug)]
pub struct UniformBlock {
    buffer: wgpu::Buffer,
    bind: wgpu::BindGroup,
}

/// One shader module and the name of an entry point in it.
pub type Entry<'a> = (&'a wgpu::ShaderModule, &'a str);

impl Interface {
    /// The host interface's layout on `device`.
    pub fn new(device: &wgpu::Device) -> Interface {
        let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("sdfc uniforms"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("sdfc"),
            bind_group_layouts: &[Some(&bind_layout)],
            immediate_size: 0,
        });
        Interface {
            device: device.clone(),
            bind_layout,
            layout,
        }
    }

    /// The device the layout belongs to.
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// A fresh uniform buffer, bound for this layout.
    pub fn uniforms(&self) -> UniformBlock {
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sdfc uniforms"),
            size: std::mem::size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("sdfc uniforms"),
            layout: &self.bind_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        UniformBlock { buffer, bind }
    }

    /// A shader module; wgpu's complaints come back as an error naming `label` instead of
    /// reaching its panicking default handler.
    pub fn module(
        &self,
        label: &str,
        source: wgpu::ShaderSource<'_>,
    ) -> Result<wgpu::ShaderModule, RenderError> {
        // Error scopes are per thread, so a reload worker and the window do not mix theirs.
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source,
            });
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(RenderError::Gpu(format!("{label}: {e}"))),
            None => Ok(module),
        }
    }

    /// A pipeline that draws the full-screen triangle of `vertex` and shades it with
    /// `fragment` into `format` targets.
    pub fn pipeline(
        &self,
        vertex: Entry<'_>,
        fragment: Entry<'_>,
        format: wgpu::TextureFormat,
    ) -> Result<wgpu::RenderPipeline, RenderError> {
        let scope = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = self.unchecked_pipeline(vertex, fragment, format);
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(RenderError::Gpu(format!("pipeline: {e}"))),
            None => Ok(pipeline),
        }
    }

    /// [`Interface::pipeline`] inside the caller's error scope.
    pub(crate) fn unchecked_pipeline(
        &self,
        (vs, vs_entry): Entry<'_>,
        (fs, fs_entry): Entry<'_>,
        format: wgpu::TextureFormat,
    ) -> wgpu::RenderPipeline {
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("sdfc"),
                layout: Some(&self.layout),
                vertex: wgpu::VertexState {
                    module: vs,
                    entry_point: Some(vs_entry),
                    compilation_options: Default::default(),
                    // The vertex shader makes the triangle from the vertex index.
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: fs,
                    entry_point: Some(fs_entry),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend: None,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }

    /// The pipeline of a WGSL module's `vs_main` and `fs_main`, for `format` targets.
    pub fn wgsl(
        &self,
        wgsl: &str,
        format: wgpu::TextureFormat,
    ) -> Result<wgpu::RenderPipeline, RenderError> {
        let module = self.module("sdfc wgsl", wgpu::ShaderSource::Wgsl(Cow::Borrowed(wgsl)))?;
        self.pipeline((&module, "vs_main"), (&module, "fs_main"), format)
    }
}

impl UniformBlock {
    /// Uploads `u`; draws submitted after this see it.
    pub fn write(&self, queue: &wgpu::Queue, u: &Uniforms) {
        queue.write_buffer(&self.buffer, 0, bytemuck::bytes_of(u));
    }

    /// The buffer itself, for other layouts that bind it (the compute kernel's).
    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }

    /// The bind group for group 0.
    pub fn bind_group(&self) -> &wgpu::BindGroup {
        &self.bind
    }
}
