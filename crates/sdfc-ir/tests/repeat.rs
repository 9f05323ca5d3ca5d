//! Invariant 7: repetition of any child the checker accepts is a valid bound. For random
//! asymmetric children (offset, rotated, unions of offset shapes) in random periods, the
//! repeated field is never above the field of the union of explicit copies.

use glam::Vec3;
use proptest::prelude::*;
use sdfc_ir::eval::Frame;
use sdfc_ir::{Options, Program};

mod support;
use support::cases;

fn program(root: &str) -> Option<Program> {
    support::lowered(&format!("Scene(root: {root})"), Options::default()).ok()
}

/// The copies' exact union: flat, since a baked grid is only a bound outside its box.
fn union_of(copies: &[String]) -> Program {
    let flat = Options {
        accel: sdfc_ir::Accel {
            grid: false,
            ..Default::default()
        },
        ..Options::default()
    };
    let src = format!("Scene(root: Union([{}]))", copies.join(", "));
    support::lowered(&src, flat).expect("copies compile")
}

/// `Repeat`/`RepeatLimited` of `child` against the union of its copies at `offsets`.
fn compare(repeated: &str, child: &str, offsets: &[Vec3], pts: &[Vec3]) -> Result<(), String> {
    let Some(rep) = program(repeated) else {
        return Ok(()); // The checker refused it (the child does not fit its cell).
    };
    let copies: Vec<String> = offsets
        .iter()
        .map(|o| format!("Translate(by: ({}, {}, {}), child: {child})", o.x, o.y, o.z))
        .collect();
    let union = union_of(&copies);
    let (f, g) = (Frame::new(&rep, 0.0), Frame::new(&union, 0.0));
    for &p in pts {
        let (a, b) = (f.distance(p), g.distance(p));
        if a > b + 1e-4 * (1.0 + b.abs()) {
            return Err(format!("{repeated} at {p}: {a} above the copies' {b}"));
        }
    }
    Ok(())
}

fn child() -> impl Strategy<Value = String> {
    let r = || (5u32..30).prop_map(|v| v as f32 * 0.01);
    let o = || (-40i32..40).prop_map(|v| v as f32 * 0.01);
    prop_oneof![
        (o(), o(), r()).prop_map(|(x, y, r)| format!(
            "Translate(by: ({x}, {y}, 0), child: Sphere(radius: {r}))"
        )),
        (r(), r(), 0i32..90).prop_map(|(a, b, d)| format!(
            "Rotate(axis: (0, 0, 1), degrees: {d}, child: Box(half_size: ({a}, {b}, 0.2)))"
        )),
        (o(), o(), r(), o(), r()).prop_map(|(x, y, r, z, h)| format!(
            "Union([Translate(by: ({x}, {y}, 0), child: Sphere(radius: {r})), Translate(by: ({z}, 0, {x}), child: Box(half_size: {h}))])"
        )),
        (o(), r(), 0i32..180).prop_map(|(x, r, d)| format!(
            "Translate(by: ({x}, 0, 0), child: Rotate(axis: (1, 1, 0), degrees: {d}, child: Capsule(radius: {r}, half_height: 0.2)))"
        )),
        // Fields symmetric about no plane (or only some): their copies need neighbours.
        (o(), o(), r()).prop_map(|(x, y, r)| format!(
            "Segment(a: ({x}, {y}, 0), b: ({y}, 0.1, 0.2), radius: {r})"
        )),
        (r(), 10i32..60).prop_map(|(h, d)| format!(
            "Translate(by: (0.2, 0, 0), child: Cone(angle: {d}, height: {h}, axis: X))"
        )),
        (o(), r()).prop_map(|(x, r)| format!(
            "Translate(by: ({x}, 0, 0), child: TriPrism(radius: {r}, half_height: 0.2, axis: Z))"
        )),
        (o(), r()).prop_map(|(x, h)| format!(
            "Translate(by: ({x}, 0, 0), child: Pyramid(height: {h}, axis: X))"
        )),
        (o(), r()).prop_map(|(x, r)| format!(
            "Translate(by: ({x}, 0, 0), child: Intersection([Gyroid(scale: 0.6, thickness: 0.1), Sphere(radius: {r})]))"
        )),
        (o(), r(), 20i32..160).prop_map(|(x, r, d)| format!(
            "Translate(by: ({x}, 0, 0), child: CappedTorus(major: {r}, minor: 0.2, angle: {d}, axis: Z))"
        )),
        // A displacement of the point: asymmetric whatever its child.
        (r(), 1i32..8).prop_map(|(r, k)| format!(
            "Displace(amount: \"0.05 * sin({k} * x + 1) * cos({k} * y + time)\", child: Sphere(radius: {r}))"
        )),
    ]
}

