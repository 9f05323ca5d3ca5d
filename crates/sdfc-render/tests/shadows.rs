//! Shadows read through their shadow term alone, pixel by pixel, where a global pixel budget
//! cannot see them (issue 11): the accelerated shadow rays give the naive penumbra, on the CPU
//! twin and in the shaders, and no soft variant darkens a surface that faces the light with
//! nothing in the way. The scenes are the repros, kept in tests/regressions.

mod common;

use glam::{Vec2, Vec3};
use sdfc_ir::{Accel, LightKind, Program, Shadow};
use sdfc_render::cpu::Renderer;
use sdfc_render::gpu::ShaderPath;
use sdfc_render::{Request, View, camera};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../");
/// A snowman's soft shadow on the ground, jagged under the default accelerations.
const JAGGED: &str = "tests/regressions/soft_shadow_accel_jagged.ron";
/// The same snowman with the improved soft shadow, seen close up at its carrot nose.
const BLACK_SPOT: &str = "tests/regressions/soft_shadow_improved_black_spot.ron";

fn program(scene: &str, accel: Accel) -> Program {
    let loaded = sdfc_scene::load(&format!("{ROOT}{scene}")).unwrap();
    sdfc_ir::compile_with(&loaded, accel).unwrap()
}

fn program_from(text: &str, accel: Accel) -> Program {
    let loaded = sdfc_scene::from_bytes("inline.ron", text.as_bytes()).unwrap();
    sdfc_ir::compile_with(&loaded, accel).unwrap()
}

/// One pixel of the shadow-term image.
#[derive(Debug, Clone, Copy)]
struct Term {
    /// The cosine between the surface normal and the direction to the light.
    facing: f32,
    /// What a shadow ray of `mode` lets through (0 dark, 1 lit).
    lit: f32,
    /// The steps it took.
    steps: u32,
}

/// The shadow term of the first light (a point light) with shadow `mode`, at every pixel of
/// the screenshot camera: `None` where the primary ray misses or the surface faces away from
/// the light (no light reaches it in either renderer, so its shadow ray does not matter).
fn shadow_terms(program: &Program, mode: Shadow, width: u32, height: u32) -> Vec<Option<Term>> {
    let r = Renderer::new(program, 0.0);
    let cam = program.cameras[program.screenshot_camera].1;
    let LightKind::Point { position } = program.lights[0].kind else {
        panic!("the repros are lit by a point light");
    };
    let bias = program.march_constants().shadow_bias;
    let (eye, target) = (Vec3::from(cam.position), Vec3::from(cam.target));
    let resolution = Vec2::new(width as f32, height as f32);
    let cone = (0.5 * cam.fov_y).tan() / height as f32;
    (0..width * height)
        .map(|i| {
            let frag = Vec2::new((i % width) as f32 + 0.5, (i / width) as f32 + 0.5);
            let rd = camera::ray(frag, resolution, eye, target, cam.fov_y);
            let (t, _) = r.march(eye, rd, cone);
            if t < 0.0 {
                return None;
            }
            let p = eye + rd * t;
            let n = r.normal(p);
            let to = Vec3::from(position) - p;
            let l = to.normalize();
            let facing = n.dot(l);
            (facing > 0.0).then(|| {
                let (lit, steps) = r.shadow(mode, p + n * bias, l, to.length());
                Term { facing, lit, steps }
            })
        })
        .collect()
}

fn light_shadow(program: &Program) -> Shadow {
    program.lights[0].shadow
}

/// Where the naive shadow term is strictly between 0.05 and 0.95: the penumbra.
fn penumbra(naive: &[Option<Term>]) -> Vec<bool> {
    naive
        .iter()
        .map(|t| t.is_some_and(|t| t.lit > 0.05 && t.lit < 0.95))
        .collect()
}

