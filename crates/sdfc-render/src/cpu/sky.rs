//! The procedural sky, twin of the prelude's `hash2`, `value_noise` and `sky`.

use glam::{Vec2, Vec3, Vec3Swizzles};

/// Integer hash of a lattice point to [0, 1], bit-identical to the shaders'.
pub fn hash2(x: i32, y: i32) -> f32 {
    let mut h = (x as u32).wrapping_mul(1597334677) ^ (y as u32).wrapping_mul(3812015801);
    h = (h ^ (h >> 16)).wrapping_mul(2246822519);
    h ^= h >> 13;
    (h >> 8) as f32 / 16777215.0
}

/// Smooth value noise on the integer lattice.
pub fn value_noise(p: Vec2) -> f32 {
    let i = p.floor();
    let f = p - i;
    let u = f * f * (Vec2::splat(3.0) - 2.0 * f);
    let (x, y) = (i.x as i32, i.y as i32);
    // Shader integers wrap; so must these (a debug build would panic at i32::MAX).
    let (x1, y1) = (x.wrapping_add(1), y.wrapping_add(1));
    let (a, b, c, d) = (hash2(x, y), hash2(x1, y), hash2(x, y1), hash2(x1, y1));
    let mix = |a: f32, b: f32, t: f32| a + (b - a) * t;
    mix(mix(a, b, u.x), mix(c, d, u.x), u.y)
}

fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The cloudy blue sky seen along unit direction `rd`.
pub fn sky(rd: Vec3) -> Vec3 {
    let up = rd.y.clamp(0.0, 1.0);
    let mut col = Vec3::new(0.72, 0.82, 0.94).lerp(Vec3::new(0.22, 0.45, 0.85), up.sqrt());
    if rd.y > 0.0 {
        let uv = rd.xz() / (rd.y + 0.2) * 2.0;
        let mut n = 0.0;
        let mut amp = 0.5;
        let mut q = uv;
        for _ in 0..4 {
            n += amp * value_noise(q);
            q = q * 2.03 + Vec2::new(17.1, 9.3);
            amp *= 0.5;
        }
        let cover = smoothstep(0.45, 0.8, n) * smoothstep(0.0, 0.25, rd.y);
        col = col.lerp(Vec3::ONE, cover);
    } else {
        col = col.lerp(Vec3::new(0.55, 0.6, 0.65), (-rd.y * 4.0).clamp(0.0, 1.0));
    }
    col
}
