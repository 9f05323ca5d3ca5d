//! The colour image as a compute kernel: the module's own `fs_main`, called once per pixel by
//! a compute entry point that writes a storage texture. Data-centre GPUs such as the H100 run
//! fragment shaders on only a few of their multiprocessors (they have little graphics
//! hardware), and compute on all of them, so headless renders and benchmarks go through this
//! kernel where the device has compute shaders. The picture is the same: the same function
//! at the same pixel centres, stored through the same unorm conversion.

use super::pipeline::{self, GRID_BINDING, Interface, UniformBlock};
use super::readback::Offscreen;
use crate::RenderError;

/// Which pass draws the colour image.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Pass {
    /// A compute kernel where the device has compute shaders and the module's `fs_main` has
    /// the host interface's form, else the fragment pass.
    #[default]
    Auto,
    /// The full-screen triangle through the fragment stage (what a window or Shadertoy does).
    Fragment,
    /// The compute kernel; an error where the device or the module cannot run it.
    Compute,
}

impl std::str::FromStr for Pass {
    type Err = String;

    fn from_str(s: &str) -> Result<Pass, String> {
        match s {
            "auto" => Ok(Pass::Auto),
            "fragment" => Ok(Pass::Fragment),
            "compute" => Ok(Pass::Compute),
            other => Err(format!(
                "unknown pass `{other}`: expected `auto`, `fragment` or `compute`"
            )),
        }
    }
}

/// The side of a workgroup's square of pixels.
const TILE: u32 = 8;

/// The entry point appended to a module whose `fs_main` became a plain function.
const ENTRY: &str = "
// sdfc-render's compute form of the host interface: one invocation per pixel, at the same
// pixel centre the fragment stage would pass.
@group(0) @binding(1) var sdfc_image: texture_storage_2d<rgba8unorm, write>;

@compute @workgroup_size(8, 8)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(sdfc_image);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    let frag = vec4<f32>(vec2<f32>(id.xy) + vec2<f32>(0.5), 0.0, 1.0);
    textureStore(sdfc_image, vec2<i32>(id.xy), fs_main(frag));
}
";

/// `wgsl` with its fragment entry `fs_main(@builtin(position) NAME: vec4<f32>) ->
/// @location(0) vec4<f32>` made a plain function and a compute entry `cs_main` that calls it
/// for every pixel; `None` when `fs_main` is not written in that form.
pub fn kernel_source(wgsl: &str) -> Option<String> {
    let at = wgsl.find("fn fs_main(")?;
    let head = wgsl[..at].trim_end().strip_suffix("@fragment")?;
    let open = at + "fn fs_main(".len();
    let close = open + closing_paren(&wgsl[open..])?;
    let param = wgsl[open..close]
        .trim()
        .strip_prefix("@builtin(position)")?
        .trim();
    let (name, ty) = param.split_once(':')?;
    if ty.trim().trim_end_matches(',') != "vec4<f32>" {
        return None;
    }
    let rest = wgsl[close + 1..]
        .trim_start()
        .strip_prefix("->")?
        .trim_start()
        .strip_prefix("@location(0)")?
        .trim_start()
        .strip_prefix("vec4<f32>")?;
    Some(format!(
        "{head}fn fs_main({}: vec4<f32>) -> vec4<f32>{rest}{ENTRY}",
        name.trim()
    ))
}

/// Where the parenthesis opened just before `s` closes.
fn closing_paren(s: &str) -> Option<usize> {
    let mut depth = 0usize;
    for (i, c) in s.char_indices() {
        match c {
            '(' => depth += 1,
            ')' if depth == 0 => return Some(i),
            ')' => depth -= 1,
            _ => {}
        }
    }
    None
}

/// Whether `device`'s adapter runs compute shaders that write `Rgba8Unorm` storage textures.
pub fn supported(adapter: &wgpu::Adapter) -> bool {
    let flags = adapter.get_downlevel_capabilities().flags;
    let storage = adapter
        .get_texture_format_features(wgpu::TextureFormat::Rgba8Unorm)
        .allowed_usages
        .contains(wgpu::TextureUsages::STORAGE_BINDING);
    flags.contains(wgpu::DownlevelFlags::COMPUTE_SHADERS) && storage
}

