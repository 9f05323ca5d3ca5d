//! A uniform grid of cell lists over a union of instances (exact primitives under rigid
//! motions and uniform scales), baked at compile time so that a union of N leaves costs a
//! handful of evaluations per point instead of N, in data rather than code.
//!
//! Each cell lists every child that can be the nearest one anywhere in the cell: with `c` the
//! cell's centre and `h` its half-diagonal, child `i` is listed when
//! `d_i(c) <= min_j d_j(c) + 2h` (the fields are 1-Lipschitz, so a child left out is farther
//! than the nearest listed one at every point of the cell). Inside the grid the field is
//! therefore the flat union's, bit for bit (`min` does not round). Outside it the field is
//! `sqrt(d(q)^2 + e^2)`, with `q` the nearest point of the grid and `e = |p - q|`: every
//! child lies inside the grid, so for an exact field this is at most the true distance, it
//! meets the inside value on the grid's faces, and it is 1-Lipschitz.

use glam::{Mat3, Vec3};

use crate::bounds::{Aabb, Bounds};
use crate::eval::{Frame, sd_box, sd_sphere};
use crate::expr::ExprPool;
use crate::node::{Graph, N, Node};

/// A union of spheres alone with fewer than this stays flat: its code is small and as fast.
/// On lavapipe 64 spheres are up to 1.4x slower through the grid (compute pass), 100 as
/// fast and 300 2.5-3x faster (docs/performance.md).
pub const MIN_SPHERES: usize = 100;

/// A union with boxes among its instances and fewer instances than this stays flat: a box's
/// record is 17 words to a sphere's 5, and on lavapipe 150 mixed instances were 2.2x slower
/// through the grid, 400 1.1x faster (and their flat pipeline took 24 s to build, against 5).
pub const MIN_INSTANCES: usize = 400;

/// Cells per child the grid aims at, up to [`MAX_CELLS`]: fine cells list one or two
/// children each, which on SIMD hardware beats the memory they cost (100 spheres on
/// lavapipe: 178 ms per frame at 8 cells per child, 100 at 32, 84 at 128, 63 at 512).
const CELLS_PER_CHILD: f32 = 512.0;

/// The side, in cells, of the bins that children are sorted into while the lists are built.
const BIN: u32 = 4;

/// The most cells a grid has, whatever the union's size.
const MAX_CELLS: usize = 1 << 21;

/// Calls `visit` with every cell of a `res` grid at Chebyshev distance `r` from cell `c`.
fn ring(res: [u32; 3], c: [u32; 3], r: i64, mut visit: impl FnMut([u32; 3])) {
    let span = |a: usize| (c[a] as i64 - r).max(0)..=(c[a] as i64 + r).min(res[a] as i64 - 1);
    let (x_lo, x_hi) = (c[0] as i64 - r, c[0] as i64 + r);
    for z in span(2) {
        for y in span(1) {
            let mut cell = |x: i64| visit([x as u32, y as u32, z as u32]);
            if (z - c[2] as i64).abs() == r || (y - c[1] as i64).abs() == r {
                span(0).for_each(&mut cell);
            } else {
                // Inside the shell's y and z range only the two x ends are on it.
                if x_lo >= 0 {
                    cell(x_lo);
                }
                if r > 0 && x_hi < res[0] as i64 {
                    cell(x_hi);
                }
            }
        }
    }
}

/// How far `p` is outside box `b` (0 inside it).
fn outside(b: &Aabb, p: Vec3) -> f32 {
    let (c, h) = b.centre_half();
    ((p - Vec3::from(c)).abs() - Vec3::from(h))
        .max(Vec3::ZERO)
        .length()
}

/// What an instance is, as its record stores it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Instance {
    /// The rigid map into the instance's frame: `q = rotation * p + translation`.
    pub rotation: Mat3,
    /// Its translation.
    pub translation: Vec3,
    /// Half sizes (a sphere's radius in x), scaled by the instance's uniform scales.
    pub half: Vec3,
    /// 0 for a sphere, 1 for a box.
    pub kind: u32,
    /// The innermost material painting it, if any.
    pub material: Option<u32>,
}

