//! Conservative axis-aligned bounding boxes per node, for every time.

mod edges;
mod floor;

use crate::edges::Blend;
use crate::expr::{E, ExprPool, V3};
use crate::node::{Graph, N, Node};

mod plane;

pub use floor::{Floor, Floors};

/// An axis-aligned box; infinite ends mean unbounded.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Aabb {
    /// Smallest corner.
    pub lo: [f32; 3],
    /// Largest corner.
    pub hi: [f32; 3],
}

const INF: f32 = f32::INFINITY;

impl Aabb {
    /// Everything.
    pub fn infinite() -> Self {
        Aabb {
            lo: [-INF; 3],
            hi: [INF; 3],
        }
    }

    /// Nothing: every side inside out, so a union with it is the other box.
    pub fn empty() -> Self {
        Aabb {
            lo: [INF; 3],
            hi: [-INF; 3],
        }
    }

    /// The box `-h..h`.
    pub fn centred(h: [f32; 3]) -> Self {
        Aabb {
            lo: [-h[0], -h[1], -h[2]],
            hi: h,
        }
    }

    /// Whether every side is finite.
    pub fn is_finite(&self) -> bool {
        self.lo.iter().chain(self.hi.iter()).all(|v| v.is_finite())
    }

    /// Grown by `d` on every side.
    pub fn expand(&self, d: f32) -> Self {
        Aabb {
            lo: self.lo.map(|v| v - d),
            hi: self.hi.map(|v| v + d),
        }
    }

    /// The smallest box holding both.
    pub fn union(&self, o: &Aabb) -> Self {
        Aabb {
            lo: [0, 1, 2].map(|i| self.lo[i].min(o.lo[i])),
            hi: [0, 1, 2].map(|i| self.hi[i].max(o.hi[i])),
        }
    }

    /// The overlap of both (may be empty, with lo > hi).
    pub fn intersect(&self, o: &Aabb) -> Self {
        Aabb {
            lo: [0, 1, 2].map(|i| self.lo[i].max(o.lo[i])),
            hi: [0, 1, 2].map(|i| self.hi[i].min(o.hi[i])),
        }
    }

    /// Largest |coordinate| on axis `i`.
    pub fn reach(&self, i: usize) -> f32 {
        self.lo[i].abs().max(self.hi[i].abs())
    }

    /// Largest distance from the axis `axis` (through the origin) of any point in the box.
    pub fn radius_about(&self, axis: usize) -> f32 {
        let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
        self.reach(i).hypot(self.reach(j))
    }

    /// Largest distance from the origin of any point in the box.
    pub fn radius(&self) -> f32 {
        (0..3)
            .map(|i| self.reach(i))
            .map(|r| r * r)
            .sum::<f32>()
            .sqrt()
    }

    /// Centre and half-size.
    pub fn centre_half(&self) -> ([f32; 3], [f32; 3]) {
        (
            [0, 1, 2].map(|i| 0.5 * (self.lo[i] + self.hi[i])),
            [0, 1, 2].map(|i| 0.5 * (self.hi[i] - self.lo[i])),
        )
    }
}

/// Computes and caches node bounds.
pub struct Bounds<'a> {
    graph: &'a Graph,
    pool: &'a ExprPool,
    cache: Vec<Option<Aabb>>,
    levels: std::collections::HashMap<(N, u32), Aabb>,
}

impl<'a> Bounds<'a> {
    /// A bounds cache over `graph`.
    pub fn new(graph: &'a Graph, pool: &'a ExprPool) -> Self {
        Bounds {
            graph,
            pool,
            cache: vec![None; graph.len()],
            levels: Default::default(),
        }
    }

    fn hi(&self, e: E) -> f32 {
        self.pool.range(e).hi
    }

    fn hi3(&self, v: V3) -> [f32; 3] {
        v.map(|e| self.hi(e))
    }

    /// The bound of `n`'s surface and interior.
    pub fn of(&mut self, n: N) -> Aabb {
        if let Some(Some(b)) = self.cache.get(n.0 as usize) {
            return *b;
        }
        let b = self.compute(n, 0.0);
        if self.cache.len() <= n.0 as usize {
            self.cache.resize(n.0 as usize + 1, None);
        }
        self.cache[n.0 as usize] = Some(b);
        b
    }

