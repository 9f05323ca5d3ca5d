//! Floors: boxes a node's field never comes nearer than. Where `floor(n)` is the box `B`,
//! the field at every point `p` outside `B` is at least `B`'s excess at `p` (the largest of
//! `lo_i - p_i` and `p_i - hi_i`, which the Euclidean distance to `B` is never below), at
//! every time. Soft shadow rays read the field's values, not only its zero set; a floor
//! tells them, from the ray alone, when no later sample can darken them any more.
//!
//! Exact distances have their surface's bound as their floor; operators that keep the field
//! at least as far as the distance (unions, rigid motions, repetitions, roundings) move
//! it; those that may pull it nearer (stretches, warps before their correction,
//! displacements, edges) have none.

use std::collections::HashMap;

use super::plane::{capped, planar_box, reads_xy, revolved_box};
use super::{
    Aabb, Bounds, elongated, folded, is_translation, limited, mirrored, moving_rigid, repeated,
    rigid, smooth_dip, translated, turned_about,
};
use crate::expr::ExprPool;
use crate::grid::Grid;
use crate::node::{Graph, N, Node};

/// A node's floor: the box, and whether the field is at least the Euclidean distance to it
/// (`exact`; rotations need that) or only at least its excess.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Floor {
    /// The box.
    pub b: Aabb,
    /// Whether the field is at least the Euclidean distance to the box, not only its excess.
    pub exact: bool,
}

/// The floors of a graph's nodes, memoised; unions evaluated through a baked grid take the
/// grid's box too, since beyond it the grid's field is the distance to it at least.
pub struct Floors<'a> {
    graph: &'a Graph,
    pool: &'a ExprPool,
    bounds: Bounds<'a>,
    grids: &'a [(N, Grid)],
    cache: HashMap<N, Option<Floor>>,
}

impl<'a> Floors<'a> {
    /// The floors of `graph`'s nodes, with the program's baked `grids`.
    pub fn new(graph: &'a Graph, pool: &'a ExprPool, grids: &'a [(N, Grid)]) -> Self {
        Floors {
            graph,
            pool,
            bounds: Bounds::new(graph, pool),
            grids,
            cache: HashMap::new(),
        }
    }

    /// `n`'s floor; `None` where its field may come nearer than any box says.
    pub fn of(&mut self, n: N) -> Option<Floor> {
        if let Some(f) = self.cache.get(&n) {
            return *f;
        }
        let f = self.compute(n);
        self.cache.insert(n, f);
        f
    }

    /// The surface's bound of an exact distance.
    fn exact(&mut self, n: N) -> Option<Floor> {
        Some(Floor {
            b: self.bounds.of(n),
            exact: true,
        })
    }

