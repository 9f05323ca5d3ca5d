//! Whether a mesh is closed, consistently oriented and manifold, and its Euler characteristic.

use rayon::prelude::*;

use crate::Mesh;

/// The topology of a triangle mesh.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Topology {
    /// Vertices that some triangle uses.
    pub vertices: usize,
    /// Distinct undirected edges.
    pub edges: usize,
    /// Triangles.
    pub triangles: usize,
    /// Edges of one triangle only (holes).
    pub boundary_edges: usize,
    /// Edges of more than two triangles.
    pub non_manifold_edges: usize,
    /// Edges of two or more triangles that run it more often one way than the other (the
    /// orientation flips across it).
    pub misoriented_edges: usize,
    /// Vertices whose triangles are not one closed fan (a pinch, or a hole's rim).
    pub non_manifold_vertices: usize,
    /// Triangles that name a vertex twice.
    pub degenerate_triangles: usize,
    /// Connected pieces.
    pub components: usize,
    /// V - E + F: 2 per sphere-like piece, 0 per torus-like one.
    pub euler: i64,
}

impl Topology {
    /// Watertight: every edge is run as often in one direction as in the other, so the mesh
    /// bounds a solid and its volume is exact, though it may touch itself along an edge or at
    /// a vertex (see [`Topology::is_manifold`]).
    pub fn is_closed(&self) -> bool {
        self.boundary_edges == 0 && self.misoriented_edges == 0
    }

    /// Closed, every edge shared by exactly two triangles and every vertex a single fan: a
    /// 2-manifold without boundary, as printers and modellers want.
    pub fn is_manifold(&self) -> bool {
        self.is_closed()
            && self.non_manifold_edges == 0
            && self.non_manifold_vertices == 0
            && self.degenerate_triangles == 0
    }

    /// A one-line account: `closed and manifold`, or what is wrong.
    pub fn verdict(&self) -> String {
        if self.is_manifold() {
            return "closed and manifold".into();
        }
        let problems = [
            (self.boundary_edges, "boundary edges"),
            (self.non_manifold_edges, "edges of more than two triangles"),
            (self.misoriented_edges, "edges with flipped orientation"),
            (
                self.non_manifold_vertices,
                "non-manifold vertices (pinches)",
            ),
            (self.degenerate_triangles, "degenerate triangles"),
        ];
        let list: Vec<String> = problems
            .iter()
            .filter(|(n, _)| *n > 0)
            .map(|(n, what)| format!("{n} {what}"))
            .collect();
        let head = if self.is_closed() {
            "closed but NOT manifold"
        } else {
            "NOT closed"
        };
        format!("{head}: {}", list.join(", "))
    }
}

/// The topology of `mesh`.
pub fn check(mesh: &Mesh) -> Topology {
    let tris = &mesh.triangles;
    let mut t = Topology {
        triangles: tris.len(),
        degenerate_triangles: tris
            .iter()
            .filter(|[a, b, c]| a == b || b == c || c == a)
            .count(),
        ..Topology::default()
    };
    // Each directed edge keyed by its undirected pair, with whether it runs low to high.
    let mut directed: Vec<(u64, bool)> = tris
        .par_iter()
        .flat_map_iter(|&[a, b, c]| [(a, b), (b, c), (c, a)])
        .map(|(a, b)| ((u64::from(a.min(b)) << 32) | u64::from(a.max(b)), a < b))
        .collect();
    directed.par_sort_unstable();
    for group in directed.chunk_by(|x, y| x.0 == y.0) {
        t.edges += 1;
        let forward = group.iter().filter(|e| e.1).count();
        match group.len() {
            1 => t.boundary_edges += 1,
            n => {
                t.misoriented_edges += usize::from(2 * forward != n);
                t.non_manifold_edges += usize::from(n > 2);
            }
        }
    }
    let n = mesh.positions.len();
    let mut parent: Vec<u32> = (0..n as u32).collect();
    let mut used = vec![false; n];
    for &[a, b, c] in tris {
        for v in [a, b, c] {
            used[v as usize] = true;
        }
        unite(&mut parent, a, b);
        unite(&mut parent, b, c);
    }
    t.vertices = used.iter().filter(|&&u| u).count();
    t.components = (0..n as u32)
        .filter(|&v| used[v as usize] && root(&mut parent, v) == v)
        .count();
    t.non_manifold_vertices = non_manifold_vertices(n, tris, &used);
    t.euler = t.vertices as i64 - t.edges as i64 + t.triangles as i64;
    t
}