fn point() -> impl Strategy<Value = Vec3> {
    support::point(Vec3::new(6.0, 6.0, 2.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(300)))]

    #[test]
    fn infinite_repetition_is_never_above_its_copies(c in child(), sx in 10u32..30, sy in 0u32..30, pts in proptest::collection::vec(point(), 16)) {
        let (sx, sy) = (sx as f32 * 0.1, if sy < 10 { 0.0 } else { sy as f32 * 0.1 });
        let mut offsets = vec![];
        for i in -8..=8 {
            for j in if sy > 0.0 { -8..=8 } else { 0..=0 } {
                offsets.push(Vec3::new(i as f32 * sx, j as f32 * sy, 0.0));
            }
        }
        let rep = format!("Repeat(period: ({sx}, {sy}, 0), child: {c})");
        compare(&rep, &c, &offsets, &pts).map_err(TestCaseError::fail)?;
    }

    #[test]
    fn limited_repetition_is_never_above_its_copies(c in child(), s in 10u32..30, n in 2u32..5, pts in proptest::collection::vec(point(), 16)) {
        let s = s as f32 * 0.1;
        let centre = (n as f32 - 1.0) * 0.5;
        let offsets: Vec<Vec3> = (0..n).map(|i| Vec3::new((i as f32 - centre) * s, 0.0, 0.0)).collect();
        let rep = format!("RepeatLimited(period: ({s}, 1, 1), count: ({n}, 1, 1), child: {c})");
        compare(&rep, &c, &offsets, &pts).map_err(TestCaseError::fail)?;
    }
}

#[test]
fn an_offset_child_is_seen_from_the_next_cell() {
    // The example: the copy spanning x in [2.1, 2.9] is 0.2 from (1.9, 0, 0).
    let p = program(
        "Repeat(period: (4, 0, 0), child: Translate(by: (-1.5, 0, 0), child: Sphere(radius: 0.4)))",
    )
    .unwrap();
    let d = Frame::new(&p, 0.0).distance(Vec3::new(1.9, 0.0, 0.0));
    assert!((d - 0.2).abs() < 1e-5, "{d}");
}