    fn compute(&mut self, n: N) -> Option<Floor> {
        let pool = self.pool;
        let hi = |e| pool.range(e).hi;
        match self.graph.node(n).clone() {
            Node::Sphere { .. }
            | Node::Box { .. }
            | Node::RoundBox { .. }
            | Node::Plane { .. }
            | Node::Torus { .. }
            | Node::Cylinder { .. }
            | Node::Capsule { .. }
            | Node::Octahedron { .. }
            | Node::HexPrism { .. }
            | Node::Segment { .. }
            | Node::CylinderBetween { .. }
            | Node::CappedCone { .. }
            | Node::Cone { .. }
            | Node::RoundCone { .. }
            | Node::BoxFrame { .. }
            | Node::TriPrism { .. }
            | Node::CappedTorus { .. }
            | Node::Link { .. }
            | Node::Pyramid { .. } => self.exact(n),
            // max(|p| - h) is the box's excess itself.
            Node::CheapBox { .. } => Some(Floor {
                b: self.bounds.of(n),
                exact: false,
            }),
            // The 2D shapes are exact in their plane, their boxes all of z.
            Node::Circle { .. }
            | Node::Rect { .. }
            | Node::RoundRect { .. }
            | Node::Polygon { .. }
            | Node::Star { .. }
            | Node::Arc { .. } => self.exact(n),
            // iq's extrusion grows with the shape's field and is at least |z| - h.
            Node::Extrude { h, child } => self.moved(child, |c| capped(c, hi(h))),
            // The shape's excess at (|p.xz| - o, p.y) is at least the excess over the
            // cylinder its x extent sweeps, and that at least the cylinder's box's.
            Node::Revolve { o, child } => self.moved(child, |c| revolved_box(c, hi(o))),
            // Outside the inner box the child sees p moved by at most h: its copies moved
            // that far lie in the grown box.
            Node::Elongate { h, child } => self.moved(child, |c| elongated(h.map(hi), c)),
            Node::Gyroid { .. }
            | Node::Ellipsoid { .. }
            | Node::Stretch { .. }
            | Node::Edge { .. }
            | Node::Displace { .. } => None,
            Node::Transform { m, t, child } => {
                if is_translation(pool, &m) {
                    // The child sees p + t: its box moves by -t, for every t.
                    return self.moved(child, |c| translated(pool, &t, c));
                }
                let c = self.of(child)?;
                // A turn keeps the Euclidean distance, not the excess.
                if !c.exact {
                    return None;
                }
                // A 2D shape turned in its plane.
                if reads_xy(pool, &m)
                    && let Some(b) = planar_box(pool, &m, &t, &c.b)
                {
                    return Some(Floor { b, exact: true });
                }
                if !c.b.is_finite() {
                    return Some(Floor {
                        b: Aabb::infinite(),
                        exact: true,
                    });
                }
                let consts: Option<Vec<f32>> =
                    m.iter().chain(t.iter()).map(|&e| pool.known(e)).collect();
                let b = match consts {
                    Some(v) => rigid(&v.try_into().expect("12 constants"), &c.b),
                    None => moving_rigid(pool, &m, &t, &c.b),
                };
                Some(Floor { b, exact: true })
            }
            // s f(p / s) >= s d(p / s, B) = d(p, s B), for each s in its range.
            Node::Scale { s, child } => {
                let c = self.of(child)?;
                let s = pool.range(s);
                if s.lo <= 0.0 {
                    return None;
                }
                let scaled = |k: f32| Aabb {
                    lo: c.b.lo.map(|v| v * k),
                    hi: c.b.hi.map(|v| v * k),
                };
                Some(Floor {
                    b: scaled(s.lo).union(&scaled(s.hi)),
                    exact: c.exact,
                })
            }
            Node::Union(c) => self.union(n, &c, 0.0),
            // Each fold of a smooth minimum dips k / 4 at most (bounds.rs).
            Node::SmoothUnion { k, children } => {
                self.union(n, &children, smooth_dip(hi(k), children.len()))
            }
            Node::SmoothBlend {
                op, k, children, ..
            } => match op {
                crate::edges::Blend::Union => {
                    self.union(n, &children, smooth_dip(hi(k), children.len()))
                }
                crate::edges::Blend::Intersection => self.intersection(&children),
                crate::edges::Blend::Difference => self.of(*children.first()?),
            },
            // The (smooth) maximum is at least each child: the boxes' overlap bounds its
            // excess, which is the largest of theirs.
            Node::Intersection(c) | Node::SmoothIntersection { children: c, .. } => {
                self.intersection(&c)
            }
            // max(a, -b, ...) >= a, and so is the smooth maximum.
            Node::Difference(c) | Node::SmoothDifference { children: c, .. } => {
                self.of(*c.first()?)
            }
            // f - r, and |f| - t >= f - t: the box grown by r (or t) on every side.
            Node::Round { r: g, child } | Node::Onion { t: g, child } => {
                let c = self.of(child)?;
                // A negative r only moves the field out, and a shrunk box is not a floor of
                // the Euclidean distance at its corners.
                Some(Floor {
                    b: c.b.expand(hi(g).max(0.0)),
                    exact: c.exact,
                })
            }
            // Every cell's copy is the child moved by a whole period.
            Node::Repeat { period, child, .. } | Node::RepeatMirrored { period, child } => {
                self.moved(child, |c| repeated(pool, &period, c))
            }
            Node::RepeatLimited {
                period,
                count,
                child,
                ..
            } => self.moved(child, |c| limited(period.map(hi), count, c)),
            // The folded point's distance to the box made symmetric is the point's own.
            Node::Mirror { axes, child } => self.moved(child, |c| folded(axes, c)),
            Node::MirrorPlane {
                d,
                n: normal,
                child,
            } => {
                let c = self.of(child)?;
                if !c.exact {
                    return None;
                }
                let b = if c.b.is_finite() {
                    c.b.union(&mirrored(pool, normal, d, &c.b))
                } else {
                    Aabb::infinite()
                };
                Some(Floor { b, exact: true })
            }
            // Turned copies: the cylinder about the axis that holds every turn of the box.
            Node::RepeatPolar { axis, child, .. } => {
                let c = self.of(child)?;
                if !c.exact {
                    return None;
                }
                Some(Floor {
                    b: turned_about(&c.b, axis),
                    exact: true,
                })
            }
            // A warp folding could not remove is the identity only where it is constant.
            Node::Twist {
                rate, curve, child, ..
            } if pool.known_is(rate, 0.0) && pool.known_is(curve, 0.0) => self.of(child),
            Node::Taper {
                base, rate, child, ..
            } if pool.known_is(base, 1.0) && pool.known_is(rate, 0.0) => self.of(child),
            Node::Bend { rate, child, .. } if pool.known_is(rate, 0.0) => self.of(child),
            Node::Twist { .. } | Node::Taper { .. } | Node::Bend { .. } => None,
            // The corrected step is at least the distance to its box (eval.rs).
            Node::Corrected { lo, hi, .. } => Some(Floor {
                b: Aabb {
                    lo: lo.map(f32::from_bits),
                    hi: hi.map(f32::from_bits),
                },
                exact: true,
            }),
            // A bounded child is never nearer than the child itself.
            Node::Bounded { child, .. } | Node::Paint { child, .. } | Node::Def { child, .. } => {
                self.of(child)
            }
        }
    }

