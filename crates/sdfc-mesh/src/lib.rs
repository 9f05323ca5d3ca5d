//! Watertight, feature-preserving triangle meshes of sdfc scenes, and their file formats.
//!
//! The mesher is sparse dual contouring over the scene's exact CPU field: an octree of blocks
//! prunes every region that the field's 1-Lipschitz bound proves empty or full, the remaining
//! blocks are contoured cell by cell (one vertex per surface component of a sign-changing cell,
//! placed by a QEF of edge crossings and normals), and quads across sign-changing edges join
//! them. [`topology::check`] says whether the result is closed and manifold.

mod bound;
mod cell;
pub mod field;
mod grid;
mod hermite;
mod intersect;
mod mesh;
mod octree;
mod qef;
mod quads;
pub mod topology;
pub mod write;

pub use bound::{bound, definition};
pub use field::{Clipped, Field, SceneField};
pub use grid::{Grid, GridError, Resolution};
pub use intersect::self_intersections;
pub use mesh::{Mesh, Stats};

/// Side of a block, in cells: the octree's leaves, contoured densely.
pub const BLOCK: i32 = 4;

/// How the blocks to contour are found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// The octree: blocks the Lipschitz bound proves free of surface are skipped.
    Adaptive,
    /// Every block of the grid, the baseline the octree is measured against.
    Uniform,
}

/// The axis-aligned box `lo..hi` to mesh.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// Smallest corner.
    pub lo: [f32; 3],
    /// Largest corner.
    pub hi: [f32; 3],
}

/// Meshes `field` inside `region` at `resolution`: the field is clipped to the region, so the
/// mesh is closed even where the region cuts the shape (the cut is a flat face).
pub fn mesh(
    field: &dyn Field,
    region: Region,
    resolution: Resolution,
    strategy: Strategy,
) -> Result<Mesh, GridError> {
    let grid = Grid::new(region, resolution)?;
    let clipped = Clipped::new(field, region);
    Ok(mesh::build(&clipped, &grid, strategy))
}
