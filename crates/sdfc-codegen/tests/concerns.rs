//! Snapshots of the generated scene code, one small scene per concern of the generator
//! (distances, culling, surfaces, lights, constants), with the prelude left out: a change
//! to one concern shows up in its own snapshot only. Every shader here also passed naga.

use sdfc_codegen::{Stage, Target};
use sdfc_ir::Accel;

/// The generated parts of `target`'s fragment shader for scene `ron` (constants, the
/// scene's functions, its lights and background), without the prelude and entry points.
fn generated(ron: &str, accel: Accel, target: Target) -> String {
    let loaded = sdfc_scene::from_bytes("test.ron", ron.as_bytes()).expect("the scene loads");
    let program = sdfc_ir::compile_with(&loaded, accel).expect("the scene lowers");
    let text = sdfc_codegen::generate(&program, target, Stage::Fragment).expect("it validates");
    let start = text
        .find("// Most steps a ray takes")
        .expect("constants come first");
    let mut out = String::new();
    let mut keep = true;
    for line in text[start..].lines() {
        if line.starts_with("// ---- ") {
            keep = !line.contains("runtime prelude");
        }
        if keep {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// Snapshots `ron`'s generated WGSL as `name`.
fn check(name: &str, ron: &str, accel: Accel) {
    insta::assert_snapshot!(name, generated(ron, accel, Target::Wgsl));
}

fn scene(root: &str, rest: &str) -> String {
    format!("Scene(name: \"test\", root: {root}, lights: [], {rest})")
}

/// Generates scene `ron` for every target (each validated by naga, and by naga's GLSL front
/// end for the GLSL targets) and checks that each shader defines every prelude item of
/// `items`.
fn defines_on_every_target(ron: &str, items: &[&str]) {
    let loaded = sdfc_scene::from_bytes("test.ron", ron.as_bytes()).expect("the scene loads");
    let program = sdfc_ir::compile(&loaded).expect("the scene lowers");
    for target in Target::ALL {
        let text = sdfc_codegen::generate(&program, target, Stage::Fragment)
            .unwrap_or_else(|e| panic!("{target:?}: {e}"));
        for item in items {
            // A definition starts its line: `fn NAME(` in WGSL, `TYPE NAME(` in GLSL.
            let call = format!("{item}(");
            let defined = text.lines().any(|l| {
                l.split_once(' ')
                    .is_some_and(|(head, rest)| !head.is_empty() && rest.starts_with(&call))
            });
            assert!(defined, "{target:?} lacks {item}");
        }
    }
}

#[test]
fn distances() {
    let cases = [
        (
            "distance_primitives",
            "Union([Sphere(radius: 1), Box(half_size: (1, 2, 3)), CheapBox(half_size: 1), \
             RoundBox(half_size: 1, radius: 0.25), Plane(normal: (0, 1, 0), offset: -1), \
             Torus(major: 2, minor: 0.5, axis: X), Cylinder(radius: 1, half_height: 2, axis: Z), \
             Capsule(radius: 0.5, half_height: 1, axis: Y), Ellipsoid(radii: (1, 2, 3))])",
        ),
        (
            // Issue 17's catalogue, each axis-taking one on every axis.
            "distance_catalogue_primitives",
            "Union([Octahedron(size: 1.5), HexPrism(radius: 1, half_height: 0.5), \
             HexPrism(radius: 1, half_height: 0.5, axis: X), HexPrism(radius: \"1 + 0.5 * sin(time)\", half_height: 2, axis: Z)])",
        ),
        (
            // The two-point, cone and frame primitives; the cone's animated angle reaches the
            // shader as the sine and cosine of its radians.
            "distance_catalogue_solids",
            "Union([Segment(a: (0, 0, 0), b: (1, 2, 3), radius: 0.5), \
             CylinderBetween(a: (-1, 0, 0), b: (1, 1, 0), radius: 0.25), \
             CappedCone(half_height: 1, radius_bottom: 1, radius_top: 0.5), \
             CappedCone(half_height: 1, radius_bottom: 0, radius_top: 0.5, axis: X), \
             Cone(angle: \"30 + 10 * sin(time)\", height: 2, axis: Z), \
             RoundCone(radius_bottom: 1, radius_top: 0.5, height: 2, axis: X), \
             BoxFrame(half_size: (1, 2, 3), thickness: 0.1)])",
        ),
        (
            // Issue 17's third batch of primitives.
            "distance_catalogue_more",
            "Union([TriPrism(radius: 1, half_height: 0.5), TriPrism(radius: \"1 + 0.25 * sin(time)\", half_height: 2, axis: X), \
             CappedTorus(major: 2, minor: 0.3, angle: 120, axis: Z), \
             Link(half_length: 1, major: 0.5, minor: 0.1, axis: X), Pyramid(height: 1.5), \
             Intersection([Gyroid(scale: 0.5, thickness: 0.05), Sphere(radius: 1)])])",
        ),
        (
            "distance_transforms",
            "Union([Translate(by: (1, 2, 3), child: Sphere(radius: 1)), \
             Rotate(axis: (0, 1, 0), degrees: 30, child: Box(half_size: 1)), \
             Scale(by: 2, child: Sphere(radius: 1)), Scale(by: (1, 2, 3), child: Sphere(radius: 1)), \
             Round(radius: 0.1, child: Box(half_size: 1)), Onion(thickness: 0.1, child: Sphere(radius: 1))])",
        ),
        (
            // Ten children: the running minimum is bound to a variable after eight.
            "distance_chain",
            "Union([Sphere(radius: 1), Translate(by: (3, 0, 0), child: Sphere(radius: 1)), \
             Translate(by: (6, 0, 0), child: Sphere(radius: 1)), Translate(by: (9, 0, 0), child: Sphere(radius: 1)), \
             Translate(by: (12, 0, 0), child: Sphere(radius: 1)), Translate(by: (15, 0, 0), child: Sphere(radius: 1)), \
             Translate(by: (18, 0, 0), child: Sphere(radius: 1)), Translate(by: (21, 0, 0), child: Sphere(radius: 1)), \
             Translate(by: (24, 0, 0), child: Sphere(radius: 1)), Translate(by: (27, 0, 0), child: Sphere(radius: 1))])",
        ),
        (
            "distance_csg",
            "Union([Intersection([Sphere(radius: 1), Box(half_size: 0.8)]), \
             Difference([Box(half_size: 1), Sphere(radius: 1.2)]), \
             SmoothUnion(k: 0.5, children: [Sphere(radius: 1), Translate(by: (1, 0, 0), child: Sphere(radius: 1))]), \
             SmoothIntersection(k: 0.5, children: [Sphere(radius: 1), Box(half_size: 0.8)]), \
             SmoothDifference(k: 0.5, children: [Box(half_size: 1), Sphere(radius: 1.2)])])",
        ),
        (
            "distance_warps",
            "Union([Twist(axis: Y, rate: 30, child: Box(half_size: (1, 2, 1))), \
             Bend(rate: 10, child: Box(half_size: (2, 0.5, 0.5))), \
             Taper(axis: Y, rate: 0.2, child: Cylinder(radius: 1, half_height: 1, axis: Y))])",
        ),
        (
            // An offset child is evaluated in its own and the neighbouring cell.
            "distance_repetition",
            "Union([Repeat(period: (4, 0, 0), child: Translate(by: (-1.5, 0, 0), child: Sphere(radius: 0.4))), \
             RepeatLimited(period: 3, count: (3, 1, 3), child: Sphere(radius: 1)), \
             Mirror(axes: [X, Z], child: Translate(by: (2, 0, 2), child: Sphere(radius: 1)))])",
        ),
    ];
    for (name, root) in cases {
        check(name, &scene(root, ""), Accel::naive());
    }
    let defs = scene(
        "Union([Ref(\"ball\"), Translate(by: (3, 0, 0), child: Ref(\"ball\"))])",
        "defs: {\"ball\": Sphere(radius: 1), \"Ball\": Box(half_size: 1)},",
    );
    check("distance_definitions", &defs, Accel::naive());
}

#[test]
fn large_unions_are_split_into_parts() {
    let children: Vec<String> = (0..70)
        .map(|i| format!("Translate(by: ({}, 0, 0), child: Sphere(radius: 1))", 3 * i))
        .collect();
    let ron = scene(&format!("Union([{}])", children.join(", ")), "");
    check("distance_parts", &ron, Accel::naive());
}

#[test]
fn culling() {
    // Eight shapes in two rows: the bounding-volume hierarchy boxes each row and each pair.
    let shapes: Vec<String> = (0..8)
        .map(|i| {
            let shape = ["Sphere(radius: 1)", "Box(half_size: 1)"][i % 2];
            format!(
                "Translate(by: ({}, 0, {}), child: {shape})",
                4 * (i % 4),
                6 * (i / 4)
            )
        })
        .collect();
    let root = format!(
        "Union([Plane(normal: (0, 1, 0), offset: -1), {}])",
        shapes.join(", ")
    );
    let all = Accel {
        bounds: true,
        ..Accel::default()
    };
    check("culling_bounds_span_planes", &scene(&root, ""), all);
}

#[test]
fn surfaces() {
    let ron = scene(
        "Union([Material(name: \"bands\", child: Plane(normal: (0, 1, 0), offset: -1)), \
         Material(name: \"checks\", child: Translate(by: (3, 0, 0), child: Sphere(radius: 1))), \
         SmoothUnion(k: 0.5, children: [Ref(\"ball\"), Material(name: \"red-1\", child: Box(half_size: 0.5))])])",
        "defs: {\"ball\": Sphere(radius: 1)}, materials: {\
         \"bands\": (texture: DistanceBands(to: \"ball\")), \
         \"checks\": (texture: Checker(size: 0.5, other: (0, 0, 0))), \
         \"red-1\": (color: (1, 0, 0)), \"red_1\": (color: (0.5, 0, 0))},",
    );
    check("surface_materials", &ron, Accel::naive());
    let repeated = scene(
        "Repeat(period: (4, 0, 0), child: Material(name: \"red\", \
         child: Translate(by: (-1.5, 0, 0), child: Sphere(radius: 0.4))))",
        "materials: {\"red\": (color: (1, 0, 0))},",
    );
    check("surface_nearest_cell", &repeated, Accel::naive());
    // Filtered textures read the footprint; a reflective material brings the mirror hook.
    let finished = ron.replace(
        "\"red-1\": (color: (1, 0, 0))",
        "\"red-1\": (color: (1, 0, 0), reflectance: 0.5)",
    );
    let finished = format!(
        "{}, render: (texture_filter: true))",
        finished
            .trim_end_matches(')')
            .trim_end_matches(", ")
            .trim_end_matches(',')
    );
    check("surface_filtered_and_mirrored", &finished, Accel::naive());
    defines_on_every_target(
        &finished,
        &[
            "checker_filtered",
            "distance_bands_filtered",
            "surface_step",
            "mirror_bounce",
            "reflected_color",
        ],
    );
}

#[test]
fn lights_and_background() {
    let lights = "lights: [\
        Point(position: (6, 12, 8), shadow: Hard), \
        Spot(position: (0, 8, 0), direction: (0, -1, 0), angle: 30, shadow: Soft(k: 8)), \
        Directional(direction: (-1, -1, 0), shadow: Soft(k: 16, improved: true)), \
        Point(position: (-6, 2, 0), color: (0.5, 0.5, 1))], \
        background: Gradient(top: (0, 0, 1), bottom: (1, 1, 1)),";
    let ron = format!("Scene(name: \"test\", root: Sphere(radius: 1), {lights})");
    check("lights_naive", &ron, Accel::naive());
    check("lights_fast", &ron, Accel::default());
    let unlit =
        "Scene(name: \"test\", root: Sphere(radius: 1), lights: [], background: Color(0.25))";
    check("lights_none", unlit, Accel::naive());
}

#[test]
fn glsl_spells_the_same_code_its_own_way() {
    let ron = "Scene(name: \"test\", root: Union([Sphere(radius: 1), \
               Translate(by: (2, 0, 0), child: Box(half_size: 1))]), \
               lights: [Point(position: (6, 12, 8), shadow: Soft(k: 8))])";
    insta::assert_snapshot!(
        "glsl_lights_and_constants",
        generated(ron, Accel::default(), Target::Glsl450)
    );
}

#[test]
fn the_statistics_build_counts_shadow_steps_through_the_prelude_hook() {
    let ron = "Scene(name: \"test\", root: Sphere(radius: 1), \
               lights: [Point(position: (6, 12, 8), shadow: Hard)])";
    let loaded = sdfc_scene::from_bytes("test.ron", ron.as_bytes()).unwrap();
    let program = sdfc_ir::compile(&loaded).unwrap();
    let plain = sdfc_codegen::generate(&program, Target::Wgsl, Stage::Fragment).unwrap();
    let counted = sdfc_codegen::generate_with_steps(&program).unwrap();
    let increment = "SHADOW_STEPS_TAKEN = SHADOW_STEPS_TAKEN + 1.0;";
    assert!(!plain.contains("SHADOW_STEPS_TAKEN"), "{plain}");
    assert!(plain.contains("fn count_shadow_step() {\n}"));
    assert_eq!(counted.matches(increment).count(), 1, "{counted}");
    assert_eq!(counted.matches("count_shadow_step();").count(), 1);
    assert!(counted.contains("fn fs_steps"));
    // A scene without shadow rays still has the counter fs_steps reads.
    let unlit =
        sdfc_scene::from_bytes("u.ron", b"Scene(root: Sphere(radius: 1), lights: [])").unwrap();
    let unlit = sdfc_codegen::generate_with_steps(&sdfc_ir::compile(&unlit).unwrap()).unwrap();
    assert!(unlit.contains("var<private> SHADOW_STEPS_TAKEN"));
}

/// The catalogue's primitives pass naga (and, for the GLSL targets, naga's GLSL front end)
/// on every target: `generate` validates what it returns.
#[test]
fn catalogue_primitives_compile_for_every_target() {
    let ron = scene(
        "Union([Octahedron(size: 1.5), HexPrism(radius: 1, half_height: 0.5, axis: X)])",
        "",
    );
    defines_on_every_target(&ron, &["sd_octahedron", "sd_hex_prism"]);
}

/// Issue 17's third batch passes naga on every target too.
#[test]
fn catalogue_more_compiles_for_every_target() {
    let ron = scene(
        "Union([TriPrism(radius: 1, half_height: 0.5, axis: Z), \
         CappedTorus(major: 1, minor: 0.2, angle: 60, axis: X), \
         Link(half_length: 0.5, major: 1, minor: 0.2, axis: Z), Pyramid(height: 2, axis: X), \
         Intersection([Gyroid(scale: 1, thickness: 0.1), Box(half_size: 1)])])",
        "",
    );
    defines_on_every_target(
        &ron,
        &[
            "sd_tri_prism",
            "sd_capped_torus",
            "sd_link",
            "sd_pyramid",
            "sd_gyroid",
        ],
    );
}

/// The two-point, cone and frame primitives pass naga on every target too.
#[test]
fn catalogue_solids_compile_for_every_target() {
    let ron = scene(
        "Union([Segment(a: (0, 0, 0), b: (1, 2, 3), radius: 0.5), \
         CylinderBetween(a: (-1, 0, 0), b: (1, 1, 0), radius: 0.25), \
         CappedCone(half_height: 1, radius_bottom: 1, radius_top: 0.5, axis: Z), \
         Cone(angle: 30, height: 2), RoundCone(radius_bottom: 1, radius_top: 0.5, height: 2), \
         BoxFrame(half_size: 1, thickness: 0.1)])",
        "",
    );
    defines_on_every_target(
        &ron,
        &[
            "sd_segment",
            "sd_cylinder_between",
            "sd_capped_cone",
            "sd_cone",
            "sd_round_cone",
            "sd_box_frame",
        ],
    );
}

/// 2D shapes made solids: extruded (the child's 2D distance, then `op_extrude` with z) and
/// revolved (the child sees `(length(p.xz) - offset, p.y, 0)`), with 2D CSG and a rotation in
/// the plane.
const SHAPES_2D: &str = "Union([Extrude(half_height: 0.5, child: Difference([RoundRect(half_size: (2, 1), radius: 0.3), \
     Rotate(axis: (0, 0, 1), degrees: 30, child: Rect(half_size: (0.2, 2)))])), \
     Revolve(offset: 3, child: Circle(radius: 0.5)), \
     Revolve(child: Translate(by: (1, 0, 0), child: Rect(half_size: (0.5, \"1 + 0.5 * sin(time)\"))))])";

/// The outlines: a polygon's edges unrolled into one `polygon_edge` call each, a star and an
/// arc (its angle in radians).
const OUTLINES_2D: &str = "Union([Extrude(half_height: 0.2, child: Polygon(points: [(0, 0), (2, 0), (1, 1), (2, 2), (0, 2)])), \
     Translate(by: (4, 0, 0), child: Extrude(half_height: 0.2, child: Star(radius: 1, points: 5, m: 3))), \
     Revolve(offset: 2, child: Arc(radius: 1, angle: \"90 + 30 * sin(time)\", thickness: 0.1))])";

#[test]
fn two_d_shapes() {
    check("distance_2d_shapes", &scene(SHAPES_2D, ""), Accel::naive());
    check(
        "distance_2d_outlines",
        &scene(OUTLINES_2D, ""),
        Accel::naive(),
    );
}

/// The 2D shapes pass naga (and, for the GLSL targets, naga's GLSL front end) on every
/// target: `generate` validates what it returns.
#[test]
fn two_d_shapes_compile_for_every_target() {
    let root = format!("Union([{SHAPES_2D}, {OUTLINES_2D}])");
    let ron = scene(&root, "");
    defines_on_every_target(
        &ron,
        &[
            "sd_round_rect",
            "sd_rect",
            "sd_circle",
            "op_extrude",
            "polygon_edge",
            "sd_star",
            "sd_arc",
        ],
    );
}

/// The smooth-minimum kinds and the edge operators (issue 17): each combines its children's
/// distances with its prelude item, and its children's samples the way Union or SmoothUnion
/// does.
#[test]
fn blends_and_edges() {
    let materials = "materials: {\"red\": (color: (1, 0, 0)), \"blue\": (color: (0, 0, 1))},";
    let cases = [
        (
            "blend_smooth_kinds",
            "Union([SmoothUnion(k: 0.5, kind: Cubic, children: [Material(name: \"red\", child: Sphere(radius: 1)), \
         Translate(by: (1, 0, 0), child: Sphere(radius: 1)), Material(name: \"blue\", child: Box(half_size: 0.5))]), \
         SmoothIntersection(k: 0.5, kind: Exp, children: [Sphere(radius: 1), Box(half_size: 0.8)]), \
         SmoothDifference(k: 0.5, kind: Cubic, children: [Box(half_size: 1), Material(name: \"blue\", child: Sphere(radius: 1.2))]), \
         SmoothUnion(k: 0.25, kind: Poly, children: [Sphere(radius: 1), Translate(by: (0, 2, 0), child: Sphere(radius: 1))])])",
        ),
        (
            // Xor and the chamfers (divided by √2), three children folding left.
            "edge_xor_chamfers",
            "Union([Xor([Material(name: \"red\", child: Sphere(radius: 1)), Box(half_size: 0.8)]), \
             ChamferUnion(r: 0.3, children: [Material(name: \"red\", child: Box(half_size: 1)), \
             Translate(by: (1, 1, 0), child: Sphere(radius: 0.5)), Material(name: \"blue\", child: Translate(by: (0, 0, 1), child: Box(half_size: 0.4)))]), \
             ChamferIntersection(r: \"0.2 + 0.1 * sin(time)\", children: [Sphere(radius: 1), Box(half_size: 0.8)]), \
             ChamferDifference(r: 0.2, children: [Box(half_size: 1), Material(name: \"blue\", child: Sphere(radius: 1.2))])])",
        ),
        (
            "edge_stairs_columns",
            "Union([StairsUnion(r: 0.5, n: 4, children: [Material(name: \"red\", child: Box(half_size: 1)), Translate(by: (0, 1, 0), child: Sphere(radius: 0.7))]), \
             ColumnsUnion(r: 0.5, n: 3, children: [Plane(), Material(name: \"blue\", child: Sphere(radius: 0.7))])])",
        ),
        (
            "edge_groove_tongue_pipe_engrave",
            "Union([Groove(ra: 0.1, rb: 0.05, children: [Material(name: \"red\", child: Box(half_size: 1)), Material(name: \"blue\", child: Sphere(radius: 1.2))]), \
             Tongue(ra: 0.1, rb: 0.05, children: [Box(half_size: 1), Translate(by: (0, 1, 0), child: Sphere(radius: 0.7))]), \
             Pipe(r: 0.05, children: [Box(half_size: 1), Material(name: \"blue\", child: Sphere(radius: 1.2))]), \
             Engrave(r: 0.1, children: [Box(half_size: 1), Sphere(radius: 1.2)])])",
        ),
    ];
    for (name, root) in cases {
        let ron = scene(root, materials);
        check(name, &ron, Accel::naive());
        // And with the default accelerations, on every target (each validated).
        let loaded = sdfc_scene::from_bytes("test.ron", ron.as_bytes()).expect("the scene loads");
        let program = sdfc_ir::compile(&loaded).expect("the scene lowers");
        for target in Target::ALL {
            sdfc_codegen::generate(&program, target, Stage::Fragment)
                .unwrap_or_else(|e| panic!("{name}, {target:?}: {e}"));
        }
    }
}

/// Issue 17's domain operators: one snapshot per operator, each also generated (and
/// validated) for every target.
#[test]
fn domain_operators() {
    let cases = [
        (
            "distance_elongate",
            "Union([Elongate(by: (1, 0, 0.5), child: Sphere(radius: 1)), \
             Elongate(by: \"0.5 + 0.5 * sin(time)\", child: Torus(major: 2, minor: 0.5))])",
        ),
        (
            // A plane mirror, and mirrored repetition (one cell, whatever the child).
            "distance_mirrors",
            "Union([MirrorPlane(normal: (1, 1, 0), offset: 0.5, child: Translate(by: (2, 1, 0), child: Sphere(radius: 1))), \
             RepeatMirrored(period: (4, 0, 3), child: Translate(by: (0.5, 0, 0), child: Box(half_size: 0.5)))])",
        ),
        (
            // A symmetric tooth takes one sector; an asymmetric one also the neighbouring one.
            "distance_repeat_polar",
            "Union([RepeatPolar(axis: Z, count: 12, child: Translate(by: (2, 0, 0), child: Box(half_size: (0.3, 0.2, 0.2)))), \
             RepeatPolar(count: 5, child: Translate(by: (3, 0, 0.4), child: Sphere(radius: 0.5)))])",
        ),
        (
            // A shear (a stretch between two rigid motions) and a bend about x.
            "distance_transform_and_bend_axis",
            "Union([Transform(matrix: [[1, 0.5, 0, 2], [0, 1, 0, 0], [0, 0, 1, 0]], child: Box(half_size: 1)), \
             Bend(rate: 15, along: Y, towards: Z, child: Box(half_size: (0.3, 2, 0.3)))])",
        ),
    ];
    for (name, root) in cases {
        let ron = scene(root, "");
        check(name, &ron, Accel::naive());
        for target in Target::ALL {
            generated(&ron, Accel::naive(), target);
        }
    }
}

/// A displacement: the amount is read at the node's own point (after the translation), inside
/// the distance function, and the sum divided by `1 + G` as one literal; a constant amount is
/// added undivided. Every target validates.
#[test]
fn displacement() {
    let root = "Union([Translate(by: (1, 2, 0), child: Displace(amount: \"0.1 * sin(4 * x + time) * sin(4 * y) * sin(4 * z)\", child: Sphere(radius: 1))), \
         Displace(amount: \"0.25 * sin(time)\", child: Box(half_size: 0.5))])";
    let ron = scene(root, "");
    check("distance_displace", &ron, Accel::naive());
    for target in Target::ALL {
        let text = generated(&ron, Accel::naive(), target);
        assert!(
            text.contains(") / 1.6928203;"),
            "{target:?}: the division by 1 + G = 1 + 0.4 √3"
        );
    }
}

/// A union of `n` instances on a 9-wide lattice beside a ground plane: balls, turned boxes
/// and scaled cubes, every fourth painted "red", the rest taking the union's "blue".
fn crowd(n: usize) -> String {
    let mut children = vec!["Plane(normal: (0, 1, 0), offset: -2)".to_string()];
    for i in 0..n {
        let (x, z) = ((i % 9) as f32 * 1.5 - 6.0, (i / 9) as f32 * 1.5 - 6.0);
        let shape = match i % 3 {
            0 => "Sphere(radius: 0.5)".to_string(),
            1 => "Rotate(axis: (0, 1, 0), degrees: 30, child: Box(half_size: (0.3, 0.4, 0.5)))"
                .to_string(),
            _ => "Scale(by: 0.5, child: Box(half_size: 1))".to_string(),
        };
        let shape = if i % 4 == 0 {
            format!("Material(name: \"red\", child: {shape})")
        } else {
            shape
        };
        children.push(format!("Translate(by: ({x}, 0, {z}), child: {shape})"));
    }
    scene(
        &format!(
            "Material(name: \"blue\", child: Union([{}]))",
            children.join(", ")
        ),
        "materials: {\"red\": (color: (1, 0, 0)), \"blue\": (color: (0, 0, 1))}",
    )
}

#[test]
fn baked_grids() {
    let accel = Accel::default();
    // The walk and the sample's material choice; the plane stays beside the grid.
    check("grid_crowd", &crowd(400), accel);
    let loaded = sdfc_scene::from_bytes("test.ron", crowd(400).as_bytes()).expect("it loads");
    let program = sdfc_ir::compile_with(&loaded, accel).expect("it lowers");
    assert_eq!(program.grids.len(), 1);
    for target in Target::ALL {
        let text = sdfc_codegen::generate(&program, target, Stage::Fragment)
            .unwrap_or_else(|e| panic!("{target:?}: {e}"));
        // Storage buffers: WGSL and GLSL 4.50 walk the grid, the others keep the flat union.
        assert_eq!(
            text.contains("grid_distance(p, GRID0, "),
            target.reads_grids(),
            "{target:?}"
        );
        assert_eq!(
            text.contains("grid_data"),
            target.reads_grids(),
            "{target:?}"
        );
    }
    // Fewer instances than a grid needs: no grid, no binding.
    let loaded = sdfc_scene::from_bytes("test.ron", crowd(20).as_bytes()).expect("it loads");
    let program = sdfc_ir::compile_with(&loaded, accel).expect("it lowers");
    let text = sdfc_codegen::generate(&program, Target::Wgsl, Stage::Fragment).expect("valid");
    assert!(!text.contains("grid_data"));
    assert!(sdfc_codegen::grid_data(&program).is_empty());
}
