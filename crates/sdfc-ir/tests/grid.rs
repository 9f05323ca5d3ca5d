//! The baked grid of cell lists is the flat union inside its box, never above it anywhere,
//! keeps the flat union's sign, and is 1-Lipschitz.

use glam::Vec3;
use proptest::prelude::*;

use sdfc_ir::eval::Frame;
use sdfc_ir::grid::{self, Grid};
use sdfc_ir::node::Node;
use sdfc_ir::{Accel, Options, Program};

mod support;
use support::cases;

/// A fixed-seed generator of numbers in 0..1 (the LCG of scenes/bench/generate.py).
fn lcg(seed: u64) -> impl FnMut() -> f32 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) as f32
    }
}

/// `n` leaves scattered through a cube of side `4 n^(1/3)`: spheres, and with `mixed` also
/// rotated, scaled and painted boxes.
fn scattered(n: usize, mixed: bool) -> String {
    let mut rnd = lcg(n as u64 + mixed as u64);
    let side = 4.0 * (n as f32).cbrt();
    let leaves: Vec<String> = (0..n)
        .map(|i| {
            let mut at = || (rnd() - 0.5) * side;
            let (x, y, z) = (at(), at(), at());
            let r = 0.4 + 0.4 * rnd();
            let leaf = match (mixed, i % 3) {
                (true, 1) => format!(
                    "Rotate(euler: ({:.1}, {:.1}, 0), child: Box(half_size: ({r:.3}, {:.3}, 0.3)))",
                    rnd() * 90.0,
                    rnd() * 90.0,
                    r * 0.5
                ),
                (true, 2) => format!(
                    "Material(name: \"red\", child: Scale(by: {:.2}, child: Box(half_size: {r:.3})))",
                    0.5 + rnd()
                ),
                _ => format!("Sphere(radius: {r:.3})"),
            };
            format!("Translate(by: ({x:.3}, {y:.3}, {z:.3}), child: {leaf})")
        })
        .collect();
    format!("Union([{}])", leaves.join(", "))
}

fn lowered(root: &str) -> Program {
    let src = format!("Scene(root: {root}, materials: {{\"red\": (color: (1, 0.2, 0.2))}})");
    support::lowered(&src, Default::default()).unwrap_or_else(|e| panic!("{e}"))
}

/// The grid over the root union's children.
fn grid_of(p: &Program) -> Grid {
    let Node::Union(children) = p.graph.node(p.root) else {
        panic!("the root is not a union: {:?}", p.graph.node(p.root));
    };
    // Built whether or not the union is large enough to get one by default.
    Grid::build(&p.graph, &p.pool, children)
}

/// `grid` against the flat union at `pt`: equal inside the grid's box (up to f32 error),
/// never above it and of its sign anywhere.
fn agrees(grid: &Grid, frame: &Frame, pt: Vec3) -> Result<(), TestCaseError> {
    let (g, f) = (grid.distance(frame, pt), frame.distance(pt));
    let tol = 1e-5 * (1.0 + f.abs());
    let inside = (0..3).all(|a| pt[a] >= grid.lo[a] && pt[a] <= grid.hi()[a]);
    if inside {
        prop_assert!((g - f).abs() <= tol, "at {pt}: grid {g}, flat {f}");
    }
    prop_assert!(g <= f + tol, "at {pt}: grid {g} above flat {f}");
    prop_assert!((g < 0.0) == (f < 0.0), "at {pt}: grid {g}, flat {f}");
    Ok(())
}

/// The scenes of the property tests: scattered spheres, and a mix of instances.
fn scenes() -> Vec<(Program, f32)> {
    [(100, false), (300, true)]
        .into_iter()
        .map(|(n, mixed)| (lowered(&scattered(n, mixed)), 4.0 * (n as f32).cbrt()))
        .collect()
}

