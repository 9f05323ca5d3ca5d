//! The clip pass: the root union's constant planes are met analytically, and everything else
//! is bounded by one box.

use crate::bounds::{Aabb, Bounds};
use crate::node::Node;
use crate::program::Program;

/// Splits the root union into its constant planes and the bound of everything else.
pub(super) fn apply(program: &mut Program) {
    let children = match program.graph.node(program.root) {
        Node::Union(c) => c.clone(),
        _ => vec![program.root],
    };
    let mut bounds = Bounds::new(&program.graph, &program.pool);
    let mut rest: Option<Aabb> = None;
    for c in children {
        let mut n = c;
        while let Node::Paint { child, .. } | Node::Def { child, .. } = program.graph.node(n) {
            n = *child;
        }
        if let Node::Plane { n: normal, d } = program.graph.node(n)
            && let (Some(x), Some(y), Some(z), Some(d)) = (
                program.pool.known(normal[0]),
                program.pool.known(normal[1]),
                program.pool.known(normal[2]),
                program.pool.known(*d),
            )
        {
            program.planes.push(([x, y, z], d));
            continue;
        }
        let b = bounds.of(c);
        rest = Some(rest.map_or(b, |r| r.union(&b)));
    }
    program.clip = rest.unwrap_or(Aabb {
        lo: [f32::INFINITY; 3],
        hi: [f32::NEG_INFINITY; 3],
    });
}
