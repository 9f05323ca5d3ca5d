//! The mesh, and the two passes that build it: contour every block, then join the vertices.

use glam::{IVec3, Vec3};
use rayon::prelude::*;

use crate::cell::{self, NONE};
use crate::field::Field;
use crate::grid::Grid;
use crate::hermite::{self, Hermite, inside};
use crate::{BLOCK, Strategy, octree, qef, quads};

/// An indexed triangle mesh, counter-clockwise seen from outside, with a colour per vertex.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Linear RGB per vertex, 0..1.
    pub colors: Vec<[f32; 3]>,
    /// Triangles as vertex indices.
    pub triangles: Vec<[u32; 3]>,
    /// How it was made.
    pub stats: Stats,
}

/// What the mesher did.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Stats {
    /// Cells along each axis of the lattice, margin included.
    pub cells: [i32; 3],
    /// The cell edge.
    pub cell_size: f32,
    /// Octree nodes whose centre was evaluated.
    pub octree_nodes: u64,
    /// Blocks contoured (each [`BLOCK`]³ cells).
    pub blocks: usize,
    /// Blocks the uniform grid has.
    pub grid_blocks: u64,
    /// Quads left out because a cell they join had no vertex: only a field that breaks its
    /// Lipschitz bound can cause it, and the mesh then has holes.
    pub missing_quads: usize,
}

impl Mesh {
    /// The enclosed volume (the divergence theorem; exact for a closed mesh).
    pub fn volume(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| Vec3::from(self.positions[i as usize]).as_dvec3());
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    }

    /// The total area.
    pub fn area(&self) -> f64 {
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| Vec3::from(self.positions[i as usize]).as_dvec3());
                (b - a).cross(c - a).length() * 0.5
            })
            .sum()
    }
}

/// One contoured block: its corner values and, per cell, the vertex of each crossing edge.
pub(crate) struct Block {
    /// Block coordinates.
    pub key: IVec3,
    /// Field values at the (BLOCK + 1)³ lattice points.
    pub values: Vec<f32>,
    /// Per cell, an index into `tables` or [`NONE`].
    pub cells: Vec<u32>,
    /// Per contoured cell, the block-local vertex of each of its 12 edges (or [`NONE`]).
    pub tables: Vec<[u32; 12]>,
    /// Vertex positions.
    pub positions: Vec<Vec3>,
    /// Vertex colours.
    pub colors: Vec<[f32; 3]>,
}

/// Points per side of a block's lattice.
pub(crate) const SIDE: i32 = BLOCK + 1;

/// The index of lattice point `l` of a block.
pub(crate) fn lattice(l: IVec3) -> usize {
    (l.x + SIDE * (l.y + SIDE * l.z)) as usize
}

/// The index of cell `l` of a block.
pub(crate) fn cell_index(l: IVec3) -> usize {
    (l.x + BLOCK * (l.y + BLOCK * l.z)) as usize
}

/// Meshes the (already clipped) `field` on `grid`.
pub(crate) fn build(field: &dyn Field, grid: &Grid, strategy: Strategy) -> Mesh {
    let (keys, octree_nodes) = octree::active_blocks(field, grid, strategy);
    let blocks: Vec<Block> = keys
        .par_iter()
        .map(|&key| contour(field, grid, key))
        .collect();
    let mut offsets = Vec::with_capacity(blocks.len());
    let mut positions = vec![];
    let mut colors = vec![];
    for b in &blocks {
        offsets.push(positions.len() as u32);
        positions.extend_from_slice(&b.positions);
        colors.extend_from_slice(&b.colors);
    }
    let (triangles, missing_quads) = quads::join(&blocks, &offsets, &positions);
    Mesh {
        positions: positions.iter().map(|p| p.to_array()).collect(),
        colors,
        triangles,
        stats: Stats {
            cells: grid.cells.to_array(),
            cell_size: grid.h,
            octree_nodes,
            blocks: blocks.len(),
            grid_blocks: grid.blocks.as_i64vec3().element_product() as u64,
            missing_quads,
        },
    }
}

