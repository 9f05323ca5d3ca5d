//! The quadric error function of dual contouring: the point nearest, in least squares, to the
//! tangent planes of a cell's crossings, regularised towards their mass point.

use glam::{DMat3, DVec3, Vec3};

use crate::hermite::Hermite;

/// Eigenvalues below this fraction of the largest are dropped: along those directions the
/// planes are nearly parallel (a flat or gently curved patch), and the vertex stays at the
/// mass point instead of running off along them.
const TRUNCATE: f64 = 0.01;

/// The QEF minimiser of `planes`, clamped to the box `lo..hi`.
pub(crate) fn solve(planes: &[Hermite], lo: Vec3, hi: Vec3) -> Vec3 {
    let count = planes.len().max(1) as f64;
    let mass = planes.iter().map(|h| h.p.as_dvec3()).sum::<DVec3>() / count;
    let mut ata = DMat3::ZERO;
    let mut atb = DVec3::ZERO;
    for h in planes {
        let n = h.n.as_dvec3();
        ata += DMat3::from_cols(n * n.x, n * n.y, n * n.z);
        atb += n * n.dot(h.p.as_dvec3() - mass);
    }
    let (values, vectors) = eigen(ata);
    let largest = values.max_element();
    let mut x = mass;
    if largest > 0.0 {
        for i in 0..3 {
            if values[i] > TRUNCATE * largest {
                let v = vectors.col(i);
                x += v * (v.dot(atb) / values[i]);
            }
        }
    }
    x.as_vec3().clamp(lo, hi)
}

/// The eigenvalues and eigenvectors (as columns) of the symmetric matrix `m`, by cyclic
/// Jacobi rotations, which are exact to rounding for 3×3 matrices in a few sweeps.
fn eigen(m: DMat3) -> (DVec3, DMat3) {
    let mut a = m.to_cols_array_2d();
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..16 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        if off < 1e-24 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q].abs() < 1e-30 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            // a <- Jᵀ a J, with J the rotation in the (p, q) plane.
            for row in &mut a {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    let values = DVec3::new(a[0][0], a[1][1], a[2][2]);
    // v's rows are the coordinates, its columns the eigenvectors.
    let vectors = DMat3::from_cols(
        DVec3::new(v[0][0], v[1][0], v[2][0]),
        DVec3::new(v[0][1], v[1][1], v[2][1]),
        DVec3::new(v[0][2], v[1][2], v[2][2]),
    );
    (values, vectors)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane(p: [f32; 3], n: [f32; 3]) -> Hermite {
        Hermite {
            p: Vec3::from(p),
            n: Vec3::from(n).normalize(),
        }
    }

    fn check(planes: &[Hermite], want: [f32; 3]) {
        let got = solve(planes, Vec3::splat(-1.0), Vec3::splat(1.0));
        assert!(
            got.distance(Vec3::from(want)) < 1e-5,
            "{planes:?}: got {got}, want {want:?}"
        );
    }

    #[test]
    fn the_vertex_is_where_the_planes_meet_or_their_mass_point_where_they_do_not() {
        // A corner: three faces meet at one point.
        check(
            &[
                plane([0.5, 0.1, 0.2], [1.0, 0.0, 0.0]),
                plane([0.3, 0.5, 0.1], [0.0, 1.0, 0.0]),
                plane([0.2, 0.3, 0.5], [0.0, 0.0, 1.0]),
            ],
            [0.5, 0.5, 0.5],
        );
        // An edge: two faces; along the edge, the mass point.
        check(
            &[
                plane([0.5, 0.0, 0.2], [1.0, 0.0, 0.0]),
                plane([0.0, 0.5, -0.2], [0.0, 1.0, 0.0]),
            ],
            [0.5, 0.5, 0.0],
        );
        // A flat patch: on the plane, at the mass point.
        check(
            &[
                plane([0.2, 0.3, 0.0], [0.0, 0.0, 1.0]),
                plane([-0.2, -0.1, 0.0], [0.0, 0.0, 1.0]),
            ],
            [0.0, 0.1, 0.0],
        );
        // A rotated edge: along it, the mass point of the three crossings.
        check(
            &[
                plane([0.0, 0.0, 0.0], [1.0, 1.0, 0.0]),
                plane([0.0, 0.0, 0.0], [1.0, -1.0, 0.0]),
                plane([0.0, 0.0, 0.4], [1.0, 1.0, 0.0]),
            ],
            [0.0, 0.0, 0.4 / 3.0],
        );
        // Planes meeting outside the cell: clamped into it.
        check(
            &[
                plane([1.4, 0.5, 0.0], [1.0, 0.2, 0.0]),
                plane([1.4, -0.5, 0.0], [1.0, -0.2, 0.0]),
            ],
            [1.0, 0.0, 0.0],
        );
    }
}
