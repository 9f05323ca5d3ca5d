//! The baked grids' storage buffer (docs/host-interface.md, "Baked grids"): the words the
//! host binds at group 0, binding 2 for WGSL and GLSL 4.50 shaders whose program has grids,
//! and where each grid starts in them.
//!
//! Grid `g` is one block of little-endian `u32` words at `bases()[g]`:
//! - a header of 8 words: the grid's lowest corner (3 floats), its cell side (a float), its
//!   cells along x, y and z, and where its records start (words from the block's start);
//! - `cells + 1` offsets (cell `k`'s list is `items[offsets[k]..offsets[k + 1]]`, cells x
//!   fastest);
//! - the lists' items, each an instance's record number;
//! - one record of [`RECORD`] words per instance: three rows `(r, t)` of the rigid map into
//!   its frame (`q_i = r · p + t`), its half sizes (a sphere's radius in the first), and its
//!   kind (bits 0–7: 0 sphere, 1 box) with its material's code above (bits 8–31: the IR
//!   material plus 1, 0 where the instance is unpainted and takes its union's).

use glam::{Mat3, Vec3};
use sdfc_ir::Program;
use sdfc_ir::expr::ExprPool;
use sdfc_ir::grid::Grid;
use sdfc_ir::node::{Graph, N, Node};

/// Words in a grid's header.
pub const HEADER: usize = 8;

/// Words in one instance record.
pub const RECORD: usize = 16;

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
    /// The instance that node `n` (a [`sdfc_ir::grid::is_instance`] chain) stands for.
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

    fn new(a: Mat3, b: Vec3, s: f32, h: Vec3, kind: u32, material: Option<u32>) -> Instance {
        Instance {
            rotation: a * s,
            translation: b * s,
            half: h * s,
            kind,
            material,
        }
    }

    /// The material code its record stores: the IR material plus 1, or 0 for none.
    pub fn code(&self) -> u32 {
        self.material.map_or(0, |m| m + 1)
    }

    fn record(&self) -> [u32; RECORD] {
        let r = self.rotation.transpose().to_cols_array();
        let t = self.translation;
        let f = [
            r[0],
            r[1],
            r[2],
            t.x,
            r[3],
            r[4],
            r[5],
            t.y,
            r[6],
            r[7],
            r[8],
            t.z,
            self.half.x,
            self.half.y,
            self.half.z,
        ];
        let mut out = [0; RECORD];
        for (o, v) in out.iter_mut().zip(f) {
            *o = v.to_bits();
        }
        out[15] = self.kind | self.code() << 8;
        out
    }
}

/// Where each of the program's grids starts in [`data`], in `Program::grids` order.
pub fn bases(program: &Program) -> Vec<usize> {
    let mut at = 0;
    program
        .grids
        .iter()
        .map(|(_, g)| {
            let base = at;
            at += words(g);
            base
        })
        .collect()
}

/// How many words grid `g` takes.
fn words(g: &Grid) -> usize {
    HEADER + g.offsets.len() + g.items.len() + RECORD * g.children.len()
}

/// The storage buffer's words for `program`: every baked grid, one after another. Empty
/// when the program has none (its shaders then declare no binding 2).
pub fn data(program: &Program) -> Vec<u32> {
    let mut out = Vec::with_capacity(program.grids.iter().map(|(_, g)| words(g)).sum());
    for (_, g) in &program.grids {
        let records = HEADER + g.offsets.len() + g.items.len();
        out.extend(g.lo.map(f32::to_bits));
        out.push(g.cell.to_bits());
        out.extend(g.res);
        out.push(records as u32);
        out.extend(&g.offsets);
        out.extend(&g.items);
        for &c in &g.children {
            out.extend(Instance::of(&program.graph, &program.pool, c).record());
        }
    }
    out
}

/// The distinct material codes of grid `g`'s instances, in increasing order.
pub fn codes(program: &Program, g: &Grid) -> Vec<u32> {
    let mut codes: Vec<u32> = g
        .children
        .iter()
        .map(|&c| Instance::of(&program.graph, &program.pool, c).code())
        .collect();
    codes.sort_unstable();
    codes.dedup();
    codes
}
