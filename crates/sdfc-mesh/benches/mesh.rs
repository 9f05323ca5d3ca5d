//! Task 2's shapes at 256 cells along the longest side: the octree against the uniform grid
//! of the same dual contouring (`cargo bench -p sdfc-mesh`). Peak memory is measured per
//! process by `examples/measure.rs`; docs/performance.md has both.

use criterion::{Criterion, criterion_group, criterion_main};
use sdfc_mesh::{Resolution, SceneField, Strategy};

fn task2(c: &mut Criterion) {
    let text = include_str!("../../../scenes/task2.ron");
    let loaded =
        sdfc_scene::from_bytes("scenes/task2.ron", text.as_bytes()).expect("task 2 parses");
    let accel = sdfc_ir::Accel {
        bounds: true,
        ..sdfc_ir::Accel::default()
    };
    let program = sdfc_ir::compile_with(&loaded, accel).expect("task 2 compiles");
    let region = sdfc_mesh::bound(&program, program.root).expect("task 2 is bounded");
    let field = SceneField::root(&program, 0.0);
    let mut group = c.benchmark_group("task2_256");
    group.sample_size(10);
    for strategy in [Strategy::Adaptive, Strategy::Uniform] {
        group.bench_function(format!("{strategy:?}").to_lowercase(), |b| {
            b.iter(|| {
                sdfc_mesh::mesh(&field, region, Resolution::Cells(256), strategy).expect("a mesh")
            })
        });
    }
    group.finish();
}

criterion_group!(benches, task2);
criterion_main!(benches);
