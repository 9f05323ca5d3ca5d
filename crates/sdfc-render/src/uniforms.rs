//! The host interface's uniform block as bytes (docs/host-interface.md): 48 bytes, the same
//! layout for WGSL and GLSL 4.50 (std140).

use crate::Request;

/// The uniform block.
#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Uniforms {
    /// Viewport size in pixels.
    pub resolution: [f32; 2],
    /// Seconds.
    pub time: f32,
    /// 0 shaded, 1 step count.
    pub view_mode: i32,
    /// The eye.
    pub camera_position: [f32; 3],
    /// Vertical field of view, radians.
    pub fov_y: f32,
    /// The point looked at.
    pub camera_target: [f32; 3],
    /// Padding to 48 bytes.
    pub pad: f32,
}

impl Uniforms {
    /// The uniforms for one request.
    pub fn new(r: &Request) -> Self {
        Uniforms {
            resolution: [r.width as f32, r.height as f32],
            time: r.time,
            view_mode: r.view.mode(),
            camera_position: r.camera.position,
            fov_y: r.camera.fov_y,
            camera_target: r.camera.target,
            pad: 0.0,
        }
    }
}

const _: () = assert!(std::mem::size_of::<Uniforms>() == 48);
