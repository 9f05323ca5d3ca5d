//! The host interface's uniform block (docs/host-interface.md): 48 bytes, the same layout
//! for WGSL and GLSL 4.50 (std140). [`Uniforms`] is the one definition; [`LAYOUT`] is its
//! description, derived from it, against which `tests/host_interface.rs` checks the
//! generated shaders of every target (through naga) and the documentation's table.

use std::mem::offset_of;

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

/// The type of one member of the block.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A 32-bit float.
    F32,
    /// A 32-bit signed integer.
    I32,
    /// Two 32-bit floats.
    Vec2F32,
    /// Three 32-bit floats.
    Vec3F32,
}

impl Kind {
    /// Its size in bytes.
    pub const fn size(self) -> usize {
        match self {
            Kind::F32 | Kind::I32 => 4,
            Kind::Vec2F32 => 8,
            Kind::Vec3F32 => 12,
        }
    }

    /// Its name in GLSL (`vec3`).
    pub fn glsl(self) -> &'static str {
        match self {
            Kind::F32 => "float",
            Kind::I32 => "int",
            Kind::Vec2F32 => "vec2",
            Kind::Vec3F32 => "vec3",
        }
    }
}

/// One member of the block, as each shading language names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Member {
    /// The field of the WGSL struct `Uniforms`.
    pub wgsl: &'static str,
    /// The GLSL uniform (a member of the 4.50 block, a plain uniform in 3.30 and ES 3.00);
    /// `None` for padding, which GLSL leaves to std140.
    pub glsl: Option<&'static str>,
    /// Its byte offset in the buffer.
    pub offset: usize,
    /// Its type.
    pub kind: Kind,
}

/// One row of [`LAYOUT`] from the Rust field, whose offset it takes: WGSL names the member
/// after the field and GLSL prefixes `u_`; padding has a WGSL name of its own and no GLSL one.
macro_rules! member {
    ($field:ident, $kind:ident) => {
        Member {
            wgsl: stringify!($field),
            glsl: Some(concat!("u_", stringify!($field))),
            offset: offset_of!(Uniforms, $field),
            kind: Kind::$kind,
        }
    };
    ($field:ident as padding $wgsl:literal, $kind:ident) => {
        Member {
            wgsl: $wgsl,
            glsl: None,
            offset: offset_of!(Uniforms, $field),
            kind: Kind::$kind,
        }
    };
}

/// [`Uniforms`] member by member, in memory order; the offsets are the Rust struct's own.
pub const LAYOUT: [Member; 7] = [
    member!(resolution, Vec2F32),
    member!(time, F32),
    member!(view_mode, I32),
    member!(camera_position, Vec3F32),
    member!(fov_y, F32),
    member!(camera_target, Vec3F32),
    member!(pad as padding "_pad", F32),
];

// The members tile the struct with no gap and no overlap, so the table is the whole layout.
const _: () = {
    let mut end = 0;
    let mut i = 0;
    while i < LAYOUT.len() {
        assert!(LAYOUT[i].offset == end);
        end += LAYOUT[i].kind.size();
        i += 1;
    }
    assert!(end == std::mem::size_of::<Uniforms>() && end == 48);
};
