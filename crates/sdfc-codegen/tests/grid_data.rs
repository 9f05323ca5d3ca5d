//! The baked grids' storage-buffer words (`sdfc_codegen::grid_data`) read back the way the
//! prelude's `grid_nearest` reads them give the CPU evaluator's field and material: the
//! layout, the records' rigid maps and folded scales, and the material codes are right.

use glam::Vec3;
use sdfc_codegen::grid::HEADER;
use sdfc_ir::eval::{Frame, sd_box};
use sdfc_ir::{Accel, Program};

/// A fixed-seed generator of numbers in 0..1.
fn lcg(seed: u64) -> impl FnMut() -> f32 {
    let mut state = seed;
    move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((state >> 11) as f64 / (1u64 << 53) as f64) as f32
    }
}

/// `n` instances of every kind a record holds: balls, boxes turned about two axes, scaled
/// (twice, around a turn) and painted ones, plus a ground plane beside them.
fn instances(n: usize) -> Program {
    let mut rnd = lcg(n as u64);
    let mut children = vec!["Plane(normal: (0, 1, 0), offset: -9)".to_string()];
    for i in 0..n {
        let mut at = || (rnd() - 0.5) * 12.0;
        let (x, y, z) = (at(), at(), at());
        let r = 0.3 + 0.4 * rnd();
        let shape = match i % 4 {
            0 => format!("Sphere(radius: {r:.3})"),
            1 => format!(
                "Rotate(euler: ({:.1}, {:.1}, 0), child: Box(half_size: ({r:.3}, 0.2, 0.4)))",
                rnd() * 90.0,
                rnd() * 90.0
            ),
            2 => format!(
                "Material(name: \"red\", child: Scale(by: 0.7, child: Rotate(axis: (1, 1, 0), \
                 degrees: 40, child: Scale(by: {:.2}, child: Box(half_size: {r:.3})))))",
                0.5 + rnd()
            ),
            _ => format!("Material(name: \"green\", child: Sphere(radius: {r:.3}))"),
        };
        children.push(format!(
            "Translate(by: ({x:.3}, {y:.3}, {z:.3}), child: {shape})"
        ));
    }
    let src = format!(
        "Scene(name: \"instances\", root: Union([{}]), lights: [], materials: {{\"red\": \
         (color: (1, 0, 0)), \"green\": (color: (0, 1, 0))}})",
        children.join(", ")
    );
    let loaded = sdfc_scene::from_bytes("instances.ron", src.as_bytes()).expect("it loads");
    sdfc_ir::compile_with(&loaded, Accel::default()).expect("it lowers")
}

/// The prelude's `grid_nearest` over `words` for the grid at word `g` (its header read from
/// the words, as the shaders' constants hold it), in Rust: the field and the nearest
/// instance's material code. `spheres`: the grid's records have the all-sphere form.
fn nearest(words: &[u32], g: usize, spheres: bool, p: Vec3) -> (f32, u32) {
    let f = |i: usize| f32::from_bits(words[i]);
    let lo = Vec3::new(f(g), f(g + 1), f(g + 2));
    let cell = f(g + 3);
    let res = [words[g + 4], words[g + 5], words[g + 6]].map(|r| r as usize);
    let hi = lo + Vec3::new(res[0] as f32, res[1] as f32, res[2] as f32) * cell;
    let q = p.clamp(lo, hi);
    let c = [0, 1, 2].map(|a| (((q[a] - lo[a]) / cell).floor().max(0.0) as usize).min(res[a] - 1));
    let k = g + HEADER + c[0] + res[0] * (c[1] + res[1] * c[2]);
    let items = g + HEADER + res[0] * res[1] * res[2] + 1;
    let records = g + words[g + 7] as usize;
    let (mut best, mut code) = (f32::INFINITY, 0);
    for i in words[k] as usize..words[k + 1] as usize {
        let item = words[items + i] as usize;
        let (d, last) = if spheres {
            let r = records + 5 * item;
            let c = Vec3::new(f(r), f(r + 1), f(r + 2));
            ((q - c).length() - f(r + 3), r + 4)
        } else {
            let r = records + 17 * item;
            let v = |j: usize| Vec3::new(f(r + j), f(r + j + 1), f(r + j + 2));
            let local = Vec3::new(
                v(0).dot(q) + f(r + 3),
                v(4).dot(q) + f(r + 7),
                v(8).dot(q) + f(r + 11),
            );
            (sd_box(local, v(12)) - f(r + 15), r + 16)
        };
        if d < best {
            (best, code) = (d, words[last]);
        }
    }
    let e = (p - q).length();
    let d = if e > 0.0 {
        (best * best + e * e).sqrt()
    } else {
        best
    };
    (d, code)
}

