//! Rewrite rules applied to every node as it is built: identity removal, transform merging
//! and flattening. Constant folding happens in the expression pool itself.
//!
//! Running them at construction time, bottom-up, means each rule only ever sees children that
//! are already simplified, so one pass over the scene reaches the fixed point.

pub mod bvh;
pub mod flatten;
pub mod identity;
pub mod transforms;

use crate::expr::ExprPool;
use crate::node::{Graph, N, Node};

/// What a rule decided for a node.
pub enum Rewrite {
    /// The node is equivalent to this existing node.
    Replace(N),
    /// Keep (possibly rewritten) this node.
    Keep(Node),
}

/// Applies every rule to `node`, then interns what is left.
pub fn build(pool: &mut ExprPool, graph: &mut Graph, node: Node) -> N {
    let mut node = node;
    for rule in [identity::rule, transforms::rule, flatten::rule] {
        match rule(pool, graph, node) {
            Rewrite::Replace(n) => return n,
            Rewrite::Keep(next) => node = next,
        }
    }
    graph.intern(node)
}
