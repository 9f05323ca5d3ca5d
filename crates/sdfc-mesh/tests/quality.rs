//! The mesher's quality contract on known shapes: closed, manifold, the right topology, sharp
//! features, vertices on the surface and accurate volumes.

mod common;

use std::f64::consts::PI;

use glam::Vec3;
use sdfc_ir::eval::Frame;
use sdfc_mesh::topology;

/// What a shape's mesh must be.
struct Want {
    /// The Euler characteristic (2 per sphere-like piece, 0 per torus-like one).
    euler: i64,
    /// Connected pieces.
    components: usize,
    /// The exact volume and the relative error allowed.
    volume: Option<(f64, f64)>,
}

fn check(name: &str, root: &str, cells: u32, want: Want) {
    let program = common::program(&format!("Scene(root: {root})"));
    let mesh = common::mesh(&program, cells, None);
    let t = topology::check(&mesh);
    assert!(t.is_manifold(), "{name}: {}: {t:?}", t.verdict());
    assert_eq!(mesh.stats.missing_quads, 0, "{name}");
    assert_eq!(
        sdfc_mesh::self_intersections(&mesh),
        0,
        "{name}: crossing triangles"
    );
    assert_eq!(
        (t.euler, t.components),
        (want.euler, want.components),
        "{name}: {t:?}"
    );
    let frame = Frame::new(&program, 0.0);
    let h = mesh.stats.cell_size;
    let worst = mesh
        .positions
        .iter()
        .map(|&p| frame.distance(Vec3::from(p)).abs())
        .fold(0.0f32, f32::max);
    assert!(
        worst < 0.01 * h,
        "{name}: a vertex is {worst} off the surface (cell {h})"
    );
    if let Some((exact, tolerance)) = want.volume {
        let v = mesh.volume();
        let error = (v - exact).abs() / exact;
        assert!(
            error < tolerance,
            "{name}: volume {v}, exact {exact}, error {error:.5}"
        );
    }
}

#[test]
fn primitives_and_csg_mesh_closed_with_their_topology_and_volume() {
    let sphere = 4.0 * PI / 3.0;
    check(
        "unit sphere",
        "Sphere(radius: 1)",
        128,
        Want {
            euler: 2,
            components: 1,
            volume: Some((sphere, 0.005)),
        },
    );
    check(
        "unit box",
        "Box(half_size: 1)",
        128,
        Want {
            euler: 2,
            components: 1,
            volume: Some((8.0, 0.001)),
        },
    );
    check(
        "odd box",
        "Box(half_size: (1.3, 0.7, 0.45))",
        128,
        Want {
            euler: 2,
            components: 1,
            volume: Some((8.0 * 1.3 * 0.7 * 0.45, 0.001)),
        },
    );
    check(
        "torus",
        "Torus(major: 2, minor: 0.5)",
        128,
        Want {
            euler: 0,
            components: 1,
            volume: Some((2.0 * PI * PI * 2.0 * 0.25, 0.005)),
        },
    );
    check(
        "drilled cube",
        "Difference([Box(half_size: 1), Cylinder(radius: 0.4, half_height: 2)])",
        128,
        Want {
            euler: 0,
            components: 1,
            volume: Some((8.0 - PI * 0.16 * 2.0, 0.005)),
        },
    );
    check(
        "two balls",
        "Union([Translate(by: (-2, 0, 0), child: Sphere(radius: 1)), Translate(by: (2, 0, 0), child: Sphere(radius: 1))])",
        128,
        Want {
            euler: 4,
            components: 2,
            volume: Some((2.0 * sphere, 0.005)),
        },
    );
    check(
        "a box with two holes (genus 2)",
        "Difference([Box(half_size: (2, 1, 1)), Translate(by: (-1, 0, 0), child: Cylinder(radius: 0.4, half_height: 2)), Translate(by: (1, 0, 0), child: Cylinder(radius: 0.4, half_height: 2))])",
        128,
        Want {
            euler: -2,
            components: 1,
            volume: None,
        },
    );
    check(
        "rotated box",
        "Rotate(axis: (1, 1, 0), degrees: 30, child: Box(half_size: 1))",
        128,
        Want {
            euler: 2,
            components: 1,
            volume: Some((8.0, 0.002)),
        },
    );
}

#[test]
fn a_box_keeps_its_corners_and_edges_sharp() {
    let program = common::program("Scene(root: Box(half_size: (1, 0.8, 0.6)))");
    for cells in [32, 128] {
        let mesh = common::mesh(&program, cells, None);
        let h = mesh.stats.cell_size;
        let nearest = |q: Vec3| {
            mesh.positions
                .iter()
                .map(|&p| Vec3::from(p).distance(q))
                .fold(f32::INFINITY, f32::min)
        };
        for i in 0..8 {
            let corner = Vec3::new(1.0, 0.8, 0.6) * Vec3::new(sign(i, 0), sign(i, 1), sign(i, 2));
            let d = nearest(corner);
            assert!(
                d < 1e-3 * h,
                "{cells} cells: corner {corner} is {d} from the nearest vertex"
            );
        }
        // Along an edge every vertex near it lies on it: nothing is bevelled.
        let edge: Vec<Vec3> = mesh
            .positions
            .iter()
            .map(|&p| Vec3::from(p))
            .filter(|p| (p.y - 0.8).abs() < 0.5 * h && (p.z - 0.6).abs() < 0.5 * h)
            .collect();
        assert!(
            edge.len() as f32 > 1.5 / h,
            "{cells} cells: {} vertices on the top front edge",
            edge.len()
        );
        for p in &edge {
            assert!(
                (p.y - 0.8).abs() < 1e-3 * h && (p.z - 0.6).abs() < 1e-3 * h,
                "{cells} cells: {p} is off the edge"
            );
        }
    }
}

fn sign(i: usize, axis: usize) -> f32 {
    if i >> axis & 1 == 1 { 1.0 } else { -1.0 }
}

#[test]
fn a_wall_thinner_than_a_cell_is_reported_and_resolved_by_finer_cells() {
    // A torus shell whose inner wall is 0.025 thick.
    let program = common::program(
        "Scene(root: Difference([Torus(major: 1.2, minor: 0.275), Torus(major: 1.1, minor: 0.15)]))",
    );
    let coarse = topology::check(&common::mesh(&program, 40, None));
    assert!(coarse.is_closed() && !coarse.is_manifold(), "{coarse:?}");
    assert!(
        coarse.verdict().starts_with("closed but NOT manifold: "),
        "{}",
        coarse.verdict()
    );
    let fine = topology::check(&common::mesh(&program, 256, None));
    assert!(fine.is_manifold(), "{}", fine.verdict());
    // A hollow torus: the outer surface and the cavity's, each a torus (Euler characteristic 0).
    assert_eq!((fine.euler, fine.components), (0, 2), "{fine:?}");
}
