//! What to mesh: a definition's node, and the region when none is given (the shape's
//! conservative bound).

use sdfc_ir::Program;
use sdfc_ir::bounds::Bounds;
use sdfc_ir::node::N;

use crate::Region;

/// The bound of `node`'s shape over all times, grown by a thousandth of its size so that no
/// face of the shape lies on the clipping box; `None` when it is unbounded (a plane, an
/// infinite repetition) or empty.
pub fn bound(program: &Program, node: N) -> Option<Region> {
    let b = Bounds::new(&program.graph, &program.pool).of(node);
    if !b.is_finite() || (0..3).any(|i| b.lo[i] >= b.hi[i]) {
        return None;
    }
    let size = (0..3).map(|i| b.hi[i] - b.lo[i]).fold(0.0f32, f32::max);
    let b = b.expand(size * 1e-3);
    Some(Region { lo: b.lo, hi: b.hi })
}

/// The node of the definition called `name`, if the scene has one.
pub fn definition(program: &Program, name: &str) -> Option<N> {
    program.defs.iter().find(|d| d.name == name).map(|d| d.node)
}