impl Instance {
    /// The instance that node `n` (an [`is_instance`] chain) stands for.
    /// Spheres and boxes are homogeneous, `s f(q / s; h) = f(q; s h)`, so the chain's uniform
    /// scales move into the sizes and the map stays rigid.
    pub fn of(graph: &Graph, pool: &ExprPool, n: N) -> Instance {
        let k = |e| {
            pool.known(e)
                .expect("an instance's parameters are constant")
        };
        // The point the current node sees is `a * p + b`; its distance is multiplied by `s`.
        let (mut a, mut b, mut s) = (Mat3::IDENTITY, Vec3::ZERO, 1.0f32);
        let mut material = None;
        let mut n = n;
        loop {
            match graph.node(n) {
                Node::Transform { m, t, child } => {
                    let m = Mat3::from_cols_array(&m.map(k)).transpose();
                    a = m * a;
                    b = m * b + Vec3::from(t.map(k));
                    n = *child;
                }
                Node::Scale { s: f, child } => {
                    let f = k(*f);
                    (a, b, s) = (a / f, b / f, s * f);
                    n = *child;
                }
                Node::Paint { material: m, child } => {
                    material = Some(*m);
                    n = *child;
                }
                Node::Sphere { r } => {
                    return Instance::new(a, b, s, Vec3::new(k(*r), 0.0, 0.0), 0, material);
                }
                Node::Box { h } => {
                    return Instance::new(a, b, s, Vec3::from(h.map(k)), 1, material);
                }
                other => unreachable!("not an instance: {other:?}"),
            }
        }
    }

    /// Its exact distance at `p`.
    pub fn distance(&self, p: Vec3) -> f32 {
        let q = self.rotation * p + self.translation;
        if self.kind == 0 {
            sd_sphere(q, self.half.x)
        } else {
            sd_box(q, self.half)
        }
    }

    /// The material code its record stores: the IR material plus 1, or 0 for none.
    pub fn code(&self) -> u32 {
        self.material.map_or(0, |m| m + 1)
    }

    fn new(a: Mat3, b: Vec3, s: f32, h: Vec3, kind: u32, material: Option<u32>) -> Instance {
        Instance {
            rotation: a * s,
            translation: b * s,
            half: h * s,
            kind,
            material,
        }
    }
}

/// A baked grid over the children of one union.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// The grid's smallest corner.
    pub lo: [f32; 3],
    /// The side of a (cubic) cell.
    pub cell: f32,
    /// Cells along each axis.
    pub res: [u32; 3],
    /// The union's instances, which `items` index.
    pub children: Vec<N>,
    /// The same instances as closed-form fields (what the shaders' records hold).
    pub instances: Vec<Instance>,
    /// The union's other children, evaluated beside the grid as they are.
    pub rest: Vec<N>,
    /// Cell `k`'s list is `items[offsets[k]..offsets[k + 1]]`; cells run x fastest.
    pub offsets: Vec<u32>,
    /// The cell lists, each in increasing child order.
    pub items: Vec<u32>,
}

/// Whether `n` is an instance: a sphere or an exact box under rigid motions, uniform scales
/// and materials, every parameter constant. Their fields are exact distances, which the
/// grid's outside formula and its pruning by bounding boxes rely on.
pub fn is_instance(graph: &Graph, pool: &ExprPool, n: N) -> bool {
    let constant = |e| pool.known(e).is_some();
    match graph.node(n) {
        Node::Sphere { r } => constant(*r),
        Node::Box { h } => h.iter().all(|&e| constant(e)),
        Node::Transform { m, t, child } => {
            m.iter().chain(t.iter()).all(|&e| constant(e)) && is_instance(graph, pool, *child)
        }
        Node::Scale { s, child } => {
            pool.known(*s).is_some_and(|s| s > 0.0) && is_instance(graph, pool, *child)
        }
        Node::Paint { child, .. } => is_instance(graph, pool, *child),
        _ => false,
    }
}

