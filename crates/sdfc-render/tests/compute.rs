//! The compute kernel draws the same picture as the fragment pass, for every scene, view and
//! hand-written reference shader; on lavapipe in CI.

mod common;

use sdfc_render::View;
use sdfc_render::gpu::{Pass, ShaderPath};

use common::{ROOT, program, scenes};

/// The largest difference of one channel between two RGBA images.
fn max_channel_difference(a: &[u8], b: &[u8]) -> u8 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| x.abs_diff(*y))
        .max()
        .unwrap_or(0)
}

#[test]
fn the_kernel_and_the_fragment_pass_draw_the_same_picture() {
    let Some(gpu) = common::gpu("the compute kernel") else {
        return;
    };
    for scene in scenes() {
        let p = program(&scene);
        for view in [View::Shaded, View::Steps] {
            // An odd size, so the last workgroups hang over the edges.
            let req = common::request(&p, 83, 61, 0.4, view);
            let draw = |pass| {
                let prepared = gpu.prepare(&p, ShaderPath::Wgsl).unwrap();
                let prepared = prepared.with_pass(pass).unwrap();
                (prepared.pass_name(), prepared.render(&req).unwrap())
            };
            let (fragment, f) = draw(Pass::Fragment);
            let (compute, c) = draw(Pass::Compute);
            assert_eq!((fragment, compute), ("fragment", "compute"));
            // The same function at the same pixel centres: at most a rounding step apart.
            let d = max_channel_difference(&f.rgba, &c.rgba);
            assert!(d <= 1, "{scene} {view:?}: a channel differs by {d}");
        }
    }
}

#[test]
fn hand_written_shaders_run_as_kernels_too() {
    let Some(gpu) = common::gpu("the compute kernel") else {
        return;
    };
    for t in 1..=6 {
        let path = format!("{ROOT}benches/reference/task{t}.wgsl");
        let source = std::fs::read_to_string(&path).unwrap();
        let p = program(&format!("scenes/task{t}.ron"));
        let req = common::request(&p, 64, 48, 0.0, View::Shaded);
        let draw = |pass| {
            let prepared = gpu.prepare_wgsl(&source, &path).unwrap();
            prepared.with_pass(pass).unwrap().render(&req).unwrap()
        };
        let d = max_channel_difference(&draw(Pass::Fragment).rgba, &draw(Pass::Compute).rgba);
        assert!(d <= 1, "task{t}'s reference: a channel differs by {d}");
    }
}
