//! Which blocks hold surface: an octree over the blocks that skips every node whose centre is
//! farther from the surface than its half-diagonal, which the 1-Lipschitz field proves
//! wholly inside or wholly outside.

use glam::{IVec3, Vec3};
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};

use crate::field::Field;
use crate::grid::Grid;
use crate::{BLOCK, Strategy};

/// The blocks to contour, in a deterministic order, and how many octree nodes were evaluated.
pub(crate) fn active_blocks(
    field: &dyn Field,
    grid: &Grid,
    strategy: Strategy,
) -> (Vec<IVec3>, u64) {
    match strategy {
        Strategy::Uniform => {
            let b = grid.blocks;
            let all = (0..b.z)
                .flat_map(|z| {
                    (0..b.y).flat_map(move |y| (0..b.x).map(move |x| IVec3::new(x, y, z)))
                })
                .collect();
            (all, 0)
        }
        Strategy::Adaptive => {
            let size = (grid.blocks.max_element() as u32).next_power_of_two() as i32;
            let evals = AtomicU64::new(0);
            let blocks = visit(field, grid, IVec3::ZERO, size, &evals);
            (blocks, evals.into_inner())
        }
    }
}

/// The blocks under the node of `size` blocks at block `origin` that may hold surface.
fn visit(
    field: &dyn Field,
    grid: &Grid,
    origin: IVec3,
    size: i32,
    evals: &AtomicU64,
) -> Vec<IVec3> {
    if origin.cmpge(grid.blocks).any() {
        return vec![];
    }
    let cells = (size * BLOCK) as f32;
    let centre = grid.point_at(origin * BLOCK, Vec3::splat(cells * 0.5));
    let half_diagonal = cells * grid.h * 3f32.sqrt() * 0.5;
    evals.fetch_add(1, Ordering::Relaxed);
    // The slack covers rounding in the field and in the centre's position.
    if field.distance(centre).abs() > half_diagonal * 1.001 + grid.h * 1e-3 {
        return vec![];
    }
    if size == 1 {
        return vec![origin];
    }
    let half = size / 2;
    let child = |i: i32| origin + IVec3::new(i & 1, i >> 1 & 1, i >> 2 & 1) * half;
    if size >= 4 {
        (0..8)
            .into_par_iter()
            .flat_map_iter(|i| visit(field, grid, child(i), half, evals))
            .collect()
    } else {
        (0..8)
            .flat_map(|i| visit(field, grid, child(i), half, evals))
            .collect()
    }
}
