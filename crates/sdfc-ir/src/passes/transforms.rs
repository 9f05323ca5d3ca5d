//! Transform merging: a rigid motion of a rigid motion is one rigid motion, and a uniform
//! scale of a uniform scale is one scale.

use super::Rewrite;
use crate::expr::{E, ExprPool};
use crate::node::{Graph, Node};

/// The transform-merging rule.
pub fn rule(pool: &mut ExprPool, graph: &Graph, node: Node) -> Rewrite {
    match node {
        Node::Transform {
            m: m1,
            t: t1,
            child,
        } => match graph.node(child).clone() {
            // The inner child sees m2 (m1 p + t1) + t2.
            // A moving rotation inside an offset stays apart: merged, its offset would move
            // too, and the bound of the pair would become a sphere around the origin.
            Node::Transform { m: m2, .. }
                if m2.iter().any(|&e| pool.known(e).is_none())
                    && t1.iter().any(|&e| !pool.known_is(e, 0.0)) =>
            {
                Rewrite::Keep(Node::Transform {
                    m: m1,
                    t: t1,
                    child,
                })
            }
            Node::Transform {
                m: m2,
                t: t2,
                child: inner,
            } => {
                let m = mat_mul(pool, &m2, &m1);
                let mt = mat_vec(pool, &m2, &t1);
                let t = [0, 1, 2].map(|i| pool.add(mt[i], t2[i]));
                Rewrite::Keep(Node::Transform { m, t, child: inner })
            }
            _ => Rewrite::Keep(Node::Transform {
                m: m1,
                t: t1,
                child,
            }),
        },
        Node::Scale { s: s1, child } => match graph.node(child).clone() {
            Node::Scale {
                s: s2,
                child: inner,
            } => Rewrite::Keep(Node::Scale {
                s: pool.mul(s1, s2),
                child: inner,
            }),
            _ => Rewrite::Keep(Node::Scale { s: s1, child }),
        },
        other => Rewrite::Keep(other),
    }
}

/// `a * b` for row-major 3x3 matrices of expressions.
pub fn mat_mul(pool: &mut ExprPool, a: &[E; 9], b: &[E; 9]) -> [E; 9] {
    let mut out = [a[0]; 9];
    for r in 0..3 {
        for c in 0..3 {
            let mut acc = pool.mul(a[r * 3], b[c]);
            for k in 1..3 {
                let term = pool.mul(a[r * 3 + k], b[k * 3 + c]);
                acc = pool.add(acc, term);
            }
            out[r * 3 + c] = acc;
        }
    }
    out
}

/// `m * v`.
pub fn mat_vec(pool: &mut ExprPool, m: &[E; 9], v: &[E; 3]) -> [E; 3] {
    [0, 1, 2].map(|r| {
        let a = pool.mul(m[r * 3], v[0]);
        let b = pool.mul(m[r * 3 + 1], v[1]);
        let c = pool.mul(m[r * 3 + 2], v[2]);
        let ab = pool.add(a, b);
        pool.add(ab, c)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merges_chained_translations() {
        let mut p = ExprPool::default();
        let mut g = Graph::default();
        let (zero, one) = (p.c(0.0), p.c(1.0));
        let id = [one, zero, zero, zero, one, zero, zero, zero, one];
        let (a, b) = (p.c(-1.0), p.c(-2.0));
        let leaf = g.intern(Node::Sphere { r: one });
        let inner = g.intern(Node::Transform {
            m: id,
            t: [a, zero, zero],
            child: leaf,
        });
        match rule(
            &mut p,
            &g,
            Node::Transform {
                m: id,
                t: [zero, b, zero],
                child: inner,
            },
        ) {
            Rewrite::Keep(Node::Transform { t, child, .. }) => {
                assert_eq!(child, leaf);
                assert_eq!(
                    t.map(|e| p.constant(e)),
                    [Some(-1.0), Some(-2.0), Some(0.0)]
                );
            }
            _ => panic!("expected one merged transform"),
        }
    }
}
