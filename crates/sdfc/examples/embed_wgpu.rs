//! Drawing sdfc's generated WGSL with a wgpu device of your own, headless: the host interface
//! is a full-screen triangle (`vs_main`, three vertices, no buffers), `fs_main`, and one
//! uniform buffer at group 0, binding 0 whose layout is [`sdfc::Uniforms`].
//!
//! `cargo run -p sdfc --example embed_wgpu` writes nothing; it prints the picture's mean colour
//! and how far it is from sdfc's own CPU renderer. Without a GPU (or lavapipe) it says so and
//! exits 0.

use sdfc::{Accel, Device, RenderOptions, Scene, Stage, Target};

const SCENE: &str = r#"Scene(
    name: "Embedded",
    root: Union([
        Translate(by: (0, 0.2, 0), child: Sphere(radius: 1)),
        Plane(normal: (0, 1, 0), offset: -1),
    ]),
)"#;

const WIDTH: u32 = 64;
const HEIGHT: u32 = 48;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    run().map(|_| ())
}

/// Draws the scene on the first adapter wgpu finds and checks it against the CPU renderer;
/// `false` when there is no adapter to draw on.
pub fn run() -> Result<bool, Box<dyn std::error::Error>> {
    let compiled = Scene::parse("embedded.ron", SCENE)?.compile(Accel::default())?;
    let wgsl = compiled.shader(Target::Wgsl, Stage::Fragment)?;
    let options = RenderOptions::new(WIDTH, HEIGHT);
    // The uniform block, typed: filled by the library for this size and the scene's camera.
    let uniforms = compiled.uniforms(&options);

    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY),
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    let adapter = match pollster::block_on(instance.request_adapter(&Default::default())) {
        Ok(adapter) => adapter,
        Err(e) => {
            println!("no GPU adapter ({e}); nothing to draw here");
            return Ok(false);
        }
    };
    let (device, queue) = pollster::block_on(adapter.request_device(&Default::default()))?;

    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("scene"),
        source: wgpu::ShaderSource::Wgsl(wgsl.into()),
    });
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("sdfc uniforms"),
        size: std::mem::size_of::<sdfc::Uniforms>() as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&buffer, 0, bytemuck::bytes_of(&uniforms));
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: None,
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
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: None,
        layout: &layout,
        entries: &[wgpu::BindGroupEntry {
            binding: 0,
            resource: buffer.as_entire_binding(),
        }],
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("scene"),
        layout: Some(
            &device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: None,
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            }),
        ),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: None,
        multisample: wgpu::MultisampleState::default(),
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::TextureFormat::Rgba8Unorm.into())],
        }),
        multiview_mask: None,
        cache: None,
    });

    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: None,
        size: wgpu::Extent3d {
            width: WIDTH,
            height: HEIGHT,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: wgpu::TextureFormat::Rgba8Unorm,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    // Rows of a texture copy are padded to 256 bytes.
    let row = (WIDTH * 4).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
        * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: (row * HEIGHT) as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let view = texture.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        // The full-screen triangle: the vertex shader makes it from the vertex index.
        pass.draw(0..3, 0..1);
    }
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: &texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &readback,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(HEIGHT),
            },
        },
        texture.size(),
    );
    queue.submit([encoder.finish()]);
    readback
        .slice(..)
        .map_async(wgpu::MapMode::Read, |r| r.expect("the readback maps"));
    device.poll(wgpu::PollType::wait_indefinitely())?;
    let padded = readback.slice(..).get_mapped_range()?.to_vec();
    let rgba: Vec<u8> = padded
        .chunks_exact(row as usize)
        .flat_map(|r| r[..(WIDTH * 4) as usize].to_vec())
        .collect();

    // The same picture from sdfc's CPU renderer, the test suite's oracle.
    let cpu = compiled.render(&options.device(Device::Cpu))?;
    let differ = rgba
        .iter()
        .zip(&cpu.rgba)
        .filter(|(a, b)| a.abs_diff(**b) > 8)
        .count();
    let mean = |c: usize| {
        rgba.iter()
            .skip(c)
            .step_by(4)
            .map(|&v| v as f64)
            .sum::<f64>()
            / (WIDTH * HEIGHT) as f64
    };
    println!(
        "{}: {WIDTH}x{HEIGHT}, mean colour ({:.0}, {:.0}, {:.0}); {differ} of {} channels differ from the CPU renderer by more than 8",
        adapter.get_info().name,
        mean(0),
        mean(1),
        mean(2),
        rgba.len()
    );
    // A wrong uniform layout (or entry point) shows as a different picture, not an error.
    if differ * 100 > rgba.len() {
        return Err(format!("{differ} channels differ from the CPU renderer").into());
    }
    Ok(true)
}
