//! The hand-written reference shaders under benches/reference (the "human anchor" that
//! sdfc's generated shaders are benchmarked against) follow the host interface and draw the
//! same picture as the generated shader of their tick task, within the image tolerance.
//! Each is plain sphere tracing, so it also takes the steps of the generated shader with
//! every acceleration off.

mod common;

use sdfc_ir::Accel;
use sdfc_render::compare::{Difference, compare};
use sdfc_render::gpu::{Gpu, ShaderPath};
use sdfc_render::{StepStats, View};

use common::ROOT;

/// One row per tick task: its scene and the hand-written shader that solves it.
const TASKS: [(&str, &str); 6] = [
    ("scenes/task1.ron", "benches/reference/task1.wgsl"),
    ("scenes/task2.ron", "benches/reference/task2.wgsl"),
    ("scenes/task3.ron", "benches/reference/task3.wgsl"),
    ("scenes/task4.ron", "benches/reference/task4.wgsl"),
    ("scenes/task5.ron", "benches/reference/task5.wgsl"),
    ("scenes/task6.ron", "benches/reference/task6.wgsl"),
];

/// How one reference shader compares with sdfc's WGSL for its scene.
#[derive(Debug)]
struct Row {
    /// The reference's picture against the generated shader's.
    picture: Difference,
    /// The reference's picture against the generated shader's with `Accel::naive()`.
    naive_picture: Difference,
    /// Primary-ray steps of the reference: statistics, the fewest any pixel took, and the
    /// scene's MAX_STEPS.
    steps: StepStats,
    min_steps: f32,
    max_steps: u32,
    /// Primary-ray steps of the generated shader, and of it with `Accel::naive()`.
    generated_steps: StepStats,
    naive_steps: StepStats,
}

/// Renders `scene` at its screenshot camera with the hand-written `shader` and with sdfc's
/// WGSL (as compiled, and with every acceleration off).
fn reference_vs_generated(gpu: &Gpu, scene: &str, shader: &str) -> Row {
    let p = common::program(scene);
    let mut naive = p.clone();
    naive.accel = Accel::naive();
    let req = common::request(&p, 160, 120, 0.0, View::Shaded);
    let source = std::fs::read_to_string(format!("{ROOT}{shader}")).unwrap();
    let reference = gpu
        .prepare_wgsl(&source, shader)
        .unwrap_or_else(|e| panic!("{e}"));
    let image = reference.render(&req).unwrap();
    let steps = reference.step_counts(&req).unwrap();
    let render = |p| {
        gpu.prepare(p, ShaderPath::Wgsl)
            .unwrap()
            .render(&req)
            .unwrap()
    };
    let (generated, naive) = (render(&p), render(&naive));
    Row {
        picture: compare(&generated.rgba, &image.rgba),
        naive_picture: compare(&naive.rgba, &image.rgba),
        steps: StepStats::of(&steps),
        min_steps: steps.iter().fold(f32::INFINITY, |a, &b| a.min(b)),
        max_steps: p.settings.max_steps,
        generated_steps: generated.stats,
        naive_steps: naive.stats,
    }
}

#[test]
fn reference_shaders_draw_the_generated_pictures() {
    let Some(gpu) = common::gpu("the reference shaders") else {
        return;
    };
    let mut failures = vec![];
    for (scene, shader) in TASKS {
        let row = reference_vs_generated(&gpu, scene, shader);
        eprintln!(
            "{shader}: vs generated {:?}, vs naive {:?}; mean steps {:.2} (generated {:.2}, naive {:.2})",
            row.picture,
            row.naive_picture,
            row.steps.mean,
            row.generated_steps.mean,
            row.naive_steps.mean
        );
        let checks = [
            (
                row.picture.within_tolerance(),
                "draws the generated picture",
            ),
            (
                row.naive_picture.within_tolerance(),
                "draws the picture of the generated shader without accelerations",
            ),
            (
                row.min_steps >= 1.0 && row.steps.max <= row.max_steps,
                "takes 1 to MAX_STEPS steps on every ray",
            ),
            (row.steps.mean >= 1.0, "takes at least one step on average"),
            (
                (row.steps.mean - row.naive_steps.mean).abs() <= 0.02 * row.naive_steps.mean,
                "takes the steps of plain sphere tracing (the naive generated shader's, ±2%)",
            ),
        ];
        for (ok, what) in checks {
            if !ok {
                failures.push(format!("{shader} {what}: {row:?}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
