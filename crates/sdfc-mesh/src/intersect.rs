//! Self-intersections: pairs of triangles that share no vertex yet cross each other.

use glam::{DVec3, IVec3, Vec3};
use rayon::prelude::*;
use std::collections::HashMap;

use crate::Mesh;

/// How many pairs of triangles without a common vertex cross each other (an edge of one
/// passes through the other's interior). Triangles that only touch are not counted.
pub fn self_intersections(mesh: &Mesh) -> usize {
    let p: Vec<DVec3> = mesh
        .positions
        .iter()
        .map(|&q| Vec3::from(q).as_dvec3())
        .collect();
    let tris = &mesh.triangles;
    if tris.is_empty() {
        return 0;
    }
    let edges: f64 = tris
        .iter()
        .map(|t| p[t[0] as usize].distance(p[t[1] as usize]))
        .sum();
    // Buckets about two edges wide, so each triangle falls in a few.
    let size = (2.0 * edges / tris.len() as f64).max(1e-12);
    let cell = |q: DVec3| (q / size).floor().as_ivec3();
    let range = |t: &[u32; 3]| {
        let c = t.map(|i| cell(p[i as usize]));
        (c[0].min(c[1]).min(c[2]), c[0].max(c[1]).max(c[2]))
    };
    let mut buckets: HashMap<IVec3, Vec<u32>> = HashMap::new();
    for (i, t) in tris.iter().enumerate() {
        let (lo, hi) = range(t);
        for z in lo.z..=hi.z {
            for y in lo.y..=hi.y {
                for x in lo.x..=hi.x {
                    buckets
                        .entry(IVec3::new(x, y, z))
                        .or_default()
                        .push(i as u32);
                }
            }
        }
    }
    buckets
        .par_iter()
        .map(|(&key, list)| {
            let mut n = 0;
            for (k, &a) in list.iter().enumerate() {
                for &b in &list[k + 1..] {
                    let (ta, tb) = (&tris[a as usize], &tris[b as usize]);
                    if ta.iter().any(|v| tb.contains(v)) {
                        continue;
                    }
                    // Count each pair once: in the lowest bucket both fall in.
                    let ((la, _), (lb, _)) = (range(ta), range(tb));
                    if la.max(lb) != key {
                        continue;
                    }
                    let (a3, b3) = (ta.map(|i| p[i as usize]), tb.map(|i| p[i as usize]));
                    n += usize::from(cross(&a3, &b3) || cross(&b3, &a3));
                }
            }
            n
        })
        .sum()
}

/// Whether an edge of `a` passes through the interior of `b`.
fn cross(a: &[DVec3; 3], b: &[DVec3; 3]) -> bool {
    (0..3).any(|i| segment_hits(a[i], a[(i + 1) % 3], b))
}

/// Möller–Trumbore, strictly inside the segment and the triangle (a margin of 1e-7 of each
/// parameter, so shared edges and touching corners do not count).
fn segment_hits(from: DVec3, to: DVec3, t: &[DVec3; 3]) -> bool {
    const EPS: f64 = 1e-7;
    let dir = to - from;
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let pvec = dir.cross(e2);
    let det = e1.dot(pvec);
    if det.abs() <= 1e-12 * dir.length() * e1.length() * e2.length() {
        return false;
    }
    let inv = 1.0 / det;
    let s = from - t[0];
    let u = s.dot(pvec) * inv;
    if u <= EPS || u >= 1.0 - EPS {
        return false;
    }
    let q = s.cross(e1);
    let v = dir.dot(q) * inv;
    if v <= EPS || u + v >= 1.0 - EPS {
        return false;
    }
    let along = e2.dot(q) * inv;
    along > EPS && along < 1.0 - EPS
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mesh(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> Mesh {
        Mesh {
            positions: positions.to_vec(),
            colors: vec![[0.0; 3]; positions.len()],
            triangles: triangles.to_vec(),
            ..Mesh::default()
        }
    }

    #[test]
    fn crossing_triangles_are_counted_and_touching_ones_are_not() {
        let flat = [[-1.0, -1.0, 0.0], [1.0, -1.0, 0.0], [0.0, 1.0, 0.0]];
        let cases: [(&[[f32; 3]], usize); 4] = [
            // A vertical triangle through the flat one.
            (&[[0.0, 0.0, -1.0], [0.0, 0.0, 1.0], [0.0, 0.5, 0.5]], 1),
            // Above it.
            (&[[0.0, 0.0, 0.5], [0.0, 0.0, 1.0], [0.0, 0.5, 0.5]], 0),
            // Standing on it: a corner touches its interior.
            (&[[0.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.5, 0.5]], 0),
            // Beside it, far away.
            (&[[5.0, 0.0, -1.0], [5.0, 0.0, 1.0], [5.0, 0.5, 0.5]], 0),
        ];
        for (other, want) in cases {
            let positions: Vec<[f32; 3]> = flat.iter().chain(other).copied().collect();
            let m = mesh(&positions, &[[0, 1, 2], [3, 4, 5]]);
            assert_eq!(self_intersections(&m), want, "{other:?}");
        }
        // Sharing a vertex never counts: neighbours in a fan.
        let fan = mesh(
            &[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            &[[0, 1, 2], [0, 2, 3]],
        );
        assert_eq!(self_intersections(&fan), 0);
    }
}
