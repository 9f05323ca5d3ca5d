//! `sdfc mesh`: a watertight triangle mesh of a scene (or one definition) in the format the
//! output's extension names, from the exact CPU field (crates/sdfc-mesh).

use std::time::Instant;

use sdfc_mesh::write::Format;
use sdfc_mesh::{Region, Resolution, SceneField, Strategy, topology};

use crate::diagnostics::Failure;
use crate::{output, progress};

/// The cells along the longest side when neither `--resolution` nor `--cell` is given.
const DEFAULT_RESOLUTION: u32 = 128;

/// The flags of `sdfc mesh`.
#[derive(Debug, Clone, clap::Args)]
pub struct MeshArgs {
    /// The scene file.
    pub file: String,
    /// The mesh to write: `.stl` (binary), `.obj`, `.ply` (with vertex colours) or `.glb`
    /// (glTF 2.0 binary, with vertex colours).
    #[arg(short, long)]
    pub output: String,
    /// Cells along the longest side of the region (default 128).
    #[arg(long, value_name = "N", conflicts_with = "cell")]
    pub resolution: Option<u32>,
    /// The cell's edge length, instead of `--resolution`.
    #[arg(long, value_name = "SIZE", allow_negative_numbers = true)]
    pub cell: Option<f32>,
    /// The region to mesh, `X0,Y0,Z0,X1,Y1,Z1` (default: the shape's bound); the shape is cut
    /// flat where the region cuts it, so the mesh stays closed.
    #[arg(long, value_name = "X0,Y0,Z0,X1,Y1,Z1", allow_hyphen_values = true)]
    pub bounds: Option<String>,
    /// Time in seconds for animated scenes.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub time: f32,
    /// Mesh this definition instead of the root.
    #[arg(long, value_name = "NAME")]
    pub def: Option<String>,
}

/// Runs `sdfc mesh`.
pub fn run(args: MeshArgs) -> Result<(), Failure> {
    // Everything the flags can get wrong is checked before the (possibly slow) meshing.
    let format = Format::from_path(&args.output).map_err(|e| Failure::Plain(e.to_string()))?;
    if !args.time.is_finite() {
        return Err(plain(format!(
            "--time must be a finite number, found {}",
            args.time
        )));
    }
    let resolution = match (args.resolution, args.cell) {
        (_, Some(size)) => Resolution::CellSize(size),
        (n, None) => Resolution::Cells(n.unwrap_or(DEFAULT_RESOLUTION)),
    };
    let given = args.bounds.as_deref().map(parse_bounds).transpose()?;
    let accel = sdfc_ir::Accel {
        bounds: true,
        ..sdfc_ir::Accel::default()
    };
    let program = progress::stage("compiling the scene", None, || {
        crate::run::compile_with(&args.file, accel)
    })?;
    let (node, what) = match &args.def {
        None => (program.root, "the scene".to_string()),
        Some(name) => (
            definition(&program, name)?,
            format!("the definition `{name}`"),
        ),
    };
    let region = match given {
        Some(r) => r,
        None => sdfc_mesh::bound(&program, node).ok_or_else(|| {
            plain(format!(
                "{}: {what} is unbounded (a plane or an infinite repetition reaches infinity, or it is empty); give the region to mesh with --bounds X0,Y0,Z0,X1,Y1,Z1",
                args.file
            ))
        })?,
    };
    let field = SceneField::node(&program, node, args.time);
    let start = Instant::now();
    let mesh = progress::stage("meshing", None, || {
        sdfc_mesh::mesh(&field, region, resolution, Strategy::Adaptive)
    })
    .map_err(|e| plain(e.to_string()))?;
    if mesh.triangles.is_empty() {
        return Err(plain(format!(
            "{}: found no surface of {what} inside the region {:?} to {:?} with cells of {}: it is empty there, or thinner than a cell (try a finer --resolution or --cell); nothing written",
            args.file, region.lo, region.hi, mesh.stats.cell_size
        )));
    }
    let topology = progress::stage("checking the topology", None, || topology::check(&mesh));
    let seconds = start.elapsed().as_secs_f64();
    progress::stage(&format!("writing {}", args.output), None, || {
        output::write_bytes(Some(&args.output), &format.bytes(&mesh))
    })?;
    eprintln!(
        "wrote {}: {} vertices, {} triangles ({} × {} × {} cells of {}) in {seconds:.2} s; {}",
        args.output,
        topology.vertices,
        topology.triangles,
        mesh.stats.cells[0],
        mesh.stats.cells[1],
        mesh.stats.cells[2],
        mesh.stats.cell_size,
        topology.verdict()
    );
    Ok(())
}

