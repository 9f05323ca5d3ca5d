//! Properties of random valid scenes (proptest): they compile; every target passes naga; the
//! CPU evaluator is finite and a valid distance bound; folding changes nothing; the
//! accelerated march steps through no surface; and the GPU (lavapipe in CI) renders them like
//! the CPU renderer.

mod common;
#[path = "../../sdfc-ir/tests/support/mod.rs"]
mod support;
use support::cases;

use glam::Vec3;
use proptest::prelude::*;
use sdfc_codegen::{Stage, Target};
use sdfc_ir::eval::Frame;
use sdfc_ir::{Options, Program};
use sdfc_render::compare::compare;
use sdfc_render::gpu::ShaderPath;
use sdfc_render::{Request, View, cpu};

/// A small positive number, as scene text.
fn pos() -> impl Strategy<Value = f32> {
    (2u32..40).prop_map(|v| v as f32 * 0.1)
}

fn num() -> impl Strategy<Value = f32> {
    (-30i32..30).prop_map(|v| v as f32 * 0.2)
}

fn axis() -> impl Strategy<Value = &'static str> {
    prop_oneof![Just("X"), Just("Y"), Just("Z")]
}

fn leaf() -> impl Strategy<Value = String> {
    prop_oneof![
        pos().prop_map(|r| format!("Sphere(radius: {r})")),
        (pos(), pos(), pos()).prop_map(|(x, y, z)| format!("Box(half_size: ({x}, {y}, {z}))")),
        pos().prop_map(|h| format!("CheapBox(half_size: {h})")),
        pos().prop_map(|h| format!("RoundBox(half_size: {h}, radius: {})", h * 0.3)),
        (pos(), pos(), axis()).prop_map(|(a, b, ax)| format!(
            "Torus(major: {}, minor: {}, axis: {ax})",
            a + 1.0,
            b * 0.3
        )),
        (pos(), pos(), axis())
            .prop_map(|(r, h, ax)| format!("Cylinder(radius: {r}, half_height: {h}, axis: {ax})")),
        (pos(), pos()).prop_map(|(r, h)| format!("Capsule(radius: {r}, half_height: {h})")),
        (pos(), pos(), pos()).prop_map(|(x, y, z)| format!("Ellipsoid(radii: ({x}, {y}, {z}))")),
        pos().prop_map(|s| format!("Octahedron(size: {s})")),
        (pos(), pos(), axis())
            .prop_map(|(r, h, ax)| format!("HexPrism(radius: {r}, half_height: {h}, axis: {ax})")),
        (num(), num(), num(), pos()).prop_map(|(x, y, z, r)| format!(
            "Segment(a: ({x}, {y}, {z}), b: ({z}, {x}, {y}), radius: {})",
            r * 0.5
        )),
        (num(), num(), pos(), pos()).prop_map(|(x, y, l, r)| format!(
            "CylinderBetween(a: ({x}, {y}, 0), b: ({}, {y}, {l}), radius: {r})",
            x + l
        )),
        (pos(), pos(), pos(), axis()).prop_map(|(h, a, b, ax)| format!(
            "CappedCone(half_height: {h}, radius_bottom: {a}, radius_top: {b}, axis: {ax})"
        )),
        (5u32..85, pos(), axis())
            .prop_map(|(d, h, ax)| format!("Cone(angle: {d}, height: {h}, axis: {ax})")),
        (pos(), pos(), pos(), axis()).prop_map(|(a, b, h, ax)| format!(
            "RoundCone(radius_bottom: {a}, radius_top: {b}, height: {}, axis: {ax})",
            (a - b).abs() + h
        )),
        (pos(), pos(), pos()).prop_map(|(x, y, z)| format!(
            "BoxFrame(half_size: ({x}, {y}, {z}), thickness: {})",
            0.5 * x.min(y).min(z)
        )),
        (pos(), pos(), axis())
            .prop_map(|(r, h, ax)| format!("TriPrism(radius: {r}, half_height: {h}, axis: {ax})")),
        (pos(), pos(), 5u32..175, axis()).prop_map(|(a, b, d, ax)| format!(
            "CappedTorus(major: {a}, minor: {b}, angle: {d}, axis: {ax})"
        )),
        (pos(), pos(), pos(), axis()).prop_map(|(l, a, b, ax)| format!(
            "Link(half_length: {l}, major: {a}, minor: {b}, axis: {ax})"
        )),
        (pos(), pos()).prop_map(|(s, r)| format!(
            "Intersection([Gyroid(scale: {}, thickness: {}), Sphere(radius: {r})])",
            0.5 + s,
            0.1 * (0.5 + s)
        )),
        (pos(), axis()).prop_map(|(h, ax)| format!("Pyramid(height: {h}, axis: {ax})")),
    ]
}