#[test]
fn the_grid_is_the_flat_union_inside_and_never_above_it() {
    for (program, side) in scenes() {
        let frame = Frame::new(&program, 0.0);
        let grid = grid_of(&program);
        assert!(grid.items.len() < grid.cells() * 30, "lists too long");
        // Inside the grid, near the surface and far outside it.
        let half = Vec3::splat(side);
        let config = ProptestConfig::with_cases(cases(2000));
        proptest!(config, |(pt in support::point(half))| {
            agrees(&grid, &frame, pt)?;
        });
        // On the surface of every leaf: points from each sphere's centre out past its radius.
        let mut rnd = lcg(7);
        for _ in 0..2000 {
            let pt = (Vec3::new(rnd(), rnd(), rnd()) - 0.5) * side;
            let d = frame.distance(pt);
            let toward = Vec3::new(rnd(), rnd(), rnd()) - 0.5;
            let near = pt + toward.normalize_or_zero() * d * 0.999;
            agrees(&grid, &frame, near).unwrap();
        }
    }
}

#[test]
fn the_grid_is_1_lipschitz() {
    for (program, side) in scenes() {
        let frame = Frame::new(&program, 0.0);
        let grid = grid_of(&program);
        let half = Vec3::splat(side);
        let config = ProptestConfig::with_cases(cases(2000));
        proptest!(config, |(a in support::point(half), step in support::point(Vec3::splat(2.0)))| {
            let b = a + step;
            let (fa, fb) = (grid.distance(&frame, a), grid.distance(&frame, b));
            let slope = (fa - fb).abs() / (a - b).length().max(1e-6);
            prop_assert!(slope <= 1.0 + 1e-3 || (fa - fb).abs() < 1e-5, "{a} to {b}: {fa}, {fb}");
        });
    }
}

/// Whether `root` lowers to a union that qualifies for a grid.
fn check_qualifies(root: &str, expected: bool) {
    let p = lowered(root);
    let Node::Union(children) = p.graph.node(p.root) else {
        panic!("not a union: {root}");
    };
    assert_eq!(
        grid::qualifies(&p.graph, &p.pool, children),
        expected,
        "{root}"
    );
}

#[test]
fn only_large_unions_of_instances_qualify() {
    let count = |leaf: &str, n: usize| {
        let leaves: Vec<String> = (0..n)
            .map(|i| format!("Translate(by: ({i}, 0, 0), child: {leaf})"))
            .collect();
        format!("Union([{}])", leaves.join(", "))
    };
    let many = |leaf: &str| count(leaf, grid::MIN_INSTANCES);
    check_qualifies(&count("Sphere(radius: 0.3)", grid::MIN_SPHERES), true);
    check_qualifies(&many("Box(half_size: 0.3)"), true);
    // Boxes need more instances than spheres before their grid pays.
    check_qualifies(&count("Box(half_size: 0.3)", grid::MIN_SPHERES), false);
    check_qualifies(
        &count("Box(half_size: 0.3)", grid::MIN_INSTANCES - 1),
        false,
    );
    check_qualifies(
        &many("Rotate(euler: (10, 20, 30), child: Scale(by: 0.5, child: Box(half_size: 0.3)))"),
        true,
    );
    check_qualifies(&scattered(grid::MIN_SPHERES - 1, false), false);
    // Other children (a ground plane) stay beside the instances' grid.
    let ground = "Plane(normal: (0, 1, 0), offset: -1)";
    let root = many("Sphere(radius: 0.3)");
    check_qualifies(&format!("Union([{ground}, {root}])"), true);
    let few = scattered(grid::MIN_SPHERES - 1, false);
    check_qualifies(&format!("Union([{ground}, {few}])"), false);
    // Bounds, not exact distances: the grid's pruning and outside formula need exact fields.
    check_qualifies(&many("Torus(major: 0.3, minor: 0.1)"), false);
    check_qualifies(
        &many("Scale(by: (1, 2, 1), child: Sphere(radius: 0.3))"),
        false,
    );
    check_qualifies(&many("CheapBox(half_size: 0.3)"), false);
    // A leaf that moves has no fixed cell.
    check_qualifies(
        &many("Translate(by: (0, \"sin(time)\", 0), child: Sphere(radius: 0.3))"),
        false,
    );
}

/// `root` lowered with the default accelerations plus those `list` names.
fn lowered_with(root: &str, list: &str) -> Program {
    let src = format!("Scene(root: {root}, materials: {{\"red\": (color: (1, 0.2, 0.2))}})");
    let accel: Accel = list.parse().unwrap();
    let options = Options {
        optimize: true,
        accel,
    };
    support::lowered(&src, options).unwrap_or_else(|e| panic!("{e}"))
}

