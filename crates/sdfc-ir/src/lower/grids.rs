//! The grid pass: every union reached from the scene that qualifies for a baked grid of cell
//! lists gets one, which the evaluator and the shaders walk instead of the flat union.

use std::collections::HashSet;

use crate::grid::{self, Grid};
use crate::node::{N, Node};
use crate::program::{Program, Texture};

/// Bakes a grid for each qualifying union reachable from the root, except under a definition
/// a distance texture reads: the grid is a bound outside its box, and bands read values.
pub(super) fn apply(program: &mut Program) {
    let exact = reachable(
        program,
        program.materials.iter().filter_map(|m| match m.texture {
            Some(Texture::DistanceBands { def, .. }) => program.defs.get(def).map(|d| d.node),
            _ => None,
        }),
    );
    let mut unions: Vec<(N, &[N])> = reachable(program, [program.root])
        .into_iter()
        .filter(|n| !exact.contains(n))
        .filter_map(|n| match program.graph.node(n) {
            Node::Union(c) if grid::qualifies(&program.graph, &program.pool, c) => {
                Some((n, c.as_slice()))
            }
            _ => None,
        })
        .collect();
    unions.sort_unstable_by_key(|(n, _)| *n);
    // Instances are constant, so the lists hold at every time.
    let grids: Vec<(N, Grid)> = unions
        .into_iter()
        .map(|(n, c)| (n, Grid::build(&program.graph, &program.pool, c)))
        .collect();
    program.grids = grids;
}

/// Every node reachable from `starts`.
fn reachable(program: &Program, starts: impl IntoIterator<Item = N>) -> HashSet<N> {
    let mut seen = HashSet::new();
    let mut stack: Vec<N> = starts.into_iter().collect();
    while let Some(n) = stack.pop() {
        if seen.insert(n) {
            stack.extend(program.graph.node(n).children());
        }
    }
    seen
}