/// Whether a union of `children` becomes a grid: at least [`MIN_SPHERES`] of them are
/// instances, all spheres, or at least [`MIN_INSTANCES`] (the other children, such as a
/// ground plane, stay beside it).
pub fn qualifies(graph: &Graph, pool: &ExprPool, children: &[N]) -> bool {
    let instances: Vec<N> = children
        .iter()
        .copied()
        .filter(|&c| is_instance(graph, pool, c))
        .collect();
    let spheres = instances
        .iter()
        .all(|&c| Instance::of(graph, pool, c).kind == 0);
    instances.len() >= if spheres { MIN_SPHERES } else { MIN_INSTANCES }
}

impl Grid {
    /// The grid over the instances among a union's `children` (which must
    /// [`qualify`](qualifies)), their fields evaluated in closed form.
    pub fn build(graph: &Graph, pool: &ExprPool, children: &[N]) -> Grid {
        let (children, rest): (Vec<N>, Vec<N>) =
            children.iter().partition(|&&c| is_instance(graph, pool, c));
        let mut bounds = Bounds::new(graph, pool);
        let boxes: Vec<Aabb> = children.iter().map(|&c| bounds.of(c)).collect();
        let all = boxes
            .iter()
            .copied()
            .reduce(|a, b| a.union(&b))
            .unwrap_or(Aabb::centred([0.0; 3]));
        let (centre, half) = all.centre_half();
        let extent = half.map(|h| (2.0 * h).max(1e-6));
        let volume: f32 = extent.iter().product();
        let wanted = (children.len() as f32 * CELLS_PER_CHILD).min(MAX_CELLS as f32);
        let mut cell = (volume / wanted).cbrt();
        // Thin unions: no axis needs cells finer than a hundredth of the longest one.
        let longest = extent.iter().copied().fold(0.0, f32::max);
        cell = cell.max(longest / 128.0);
        // One cell of margin in all: every child's box lies strictly inside the grid.
        let res = extent.map(|e| (e / cell).ceil() as u32 + 1);
        let lo = [0, 1, 2].map(|a| centre[a] - res[a] as f32 * cell * 0.5);
        let instances = children
            .iter()
            .map(|&c| Instance::of(graph, pool, c))
            .collect();
        let mut grid = Grid {
            lo,
            cell,
            res,
            children,
            instances,
            rest,
            offsets: vec![0],
            items: vec![],
        };
        grid.fill(&boxes, longest);
        grid
    }

    /// The cell holding `p` (clamped into the grid), as (x, y, z).
    fn cell_of(&self, p: Vec3) -> [u32; 3] {
        [0, 1, 2].map(|a| {
            let i = ((p[a] - self.lo[a]) / self.cell).floor();
            (i.max(0.0) as u32).min(self.res[a] - 1)
        })
    }

    fn index(&self, c: [u32; 3]) -> usize {
        (c[0] + self.res[0] * (c[1] + self.res[1] * c[2])) as usize
    }

