//! The GPU images (WGSL and GLSL 4.50, on lavapipe in CI) agree with the CPU renderer, and the
//! tick's visual requirements hold on the rendered pictures.

mod common;

use glam::{Vec2, Vec3};
use sdfc_ir::{Camera, Program};
use sdfc_render::compare::compare;
use sdfc_render::gpu::{Gpu, ShaderPath};
use sdfc_render::{Image, Request, View, cpu};

use common::{ROOT, program, scenes};

/// A picture of `p` from its screenshot camera, at the time every comparison here uses.
fn request(p: &Program, width: u32, height: u32, view: View) -> Request {
    common::request(p, width, height, 0.4, view)
}

#[test]
fn gpu_and_cpu_renders_agree_for_every_scene_view_and_shader() {
    let Some(gpu) = common::gpu("the GPU comparison") else {
        return;
    };
    for scene in scenes() {
        agrees(&gpu, &scene, &program(&scene));
    }
}

/// `p`'s pictures and mean steps, shaded and in the step view, through WGSL and GLSL 4.50,
/// against the CPU renderer's.
fn agrees(gpu: &Gpu, name: &str, p: &Program) {
    for view in [View::Shaded, View::Steps] {
        let req = request(p, 96, 72, view);
        let reference = cpu::render(p, &req);
        for path in [ShaderPath::Wgsl, ShaderPath::Glsl450] {
            let img = gpu.prepare(p, path).unwrap().render(&req).unwrap();
            let d = compare(&img.rgba, &reference.rgba);
            assert!(d.within_tolerance(), "{name} {view:?} {path:?}: {d:?}");
            let dm = (img.stats.mean - reference.stats.mean).abs() / reference.stats.mean.max(1.0);
            assert!(
                dm < 0.02,
                "{name} {view:?} {path:?}: mean steps {} vs {}",
                img.stats.mean,
                reference.stats.mean
            );
        }
    }
}

/// Scenes with a baked grid (on by default for a union of 100 spheres, or of 400 instances
/// with boxes among them): the
/// shaders walk it through the storage buffer, the CPU renderer through the IR, and the
/// pictures and step counts agree.
#[test]
fn grid_scenes_render_alike_on_gpu_and_cpu() {
    let Some(gpu) = common::gpu("the GPU comparison of grid scenes") else {
        return;
    };
    for (name, p) in [
        ("spheres_100", program("scenes/bench/spheres_100.ron")),
        ("crowd", common::crowd()),
    ] {
        assert_eq!(p.grids.len(), 1, "{name} gets no grid");
        agrees(&gpu, name, &p);
    }
}

#[test]
fn odd_sizes_read_back_row_by_row() {
    let Some(gpu) = common::gpu("the GPU comparison") else {
        return;
    };
    let p = program("scenes/task1.ron");
    let req = request(&p, 641, 481, View::Shaded);
    let img = gpu
        .prepare(&p, ShaderPath::Wgsl)
        .unwrap()
        .render(&req)
        .unwrap();
    assert_eq!(img.rgba.len(), 641 * 481 * 4);
    // Spot-check whole rows against the CPU renderer: a row-padding bug would shear them.
    let r = cpu::Renderer::new(&p, req.time);
    for y in [0u32, 120, 240, 360, 480] {
        for x in (0..641u32).step_by(37) {
            let (c, _, _) = r.shade_pixel(Vec2::new(x as f32 + 0.5, y as f32 + 0.5), &req);
            let i = ((y * 641 + x) * 4) as usize;
            for ch in 0..3 {
                let cpu = (c[ch].clamp(0.0, 1.0) * 255.0 + 0.5) as i32;
                assert!(
                    (img.rgba[i + ch] as i32 - cpu).abs() <= 26,
                    "pixel {x},{y}: {:?} vs {c:?}",
                    &img.rgba[i..i + 4]
                );
            }
        }
    }
}

/// A camera at `position` looking at `target` with a vertical field of view of `fov_degrees`.
fn look(position: [f32; 3], target: [f32; 3], fov_degrees: f32) -> Camera {
    Camera {
        position,
        target,
        fov_y: fov_degrees.to_radians(),
    }
}

/// The WGSL shader's shaded `width` x `height` picture of `p` from `camera` at time 0.
fn shaded(gpu: &Gpu, p: &Program, camera: Camera, width: u32, height: u32) -> Image {
    let req = Request {
        width,
        height,
        camera,
        time: 0.0,
        view: View::Shaded,
    };
    gpu.prepare(p, ShaderPath::Wgsl)
        .unwrap()
        .render(&req)
        .unwrap()
}

/// The analytic ray-box test for the unit cube.
fn hits_unit_cube(ro: Vec3, rd: Vec3) -> bool {
    let inv = rd.recip();
    let t0 = (Vec3::splat(-1.0) - ro) * inv;
    let t1 = (Vec3::splat(1.0) - ro) * inv;
    let near = t0.min(t1).max_element();
    let far = t0.max(t1).min_element();
    // A margin keeps pixels whose ray only grazes an edge out of the test.
    far > near.max(0.0) + 0.02
}

