//! Binary little-endian PLY with a colour per vertex (bytes, as MeshLab and Blender read it).

use std::io::{BufWriter, Write};

use crate::Mesh;

/// Writes `mesh` as PLY.
pub(super) fn write(mesh: &Mesh, out: &mut dyn Write) -> std::io::Result<()> {
    let mut w = BufWriter::new(out);
    write!(
        w,
        "ply\nformat binary_little_endian 1.0\ncomment written by sdfc mesh\n\
         element vertex {}\nproperty float x\nproperty float y\nproperty float z\n\
         property uchar red\nproperty uchar green\nproperty uchar blue\n\
         element face {}\nproperty list uchar int vertex_indices\nend_header\n",
        mesh.positions.len(),
        mesh.triangles.len()
    )?;
    for (p, c) in mesh.positions.iter().zip(&mesh.colors) {
        for v in p {
            w.write_all(&v.to_le_bytes())?;
        }
        w.write_all(&c.map(super::byte))?;
    }
    for t in &mesh.triangles {
        w.write_all(&[3])?;
        for &i in t {
            w.write_all(&(i as i32).to_le_bytes())?;
        }
    }
    w.flush()
}