    /// Every cell's list, found by searching rings of bins (cubes of `BIN` cells) outward
    /// from it over the children binned by their boxes' centres, until no unseen child can be
    /// listed.
    fn fill(&mut self, boxes: &[Aabb], longest: f32) {
        let bres = self.res.map(|r| r.div_ceil(BIN));
        let bin_index = |b: [u32; 3]| (b[0] + bres[0] * (b[1] + bres[1] * b[2])) as usize;
        let mut bins: Vec<Vec<u32>> = vec![vec![]; bres.iter().product::<u32>() as usize];
        let mut reach: f32 = 0.0;
        for (i, b) in boxes.iter().enumerate() {
            let (c, h) = b.centre_half();
            let cell = self.cell_of(Vec3::from(c));
            bins[bin_index(cell.map(|v| v / BIN))].push(i as u32);
            reach = reach.max(Vec3::from(h).length());
        }
        let slack = 2.0 * self.cell * 3f32.sqrt() * 0.5 + 1e-4 * longest.max(1.0);
        let rings = *bres.iter().max().expect("three axes") as i64;
        // One slab of cells at a time: each slab's lists and their lengths.
        let this = &*self;
        let slab = |z: u32| {
            let (mut lengths, mut items) = (vec![], vec![]);
            let mut seen: Vec<(f32, u32)> = vec![];
            for y in 0..this.res[1] {
                for x in 0..this.res[0] {
                    let c = Vec3::new(x as f32, y as f32, z as f32) + 0.5;
                    let c = Vec3::from(this.lo) + c * this.cell;
                    seen.clear();
                    let mut best = f32::INFINITY;
                    for r in 0..=rings {
                        // Children binned r rings of bins away have centres at least
                        // (r - 1) bins and half a cell from c, so their exact fields are at
                        // least that less their reach.
                        let near = ((r - 1) as f32 * BIN as f32 + 0.5) * this.cell;
                        if r > 0 && near - reach > best + slack {
                            break;
                        }
                        ring(bres, [x, y, z].map(|v| v / BIN), r, |b| {
                            for &i in &bins[bin_index(b)] {
                                // An exact field is at least the distance to its box.
                                if outside(&boxes[i as usize], c) > best + slack {
                                    continue;
                                }
                                let d = this.instances[i as usize].distance(c);
                                best = best.min(d);
                                seen.push((d, i));
                            }
                        });
                    }
                    let start = items.len();
                    items.extend(
                        seen.iter()
                            .filter(|(d, _)| *d <= best + slack)
                            .map(|&(_, i)| i),
                    );
                    items[start..].sort_unstable();
                    lengths.push((items.len() - start) as u32);
                }
            }
            (lengths, items)
        };
        let slabs: Vec<u32> = (0..self.res[2]).collect();
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        let chunk = slabs.len().div_ceil(threads).max(1);
        let done: Vec<(Vec<u32>, Vec<u32>)> = std::thread::scope(|s| {
            let workers: Vec<_> = slabs
                .chunks(chunk)
                .map(|zs| s.spawn(|| zs.iter().map(|&z| slab(z)).collect::<Vec<_>>()))
                .collect();
            workers
                .into_iter()
                .flat_map(|w| w.join().expect("a grid worker panicked"))
                .collect()
        });
        for (lengths, items) in done {
            for n in lengths {
                let end = self.offsets.last().copied().unwrap_or(0) + n;
                self.offsets.push(end);
            }
            self.items.extend(items);
        }
    }

    /// The grid's largest corner.
    pub fn hi(&self) -> [f32; 3] {
        [0, 1, 2].map(|a| self.lo[a] + self.res[a] as f32 * self.cell)
    }

    /// How many cells the grid has.
    pub fn cells(&self) -> usize {
        self.offsets.len() - 1
    }

    /// The point of the grid nearest `p` and the list of the cell holding it: the children
    /// that can be nearest there.
    pub fn lookup(&self, p: Vec3) -> (Vec3, &[u32]) {
        let q = p.clamp(Vec3::from(self.lo), Vec3::from(self.hi()));
        let k = self.index(self.cell_of(q));
        (
            q,
            &self.items[self.offsets[k] as usize..self.offsets[k + 1] as usize],
        )
    }

    /// The field at `p` from `d`, the nearest listed child's distance at `q` (`p`'s nearest
    /// point of the grid): `d` inside the grid, `sqrt(d^2 + |p - q|^2)` beyond it.
    pub fn outside(d: f32, p: Vec3, q: Vec3) -> f32 {
        let e = (p - q).length();
        if e > 0.0 { (d * d + e * e).sqrt() } else { d }
    }

    /// The union's field at `p`: the nearest of the other children and of the instances,
    /// which are the nearest listed child of `p`'s cell inside the grid, and the grid's
    /// outside formula beyond it.
    pub fn distance(&self, frame: &Frame, p: Vec3) -> f32 {
        let (q, list) = self.lookup(p);
        let d = list.iter().fold(f32::INFINITY, |d, &i| {
            d.min(frame.distance_of(self.children[i as usize], q))
        });
        let rest = self.rest.iter().map(|&c| frame.distance_of(c, p));
        rest.fold(Grid::outside(d, p, q), f32::min)
    }
}
