//! Primitives against the published formulas they follow: each reference below is a direct
//! transcription of Inigo Quilez's GLSL (https://iquilezles.org/articles/distfunctions/), in
//! his parameter names and axis conventions, and the evaluator of the sdfc scene that maps
//! onto it must give the same distance at random points and sizes.

use glam::{Vec2, Vec3};
use proptest::prelude::*;
use sdfc_ir::eval::Frame;

mod support;
use support::cases;

/// GLSL's `sign` (0 at 0).
fn sign(x: f32) -> f32 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// iq's `float sdOctahedron(vec3 p, float s)`, the exact version.
fn iq_sd_octahedron(p: Vec3, s: f32) -> f32 {
    let p = p.abs();
    let m = p.x + p.y + p.z - s;
    let q;
    if 3.0 * p.x < m {
        q = Vec3::new(p.x, p.y, p.z);
    } else if 3.0 * p.y < m {
        q = Vec3::new(p.y, p.z, p.x);
    } else if 3.0 * p.z < m {
        q = Vec3::new(p.z, p.x, p.y);
    } else {
        return m * 0.57735027;
    }
    let k = (0.5 * (q.z - q.y + s)).clamp(0.0, s);
    Vec3::new(q.x, q.y - s + k, q.z - k).length()
}

/// iq's `float sdHexPrism(vec3 p, vec2 h)`: the hexagon in xy with inradius `h.x`, the prism
/// along z with half-length `h.y`.
fn iq_sd_hex_prism(p: Vec3, h: Vec2) -> f32 {
    let k = Vec3::new(-0.8660254, 0.5, 0.57735);
    let mut p = p.abs();
    let kxy = Vec2::new(k.x, k.y);
    let pxy = Vec2::new(p.x, p.y) - 2.0 * kxy.dot(Vec2::new(p.x, p.y)).min(0.0) * kxy;
    (p.x, p.y) = (pxy.x, pxy.y);
    let d = Vec2::new(
        (Vec2::new(p.x, p.y) - Vec2::new(p.x.clamp(-k.z * h.x, k.z * h.x), h.x)).length()
            * sign(p.y - h.x),
        p.z - h.y,
    );
    d.x.max(d.y).min(0.0) + d.max(Vec2::ZERO).length()
}

/// The scene `root`'s distance at `p` equals `reference`, folded and unfolded. The tolerance
/// is f32 rounding: iq's constants are written to fewer digits than sdfc's.
fn check(root: &str, p: Vec3, reference: f32) -> Result<(), TestCaseError> {
    for optimize in [true, false] {
        let got = Frame::new(&support::root(root, optimize), 0.0).distance(p);
        prop_assert!(
            (got - reference).abs() <= 2e-5 * (1.0 + reference.abs()),
            "{root} at {p}: sdfc {got}, iq {reference} (optimize {optimize})"
        );
    }
    Ok(())
}

fn point() -> impl Strategy<Value = Vec3> {
    support::point(Vec3::splat(6.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(1000)))]

    /// `Octahedron(size)` is `sdOctahedron(p, s)` with `s = size`.
    #[test]
    fn octahedron_is_iqs_exact_sd_octahedron(p in point(), size in 0.05f32..4.0) {
        check(&format!("Octahedron(size: {size})"), p, iq_sd_octahedron(p, size))?;
    }

    /// `HexPrism(radius, half_height, axis)` is `sdHexPrism(p', vec2(radius, half_height))`,
    /// `p'` carrying the prism's axis to iq's z: `p` itself for Z, (x, z, y) for Y and
    /// (y, z, x) for X.
    #[test]
    fn hex_prism_is_iqs_sd_hex_prism(p in point(), radius in 0.05f32..4.0, half in 0.05f32..4.0) {
        let h = Vec2::new(radius, half);
        for (axis, q) in [
            ("Z", p),
            ("Y", Vec3::new(p.x, p.z, p.y)),
            ("X", Vec3::new(p.y, p.z, p.x)),
        ] {
            let root = format!("HexPrism(radius: {radius}, half_height: {half}, axis: {axis})");
            check(&root, p, iq_sd_hex_prism(q, h))?;
        }
    }
}
