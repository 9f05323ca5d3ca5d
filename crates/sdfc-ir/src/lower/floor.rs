//! The floor pass: the box the field never comes nearer than, its root planes aside, which
//! lets soft shadow rays stop once no later sample can darken them (`Program::floor`).

use super::clip::{constant_plane, root_children};
use crate::bounds::{Aabb, Floors};
use crate::program::Program;

/// Sets `program.floor` from the root's children, leaving out the planes the clip pass met
/// analytically (the shadow rays take those planes' own, linear, values).
pub(super) fn apply(program: &mut Program) {
    let mut floors = Floors::new(&program.graph, &program.pool, &program.grids);
    let mut floor = Some(Aabb::empty());
    for c in root_children(program) {
        if program.accel.clip && constant_plane(program, c).is_some() {
            continue;
        }
        floor = match (floor, floors.of(c)) {
            (Some(a), Some(f)) => Some(a.union(&f.b)),
            _ => None,
        };
    }
    // The root union's own grid, as floors() would take it for a union inside.
    let grid = floors.grid_box(program.root);
    program.floor = floor.map(|f| grid.map_or(f, |g| f.union(&g)));
}
