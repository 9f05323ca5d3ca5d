//! One meshing run, measured: `cargo run --release -p sdfc-mesh --example measure -- SCENE
//! [CELLS] [adaptive|uniform]` prints one JSON line with the wall time of each stage, the
//! mesh's size and topology, and the process's peak resident memory. One process per run, so
//! the peak belongs to that strategy alone.

use std::time::Instant;

use sdfc_mesh::{Resolution, SceneField, Strategy, topology};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = args
        .first()
        .ok_or("usage: measure SCENE [CELLS] [adaptive|uniform]")?;
    let cells: u32 = match args.get(1) {
        Some(n) => n.parse().map_err(|e| format!("CELLS `{n}`: {e}"))?,
        None => 256,
    };
    let strategy = match args.get(2).map(String::as_str) {
        None | Some("adaptive") => Strategy::Adaptive,
        Some("uniform") => Strategy::Uniform,
        Some(other) => return Err(format!("`{other}`: expected adaptive or uniform")),
    };
    let loaded = sdfc_scene::load(path).map_err(|e| format!("{path}: {e:?}"))?;
    let accel = sdfc_ir::Accel {
        bounds: true,
        ..sdfc_ir::Accel::default()
    };
    let program = sdfc_ir::compile_with(&loaded, accel).map_err(|e| format!("{path}: {e:?}"))?;
    let region = sdfc_mesh::bound(&program, program.root).ok_or("the scene is unbounded")?;
    let field = SceneField::root(&program, 0.0);
    let start = Instant::now();
    let mesh = sdfc_mesh::mesh(&field, region, Resolution::Cells(cells), strategy)
        .map_err(|e| e.to_string())?;
    let mesh_ms = start.elapsed().as_secs_f64() * 1e3;
    let start = Instant::now();
    let t = topology::check(&mesh);
    let check_ms = start.elapsed().as_secs_f64() * 1e3;
    println!(
        "{{\"scene\":\"{path}\",\"cells\":{cells},\"strategy\":\"{strategy:?}\",\"threads\":{},\"mesh_ms\":{mesh_ms:.1},\"check_ms\":{check_ms:.1},\"vertices\":{},\"triangles\":{},\"blocks\":{},\"grid_blocks\":{},\"octree_nodes\":{},\"closed\":{},\"manifold\":{},\"euler\":{},\"peak_rss_mib\":{:.1}}}",
        rayon::current_num_threads(),
        mesh.positions.len(),
        mesh.triangles.len(),
        mesh.stats.blocks,
        mesh.stats.grid_blocks,
        mesh.stats.octree_nodes,
        t.is_closed(),
        t.is_manifold(),
        t.euler,
        peak_rss_mib()
    );
    Ok(())
}

/// The process's peak resident set (Linux's VmHWM), or 0 where /proc has none.
fn peak_rss_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("VmHWM:"))
                .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        })
        .map_or(0.0, |kb| kb / 1024.0)
}
