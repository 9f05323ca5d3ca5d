//! The shaders this crate draws with, compiled from scenes/*.ron by build.rs.

/// The ball's ray-marching module (WGSL: `vs_main`, `fs_main`, one 48-byte uniform block).
pub const BALL_WGSL: &str = include_str!(concat!(env!("OUT_DIR"), "/ball.wgsl"));
