//! Every committed scene compiled for every target: snapshots of the exact text (reviewed and
//! committed under tests/snapshots), and the GLSL dialects checked by Khronos glslangValidator.

// The committed scenes, listed as every test over them lists them.
#[path = "../../sdfc-render/tests/common/scenes.rs"]
mod scenes;

mod glslang;

use scenes::{ROOT, scenes};
use sdfc_codegen::{Stage, Target};

fn compile(scene: &str, target: Target, stage: Stage) -> String {
    compile_with(scene, target, stage, sdfc_ir::Accel::default())
}

fn compile_with(scene: &str, target: Target, stage: Stage, accel: sdfc_ir::Accel) -> String {
    let text = std::fs::read(format!("{ROOT}{scene}")).unwrap();
    let loaded = sdfc_scene::from_bytes(scene, &text).unwrap();
    let program = sdfc_ir::compile_with(&loaded, accel).unwrap();
    sdfc_codegen::generate(&program, target, stage).unwrap()
}

/// The naive shaders and every acceleration at once: each prelude variant and the
/// bounding-volume traversal reach the GLSL checks too.
fn accel_sets() -> [sdfc_ir::Accel; 3] {
    [
        sdfc_ir::Accel::default(),
        sdfc_ir::Accel::naive(),
        sdfc_ir::Accel {
            bounds: true,
            relax: 1.5,
            cone: sdfc_ir::DEFAULT_CONE,
            ..Default::default()
        },
    ]
}

#[test]
fn shader_snapshots() {
    for scene in scenes() {
        for target in Target::ALL {
            let name = format!(
                "{}__{}",
                scene.trim_end_matches(".ron").replace('/', "__"),
                target.name()
            );
            insta::assert_snapshot!(name, compile(&scene, target, Stage::Fragment));
        }
    }
}

#[test]
fn glsl_dialects_pass_glslang_validator() {
    let mut all = scenes();
    all.push("scenes/bench/spheres_100.ron".into());
    for scene in all {
        for accel in accel_sets() {
            for target in [
                Target::Glsl450,
                Target::Glsl330,
                Target::Glsl300es,
                Target::Shadertoy,
            ] {
                let code = compile_with(&scene, target, Stage::Fragment, accel);
                let code = if target == Target::Shadertoy {
                    glslang::shadertoy_host(&code)
                } else {
                    code
                };
                if let Err(e) = glslang::validate("frag", &code, target == Target::Glsl450) {
                    panic!("{scene} {} {accel:?}: {e}", target.name());
                }
            }
        }
    }
    for target in [Target::Glsl450, Target::Glsl330, Target::Glsl300es] {
        let code = compile("scenes/task1.ron", target, Stage::Vertex);
        if let Err(e) = glslang::validate("vert", &code, target == Target::Glsl450) {
            panic!("vertex {}: {e}", target.name());
        }
    }
}

#[test]
fn no_unused_prelude_items_are_emitted() {
    let text = compile("scenes/task1.ron", Target::Wgsl, Stage::Fragment);
    for absent in [
        "sd_torus",
        "shadow_ray",
        "distance_bands",
        "warp_bound",
        "sample_smooth",
    ] {
        assert!(!text.contains(absent), "task 1 carries unused `{absent}`");
    }
    let t5 = compile("scenes/task5.ron", Target::Wgsl, Stage::Fragment);
    assert!(t5.contains("8.0, SHADOW_SOFT)") && t5.contains("sd_torus(p.xzy"));
}

#[test]
fn identity_wrappers_compile_to_the_same_code() {
    let strip = |s: &str| {
        s.lines()
            .filter(|l| !l.trim_start().starts_with("//"))
            .map(|l| l.split(" //").next().unwrap())
            .collect::<Vec<_>>()
            .join("\n")
    };
    let shader = |src: &str| {
        let loaded = sdfc_scene::from_bytes("x.ron", src.as_bytes()).unwrap();
        sdfc_codegen::generate(
            &sdfc_ir::compile(&loaded).unwrap(),
            Target::Glsl330,
            Stage::Fragment,
        )
        .unwrap()
    };
    let bare = shader(
        "Scene(root: Union([Box(half_size: 1), Translate(by: (1, 0, 1), child: Sphere(radius: 1))]))",
    );
    let wrapped = shader(
        "Scene(root: Translate(by: (0, 0, 0), child: Scale(by: 1, child: Rotate(axis: (0, 1, 0), degrees: 0, child: Union([Union([Round(radius: 0, child: Box(half_size: 1))]), Translate(by: (0.5, 0, 0), child: Translate(by: (0.5, 0, 1), child: SmoothUnion(k: 0, children: [Sphere(radius: \"2 - 1\")])))])))))",
    );
    assert_eq!(strip(&bare), strip(&wrapped));
}

#[test]
fn large_unions_split_into_small_functions_that_validate() {
    let spheres: Vec<String> = (0..1000)
        .map(|i| {
            format!(
                "Translate(by: ({}, 0, {}), child: Sphere(radius: 0.4))",
                i % 40,
                i / 40
            )
        })
        .collect();
    let src = format!("Scene(root: Union([{}]))", spheres.join(", "));
    let loaded = sdfc_scene::from_bytes("big.ron", src.as_bytes()).unwrap();
    // Without the baked grid, which would keep these spheres out of the code altogether.
    let flat = sdfc_ir::Accel {
        grid: false,
        ..Default::default()
    };
    let program = sdfc_ir::compile_with(&loaded, flat).unwrap();
    for target in Target::ALL {
        let text = sdfc_codegen::generate(&program, target, Stage::Fragment).unwrap();
        assert_eq!(
            text.matches("Part ").count(),
            1000_usize.div_ceil(64),
            "{}",
            target.name()
        );
    }
}

#[test]
fn a_baked_grid_keeps_the_shader_the_same_size_for_any_number_of_spheres() {
    let shader = |n: usize, target: Target| {
        let spheres: Vec<String> = (0..n)
            .map(|i| {
                format!(
                    "Translate(by: ({}, 0, {}), child: Sphere(radius: 0.4))",
                    i % 20,
                    i / 20
                )
            })
            .collect();
        let src = format!("Scene(root: Union([{}]))", spheres.join(", "));
        let loaded = sdfc_scene::from_bytes("balls.ron", src.as_bytes()).unwrap();
        let program = sdfc_ir::compile(&loaded).unwrap();
        sdfc_codegen::generate(&program, target, Stage::Fragment).unwrap()
    };
    for target in [Target::Wgsl, Target::Glsl450] {
        let (small, large) = (shader(200, target), shader(600, target));
        // Only the grid's constants (its corner, cells and where its records start) differ.
        assert!(
            small.len().abs_diff(large.len()) < 100,
            "{}: {} bytes for 200 spheres, {} for 600",
            target.name(),
            small.len(),
            large.len()
        );
        assert!(
            large.contains("grid_distance(p, GRID0"),
            "{}",
            target.name()
        );
    }
    // Without storage buffers the union is code, and grows with it.
    let (small, large) = (shader(200, Target::Glsl330), shader(600, Target::Glsl330));
    assert!(
        large.len() > 2 * small.len(),
        "{} vs {}",
        small.len(),
        large.len()
    );
}
