//! The task and appendix scenes mesh closed and manifold, with the topology of their shapes and
//! every vertex on the surface (unbounded ones inside a region, cut flat).

mod common;

use glam::Vec3;
use sdfc_mesh::{Clipped, Field, Region, Resolution, SceneField, Strategy, topology};

/// `path`'s root (or definition `def`) at `time`, meshed at `cells` inside `region` (default
/// its bound): closed, manifold, Euler characteristic `euler` where given, vertices within a
/// hundredth of a cell of the surface.
fn check(
    path: &str,
    def: Option<&str>,
    time: f32,
    region: Option<Region>,
    cells: u32,
    euler: Option<i64>,
) {
    let program = common::program_file(path);
    let node = match def {
        Some(name) => sdfc_mesh::definition(&program, name).expect("the definition"),
        None => program.root,
    };
    let region = region
        .or_else(|| sdfc_mesh::bound(&program, node))
        .expect("a region");
    let field = SceneField::node(&program, node, time);
    let mesh = sdfc_mesh::mesh(&field, region, Resolution::Cells(cells), Strategy::Adaptive)
        .expect("a mesh");
    let t = topology::check(&mesh);
    let name = format!("{path} {def:?} at {time}");
    assert!(t.is_manifold(), "{name}: {}", t.verdict());
    assert_eq!(mesh.stats.missing_quads, 0, "{name}");
    let crossing = sdfc_mesh::self_intersections(&mesh);
    assert_eq!(
        crossing, 0,
        "{name}: {crossing} pairs of crossing triangles"
    );
    if let Some(e) = euler {
        assert_eq!(t.euler, e, "{name}: {t:?}");
    }
    let clipped = Clipped::new(&field, region);
    let h = mesh.stats.cell_size;
    for p in &mesh.positions {
        let d = clipped.distance(Vec3::from(*p));
        assert!(
            d.abs() < 0.01 * h,
            "{name}: vertex {p:?} is {d} off the surface (cell {h})"
        );
    }
}

#[test]
fn task_scenes() {
    check("scenes/task1.ron", None, 0.0, None, 128, Some(2));
    check("scenes/task2.ron", None, 0.0, None, 128, Some(8));
    check("scenes/task3.ron", Some("objects"), 0.0, None, 128, Some(8));
    check("scenes/task4.ron", Some("torus"), 0.0, None, 128, Some(0));
    let ground = common::region([-5.0, -2.0, -5.0], [5.0, 5.0, 5.0]);
    check("scenes/task5.ron", None, 0.0, Some(ground), 96, None);
    let lattice = common::region([-9.0, -4.0, -9.0], [9.0, 4.0, 9.0]);
    check("scenes/task6.ron", None, 0.0, Some(lattice), 128, None);
}

#[test]
fn appendix_scenes() {
    check(
        "scenes/appendix/exact_vs_cheap_box.ron",
        Some("boxes"),
        0.0,
        None,
        128,
        Some(4),
    );
    check(
        "scenes/appendix/rounded_box.ron",
        None,
        0.0,
        None,
        128,
        Some(2),
    );
    for time in [0.0, 0.7, 2.0] {
        check(
            "scenes/appendix/twisted_torus.ron",
            None,
            time,
            None,
            128,
            Some(0),
        );
    }
    check(
        "scenes/appendix/unicorn_horn.ron",
        None,
        0.0,
        None,
        128,
        Some(2),
    );
}
