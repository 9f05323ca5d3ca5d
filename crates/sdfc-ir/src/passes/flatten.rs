//! Flattening: a union of unions is one n-ary union (likewise intersections), so the shader
//! takes one `min` chain; definitions stay as they are, since each is a function of its own.

use super::Rewrite;
use crate::expr::ExprPool;
use crate::node::{Graph, N, Node};

/// The flattening rule.
pub fn rule(_pool: &mut ExprPool, graph: &Graph, node: Node) -> Rewrite {
    match node {
        Node::Union(c) => {
            Rewrite::Keep(Node::Union(flat(graph, c, |n| matches!(n, Node::Union(_)))))
        }
        Node::Intersection(c) => Rewrite::Keep(Node::Intersection(flat(graph, c, |n| {
            matches!(n, Node::Intersection(_))
        }))),
        other => Rewrite::Keep(other),
    }
}

fn flat(graph: &Graph, children: Vec<N>, same: impl Fn(&Node) -> bool) -> Vec<N> {
    let mut out = Vec::with_capacity(children.len());
    let mut seen = std::collections::HashSet::with_capacity(children.len());
    for c in children {
        let node = graph.node(c);
        let inner = if same(node) { node.children() } else { vec![c] };
        // min(a, a) = a: a repeated child is dropped (a set keeps this linear for huge unions).
        out.extend(inner.into_iter().filter(|&n| seen.insert(n)));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flattens_nested_unions_and_drops_repeats() {
        let mut p = ExprPool::default();
        let mut g = Graph::default();
        let one = p.c(1.0);
        let two = p.c(2.0);
        let a = g.intern(Node::Sphere { r: one });
        let b = g.intern(Node::Sphere { r: two });
        let ab = g.intern(Node::Union(vec![a, b]));
        match rule(&mut p, &g, Node::Union(vec![ab, a])) {
            Rewrite::Keep(Node::Union(c)) => assert_eq!(c, vec![a, b]),
            _ => panic!(),
        }
        match rule(&mut p, &g, Node::Union(vec![a, a, b])) {
            Rewrite::Keep(Node::Union(c)) => assert_eq!(c, vec![a, b]),
            _ => panic!(),
        }
    }
}
