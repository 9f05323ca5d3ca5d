//! Wavefront OBJ: `v` lines then 1-based `f` lines, numbers in Rust's shortest round-trip form.

use std::io::{BufWriter, Write};

use crate::Mesh;

/// Writes `mesh` as OBJ text.
pub(super) fn write(mesh: &Mesh, out: &mut dyn Write) -> std::io::Result<()> {
    let mut w = BufWriter::new(out);
    writeln!(
        w,
        "# sdfc mesh: {} vertices, {} triangles",
        mesh.positions.len(),
        mesh.triangles.len()
    )?;
    for [x, y, z] in &mesh.positions {
        writeln!(w, "v {x} {y} {z}")?;
    }
    for [a, b, c] in &mesh.triangles {
        writeln!(w, "f {} {} {}", a + 1, b + 1, c + 1)?;
    }
    w.flush()
}