    /// The bound of where `n`'s field is at most `r` (`r >= 0`). Rounding and shelling read
    /// a level set of their child's field, which reaches farther than `r` from the child's
    /// surface wherever the field underestimates the distance (an ellipsoid, a stretch).
    pub fn level(&mut self, n: N, r: f32) -> Aabb {
        if r <= 0.0 {
            return self.of(n);
        }
        if let Some(b) = self.levels.get(&(n, r.to_bits())) {
            return *b;
        }
        let b = self.compute(n, r);
        self.levels.insert((n, r.to_bits()), b);
        b
    }

    fn along(axis: u8, along: f32, across: f32) -> Aabb {
        let mut h = [across; 3];
        h[axis as usize] = along;
        Aabb::centred(h)
    }

    fn compute(&mut self, n: N, r: f32) -> Aabb {
        let pool = self.pool;
        match self.graph.node(n).clone() {
            Node::Sphere { r: radius } => Aabb::centred([self.hi(radius) + r; 3]),
            // The cheap box's level sets are boxes too.
            Node::Box { h } | Node::CheapBox { h } | Node::RoundBox { h, .. } => {
                Aabb::centred(self.hi3(h)).expand(r)
            }
            // (|p / radii| - 1) * min(radii) <= r: the ellipsoid grown by r / min(radii).
            Node::Ellipsoid { radii } => {
                let lo = radii
                    .map(|e| pool.range(e).lo)
                    .into_iter()
                    .fold(INF, f32::min);
                let grow = 1.0 + r / lo.max(1e-30);
                Aabb::centred(self.hi3(radii).map(|v| v * grow))
            }
            Node::Octahedron { s } => Aabb::centred([self.hi(s); 3]).expand(r),
            Node::HexPrism { r: radius, h, axis } => {
                // Corners reach 2 / sqrt(3) (a hair under 1.1548) of the inradius along x (y for
                // an x prism); the flat sides face the third axis.
                let (inner, corner) = (self.hi(radius), self.hi(radius) * 1.1548);
                let mut e = [inner; 3];
                e[axis as usize] = self.hi(h);
                e[if axis == 0 { 1 } else { 0 }] = corner;
                Aabb::centred(e).expand(r)
            }
            // Both ends' spheres bound a capsule exactly.
            Node::Segment { a, b, r: radius } => {
                let grow = self.hi(radius) + r;
                let (a, b) = (a.map(|e| pool.range(e)), b.map(|e| pool.range(e)));
                Aabb {
                    lo: [0, 1, 2].map(|i| a[i].lo.min(b[i].lo) - grow),
                    hi: [0, 1, 2].map(|i| a[i].hi.max(b[i].hi) + grow),
                }
            }
            // A cap of radius r across the unit axis n reaches r * sqrt(1 - n_i²) along axis
            // i; moving ends leave n unknown, and r bounds that.
            Node::CylinderBetween { a, b, r: radius } => {
                let rad = self.hi(radius);
                let reach = match (a.map(|e| pool.known(e)), b.map(|e| pool.known(e))) {
                    ([Some(a0), Some(a1), Some(a2)], [Some(b0), Some(b1), Some(b2)]) => {
                        let ba = [b0 - a0, b1 - a1, b2 - a2];
                        let len2 = ba.iter().map(|v| v * v).sum::<f32>();
                        ba.map(|v| rad * (1.0 - v * v / len2).max(0.0).sqrt())
                    }
                    _ => [rad; 3],
                };
                let (a, b) = (a.map(|e| pool.range(e)), b.map(|e| pool.range(e)));
                Aabb {
                    lo: [0, 1, 2].map(|i| a[i].lo.min(b[i].lo) - reach[i]),
                    hi: [0, 1, 2].map(|i| a[i].hi.max(b[i].hi) + reach[i]),
                }
                .expand(r)
            }
            Node::CappedCone { h, r1, r2, axis } => {
                Self::along(axis, self.hi(h), self.hi(r1).max(self.hi(r2))).expand(r)
            }
            // The tip at the origin, the base disc of radius h * tan(angle) at -h.
            Node::Cone { s, c, h, axis } => {
                let base = self.hi(h) * self.hi(s) / pool.range(c).lo.max(1e-30);
                let mut b = Self::along(axis, self.hi(h), base);
                b.hi[axis as usize] = 0.0;
                b.expand(r)
            }
            // The spheres' boxes: r1 around the origin, r2 around h up the axis.
            Node::RoundCone { r1, r2, h, axis } => {
                let (r1, r2) = (self.hi(r1), self.hi(r2));
                let mut b = Self::along(axis, r1, r1.max(r2));
                b.hi[axis as usize] = self.hi(h) + r2;
                b.expand(r)
            }
            Node::BoxFrame { h, .. } => Aabb::centred(self.hi3(h)).expand(r),
            // In the prism's frame: the corners at x = ±r sqrt(3) / 2, from z = -r / 2 (the
            // flat side) to z = r (the corner opposite).
            Node::TriPrism { r: radius, h, axis } => {
                let (rad, h) = (self.hi(radius), self.hi(h));
                let [x, y, z] = crate::eval::frame_axes(axis);
                let mut b = Aabb::centred([0.0; 3]);
                (b.lo[x], b.hi[x]) = (-0.866_03 * rad, 0.866_03 * rad);
                (b.lo[y], b.hi[y]) = (-h, h);
                (b.lo[z], b.hi[z]) = (-0.5 * rad, rad);
                b.expand(r)
            }
            // The lattice fills all of space.
            Node::Gyroid { .. } => Aabb::infinite(),
            // The base square of side 1 at the origin, the apex h up the axis.
            Node::Pyramid { h, axis } => {
                let mut b = Self::along(axis, self.hi(h), 0.5);
                b.lo[axis as usize] = 0.0;
                b.expand(r)
            }
            // In the link's frame: the half rings reach r1 + r2 across (x) and beyond the bars'
            // ends (y); the tube r2 through its plane (z).
            Node::Link { le, r1, r2, axis } => {
                let (le, r1, r2) = (self.hi(le), self.hi(r1), self.hi(r2));
                let [x, y, z] = crate::eval::frame_axes(axis);
                let mut e = [0.0; 3];
                (e[x], e[y], e[z]) = (r1 + r2, le + r1 + r2, r2);
                Aabb::centred(e).expand(r)
            }
            // In the ring's frame: the arc from -angle to angle about +z reaches z = major (at
            // its middle) and down to major * cos(angle) (its ends); across, major * sin(angle),
            // or all of major once the arc passes 90 degrees. The tube grows it by minor.
            Node::CappedTorus {
                s,
                c,
                major,
                minor,
                axis,
            } => {
                let (ra, rb) = (pool.range(major), self.hi(minor));
                let (s, c) = (pool.range(s), pool.range(c));
                let across = if c.lo <= 0.0 { 1.0 } else { s.hi.min(1.0) };
                let [x, y, z] = crate::eval::frame_axes(axis);
                let mut b = Aabb::centred([0.0; 3]);
                (b.lo[x], b.hi[x]) = (-ra.hi * across - rb, ra.hi * across + rb);
                (b.lo[y], b.hi[y]) = (-rb, rb);
                (b.lo[z], b.hi[z]) = ((ra.lo * c.lo).min(ra.hi * c.lo) - rb, ra.hi + rb);
                b.expand(r)
            }
            Node::Plane { n, d } => {
                // An axis-aligned plane bounds a half-space; any other, everything.
                let mut b = Aabb::infinite();
                if let (Some(n), Some(d)) = (
                    n.map(|e| pool.known(e))
                        .into_iter()
                        .collect::<Option<Vec<f32>>>(),
                    pool.known(d),
                ) && let Some(axis) = (0..3).find(|&i| n[i].abs() == 1.0)
                    && (0..3).all(|i| i == axis || n[i] == 0.0)
                {
                    if n[axis] > 0.0 {
                        b.hi[axis] = d + r;
                    } else {
                        b.lo[axis] = -d - r;
                    }
                }
                b
            }
            Node::Torus { major, minor, axis } => {
                let (big, t) = (self.hi(major), self.hi(minor) + r);
                Self::along(axis, t, big + t)
            }
            Node::Cylinder { r: radius, h, axis } => {
                Self::along(axis, self.hi(h), self.hi(radius)).expand(r)
            }
            Node::Capsule { r: radius, h, axis } => {
                let c = self.hi(radius) + r;
                Self::along(axis, self.hi(h) + c, c)
            }
            Node::Transform { m, t, child } => {
                if let Some(b) = self.planar(&m, &t, child, r) {
                    return b;
                }
                // A chain of constant rigid motions is bounded as the one motion folding
                // merges it into, so an unfolded program is bounded like its folded twin.
                if let Some((v, inner)) = self.constant_chain(&m, &t, child) {
                    let c = self.level(inner, r);
                    if c.is_finite() {
                        return rigid(&v, &c);
                    }
                }
                let c = self.level(child, r);
                if !c.is_finite() && is_translation(pool, &m) {
                    // Translation of an unbounded child: shift the finite sides only.
                    return translated(pool, &t, &c);
                }
                if !c.is_finite() {
                    return Aabb::infinite();
                }
                // The child sees q = m p + t, so p = mᵀ (q - t).
                let consts: Option<Vec<f32>> =
                    m.iter().chain(t.iter()).map(|&e| pool.known(e)).collect();
                match consts {
                    Some(v) => rigid(&v.try_into().expect("12 constants"), &c),
                    None => moving_rigid(pool, &m, &t, &c),
                }
            }
            Node::Scale { s, child } => {
                let c = self.level(child, r / pool.range(s).lo);
                let k = self.hi(s);
                Aabb {
                    lo: c.lo.map(|v| v * k),
                    hi: c.hi.map(|v| v * k),
                }
            }
            Node::Stretch { s, child } => {
                let least = s.map(|e| pool.range(e).lo).into_iter().fold(INF, f32::min);
                let c = self.level(child, r / least);
                let k = self.hi3(s);
                Aabb {
                    lo: [0, 1, 2].map(|i| c.lo[i] * k[i]),
                    hi: [0, 1, 2].map(|i| c.hi[i] * k[i]),
                }
            }
            Node::Union(c) => c
                .iter()
                .map(|&c| self.level(c, r))
                .reduce(|a, b| a.union(&b))
                .unwrap_or(Aabb::infinite()),
            Node::SmoothUnion { k, children } => {
                let grow = smooth_dip(self.hi(k), children.len());
                children
                    .iter()
                    .map(|&c| self.level(c, r + grow))
                    .reduce(|a, b| a.union(&b))
                    .unwrap_or(Aabb::infinite())
            }
            Node::Intersection(c) | Node::SmoothIntersection { children: c, .. } => c
                .iter()
                .map(|&c| self.level(c, r))
                .reduce(|a, b| a.intersect(&b))
                .unwrap_or(Aabb::infinite()),
            Node::Difference(c) | Node::SmoothDifference { children: c, .. } => {
                c.first().map_or(Aabb::infinite(), |&c| self.level(c, r))
            }
            Node::SmoothBlend {
                op, k, children, ..
            } => match op {
                // Every kind dips at most k / 4 below the minimum per fold (at a = b), like
                // the polynomial one; the smooth maximum is never below the maximum.
                Blend::Union => children
                    .iter()
                    .map(|&c| {
                        let grow = smooth_dip(self.hi(k), children.len());
                        self.level(c, r + grow)
                    })
                    .reduce(|a, b| a.union(&b))
                    .unwrap_or(Aabb::infinite()),
                Blend::Intersection => children
                    .iter()
                    .map(|&c| self.level(c, r))
                    .reduce(|a, b| a.intersect(&b))
                    .unwrap_or(Aabb::infinite()),
                Blend::Difference => children
                    .first()
                    .map_or(Aabb::infinite(), |&c| self.level(c, r)),
            },
            Node::Edge {
                op, r: p, children, ..
            } => self.edge_level(op, p, &children, r),
            Node::Round { r: radius, child } => self.level(child, r + self.hi(radius)),
            Node::Onion { t, child } => self.level(child, r + self.hi(t)),
            Node::Repeat { period, child, .. } | Node::RepeatMirrored { period, child } => {
                repeated(pool, &period, &self.level(child, r))
            }
            Node::RepeatPolar { axis, child, .. } => turned_about(&self.level(child, r), axis),
            Node::RepeatLimited {
                period,
                count,
                child,
                ..
            } => limited(self.hi3(period), count, &self.level(child, r)),
            Node::Mirror { axes, child } => folded(axes, &self.level(child, r)),
            // A warp that is the identity (folding removes it) bounds like its child, so an
            // unfolded program is corrected exactly like its folded twin.
            Node::Twist {
                rate, curve, child, ..
            } if pool.known_is(rate, 0.0) && pool.known_is(curve, 0.0) => self.level(child, r),
            Node::Taper {
                base, rate, child, ..
            } if pool.known_is(base, 1.0) && pool.known_is(rate, 0.0) => self.level(child, r),
            Node::Bend { rate, child, .. } if pool.known_is(rate, 0.0) => self.level(child, r),
            Node::Twist { axis, child, .. } => turned_about(&self.level(child, r), axis),
            Node::Taper {
                axis,
                base,
                rate,
                child,
            } => {
                let c = self.level(child, r);
                let a = axis as usize;
                let f_min = taper_factor_min(pool, base, rate, c.lo[a], c.hi[a]);
                let mut out = c;
                for i in (0..3).filter(|&i| i != a) {
                    let r = c.reach(i) / f_min.max(1e-6);
                    out.lo[i] = -r;
                    out.hi[i] = r;
                }
                out
            }
            Node::Bend {
                along,
                towards,
                child,
                ..
            } => turned_about(
                &self.level(child, r),
                crate::node::bend_frame(along, towards).0,
            ),
            // The child's halves move out by h; the inner box -h..h and the cross-sections
            // through the child's origin fill the gap.
            Node::Elongate { h, child } => elongated(self.hi3(h), &self.level(child, r)),
            Node::MirrorPlane { n, d, child } => {
                let c = self.level(child, r);
                if !c.is_finite() {
                    return Aabb::infinite();
                }
                c.union(&mirrored(pool, n, d, &c))
            }
            Node::Paint { child, .. } | Node::Def { child, .. } => self.level(child, r),
            // Both are at least the distance to their box.
            Node::Corrected { lo, hi, .. } | Node::Bounded { lo, hi, .. } => Aabb {
                lo: lo.map(f32::from_bits),
                hi: hi.map(f32::from_bits),
            }
            .expand(r),
            Node::Circle { r: radius } => Self::flat([self.hi(radius); 2], r),
            Node::Rect { h } | Node::RoundRect { h, .. } => Self::flat(h.map(|e| self.hi(e)), r),
            Node::Polygon { points } => self.polygon(&points, r),
            // The tips, and the arc's circle, are the farthest points.
            Node::Star { r: radius, .. } => Self::flat([self.hi(radius); 2], r),
            Node::Arc { r: radius, t, .. } => Self::flat([self.hi(radius) + self.hi(t); 2], r),
            Node::Extrude { h, child } => self.extruded(h, child, r),
            Node::Revolve { o, child } => self.revolved(o, child, r),
            // `(f + a) / (1 + G) <= r` needs `f <= r (1 + G) - a`, at most `r (1 + G) - inf a`.
            Node::Displace { amount, g, child } => {
                let reach = r * (1.0 + f32::from_bits(g)) - pool.range(amount).lo;
                if !reach.is_finite() {
                    return Aabb::infinite();
                }
                self.level(child, reach.max(0.0))
            }
        }
    }
}

