//! Compile time: parse → check → lower → validated WGSL and GLSL, per task scene and for a
//! generated scene of 10,000 primitives.

use criterion::{Criterion, criterion_group, criterion_main};
use sdfc_codegen::{Stage, Target};

fn compile(path: &str, text: &str) {
    let loaded = sdfc_scene::from_bytes(path, text.as_bytes()).expect("scene loads");
    let program = sdfc_ir::compile(&loaded).expect("scene lowers");
    for target in [Target::Wgsl, Target::Glsl330] {
        std::hint::black_box(
            sdfc_codegen::generate(&program, target, Stage::Fragment).expect("shader validates"),
        );
    }
}

/// A union of `n` spheres on a grid: the size benchmark.
pub fn spheres(n: usize) -> String {
    let side = (n as f64).cbrt().ceil() as usize;
    let items: Vec<String> = (0..n)
        .map(|i| {
            let (x, y, z) = (i % side, (i / side) % side, i / (side * side));
            format!(
                "Translate(by: ({}, {}, {}), child: Sphere(radius: 0.4))",
                x as f32 * 1.5,
                y as f32 * 1.5,
                z as f32 * 1.5
            )
        })
        .collect();
    format!("Scene(root: Union([\n{}\n]))", items.join(",\n"))
}

fn benches(c: &mut Criterion) {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/");
    for i in 1..=6 {
        let path = format!("{root}task{i}.ron");
        let text = std::fs::read_to_string(&path).unwrap();
        c.bench_function(&format!("compile task{i} (wgsl + glsl330)"), |b| {
            b.iter(|| compile(&path, &text))
        });
    }
    let big = spheres(10_000);
    let mut group = c.benchmark_group("large");
    group.sample_size(10);
    group.bench_function("compile 10000 spheres (wgsl + glsl330)", |b| {
        b.iter(|| compile("spheres.ron", &big))
    });
    group.finish();
}

criterion_group!(compile_benches, benches);
criterion_main!(compile_benches);