/// Over the penumbra, the fraction of pixels whose accelerated shadow term is off the naive
/// one by more than 0.1, and the mean difference.
fn penumbra_difference(scene: &str, width: u32, height: u32) -> (f32, f32, usize) {
    let naive = program(scene, Accel::naive());
    let fast = program(scene, Accel::default());
    let a = shadow_terms(&naive, light_shadow(&naive), width, height);
    let b = shadow_terms(&fast, light_shadow(&fast), width, height);
    let diffs: Vec<f32> = penumbra(&a)
        .iter()
        .zip(a.iter().zip(&b))
        .filter_map(|(&inside, (a, b))| match (a, b) {
            (Some(a), Some(b)) if inside => Some((a.lit - b.lit).abs()),
            _ => None,
        })
        .collect();
    assert!(
        diffs.len() > 100,
        "{scene}: only {} penumbra pixels",
        diffs.len()
    );
    let over = diffs.iter().filter(|&&d| d > 0.1).count() as f32 / diffs.len() as f32;
    let mean = diffs.iter().sum::<f32>() / diffs.len() as f32;
    (over, mean, diffs.len())
}

/// The CPU twin of the accelerated shadow rays draws the naive penumbra: at most 2% of its
/// pixels off by more than 0.1 (before the fix, when soft shadow rays stopped where they left
/// the scene's bound, 23% of the jagged repro's, with a mean difference of 0.06).
#[test]
fn accelerated_soft_shadows_keep_the_naive_penumbra() {
    for scene in [JAGGED, BLACK_SPOT] {
        let (over, mean, pixels) = penumbra_difference(scene, 160, 120);
        eprintln!("{scene}: {pixels} penumbra pixels, {over:.4} over 0.1, mean {mean:.4}");
        assert!(over <= 0.02, "{scene}: {over:.4} of the penumbra over 0.1");
        assert!(mean <= 0.015, "{scene}: mean penumbra difference {mean:.4}");
    }
}

/// The shaders keep it too: on the pixels the CPU twin finds in the naive penumbra, the
/// accelerated WGSL and GLSL images match the naive ones (before the fix, 12% of them were off
/// by more than 0.1 on the jagged repro).
#[test]
fn the_accelerated_shaders_keep_the_naive_penumbra() {
    let Some(gpu) = common::gpu("the GPU shadow comparison") else {
        return;
    };
    let (w, h) = (320, 240);
    for scene in [JAGGED, BLACK_SPOT] {
        let naive = program(scene, Accel::naive());
        let fast = program(scene, Accel::default());
        let inside = penumbra(&shadow_terms(&naive, light_shadow(&naive), w, h));
        let req = Request {
            width: w,
            height: h,
            camera: naive.cameras[naive.screenshot_camera].1,
            time: 0.0,
            view: View::Shaded,
        };
        for path in [ShaderPath::Wgsl, ShaderPath::Glsl450] {
            let render = |p: &Program| gpu.prepare(p, path).unwrap().render(&req).unwrap();
            let (a, b) = (render(&naive), render(&fast));
            let pixels: Vec<usize> = (0..inside.len()).filter(|&i| inside[i]).collect();
            let off = pixels
                .iter()
                .filter(|&&i| {
                    let (a, b) = (&a.rgba[i * 4..i * 4 + 3], &b.rgba[i * 4..i * 4 + 3]);
                    a.iter().zip(b).any(|(&x, &y)| x.abs_diff(y) > 25)
                })
                .count();
            let over = off as f32 / pixels.len() as f32;
            eprintln!(
                "{scene} {path:?}: {} penumbra pixels, {over:.4} over 0.1",
                pixels.len()
            );
            assert!(
                over <= 0.02,
                "{scene} {path:?}: {over:.4} of the penumbra off by > 0.1"
            );
        }
    }
}

