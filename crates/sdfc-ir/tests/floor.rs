//! Floors: the box each scene's field never comes nearer than, which soft shadow rays read
//! to stop once no later sample can darken them. Where a scene has one, its field at every
//! point outside is at least the box's excess there; operators that may pull the field
//! nearer than the distance give none.

use glam::Vec3;
use sdfc_ir::Program;
use sdfc_ir::eval::Frame;

mod support;

/// How far the field at `p` is at least, by the floor box `lo..hi`: its largest side's excess.
fn excess(p: Vec3, lo: [f32; 3], hi: [f32; 3]) -> f32 {
    (0..3)
        .map(|i| (lo[i] - p[i]).max(p[i] - hi[i]))
        .fold(f32::NEG_INFINITY, f32::max)
}

/// The field is at least the floor's excess at points out to 40 units, at three times, or
/// at least the least of the root planes' values (which the shadow rays take as they are).
fn holds(p: &Program, what: &str) {
    let Some(f) = p.floor else { return };
    const N: usize = 15;
    for time in [0.0, 0.7, 2.1] {
        let frame = Frame::new(p, time);
        for scale in [4.0, 12.0, 40.0] {
            for i in 0..N * N * N {
                let q = Vec3::new((i % N) as f32, (i / N % N) as f32, (i / N / N) as f32)
                    / (N - 1) as f32
                    * 2.0
                    - 1.0;
                let q = q * scale + Vec3::new(0.13, 0.07, -0.11);
                let e = excess(q, f.lo, f.hi);
                if e > 0.0 {
                    let e = p
                        .planes
                        .iter()
                        .fold(e, |e, &(n, d)| e.min(Vec3::from(n).dot(q) - d));
                    let d = frame.distance(q);
                    assert!(
                        d >= e - 1e-4 * (1.0 + e.abs()),
                        "{what} at {q} (t {time}): field {d} below the floor's {e}"
                    );
                }
            }
        }
    }
}

/// `root`'s floor is `expected` (`lo`, `hi`, to 1e-4), or none; and the field keeps it.
fn check(root: &str, expected: Option<([f32; 3], [f32; 3])>) {
    let p = support::root(root, true);
    let got = p.floor.map(|b| (b.lo, b.hi));
    let close = |a: [f32; 3], b: [f32; 3]| {
        (0..3).all(|i| a[i] == b[i] || (a[i] - b[i]).abs() <= 1e-4 * (1.0 + b[i].abs()))
    };
    match (got, expected) {
        (Some((lo, hi)), Some((elo, ehi))) => assert!(
            close(lo, elo) && close(hi, ehi),
            "{root}: floor {lo:?}..{hi:?}, expected {elo:?}..{ehi:?}"
        ),
        (None, None) => {}
        _ => panic!("{root}: floor {got:?}, expected {expected:?}"),
    }
    holds(&p, root);
}

const INF: f32 = f32::INFINITY;

#[test]
fn exact_shapes_and_what_keeps_them_exact_have_floors() {
    for (root, floor) in [
        ("Sphere(radius: 1)", ([-1.0; 3], [1.0; 3])),
        (
            "Torus(major: 3, minor: 1, axis: Z)",
            ([-4.0, -4.0, -1.0], [4.0, 4.0, 1.0]),
        ),
        (
            "Translate(by: (2, 0, 0), child: Box(half_size: 1))",
            ([1.0, -1.0, -1.0], [3.0, 1.0, 1.0]),
        ),
        (
            "Scale(by: 2, child: Sphere(radius: 1))",
            ([-2.0; 3], [2.0; 3]),
        ),
        (
            "Union([Sphere(radius: 1), Translate(by: (0, 3, 0), child: Sphere(radius: 1))])",
            ([-1.0, -1.0, -1.0], [1.0, 4.0, 1.0]),
        ),
        // The smooth minimum dips k / 4 at most.
        (
            "SmoothUnion(k: 1, children: [Sphere(radius: 1), Translate(by: (2, 0, 0), child: Sphere(radius: 1))])",
            ([-1.25, -1.25, -1.25], [3.25, 1.25, 1.25]),
        ),
        // Three children fold twice: each fold may dip k / 4 below the running value.
        (
            "SmoothUnion(k: 1, children: [Sphere(radius: 1), Translate(by: (0, 0.001, 0), child: Sphere(radius: 1)), Translate(by: (0, 0.002, 0), child: Sphere(radius: 1))])",
            ([-1.5, -1.5, -1.5], [1.5, 1.502, 1.5]),
        ),
        // The maximum is at least both: the boxes' overlap.
        (
            "Intersection([Sphere(radius: 2), Box(half_size: (1, 1, 5))])",
            ([-1.0, -1.0, -2.0], [1.0, 1.0, 2.0]),
        ),
        (
            "Difference([Box(half_size: 1), Sphere(radius: 1.2)])",
            ([-1.0; 3], [1.0; 3]),
        ),
        (
            "Round(radius: 0.5, child: Box(half_size: 1))",
            ([-1.5; 3], [1.5; 3]),
        ),
        (
            "Onion(thickness: 0.1, child: Sphere(radius: 1))",
            ([-1.1; 3], [1.1; 3]),
        ),
        // Task 6's rings: every cell's copy, unbounded across the repetition.
        (
            "Repeat(period: (8, 0, 8), child: Torus(major: 3, minor: 0.5, axis: Y))",
            ([-INF, -0.5, -INF], [INF, 0.5, INF]),
        ),
        (
            "Mirror(axes: [X], child: Translate(by: (3, 0, 0), child: Sphere(radius: 1)))",
            ([-4.0, -1.0, -1.0], [4.0, 1.0, 1.0]),
        ),
        // The tick's cheap box is its own excess.
        ("CheapBox(half_size: 1)", ([-1.0; 3], [1.0; 3])),
    ] {
        check(root, Some(floor));
    }
}

