//! The host interface on the GPU: one uniform buffer at group 0, binding 0, seen by both
//! stages, the baked grids' read-only storage buffer at binding 2, seen by the fragment
//! stage, and render pipelines that draw a module's full-screen triangle through them
//! (docs/host-interface.md).

use std::borrow::Cow;

use wgpu::util::DeviceExt;

use crate::RenderError;
use crate::uniforms::Uniforms;

/// The layout every sdfc shader is drawn with; cheap to clone and usable from any thread.
#[derive(Debug, Clone)]
pub struct Interface {
    device: wgpu::Device,
    bind_layout: wgpu::BindGroupLayout,
    layout: wgpu::PipelineLayout,
    /// Whether the layout has the grid binding (the device has fragment storage buffers).
    grids: bool,
}

/// A uniform buffer, the grid buffer, and the bind group that binds them.
#[derive(Debug)]
pub struct UniformBlock {
    buffer: wgpu::Buffer,
    /// The baked grids' words at binding 2; `None` where the layout has no binding 2.
    grid: Option<wgpu::Buffer>,
    bind: wgpu::BindGroup,
}

/// The binding of the baked grids' words in group 0 (docs/host-interface.md).
pub const GRID_BINDING: u32 = 2;

/// Bytes of the zeroed grid buffer bound when a program has no grids: a storage binding
/// must not be empty.
const EMPTY_GRID_BYTES: u64 = 16;

/// The layout entry of the grid buffer, read-only storage seen by `visibility`.
pub(crate) fn grid_entry(visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding: GRID_BINDING,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only: true },
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// Whether `words` grid words can be bound on a device with `limits` (which has fragment
/// storage buffers when `grids`): the typed error says why not.
pub fn check_grid(words: usize, grids: bool, limits: &wgpu::Limits) -> Result<(), RenderError> {
    if words == 0 {
        return Ok(());
    }
    if !grids {
        return Err(RenderError::NoGridBinding);
    }
    let bytes = words as u64 * 4;
    let limit = limits
        .max_storage_buffer_binding_size
        .min(limits.max_buffer_size);
    if bytes > limit {
        return Err(RenderError::GridTooLarge { bytes, limit });
    }
    Ok(())
}

/// One shader module and the name of an entry point in it.
pub type Entry<'a> = (&'a wgpu::ShaderModule, &'a str);

impl Interface {
    /// The host interface's layout on `device`.
    pub fn new(device: &wgpu::Device) -> Interface {
        let uniforms = wgpu::BindGroupLayoutEntry {
            binding: 0,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        // Downlevel WebGL-class devices have no storage buffers at all: their layout keeps
        // binding 0 alone, and programs without grids still draw there.
        let grids = device.limits().max_storage_buffers_per_shader_stage > 0;
        let with_grid = [uniforms, grid_entry(wgpu::ShaderStages::FRAGMENT)];
        let entries = if grids {
            &with_grid[..]
        } else {
            &with_grid[..1]
        };
        let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("sdfc uniforms"),
            entries,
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
            grids,
        }
    }

    /// The device the layout belongs to.
    pub fn device(&self) -> &wgpu::Device {
        &self.device
    }

    /// Whether the layout has binding 2, the baked grids' storage buffer.
    pub fn has_grid_binding(&self) -> bool {
        self.grids
    }

    /// A fresh uniform buffer and an empty grid, bound for this layout: the bindings of a
    /// program without baked grids.
    pub fn uniforms(&self) -> UniformBlock {
        self.block(&[])
    }

    /// A fresh uniform buffer and a grid buffer holding `grid` (the words of
    /// `sdfc_codegen::grid_data`), bound for this layout; an error where the device cannot
    /// bind that many words, or none at all.
    pub fn bindings(&self, grid: &[u32]) -> Result<UniformBlock, RenderError> {
        check_grid(grid.len(), self.grids, &self.device.limits())?;
        // Past the limits, a device can still run out of memory: that is an error too, not
        // wgpu's panicking default handler.
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let block = self.block(grid);
        let out_of_memory = pollster::block_on(memory.pop());
        let invalid = pollster::block_on(validation.pop());
        match out_of_memory.or(invalid) {
            Some(e) => Err(RenderError::Gpu(format!(
                "the baked grids' buffer ({} bytes): {e}",
                grid.len() * 4
            ))),
            None => Ok(block),
        }
    }

    /// The buffers and bind group for `grid`, already known to fit.
    fn block(&self, grid: &[u32]) -> UniformBlock {
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sdfc uniforms"),
            size: std::mem::size_of::<Uniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let grid = self.grids.then(|| {
            let usage = wgpu::BufferUsages::STORAGE;
            if grid.is_empty() {
                // New buffers are zeroed: an empty program reads zeros if it reads at all.
                self.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("sdfc grid (empty)"),
                    size: EMPTY_GRID_BYTES,
                    usage,
                    mapped_at_creation: false,
                })
            } else {
                self.device
                    .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                        label: Some("sdfc grid"),
                        contents: bytemuck::cast_slice(grid),
                        usage,
                    })
            }
        });
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: buffer.as_entire_binding(),
        }];
        if let Some(g) = &grid {
            entries.push(wgpu::BindGroupEntry {
                binding: GRID_BINDING,
                resource: g.as_entire_binding(),
            });
        }
        let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("sdfc uniforms"),
            layout: &self.bind_layout,
            entries: &entries,
        });
        UniformBlock { buffer, grid, bind }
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

    /// The baked grids' storage buffer (16 zero bytes for a program without grids), for
    /// other layouts that bind it; `None` where the device has no fragment storage buffers.
    pub fn grid_buffer(&self) -> Option<&wgpu::Buffer> {
        self.grid.as_ref()
    }

    /// The bind group for group 0.
    pub fn bind_group(&self) -> &wgpu::BindGroup {
        &self.bind
    }
}

#[cfg(test)]
mod tests {
    use super::check_grid;
    use crate::RenderError;

    #[test]
    fn words_past_the_binding_limit_are_a_typed_error_naming_both_sizes() {
        let limits = wgpu::Limits {
            max_storage_buffer_binding_size: 64,
            ..wgpu::Limits::downlevel_defaults()
        };
        assert!(check_grid(16, true, &limits).is_ok());
        let e = check_grid(17, true, &limits).unwrap_err();
        assert!(
            matches!(
                e,
                RenderError::GridTooLarge {
                    bytes: 68,
                    limit: 64
                }
            ),
            "{e:?}"
        );
        let text = e.to_string();
        assert!(
            text.contains("68 bytes") && text.contains("64 bytes"),
            "{text}"
        );
        // The buffer's own size limit counts too.
        let small_buffers = wgpu::Limits {
            max_buffer_size: 32,
            ..wgpu::Limits::downlevel_defaults()
        };
        assert!(matches!(
            check_grid(9, true, &small_buffers),
            Err(RenderError::GridTooLarge { limit: 32, .. })
        ));
    }

    #[test]
    fn a_device_without_fragment_storage_buffers_binds_only_empty_grids() {
        let limits = wgpu::Limits::downlevel_webgl2_defaults();
        assert!(check_grid(0, false, &limits).is_ok());
        assert!(matches!(
            check_grid(1, false, &limits),
            Err(RenderError::NoGridBinding)
        ));
    }
}
