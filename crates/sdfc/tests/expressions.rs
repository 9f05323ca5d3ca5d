//! Every expression function and operator, compiled for every target: naga validates each
//! shader as it is generated, and glslangValidator checks the GLSL dialects as drivers read
//! them; the CPU evaluator gives the values the language defines.

mod glslang;

use glam::Vec3;
use sdfc_codegen::{Stage, Target};

/// A radius that uses every function and operator and depends on `time`, so nothing folds.
const EVERYTHING: &str = "1.5 + 0.1 * (atan(sin(time)) + atan2(sin(time), 2) + asin(0.5 * sin(time)) + acos(0.5 * sin(time)) + log(2 + sin(time)) + exp(sin(time)) + round(sin(time)) + ceil(sin(time)) + fract(time) + time % 2 + 2 ^ sin(time) + tan(0.5 * sin(time)) + sqrt(1 + sin(time)) + floor(sin(time)) + mod(time, 3) + sign(sin(time)) + abs(sin(time)) + smoothstep(0, 1, sin(time)) + clamp(sin(time), 0, 1) + mix(0, 1, cos(time)) + min(sin(time), 1) + max(time, 0))";

fn load(src: &str) -> sdfc_ir::Program {
    let loaded = sdfc_scene::from_bytes("expr.ron", src.as_bytes())
        .unwrap_or_else(|e| panic!("{src}: {e:?}"));
    sdfc_ir::compile(&loaded).unwrap_or_else(|d| panic!("{src}: {d:?}"))
}

/// Has glslangValidator check `code`, generated for `target`, as a driver reads it: the
/// Shadertoy body inside the site's ES 3.00 wrapper, GLSL 4.50 for Vulkan. WGSL is naga's.
fn glslang_accepts(target: Target, code: &str) {
    let checked = match target {
        Target::Wgsl => return,
        Target::Shadertoy => glslang::validate("frag", &glslang::shadertoy_host(code), false),
        Target::Glsl450 => glslang::validate("frag", code, true),
        _ => glslang::validate("frag", code, false),
    };
    if let Err(e) = checked {
        panic!("{}: glslangValidator rejects it:\n{e}", target.name());
    }
}

#[test]
fn every_function_validates_in_every_target() {
    let program = load(&format!("Scene(root: Sphere(radius: \"{EVERYTHING}\"))"));
    for target in Target::ALL {
        let code = sdfc_codegen::generate(&program, target, Stage::Fragment)
            .unwrap_or_else(|e| panic!("{}: {e}", target.name()));
        glslang_accepts(target, &code);
        // The dialect names: GLSL's two-argument `atan`, WGSL's `atan2`.
        if target == Target::Wgsl {
            assert!(code.contains("atan2("));
        } else {
            assert!(
                code.contains("atan(") && !code.contains("atan2("),
                "{}",
                target.name()
            );
            assert!(code.contains("roundEven("), "{}", target.name());
        }
    }
}

/// A displacement amount that reads the point through many functions, under a translation:
/// glslangValidator accepts every GLSL dialect, and the CPU evaluator reads the amount at the
/// point in the node's frame and divides by `1 + G`.
#[test]
fn a_displacement_reads_the_point_in_its_own_frame_on_every_target() {
    let amount = "0.1 * sin(4 * x + time) * cos(3 * y) + 0.05 * atan(z) + 0.02 * smoothstep(-1, 1, x) - 0.03 * abs(sin(2 * z - y))";
    let program = load(&format!(
        "Scene(root: Translate(by: (1, 2, 3), child: Displace(amount: \"{amount}\", child: Sphere(radius: 1))))"
    ));
    for target in Target::ALL {
        let code = sdfc_codegen::generate(&program, target, Stage::Fragment)
            .unwrap_or_else(|e| panic!("{}: {e}", target.name()));
        glslang_accepts(target, &code);
    }
    let g = sdfc_scene::gradient::slope(&sdfc_scene::expr::parse_amount(amount, 0).unwrap())
        .unwrap()
        .bound;
    // Per axis: (0.4, 0.1·3, 0) from the product, (0, 0, 0.05), (0.02·1.5·0.5, 0, 0) and
    // (0, 0.03, 0.03·2); their sum (0.415, 0.33, 0.11) is 0.5415 long (by lengths: 0.632).
    let want = (0.415f32 * 0.415 + 0.33 * 0.33 + 0.11 * 0.11).sqrt();
    assert!((g - want).abs() < 1e-5, "G = {g}, expected {want}");
    for (q, time) in [
        (Vec3::new(1.5, 2.2, 3.9), 0.0),
        (Vec3::new(-2.0, 0.5, 1.0), 1.7),
        (Vec3::new(1.0, 2.0, 3.0), 4.0),
    ] {
        let p = q - Vec3::new(1.0, 2.0, 3.0);
        let (x, y, z) = (p.x, p.y, p.z);
        let s = ((x + 1.0) / 2.0).clamp(0.0, 1.0);
        let a = 0.1 * (4.0 * x + time).sin() * (3.0 * y).cos()
            + 0.05 * z.atan()
            + 0.02 * s * s * (3.0 - 2.0 * s)
            - 0.03 * (2.0 * z - y).sin().abs();
        let want = (p.length() - 1.0 + a) / (1.0 + g);
        let got = sdfc_ir::eval::Frame::new(&program, time).distance(q);
        assert!((got - want).abs() < 1e-5, "at {q}, {time}: {got} vs {want}");
    }
}

/// The radius `expr` gives at `time`, read back from the CPU evaluator as the distance from
/// a point 10 units away.
fn radius(expr: &str, time: f32) -> f32 {
    let program = load(&format!("Scene(root: Sphere(radius: \"{expr}\"))"));
    let frame = sdfc_ir::eval::Frame::new(&program, time);
    10.0 - frame.distance(Vec3::new(10.0, 0.0, 0.0))
}

#[test]
fn operators_follow_the_documented_precedence_and_semantics() {
    // (expression, time, expected radius)
    let cases = [
        ("10 - 2 ^ 2", 0.0, 6.0),      // -2^2 binds as -(2^2)
        ("1 + 2 ^ 3 ^ 0", 0.0, 3.0),   // right-associative: 2^(3^0)
        ("2 ^ -1 + 1", 0.0, 1.5),      // a signed exponent
        ("3 * 2 ^ 2", 0.0, 12.0),      // tighter than *
        ("7 % 3", 0.0, 1.0),           // `%` is mod
        ("1 + (0 - 7) % 3", 0.0, 3.0), // floored, like GLSL's mod: -7 % 3 = 2
        ("1 + round(2.5)", 0.0, 3.0),  // halves to even
        ("1 + round(3.5)", 0.0, 5.0),
        ("ceil(0.2)", 0.0, 1.0),
        ("1 + fract(time)", 2.25, 1.25),
        ("4 * atan(1)", 0.0, std::f32::consts::PI),
        (
            "2 + atan2(1, 0 - 1)",
            0.0,
            2.0 + 0.75 * std::f32::consts::PI,
        ),
        ("1 + asin(1)", 0.0, 1.0 + std::f32::consts::FRAC_PI_2),
        ("1 + acos(0 - 1)", 0.0, 1.0 + std::f32::consts::PI),
        ("log(exp(2))", 0.0, 2.0),
        ("1 + time % 2", 3.5, 2.5),
    ];
    for (expr, time, want) in cases {
        let got = radius(expr, time);
        assert!(
            (got - want).abs() < 1e-4,
            "{expr} at {time}: {got}, expected {want}"
        );
    }
}