/// A smooth operation and a smooth-minimum kind other than the default.
fn blend() -> impl Strategy<Value = (&'static str, &'static str)> {
    (
        prop_oneof![
            Just("SmoothUnion"),
            Just("SmoothIntersection"),
            Just("SmoothDifference")
        ],
        prop_oneof![Just("Cubic"), Just("Exp")],
    )
}

/// An edge operator's scene name.
fn edge() -> impl Strategy<Value = &'static str> {
    prop_oneof![
        Just("Xor"),
        Just("ChamferUnion"),
        Just("ChamferIntersection"),
        Just("ChamferDifference"),
        Just("StairsUnion"),
        Just("ColumnsUnion"),
        Just("Groove"),
        Just("Tongue"),
        Just("Pipe"),
        Just("Engrave"),
    ]
}

fn scene_node() -> impl Strategy<Value = String> {
    leaf().prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (num(), num(), num(), inner.clone())
                .prop_map(|(x, y, z, c)| format!("Translate(by: ({x}, {y}, {z}), child: {c})")),
            (num(), num(), inner.clone()).prop_map(|(a, d, c)| format!(
                "Rotate(axis: ({a}, 1, 0.5), degrees: {}, child: {c})",
                d * 30.0
            )),
            (pos(), inner.clone()).prop_map(|(s, c)| format!("Scale(by: {s}, child: {c})")),
            (pos(), pos(), inner.clone())
                .prop_map(|(a, b, c)| format!("Scale(by: ({a}, {b}, 1), child: {c})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("Union([{a}, {b}])")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("Intersection([{a}, {b}])")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("Difference([{a}, {b}])")),
            (pos(), inner.clone(), inner.clone())
                .prop_map(|(k, a, b)| format!("SmoothUnion(k: {}, children: [{a}, {b}])", k * 0.5)),
            // Three children fold twice, and each fold may dip below the running value.
            (pos(), inner.clone(), inner.clone(), inner.clone()).prop_map(|(k, a, b, c)| format!(
                "SmoothUnion(k: {}, children: [{a}, {b}, {c}])",
                k * 0.5
            )),
            (pos(), inner.clone(), inner.clone()).prop_map(|(k, a, b)| format!(
                "SmoothIntersection(k: {}, children: [{a}, {b}])",
                k * 0.5
            )),
            (blend(), pos(), inner.clone(), inner.clone()).prop_map(|((op, kind), k, a, b)| {
                format!("{op}(k: {}, kind: {kind}, children: [{a}, {b}])", k * 0.5)
            }),
            (edge(), pos(), pos(), inner.clone(), inner.clone()).prop_map(|(op, r, s, a, b)| {
                let (r, s) = (r * 0.2, s * 0.1);
                let params = match op {
                    "Xor" => return format!("Xor([{a}, {b}])"),
                    "StairsUnion" | "ColumnsUnion" => {
                        format!("r: {r}, n: {}", (s * 20.0) as u32 % 5 + 1)
                    }
                    "Groove" | "Tongue" => format!("ra: {r}, rb: {s}"),
                    _ => format!("r: {r}"),
                };
                format!("{op}({params}, children: [{a}, {b}])")
            }),
            (pos(), inner.clone())
                .prop_map(|(r, c)| format!("Round(radius: {}, child: {c})", r * 0.2)),
            (pos(), inner.clone())
                .prop_map(|(t, c)| format!("Onion(thickness: {}, child: {c})", t * 0.1)),
            (axis(), num(), inner.clone()).prop_map(|(ax, r, c)| format!(
                "Twist(axis: {ax}, rate: {}, child: {c})",
                r * 20.0
            )),
            (num(), inner.clone())
                .prop_map(|(r, c)| format!("Bend(rate: {}, child: {c})", r * 5.0)),
            (pos(), pos(), inner.clone()).prop_map(|(a, b, c)| format!(
                "Elongate(by: ({}, 0, {}), child: {c})",
                a * 0.5,
                b * 0.5
            )),
            (num(), inner.clone()).prop_map(|(o, c)| format!(
                "MirrorPlane(normal: (1, {o}, 0.5), offset: {}, child: {c})",
                o * 0.5
            )),
            (pos(), pos(), inner.clone()).prop_map(|(a, b, c)| format!(
                "RepeatMirrored(period: ({}, 0, {}), child: {c})",
                a * 10.0,
                b * 10.0
            )),
            (axis(), 2u32..9, num(), inner.clone()).prop_map(|(ax, n, o, c)| format!(
                "RepeatPolar(axis: {ax}, count: {n}, child: Translate(by: (8, 8, {o}), child: {c}))"
            )),
            (num(), num(), inner.clone()).prop_map(|(a, b, c)| format!(
                "Transform(matrix: [[1, {}, 0, {a}], [0, 1, 0, 0], [0, {}, 1.5, {b}]], child: {c})",
                a * 0.2,
                b * 0.2
            )),
            (num(), inner.clone()).prop_map(|(r, c)| format!(
                "Bend(rate: {}, along: Z, towards: Y, child: {c})",
                r * 5.0
            )),
            (axis(), inner.clone()).prop_map(|(ax, c)| format!("Mirror(axes: [{ax}], child: {c})")),
            (pos(), num(), inner.clone()).prop_map(|(a, k, c)| format!(
                "Displace(amount: \"{} * sin({} * x + time) * cos(2 * y - z)\", child: {c})",
                a * 0.1,
                k * 2.0
            )),
            (inner.clone(), Just(()))
                .prop_map(|(c, _)| format!("Material(name: \"red\", child: {c})")),
        ]
    })
}

