//! Rotations and unit vectors as expressions, so an animated angle or axis stays symbolic.

use super::Lowerer;
use crate::expr::{E, Func, V3};
use crate::passes::transforms::mat_mul;

impl Lowerer<'_> {
    pub(super) fn normalize(&mut self, v: V3) -> V3 {
        let sq: Vec<E> = v.iter().map(|&c| self.pool.mul(c, c)).collect();
        let s01 = self.pool.add(sq[0], sq[1]);
        let s = self.pool.add(s01, sq[2]);
        let len = self.pool.call(Func::Sqrt, vec![s]);
        v.map(|c| self.pool.div(c, len))
    }

    pub(super) fn radians(&mut self, degrees: E) -> E {
        let k = self.pool.c(std::f32::consts::PI / 180.0);
        self.pool.mul(degrees, k)
    }

    /// Row-major rotation matrix by `angle` radians about unit `axis`.
    pub(super) fn rotation(&mut self, axis: V3, angle: E) -> [E; 9] {
        let p = &mut self.pool;
        let c = p.call(Func::Cos, vec![angle]);
        let s = p.call(Func::Sin, vec![angle]);
        // About a coordinate axis the matrix is written directly, so a moving angle stays short.
        let unit = axis.map(|e| p.constant(e));
        for k in 0..3 {
            let mut e = [Some(0.0); 3];
            e[k] = Some(1.0);
            if unit == e {
                let (one, zero) = (p.c(1.0), p.c(0.0));
                let ns = p.neg(s);
                let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                let mut m = [zero; 9];
                m[k * 3 + k] = one;
                m[i * 3 + i] = c;
                m[j * 3 + j] = c;
                m[i * 3 + j] = ns;
                m[j * 3 + i] = s;
                return m;
            }
        }
        let one = p.c(1.0);
        let t = p.sub(one, c);
        let [x, y, z] = axis;
        let mut m = [c; 9];
        for r in 0..3 {
            for col in 0..3 {
                let kk = p.mul(axis[r], axis[col]);
                let outer = p.mul(t, kk);
                let diag = if r == col { c } else { p.c(0.0) };
                // The cross-product matrix [k]x.
                let cross = match (r, col) {
                    (0, 1) => p.neg(z),
                    (0, 2) => y,
                    (1, 0) => z,
                    (1, 2) => p.neg(x),
                    (2, 0) => p.neg(y),
                    (2, 1) => x,
                    _ => p.c(0.0),
                };
                let sc = p.mul(s, cross);
                let a = p.add(diag, sc);
                m[r * 3 + col] = p.add(a, outer);
            }
        }
        m
    }

    /// The world rotation of Euler angles `e` in radians: R = Rz * Ry * Rx, X applied first.
    pub(super) fn euler(&mut self, e: V3) -> [E; 9] {
        let (o, z) = (self.pool.c(1.0), self.pool.c(0.0));
        let mut r = self.identity();
        for (i, axis) in [[o, z, z], [z, o, z], [z, z, o]].into_iter().enumerate() {
            let ang = self.radians(e[i]);
            let ri = self.rotation(axis, ang);
            r = mat_mul(&mut self.pool, &ri, &r);
        }
        r
    }

    pub(super) fn transpose(m: [E; 9]) -> [E; 9] {
        [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]
    }

    pub(super) fn identity(&mut self) -> [E; 9] {
        let (o, z) = (self.pool.c(1.0), self.pool.c(0.0));
        [o, z, z, z, o, z, z, z, o]
    }
}