#[test]
fn the_words_read_back_as_the_cpu_grid() {
    let program = instances(400);
    assert_eq!(program.grids.len(), 1, "one grid over the union");
    let words = sdfc_codegen::grid_data(&program);
    let frame = Frame::new(&program, 0.0);
    let plane = |p: Vec3| p.y + 9.0;
    let mut rnd = lcg(3);
    let (mut codes, mut checked) = (std::collections::BTreeMap::new(), 0);
    for _ in 0..20_000 {
        // Inside the instances' cube, around it and far out.
        let p = (Vec3::new(rnd(), rnd(), rnd()) - 0.5) * 20.0 * (1.0 + 4.0 * rnd().powi(4));
        let (d, code) = nearest(&words, 0, false, p);
        let cpu = frame.sample(p);
        // The plane is beside the grid: the union is the nearer of the two.
        let want = cpu.d;
        let got = d.min(plane(p));
        assert!(
            (got - want).abs() <= 1e-4 * (1.0 + want.abs()),
            "at {p}: words {got}, CPU {want}"
        );
        if d < plane(p) - 1e-3 {
            // Material codes: 0 unpainted (the union's "default"), else the material plus 1.
            let m = program
                .materials
                .iter()
                .position(|m| Vec3::from(m.color) == cpu.surface.albedo)
                .expect("a material of the scene");
            let expected = if program.materials[m].name == "default" {
                0
            } else {
                m as u32 + 1
            };
            assert_eq!(code, expected, "at {p}");
            *codes.entry(code).or_insert(0) += 1;
            checked += 1;
        }
    }
    assert!(
        checked > 10_000,
        "{checked} points nearer an instance than the plane"
    );
    assert!(
        codes.len() == 3 && codes.values().all(|&c| c > 100),
        "every material seen: {codes:?}"
    );
}

#[test]
fn an_all_sphere_grid_has_the_short_records() {
    let src = (0..120)
        .map(|i| {
            format!(
                "Translate(by: ({}, {}, 0), child: Sphere(radius: 0.3))",
                i % 11,
                i / 11
            )
        })
        .collect::<Vec<_>>()
        .join(", ");
    let src = format!("Scene(root: Union([{src}]))");
    let loaded = sdfc_scene::from_bytes("balls.ron", src.as_bytes()).expect("it loads");
    let program = sdfc_ir::compile_with(&loaded, Accel::default()).expect("it lowers");
    let words = sdfc_codegen::grid_data(&program);
    let (_, grid) = &program.grids[0];
    assert_eq!(sdfc_codegen::grid::kinds(grid), 0);
    let records = words[7] as usize;
    assert_eq!(words.len() - records, 5 * 120, "five words a ball");
    let frame = Frame::new(&program, 0.0);
    let mut rnd = lcg(5);
    for _ in 0..5000 {
        let p = Vec3::new(rnd() * 14.0 - 2.0, rnd() * 14.0 - 2.0, rnd() * 4.0 - 2.0);
        let (d, code) = nearest(&words, 0, true, p);
        let want = frame.distance(p);
        assert!(
            (d - want).abs() <= 1e-4 * (1.0 + want.abs()),
            "at {p}: {d} vs {want}"
        );
        assert_eq!(code, 0, "unpainted");
    }
}
