//! What the mesher's tests share: compiling scene text and meshing it as `sdfc mesh` does.

#![allow(dead_code)]

use sdfc_ir::Program;
use sdfc_mesh::{Mesh, Region, Resolution, SceneField, Strategy};

/// `text` compiled as the CLI compiles it for meshing (union boxes on, so far children are
/// skipped).
pub fn program(text: &str) -> Program {
    let loaded = sdfc_scene::from_bytes("test.ron", text.as_bytes())
        .unwrap_or_else(|e| panic!("{e:?}\n{text}"));
    sdfc_ir::compile_with(
        &loaded,
        sdfc_ir::Accel {
            bounds: true,
            ..sdfc_ir::Accel::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e:?}\n{text}"))
}

/// The scene file at `path` (relative to the workspace root), compiled.
pub fn program_file(path: &str) -> Program {
    let full = format!("{}/../../{path}", env!("CARGO_MANIFEST_DIR"));
    program(&std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{full}: {e}")))
}

/// The root of `program` meshed at `cells` cells along the longest side of its bound, or of
/// `region` where given.
pub fn mesh(program: &Program, cells: u32, region: Option<Region>) -> Mesh {
    let field = SceneField::root(program, 0.0);
    let region = region
        .or_else(|| sdfc_mesh::bound(program, program.root))
        .expect("a bounded scene");
    sdfc_mesh::mesh(&field, region, Resolution::Cells(cells), Strategy::Adaptive).expect("a mesh")
}

/// A region from its corners.
pub fn region(lo: [f32; 3], hi: [f32; 3]) -> Region {
    Region { lo, hi }
}