/// Light reaches a surface that faces it with nothing in the way: on the repro's lit side of
/// the nose and body, the improved soft shadow is at least 0.7 of the lecture's (it fell to
/// 0.09 at the black spot while the nose's field was too small away from it).
#[test]
fn the_improved_soft_shadow_puts_no_dark_spot_on_lit_surfaces() {
    let p = program(BLACK_SPOT, Accel::default());
    let Shadow::Soft { k, .. } = light_shadow(&p) else {
        panic!("the repro has a soft shadow");
    };
    let (w, h) = (160, 120);
    let hard = shadow_terms(&p, Shadow::Hard, w, h);
    let plain = shadow_terms(&p, Shadow::Soft { k, improved: false }, w, h);
    let improved = shadow_terms(&p, Shadow::Soft { k, improved: true }, w, h);
    let mut worst = (f32::INFINITY, 0);
    for (i, ((hard, plain), improved)) in hard.iter().zip(&plain).zip(&improved).enumerate() {
        if let (Some(hard), Some(plain), Some(improved)) = (hard, plain, improved)
            && hard.lit == 1.0
            && hard.facing > 0.5
        {
            let ratio = improved.lit / plain.lit.max(1e-6);
            if ratio < worst.0 {
                worst = (ratio, i);
            }
        }
    }
    let (ratio, i) = worst;
    eprintln!(
        "worst improved/lecture ratio {ratio:.3} at ({}, {})",
        i % w as usize,
        i / w as usize
    );
    assert!(
        ratio >= 0.7,
        "improved soft shadow {ratio:.3} of the lecture's at pixel {i}"
    );
}

/// The dark spot's case at its plainest: a shadow ray that leaves a sphere along its normal
/// sees the field grow exactly as fast as it travels (each sample twice the last), where the
/// improved variant's closest approach falls behind the previous sample. Nothing is in the
/// way, so every mode lets all the light through.
#[test]
fn a_ray_leaving_a_sphere_head_on_is_fully_lit() {
    let p = program_from(
        "Scene(root: Sphere(radius: 1), lights: [Point(position: (0, 10, 0), shadow: Hard)])",
        Accel::default(),
    );
    let r = Renderer::new(&p, 0.0);
    let ro = Vec3::Y * (1.0 + p.march_constants().shadow_bias);
    let soft = |k, improved| Shadow::Soft { k, improved };
    for mode in [
        Shadow::Hard,
        soft(12.0, false),
        soft(12.0, true),
        soft(64.0, true),
    ] {
        let (lit, _) = r.shadow(mode, ro, Vec3::Y, 9.0);
        assert_eq!(lit, 1.0, "{mode:?}");
    }
}

/// The improved soft shadow keeps its closest approach between the samples it came from. A
/// cheap box's field is flat beside a face and then grows exactly as fast as the ray travels
/// past the edge (each sample twice the last), which put the closest approach behind the
/// previous sample at distance 0: a ray passing half a unit from the box was fully dark.
#[test]
fn a_ray_passing_a_cheap_box_edge_is_lit() {
    let p = program_from(
        "Scene(root: CheapBox(half_size: 1), lights: [Point(position: (10, 1.5, 0), shadow: Hard)])",
        Accel::naive(),
    );
    let r = Renderer::new(&p, 0.0);
    let ro = Vec3::new(-0.5, 1.5, 0.0);
    for improved in [false, true] {
        let (lit, _) = r.shadow(Shadow::Soft { k: 8.0, improved }, ro, Vec3::X, 10.5);
        assert_eq!(lit, 1.0, "improved {improved}");
    }
}

/// A ray passing beside the scene's bound still picks up its penumbra: the soft shadow of a
/// ray that grazes a sphere is the same with and without the shadow-ray accelerations.
#[test]
fn a_ray_passing_beside_the_bound_keeps_its_penumbra() {
    let scene = "Scene(root: Union([Sphere(radius: 1), Plane(offset: -1)]), \
                 lights: [Point(position: (0, 0, 10), shadow: Soft(k: 8))])";
    let fast = program_from(scene, Accel::default());
    let naive = program_from(scene, Accel::naive());
    let (r_fast, r_naive) = (Renderer::new(&fast, 0.0), Renderer::new(&naive, 0.0));
    // From below the sphere's side, towards a light straight ahead: the ray runs parallel to
    // the sphere 0.05 away from it at its closest, and leaves the bound (x < 1) at once.
    let ro = Vec3::new(1.05, 0.0, -5.0);
    for improved in [false, true] {
        let mode = Shadow::Soft { k: 8.0, improved };
        let (a, _) = r_naive.shadow(mode, ro, Vec3::Z, 15.0);
        let (b, _) = r_fast.shadow(mode, ro, Vec3::Z, 15.0);
        assert!(a < 0.2, "the naive ray sees the penumbra: {a}");
        assert!(
            (a - b).abs() < 1e-4,
            "improved {improved}: naive {a}, accelerated {b}"
        );
    }
}

