//! What the randomised and field tests share (sdfc-render's property test includes this file
//! by path). Each test binary uses part of it.
#![allow(dead_code)]

use glam::Vec3;
use proptest::prelude::*;
use sdfc_ir::{Options, Program, lower};

/// The number of cases: `default`, or `PROPTEST_CASES` for the long exploration run.
pub fn cases(default: u32) -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Points with each coordinate in `-half..half` of its axis.
pub fn point(half: Vec3) -> impl Strategy<Value = Vec3> {
    (-half.x..half.x, -half.y..half.y, -half.z..half.z).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

/// `Scene(root: ROOT)` lowered, folded or not; panics with the root on a diagnostic.
pub fn root(root: &str, optimize: bool) -> Program {
    let options = Options {
        optimize,
        ..Default::default()
    };
    lowered(&format!("Scene(root: {root})"), options).unwrap_or_else(|e| panic!("{root}: {e}"))
}

/// The scene `src` (which must parse and check) lowered with `options`, or lowering's
/// diagnostics.
pub fn lowered(src: &str, options: Options) -> Result<Program, String> {
    let scene = sdfc_scene::parse_str(src)
        .unwrap_or_else(|e| panic!("the scene does not parse: {e:?}\n{src}"));
    lower(&scene, "t.ron", src, "t", options).map_err(|e| format!("{e:?}"))
}