    /// The floor of a node that sees its child's field at moved points, which keeps whether
    /// it is the Euclidean distance: the child's box under `f`.
    fn moved(&mut self, child: N, f: impl FnOnce(&Aabb) -> Aabb) -> Option<Floor> {
        let c = self.of(child)?;
        Some(Floor {
            b: f(&c.b),
            exact: c.exact,
        })
    }

    /// A (smooth) union dipping at most `dip` below the minimum: the children's boxes'
    /// hull grown by `dip`, and the box of the grid `n` may be evaluated through.
    fn union(&mut self, n: N, children: &[N], dip: f32) -> Option<Floor> {
        let mut out: Option<Floor> = None;
        for &c in children {
            let f = self.of(c)?;
            out = Some(match out {
                None => f,
                Some(o) => Floor {
                    b: o.b.union(&f.b),
                    exact: o.exact && f.exact,
                },
            });
        }
        let mut out = out?;
        out.b = out.b.expand(dip);
        if let Some(g) = self.grid_box(n) {
            out.b = out.b.union(&g);
        }
        Some(out)
    }

    /// The box of the grid union `n` is evaluated through, if it has one: beyond it, the
    /// grid's field is at least the distance to it, not the flat union's.
    pub fn grid_box(&self, n: N) -> Option<Aabb> {
        let (_, g) = self.grids.iter().find(|(m, _)| *m == n)?;
        Some(Aabb {
            lo: g.lo,
            hi: g.hi(),
        })
    }

    /// The overlap of the children's boxes that have one: the maximum's excess over it is
    /// the largest of theirs.
    fn intersection(&mut self, children: &[N]) -> Option<Floor> {
        let boxes: Vec<Floor> = children.iter().filter_map(|&c| self.of(c)).collect();
        match boxes.as_slice() {
            [] => None,
            [one] => Some(*one),
            _ => Some(Floor {
                b: boxes
                    .iter()
                    .map(|f| f.b)
                    .reduce(|a, b| a.intersect(&b))
                    .expect("two or more"),
                exact: false,
            }),
        }
    }
}