/// A compute pipeline that shades every pixel of a storage target.
#[derive(Debug)]
pub struct Kernel {
    pipeline: wgpu::ComputePipeline,
    layout: wgpu::BindGroupLayout,
}

impl Kernel {
    /// The kernel of `wgsl` (a module written to the host interface), or `None` when its
    /// `fs_main` does not have the interface's form.
    pub fn new(
        interface: &Interface,
        wgsl: &str,
        label: &str,
    ) -> Result<Option<Kernel>, RenderError> {
        let Some(source) = kernel_source(wgsl) else {
            return Ok(None);
        };
        let device = interface.device();
        let module = interface.module(
            label,
            wgpu::ShaderSource::Wgsl(std::borrow::Cow::Owned(source)),
        )?;
        let entry = |binding, ty| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty,
            count: None,
        };
        let mut entries = vec![
            entry(
                0,
                wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
            ),
            entry(
                1,
                wgpu::BindingType::StorageTexture {
                    access: wgpu::StorageTextureAccess::WriteOnly,
                    format: wgpu::TextureFormat::Rgba8Unorm,
                    view_dimension: wgpu::TextureViewDimension::D2,
                },
            ),
        ];
        // The kernel runs the fragment code, so it sees the grid wherever the fragment
        // stage does.
        if interface.has_grid_binding() {
            entries.push(pipeline::grid_entry(wgpu::ShaderStages::COMPUTE));
        }
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("sdfc kernel"),
            entries: &entries,
        });
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("sdfc kernel"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(label),
            layout: Some(&pipeline_layout),
            module: &module,
            entry_point: Some("cs_main"),
            compilation_options: Default::default(),
            cache: None,
        });
        match pollster::block_on(scope.pop()) {
            Some(e) => Err(RenderError::Gpu(format!("{label} kernel: {e}"))),
            None => Ok(Some(Kernel { pipeline, layout })),
        }
    }

    /// The bindings of one frame: `uniforms` (with its grid buffer) and `target` (made with
    /// [`Offscreen::with_usage`]).
    pub fn bind(
        &self,
        device: &wgpu::Device,
        uniforms: &UniformBlock,
        target: &Offscreen,
    ) -> wgpu::BindGroup {
        let view = target.view();
        let mut entries = vec![
            wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.buffer().as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(&view),
            },
        ];
        if let Some(grid) = uniforms.grid_buffer() {
            entries.push(wgpu::BindGroupEntry {
                binding: GRID_BINDING,
                resource: grid.as_entire_binding(),
            });
        }
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("sdfc kernel"),
            layout: &self.layout,
            entries: &entries,
        })
    }

    /// Records one frame of `width` by `height` pixels through `bind`, writing `timestamps`
    /// around the pass where given.
    pub fn dispatch(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        bind: &wgpu::BindGroup,
        (width, height): (u32, u32),
        timestamps: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) {
        let mut pass = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor {
            label: Some("sdfc kernel"),
            timestamp_writes: timestamps,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, bind, &[]);
        pass.dispatch_workgroups(width.div_ceil(TILE), height.div_ceil(TILE), 1);
    }
}

#[cfg(test)]
mod tests {
    use super::kernel_source;

    #[test]
    fn the_fragment_entry_becomes_a_function_called_per_pixel() {
        let wgsl = "fn f() {}\n\n@fragment\nfn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {\n    return frag;\n}\n";
        let k = kernel_source(wgsl).expect("host-interface form");
        assert!(k.starts_with("fn f() {}\n\nfn fs_main(frag: vec4<f32>) -> vec4<f32> {\n"));
        assert!(k.contains("@compute @workgroup_size(8, 8)"));
        assert!(k.contains("fs_main(frag)"));
        assert!(!k.contains("@fragment\nfn fs_main"));
        wgpu::naga::front::wgsl::parse_str(&k).expect("the kernel parses");
    }

    #[test]
    fn other_forms_keep_the_fragment_pass() {
        for wgsl in [
            "fn g() {}",
            "@fragment fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> { return vec4<f32>(uv, 0.0, 1.0); }",
            "@fragment fn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec2<f32> { return p.xy; }",
            "fn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> { return p; }",
        ] {
            assert_eq!(kernel_source(wgsl), None, "{wgsl}");
        }
    }
}