/// The pixels (x, y and ray direction) of a 160x120 picture from `camera` whose rays pass
/// well inside the unit cube.
fn cube_pixels(camera: &sdfc_ir::Camera) -> Vec<(usize, usize, Vec3)> {
    let eye = Vec3::from(camera.position);
    let mut out = vec![];
    for y in 0..120 {
        for x in 0..160 {
            let rd = sdfc_render::camera::ray(
                Vec2::new(x as f32 + 0.5, y as f32 + 0.5),
                Vec2::new(160.0, 120.0),
                eye,
                Vec3::from(camera.target),
                camera.fov_y,
            );
            if hits_unit_cube(eye, rd) {
                out.push((x, y, rd));
            }
        }
    }
    out
}

#[test]
fn task1_cube_is_complete_at_oblique_views() {
    let Some(gpu) = common::gpu("the GPU comparison") else {
        return;
    };
    let p = program("scenes/task1.ron");
    let prepared = gpu.prepare(&p, ShaderPath::Wgsl).unwrap();
    for eye in [
        [4.0, 0.3, 0.2],
        [3.0, 2.5, -3.0],
        [0.1, 5.0, 0.2],
        [-2.5, -2.0, 3.5],
    ] {
        let camera = look(eye, [0.0; 3], 45.0);
        let req = Request {
            width: 160,
            height: 120,
            camera,
            time: 0.0,
            view: View::Steps,
        };
        let steps = prepared.step_counts(&req).unwrap();
        let cube = cube_pixels(&camera);
        let inside = cube.len();
        // A ray that ran out of steps never reached the cube.
        let missed = cube
            .iter()
            .filter(|&&(x, y, _)| steps[y * 160 + x] >= p.settings.max_steps as f32)
            .count();
        assert!(
            inside > 500,
            "{eye:?}: the cube covers only {inside} pixels"
        );
        assert_eq!(
            missed, 0,
            "{eye:?}: {missed} of {inside} cube pixels ran out of steps"
        );
        // And the shaded image has no background-coloured pixel inside the cube.
        let img = prepared
            .render(&Request {
                view: View::Shaded,
                ..req
            })
            .unwrap();
        let r = cpu::Renderer::new(&p, 0.0);
        for (x, y, rd) in cube {
            let sky = r.background(rd);
            let i = (y * 160 + x) * 4;
            let px = Vec3::new(
                img.rgba[i] as f32,
                img.rgba[i + 1] as f32,
                img.rgba[i + 2] as f32,
            ) / 255.0;
            assert!(
                (px - sky).length() > 0.02,
                "{eye:?}: pixel {x},{y} shows the sky through the cube"
            );
        }
    }
}

/// Pixels of `img` whose colour is close to `target`.
fn count_near(img: &[u8], target: Vec3, tol: f32) -> usize {
    img.chunks_exact(4)
        .filter(|p| {
            (Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32) / 255.0 - target).length() < tol
        })
        .count()
}

#[test]
fn task3_plane_shows_bands_and_black_lines() {
    let Some(gpu) = common::gpu("the GPU comparison") else {
        return;
    };
    let p = program("scenes/task3.ron");
    // Look straight down on the plane from above, away from the objects' tops.
    let camera = look([0.0, 30.0, 0.1], [0.0, -1.0, 0.0], 50.0);
    let img = gpu
        .prepare(&p, ShaderPath::Wgsl)
        .unwrap()
        .render(&Request {
            width: 200,
            height: 200,
            camera,
            time: 0.0,
            view: View::Shaded,
        })
        .unwrap();
    let n = 200 * 200;
    // Lit by a light from above, the bands' two ends show as green- and blue-dominated pixels.
    let (mut green, mut blue) = (0, 0);
    for px in img.rgba.chunks_exact(4) {
        let (r, g, b) = (px[0] as i32, px[1] as i32, px[2] as i32);
        if g > b + 60 && g > r + 60 {
            green += 1;
        }
        if b > g + 60 && b > r + 60 {
            blue += 1;
        }
    }
    assert!(
        green > n / 20 && blue > n / 20,
        "green {green}, blue {blue} of {n}"
    );
    let black = count_near(&img.rgba, Vec3::ZERO, 0.05);
    assert!(black > n / 100, "only {black} black line pixels");
}

