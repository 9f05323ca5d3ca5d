//! Golden images of the six tasks (160x120, committed under tests/golden), compared with a
//! tolerance against both renderers. Regenerate after an intended change with
//! `SDFC_UPDATE_GOLDEN=1 cargo test -p sdfc-render --test golden` and review the pictures.

mod common;

use sdfc_render::compare::compare;
use sdfc_render::gpu::{Gpu, ShaderPath};
use sdfc_render::{View, cpu, png};

use common::ROOT;

#[test]
fn six_tasks_match_their_golden_images() {
    let update = std::env::var("SDFC_UPDATE_GOLDEN").is_ok_and(|v| v == "1");
    let gpu = Gpu::new();
    if gpu.is_err() {
        common::skip_without_gpu(gpu.as_ref().err().unwrap(), "the golden images");
    }
    for i in 1..=6 {
        let p = common::program(&format!("scenes/task{i}.ron"));
        let req = common::request(&p, 160, 120, 0.0, View::Shaded);
        let cpu_img = cpu::render(&p, &req);
        let path = format!("{ROOT}tests/golden/task{i}.png");
        if update {
            std::fs::create_dir_all(format!("{ROOT}tests/golden")).unwrap();
            png::write(&cpu_img, &path).unwrap();
        }
        let (w, h, golden) = png::read(&path)
            .unwrap_or_else(|e| panic!("{e}: regenerate with SDFC_UPDATE_GOLDEN=1"));
        assert_eq!((w, h), (160, 120), "{path}");
        let d = compare(&cpu_img.rgba, &golden);
        assert!(
            d.within_tolerance(),
            "task {i}: CPU render differs from {path}: {d:?}"
        );
        if let Ok(gpu) = &gpu {
            let img = gpu
                .prepare(&p, ShaderPath::Wgsl)
                .unwrap()
                .render(&req)
                .unwrap();
            let d = compare(&img.rgba, &golden);
            assert!(
                d.within_tolerance(),
                "task {i}: GPU render differs from {path}: {d:?}"
            );
        }
    }
}