#[test]
fn turns_moving_shapes_and_corrected_warps_keep_a_floor() {
    for root in [
        "Rotate(axis: (1, 1, 0), degrees: 30, child: Box(half_size: (2, 1, 0.5)))",
        "Rotate(axis: (0, 1, 0), degrees: \"time * 40\", child: Translate(by: (2, 0, 0), child: Box(half_size: 1)))",
        "Translate(by: (\"sin(time) * 3\", 0, 0), child: Sphere(radius: 1))",
        "Twist(axis: Y, rate: 90, child: Box(half_size: (1, 2, 1)))",
        "Taper(axis: Y, rate: 0.2, child: Box(half_size: 1))",
        "Bend(rate: 0.3, child: Box(half_size: (2, 0.5, 0.5)))",
        "RepeatPolar(axis: Y, count: 6, child: Translate(by: (3, 0, 0), child: Sphere(radius: 0.5)))",
        "MirrorPlane(normal: (1, 1, 0), offset: 1, child: Sphere(radius: 1))",
        "RepeatLimited(period: (3, 0, 0), count: (4, 1, 1), child: Sphere(radius: 1))",
        "SmoothIntersection(k: 0.5, children: [Sphere(radius: 2), Box(half_size: 1.5)])",
        "SmoothUnion(k: 1, kind: Cubic, children: [Sphere(radius: 1), Translate(by: (0.01, 0, 0), child: Sphere(radius: 1)), Translate(by: (0.02, 0, 0), child: Sphere(radius: 1)), Translate(by: (0.03, 0, 0), child: Sphere(radius: 1))])",
        "SmoothUnion(k: 1, kind: Exp, children: [Sphere(radius: 1), Translate(by: (0.01, 0, 0), child: Sphere(radius: 1)), Translate(by: (0.02, 0, 0), child: Sphere(radius: 1))])",
        "Extrude(half_height: 1, child: Circle(radius: 2))",
        "Extrude(half_height: 0.5, child: Difference([Rect(half_size: (2, 1)), Circle(radius: 0.5)]))",
        "Extrude(half_height: 0.5, child: Rotate(axis: (0, 0, 1), degrees: 30, child: Rect(half_size: (2, 1))))",
        "Revolve(offset: 2, child: Circle(radius: 0.5))",
        "Revolve(offset: 0.5, child: Translate(by: (0.5, 1, 0), child: RoundRect(half_size: (1, 2), radius: 0.2)))",
        "Elongate(by: (1, 0, 0), child: Sphere(radius: 1))",
        "Elongate(by: (1, 0.5, 0), child: Translate(by: (0.5, 0, 0), child: Torus(major: 1, minor: 0.3)))",
    ] {
        let p = support::root(root, true);
        assert!(p.floor.is_some(), "{root}: no floor");
        holds(&p, root);
    }
}

#[test]
fn fields_that_may_come_nearer_than_the_distance_have_none() {
    for root in [
        // Bounds below the distance.
        "Ellipsoid(radii: (1, 2, 3))",
        "Scale(by: (2, 1, 1), child: Sphere(radius: 1))",
        "Displace(amount: \"0.2 * sin(4 * x)\", child: Sphere(radius: 1))",
        "Gyroid(scale: 2, thickness: 0.2)",
        // One part without a floor takes the union's.
        "Union([Sphere(radius: 1), Ellipsoid(radii: (1, 2, 3))])",
        // A turn does not keep the cheap box's excess.
        "Rotate(axis: (0, 0, 1), degrees: 45, child: CheapBox(half_size: 1))",
    ] {
        check(root, None);
    }
}

#[test]
fn every_scene_in_scenes_keeps_its_floor() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes");
    let mut stack = vec![std::path::PathBuf::from(root)];
    let (mut seen, mut floors) = (0, vec![]);
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "ron") {
                // Of the benchmark scenes, one flat union and one baked grid are enough.
                let name = path.to_string_lossy().into_owned();
                if name.contains("/bench/")
                    && !name.ends_with("spheres_100.ron")
                    && !name.ends_with("crowd_400.ron")
                {
                    continue;
                }
                let loaded = sdfc_scene::load(&name).unwrap();
                let p = sdfc_ir::compile(&loaded).unwrap();
                holds(&p, &name);
                seen += 1;
                if p.floor.is_some() {
                    floors.push(name.rsplit('/').next().unwrap_or_default().to_string());
                }
            }
        }
    }
    assert!(seen > 20, "only {seen} scenes");
    // The tick's shadowed tasks have floors, and so do most scenes.
    for t in ["task5.ron", "task6.ron"] {
        assert!(
            floors.iter().any(|f| f == t),
            "{t} has no floor: {floors:?}"
        );
    }
    assert!(
        floors.len() * 3 >= seen * 2,
        "only {floors:?} of {seen} have floors"
    );
}