impl Bounds<'_> {
    /// For a constant rigid motion whose child is another one: the merged motion (the 9
    /// matrix entries then the offset, computed in the order the transform-merging pass
    /// folds them) and the first node below the chain; `None` for a lone or moving motion.
    fn constant_chain(&self, m: &[E; 9], t: &V3, child: N) -> Option<([f32; 12], N)> {
        let known = |m: &[E; 9], t: &V3| -> Option<[f32; 12]> {
            let v: Option<Vec<f32>> = m.iter().chain(t).map(|&e| self.pool.known(e)).collect();
            v.map(|v| v.try_into().expect("12 entries"))
        };
        let mut chain = vec![known(m, t)?];
        let mut n = child;
        while let Node::Transform {
            m: m2,
            t: t2,
            child,
        } = self.graph.node(n)
        {
            let Some(w) = known(m2, t2) else { break };
            chain.push(w);
            n = *child;
        }
        if chain.len() < 2 {
            return None;
        }
        // Folding builds bottom-up: each motion merges with the already merged one below it,
        // whose child sees m2 (m1 p + t1) + t2 (see passes/transforms.rs).
        let mut w = chain.pop().expect("two or more");
        while let Some(v) = chain.pop() {
            let mut out = [0.0f32; 12];
            for r in 0..3 {
                for c in 0..3 {
                    let mut acc = w[r * 3] * v[c];
                    for k in 1..3 {
                        acc += w[r * 3 + k] * v[k * 3 + c];
                    }
                    out[r * 3 + c] = acc;
                }
                let mt = w[r * 3] * v[9] + w[r * 3 + 1] * v[10] + w[r * 3 + 2] * v[11];
                out[9 + r] = mt + w[9 + r];
            }
            w = out;
        }
        Some((w, n))
    }
}

