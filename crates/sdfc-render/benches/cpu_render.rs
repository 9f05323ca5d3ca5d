//! The CPU renderer on each task scene at 160x120 (the size the tests render at).

use criterion::{Criterion, criterion_group, criterion_main};
use sdfc_render::{Request, View, cpu};

fn benches(c: &mut Criterion) {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/");
    let mut group = c.benchmark_group("cpu render 160x120");
    group.sample_size(10);
    for i in 1..=6 {
        let loaded = sdfc_scene::load(&format!("{root}task{i}.ron")).expect("scene loads");
        let program = sdfc_ir::compile(&loaded).expect("scene lowers");
        let req = Request {
            width: 160,
            height: 120,
            camera: program.cameras[program.screenshot_camera].1,
            time: 0.0,
            view: View::Shaded,
        };
        group.bench_function(format!("task{i}"), |b| {
            b.iter(|| std::hint::black_box(cpu::render(&program, &req)))
        });
    }
    group.finish();
}

criterion_group!(cpu_benches, benches);
criterion_main!(cpu_benches);