/// The corner values and cell vertices of block `key`.
fn contour(field: &dyn Field, grid: &Grid, key: IVec3) -> Block {
    let base = key * BLOCK;
    let mut values = Vec::with_capacity((SIDE * SIDE * SIDE) as usize);
    for z in 0..SIDE {
        for y in 0..SIDE {
            for x in 0..SIDE {
                values.push(field.distance(grid.point(base + IVec3::new(x, y, z))));
            }
        }
    }
    let mut block = Block {
        key,
        cells: vec![NONE; (BLOCK * BLOCK * BLOCK) as usize],
        tables: vec![],
        positions: vec![],
        colors: vec![],
        values,
    };
    let first = inside(block.values[0]);
    if block.values.iter().all(|&v| inside(v) == first) {
        return block;
    }
    // Each lattice edge's crossing, computed once for the (up to four) cells around it.
    let mut crossings: Vec<Option<Hermite>> = vec![None; block.values.len() * 3];
    let mut planes = Vec::with_capacity(12);
    for z in 0..BLOCK {
        for y in 0..BLOCK {
            for x in 0..BLOCK {
                let l = IVec3::new(x, y, z);
                let corner = |c: usize| block.values[lattice(l + corner_offset(c))];
                let mask = (0..8).fold(0u8, |m, c| m | (inside(corner(c)) as u8) << c);
                if mask == 0 || mask == 0xff {
                    continue;
                }
                let g = base + l;
                let (ids, count) = cell::components(mask, |n, s| {
                    let mut o = Vec3::splat(0.5);
                    o[n] = s as f32;
                    inside(field.distance(grid.point_at(g, o)))
                });
                let corners: [(Vec3, f32); 8] =
                    std::array::from_fn(|c| (grid.point(g + corner_offset(c)), corner(c)));
                let mut table = [NONE; 12];
                for k in 0..count {
                    planes.clear();
                    for e in (0..12).filter(|&e| ids[e] == k) {
                        let start = l + cell::edge_start(e);
                        let h = *crossings[lattice(start) * 3 + e / 4].get_or_insert_with(|| {
                            let (a, b) = cell::edge_corners(e);
                            hermite::crossing(
                                field,
                                grid.point(base + start),
                                corner(a),
                                grid.point(g + corner_offset(b)),
                                corner(b),
                                grid.h,
                            )
                        });
                        planes.push(h);
                        table[e] = block.positions.len() as u32;
                    }
                    let p = place(field, &planes, &corners, grid.h);
                    block.positions.push(p);
                    block.colors.push(field.color(p));
                }
                block.cells[cell_index(l)] = block.tables.len() as u32;
                block.tables.push(table);
            }
        }
    }
    block
}

/// The offset of cell corner `c`.
fn corner_offset(c: usize) -> IVec3 {
    IVec3::new((c & 1) as i32, (c >> 1 & 1) as i32, (c >> 2 & 1) as i32)
}

/// A component's vertex: the QEF point, settled onto the surface. Where the QEF point was
/// clamped so far from the surface that settling within the cell cannot reach it, the surface
/// point on the way from it to the nearest corner of the other sign, which is in the cell.
fn place(field: &dyn Field, planes: &[Hermite], corners: &[(Vec3, f32); 8], h: f32) -> Vec3 {
    let (lo, hi) = (corners[0].0, corners[7].0);
    let (p, d) = settle(field, qef::solve(planes, lo, hi), lo, hi, h);
    if d.abs() < 1e-3 * h {
        return p;
    }
    let other = corners
        .iter()
        .filter(|c| inside(c.1) != inside(d))
        .min_by(|a, b| a.0.distance_squared(p).total_cmp(&b.0.distance_squared(p)));
    match other {
        Some(&(c, dc)) => hermite::crossing(field, p, d, c, dc, h).p,
        None => p,
    }
}

/// Moves a QEF vertex onto the surface by Newton steps along the gradient, within its cell, while that brings
/// it closer: on curved patches the tangent planes meet slightly off the surface, and where
/// a feature was clamped the vertex is pulled back onto the shape.
fn settle(field: &dyn Field, mut p: Vec3, lo: Vec3, hi: Vec3, h: f32) -> (Vec3, f32) {
    let mut d = field.distance(p);
    for _ in 0..6 {
        if d.abs() < 1e-4 * h {
            break;
        }
        // Newton's step: exact for a plane, and for a corrected field (gradient below 1)
        // where a unit step would fall short.
        let g = hermite::gradient(field, p, h);
        if g.length_squared() < 1e-12 {
            break;
        }
        let q = (p - g * (d / g.length_squared())).clamp(lo, hi);
        let dq = field.distance(q);
        if dq.abs() >= d.abs() {
            break;
        }
        (p, d) = (q, dq);
    }
    (p, d)
}
