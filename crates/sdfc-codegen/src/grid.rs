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
//! - the records, all of one size: where every instance is a sphere, [`SPHERE`] words each
//!   (its centre, its radius and its material code); otherwise [`BOX`] words each: three
//!   rows `(r, t)` of the rigid map into its frame (`q_i = r · p + t`), its half sizes, its
//!   rounding and its material code, the distance being `sd_box(q, h) - rounding` (exact: a
//!   box is rounded by 0, a sphere of radius `r` is a box of no size rounded by `r`). The
//!   code is the IR material plus 1, or 0 where the instance is unpainted and takes its
//!   union's material.
//!
//! The shaders take the header's values from constants (`GRIDn_LO`, `GRIDn_CELL`,
//! `GRIDn_RES`, `GRIDn_RECORDS`), which saves loads in every step on every pixel, and
//! `GRIDn_KINDS` (0 all spheres, 1 otherwise) gives the records' form: one form per grid
//! keeps the walk free of a branch on each instance's kind, which costs both paths on SIMD
//! hardware.

use sdfc_ir::Program;
use sdfc_ir::grid::{Grid, Instance};

/// Words in a grid's header.
pub const HEADER: usize = 8;

/// Words in a sphere's record.
pub const SPHERE: usize = 5;

/// Words in a record of a grid that has boxes.
pub const BOX: usize = 17;

/// Instance `i`'s record's words, in the short form of an all-sphere grid where `spheres`.
fn record(i: &Instance, spheres: bool) -> Vec<u32> {
    let mut out: Vec<u32> = if spheres {
        // |R p + t| = |p - c| for the centre c = -R^T t: a ball needs no turn.
        let c = -(i.rotation.transpose() * i.translation);
        [c.x, c.y, c.z, i.half.x].map(f32::to_bits).to_vec()
    } else {
        let r = i.rotation.transpose().to_cols_array();
        let t = i.translation;
        // A ball is a box of no size, rounded by its radius.
        let (h, rounding) = if i.kind == 0 {
            (glam::Vec3::ZERO, i.half.x)
        } else {
            (i.half, 0.0)
        };
        let rows = [
            r[0], r[1], r[2], t.x, r[3], r[4], r[5], t.y, r[6], r[7], r[8], t.z,
        ];
        rows.iter()
            .chain(&[h.x, h.y, h.z, rounding])
            .map(|v| v.to_bits())
            .collect()
    };
    out.push(i.code());
    out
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

/// How many words grid `g` takes: its header, offsets and items, then its records.
fn words(g: &Grid) -> usize {
    records_start(g) + g.instances.len() * record_words(g)
}

/// The size of each of grid `g`'s records.
fn record_words(g: &Grid) -> usize {
    if kinds(g) == 0 { SPHERE } else { BOX }
}

/// Grid `g`'s records, one after another.
fn records(g: &Grid) -> Vec<u32> {
    let spheres = kinds(g) == 0;
    g.instances
        .iter()
        .flat_map(|i| record(i, spheres))
        .collect()
}

/// Where grid `g`'s records start, in words from its block's start.
pub fn records_start(g: &Grid) -> usize {
    HEADER + g.offsets.len() + g.items.len()
}

/// The storage buffer's words for `program`: every baked grid, one after another. Empty
/// when the program has none (its shaders then declare no binding 2).
pub fn data(program: &Program) -> Vec<u32> {
    let mut out = vec![];
    for (_, g) in &program.grids {
        out.extend(g.lo.map(f32::to_bits));
        out.push(g.cell.to_bits());
        out.extend(g.res);
        out.push(records_start(g) as u32);
        out.extend(&g.offsets);
        out.extend(&g.items);
        out.extend(records(g));
    }
    out
}

/// Grid `g`'s record form: 0 where all its instances are spheres, 1 where it has boxes.
pub fn kinds(g: &Grid) -> u32 {
    u32::from(g.instances.iter().any(|i| i.kind != 0))
}

/// The distinct material codes of grid `g`'s instances, in increasing order.
pub fn codes(g: &Grid) -> Vec<u32> {
    let mut codes: Vec<u32> = g.instances.iter().map(Instance::code).collect();
    codes.sort_unstable();
    codes.dedup();
    codes
}
