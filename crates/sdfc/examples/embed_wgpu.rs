//! Drawing sdfc's generated WGSL with a wgpu device of your own, headless: the host interface
//! is a full-screen triangle (`vs_main`, three vertices, no buffers), `fs_main`, one uniform
//! buffer at group 0, binding 0 whose layout is [`sdfc::Uniforms`], and, for a scene compiled
//! with baked grids, their words in a storage buffer at binding 2. The device is yours; the
//! pipeline, the bindings, the pass and the readback come from [`sdfc::host`].
//!
//! `cargo run -p sdfc --example embed_wgpu` writes nothing; it prints the picture's mean colour
//! and how far it is from sdfc's own CPU renderer. Without a GPU (or lavapipe) it says so and
//! exits 0.

use sdfc::{Accel, Device, RenderOptions, Scene, Stage, Target, host};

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

    // The host interface on this device: one uniform buffer at group 0, binding 0, the baked
    // grids' words at binding 2 (none for this scene, which is too small to get a grid), and
    // a pipeline of the module's `vs_main` and `fs_main`.
    let interface = host::Interface::new(&device);
    let pipeline = interface.wgsl(&wgsl, wgpu::TextureFormat::Rgba8Unorm)?;
    let block = interface.bindings(&compiled.grid_data())?;
    block.write(&queue, &uniforms);

    // One frame: the full-screen triangle (3 vertices, no buffers), copied out and read back.
    let target = host::Offscreen::new(&device, WIDTH, HEIGHT, wgpu::TextureFormat::Rgba8Unorm);
    let mut encoder = device.create_command_encoder(&Default::default());
    host::draw(&mut encoder, &target.view(), &pipeline, &block, None);
    target.copy(&mut encoder);
    queue.submit([encoder.finish()]);
    let rgba = target.read(&device, None)?;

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
