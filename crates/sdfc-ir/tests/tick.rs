//! The appendix scenes are the tick's own formulas: each one's field agrees in sign with the
//! tick's GLSL, ported as written, at every sample point away from the surface.

use glam::{Vec2, Vec3};
use sdfc_ir::eval::Frame;
use std::f32::consts::PI;

fn scene(file: &str) -> sdfc_ir::Program {
    let path = format!(
        "{}/../../scenes/appendix/{file}",
        env!("CARGO_MANIFEST_DIR")
    );
    let loaded = sdfc_scene::load(&path).unwrap_or_else(|e| panic!("{path}: {e:?}"));
    sdfc_ir::compile(&loaded).unwrap_or_else(|e| panic!("{path}: {e:?}"))
}

/// The tick's Appendix A box, `torus` (horizontal) and Appendix C `twistedTorus`.
fn tick_box(p: Vec3) -> f32 {
    let d = p.abs() - Vec3::ONE;
    d.x.max(d.y.max(d.z)).min(0.0) + d.max(Vec3::ZERO).length()
}

fn tick_torus(p: Vec3, big_r: f32, r: f32) -> f32 {
    Vec2::new(Vec2::new(p.x, p.z).length() - big_r, p.y).length() - r
}

fn twisted_torus(pt: Vec3, big_r: f32, r: f32, current_time: f32) -> f32 {
    let t = current_time.sin() * ((big_r + r) * (big_r + r) - pt.x * pt.x) * PI / 8.0;
    let pt = Vec3::new(
        pt.x,
        pt.y * t.cos() + pt.z * t.sin(),
        -pt.y * t.sin() + pt.z * t.cos(),
    );
    tick_torus(pt, big_r, r) / 5.0
}

/// Appendix B's `tallTaperedTwist`.
fn tall_tapered_twist(pt: Vec3) -> f32 {
    let twisted_box = |pt: Vec3| {
        let t = pt.y * PI;
        tick_box(Vec3::new(
            pt.x * t.cos() + pt.z * t.sin(),
            pt.y,
            -pt.x * t.sin() + pt.z * t.cos(),
        )) / (2.0 * 2f32.sqrt())
    };
    let tapered_twist = |mut pt: Vec3| {
        pt.x *= pt.y + 2.0;
        pt.z *= pt.y + 2.0;
        twisted_box(pt) / 1.25
    };
    tapered_twist(Vec3::new(pt.x, (pt.y - 3.0) * 0.25, pt.z))
}

/// Compares signs on a grid over `lo..hi`, skipping points within `margin` of the tick's
/// surface (where rounding may flip either side).
fn agree(file: &str, times: &[f32], lo: Vec3, hi: Vec3, tick: impl Fn(Vec3, f32) -> f32) {
    let p = scene(file);
    const N: usize = 24;
    for &t in times {
        let frame = Frame::new(&p, t);
        let (mut checked, mut wrong) = (0, vec![]);
        for i in 0..N * N * N {
            let f =
                Vec3::new((i % N) as f32, (i / N % N) as f32, (i / N / N) as f32) / (N - 1) as f32;
            let x = lo + (hi - lo) * f;
            let want = tick(x, t);
            if want.abs() < 0.01 {
                continue;
            }
            checked += 1;
            let got = frame.distance(x);
            if got.signum() != want.signum() {
                wrong.push((x, got, want));
            }
        }
        assert!(checked > 1000, "{file}: too few points checked");
        assert!(
            wrong.is_empty(),
            "{file} at time {t}: {} of {checked} points disagree in sign with the tick, e.g. {:?}",
            wrong.len(),
            &wrong[..wrong.len().min(3)]
        );
    }
}

#[test]
fn appendix_c_is_the_ticks_twisted_torus_at_every_time() {
    agree(
        "twisted_torus.ron",
        &[0.0, 0.5, 1.3, 2.0, 3.7, 5.0],
        Vec3::splat(-4.5),
        Vec3::splat(4.5),
        |p, t| twisted_torus(p, 3.0, 1.0, t),
    );
}

#[test]
fn appendix_b_is_the_ticks_tall_tapered_twist() {
    agree(
        "unicorn_horn.ron",
        &[0.0],
        Vec3::new(-2.0, -2.0, -2.0),
        Vec3::new(2.0, 8.0, 2.0),
        |p, _| tall_tapered_twist(p),
    );
}
