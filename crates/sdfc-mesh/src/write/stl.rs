//! Binary STL through `stl_io`: a triangle soup with facet normals, as printers take it.

use glam::Vec3;
use std::io::Write;
use stl_io::{Normal, Triangle, Vertex};

use crate::Mesh;

/// Writes `mesh` as binary STL.
pub(super) fn write(mesh: &Mesh, mut out: &mut dyn Write) -> std::io::Result<()> {
    let triangles = mesh.triangles.iter().map(|t| {
        let [a, b, c] = t.map(|i| Vec3::from(mesh.positions[i as usize]));
        let n = (b - a).cross(c - a).normalize_or_zero();
        Triangle {
            normal: Normal::new(n.to_array()),
            vertices: [a, b, c].map(|p| Vertex::new(p.to_array())),
        }
    });
    stl_io::write_stl(&mut out, triangles)
}