fn root(parent: &mut [u32], mut v: u32) -> u32 {
    while parent[v as usize] != v {
        parent[v as usize] = parent[parent[v as usize] as usize];
        v = parent[v as usize];
    }
    v
}

fn unite(parent: &mut [u32], a: u32, b: u32) {
    let (ra, rb) = (root(parent, a), root(parent, b));
    parent[ra as usize] = rb;
}

/// Vertices whose link (the far edge of each of their triangles) is not a single cycle.
fn non_manifold_vertices(n: usize, tris: &[[u32; 3]], used: &[bool]) -> usize {
    let mut start = vec![0usize; n + 1];
    for t in tris {
        for &v in t {
            start[v as usize + 1] += 1;
        }
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let mut fill = start.clone();
    let mut links = vec![(0u32, 0u32); start[n]];
    for &[a, b, c] in tris {
        for (v, x, y) in [(a, b, c), (b, c, a), (c, a, b)] {
            links[fill[v as usize]] = (x, y);
            fill[v as usize] += 1;
        }
    }
    (0..n)
        .into_par_iter()
        .filter(|&v| used[v] && !one_cycle(&links[start[v]..start[v + 1]]))
        .count()
}

/// Whether the directed edges form exactly one cycle through all of them.
fn one_cycle(link: &[(u32, u32)]) -> bool {
    let once = |f: fn(&(u32, u32)) -> u32, x: u32| link.iter().filter(|e| f(e) == x).count() == 1;
    if link.len() < 3
        || !link
            .iter()
            .all(|e| once(|e| e.0, e.0) && once(|e| e.1, e.1))
    {
        return false;
    }
    let (start, mut at) = link[0];
    let mut steps = 1;
    while at != start {
        let Some(e) = link.iter().find(|e| e.0 == at) else {
            return false;
        };
        at = e.1;
        steps += 1;
    }
    steps == link.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(triangles: &[[u32; 3]], vertices: usize) -> Mesh {
        Mesh {
            positions: vec![[0.0; 3]; vertices],
            colors: vec![[0.0; 3]; vertices],
            triangles: triangles.to_vec(),
            ..Mesh::default()
        }
    }

    const TETRA: [[u32; 3]; 4] = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]];

    #[test]
    fn a_tetrahedron_is_a_closed_sphere_and_damage_is_named() {
        let t = check(&mesh(&TETRA, 4));
        assert!(t.is_manifold(), "{t:?}");
        assert_eq!(
            (t.vertices, t.edges, t.triangles, t.euler, t.components),
            (4, 6, 4, 2, 1)
        );

        let open = check(&mesh(&TETRA[..3], 4));
        assert_eq!(open.boundary_edges, 3);
        assert!(!open.is_closed());

        let mut flipped = TETRA;
        flipped[0] = [0, 1, 2];
        let f = check(&mesh(&flipped, 4));
        assert_eq!(f.misoriented_edges, 3);
        assert!(f.verdict().starts_with("NOT closed"), "{}", f.verdict());

        // Two tetrahedra sharing edge 0-1: closed, but that edge has four triangles.
        let mut hinged = TETRA.to_vec();
        hinged.extend(
            TETRA
                .iter()
                .map(|t| t.map(|v| if v <= 1 { v } else { v + 2 })),
        );
        let e = check(&mesh(&hinged, 6));
        assert!(e.is_closed() && !e.is_manifold(), "{e:?}");
        assert_eq!(e.non_manifold_edges, 1);
        assert!(
            e.verdict()
                .starts_with("closed but NOT manifold: 1 edges of more than two"),
            "{}",
            e.verdict()
        );

        // Two tetrahedra sharing vertex 0: closed, but pinched there.
        let mut pinched = TETRA.to_vec();
        pinched.extend(
            TETRA
                .iter()
                .map(|t| t.map(|v| if v == 0 { 0 } else { v + 3 })),
        );
        let p = check(&mesh(&pinched, 7));
        assert!(p.is_closed() && !p.is_manifold(), "{p:?}");
        assert_eq!((p.non_manifold_vertices, p.components), (1, 1));
    }
}
