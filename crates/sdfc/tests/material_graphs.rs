//! The material ↔ definition graph, enumerated: definitions painted with materials whose
//! `DistanceBands` measure definitions, through `Ref`s, nested materials and cycles. Every
//! small graph must either compile (and evaluate, and generate valid shader code) or be
//! rejected with a diagnostic located in the file; none may panic.

use std::panic::{AssertUnwindSafe, catch_unwind};

use glam::Vec3;
use sdfc_codegen::{Stage, Target};

/// The body of definition `d{i}`, given the other definition `d{j}`.
fn def_body(choice: usize, i: usize, j: usize) -> String {
    match choice {
        0 => "Sphere(radius: 1)".into(),
        1 => format!(r#"Material(name: "m{i}", child: Sphere(radius: 1))"#),
        2 => format!(r#"Material(name: "m{j}", child: Box(half_size: 1))"#),
        3 => format!(r#"Union([Ref("d{j}"), Sphere(radius: 0.5)])"#),
        4 => format!(r#"Material(name: "m{i}", child: Ref("d{j}"))"#),
        _ => format!(
            r#"Material(name: "m{j}", child: Union([Material(name: "m{i}", child: Sphere(radius: 1)), Ref("d{j}")]))"#
        ),
    }
}

/// Material `m{i}`'s texture.
fn texture(choice: usize) -> &'static str {
    match choice {
        0 => "",
        1 => r#"texture: DistanceBands(to: "d0")"#,
        2 => r#"texture: DistanceBands(to: "d1")"#,
        _ => "texture: Checker(size: 0.5)",
    }
}

fn root(choice: usize) -> &'static str {
    match choice {
        0 => r#"Ref("d0")"#,
        1 => r#"Union([Ref("d0"), Ref("d1")])"#,
        _ => r#"Material(name: "m1", child: Ref("d0"))"#,
    }
}

fn scenes() -> Vec<String> {
    let mut out = vec![];
    for d0 in 0..6 {
        for d1 in 0..6 {
            for m0 in 0..4 {
                for m1 in 0..4 {
                    for r in 0..3 {
                        out.push(format!(
                            "Scene(\n    defs: {{\"d0\": {}, \"d1\": {}}},\n    root: {},\n    materials: {{\"m0\": ({}), \"m1\": ({})}},\n)\n",
                            def_body(d0, 0, 1),
                            def_body(d1, 1, 0),
                            root(r),
                            texture(m0),
                            texture(m1),
                        ));
                    }
                }
            }
        }
    }
    out
}

/// Compiles `src`: Ok(true) if it compiled, Ok(false) if rejected with located diagnostics.
fn compile(src: &str, generate: bool) -> Result<bool, String> {
    let loaded = match sdfc_scene::from_bytes("graph.ron", src.as_bytes()) {
        Ok(l) => l,
        Err(sdfc_scene::LoadError::Scene { diagnostics, .. }) => {
            for d in &diagnostics {
                if d.span.start == 0 || d.span.end > src.len() {
                    return Err(format!("unlocated diagnostic {d:?}"));
                }
            }
            return Ok(false);
        }
        Err(e) => return Err(e.to_string()),
    };
    let program = match sdfc_ir::compile(&loaded) {
        Ok(p) => p,
        Err(d) if d.span.start > 0 && d.span.end <= src.len() => return Ok(false),
        Err(d) => return Err(format!("unlocated lowering diagnostic {d:?}")),
    };
    let frame = sdfc_ir::eval::Frame::new(&program, 0.0);
    let s = frame.sample(Vec3::new(0.3, 2.0, -0.2));
    if !s.surface.albedo.is_finite() {
        return Err(format!("albedo {:?}", s.surface.albedo));
    }
    if generate {
        for target in [Target::Wgsl, Target::Glsl450] {
            sdfc_codegen::generate(&program, target, Stage::Fragment)
                .map_err(|e| format!("{}: {e}", target.name()))?;
        }
    }
    Ok(true)
}

#[test]
fn every_small_material_definition_graph_compiles_or_is_a_located_error() {
    let all = scenes();
    let (mut compiled, mut rejected) = (0, 0);
    for (n, src) in all.iter().enumerate() {
        // naga is slow in debug builds: generate shaders for a spread of the scenes.
        let outcome = catch_unwind(AssertUnwindSafe(|| compile(src, n % 37 == 0)));
        match outcome {
            Ok(Ok(true)) => compiled += 1,
            Ok(Ok(false)) => rejected += 1,
            Ok(Err(e)) => panic!("{e}\nfor\n{src}"),
            Err(_) => panic!("panicked for\n{src}"),
        }
    }
    // Both outcomes occur, so the enumeration reaches cycles and valid graphs alike.
    assert!(
        compiled > 100 && rejected > 100,
        "{compiled} compiled, {rejected} rejected"
    );
}

#[test]
fn the_reported_cycle_is_the_one_in_the_file() {
    let src = r#"Scene(
    defs: {"d0": Material(name: "m0", child: Sphere(radius: 1)), "d1": Sphere(radius: 1)},
    root: Ref("d0"),
    materials: {"m0": (texture: DistanceBands(to: "d0")), "m1": ()},
)"#;
    let Err(sdfc_scene::LoadError::Scene { diagnostics, .. }) =
        sdfc_scene::from_bytes("cycle.ron", src.as_bytes())
    else {
        panic!("a material measuring its own definition was accepted");
    };
    assert_eq!(diagnostics.len(), 1);
    assert_eq!(
        diagnostics[0].message,
        "material `m0` measures definition `d0`, which is painted with `m0` itself"
    );
    assert_eq!(diagnostics[0].span.line_col(src), (4, 51));
}
