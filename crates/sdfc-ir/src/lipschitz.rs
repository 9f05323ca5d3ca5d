//! Lipschitz bounds: how much a node's field can change per unit of distance. Sphere tracing
//! needs this at most 1; twists, tapers and bends raise it, and the compiler divides it out.

use crate::bounds::{Aabb, Bounds, taper_factor_max, taper_factor_min};
use crate::expr::ExprPool;
use crate::node::{Graph, N, Node};

/// The largest singular value of `[[d, a], [0, 1]]`: the stretch of a warp whose diagonal
/// scales by `d` and whose shear along the axis is `a`.
pub fn shear_norm(d: f32, a: f32) -> f32 {
    let s = d * d + a * a + 1.0;
    ((s + (s * s - 4.0 * d * d).max(0.0).sqrt()) * 0.5).sqrt()
}

/// How much a warp can stretch space within `region` (world coordinates of the warp node).
/// `None` means the warp is not defined there (a taper factor reaching zero).
pub fn warp_factor(pool: &ExprPool, node: &Node, region: &Aabb) -> Option<f32> {
    match *node {
        Node::Twist {
            axis, rate, curve, ..
        } => {
            let a = axis as usize;
            let slope = pool.max_abs(rate) + 2.0 * pool.max_abs(curve) * region.reach(a);
            Some(shear_norm(1.0, slope * region.radius_about(a)))
        }
        Node::Taper {
            axis, base, rate, ..
        } => {
            let a = axis as usize;
            let f_min = taper_factor_min(pool, base, rate, region.lo[a], region.hi[a]);
            if f_min.is_nan() || f_min <= 0.0 {
                return None;
            }
            let f_max = taper_factor_max(pool, base, rate, region.lo[a], region.hi[a]);
            Some(shear_norm(
                f_max,
                pool.max_abs(rate) * region.radius_about(a),
            ))
        }
        Node::Bend { rate, .. } => Some(1.0 + pool.max_abs(rate) * region.radius_about(2)),
        _ => Some(1.0),
    }
}

/// The Lipschitz bound of `n`'s field, as analysed from the graph.
pub fn lipschitz(graph: &Graph, pool: &ExprPool, bounds: &mut Bounds, n: N) -> f32 {
    let node = graph.node(n);
    let children = node.children();
    let child_max = |bounds: &mut Bounds| {
        children
            .iter()
            .map(|&c| lipschitz(graph, pool, bounds, c))
            .fold(1.0f32, f32::max)
    };
    match node {
        Node::Twist { child, .. } | Node::Taper { child, .. } | Node::Bend { child, .. } => {
            let l = lipschitz(graph, pool, bounds, *child);
            let region = bounds.of(n);
            l * warp_factor(pool, node, &region).unwrap_or(f32::INFINITY)
        }
        Node::Lipschitz { divisor, child } => {
            lipschitz(graph, pool, bounds, *child) / f32::from_bits(*divisor)
        }
        Node::Guard { child, .. } => lipschitz(graph, pool, bounds, *child).max(1.0),
        _ if children.is_empty() => 1.0,
        _ => child_max(bounds),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shear_norm_matches_known_values() {
        assert!((shear_norm(1.0, 0.0) - 1.0).abs() < 1e-6);
        assert!((shear_norm(2.0, 0.0) - 2.0).abs() < 1e-6);
        // The twist formula (a + sqrt(a² + 4)) / 2.
        let a = 3.0f32;
        assert!((shear_norm(1.0, a) - (a + (a * a + 4.0).sqrt()) / 2.0).abs() < 1e-5);
    }
}
