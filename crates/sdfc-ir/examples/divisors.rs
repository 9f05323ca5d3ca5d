//! How tight the warp corrections are: for every corrected warp of the given scenes (at the
//! given times), the smallest safe divisor — the largest ratio of the raw warped field to the
//! densely sampled true distance of its surface — against the divisor sdfc's correction
//! applies at the same points (raw / corrected). `cargo run --release -p sdfc-ir --example
//! divisors -- FILE[@TIME]...` prints one Markdown table row per warp (docs/performance.md).

use glam::Vec3;
use sdfc_ir::eval::Frame;
use sdfc_ir::node::{Node, box_centre_half};

const GRID: usize = 72;

fn main() {
    println!(
        "| scene | time | warp | smallest safe divisor | sdfc's divisor near the surface: mean / max | max / smallest safe | true distance / field: mean / max | true distance / raw warped field: max |"
    );
    println!("| --- | ---: | --- | ---: | ---: | ---: | ---: | ---: |");
    for arg in std::env::args().skip(1) {
        let (file, time) = match arg.split_once('@') {
            Some((f, t)) => (f.to_string(), t.parse::<f32>().expect("a time")),
            None => (arg.clone(), 0.0),
        };
        let loaded = sdfc_scene::load(&file).unwrap_or_else(|e| panic!("{file}: {e:?}"));
        let program = sdfc_ir::compile(&loaded).unwrap_or_else(|e| panic!("{file}: {e:?}"));
        let frame = Frame::new(&program, time);
        for i in 0..program.graph.len() {
            let n = sdfc_ir::node::N(i as u32);
            let Node::Corrected { lo, hi, child, .. } = *program.graph.node(n) else {
                continue;
            };
            let (c, h) = box_centre_half(lo, hi);
            let (c, h) = (Vec3::from(c), Vec3::from(h) * 1.1 + Vec3::splat(0.05));
            let at = |i: usize, j: usize, k: usize| {
                c - h + 2.0 * h * Vec3::new(i as f32, j as f32, k as f32) / (GRID - 1) as f32
            };
            // The raw warped field on a grid; its surface where neighbours change sign.
            let raw: Vec<f32> = (0..GRID * GRID * GRID)
                .map(|x| frame.distance_of(child, at(x % GRID, x / GRID % GRID, x / GRID / GRID)))
                .collect();
            let idx = |i: usize, j: usize, k: usize| i + GRID * (j + GRID * k);
            let mut surface = vec![];
            for k in 0..GRID {
                for j in 0..GRID {
                    for i in 0..GRID {
                        let a = raw[idx(i, j, k)];
                        for (di, dj, dk) in [(1, 0, 0), (0, 1, 0), (0, 0, 1)] {
                            let (ii, jj, kk) = (i + di, j + dj, k + dk);
                            if ii >= GRID || jj >= GRID || kk >= GRID {
                                continue;
                            }
                            let b = raw[idx(ii, jj, kk)];
                            if (a < 0.0) != (b < 0.0) {
                                let t = a / (a - b);
                                surface.push(at(i, j, k).lerp(at(ii, jj, kk), t));
                            }
                        }
                    }
                }
            }
            // Query points outside the shape, near it (true distance 0.02 .. 0.5).
            let (mut safe, mut sum, mut max, mut count) = (0.0f32, 0.0f32, 0.0f32, 0);
            let (mut under, mut under_max, mut raw_max) = (0.0f32, 0.0f32, 0.0f32);
            let mut seed = 12345u32;
            let mut rnd = || {
                seed ^= seed << 13;
                seed ^= seed >> 17;
                seed ^= seed << 5;
                seed as f32 / u32::MAX as f32
            };
            let mut tries = 0;
            while count < 3000 && tries < 300_000 {
                tries += 1;
                let p = c - h + 2.0 * h * Vec3::new(rnd(), rnd(), rnd());
                let d = frame.distance_of(child, p);
                if d <= 0.0 {
                    continue;
                }
                let truth = surface
                    .iter()
                    .map(|s| (*s - p).length_squared())
                    .fold(f32::INFINITY, f32::min)
                    .sqrt();
                if !(0.02..0.5).contains(&truth) {
                    continue;
                }
                safe = safe.max(d / truth);
                let field = frame.distance_of(n, p);
                let applied = d / field;
                under += truth / field;
                under_max = under_max.max(truth / field);
                raw_max = raw_max.max(truth / d);
                sum += applied;
                max = max.max(applied);
                count += 1;
            }
            let name = program.graph.node(child).name();
            println!(
                "| {} | {time} | {name} | {safe:.2} | {:.2} / {max:.2} | {:.2} | {:.2} / {under_max:.2} | {raw_max:.2} |",
                file.rsplit('/').next().unwrap_or(&file),
                sum / count.max(1) as f32,
                max / safe,
                under / count.max(1) as f32,
            );
        }
    }
}