/// How many baked grids `root` lowers to under `list`.
fn check_grids(root: &str, list: &str, expected: usize) {
    assert_eq!(lowered_with(root, list).grids.len(), expected, "{list}");
}

#[test]
fn the_grid_word_bakes_qualifying_unions() {
    let many = scattered(grid::MIN_SPHERES, false);
    check_grids(&many, "clip,tetra,shadow,grid", 1);
    check_grids(&many, "grid", 1);
    // The hierarchy leaves a union the grid bakes as it is.
    check_grids(&many, "bounds,grid", 1);
    check_grids(&many, "clip,tetra,shadow", 0);
    check_grids(&many, "bounds", 0);
    check_grids(&scattered(grid::MIN_SPHERES - 1, false), "grid", 0);
    // The optimiser flattens nested unions: the plane stays code beside the grid.
    let nested = format!("Union([Plane(normal: (0, 1, 0), offset: -20), {many}])");
    check_grids(&nested, "grid", 1);
    check_grids(&nested, "bounds,grid", 1);
    let p = lowered_with(&many, "grid");
    assert_eq!(p.grids[0].0, p.root, "the root union is the one baked");
}

/// The evaluator of `grid` (a program with a baked grid) against `flat` (the same scene
/// without) at `pt`: the same distance and surface inside the grid, never above outside.
fn evaluates_as_flat(
    grid: &Frame,
    flat: &Frame,
    inside: bool,
    pt: Vec3,
) -> Result<(), TestCaseError> {
    let (g, f) = (grid.sample(pt), flat.sample(pt));
    let tol = 1e-5 * (1.0 + f.d.abs());
    if inside {
        prop_assert!(
            (g.d - f.d).abs() <= tol,
            "at {pt}: grid {}, flat {}",
            g.d,
            f.d
        );
        prop_assert_eq!(g.surface, f.surface, "at {}", pt);
    }
    prop_assert!(g.d <= f.d + tol, "at {pt}: grid {} above flat {}", g.d, f.d);
    prop_assert!(
        (g.d < 0.0) == (f.d < 0.0),
        "at {pt}: grid {}, flat {}",
        g.d,
        f.d
    );
    prop_assert_eq!(grid.distance(pt), g.d, "distance and sample at {}", pt);
    Ok(())
}

#[test]
fn the_evaluator_walks_the_grid_as_the_flat_union() {
    let n = grid::MIN_INSTANCES;
    let side = 4.0 * (n as f32).cbrt();
    for wrap in [false, true] {
        let mut root = scattered(n, true);
        if wrap {
            root = format!("Union([Plane(normal: (0, 1, 0), offset: -40), {root}])");
        }
        for list in ["clip,tetra,shadow,grid", "bounds,grid"] {
            let (with, without) = (lowered_with(&root, list), lowered_with(&root, "clip"));
            assert_eq!(with.grids.len(), 1, "{list}");
            let box_of = &with.grids[0].1;
            let (lo, hi) = (Vec3::from(box_of.lo), Vec3::from(box_of.hi()));
            let (g, f) = (Frame::new(&with, 0.0), Frame::new(&without, 0.0));
            let config = ProptestConfig::with_cases(cases(1000));
            proptest!(config, |(pt in support::point(Vec3::splat(side)))| {
                let inside = pt.cmpge(lo).all() && pt.cmple(hi).all();
                evaluates_as_flat(&g, &f, inside, pt)?;
            });
            // Near the surface, where the picture is made.
            let mut rnd = lcg(11);
            for _ in 0..1000 {
                let pt = (Vec3::new(rnd(), rnd(), rnd()) - 0.5) * side;
                let toward = (Vec3::new(rnd(), rnd(), rnd()) - 0.5).normalize_or_zero();
                let near = pt + toward * f.distance(pt) * 0.999;
                let inside = near.cmpge(lo).all() && near.cmple(hi).all();
                evaluates_as_flat(&g, &f, inside, near).unwrap();
            }
        }
    }
}
