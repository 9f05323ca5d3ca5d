//! Hermite data of a sign-changing edge: where the surface crosses it, and the normal there.

use glam::Vec3;

use crate::field::Field;

/// Refinement steps of the crossing: Illinois false position converges superlinearly, so a
/// few steps put the point within rounding of the surface.
const STEPS: usize = 6;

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
    let (mut t0, mut f0, mut t1, mut f1) = (0.0f32, fa, 1.0f32, fb);
    let mut side = 0i8;
    for _ in 0..STEPS {
        let t = (t0 + (t1 - t0) * f0 / (f0 - f1)).clamp(t0, t1);
        let ft = field.distance(a.lerp(b, t));
        // Close enough that the rest is rounding: flat faces stop after one step.
        if ft.abs() <= h * 1e-5 {
            (t0, t1, f0, f1) = (t, t, 0.0, 0.0);
            break;
        }
        if inside(ft) == inside(f0) {
            (t0, f0) = (t, ft);
            // Illinois: the end kept twice in a row has its value halved, so it is let go.
            if side == -1 {
                f1 *= 0.5;
            }
            side = -1;
        } else {
            (t1, f1) = (t, ft);
            if side == 1 {
                f0 *= 0.5;
            }
            side = 1;
        }
    }
    let t = if f0 == f1 {
        t0
    } else {
        (t0 + (t1 - t0) * f0 / (f0 - f1)).clamp(t0, t1)
    };
    let p = a.lerp(b, t);
    let fallback = (b - a) * if inside(fa) { 1.0 } else { -1.0 };
    Hermite {
        p,
        n: normal(field, p, h).unwrap_or(fallback.normalize()),
    }
}

/// The unit gradient at `p` from four tetrahedral samples a hundredth of a cell away: narrow
/// enough that only crossings that close to an edge of the shape see both of its faces.
pub(crate) fn normal(field: &dyn Field, p: Vec3, h: f32) -> Option<Vec3> {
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
    .try_normalize()
}