/// The bound of `p = mᵀ (q - t)` for `q` in `c`, `v` the constant `m` (row-major) then `t`.
fn rigid(v: &[f32; 12], c: &Aabb) -> Aabb {
    let mut out = Aabb {
        lo: [INF; 3],
        hi: [-INF; 3],
    };
    for corner in 0..8 {
        let q = [0, 1, 2].map(|i| {
            if corner >> i & 1 == 1 {
                c.hi[i]
            } else {
                c.lo[i]
            }
        });
        let d = [q[0] - v[9], q[1] - v[10], q[2] - v[11]];
        for i in 0..3 {
            let p = v[i] * d[0] + v[3 + i] * d[1] + v[6 + i] * d[2];
            out.lo[i] = out.lo[i].min(p);
            out.hi[i] = out.hi[i].max(p);
        }
    }
    out
}

/// The bound of `p = mᵀ (q - t)` for `q` in `c`, where `m` (a rotation) or `t` moves: each
/// coordinate's interval over all times, within the sphere the moving child sweeps, and
/// within its radius about a coordinate axis the rotation keeps fixed.
fn moving_rigid(pool: &ExprPool, m: &[E; 9], t: &V3, c: &Aabb) -> Aabb {
    let t = t.map(|e| pool.range(e));
    // q - t, per child axis.
    let d = [0, 1, 2].map(|k| (c.lo[k] - t[k].hi, c.hi[k] - t[k].lo));
    let shifted = Aabb {
        lo: d.map(|x| x.0),
        hi: d.map(|x| x.1),
    };
    let sphere = shifted.radius();
    // A coordinate axis `k` the rotation keeps: m's row and column k are the unit vector.
    let kept = (0..3).find(|&k| {
        (0..3).all(|j| {
            let v = if j == k { 1.0 } else { 0.0 };
            pool.known_is(m[k * 3 + j], v) && pool.known_is(m[j * 3 + k], v)
        })
    });
    let mut out = Aabb {
        lo: [0.0; 3],
        hi: [0.0; 3],
    };
    for i in 0..3 {
        let (mut lo, mut hi) = (0.0f32, 0.0f32);
        for k in 0..3 {
            let r = pool.range(m[k * 3 + i]);
            let products = [r.lo * d[k].0, r.lo * d[k].1, r.hi * d[k].0, r.hi * d[k].1];
            lo += products.into_iter().fold(INF, f32::min);
            hi += products.into_iter().fold(-INF, f32::max);
        }
        let reach = match kept {
            Some(k) if k != i => shifted.radius_about(k),
            _ => sphere,
        };
        out.lo[i] = lo.max(-reach);
        out.hi[i] = hi.min(reach);
    }
    out
}

