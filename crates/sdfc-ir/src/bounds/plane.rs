//! Boxes of 2D shapes, which ignore z: their box spans the shape's xy extent and all of z,
//! until `Extrude` caps z or `Revolve` turns the xy extent about y.

use super::{Aabb, Bounds, INF};
use crate::expr::{E, ExprPool, V3};
use crate::node::N;

impl Bounds<'_> {
    /// The box of a 2D shape of half-extents `h` in xy, grown by `r`.
    pub(super) fn flat(h: [f32; 2], r: f32) -> Aabb {
        Aabb::centred([h[0], h[1], INF]).expand(r)
    }

    /// Whether `c` is a 2D shape's box: finite in x and y, all of z.
    fn is_flat(c: &Aabb) -> bool {
        c.lo[2] == -INF
            && c.hi[2] == INF
            && (0..2).all(|i| c.lo[i].is_finite() && c.hi[i].is_finite())
    }

    /// For a rigid motion of a 2D shape whose x and y read only the point's x and y (`m`'s
    /// first two rows have no z entry): its box, the motion undone on the shape's xy extent;
    /// `None` otherwise.
    pub(super) fn planar(&mut self, m: &[E; 9], t: &V3, child: N, r: f32) -> Option<Aabb> {
        if !reads_xy(self.pool, m) {
            return None;
        }
        let c = self.level(child, r);
        planar_box(self.pool, m, t, &c)
    }

    /// A polygon's box: its points' extent in xy, grown by `r`.
    pub(super) fn polygon(&self, points: &[[E; 2]], r: f32) -> Aabb {
        let mut b = Aabb {
            lo: [INF, INF, -INF],
            hi: [-INF, -INF, INF],
        };
        for p in points {
            for (i, &e) in p.iter().enumerate() {
                let range = self.pool.range(e);
                b.lo[i] = b.lo[i].min(range.lo - r);
                b.hi[i] = b.hi[i].max(range.hi + r);
            }
        }
        b
    }

    /// An extrusion's box: the shape's xy extent, z capped at `h + r`.
    pub(super) fn extruded(&mut self, h: E, child: N, r: f32) -> Aabb {
        capped(&self.level(child, r), self.hi(h) + r)
    }

    /// A revolution's box: the shape's x extent plus the offset is the radius about y.
    pub(super) fn revolved(&mut self, o: E, child: N, r: f32) -> Aabb {
        let c = self.level(child, r);
        revolved_box(&c, self.hi(o))
    }
}

/// A 2D shape's box `c` extruded: its xy extent, z from `-z` to `z`.
pub(super) fn capped(c: &Aabb, z: f32) -> Aabb {
    Aabb {
        lo: [c.lo[0], c.lo[1], -z],
        hi: [c.hi[0], c.hi[1], z],
    }
}

/// Whether the rigid motion `m`'s first two rows have no z entry.
pub(super) fn reads_xy(pool: &ExprPool, m: &[E; 9]) -> bool {
    pool.known_is(m[2], 0.0) && pool.known_is(m[5], 0.0)
}

/// The box of a 2D shape of box `c` under the rigid motion `m`, `t` (which reads only x and
/// y, [`reads_xy`]): the motion undone on the shape's xy extent; `None` where `c` is not a
/// 2D shape's box.
pub(super) fn planar_box(pool: &ExprPool, m: &[E; 9], t: &V3, c: &Aabb) -> Option<Aabb> {
    if !Bounds::is_flat(c) {
        return None;
    }
    let known = [m[0], m[1], m[3], m[4], t[0], t[1]].map(|e| pool.known(e));
    let (lo, hi) = if let [Some(a), Some(b), Some(d), Some(e), Some(tx), Some(ty)] = known {
        // p.xy = M2ᵀ (q.xy - t.xy) at the corners of the shape's xy box.
        let (mut lo, mut hi) = ([INF; 2], [-INF; 2]);
        for corner in 0..4 {
            let qx = if corner & 1 == 1 { c.hi[0] } else { c.lo[0] } - tx;
            let qy = if corner & 2 == 2 { c.hi[1] } else { c.lo[1] } - ty;
            let p = [a * qx + d * qy, b * qx + e * qy];
            for i in 0..2 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        (lo, hi)
    } else {
        // A moving motion turns the shape in the plane (m is orthonormal), so the point
        // stays as far from the origin as the shape's point is from the offset.
        let reach = |i: usize| {
            let range = pool.range(t[i]);
            (c.lo[i] - range.hi).abs().max((c.hi[i] - range.lo).abs())
        };
        let radius = reach(0).hypot(reach(1));
        ([-radius; 2], [radius; 2])
    };
    Some(Aabb {
        lo: [lo[0], lo[1], -INF],
        hi: [hi[0], hi[1], INF],
    })
}

/// The box of a 2D shape of box `c` revolved about y at offset `o` (at most): the shape's x
/// extent plus the offset is the radius about y.
pub(super) fn revolved_box(c: &Aabb, o: f32) -> Aabb {
    if !(0..2).all(|i| c.lo[i].is_finite() && c.hi[i].is_finite()) {
        return Aabb::infinite();
    }
    let radius = (c.hi[0] + o).max(0.0);
    Aabb {
        lo: [-radius, c.lo[1], -radius],
        hi: [radius, c.hi[1], radius],
    }
}