fn scene_text(root: &str) -> String {
    format!(
        "Scene(root: Union([{root}, Material(name: \"floor\", child: Plane(offset: -6))]), materials: {{\"red\": (color: (1, 0.2, 0.2), specular: 1, shininess: 64), \"floor\": (texture: Checker(size: 2))}}, lights: [Point(position: (8, 12, 10), shadow: Soft(k: 8))])"
    )
}

/// The scene compiled with the bounding-volume hierarchy (opt-in, so random scenes exercise
/// it), or None when the compiler rejects it with a diagnostic.
fn compile(src: &str, optimize: bool) -> Option<Program> {
    compile_with(
        src,
        optimize,
        sdfc_ir::Accel {
            bounds: true,
            ..Default::default()
        },
    )
}

/// The scene compiled with `accel`.
fn compile_with(src: &str, optimize: bool, accel: sdfc_ir::Accel) -> Option<Program> {
    support::lowered(src, Options { optimize, accel }).ok()
}

fn point() -> impl Strategy<Value = Vec3> {
    support::point(Vec3::splat(6.0))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    #[test]
    fn random_scenes_compile_validate_and_bound_distances(root in scene_node(), pts in proptest::collection::vec(point(), 8)) {
        let src = scene_text(&root);
        let Some(p) = compile(&src, true) else { return Ok(()) };
        for target in Target::ALL {
            if let Err(e) = sdfc_codegen::generate(&p, target, Stage::Fragment) {
                panic!("{}: {e}\n{src}", target.name());
            }
        }
        // Folding is exact; the hierarchy's boxes depend on the graph, so it is compared off.
        let flat = compile_with(&src, true, sdfc_ir::Accel::default()).expect("compiles");
        let plain = compile_with(&src, false, sdfc_ir::Accel::default()).expect("the unoptimised scene compiles too");
        let (f, g, h) = (Frame::new(&p, 0.3), Frame::new(&plain, 0.3), Frame::new(&flat, 0.3));
        for w in pts.windows(2) {
            let (a, b) = (f.distance(w[0]), f.distance(w[1]));
            prop_assert!(a.is_finite() && b.is_finite(), "{src}");
            prop_assert!((a - b).abs() <= (w[0] - w[1]).length() * 1.001 + 1e-3, "Lipschitz: {src}");
            // The hierarchy only raises the bound towards the true distance, never above the
            // flat union where that is exact, and keeps its sign.
            let (u, v) = (g.distance(w[0]), h.distance(w[0]));
            prop_assert!((v - u).abs() <= 1e-3 * (1.0 + v.abs()), "folding changed {v} to {u}: {src}");
            prop_assert!(a >= v - 1e-4 * (1.0 + v.abs()) && (a < 0.0) == (v < 0.0), "hierarchy {a} vs flat {v}: {src}");
        }
        // Outside its floor box the field is at least the box's excess (or a root plane's
        // value), which the soft shadow rays' exit relies on: near and far from the scene.
        if let Some(b) = flat.floor {
            for q in pts.iter().flat_map(|&q| [q, q * 5.0]) {
                let excess = (0..3).map(|i| (b.lo[i] - q[i]).max(q[i] - b.hi[i])).fold(f32::NEG_INFINITY, f32::max);
                if excess > 0.0 {
                    let least = flat.planes.iter().fold(excess, |e, &(n, d)| e.min(Vec3::from(n).dot(q) - d));
                    let v = h.distance(q);
                    prop_assert!(v >= least - 1e-4 * (1.0 + least.abs()), "field {v} below the floor's {least} at {q}: {src}");
                }
            }
        }
    }
}