/// The bound of box `c` reflected across the plane `dot(p, n) = d`: its corners reflected
/// where the plane is constant; else the ball the reflection keeps points in, `|x| + 2|d|`.
fn mirrored(pool: &ExprPool, n: V3, d: E, c: &Aabb) -> Aabb {
    let (Some(n), Some(d)) = (
        n.map(|e| pool.known(e))
            .into_iter()
            .collect::<Option<Vec<f32>>>(),
        pool.known(d),
    ) else {
        return Aabb::centred([c.radius() + 2.0 * pool.max_abs(d); 3]);
    };
    let mut out = Aabb {
        lo: [INF; 3],
        hi: [-INF; 3],
    };
    for corner in 0..8 {
        let q = [0, 1, 2].map(|i| {
            if corner >> i & 1 == 1 {
                c.hi[i]
            } else {
                c.lo[i]
            }
        });
        let s = q[0] * n[0] + q[1] * n[1] + q[2] * n[2] - d;
        for i in 0..3 {
            let p = q[i] - 2.0 * s * n[i];
            out.lo[i] = out.lo[i].min(p);
            out.hi[i] = out.hi[i].max(p);
        }
    }
    out
}

/// How far a smooth union of `n` children with radius `k` can dip below their minimum: each
/// of its `n - 1` left folds dips at most `k / 4` below the minimum of what it folds, the
/// running value included, so the dips add up.
pub fn smooth_dip(k: f32, n: usize) -> f32 {
    0.25 * k * n.saturating_sub(1) as f32
}

