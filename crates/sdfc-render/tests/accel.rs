//! Every acceleration keeps the picture: for each scene, the CPU twin of the accelerated
//! shader renders the naive renderer's image within the GPU/CPU tolerance, pass by pass and
//! all together, and takes fewer primary steps where the issue promises it.

mod common;

use common::{program_with, request, scenes};
use sdfc_ir::Accel;
use sdfc_render::compare::{Difference, compare};
use sdfc_render::{View, cpu};

/// Each acceleration alone, and the default set.
fn variants() -> Vec<(&'static str, Accel)> {
    let one = |f: fn(&mut Accel)| {
        let mut a = Accel::naive();
        f(&mut a);
        a
    };
    vec![
        ("bounds", one(|a| a.bounds = true)),
        ("clip", one(|a| a.clip = true)),
        ("relax", one(|a| a.relax = 1.5)),
        ("tetra", one(|a| a.tetra = true)),
        ("shadow", one(|a| a.shadow_exit = true)),
        ("default", Accel::default()),
    ]
}

/// Renders `scene` naive and with `accel` at 160x120; the difference and both mean steps.
fn check(scene: &str, accel: Accel) -> (Difference, f64, f64) {
    let naive = program_with(scene, Accel::naive());
    let fast = program_with(scene, accel);
    let req = request(&naive, 160, 120, 0.4, View::Shaded);
    let a = cpu::render(&naive, &req);
    let b = cpu::render(&fast, &req);
    (compare(&a.rgba, &b.rgba), a.stats.mean, b.stats.mean)
}

#[test]
fn every_acceleration_keeps_every_scenes_picture() {
    let mut failures = vec![];
    for scene in scenes() {
        for (name, accel) in variants() {
            let (d, naive_steps, steps) = check(&scene, accel);
            eprintln!(
                "{scene:32} {name:8} over {:.4} mean {:.4} steps {naive_steps:.1} -> {steps:.1}",
                d.fraction_over, d.mean
            );
            if !d.within_tolerance() {
                failures.push(format!("{scene} with {name}: {d:?}"));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "pictures changed:\n{}",
        failures.join("\n")
    );
}

/// The pixel cone is opt-in: it keeps the picture of bounded objects, but moves grazing hits
/// on ground planes and repetitions too much (see docs/performance.md).
#[test]
fn the_pixel_cone_keeps_the_picture_of_bounded_objects() {
    let cone = Accel {
        cone: sdfc_ir::DEFAULT_CONE,
        ..Default::default()
    };
    for scene in [
        "scenes/task1.ron",
        "scenes/task2.ron",
        "scenes/appendix/exact_vs_cheap_box.ron",
        "scenes/appendix/rounded_box.ron",
    ] {
        let (d, _, _) = check(scene, cone);
        assert!(d.within_tolerance(), "{scene}: {d:?}");
    }
}

/// Task 6's rays graze an infinite field; the verified over-relaxation, going on from its
/// rejected samples, halves its steps too (0.47x at this size).
#[test]
fn the_default_accelerations_halve_the_primary_steps_of_every_task() {
    for i in 1..=6 {
        let (_, naive, fast) = check(&format!("scenes/task{i}.ron"), Accel::default());
        assert!(
            fast <= 0.5 * naive,
            "task {i}: {fast:.2} mean steps accelerated vs {naive:.2} naive"
        );
    }
}

/// The baked grid keeps the picture of scenes large enough to get one: the CPU renderer walks
/// it (the field is the flat union's inside the grid, a bound outside it, which soft shadows
/// and the crowd's ground read too).
#[test]
fn the_grid_keeps_the_picture_of_many_instances() {
    let flat = Accel {
        grid: false,
        ..Default::default()
    };
    let spheres = "scenes/bench/spheres_100.ron";
    assert_eq!(program_with(spheres, Accel::default()).grids.len(), 1);
    for base in [Accel::naive(), flat] {
        let (d, _, _) = check(spheres, Accel { grid: true, ..base });
        assert!(d.within_tolerance(), "{base} with grid: {d:?}");
    }
    let crowd = common::crowd();
    assert_eq!(crowd.grids.len(), 1, "the crowd gets no grid");
    let mut without = crowd.clone();
    without.grids.clear();
    let req = request(&crowd, 160, 120, 0.4, View::Shaded);
    let d = compare(
        &cpu::render(&without, &req).rgba,
        &cpu::render(&crowd, &req).rgba,
    );
    eprintln!("the crowd with and without its grid: {d:?}");
    assert!(d.within_tolerance(), "the crowd with its grid: {d:?}");
}

/// Mean absolute error per channel (0..255) against the truth, a 4x4-supersampled naive render
/// box-filtered down to `w` x `h`: of the naive 1-sample render and of `accel`'s.
fn errors_against_the_truth(scene: &str, accel: Accel, w: u32, h: u32) -> (f64, f64) {
    let naive = program_with(scene, Accel::naive());
    let big = cpu::render(&naive, &request(&naive, 4 * w, 4 * h, 0.4, View::Shaded));
    // The truth, unquantised: RGB of each pixel, the mean of its 16 samples.
    let truth: Vec<f64> = (0..w * h * 3)
        .map(|i| {
            let (c, px) = (i % 3, i / 3);
            let (x, y) = ((px % w) * 4, (px / w) * 4);
            let sum: u32 = (0..16)
                .map(|j| big.rgba[(((y + j / 4) * 4 * w + x + j % 4) * 4 + c) as usize] as u32)
                .sum();
            sum as f64 / 16.0
        })
        .collect();
    let error = |img: &sdfc_render::Image| {
        let rgb = img.rgba.chunks(4).flat_map(|p| &p[..3]);
        let sum: f64 = rgb.zip(&truth).map(|(&v, &t)| (v as f64 - t).abs()).sum();
        sum / truth.len() as f64
    };
    let req = request(&naive, w, h, 0.4, View::Shaded);
    let fast = program_with(scene, accel);
    (
        error(&cpu::render(&naive, &req)),
        error(&cpu::render(&fast, &req)),
    )
}

/// Issue 13's rule for an acceleration that moves sub-pixel detail: its picture is no farther
/// from the truth than the naive 1-sample render's (within 1%, the noise of shading the same
/// hits with tetrahedral instead of central-difference normals).
#[test]
fn the_default_accelerations_are_as_close_to_the_truth_as_naive() {
    for i in 1..=6 {
        let scene = format!("scenes/task{i}.ron");
        let (naive, fast) = errors_against_the_truth(&scene, Accel::default(), 160, 120);
        eprintln!("task {i}: error {fast:.3} accelerated vs {naive:.3} naive");
        assert!(
            fast <= naive * 1.01,
            "task {i}: error {fast:.3} against the truth, naive {naive:.3}"
        );
    }
}