/// The floor exit stops soft shadow rays once no later sample can darken them, and so
/// changes no shadow term: both soft kinds give every pixel of the tick's shadowed tasks and
/// the repros exactly the light of the ray that marches on, in fewer steps.
#[test]
fn the_floor_exit_changes_no_shadow_term_and_saves_steps() {
    for scene in ["scenes/task5.ron", "scenes/task6.ron", JAGGED, BLACK_SPOT] {
        let with = program(scene, Accel::default());
        assert!(with.floor.is_some(), "{scene} has no floor");
        let mut without = with.clone();
        without.floor = None;
        let Shadow::Soft { k, .. } = light_shadow(&with) else {
            panic!("{scene} casts no soft shadow");
        };
        for improved in [false, true] {
            let mode = Shadow::Soft { k, improved };
            let (a, b) = (
                shadow_terms(&with, mode, 96, 54),
                shadow_terms(&without, mode, 96, 54),
            );
            let (mut fewer, mut all) = (0, 0);
            for (i, (a, b)) in a.iter().zip(&b).enumerate() {
                let (Some(a), Some(b)) = (a, b) else { continue };
                assert_eq!(a.lit, b.lit, "{scene}, {mode:?}: pixel {i}");
                assert!(
                    a.steps <= b.steps,
                    "{scene}, {mode:?}: pixel {i} took more steps"
                );
                (fewer, all) = (fewer + a.steps, all + b.steps);
            }
            eprintln!("{scene}, {mode:?}: {fewer} of {all} steps");
            assert!(fewer < all, "{scene}, {mode:?}: the exit saved no step");
        }
    }
}

/// `box_floor` and `plane_floor` are at most the least excess (or plane value) over distance
/// at any point of the rest of the ray, sampled densely, for random rays and boxes.
#[test]
fn the_floors_are_the_least_over_the_rest_of_the_ray() {
    use sdfc_render::cpu::{box_floor, plane_floor};
    let mut seed = 0x2545_f491_u64;
    let mut next = || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 33) as f32 / (1u64 << 31) as f32) * 2.0 - 1.0
    };
    for _ in 0..2000 {
        let ro = Vec3::new(next(), next(), next()) * 8.0;
        let rd = Vec3::new(next(), next(), next()).normalize_or(Vec3::Y);
        let (c, h) = (
            Vec3::new(next(), next(), next()) * 3.0,
            Vec3::new(next(), next(), next()).abs() * 3.0 + 0.1,
        );
        let (t, end) = (0.01 + next().abs() * 5.0, 6.0 + next().abs() * 30.0);
        let n = Vec3::new(next(), next(), next()).normalize_or(Vec3::Y);
        let d = next() * 4.0;
        let f = box_floor(ro, rd, t, end, c - h, c + h);
        let g = plane_floor(1e30, ro, rd, t, end, n, d);
        for i in 0..=400 {
            let s = t + (end - t) * i as f32 / 400.0;
            let p = ro + rd * s;
            let excess = ((c - h) - p).max(p - (c + h)).max_element();
            assert!(
                f <= excess / s + 1e-5,
                "box {c} ± {h}, ray {ro} + t {rd}, t' {s}: floor {f} above {}",
                excess / s
            );
            assert!(
                g <= (n.dot(p) - d) / s + 1e-5,
                "plane {n}, {d}, ray {ro} + t {rd}, t' {s}"
            );
        }
    }
}