/// For each ray (origin, direction), samples the field every 0.01 up to where `p`'s march
/// hits (or as far as the ray goes, on a miss): each first sample inside a solid, as a message.
fn solids_before_the_hits(
    p: &Program,
    rays: impl IntoIterator<Item = (Vec3, Vec3)>,
) -> Vec<String> {
    let (renderer, field) = (cpu::Renderer::new(p, 0.3), Frame::new(p, 0.3));
    let mut found = vec![];
    for (ro, rd) in rays {
        let (t, steps) = renderer.march(ro, rd, 0.0);
        if steps >= p.settings.max_steps as f32 {
            continue;
        }
        let upto = if t >= 0.0 {
            t
        } else {
            p.settings.max_distance.min(60.0)
        };
        let mut s = 0.0f32;
        while s < upto - 0.01 {
            let d = field.distance(ro + rd * s);
            if d <= -2e-3 {
                found.push(format!(
                    "the march from {ro} along {rd} passed a solid at {s} (field {d}) before {t}"
                ));
                break;
            }
            s += 0.01;
        }
    }
    found
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(64)))]

    /// The default march (clipped, over-relaxed, going on from rejected samples) never passes
    /// through a solid, whatever it skipped.
    #[test]
    fn the_accelerated_march_never_steps_through_a_surface(root in scene_node(), rays in proptest::collection::vec((point(), point()), 8)) {
        let src = scene_text(&root);
        let Some(p) = compile_with(&src, true, sdfc_ir::Accel::default()) else { return Ok(()) };
        // Eyes outside the scene's cube, looking into it, so many rays graze something.
        let rays = rays.into_iter().map(|(from, to)| (from * 2.5, (to * 0.5 - from * 2.5).normalize()));
        let found = solids_before_the_hits(&p, rays);
        prop_assert!(found.is_empty(), "{}: {src}", found.join("; "));
    }
}

/// Rays skimming a slab over-relax along it (its slope is near 0), so their long steps leap
/// thin walls standing on it and land beyond, where the overlap test rejects them: the march
/// must then step up to each wall, not on from the rejected sample.
#[test]
fn the_accelerated_march_stops_at_thin_walls_beyond_a_grazed_slab() {
    let walls: Vec<String> = (0..8)
        .map(|i| {
            format!(
                "Translate(by: ({}, 0.6, 0), child: Box(half_size: (0.005, 0.6, 20)))",
                -6.0 + 1.7 * i as f32
            )
        })
        .collect();
    let src = format!(
        "Scene(root: Union([Translate(by: (0, -0.5, 0), child: Box(half_size: (20, 0.5, 20))), {}]))",
        walls.join(", ")
    );
    let p = compile_with(&src, true, sdfc_ir::Accel::default()).expect("compiles");
    let rays = (0..400).map(|i| {
        let (h, dz) = (0.02 + 0.003 * (i % 20) as f32, 0.01 * (i / 20) as f32);
        let ro = Vec3::new(-19.0, 1.3 + h, -2.0);
        (
            ro,
            Vec3::new(1.0, -0.06 - 0.002 * (i % 7) as f32, dz).normalize(),
        )
    });
    let failures = solids_before_the_hits(&p, rays);
    assert!(
        failures.is_empty(),
        "{} rays, e.g. {}",
        failures.len(),
        failures[0]
    );
}

#[test]
fn random_scenes_render_alike_on_gpu_and_cpu() {
    let Some(gpu) = common::gpu("the random GPU renders") else {
        return;
    };
    let mut runner = proptest::test_runner::TestRunner::new(ProptestConfig {
        cases: 16,
        ..ProptestConfig::default()
    });
    runner
        .run(&scene_node(), |root| {
            let src = scene_text(&root);
            let Some(p) = compile(&src, true) else {
                return Ok(());
            };
            let camera = sdfc_ir::Camera {
                position: [9.0, 7.0, 12.0],
                target: [0.0, 0.0, 0.0],
                fov_y: 50f32.to_radians(),
            };
            for view in [View::Shaded, View::Steps] {
                let req = Request {
                    width: 48,
                    height: 36,
                    camera,
                    time: 0.0,
                    view,
                };
                let a = gpu
                    .prepare(&p, ShaderPath::Wgsl)
                    .unwrap()
                    .render(&req)
                    .unwrap();
                let b = cpu::render(&p, &req);
                let d = compare(&a.rgba, &b.rgba);
                prop_assert!(d.within_tolerance(), "{view:?} {d:?}: {src}");
            }
            Ok(())
        })
        .unwrap();
}
