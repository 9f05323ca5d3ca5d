//! Hermite data of a sign-changing edge: where the surface crosses it, and the normal there.

use glam::Vec3;

use crate::field::Field;

/// Most refinement steps of a crossing. Illinois false position converges superlinearly on
/// smooth fields, which stop within a few steps; a kinked field (a corrected warp) keeps its
/// bracket shrinking until this.
const STEPS: usize = 12;

/// A surface point and its unit normal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Hermite {
    /// Where the surface crosses the edge.
    pub p: Vec3,
    /// The field's unit gradient there.
    pub n: Vec3,
}

/// Whether a field value counts as inside (zero is outside, consistently everywhere).
pub(crate) fn inside(d: f32) -> bool {
    d < 0.0
}

/// The crossing on the edge from `a` (value `fa`) to `b` (value `fb`), whose signs differ.
pub(crate) fn crossing(field: &dyn Field, a: Vec3, fa: f32, b: Vec3, fb: f32, h: f32) -> Hermite {
    // The bracket [t0, t1], the true value at t0, and the weights false position uses.
    let (mut t0, mut v0, mut t1) = (0.0f32, fa, 1.0f32);
    let (mut w0, mut w1) = (fa, fb);
    let mut side = 0i8;
    let mut best = if fa.abs() <= fb.abs() {
        (0.0, fa)
    } else {
        (1.0, fb)
    };
    for _ in 0..STEPS {
        let t = (t0 + (t1 - t0) * w0 / (w0 - w1)).clamp(t0, t1);
        let ft = field.distance(a.lerp(b, t));
        if ft.abs() < best.1.abs() {
            best = (t, ft);
        }
        // Close enough that the rest is rounding: flat faces stop after one step.
        if ft.abs() <= h * 1e-5 {
            break;
        }
        if inside(ft) == inside(v0) {
            (t0, v0, w0) = (t, ft, ft);
            // Illinois: the end kept twice in a row has its weight halved, so it is let go.
            if side == -1 {
                w1 *= 0.5;
            }
            side = -1;
        } else {
            (t1, w1) = (t, ft);
            if side == 1 {
                w0 *= 0.5;
            }
            side = 1;
        }
    }
    let p = a.lerp(b, best.0);
    let fallback = (b - a) * if inside(fa) { 1.0 } else { -1.0 };
    Hermite {
        p,
        n: normal(field, p, h).unwrap_or(fallback.normalize()),
    }
}

/// The unit gradient at `p`.
pub(crate) fn normal(field: &dyn Field, p: Vec3, h: f32) -> Option<Vec3> {
    gradient(field, p, h).try_normalize()
}

/// The gradient at `p` from four tetrahedral samples a hundredth of a cell away: narrow
/// enough that only crossings that close to an edge of the shape see both of its faces.
pub(crate) fn gradient(field: &dyn Field, p: Vec3, h: f32) -> Vec3 {
    let e = h * 1e-2;
    [
        Vec3::new(1.0, -1.0, -1.0),
        Vec3::new(-1.0, -1.0, 1.0),
        Vec3::new(-1.0, 1.0, -1.0),
        Vec3::new(1.0, 1.0, 1.0),
    ]
    .iter()
    .map(|&k| k * field.distance(p + k * e))
    .sum::<Vec3>()
        / (4.0 * e)
}
