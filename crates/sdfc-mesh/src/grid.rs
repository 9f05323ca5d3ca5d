//! The lattice of cells the region is cut into, and its blocks.

use glam::{IVec3, Vec3};

use crate::{BLOCK, Region};

/// The most cells along the longest side: a 4096³ lattice is already finer than any printer.
pub const MAX_CELLS: u32 = 4096;

/// Cells around the region on every side, so the lattice's outer corners are all outside.
const MARGIN: i32 = 2;

/// How fine the lattice is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Resolution {
    /// This many cells along the region's longest side.
    Cells(u32),
    /// Cubic cells of this edge length.
    CellSize(f32),
}

/// A region or resolution that cannot be meshed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GridError {
    /// A side of the region is not finite or not positive.
    #[error(
        "the region {lo:?} to {hi:?} is empty or not finite; expected finite X0 < X1, Y0 < Y1 and Z0 < Z1"
    )]
    EmptyRegion {
        /// Smallest corner asked for.
        lo: [f32; 3],
        /// Largest corner asked for.
        hi: [f32; 3],
    },
    /// Zero cells, or more than `MAX_CELLS` (4,096) along the longest side.
    #[error(
        "a resolution of {0} cells along the longest side is out of range; expected 1 to {MAX_CELLS}"
    )]
    Resolution(f64),
    /// A cell size that is not a positive number.
    #[error("the cell size {0} is not a positive number")]
    CellSize(f32),
}

/// A cubic lattice of `cells` cells of edge `h` from `origin`, grouped into blocks of
/// [`BLOCK`]³ cells.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// The lattice point of index (0, 0, 0).
    pub origin: Vec3,
    /// Cell edge length.
    pub h: f32,
    /// Cells along each axis.
    pub cells: IVec3,
    /// Blocks along each axis (covering `cells`).
    pub blocks: IVec3,
}

impl Grid {
    /// The lattice over `region` (plus a margin of cells) at `resolution`.
    pub fn new(region: Region, resolution: Resolution) -> Result<Grid, GridError> {
        let (lo, hi) = (Vec3::from(region.lo), Vec3::from(region.hi));
        let size = hi - lo;
        if !(lo.is_finite() && hi.is_finite() && size.min_element() > 0.0) {
            return Err(GridError::EmptyRegion {
                lo: region.lo,
                hi: region.hi,
            });
        }
        let longest = size.max_element();
        let h = match resolution {
            Resolution::Cells(n) if (1..=MAX_CELLS).contains(&n) => longest / n as f32,
            Resolution::Cells(n) => return Err(GridError::Resolution(n.into())),
            Resolution::CellSize(s) if s.is_finite() && s > 0.0 => {
                let n = f64::from(longest) / f64::from(s);
                if n > f64::from(MAX_CELLS) {
                    return Err(GridError::Resolution(n.ceil()));
                }
                s
            }
            Resolution::CellSize(s) => return Err(GridError::CellSize(s)),
        };
        let cells = (size / h).ceil().as_ivec3().max(IVec3::ONE) + IVec3::splat(2 * MARGIN);
        Ok(Grid {
            origin: lo - Vec3::splat(MARGIN as f32 * h),
            h,
            cells,
            blocks: (cells + IVec3::splat(BLOCK - 1)) / BLOCK,
        })
    }

    /// The position of lattice point `g`. Every block computes a shared point from the same
    /// integers, so neighbours see bit-identical values there.
    pub fn point(&self, g: IVec3) -> Vec3 {
        self.origin + g.as_vec3() * self.h
    }

    /// The position `g + offset` for a fractional offset (face centres).
    pub fn point_at(&self, g: IVec3, offset: Vec3) -> Vec3 {
        self.origin + (g.as_vec3() + offset) * self.h
    }

    /// Whether block `b` lies in the grid.
    pub fn has_block(&self, b: IVec3) -> bool {
        b.cmpge(IVec3::ZERO).all() && b.cmplt(self.blocks).all()
    }
}