#[test]
fn symmetric_children_take_the_one_cell_path() {
    let near = |root: &str| {
        let p = program(root).unwrap();
        match p.graph.node(p.root) {
            sdfc_ir::node::Node::Repeat { near, .. }
            | sdfc_ir::node::Node::RepeatLimited { near, .. } => *near,
            other => panic!("{root}: {other:?}"),
        }
    };
    assert_eq!(
        near("Repeat(period: (8, 0, 8), child: Torus(major: 3, minor: 0.5))"),
        [false; 3]
    );
    assert_eq!(
        near("Repeat(period: 4, child: Octahedron(size: 1))"),
        [false; 3]
    );
    assert_eq!(
        near("Repeat(period: 4, child: HexPrism(radius: 1, half_height: 1.5, axis: X))"),
        [false; 3]
    );
    assert_eq!(
        near("Repeat(period: 4, child: BoxFrame(half_size: 1, thickness: 0.2))"),
        [false; 3]
    );
    assert_eq!(
        near("Repeat(period: 4, child: Link(half_length: 0.5, major: 0.6, minor: 0.2, axis: Z))"),
        [false; 3]
    );
    // A triangular prism is not symmetric across the plane between its corner and the
    // opposite side: z for a y or x prism, y for a z prism.
    assert_eq!(
        near("Repeat(period: 4, child: TriPrism(radius: 1, half_height: 1))"),
        [false, false, true]
    );
    assert_eq!(
        near("Repeat(period: 4, child: TriPrism(radius: 1, half_height: 1, axis: X))"),
        [false, false, true]
    );
    assert_eq!(
        near("Repeat(period: 4, child: TriPrism(radius: 1, half_height: 1, axis: Z))"),
        [false, true, false]
    );
    // No coordinate plane maps a gyroid onto itself.
    assert_eq!(
        near(
            "Repeat(period: 4, child: Intersection([Gyroid(scale: 1, thickness: 0.1), Sphere(radius: 1)]))"
        ),
        [true; 3]
    );
    // A pyramid is square across its axis, but its base and apex differ.
    assert_eq!(
        near("Repeat(period: 4, child: Pyramid(height: 1))"),
        [false, true, false]
    );
    assert_eq!(
        near("Repeat(period: 4, child: Pyramid(height: 1, axis: Z))"),
        [false, false, true]
    );
    // A torus arc is centred on the frame's z like the prism's corner.
    assert_eq!(
        near("Repeat(period: 4, child: CappedTorus(major: 1, minor: 0.2, angle: 90))"),
        [false, false, true]
    );
    assert_eq!(
        near("Repeat(period: 4, child: CappedTorus(major: 1, minor: 0.2, angle: 90, axis: Z))"),
        [false, true, false]
    );
    // A segment swapped by the x mirror, on the z = 0 plane: only y needs its neighbours.
    assert_eq!(
        near("Repeat(period: 4, child: Segment(a: (-1, 0.5, 0), b: (1, 0.5, 0), radius: 0.3))"),
        [false, true, false]
    );
    // Cones are round about their axis but differ end to end.
    assert_eq!(
        near("Repeat(period: 4, child: Cone(angle: 30, height: 1, axis: X))"),
        [true, false, false]
    );
    assert_eq!(
        near("Repeat(period: 4, child: RoundCone(radius_bottom: 0.5, radius_top: 0.2, height: 1))"),
        [false, true, false]
    );
    assert_eq!(
        near(
            "Repeat(period: 4, child: Extrude(half_height: 0.5, child: RoundRect(half_size: 1, radius: 0.2)))"
        ),
        [false; 3]
    );
    assert_eq!(
        near("Repeat(period: 6, child: Revolve(offset: 1, child: Circle(radius: 0.5)))"),
        [false; 3]
    );
    // A displacement by time alone keeps its child's symmetry; one of the point loses it.
    assert_eq!(
        near(
            "Repeat(period: 4, child: Displace(amount: \"0.1 * sin(time)\", child: Sphere(radius: 1)))"
        ),
        [false; 3]
    );
    assert_eq!(
        near(
            "Repeat(period: 4, child: Displace(amount: \"0.1 * sin(4 * x)\", child: Sphere(radius: 1)))"
        ),
        [true; 3]
    );
    // A disc moved up in its plane is not symmetric about y; its revolution neither.
    assert_eq!(
        near(
            "Repeat(period: 6, child: Revolve(offset: 1, child: Translate(by: (0, 1, 0), child: Circle(radius: 0.5))))"
        ),
        [false, true, false]
    );
    assert_eq!(
        near(
            "Repeat(period: (4, 4, 0), child: Translate(by: (0, 1, 0), child: Sphere(radius: 0.5)))"
        ),
        [false, true, false]
    );
    assert_eq!(
        near(
            "Repeat(period: 4, child: Rotate(axis: (0, 1, 0), degrees: 30, child: Box(half_size: 1)))"
        ),
        [true, false, true]
    );
    assert_eq!(
        near(
            "RepeatLimited(period: 3, count: (3, 1, 2), child: Mirror(axes: [X, Z], child: Translate(by: (0.5, 0, 0.5), child: Sphere(radius: 0.3))))"
        ),
        [false; 3]
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(100)))]

    /// A blend or edge operator reaches beyond its children's boxes (a chamfer by up to
    /// r / 2): its cell must hold that reach too, or a copy's solid would be missed.
    #[test]
    fn repeated_blends_and_edges_are_never_above_their_copies(
        op in 0usize..6,
        x in -40i32..40,
        r in 5u32..40,
        sx in 10u32..40,
        pts in proptest::collection::vec(point(), 16),
    ) {
        let (x, r, sx) = (x as f32 * 0.01, r as f32 * 0.01, sx as f32 * 0.1);
        let kids = format!("children: [Translate(by: ({x}, 0, 0), child: Sphere(radius: 0.3)), Translate(by: ({}, 0.2, 0), child: Box(half_size: 0.2))]", x + 0.4);
        let c = match op {
            0 => format!("ChamferUnion(r: {r}, {kids})"),
            1 => format!("StairsUnion(r: {r}, n: 3, {kids})"),
            2 => format!("ColumnsUnion(r: {r}, n: 2, {kids})"),
            3 => format!("Pipe(r: {r}, {kids})"),
            4 => format!("SmoothUnion(k: {r}, kind: Exp, {kids})"),
            _ => format!("Tongue(ra: {r}, rb: 0.1, {kids})"),
        };
        let rep = format!("Repeat(period: ({sx}, 0, 0), child: {c})");
        let Some(repeated) = program(&rep) else {
            return Ok(()); // The child does not fit its cell.
        };
        let copies: Vec<String> = (-8..=8)
            .map(|i| format!("Translate(by: ({}, 0, 0), child: {c})", i as f32 * sx))
            .collect();
        let union = union_of(&copies);
        let (f, g) = (Frame::new(&repeated, 0.0), Frame::new(&union, 0.0));
        // These fields are bounds, not distances, so a far copy may read lower than the
        // nearest: what must hold is that no copy's solid is missed.
        for p in pts {
            let (a, b) = (f.distance(p), g.distance(p));
            prop_assert!(b > 0.0 || a <= 1e-5, "{rep} at {p}: {a}, but a copy is at {b}");
        }
    }
}