fn plain(message: String) -> Failure {
    Failure::Plain(message)
}

/// The node of the definition called `name`.
fn definition(program: &sdfc_ir::Program, name: &str) -> Result<sdfc_ir::node::N, Failure> {
    if let Some(node) = sdfc_mesh::definition(program, name) {
        return Ok(node);
    }
    let names: Vec<&str> = program.defs.iter().map(|d| d.name.as_str()).collect();
    let known = if names.is_empty() {
        "the scene has no definitions".to_string()
    } else {
        format!("expected one of `{}`", names.join("`, `"))
    };
    let hint = sdfc_scene::did_you_mean(name, &names)
        .map(|n| format!("; did you mean `{n}`?"))
        .unwrap_or_default();
    Err(plain(format!(
        "--def: no definition `{name}`: {known}{hint}"
    )))
}

/// `X0,Y0,Z0,X1,Y1,Z1` as a region.
fn parse_bounds(text: &str) -> Result<Region, Failure> {
    let bad = |why: String| {
        plain(format!(
            "--bounds `{text}`: {why}; expected six numbers X0,Y0,Z0,X1,Y1,Z1 with X0 < X1, Y0 < Y1 and Z0 < Z1"
        ))
    };
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    if parts.len() != 6 {
        return Err(bad(format!("found {} values", parts.len())));
    }
    let mut v = [0f32; 6];
    for (slot, part) in v.iter_mut().zip(&parts) {
        *slot = match part.parse::<f32>() {
            Ok(x) if x.is_finite() => x,
            _ => return Err(bad(format!("`{part}` is not a finite number"))),
        };
    }
    let (lo, hi) = ([v[0], v[1], v[2]], [v[3], v[4], v[5]]);
    if let Some(i) = (0..3).find(|&i| lo[i] >= hi[i]) {
        let axis = ["X", "Y", "Z"][i];
        return Err(bad(format!(
            "{axis}0 = {} is not below {axis}1 = {}",
            lo[i], hi[i]
        )));
    }
    Ok(Region { lo, hi })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(text: &str, want: Result<([f32; 3], [f32; 3]), &str>) {
        match (parse_bounds(text), want) {
            (Ok(r), Ok((lo, hi))) => assert_eq!((r.lo, r.hi), (lo, hi), "{text}"),
            (Err(Failure::Plain(e)), Err(needle)) => {
                assert!(e.contains(needle), "{text}: {e}");
                assert!(e.contains("X0,Y0,Z0,X1,Y1,Z1"), "{text}: {e}");
            }
            (got, _) => panic!("{text}: {got:?}"),
        }
    }

    #[test]
    fn bounds_are_six_finite_numbers_low_corner_first() {
        check("-1,-2,-3,1,2,3", Ok(([-1.0, -2.0, -3.0], [1.0, 2.0, 3.0])));
        check(
            " -1, -2 , -3,1, 2,3.5 ",
            Ok(([-1.0, -2.0, -3.0], [1.0, 2.0, 3.5])),
        );
        check("1,2,3", Err("found 3 values"));
        check("1,2,3,4,5,6,7", Err("found 7 values"));
        check("0,0,0,1,x,1", Err("`x` is not a finite number"));
        check("0,0,0,1,inf,1", Err("`inf` is not a finite number"));
        check("0,0,0,1,1,", Err("`` is not a finite number"));
        check("1,0,0,0,1,1", Err("X0 = 1 is not below X1 = 0"));
        check("0,0,2,1,1,2", Err("Z0 = 2 is not below Z1 = 2"));
    }
}