/// Whether the motion `m` turns nothing, at every time.
fn is_translation(pool: &ExprPool, m: &[E; 9]) -> bool {
    m.iter().zip(IDENTITY).all(|(&e, i)| pool.known_is(e, i))
}

/// The box of `p` where `p + t` lies in `c`, for every `t` in its range.
fn translated(pool: &ExprPool, t: &V3, c: &Aabb) -> Aabb {
    let t = t.map(|e| pool.range(e));
    Aabb {
        lo: [0, 1, 2].map(|i| c.lo[i] - t[i].hi),
        hi: [0, 1, 2].map(|i| c.hi[i] - t[i].lo),
    }
}

/// Box `c` repeated along every axis whose `period` is not 0: all of those axes.
fn repeated(pool: &ExprPool, period: &V3, c: &Aabb) -> Aabb {
    let mut out = *c;
    for (i, &p) in period.iter().enumerate() {
        if !pool.known_is(p, 0.0) {
            (out.lo[i], out.hi[i]) = (-INF, INF);
        }
    }
    out
}

/// Box `c` repeated `count` times per axis, centred, at most `period` apart.
fn limited(period: [f32; 3], count: [u32; 3], c: &Aabb) -> Aabb {
    let reach = [0, 1, 2].map(|i| (count[i] as f32 - 1.0) * 0.5 * period[i]);
    Aabb {
        lo: [0, 1, 2].map(|i| c.lo[i] - reach[i]),
        hi: [0, 1, 2].map(|i| c.hi[i] + reach[i]),
    }
}

