//! Invariant 7: away from a warped shape its corrected field stays within a small factor of
//! the true distance and grows smoothly, so smooth CSG, distance bands and soft shadows read
//! honest values (the old guard box dropped to the box distance beside the shape and drew
//! its outline as a crease: ../shared/repros/guard_box_crease.ron).

use glam::Vec3;
use sdfc_ir::eval::Frame;

fn frame_of(root: &str) -> sdfc_ir::Program {
    let src = format!("Scene(root: {root})");
    let loaded = sdfc_scene::from_bytes("t.ron", src.as_bytes()).unwrap();
    sdfc_ir::compile(&loaded).unwrap()
}

/// The true distance from `x` to the zero set of `f`, sampled: the sign changes of `f` on a
/// grid of `n`³ points over `lo..hi`, located by linear interpolation along grid edges.
fn surface(f: &Frame, lo: Vec3, hi: Vec3, n: usize) -> Vec<Vec3> {
    let at = |i: usize, j: usize, k: usize| {
        lo + (hi - lo) * Vec3::new(i as f32, j as f32, k as f32) / (n - 1) as f32
    };
    let values: Vec<f32> = (0..n * n * n)
        .map(|x| f.distance(at(x % n, x / n % n, x / n / n)))
        .collect();
    let mut out = vec![];
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let a = values[i + n * (j + n * k)];
                for (di, dj, dk) in [(1, 0, 0), (0, 1, 0), (0, 0, 1)] {
                    let (ii, jj, kk) = (i + di, j + dj, k + dk);
                    if ii < n && jj < n && kk < n {
                        let b = values[ii + n * (jj + n * kk)];
                        if (a < 0.0) != (b < 0.0) {
                            out.push(at(i, j, k).lerp(at(ii, jj, kk), a / (a - b)));
                        }
                    }
                }
            }
        }
    }
    out
}

/// Walks outward from `start` along `dir` for 2 units. At every step the field must be a
/// valid bound (at most the sampled true distance, up to the grid's error) and within
/// `factor` of it.
fn check(root: &str, start: Vec3, dir: Vec3, factor: f32) {
    let p = frame_of(root);
    let f = Frame::new(&p, 0.0);
    let b = sdfc_ir::bounds::Bounds::new(&p.graph, &p.pool).of(p.root);
    let (lo, hi) = (Vec3::from(b.lo) - 0.1, Vec3::from(b.hi) + 0.1);
    const N: usize = 96;
    let cell = ((hi - lo) / (N - 1) as f32).length();
    let points = surface(&f, lo, hi, N);
    for i in 2..=100 {
        let x = start + dir * (i as f32 * 0.02);
        let truth = points
            .iter()
            .map(|s| (*s - x).length())
            .fold(f32::INFINITY, f32::min);
        let d = f.distance(x);
        assert!(
            d <= truth + cell,
            "{root}: at {x} the field {d} is above the true distance {truth}"
        );
        assert!(
            d >= (truth - cell) / factor,
            "{root}: at {x} the field {d} is below the true distance {truth} / {factor}"
        );
    }
}

#[test]
fn a_tapered_cutter_reads_its_distance_beside_it() {
    // The countersink of the crease repro: on the slab's top face (the cutter's u = 0, where
    // its radius is 0.3) walking outward across where the old guard box ended.
    check(
        "Taper(axis: Y, base: 1, rate: -4, child: Cylinder(radius: 0.3, half_height: 0.1))",
        Vec3::new(0.3, 0.0, 0.0),
        Vec3::X,
        2.0,
    );
}

#[test]
fn a_twisted_box_reads_its_distance_around_it() {
    // Outward from the middle of a face, and past a vertical edge's sweep.
    let twisted = "Twist(axis: Y, rate: 90, child: Box(half_size: 1))";
    check(twisted, Vec3::new(1.0, 0.0, 0.0), Vec3::X, 3.0);
    check(
        twisted,
        Vec3::new(2f32.sqrt(), 0.0, 0.0),
        Vec3::new(1.0, 0.3, 0.0).normalize(),
        3.0,
    );
}

#[test]
fn a_bent_bar_reads_its_distance_above_it() {
    check(
        "Bend(rate: 20, child: Box(half_size: (2, 0.3, 0.3)))",
        Vec3::new(0.0, 0.3, 0.0),
        Vec3::Y,
        3.0,
    );
}

#[test]
fn an_animated_twist_costs_nothing_while_it_is_still() {
    // Appendix C's twist is sin(time) * 22.5 degrees per unit squared: at time 0 it is the
    // identity, and its correction must divide by nothing (a worst case over all time would
    // divide by about 14 at every frame).
    let path = format!(
        "{}/../../scenes/appendix/twisted_torus.ron",
        env!("CARGO_MANIFEST_DIR")
    );
    let p = sdfc_ir::compile(&sdfc_scene::load(&path).unwrap()).unwrap();
    let still = Frame::new(&p, 0.0);
    for x in [
        Vec3::new(4.5, 0.0, 0.0),
        Vec3::new(0.0, 2.0, 0.0),
        Vec3::new(1.0, 1.0, 3.5),
    ] {
        let torus = (glam::Vec2::new(x.x, x.z).length() - 3.0).hypot(x.y) - 1.0;
        let d = still.distance(x);
        assert!(
            (d - torus).abs() < 1e-4,
            "at {x}: {d}, the torus is {torus}"
        );
    }
}
