//! The file formats: binary STL, OBJ, PLY (binary, with vertex colours) and glTF 2.0 binary
//! (`.glb`, with vertex colours), chosen by extension.

mod glb;
mod obj;
mod ply;
mod stl;

use std::io::Write;

use crate::Mesh;

/// A mesh file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Binary STL (positions and facet normals only).
    Stl,
    /// Wavefront OBJ (positions and faces).
    Obj,
    /// Binary little-endian PLY with per-vertex colours.
    Ply,
    /// glTF 2.0 binary with per-vertex colours.
    Glb,
}

/// An output path whose extension names no format.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("`{0}`: unknown mesh format; expected a file name ending in .stl, .obj, .ply or .glb")]
pub struct UnknownFormat(pub String);

impl Format {
    /// The format `path`'s extension names (case-insensitively).
    pub fn from_path(path: &str) -> Result<Format, UnknownFormat> {
        let ext = std::path::Path::new(path)
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("stl") => Ok(Format::Stl),
            Some("obj") => Ok(Format::Obj),
            Some("ply") => Ok(Format::Ply),
            Some("glb") => Ok(Format::Glb),
            _ => Err(UnknownFormat(path.to_string())),
        }
    }

    /// Writes `mesh` in this format.
    pub fn write(self, mesh: &Mesh, out: &mut dyn Write) -> std::io::Result<()> {
        match self {
            Format::Stl => stl::write(mesh, out),
            Format::Obj => obj::write(mesh, out),
            Format::Ply => ply::write(mesh, out),
            Format::Glb => glb::write(mesh, out),
        }
    }

    /// `mesh` in this format, as bytes.
    pub fn bytes(self, mesh: &Mesh) -> Vec<u8> {
        let mut out = vec![];
        self.write(mesh, &mut out)
            .expect("writing to a Vec cannot fail");
        out
    }
}

/// A colour channel (0..1) as a byte.
fn byte(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0).round() as u8
}
