//! The clip pass: the root union's constant planes are met analytically, and everything else
//! is bounded by one box.

use crate::bounds::{Aabb, Bounds};
use crate::node::{N, Node};
use crate::program::Program;

/// Splits the root union into its constant planes and the bound of everything else.
pub(super) fn apply(program: &mut Program) {
    let children = root_children(program);
    let mut bounds = Bounds::new(&program.graph, &program.pool);
    let mut rest: Option<Aabb> = None;
    for c in children {
        if let Some(plane) = constant_plane(program, c) {
            program.planes.push(plane);
            continue;
        }
        let b = bounds.of(c);
        rest = Some(rest.map_or(b, |r| r.union(&b)));
    }
    program.clip = rest.unwrap_or(Aabb::empty());
}

/// The root union's children, or the root alone.
pub(super) fn root_children(program: &Program) -> Vec<N> {
    match program.graph.node(program.root) {
        Node::Union(c) => c.clone(),
        _ => vec![program.root],
    }
}

/// `(n, d)` where `c` is the plane `dot(p, n) = d`, every parameter constant, under
/// materials and definitions.
pub(super) fn constant_plane(program: &Program, c: N) -> Option<([f32; 3], f32)> {
    let mut n = c;
    while let Node::Paint { child, .. } | Node::Def { child, .. } = program.graph.node(n) {
        n = *child;
    }
    let Node::Plane { n: normal, d } = program.graph.node(n) else {
        return None;
    };
    let known = |e| program.pool.known(e);
    Some((
        [known(normal[0])?, known(normal[1])?, known(normal[2])?],
        known(*d)?,
    ))
}