/// Box `c` made symmetric across the marked axes, which a fold of their signs reads.
fn folded(axes: [bool; 3], c: &Aabb) -> Aabb {
    let mut out = *c;
    for (i, &fold) in axes.iter().enumerate() {
        if fold {
            let r = c.reach(i);
            (out.lo[i], out.hi[i]) = (-r, r);
        }
    }
    out
}

/// The box of every turn of box `c` about `axis`: the cylinder about it that holds them.
fn turned_about(c: &Aabb, axis: u8) -> Aabb {
    let a = axis as usize;
    let r = c.radius_about(a);
    let mut out = Aabb::centred([r; 3]);
    (out.lo[a], out.hi[a]) = (c.lo[a], c.hi[a]);
    out
}

/// Box `c` elongated by `h`: its halves moved out by h, the inner box -h..h and the
/// cross-sections through the origin filling the gap.
fn elongated(h: [f32; 3], c: &Aabb) -> Aabb {
    Aabb {
        lo: [0, 1, 2].map(|i| c.lo[i].min(0.0) - h[i]),
        hi: [0, 1, 2].map(|i| c.hi[i].max(0.0) + h[i]),
    }
}

const IDENTITY: [f32; 9] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];

/// The smallest taper factor `base + rate * u` over `u` in `lo..hi` and all times.
pub fn taper_factor_min(pool: &ExprPool, base: E, rate: E, lo: f32, hi: f32) -> f32 {
    let b = pool.range(base);
    let r = pool.range(rate);
    [r.lo * lo, r.lo * hi, r.hi * lo, r.hi * hi]
        .into_iter()
        .fold(f32::INFINITY, f32::min)
        + b.lo
}

/// The largest taper factor over `u` in `lo..hi` and all times.
pub fn taper_factor_max(pool: &ExprPool, base: E, rate: E, lo: f32, hi: f32) -> f32 {
    let b = pool.range(base);
    let r = pool.range(rate);
    [r.lo * lo, r.lo * hi, r.hi * lo, r.hi * hi]
        .into_iter()
        .fold(f32::NEG_INFINITY, f32::max)
        + b.hi
}