#[test]
fn task5_shadow_is_soft() {
    let Some(gpu) = common::gpu("the GPU comparison") else {
        return;
    };
    // The same scene with soft, hard, no shadows, and no light, seen from above the ground.
    let src = std::fs::read_to_string(format!("{ROOT}scenes/task5.ron")).unwrap();
    let variant = |shadow: &str, intensity: f32| {
        let text = src.replace(
            "Point(position: (6, 12, 8), shadow: Soft(k: 8))",
            &format!("Point(position: (6, 12, 8), intensity: {intensity}, shadow: {shadow})"),
        );
        assert_ne!(
            text, src,
            "task5.ron no longer has the light this test rewrites"
        );
        let loaded = sdfc_scene::from_bytes("task5.ron", text.as_bytes()).unwrap();
        let p = sdfc_ir::compile(&loaded).unwrap();
        let camera = look([-2.0, 14.0, -6.0], [-3.0, -1.0, -6.0], 60.0);
        let req = Request {
            width: 160,
            height: 160,
            camera,
            time: 0.0,
            view: View::Shaded,
        };
        gpu.prepare(&p, ShaderPath::Wgsl)
            .unwrap()
            .render(&req)
            .unwrap()
            .rgba
    };
    let (soft, hard, lit, dark) = (
        variant("Soft(k: 8)", 1.0),
        variant("Hard", 1.0),
        variant("None", 1.0),
        variant("None", 0.0),
    );
    // Per pixel, how much light gets through: (shadowed - ambient) / (lit - ambient).
    let factors = |img: &[u8]| -> Vec<f32> {
        (0..img.len() / 4)
            .filter_map(|i| {
                let lum = |v: &[u8]| v[i * 4..i * 4 + 3].iter().map(|&c| c as f32).sum::<f32>();
                let span = lum(&lit) - lum(&dark);
                (span > 60.0).then(|| (lum(img) - lum(&dark)) / span)
            })
            .collect()
    };
    let penumbra = |f: &[f32]| f.iter().filter(|&&x| x > 0.15 && x < 0.85).count();
    let umbra = |f: &[f32]| f.iter().filter(|&&x| x < 0.1).count();
    let (fs, fh) = (factors(&soft), factors(&hard));
    assert!(
        umbra(&fh) > 100,
        "the hard shadow is missing: {} shadowed pixels",
        umbra(&fh)
    );
    assert!(
        penumbra(&fs) > 4 * penumbra(&fh).max(10),
        "soft penumbra {} vs hard {}",
        penumbra(&fs),
        penumbra(&fh)
    );
}

#[test]
fn task6_rings_repeat_to_the_horizon() {
    let Some(gpu) = common::gpu("the GPU comparison") else {
        return;
    };
    let p = program("scenes/task6.ron");
    let camera = look([0.0, 6.0, 0.0], [60.0, 3.0, 40.0], 50.0);
    let (w, h) = (240u32, 120u32);
    let img = shaded(&gpu, &p, camera, w, h);
    let r = cpu::Renderer::new(&p, 0.0);
    // Rows whose rays dip just below the horizon still hit rings: marching reaches the far
    // field.
    let mut far_rows = 0;
    for y in 0..h {
        let ray_at = |x: u32| {
            sdfc_render::camera::ray(
                Vec2::new(x as f32 + 0.5, y as f32 + 0.5),
                Vec2::new(w as f32, h as f32),
                Vec3::from(camera.position),
                Vec3::from(camera.target),
                camera.fov_y,
            )
        };
        let dip = -ray_at(w / 2).y;
        let ring: Vec<bool> = (0..w)
            .map(|x| {
                let i = ((y * w + x) * 4) as usize;
                let px = Vec3::new(
                    img.rgba[i] as f32,
                    img.rgba[i + 1] as f32,
                    img.rgba[i + 2] as f32,
                ) / 255.0;
                (px - r.background(ray_at(x))).length() > 0.05
            })
            .collect();
        let hits = ring.iter().filter(|&&b| b).count();
        let changes = ring.windows(2).filter(|p| p[0] != p[1]).count();
        if dip > 0.02 && dip < 0.1 {
            assert!(
                hits > w as usize * 9 / 10,
                "row {y}: only {hits} of {w} pixels hit rings near the horizon"
            );
            far_rows += 1;
        }
        let _ = changes;
    }
    assert!(
        far_rows >= 3,
        "too few rows just below the horizon: {far_rows}"
    );
    // Seen from high above, rings and the gaps between them alternate across the whole image.
    let top = look([0.0, 40.0, 0.01], [0.0, 0.0, 0.0], 60.0);
    let img = shaded(&gpu, &p, top, 200, 200);
    for y in [50u32, 100, 150] {
        let ring: Vec<bool> = (0..200u32)
            .map(|x| {
                let rd = sdfc_render::camera::ray(
                    Vec2::new(x as f32 + 0.5, y as f32 + 0.5),
                    Vec2::new(200.0, 200.0),
                    Vec3::from(top.position),
                    Vec3::from(top.target),
                    top.fov_y,
                );
                let i = ((y * 200 + x) * 4) as usize;
                let px = Vec3::new(
                    img.rgba[i] as f32,
                    img.rgba[i + 1] as f32,
                    img.rgba[i + 2] as f32,
                ) / 255.0;
                (px - r.background(rd)).length() > 0.05
            })
            .collect();
        let changes = ring.windows(2).filter(|p| p[0] != p[1]).count();
        assert!(
            changes >= 10,
            "row {y}: {changes} ring/gap changes; the field does not repeat"
        );
    }
}
