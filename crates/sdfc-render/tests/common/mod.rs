//! What the GPU integration tests share. Each test binary uses part of it.
#![allow(dead_code)]

mod scenes;

use sdfc_ir::{Accel, Program};
use sdfc_render::gpu::Gpu;
use sdfc_render::{Request, View};

// Each test binary takes what it needs of these.
#[allow(unused_imports)]
pub use scenes::{ROOT, scenes};

/// The committed scene at `path` (from the repository root), compiled with the default
/// accelerations.
pub fn program(path: &str) -> Program {
    program_with(path, Accel::default())
}

/// The committed scene at `path`, compiled with `accel`.
pub fn program_with(path: &str, accel: Accel) -> Program {
    let loaded = sdfc_scene::load(&format!("{ROOT}{path}")).unwrap();
    sdfc_ir::compile_with(&loaded, accel).unwrap()
}

/// A `width` x `height` picture of `p` from its screenshot camera at `time`.
pub fn request(p: &Program, width: u32, height: u32, time: f32, view: View) -> Request {
    Request {
        width,
        height,
        camera: p.cameras[p.screenshot_camera].1,
        time,
        view,
    }
}

/// The GPU (lavapipe in CI), or `None` where [`skip_without_gpu`] allows skipping `what`.
pub fn gpu(what: &str) -> Option<Gpu> {
    match Gpu::new() {
        Ok(g) => Some(g),
        Err(e) => {
            skip_without_gpu(&e, what);
            None
        }
    }
}

/// Called when no GPU adapter could be opened (`error`): the test may then skip `what` only
/// with `SDFC_ALLOW_NO_GPU=1`, and never under CI, where every GPU test runs on lavapipe; any
/// other time it fails here.
pub fn skip_without_gpu(error: &dyn std::fmt::Display, what: &str) {
    skip_without(
        error,
        what,
        "needs a GPU adapter (install mesa-vulkan-drivers for lavapipe)",
    );
}

/// The same rule for any missing device: `what` may skip (saying why) only with
/// `SDFC_ALLOW_NO_GPU=1` and outside CI; otherwise the test fails with `error` and `needs`,
/// what would let it run.
pub fn skip_without(error: &dyn std::fmt::Display, what: &str, needs: &str) {
    let allowed = std::env::var("SDFC_ALLOW_NO_GPU").is_ok_and(|v| v == "1")
        && std::env::var_os("CI").is_none();
    assert!(allowed, "{error}: {what} {needs}");
    eprintln!("skipping {what}: {error}");
}

/// A union of 400 instances of every kind a grid record holds (balls, turned boxes, scaled
/// and painted cubes) on a lattice, beside a ground plane, lit with soft shadows.
pub fn crowd() -> Program {
    let mut children = vec!["Material(name: \"ground\", child: Plane(offset: -1))".to_string()];
    for i in 0..400 {
        let (x, z) = ((i % 20) as f32 * 1.4 - 13.3, (i / 20) as f32 * 1.4 - 13.3);
        let shape = match i % 4 {
            0 => "Sphere(radius: 0.55)".to_string(),
            1 => format!(
                "Rotate(euler: ({}, {}, 0), child: Box(half_size: (0.5, 0.3, 0.4)))",
                i * 7 % 90,
                i * 13 % 90
            ),
            2 => "Material(name: \"red\", child: Scale(by: 0.4, child: Box(half_size: 1)))"
                .to_string(),
            _ => "Material(name: \"gold\", child: Sphere(radius: 0.4))".to_string(),
        };
        let y = (i % 3) as f32 * 0.3;
        children.push(format!("Translate(by: ({x}, {y}, {z}), child: {shape})"));
    }
    let src = format!(
        "Scene(name: \"crowd\", root: Union([{}]), materials: {{\"red\": (color: (0.9, 0.2, \
         0.2)), \"gold\": (color: (0.9, 0.7, 0.2), specular: 0.6), \"ground\": (color: (0.5, \
         0.5, 0.5))}}, lights: [Directional(direction: (-0.4, -1, -0.3), shadow: Soft(k: 16))], \
         cameras: {{\"view\": (position: (0, 12, 22), target: (0, 0, 0))}}, camera: \"view\")",
        children.join(", ")
    );
    let loaded = sdfc_scene::from_bytes("crowd.ron", src.as_bytes()).unwrap();
    sdfc_ir::compile_with(&loaded, Accel::default()).unwrap()
}
