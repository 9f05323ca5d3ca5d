//! The preset cameras keep the whole finite part of every scene in view: each corner of its
//! bounding box projects inside a 4:3 frame (the tasks' 640x480), as docs/language.md says.

use glam::Vec3;

fn scenes(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            scenes(&path, out);
        } else if path.extension().is_some_and(|e| e == "ron") {
            out.push(path);
        }
    }
}

/// Where world point `x` lands on the screen of `cam`: (x, y) in units of half the height.
fn project(cam: &sdfc_ir::Camera, x: Vec3) -> (f32, f32) {
    let eye = Vec3::from(cam.position);
    let fwd = (Vec3::from(cam.target) - eye).normalize();
    let mut right = fwd.cross(Vec3::Y);
    if right.length() < 1e-4 {
        right = fwd.cross(Vec3::new(0.0, 0.0, fwd.y.signum()));
    }
    let right = right.normalize();
    let up = right.cross(fwd);
    let d = x - eye;
    let depth = d.dot(fwd);
    assert!(depth > 0.0, "a corner is behind the camera");
    let k = 1.0 / (depth * (0.5 * cam.fov_y).tan());
    (d.dot(right) * k, d.dot(up) * k)
}

/// Asserts that every corner of `focus` lands inside a 4:3 frame of `cam`.
fn assert_framed(what: &str, cam: &sdfc_ir::Camera, focus: &sdfc_ir::bounds::Aabb) {
    for corner in 0..8 {
        let x = Vec3::from(std::array::from_fn::<f32, 3, _>(|i| {
            if corner >> i & 1 == 1 {
                focus.hi[i]
            } else {
                focus.lo[i]
            }
        }));
        let (sx, sy) = project(cam, x);
        assert!(
            sx.abs() <= 4.0 / 3.0 && sy.abs() <= 1.0,
            "{what}: the corner {x} is out of the frame ({sx}, {sy})"
        );
    }
}

#[test]
fn every_preset_frames_every_scene() {
    let mut files = vec![];
    scenes(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes"),
        &mut files,
    );
    files.sort();
    assert!(files.len() >= 10, "{files:?}");
    for file in files {
        let path = file.to_string_lossy().to_string();
        let loaded = sdfc_scene::load(&path).unwrap_or_else(|e| panic!("{path}: {e:?}"));
        let p = sdfc_ir::compile(&loaded).unwrap_or_else(|e| panic!("{path}: {e:?}"));
        let focus = sdfc_ir::focus_bound(&p.graph, &p.pool, p.root);
        for name in ["front", "top", "angled"] {
            // A scene may replace a preset with its own camera; only sdfc's are checked.
            if loaded.source.contains(&format!("\"{name}\":")) {
                continue;
            }
            let cam = p.camera(name).unwrap();
            assert_framed(&format!("{path}: the `{name}` preset"), &cam, &focus);
        }
    }
}

fn focus_of(src: &str) -> sdfc_ir::bounds::Aabb {
    let loaded = sdfc_scene::from_bytes("t.ron", src.as_bytes()).unwrap();
    let p = sdfc_ir::compile(&loaded).unwrap();
    sdfc_ir::focus_bound(&p.graph, &p.pool, p.root)
}

#[test]
fn a_spinning_cube_is_bounded_where_it_spins() {
    // ../shared/repros/animated_rotate_bound.ron: a unit cube at x = 5 turning about its own
    // vertical axis sweeps a cylinder of radius sqrt(2) there, not a box around the origin.
    let b = focus_of(
        "Scene(root: Translate(by: (5, 0, 0), child: Rotate(axis: (0, 1, 0), degrees: \"time * 90\", child: Box(half_size: 1))))",
    );
    let r = 2f32.sqrt() + 1e-4;
    assert!(b.lo[0] >= 5.0 - r && b.hi[0] <= 5.0 + r, "{b:?}");
    assert!(b.lo[1] >= -1.0 - 1e-4 && b.hi[1] <= 1.0 + 1e-4, "{b:?}");
    assert!(b.lo[2] >= -r && b.hi[2] <= r, "{b:?}");
}

#[test]
fn the_table_with_a_vase_is_framed_by_every_preset() {
    // ../shared/repros/preset_crops_scene.ron: at 0.85x the documented distance the angled
    // preset cut off the front table leg.
    let src = r#"Scene(
        defs: { "leg": Translate(by: (1.8, 0.7, 0.8), child: Cylinder(radius: 0.1, half_height: 0.7)) },
        root: Union([
            Translate(by: (0, 1.5, 0), child: Box(half_size: (2, 0.1, 1))),
            Mirror(axes: [X, Z], child: Ref("leg")),
            Translate(by: (0.6, 2.2, 0), child: Capsule(radius: 0.3, half_height: 0.3)),
        ]),
    )"#;
    let loaded = sdfc_scene::from_bytes("table.ron", src.as_bytes()).unwrap();
    let p = sdfc_ir::compile(&loaded).unwrap();
    let focus = sdfc_ir::focus_bound(&p.graph, &p.pool, p.root);
    let (centre, half) = focus.centre_half();
    let documented = Vec3::from(half).length() / 22.5f32.to_radians().sin() * 1.05;
    for name in ["front", "top", "angled"] {
        let cam = p.camera(name).unwrap();
        let dist = (Vec3::from(cam.position) - Vec3::from(centre)).length();
        assert!(
            (dist - documented).abs() < 1e-3 * documented,
            "{name}: {dist} vs {documented}"
        );
        assert_framed(name, &cam, &focus);
    }
}
