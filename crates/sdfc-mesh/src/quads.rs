//! The second pass: one quad (two triangles) across every sign-changing lattice edge, through
//! the vertices of the four cells around it.

use glam::{IVec3, Vec3};
use rayon::prelude::*;
use std::collections::HashMap;

use crate::BLOCK;
use crate::cell::{self, NONE};
use crate::hermite::inside;
use crate::mesh::{Block, cell_index, lattice};

/// The triangles joining the blocks' vertices (indexed over all blocks in order), and how many
/// quads had a cell without a vertex.
/// `offsets[i]` is block `i`'s first vertex in `positions`, all blocks' vertices in order.
pub(crate) fn join(
    blocks: &[Block],
    offsets: &[u32],
    positions: &[Vec3],
) -> (Vec<[u32; 3]>, usize) {
    let index: HashMap<IVec3, usize> = blocks.iter().enumerate().map(|(i, b)| (b.key, i)).collect();
    let vertex = |g: IVec3, e: usize| -> Option<u32> {
        let key = g.div_euclid(IVec3::splat(BLOCK));
        let &i = index.get(&key)?;
        let b = &blocks[i];
        let slot = b.cells[cell_index(g - key * BLOCK)];
        if slot == NONE {
            return None;
        }
        let v = b.tables[slot as usize][e];
        (v != NONE).then(|| offsets[i] + v)
    };
    let parts: Vec<(Vec<[u32; 3]>, usize)> = blocks
        .par_iter()
        .map(|b| {
            let mut tris = vec![];
            let mut missing = 0;
            if b.tables.is_empty() {
                return (tris, missing);
            }
            for z in 0..BLOCK {
                for y in 0..BLOCK {
                    for x in 0..BLOCK {
                        let l = IVec3::new(x, y, z);
                        let f0 = b.values[lattice(l)];
                        for a in 0..3 {
                            let f1 = b.values[lattice(l + IVec3::AXES[a])];
                            if inside(f0) == inside(f1) {
                                continue;
                            }
                            let (p, q) = ((a + 1) % 3, (a + 2) % 3);
                            let g = b.key * BLOCK + l;
                            // Counter-clockwise around the edge seen from +a.
                            let around = [(0, 0), (1, 0), (1, 1), (0, 1)].map(|(u, v)| {
                                let cell =
                                    g - IVec3::AXES[p] * u as i32 - IVec3::AXES[q] * v as i32;
                                vertex(cell, cell::edge(a, u, v))
                            });
                            let [Some(v0), Some(v1), Some(v2), Some(v3)] = around else {
                                missing += 1;
                                continue;
                            };
                            // The surface faces +a where the edge leaves the inside.
                            let quad = if inside(f0) {
                                [v0, v1, v2, v3]
                            } else {
                                [v3, v2, v1, v0]
                            };
                            tris.extend(split(quad, |i| positions[i as usize]));
                        }
                    }
                }
            }
            (tris, missing)
        })
        .collect();
    let missing = parts.iter().map(|p| p.1).sum();
    (parts.into_iter().flat_map(|p| p.0).collect(), missing)
}

/// The quad as two triangles, split along the diagonal that leaves them closer to coplanar,
/// which keeps a crease the quad straddles from being folded the wrong way.
fn split(q: [u32; 4], at: impl Fn(u32) -> Vec3) -> [[u32; 3]; 2] {
    let p = q.map(&at);
    let normal =
        |a: usize, b: usize, c: usize| (p[b] - p[a]).cross(p[c] - p[a]).normalize_or_zero();
    let across02 = normal(0, 1, 2).dot(normal(0, 2, 3));
    let across13 = normal(0, 1, 3).dot(normal(1, 2, 3));
    if across02 >= across13 {
        [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]
    } else {
        [[q[0], q[1], q[3]], [q[1], q[2], q[3]]]
    }
}
