//! The runtime prelude and its CPU twin agree item by item: each prelude function with a
//! pure-math twin in Rust is run on a table of sample inputs on the GPU (a small WGSL compute
//! shader around the item's text) and on the CPU, and the results must be equal within a
//! float tolerance. Image comparisons (gpu_vs_cpu.rs) catch drift only where it shows in a
//! picture; this catches it at the formula, with the inputs that tell.
//!
//! Adding a prelude item? Add its row to `twins()` below, or its name with the reason to
//! `NOT_TWINNED`; `every_prelude_item_is_twinned_or_excused` fails until you do.

mod common;
mod finish_twins;

use std::f32::consts::{FRAC_1_SQRT_2, FRAC_PI_2, FRAC_PI_4, PI};
use std::sync::OnceLock;

use glam::{Vec2, Vec3};
use sdfc_codegen::prelude::{self, Item};
use sdfc_codegen::print::Lang;
use sdfc_ir::Shadow;
use sdfc_ir::eval::{self, Surface};
use sdfc_ir::lipschitz::{Stretch, corrected};
use sdfc_render::{camera, cpu};

/// Prelude items with no row here, and why: only a struct, a hook that returns nothing, or
/// an item that calls the generated scene may be listed (`may_go_untwinned`). Each is still
/// covered where noted.
const NOT_TWINNED: &[(&str, &str)] = &[
    (
        "Sample",
        "a struct, no formula (every sample_* row reads all its fields)",
    ),
    (
        "FOOTPRINT_X",
        "a private global the shading sets (checker_filtered's and the bands' callers read it)",
    ),
    (
        "FOOTPRINT_Y",
        "a private global the shading sets (checker_filtered's and the bands' callers read it)",
    ),
    (
        "count_shadow_step",
        "the step-statistics hook, called by shadow_ray (gpu_vs_cpu.rs step counts)",
    ),
    (
        "grid_word",
        "reads the baked grids' storage buffer (gpu_vs_cpu.rs's grid scenes; sdfc-codegen's \
         tests/grid_data.rs twins the walk over the words)",
    ),
    (
        "grid_instance",
        "reads the baked grids' storage buffer (gpu_vs_cpu.rs's grid scenes; grid_data.rs)",
    ),
    (
        "grid_nearest",
        "reads the baked grids' storage buffer (gpu_vs_cpu.rs's grid scenes; grid_data.rs)",
    ),
    (
        "grid_distance",
        "reads the baked grids' storage buffer (gpu_vs_cpu.rs's grid scenes; grid_data.rs)",
    ),
];

/// What the constants the prelude reads are set to in the test shader (and passed to the
/// CPU twins that take them as arguments).
const MAX_DISTANCE: f32 = 100.0;
const HIT_EPSILON: f32 = 1e-3;

/// How far the GPU may be from the CPU: `|gpu - cpu| <= abs + rel * |cpu|`.
#[derive(Debug, Clone, Copy)]
struct Tol {
    abs: f32,
    rel: f32,
}

/// Plain arithmetic, sqrt and division: WGSL allows a few ULP for division and sqrt.
const FLOAT: Tol = Tol {
    abs: 1e-5,
    rel: 1e-4,
};
/// sin, cos, tan and pow: Vulkan allows about 2^-11 absolute for sin and cos (in [-pi, pi];
/// nothing is promised beyond, so angles stay below 100), and pow is exp2(y * log2(x)) with a
/// relative error that grows with y.
const TRANSCENDENTAL: Tol = Tol {
    abs: 5e-4,
    rel: 1e-3,
};

/// One prelude item checked against its CPU twin.
struct Twin {
    /// The prelude item (its dependencies are pulled in the way codegen does).
    item: &'static str,
    /// A WGSL expression of type mat2x4<f32> (eight numbers) calling the item on the case's
    /// inputs: `f(k)` is input k as f32, `i(k)` its bits as i32, `v2(k)`/`v3(k)` the vectors
    /// from input k on, `smp(k)` a Sample from inputs k..k + 8; `o1`..`o4` widen a scalar or
    /// vector result and `os` a Sample.
    gpu: &'static str,
    /// The CPU twin on the same inputs; its length is how many components are compared.
    cpu: fn(&[f32]) -> Vec<f32>,
    /// The sample inputs, all of one length. All finite and normal: WGSL lets implementations
    /// assume no NaN or infinity, and GPUs may flush subnormals to zero.
    cases: Vec<Vec<f32>>,
    tol: Tol,
}

fn v2(a: &[f32], k: usize) -> Vec2 {
    Vec2::new(a[k], a[k + 1])
}

fn v3(a: &[f32], k: usize) -> Vec3 {
    Vec3::new(a[k], a[k + 1], a[k + 2])
}

/// An i32 input, carried bit for bit through the f32 table.
fn int(i: i32) -> f32 {
    f32::from_bits(i as u32)
}

fn bits(x: f32) -> i32 {
    x.to_bits() as i32
}

/// A sample from inputs k..k + 8: distance, albedo, ambient, diffuse, specular, shininess.
fn sample(a: &[f32], k: usize) -> eval::Sample {
    eval::Sample {
        d: a[k],
        surface: Surface {
            albedo: v3(a, k + 1),
            ambient: a[k + 4],
            diffuse: a[k + 5],
            specular: a[k + 6],
            shininess: a[k + 7],
            // Not among the eight numbers: a blend's reflectance shows in the reflective
            // finishing twins' scene (finish_twins/scene.ron) and gpu_vs_cpu's renders.
            reflectance: 0.0,
        },
    }
}

/// A sample's eight numbers in the order the shader's `os` writes them.
fn sample_out(s: eval::Sample) -> Vec<f32> {
    let c = s.surface;
    vec![
        s.d,
        c.albedo.x,
        c.albedo.y,
        c.albedo.z,
        c.ambient,
        c.diffuse,
        c.specular,
        c.shininess,
    ]
}

/// Pairs of samples (16 inputs) at distances da and db: apart either way, tied, both
/// inside, and one inside; each of distinct surfaces.
fn sample_pairs() -> Vec<Vec<f32>> {
    [
        (0.5, 1.0),
        (1.0, 0.5),
        (0.7, 0.7),
        (-0.2, -0.6),
        (-0.3, 0.4),
        (0.3, -0.4),
        (1e4, -2e4),
    ]
    .into_iter()
    .map(|(da, db)| {
        vec![
            da, 0.1, 0.2, 0.3, 0.1, 0.6, 0.3, 8.0, db, 0.9, 0.8, 0.7, 0.2, 0.5, 0.4, 32.0,
        ]
    })
    .collect()
}

/// Sample pairs with a blend radius k and the signs sa, sb of the smooth union,
/// intersection and difference (19 inputs).
fn smooth_cases() -> Vec<Vec<f32>> {
    sample_pairs()
        .into_iter()
        .flat_map(|pair| {
            [0.0, 0.5, 2.0].into_iter().flat_map(move |k| {
                let pair = pair.clone();
                [(1.0, 1.0), (-1.0, -1.0), (-1.0, 1.0)]
                    .map(move |(sa, sb)| [pair.clone(), vec![k, sa, sb]].concat())
            })
        })
        .collect()
}

/// Inputs `(a, b, k)` of a smooth minimum: `k <= 0` (the plain minimum, `b` on ties),
/// either side ahead, tied, inside the blend and at and beyond its edges (1.5 k for the
/// cubic), and far away, where the exponential's naive form would underflow.
fn smooth_min_cases() -> Vec<Vec<f32>> {
    vec![
        vec![1.0, 2.0, 0.0],
        vec![2.0, 1.0, 0.0],
        vec![1.0, 1.0, 0.0],
        vec![1.0, 2.0, -0.5],
        vec![1.0, 1.0, 0.5],
        vec![1.0, 1.2, 0.5],
        vec![1.2, 1.0, 0.5],
        vec![-0.3, 0.1, 0.5],
        vec![1.0, 1.75, 0.5],
        vec![1.75, 1.0, 0.5],
        vec![1.0, 3.0, 0.5],
        vec![-2.0, 5.0, 0.1],
        vec![1e4, 1e4 + 0.5, 1.0],
        vec![50.0, 60.0, 0.2],
    ]
}

/// Inputs `(a, b, r, n)` of an edge operator: `(a, b)` on a grid through both surfaces,
/// inside both, apart either way and along the seam (where the chamfer, each stair and column,
/// the groove, tongue, pipe and engraving are what counts), with one and several steps or
/// columns, odd and even (hg shifts the columns for odd `n`), and a wider `r`.
fn edge_cases() -> Vec<Vec<f32>> {
    let mut out = vec![];
    for (r, n) in [(0.5, 1.0), (0.5, 2.0), (0.8, 3.0), (1.5, 4.0)] {
        for a in [-0.7, -0.2, 0.0, 0.1, 0.25, 0.4, 0.9, 2.0] {
            for b in [-0.5, 0.0, 0.15, 0.3, 0.45, 1.2] {
                out.push(vec![a, b, r, n]);
            }
        }
    }
    out
}

/// A scene of one plane: nothing but planes to march, so no span box.
fn plane_only() -> sdfc_ir::Program {
    let loaded = sdfc_scene::from_bytes(
        "plane.ron",
        b"Scene(root: Plane(normal: (0, 1, 0), offset: -1))",
    )
    .unwrap();
    sdfc_ir::compile(&loaded).unwrap()
}

/// The point/extent cases every box-like primitive is tried on: inside, on a face, an edge
/// and a corner, outside each way, far away, and a degenerate zero extent.
fn box_cases() -> Vec<Vec<f32>> {
    let h = [1.0, 2.0, 0.5];
    let points = [
        [0.0, 0.0, 0.0],
        [0.5, -1.0, 0.25],
        [1.0, 0.0, 0.0],
        [-1.0, 2.0, 0.0],
        [1.0, 2.0, 0.5],
        [-1.0, -2.0, -0.5],
        [2.0, 3.0, 0.0],
        [-3.0, 0.0, 4.0],
        [2.0, -3.0, 1.5],
        [1e4, -2e4, 3e4],
    ];
    let mut out: Vec<Vec<f32>> = points.iter().map(|p| [*p, h].concat()).collect();
    out.push(vec![1.0, 1.0, 1.0, 0.0, 0.0, 0.0]);
    out.push(vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    out
}

/// Points around a y-axis primitive of radius 1 and half-height 2: on the axis, the rim, the
/// caps, beside, above, below and far.
fn axial_points() -> Vec<[f32; 3]> {
    vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 2.0, 0.0],
        [0.0, -2.0, 0.0],
        [1.0, 2.0, 0.0],
        [0.6, 1.0, -0.8],
        [3.0, 0.0, 4.0],
        [0.0, 5.0, 0.0],
        [2.0, -4.0, 2.0],
        [-0.5, 0.5, 0.5],
        [1e4, 1e4, -1e4],
    ]
}

/// Points around a 2D shape of half-extents (1, 2) in the xy plane: the centre, each side,
/// a corner, outside each way, far away, and the same points off the plane (z is ignored).
fn planar_points() -> Vec<[f32; 3]> {
    [
        [0.0, 0.0],
        [1.0, 0.0],
        [0.0, -2.0],
        [1.0, 2.0],
        [0.5, 1.9],
        [-0.9, 0.3],
        [3.0, 0.5],
        [-2.0, -4.0],
        [0.2, 5.0],
        [1e4, -2e4],
    ]
    .into_iter()
    .flat_map(|[x, y]| [[x, y, 0.0], [x, y, -3.5]])
    .collect()
}

fn twins() -> Vec<Twin> {
    let mut all = base_twins();
    all.extend(finish_twins::twins());
    all.extend(finish_twins::filter_twins());
    all
}

fn base_twins() -> Vec<Twin> {
    let rounding: Vec<Vec<f32>> = box_cases()
        .into_iter()
        .flat_map(|c| [0.0, 0.25, 0.5].map(|r| [c.clone(), vec![r]].concat()))
        .collect();
    vec![
        Twin {
            item: "sd_sphere",
            gpu: "o1(sd_sphere(v3(0), f(3)))",
            cpu: |a| vec![eval::sd_sphere(v3(a, 0), a[3])],
            cases: vec![
                vec![0.0, 0.0, 0.0, 1.0],
                vec![1.0, 0.0, 0.0, 1.0],
                vec![3.0, 4.0, 0.0, 1.0],
                vec![-2.0, -2.0, -1.0, 0.5],
                vec![0.0, 0.0, 0.0, 0.0],
                vec![1e4, -1e4, 1e4, 1.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "sd_box",
            gpu: "o1(sd_box(v3(0), v3(3)))",
            cpu: |a| vec![eval::sd_box(v3(a, 0), v3(a, 3))],
            cases: box_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_cheap_box",
            gpu: "o1(sd_cheap_box(v3(0), v3(3)))",
            cpu: |a| vec![eval::sd_cheap_box(v3(a, 0), v3(a, 3))],
            cases: box_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_round_box",
            gpu: "o1(sd_round_box(v3(0), v3(3), f(6)))",
            cpu: |a| vec![eval::sd_round_box(v3(a, 0), v3(a, 3), a[6])],
            cases: rounding,
            tol: FLOAT,
        },
        Twin {
            item: "sd_plane",
            gpu: "o1(sd_plane(v3(0), v3(3), f(6)))",
            cpu: |a| vec![eval::sd_plane(v3(a, 0), v3(a, 3), a[6])],
            cases: vec![
                vec![0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
                vec![1.0, 2.0, 3.0, 0.0, 1.0, 0.0, 2.0],
                vec![1.0, -2.0, 3.0, 0.0, 1.0, 0.0, -2.0],
                vec![1.0, 1.0, 1.0, 0.6, 0.0, -0.8, 0.5],
                vec![-5e3, 2.0, 7e3, 0.6, 0.0, 0.8, -1.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "sd_torus",
            gpu: "o1(sd_torus(v3(0), f(3), f(4)))",
            cpu: |a| vec![eval::sd_torus(v3(a, 0), a[3], a[4])],
            cases: [axial_points(), vec![[2.0, 0.0, 0.0], [0.0, 0.5, 2.0]]]
                .concat()
                .into_iter()
                .map(|p| [p.to_vec(), vec![2.0, 0.5]].concat())
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_cylinder",
            gpu: "o1(sd_cylinder(v3(0), f(3), f(4)))",
            cpu: |a| vec![eval::sd_cylinder(v3(a, 0), a[3], a[4])],
            cases: axial_points()
                .into_iter()
                .map(|p| [p.to_vec(), vec![1.0, 2.0]].concat())
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_capsule",
            gpu: "o1(sd_capsule(v3(0), f(3), f(4)))",
            cpu: |a| vec![eval::sd_capsule(v3(a, 0), a[3], a[4])],
            cases: axial_points()
                .into_iter()
                .flat_map(|p| [2.0, 0.0].map(|h| [p.to_vec(), vec![1.0, h]].concat()))
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_octahedron",
            gpu: "o1(sd_octahedron(v3(0), f(3)))",
            cpu: |a| vec![eval::sd_octahedron(v3(a, 0), a[3])],
            // Inside, over a face, over the edges each of the three branches picks, at a vertex
            // and beyond one, and far away.
            cases: [
                [0.0, 0.0, 0.0],
                [0.5, 0.5, 0.5],
                [1.0, 1.0, 1.0],
                [0.2, 2.0, 1.5],
                [1.5, 0.2, 2.0],
                [2.0, 1.5, 0.2],
                [0.0, 2.0, 0.0],
                [-3.0, 0.1, 0.1],
                [0.3, -0.4, 1.9],
                [1e4, -2e4, 3e4],
            ]
            .into_iter()
            .flat_map(|p| [2.0, 0.5].map(|s| [p.to_vec(), vec![s]].concat()))
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_hex_prism",
            gpu: "o1(sd_hex_prism(v3(0), f(3), f(4)))",
            cpu: |a| vec![eval::sd_hex_prism(v3(a, 0), a[3], a[4])],
            // The axial points plus a corner (2 / sqrt(3) along x), a flat side's middle (on z),
            // beyond a corner and in the folded sixth of the hexagon.
            cases: [
                axial_points(),
                vec![
                    [1.1547005, 0.0, 0.0],
                    [0.0, 1.0, 1.0],
                    [2.0, 3.0, 0.1],
                    [0.7, -0.5, 0.9],
                    [-0.9, 2.5, -0.9],
                ],
            ]
            .concat()
            .into_iter()
            .map(|p| [p.to_vec(), vec![1.0, 2.0]].concat())
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_tri_prism",
            gpu: "o1(sd_tri_prism(v3(0), f(3), f(4)))",
            cpu: |a| vec![eval::sd_tri_prism(v3(a, 0), a[3], a[4])],
            // The axial points plus the corner at +z, a bottom corner, beyond each (the fold
            // and the clamp's ends), the bottom side, a slanted side, inside near each side
            // and near a cap.
            cases: [
                axial_points(),
                vec![
                    [0.0, 0.0, 1.0],
                    [0.0, 0.5, 1.7],
                    [0.8660254, 0.0, -0.5],
                    [1.6, 1.0, -1.2],
                    [-0.3, -2.5, -0.9],
                    [0.0, 0.2, -0.7],
                    [1.2, 0.0, 0.9],
                    [-0.2, 0.3, 0.4],
                    [0.1, 0.0, -0.4],
                    [0.05, -1.95, 0.0],
                ],
            ]
            .concat()
            .into_iter()
            .map(|p| [p.to_vec(), vec![1.0, 2.0]].concat())
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_capped_torus",
            gpu: "o1(sd_capped_torus(v3(0), f(3), f(4), f(5), f(6)))",
            cpu: |a| vec![eval::sd_capped_torus(v3(a, 0), a[3], a[4], a[5], a[6])],
            // On the arc, on its end, beyond each end (the end branch), inside the tube, on
            // the axis, behind the ring; a 60-degree arc and one past 90 degrees (sin 120,
            // cos 120).
            cases: [
                axial_points(),
                vec![
                    [0.0, 0.0, 2.0],
                    [1.732_050_8, 0.0, 1.0],
                    [2.0, 0.3, -0.5],
                    [-1.5, -0.2, 0.4],
                    [0.1, 0.2, 1.9],
                    [0.0, 0.0, -2.0],
                    [-0.3, 0.1, -1.7],
                ],
            ]
            .concat()
            .into_iter()
            .flat_map(|p| {
                [
                    [p.to_vec(), vec![0.866_025_4, 0.5, 2.0, 0.4]].concat(),
                    [p.to_vec(), vec![0.866_025_4, -0.5, 2.0, 0.4]].concat(),
                ]
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_link",
            gpu: "o1(sd_link(v3(0), f(3), f(4), f(5)))",
            cpu: |a| vec![eval::sd_link(v3(a, 0), a[3], a[4], a[5])],
            // On and beside the bars, on the half rings, between the bars (inside the hole),
            // inside the tube, through the plane; bars 2 long and none (a torus).
            cases: [
                axial_points(),
                vec![
                    [1.0, 0.5, 0.0],
                    [1.3, -0.2, 0.2],
                    [0.0, 2.1, 0.0],
                    [0.7, -1.7, -0.1],
                    [0.2, 0.0, 0.0],
                    [-1.0, 1.0, 0.15],
                    [0.0, 0.3, 0.9],
                ],
            ]
            .concat()
            .into_iter()
            .flat_map(|p| {
                [
                    [p.to_vec(), vec![1.0, 1.0, 0.25]].concat(),
                    [p.to_vec(), vec![0.0, 1.0, 0.25]].concat(),
                ]
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_pyramid",
            gpu: "o1(sd_pyramid(v3(0), f(3)))",
            cpu: |a| vec![eval::sd_pyramid(v3(a, 0), a[3])],
            // Below the base (under it, beside it, past a corner), on and just above the base,
            // inside near each kind of face, beyond a slanted face, an edge between two, the
            // apex and above it, with |z| > |x| for the fold; a flat and a tall pyramid.
            cases: [
                axial_points(),
                vec![
                    [0.1, -0.3, 0.2],
                    [0.9, -0.2, 0.1],
                    [-0.8, -0.4, 0.9],
                    [0.2, 0.0, -0.3],
                    [0.1, 0.05, 0.1],
                    [0.3, 0.2, 0.05],
                    [1.0, 0.6, 0.2],
                    [0.7, 0.4, 0.7],
                    [0.0, 0.9, 0.0],
                    [0.1, 1.7, -0.2],
                    [0.2, 0.3, -0.9],
                ],
            ]
            .concat()
            .into_iter()
            .flat_map(|p| {
                [
                    [p.to_vec(), vec![1.0]].concat(),
                    [p.to_vec(), vec![0.3]].concat(),
                ]
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_gyroid",
            gpu: "o1(sd_gyroid(v3(0), f(3), f(4)))",
            cpu: |a| vec![eval::sd_gyroid(v3(a, 0), a[3], a[4])],
            // On the surface (the origin), at g's extremes (±1.5 at the diagonal's
            // pi / 4 multiples), in between; angles w p stay under 100, where sin and cos keep
            // their precision; a cell of 1 and of 2.5.
            cases: [
                [0.0, 0.0, 0.0],
                [0.0, 0.7, 0.0],
                [0.125, 0.125, 0.125],
                [-0.125, -0.125, -0.125],
                [0.3, -0.8, 1.9],
                [2.2, 0.45, -1.3],
                [-3.1, 2.7, 0.05],
                [5.0, -4.0, 6.0],
            ]
            .into_iter()
            .flat_map(|p| {
                [
                    [p.to_vec(), vec![1.0, 0.1]].concat(),
                    [p.to_vec(), vec![2.5, 0.3]].concat(),
                ]
            })
            .collect(),
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "sd_segment",
            gpu: "o1(sd_segment(v3(0), v3(3), v3(6), f(9)))",
            cpu: |a| vec![eval::sd_segment(v3(a, 0), v3(a, 3), v3(a, 6), a[9])],
            // Past either end, beside the middle, on the segment, and ends that coincide.
            cases: [axial_points(), vec![[2.0, -1.0, 0.5], [-3.0, 0.2, 1.0]]]
                .concat()
                .into_iter()
                .flat_map(|p| {
                    [
                        [p.to_vec(), vec![-1.0, 0.5, 0.0, 1.5, -1.0, 0.5, 0.4]].concat(),
                        [p.to_vec(), vec![0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 1.0]].concat(),
                    ]
                })
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_cylinder_between",
            gpu: "o1(sd_cylinder_between(v3(0), v3(3), v3(6), f(9)))",
            cpu: |a| {
                vec![eval::sd_cylinder_between(
                    v3(a, 0),
                    v3(a, 3),
                    v3(a, 6),
                    a[9],
                )]
            },
            // Inside nearer the side or a cap, beyond each cap, beside the side, past a rim.
            cases: [
                axial_points(),
                vec![
                    [0.0, 0.9, 0.0],
                    [0.8, 0.0, 0.0],
                    [3.0, 3.0, 0.0],
                    [-2.0, -2.0, 1.0],
                ],
            ]
            .concat()
            .into_iter()
            .flat_map(|p| {
                [
                    [p.to_vec(), vec![0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 1.0]].concat(),
                    [p.to_vec(), vec![-1.0, -1.0, 0.5, 1.0, 2.0, -0.5, 0.7]].concat(),
                ]
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_capped_cone",
            gpu: "o1(sd_capped_cone(v3(0), f(3), f(4), f(5)))",
            cpu: |a| vec![eval::sd_capped_cone(v3(a, 0), a[3], a[4], a[5])],
            // Both caps (below, above), the slanted side, both rims, inside; widening either way
            // and to a point.
            cases: [
                axial_points(),
                vec![[1.8, -1.2, 0.0], [0.2, 1.5, 0.7], [0.9, 0.1, 0.0]],
            ]
            .concat()
            .into_iter()
            .flat_map(|p| {
                [[1.0, 1.5, 0.5], [1.0, 0.5, 1.5], [2.0, 1.0, 0.0]]
                    .map(|s| [p.to_vec(), s.to_vec()].concat())
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_cone",
            gpu: "o1(sd_cone(v3(0), f(3), f(4), f(5)))",
            cpu: |a| vec![eval::sd_cone(v3(a, 0), a[3], a[4], a[5])],
            // Above the tip, below the base, past the rim, beside the side, inside near the
            // side and near the base; a narrow and a wide cone.
            cases: [
                axial_points(),
                vec![
                    [0.0, 1.0, 0.0],
                    [0.3, -0.5, 0.1],
                    [0.05, -1.9, 0.0],
                    [3.0, -2.5, 0.0],
                ],
            ]
            .concat()
            .into_iter()
            .flat_map(|p| {
                [[0.5, 0.866_025_4, 2.0], [0.939_692_6, 0.342_020_1, 1.0]]
                    .map(|s| [p.to_vec(), s.to_vec()].concat())
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_round_cone",
            gpu: "o1(sd_round_cone(v3(0), f(3), f(4), f(5)))",
            cpu: |a| vec![eval::sd_round_cone(v3(a, 0), a[3], a[4], a[5])],
            // The bottom sphere's side, the top sphere's, the tangent side, inside.
            cases: [
                axial_points(),
                vec![[2.0, 1.0, 0.0], [0.0, -1.5, 0.3], [0.4, 2.9, 0.0]],
            ]
            .concat()
            .into_iter()
            .flat_map(|p| {
                [[1.0, 0.5, 2.0], [0.3, 1.0, 1.5]].map(|s| [p.to_vec(), s.to_vec()].concat())
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_box_frame",
            gpu: "o1(sd_box_frame(v3(0), v3(3), f(6)))",
            cpu: |a| vec![eval::sd_box_frame(v3(a, 0), v3(a, 3), a[6])],
            // Each set of bars nearest, inside a bar, the hollow middle, a corner, far away.
            cases: [
                axial_points(),
                vec![
                    [0.9, 1.9, 0.0],
                    [0.0, 1.9, 2.9],
                    [0.95, 0.0, 2.95],
                    [1.5, 2.5, 3.5],
                ],
            ]
            .concat()
            .into_iter()
            .map(|p| [p.to_vec(), vec![1.0, 2.0, 3.0, 0.2]].concat())
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_ellipsoid",
            gpu: "o1(sd_ellipsoid(v3(0), v3(3)))",
            cpu: |a| vec![eval::sd_ellipsoid(v3(a, 0), v3(a, 3))],
            cases: box_cases()
                .into_iter()
                .filter(|c| c[3] > 0.0)
                .chain([vec![1.0, 0.0, 0.0, 1.0, 1.0, 1.0]])
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "smooth_min",
            gpu: "o2(smooth_min(f(0), f(1), f(2)))",
            cpu: |a| {
                let (d, h) = eval::smooth_union(a[0], a[1], a[2]);
                vec![d, h]
            },
            cases: vec![
                // k <= 0: the plain minimum, b on ties.
                vec![1.0, 2.0, 0.0],
                vec![2.0, 1.0, 0.0],
                vec![1.0, 1.0, 0.0],
                vec![1.0, 2.0, -0.5],
                // Within the blend, at its edges (h = 0 and 1) and beyond.
                vec![1.0, 1.0, 0.5],
                vec![1.0, 1.2, 0.5],
                vec![-0.3, 0.1, 0.5],
                vec![1.0, 1.5, 0.5],
                vec![1.5, 1.0, 0.5],
                vec![1.0, 3.0, 0.5],
                vec![-2.0, 5.0, 0.1],
                vec![1e4, 1e4 + 0.5, 1.0],
                vec![1.0, 2.0, 1e-30],
                vec![1.0, 1.0, 1e-30],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "smooth_min_cubic",
            gpu: "o2(smooth_min_cubic(f(0), f(1), f(2)))",
            cpu: |a| {
                let (d, h) = sdfc_ir::edges::smooth_min_cubic(a[0], a[1], a[2]);
                vec![d, h]
            },
            cases: smooth_min_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "smooth_min_exp",
            gpu: "o2(smooth_min_exp(f(0), f(1), f(2)))",
            cpu: |a| {
                let (d, h) = sdfc_ir::edges::smooth_min_exp(a[0], a[1], a[2]);
                vec![d, h]
            },
            cases: smooth_min_cases(),
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "sample_blend",
            gpu: "os(sample_blend(smp(0), smp(8), v2(16), f(18)))",
            cpu: |a| {
                let s =
                    sdfc_ir::edges::sample_blend(sample(a, 0), sample(a, 8), (a[16], a[17]), a[18]);
                sample_out(s)
            },
            cases: sample_pairs()
                .into_iter()
                .flat_map(|pair| {
                    [(-0.4, 0.0, 1.0), (0.3, 1.0, -1.0), (1.2, 0.25, 1.0)]
                        .map(|(d, h, sa)| [pair.clone(), vec![d, h, sa]].concat())
                })
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "op_xor",
            gpu: "o1(op_xor(f(0), f(1)))",
            cpu: |a| vec![sdfc_ir::edges::op_xor(a[0], a[1])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_union_chamfer",
            gpu: "o1(op_union_chamfer(f(0), f(1), f(2)))",
            cpu: |a| vec![sdfc_ir::edges::op_union_chamfer(a[0], a[1], a[2])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_intersection_chamfer",
            gpu: "o1(op_intersection_chamfer(f(0), f(1), f(2)))",
            cpu: |a| vec![sdfc_ir::edges::op_intersection_chamfer(a[0], a[1], a[2])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_difference_chamfer",
            gpu: "o1(op_difference_chamfer(f(0), f(1), f(2)))",
            cpu: |a| vec![sdfc_ir::edges::op_difference_chamfer(a[0], a[1], a[2])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_union_stairs",
            gpu: "o1(op_union_stairs(f(0), f(1), f(2), f(3)))",
            cpu: |a| vec![sdfc_ir::edges::op_union_stairs(a[0], a[1], a[2], a[3])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_union_columns",
            gpu: "o1(op_union_columns(f(0), f(1), f(2), f(3)))",
            cpu: |a| vec![sdfc_ir::edges::op_union_columns(a[0], a[1], a[2], a[3])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_groove",
            gpu: "o1(op_groove(f(0), f(1), f(2), f(3)))",
            cpu: |a| vec![sdfc_ir::edges::op_groove(a[0], a[1], a[2], a[3])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_tongue",
            gpu: "o1(op_tongue(f(0), f(1), f(2), f(3)))",
            cpu: |a| vec![sdfc_ir::edges::op_tongue(a[0], a[1], a[2], a[3])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_pipe",
            gpu: "o1(op_pipe(f(0), f(1), f(2)))",
            cpu: |a| vec![sdfc_ir::edges::op_pipe(a[0], a[1], a[2])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "op_engrave",
            gpu: "o1(op_engrave(f(0), f(1), f(2)))",
            cpu: |a| vec![sdfc_ir::edges::op_engrave(a[0], a[1], a[2])],
            cases: edge_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "mod_f",
            gpu: "o1(mod_f(f(0), f(1)))",
            cpu: |a| vec![eval::mod_f(a[0], a[1])],
            cases: vec![
                vec![5.5, 2.0],
                vec![-5.5, 2.0],
                vec![4.0, 2.0],
                vec![-4.0, 2.0],
                vec![0.0, 3.0],
                vec![7.0, -3.0],
                vec![-7.0, -3.0],
                vec![0.25, 0.1],
                vec![1e7, 3.0],
                vec![1e9 + 64.0, 7.0],
                vec![-0.0, 2.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "repeat_axis",
            gpu: "o1(repeat_axis(f(0), f(1)))",
            cpu: |a| vec![eval::repeat_axis(a[0], a[1])],
            cases: vec![
                // x / s exactly half-way: round() is round-half-to-even in WGSL and GLSL's
                // roundEven, round_ties_even on the CPU.
                vec![1.0, 2.0],
                vec![3.0, 2.0],
                vec![5.0, 2.0],
                vec![-1.0, 2.0],
                vec![-3.0, 2.0],
                vec![0.0, 2.0],
                vec![0.3, 1.0],
                vec![-2.7, 1.5],
                vec![1e5 + 0.25, 1.0],
                // s <= 0: unchanged.
                vec![3.7, 0.0],
                vec![-3.7, -2.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "repeat_limited_axis",
            gpu: "o1(repeat_limited_axis(f(0), f(1), f(2)))",
            cpu: |a| vec![eval::repeat_limited_axis(a[0], a[1], a[2])],
            cases: vec![
                vec![0.7, 2.0, 1.0],
                vec![1.0, 2.0, 3.0],
                vec![-1.0, 2.0, 3.0],
                vec![3.0, 2.0, 3.0],
                vec![0.0, 2.0, 4.0],
                vec![0.0, 2.0, 2.0],
                vec![2.0, 2.0, 2.0],
                vec![0.4, 1.0, 5.0],
                vec![100.0, 2.0, 3.0],
                vec![-100.0, 2.0, 4.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "repeat_near",
            gpu: "o1(repeat_near(f(0), f(1)))",
            cpu: |a| vec![eval::repeat_near(a[0], a[1])],
            cases: vec![
                vec![0.0, 2.0],
                vec![0.3, 1.0],
                vec![-0.3, 1.0],
                vec![1.0, 2.0],
                vec![-1.0, 2.0],
                vec![1e3, 3e3],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "repeat_limited_near",
            gpu: "o1(repeat_limited_near(f(0), f(1), f(2)))",
            cpu: |a| vec![eval::repeat_limited_near(a[0], a[1], a[2])],
            cases: vec![
                vec![0.0, 2.0, 3.0],
                vec![0.3, 2.0, 3.0],
                vec![-0.3, 2.0, 3.0],
                vec![1.0, 2.0, 3.0],
                vec![-1.0, 2.0, 3.0],
                vec![2.5, 2.0, 3.0],
                vec![0.0, 2.0, 4.0],
                vec![0.0, 2.0, 2.0],
                vec![0.5, 1.0, 1.0],
                vec![100.0, 2.0, 3.0],
                vec![-100.0, 2.0, 4.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "nearer_point",
            gpu: "o3(nearer_point(v3(0), f(3), v3(4), f(7)))",
            cpu: |a| {
                eval::nearer((a[3], v3(a, 0)), (a[7], v3(a, 4)))
                    .1
                    .to_array()
                    .to_vec()
            },
            cases: vec![
                vec![1.0, 2.0, 3.0, 0.5, 4.0, 5.0, 6.0, 0.7],
                vec![1.0, 2.0, 3.0, 0.9, 4.0, 5.0, 6.0, 0.7],
                // Ties keep a.
                vec![1.0, 2.0, 3.0, 0.5, 4.0, 5.0, 6.0, 0.5],
                vec![1.0, 2.0, 3.0, -1.0, 4.0, 5.0, 6.0, -2.0],
                // Not a case: a NaN distance. The GPU (select(b, a, da <= db)) then takes
                // b, the CPU (b if db < da) keeps a; WGSL lets implementations assume no NaN,
                // so the shader's answer is not defined there.
            ],
            tol: FLOAT,
        },
        Twin {
            item: "rotate_2d",
            gpu: "o2(rotate_2d(v2(0), f(2)))",
            cpu: |a| {
                let q = eval::rotate_across(Vec3::new(a[0], a[1], 0.0), 2, a[2]);
                vec![q.x, q.y]
            },
            cases: [0.0, FRAC_PI_4, FRAC_PI_2, PI, -FRAC_PI_4, 2.5, -3.0, 100.0]
                .into_iter()
                .flat_map(|t| [vec![1.0, 0.0, t], vec![0.3, -2.0, t]])
                .collect(),
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "shear_norm",
            gpu: "o2(shear_norm(f(0), f(1), f(2), f(3), f(4), f(5)))",
            cpu: |a| {
                let st = Stretch {
                    d0: a[1],
                    d1: a[2],
                    alpha: a[3],
                    beta: a[4],
                    rho: a[5],
                };
                let (g, dg) = st.at(a[0]);
                vec![g, dg]
            },
            cases: vec![
                // The identity, with nothing growing: G = 1, G' = 0 (big^2 - 4d^2 = 0, the
                // clamped square root).
                vec![0.0, 1.0, 0.0, 0.0, 0.0, 0.0],
                vec![0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
                vec![0.0, 1.0, 0.5, 0.0, 0.0, 0.0],
                // A twist (d = 1, a = rate * rho), a curved twist, a taper and a bend.
                vec![0.0, 1.0, 0.0, 3.0, 0.0, 1.0],
                vec![0.5, 1.0, 0.0, 1.0, 0.4, 2.0],
                vec![0.5, 0.8, 0.2, 0.2, 0.0, 2.0],
                vec![1.0, 1.5, 0.5, 0.0, 0.0, 0.0],
                vec![10.0, 2.0, 0.1, 0.5, 0.1, 3.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "warp_bound",
            gpu: "o1(warp_bound(f(0), f(1), f(2), f(3), f(4), f(5), f(6)))",
            cpu: |a| {
                let st = Stretch {
                    d0: a[2],
                    d1: a[3],
                    alpha: a[4],
                    beta: a[5],
                    rho: a[6],
                };
                vec![corrected(a[0], a[1], &st)]
            },
            // corrected() returns an infinite d unchanged where the shader would divide;
            // the shaders never see one, so it is not a case.
            cases: [0.0, 0.5, -0.5, 3.0, -50.0]
                .into_iter()
                .flat_map(|d| {
                    [
                        vec![d, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0],
                        vec![d, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0],
                        vec![d, 1.5, 1.0, 0.0, 1.0, 0.4, 2.0],
                        vec![d, 1.0, 0.8, 0.2, 0.2, 0.0, 2.0],
                        vec![d, 1.0, 1.5, 0.5, 0.0, 0.0, 0.0],
                    ]
                })
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "elongate_point",
            gpu: "o3(elongate_point(v3(0), v3(3)))",
            cpu: |a| eval::elongate_point(v3(a, 0), v3(a, 3)).to_array().to_vec(),
            // Inside the box, beyond it on one side and the other, on an unelongated axis.
            cases: vec![
                vec![0.5, -0.5, 0.0, 1.0, 1.0, 1.0],
                vec![3.0, -2.0, 0.5, 1.0, 1.5, 0.0],
                vec![-3.0, 2.0, -0.5, 1.0, 0.5, 2.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "elongate_distance",
            gpu: "o1(elongate_distance(f(0), v3(1), v3(4)))",
            cpu: |a| vec![eval::elongate_distance(a[0], v3(a, 1), v3(a, 4))],
            // Inside the box with the child inside and outside its origin, and beyond the box.
            cases: vec![
                vec![-0.5, 0.2, -0.3, 0.1, 1.0, 1.0, 1.0],
                vec![0.5, 0.2, -0.3, 0.1, 1.0, 1.0, 1.0],
                vec![-0.5, 2.0, -0.3, 0.1, 1.0, 1.0, 1.0],
                vec![1.5, -3.0, 2.0, 0.0, 1.0, 0.0, 1.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "mirror_plane",
            gpu: "o3(mirror_plane(v3(0), v3(3), f(6)))",
            cpu: |a| {
                eval::mirror_plane(v3(a, 0), v3(a, 3), a[6])
                    .to_array()
                    .to_vec()
            },
            // Above the plane (kept), below it (reflected), on it.
            cases: vec![
                vec![1.0, 2.0, 0.0, 0.0, 1.0, 0.0, 0.5],
                vec![1.0, -2.0, 3.0, 0.0, 1.0, 0.0, 0.5],
                vec![0.3, 0.4, 0.5, 0.6, 0.0, 0.8, -1.0],
                vec![0.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.5],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "repeat_mirrored_axis",
            gpu: "o1(repeat_mirrored_axis(f(0), f(1)))",
            cpu: |a| vec![eval::repeat_mirrored_axis(a[0], a[1])],
            // The cell at the origin, the mirrored ones on both sides, the next unmirrored
            // one, no repetition.
            cases: vec![
                vec![0.3, 2.0],
                vec![1.5, 2.0],
                vec![-1.5, 2.0],
                vec![4.7, 2.0],
                vec![-7.1, 3.0],
                vec![2.5, 0.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "polar_fold",
            gpu: "o2(polar_fold(v2(0), f(2)))",
            cpu: |a| eval::polar_fold(v2(a, 0), a[2]).to_array().to_vec(),
            // The own sector, either neighbour, the far side, one copy.
            cases: vec![
                vec![2.0, 0.3, 6.0],
                vec![0.5, 2.0, 6.0],
                vec![0.5, -2.0, 6.0],
                vec![-3.0, 0.1, 5.0],
                vec![1.0, 1.0, 1.0],
            ],
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "polar_near",
            gpu: "o2(polar_near(v2(0), f(2)))",
            cpu: |a| eval::polar_near(v2(a, 0), a[2]).to_array().to_vec(),
            cases: vec![
                vec![2.0, 0.3, 6.0],
                vec![2.0, -0.3, 6.0],
                vec![2.0, 0.0, 6.0],
                vec![1.0, 0.9, 3.0],
            ],
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "sample_union",
            gpu: "os(sample_union(smp(0), smp(8)))",
            cpu: |a| sample_out(eval::sample_union(sample(a, 0), sample(a, 8))),
            cases: sample_pairs(),
            tol: FLOAT,
        },
        Twin {
            item: "sample_intersection",
            gpu: "os(sample_intersection(smp(0), smp(8)))",
            cpu: |a| sample_out(eval::sample_intersection(sample(a, 0), sample(a, 8))),
            cases: sample_pairs(),
            tol: FLOAT,
        },
        Twin {
            item: "sample_difference",
            gpu: "os(sample_difference(smp(0), smp(8)))",
            cpu: |a| sample_out(eval::sample_difference(sample(a, 0), sample(a, 8))),
            cases: sample_pairs(),
            tol: FLOAT,
        },
        Twin {
            item: "sample_smooth",
            gpu: "os(sample_smooth(smp(0), smp(8), f(16), f(17), f(18)))",
            cpu: |a| {
                let s = eval::sample_smooth(sample(a, 0), sample(a, 8), a[16], a[17], a[18]);
                sample_out(s)
            },
            cases: smooth_cases(),
            tol: FLOAT,
        },
        Twin {
            item: "with_distance",
            gpu: "os(with_distance(smp(0), f(8)))",
            cpu: |a| sample_out(eval::with_distance(sample(a, 0), a[8])),
            cases: sample_pairs()
                .into_iter()
                .map(|c| c[..9].to_vec())
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "empty_span",
            gpu: "o2(empty_span())",
            cpu: |a| {
                let program = plane_only();
                let (t0, t1) = cpu::Renderer::new(&program, 0.0).span(v3(a, 0), v3(a, 3));
                vec![t0, t1]
            },
            cases: vec![
                vec![0.0, 2.0, 0.0, 0.0, -1.0, 0.0],
                vec![3.0, 1.0, -2.0, 0.6, 0.8, 0.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "distance_bands",
            gpu: "o3(distance_bands(f(0), v3(1), v3(4), f(7), f(8), f(9), v3(10)))",
            cpu: |a| {
                eval::bands(a[0], v3(a, 1), v3(a, 4), a[7], a[8], a[9], v3(a, 10))
                    .to_array()
                    .to_vec()
            },
            cases: [
                0.0,
                0.05,
                0.1,
                0.3,
                0.5,
                0.99,
                1.0,
                -0.2,
                -1.0,
                7.25,
                1e3 + 0.3,
            ]
            .into_iter()
            .map(|d| {
                vec![
                    d, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.5, 1.0, 0.1, 0.0, 0.0, 0.0,
                ]
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "checker",
            gpu: "o3(checker(v3(0), f(3), v3(4), v3(7)))",
            cpu: |a| {
                eval::checker(v3(a, 0), a[3], v3(a, 4), v3(a, 7))
                    .to_array()
                    .to_vec()
            },
            cases: [
                [0.5, 0.5, 0.5],
                [1.0, 0.0, 0.0],
                [1.5, 1.5, 0.0],
                [-0.5, 0.0, 0.0],
                [-0.5, -0.5, 0.0],
                [-1.0, -1.0, -1.0],
                [2.0, 3.0, 4.0],
                [1e4 + 0.5, -3.5, 0.25],
            ]
            .into_iter()
            .flat_map(|p| {
                [1.0, 0.5].map(|s| [p.to_vec(), vec![s, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0]].concat())
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "hash2",
            gpu: "o1(hash2(i(0), i(1)))",
            cpu: |a| vec![cpu::sky::hash2(bits(a[0]), bits(a[1]))],
            cases: [
                (0, 0),
                (1, 0),
                (0, 1),
                (-1, -1),
                (12345, -98765),
                (i32::MAX, i32::MIN),
                (i32::MIN, 7),
            ]
            .into_iter()
            .map(|(x, y)| vec![int(x), int(y)])
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "value_noise",
            gpu: "o1(value_noise(v2(0)))",
            cpu: |a| vec![cpu::sky::value_noise(v2(a, 0))],
            cases: vec![
                vec![0.0, 0.0],
                vec![1.0, 2.0],
                vec![0.5, 0.5],
                vec![-0.5, 0.25],
                vec![-3.0, -7.0],
                vec![17.3, 9.9],
                vec![1e3 + 0.3, -2e3 + 0.7],
                // The largest f32 below 2^31. Beyond it the lattice index leaves i32: the CPU
                // saturates at i32::MAX, the GPU's conversion gives other corners (1e10 and
                // 3e9 disagree on lavapipe); the sky's coordinates stay below about 100.
                vec![2147483520.0, 0.5],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "sky",
            gpu: "o3(sky(v3(0)))",
            cpu: |a| cpu::sky::sky(v3(a, 0)).to_array().to_vec(),
            cases: [
                [0.0, 1.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, -1.0, 0.0],
                [0.6, -0.1, 0.8],
                [0.3, 0.2, -0.9],
                [0.7, 0.5, 0.5],
                [-0.2, 0.05, 0.95],
                [0.999, 1e-3, 0.0],
            ]
            .into_iter()
            .map(|d| Vec3::from(d).normalize().to_array().to_vec())
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "box_span",
            gpu: "o2(box_span(v3(0), v3(3), v3(6), v3(9)))",
            cpu: |a| {
                let (t0, t1) = cpu::box_span(v3(a, 0), v3(a, 3), v3(a, 6), v3(a, 9), MAX_DISTANCE);
                vec![t0, t1]
            },
            cases: [
                // Straight through, from inside, away from it, missing it, along a face,
                // through an edge, with axis-parallel directions inside and outside a slab.
                ([0.0, 0.0, -5.0], [0.0, 0.0, 1.0]),
                ([0.2, 0.3, 0.0], [0.6, 0.0, 0.8]),
                ([0.0, 0.0, -5.0], [0.0, 0.0, -1.0]),
                ([3.0, 0.0, -5.0], [0.0, 0.0, 1.0]),
                ([1.0, 0.0, -5.0], [0.0, 0.0, 1.0]),
                ([-3.0, -3.0, 0.0], [FRAC_1_SQRT_2, FRAC_1_SQRT_2, 0.0]),
                ([-5.0, 0.5, 0.5], [1.0, 0.0, 0.0]),
                ([-5.0, 0.5, 0.5], [0.6, 0.8, 0.0]),
                ([-500.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
            ]
            .into_iter()
            .map(|(ro, rd)| [ro, rd, [-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]].concat())
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "box_floor",
            gpu: "o1(box_floor(v3(0), v3(3), f(6), f(7), v3(8), v3(11)))",
            cpu: |a| {
                vec![cpu::box_floor(
                    v3(a, 0),
                    v3(a, 3),
                    a[6],
                    a[7],
                    v3(a, 8),
                    v3(a, 11),
                )]
            },
            cases: [
                // Leaving the box from inside (early and late on the ray), passing beside it,
                // heading for it from far off, parallel to a face, and an unbounded side.
                ([0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 0.1, 20.0, [1.0, 1.0, 1.0]),
                ([0.0, 0.0, 0.0], [0.0, 1.0, 0.0], 5.0, 20.0, [1.0, 1.0, 1.0]),
                (
                    [3.0, -2.0, 0.0],
                    [0.0, 0.8, 0.6],
                    0.5,
                    15.0,
                    [1.0, 1.0, 1.0],
                ),
                (
                    [10.0, 0.0, 0.0],
                    [-0.6, 0.8, 0.0],
                    0.02,
                    14.0,
                    [4.0, 4.0, 1.0],
                ),
                ([0.0, 3.0, 0.0], [1.0, 0.0, 0.0], 1.0, 30.0, [1.0, 1.0, 1.0]),
                (
                    [2.0, 9.0, -3.0],
                    [0.48, 0.6, 0.64],
                    0.3,
                    40.0,
                    [1e18, 3.5, 1e18],
                ),
            ]
            .into_iter()
            .map(|(ro, rd, t, end, h)| {
                let lo = h.map(|v: f32| -v);
                [
                    ro.to_vec(),
                    rd.to_vec(),
                    vec![t, end],
                    lo.to_vec(),
                    h.to_vec(),
                ]
                .concat()
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "plane_floor",
            gpu: "o1(plane_floor(f(0), v3(1), v3(4), f(7), f(8), v3(9), f(12)))",
            cpu: |a| {
                vec![cpu::plane_floor(
                    a[0],
                    v3(a, 1),
                    v3(a, 4),
                    a[7],
                    a[8],
                    v3(a, 9),
                    a[12],
                )]
            },
            cases: [
                // Rising from the plane, rising from below it, sinking towards it, along
                // it, and a running floor already lower.
                (1e30, [0.0, -1.0, 0.0], [0.0, 0.8, 0.6], 0.05, 20.0),
                (1e30, [0.0, -3.0, 0.0], [0.6, 0.8, 0.0], 0.5, 12.0),
                (1e30, [0.0, 4.0, 0.0], [0.0, -0.6, 0.8], 0.2, 5.0),
                (1e30, [1.0, 2.0, 3.0], [1.0, 0.0, 0.0], 1.0, 9.0),
                (0.01, [0.0, -1.0, 0.0], [0.0, 1.0, 0.0], 0.1, 20.0),
            ]
            .into_iter()
            .map(|(f, ro, rd, t, end)| {
                [
                    vec![f],
                    ro.to_vec(),
                    rd.to_vec(),
                    vec![t, end, 0.0, 1.0, 0.0, -1.0],
                ]
                .concat()
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "plane_hit",
            gpu: "o1(plane_hit(f(0), v3(1), v3(4), v3(7), f(10)))",
            cpu: |a| {
                vec![cpu::plane_hit(
                    a[0],
                    v3(a, 1),
                    v3(a, 4),
                    v3(a, 7),
                    a[10],
                    HIT_EPSILON,
                )]
            },
            cases: [
                // Above, heading down (straight and slanted), away, along; below, on it, and
                // within HIT_EPSILON / 2 of it; a nearer t already found.
                (1e30, [0.0, 2.0, 0.0], [0.0, -1.0, 0.0]),
                (1e30, [0.0, 2.0, 0.0], [0.6, -0.8, 0.0]),
                (1e30, [0.0, 2.0, 0.0], [0.0, 1.0, 0.0]),
                (1e30, [0.0, 2.0, 0.0], [1.0, 0.0, 0.0]),
                (1e30, [0.0, -2.0, 0.0], [0.0, -1.0, 0.0]),
                (1e30, [0.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
                (1e30, [0.0, 2e-4, 0.0], [0.0, -1.0, 0.0]),
                (1.0, [0.0, 2.0, 0.0], [0.0, -1.0, 0.0]),
            ]
            .into_iter()
            .map(|(t, ro, rd)| {
                [vec![t], ro.to_vec(), rd.to_vec(), vec![0.0, 1.0, 0.0, 0.0]].concat()
            })
            .chain([vec![
                1e30, 5.0, 1.0, 1.0, -1.0, 0.0, 0.0, 0.6, 0.0, 0.8, -1.0,
            ]])
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "camera_ray",
            gpu: "o3(camera_ray(v2(0), v2(2), v3(4), v3(7), f(10)))",
            cpu: |a| {
                camera::ray(v2(a, 0), v2(a, 2), v3(a, 4), v3(a, 7), a[10])
                    .to_array()
                    .to_vec()
            },
            cases: [
                // The centre, the corners and an edge of a 4:3 image, from the side, and
                // looking straight down and up (the fallback right axis), at a wide angle.
                ([320.0, 240.0], [0.0, 1.0, 5.0], [0.0, 0.0, 0.0], 0.8),
                ([0.5, 0.5], [0.0, 1.0, 5.0], [0.0, 0.0, 0.0], 0.8),
                ([639.5, 479.5], [0.0, 1.0, 5.0], [0.0, 0.0, 0.0], 0.8),
                ([0.5, 240.0], [-4.0, 2.0, 3.0], [1.0, 0.5, -1.0], 1.2),
                ([100.0, 50.0], [0.0, 5.0, 0.0], [0.0, 0.0, 0.0], 0.8),
                ([100.0, 50.0], [0.0, -5.0, 0.0], [0.0, 0.0, 0.0], 0.8),
                ([10.0, 470.0], [1e3, 1e3, 1e3], [0.0, 0.0, 0.0], 2.5),
            ]
            .into_iter()
            .map(|(frag, eye, at, fov)| [&frag[..], &[640.0, 480.0], &eye, &at, &[fov]].concat())
            .collect(),
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "blinn_phong",
            gpu: "o3(blinn_phong(v3(0), v3(3), v3(6), \
                  Sample(0.0, v3(9), 0.0, f(12), f(13), f(14), 0.0)))",
            cpu: |a| {
                let s = Surface {
                    albedo: v3(a, 9),
                    ambient: 0.0,
                    diffuse: a[12],
                    specular: a[13],
                    shininess: a[14],
                    reflectance: 0.0,
                };
                cpu::blinn_phong(v3(a, 0), v3(a, 3), v3(a, 6), &s)
                    .to_array()
                    .to_vec()
            },
            cases: [
                // Head-on, slanted, grazing, from behind (no light), and with the half
                // vector at right angles to n (pow(0, shininess)). Shininess is positive
                // (check.rs): pow(0, 0) is 1 on the CPU, undefined in WGSL (0 on lavapipe).
                ([0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
                ([0.0, 1.0, 0.0], [0.6, 0.8, 0.0], [-0.6, 0.8, 0.0]),
                ([0.0, 1.0, 0.0], [0.0, 0.6, 0.8], [0.8, 0.6, 0.0]),
                ([0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1e-3, 0.0]),
                ([0.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]),
                ([0.0, 1.0, 0.0], [0.6, -0.8, 0.0], [0.6, 0.8, 0.0]),
            ]
            .into_iter()
            .flat_map(|(n, v, l)| {
                [1.0, 32.0, 200.0]
                    .map(|shine| [n, v, l, [0.8, 0.5, 0.2], [0.7, 0.3, shine]].concat())
            })
            .collect(),
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "spot_cone",
            gpu: "o1(spot_cone(v3(0), v3(3), f(6), f(7)))",
            cpu: |a| vec![cpu::spot_cone(v3(a, 0), v3(a, 3), a[6], a[7])],
            cases: [
                // On the axis, off it, outside, exactly on the outer and inner edges, in
                // the soft edge, and behind the light. Not a case: softness 0, which
                // check.rs allows, makes cos_outer == cos_inner and smoothstep divide by zero;
                // exactly on the edge the CPU gives NaN and lavapipe 0, and off it both give
                // 0 or 1 only through infinities, which WGSL lets implementations assume away.
                [0.0, 1.0, 0.0],
                [0.1, 0.995, 0.0],
                [0.6, 0.8, 0.0],
                [0.8, 0.6, 0.0],
                [0.5, 0.866_025_4, 0.0],
                [0.0, -1.0, 0.0],
            ]
            .into_iter()
            .flat_map(|l| {
                [(0.6, 0.8), (0.8, 0.95), (0.5, 0.866_025_4)]
                    .map(|(o, i)| [l.to_vec(), vec![0.0, -1.0, 0.0, o, i]].concat())
            })
            .collect(),
            tol: FLOAT,
        },
        // 2D shapes.
        Twin {
            item: "sd_circle",
            gpu: "o1(sd_circle(v3(0), f(3)))",
            cpu: |a| vec![eval::sd_circle(v2(a, 0), a[3])],
            // z is ignored: the same xy at other depths gives the same distance.
            cases: planar_points()
                .into_iter()
                .map(|p| [p.to_vec(), vec![1.5]].concat())
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_rect",
            gpu: "o1(sd_rect(v3(0), f(3), f(4)))",
            cpu: |a| vec![eval::sd_rect(v2(a, 0), v2(a, 3))],
            cases: planar_points()
                .into_iter()
                .map(|p| [p.to_vec(), vec![1.0, 2.0]].concat())
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "sd_round_rect",
            gpu: "o1(sd_round_rect(v3(0), f(3), f(4), f(5)))",
            cpu: |a| vec![eval::sd_round_rect(v2(a, 0), v2(a, 3), a[5])],
            cases: planar_points()
                .into_iter()
                .flat_map(|p| [0.0, 0.5, 1.0].map(|r| [p.to_vec(), vec![1.0, 2.0, r]].concat()))
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "polygon_start",
            gpu: "o2(polygon_start(v3(0), f(3), f(4)))",
            cpu: |a| eval::polygon_start(v2(a, 0), v2(a, 3)).to_array().to_vec(),
            cases: planar_points()
                .into_iter()
                .map(|p| [p.to_vec(), vec![1.0, -0.5]].concat())
                .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "polygon_edge",
            gpu: "o2(polygon_edge(v3(0), f(3), f(4), f(5), f(6), v2(7)))",
            cpu: |a| {
                eval::polygon_edge(v2(a, 0), v2(a, 3), v2(a, 5), v2(a, 7))
                    .to_array()
                    .to_vec()
            },
            // The edge from (0, 0) to (2, 1) and back, a horizontal one, with the point left
            // and right of it, level with each end (the winding test's >= and <), beyond each
            // end, and a nearer distance already found; each with either sign so far.
            cases: [
                [0.0, 0.0, 2.0, 1.0],
                [2.0, 1.0, 0.0, 0.0],
                [-1.0, 0.5, 1.0, 0.5],
            ]
            .into_iter()
            .flat_map(|edge| {
                planar_points()
                    .into_iter()
                    .chain([
                        [0.5, 0.0, 0.0],
                        [1.0, 1.0, 0.0],
                        [3.0, 1.0, 0.0],
                        [0.4, 0.5, 0.0],
                    ])
                    .flat_map(move |p| {
                        [[9.0, 1.0], [9.0, -1.0], [0.01, 1.0]]
                            .map(|acc| [p.to_vec(), edge.to_vec(), acc.to_vec()].concat())
                    })
            })
            .collect(),
            tol: FLOAT,
        },
        Twin {
            item: "polygon_end",
            gpu: "o1(polygon_end(v2(0)))",
            cpu: |a| vec![eval::polygon_end(v2(a, 0))],
            cases: vec![
                vec![4.0, 1.0],
                vec![4.0, -1.0],
                vec![0.0, 1.0],
                vec![2.0, -1.0],
                vec![1e8, 1.0],
            ],
            tol: FLOAT,
        },
        Twin {
            item: "sd_star",
            gpu: "o1(sd_star(v3(0), f(3), f(4), f(5)))",
            cpu: |a| vec![eval::sd_star(v2(a, 0), a[3], a[4], a[5])],
            // Around a five- and a six-pointed star of tips 2 out: the regular polygon (m = 2),
            // a middle m and the deepest (m = n); off the origin, where atan2 is undefined.
            cases: [
                [0.1, 0.2, 0.0],
                [0.0, 2.0, 0.0],
                [0.0, 3.0, 1.0],
                [1.2, 1.0, 0.0],
                [-1.5, -0.4, 0.0],
                [0.3, -2.5, 2.0],
                [4.0, 4.5, 0.0],
                [-0.7, 0.6, -1.0],
            ]
            .into_iter()
            .flat_map(|p| {
                [[5.0, 2.0], [5.0, 3.5], [5.0, 5.0], [6.0, 2.0], [6.0, 4.0]]
                    .map(|[n, m]| [p.to_vec(), vec![2.0, n, m]].concat())
            })
            .collect(),
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "sd_arc",
            gpu: "o1(sd_arc(v3(0), f(3), f(4), f(5)))",
            cpu: |a| vec![eval::sd_arc(v2(a, 0), a[3], a[4], a[5])],
            // Near and beyond each end cap and on the open side, the circle's centre, on the
            // arc, far; for a narrow, a wide and a nearly closed aperture.
            cases: planar_points()
                .into_iter()
                .chain([
                    [0.0, -1.0, 0.0],
                    [1.0, 0.0, 0.0],
                    [0.0, 1.0, 0.0],
                    [-0.8, -0.8, 0.0],
                ])
                .flat_map(|p| [0.6, 1.8, 3.0].map(|a| [p.to_vec(), vec![a, 1.0, 0.2]].concat()))
                .collect(),
            tol: TRANSCENDENTAL,
        },
        Twin {
            item: "op_extrude",
            gpu: "o1(op_extrude(f(0), f(1), f(2)))",
            cpu: |a| vec![eval::op_extrude(a[0], a[1], a[2])],
            // Inside both, inside the shape beyond a cap, outside the shape between the caps,
            // outside both (the rim), on each boundary.
            cases: [
                [-0.5, 0.0],
                [-0.2, 0.9],
                [-0.5, -3.0],
                [0.7, 0.3],
                [0.7, -2.5],
                [0.0, 1.0],
                [0.3, 1.0],
                [-1e4, 2e4],
            ]
            .into_iter()
            .map(|[d, z]| vec![d, z, 1.0])
            .collect(),
            tol: FLOAT,
        },
    ]
}

/// The GPU; missing one fails the test unless SDFC_ALLOW_NO_GPU=1 (never honoured under CI).
/// The scene that the items calling the generated scene code are checked in: task 5 (a
/// torus standing on a plane, lit by a point light with soft shadows), with the default
/// accelerations and so the variants they select.
fn scene() -> &'static sdfc_ir::Program {
    static SCENE: OnceLock<sdfc_ir::Program> = OnceLock::new();
    SCENE.get_or_init(|| common::program("scenes/task5.ron"))
}

fn renderer() -> cpu::Renderer<'static> {
    cpu::Renderer::new(scene(), 0.0)
}

/// A ray from `ro` towards `at` (6 inputs).
fn ray_to(ro: [f32; 3], at: [f32; 3]) -> Vec<f32> {
    let rd = (Vec3::from(at) - Vec3::from(ro)).normalize();
    [ro, rd.to_array()].concat()
}

/// Rays at the torus's tube, its hole, the plane, and past everything into the sky.
fn scene_rays() -> Vec<Vec<f32>> {
    let eye = [0.0, 3.0, 12.0];
    vec![
        ray_to(eye, [3.0, 0.0, 0.0]),
        ray_to(eye, [-3.0, 1.0, 0.0]),
        ray_to(eye, [0.0, 3.0, 0.0]),
        ray_to(eye, [0.0, 0.0, 0.0]),
        ray_to(eye, [0.0, -1.0, 4.0]),
        ray_to(eye, [8.0, -1.0, -6.0]),
        ray_to(eye, [0.0, 6.0, 0.0]),
        ray_to([20.0, 0.5, 0.0], [0.0, 0.5, 0.0]),
    ]
}

/// A pixel of a 64x48 picture from above the torus's front: `frag`, resolution, eye,
/// target, fov and view mode (12 inputs).
fn pixel(frag: [f32; 2], view: sdfc_render::View) -> Vec<f32> {
    [
        &frag[..],
        &[64.0, 48.0],
        &[0.0, 3.0, 12.0],
        &[0.0, 0.0, 0.0],
        &[0.8, int(view.mode())],
    ]
    .concat()
}

/// The CPU's `shade_pixel` on the inputs of [`pixel`]: colour and primary steps.
fn cpu_pixel(a: &[f32]) -> ([f32; 4], f32) {
    cpu_pixel_of(&renderer(), a)
}

/// `r`'s `shade_pixel` on the inputs of [`pixel`]: colour and primary steps.
fn cpu_pixel_of(r: &cpu::Renderer, a: &[f32]) -> ([f32; 4], f32) {
    let req = sdfc_render::Request {
        width: a[2] as u32,
        height: a[3] as u32,
        camera: sdfc_ir::Camera {
            position: v3(a, 4).to_array(),
            target: v3(a, 7).to_array(),
            fov_y: a[10],
        },
        time: 0.0,
        view: if bits(a[11]) == 1 {
            sdfc_render::View::Steps
        } else {
            sdfc_render::View::Shaded
        },
    };
    let (colour, steps, _) = r.shade_pixel(v2(a, 0), &req);
    (colour, steps)
}

/// Pixels on the tube, the plane, the plane in the torus's shadow, the sky, and an edge-free
/// spot of each in the step view.
fn scene_pixels() -> Vec<Vec<f32>> {
    use sdfc_render::View::{Shaded, Steps};
    [
        ([44.5, 20.5], Shaded),
        ([20.5, 22.5], Shaded),
        ([32.5, 40.5], Shaded),
        ([5.5, 44.5], Shaded),
        ([32.5, 2.5], Shaded),
        ([44.5, 20.5], Steps),
        ([32.5, 40.5], Steps),
        ([32.5, 2.5], Steps),
    ]
    .into_iter()
    .map(|(frag, view)| pixel(frag, view))
    .collect()
}

/// Step counts may differ by one where a distance lands on the hit threshold.
const STEPS: Tol = Tol { abs: 1.0, rel: 0.0 };

/// Prelude items that call the generated scene code, checked inside [`scene`]'s shader
/// against the CPU renderer's methods.
fn scene_twins() -> Vec<Twin> {
    vec![
        Twin {
            item: "march",
            gpu: "o1(march(v3(0), v3(3), 0.0).x)",
            cpu: |a| vec![renderer().march(v3(a, 0), v3(a, 3), 0.0).0],
            cases: scene_rays(),
            tol: Tol {
                abs: 1e-3,
                rel: 1e-4,
            },
        },
        Twin {
            item: "march",
            gpu: "o1(march(v3(0), v3(3), 0.0).y)",
            cpu: |a| vec![renderer().march(v3(a, 0), v3(a, 3), 0.0).1],
            cases: scene_rays(),
            tol: STEPS,
        },
        Twin {
            item: "scene_normal",
            gpu: "o3(scene_normal(v3(0)))",
            cpu: |a| renderer().normal(v3(a, 0)).to_array().to_vec(),
            cases: [
                [4.0, 0.0, 0.0],
                [0.0, 4.0, 0.0],
                [3.0, 0.0, 1.0],
                [-2.3, -0.7, 0.5],
                [0.0, -1.0, 5.0],
                [7.0, -1.0, -3.0],
            ]
            .into_iter()
            .map(|p| p.to_vec())
            .collect(),
            // Differences of nearby distances, divided by the small step.
            tol: Tol {
                abs: 2e-3,
                rel: 0.0,
            },
        },
        Twin {
            item: "shade_pixel",
            gpu: "o4(shade_pixel(v2(0), v2(2), v3(4), v3(7), f(10), i(11)))",
            cpu: |a| cpu_pixel(a).0.to_vec(),
            cases: scene_pixels(),
            tol: Tol {
                abs: 4e-3,
                rel: 0.0,
            },
        },
        Twin {
            item: "pixel_steps",
            gpu: "o1(pixel_steps(v2(0), v2(2), v3(4), v3(7), f(10)))",
            cpu: |a| vec![cpu_pixel(a).1],
            cases: scene_pixels(),
            tol: STEPS,
        },
        Twin {
            item: "shadow_ray",
            gpu: "o1(shadow_ray(v3(0), v3(3), f(6), f(7), i(8)))",
            cpu: |a| {
                let mode = match bits(a[8]) {
                    0 => Shadow::Hard,
                    kind => Shadow::Soft {
                        k: a[7],
                        improved: kind == 2,
                    },
                };
                vec![renderer().shadow(mode, v3(a, 0), v3(a, 3), a[6]).0]
            },
            // Lit ground, the tube's shadow, penumbrae of several depths, and a ray from
            // the tube's front face.
            cases: [
                [0.0, -0.99, 6.0],
                [-1.0, -0.99, -2.0],
                [-6.0, -0.99, -6.0],
                [-5.5, -0.99, -5.5],
                [-5.0, -0.99, 0.0],
                [-2.0, -0.99, -1.0],
                [-4.0, -0.99, 0.5],
                [4.0, 0.0, 1.05],
            ]
            .into_iter()
            .flat_map(|p| {
                let light = Vec3::new(6.0, 12.0, 8.0);
                let to = light - Vec3::from(p);
                [0, 1, 2].map(|kind| {
                    [
                        p.to_vec(),
                        to.normalize().to_array().to_vec(),
                        vec![to.length(), 8.0, int(kind)],
                    ]
                    .concat()
                })
            })
            .collect(),
            tol: Tol {
                abs: 2e-3,
                rel: 1e-3,
            },
        },
    ]
}

fn gpu() -> Option<(wgpu::Device, wgpu::Queue)> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY),
        ..wgpu::InstanceDescriptor::new_without_display_handle()
    });
    let opened = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::HighPerformance,
        force_fallback_adapter: false,
        compatible_surface: None,
        ..Default::default()
    }))
    .map_err(|e| e.to_string())
    .and_then(|adapter| {
        pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
            .map_err(|e| e.to_string())
    });
    match opened {
        Ok(g) => Some(g),
        Err(e) => {
            common::skip_without_gpu(&e, "the prelude twin checks");
            None
        }
    }
}

/// The prelude items `twin.gpu` calls, in prelude order as codegen picks them (untagged only,
/// since every such item has one form), with the constants they read.
fn prelude_body(twin: &Twin) -> String {
    let items: Vec<&Item> = prelude::needed(Lang::Wgsl, twin.gpu, &[]);
    assert!(
        items.iter().any(|i| i.name == twin.item),
        "{}: its expression `{}` does not call it",
        twin.item,
        twin.gpu
    );
    let mut prelude: String = items.iter().map(|i| i.text.as_str()).collect();
    if items.iter().any(|i| i.name == "Sample") {
        prelude.push_str(
            "fn smp(k: u32) -> Sample {
    return Sample(f(k), v3(k + 1u), f(k + 4u), f(k + 5u), f(k + 6u), f(k + 7u), 0.0);
}
fn os(s: Sample) -> mat2x4<f32> {
    return mat2x4<f32>(vec4<f32>(s.d, s.albedo), vec4<f32>(s.ambient, s.diffuse, s.specular, s.shininess));
}
",
        );
    }
    format!(
        "const MAX_DISTANCE: f32 = {MAX_DISTANCE:?};\nconst HIT_EPSILON: f32 = {HIT_EPSILON:?};\n{prelude}"
    )
}

/// [`scene`]'s whole generated module (the step-statistics one, which also has
/// `pixel_steps`), its uniform block moved off the bindings the twin shader takes.
fn scene_body(twin: &Twin) -> String {
    scene_body_of(scene(), twin)
}

/// `program`'s module, as [`scene_body`] takes [`scene`]'s.
fn scene_body_of(program: &sdfc_ir::Program, twin: &Twin) -> String {
    let module = sdfc_codegen::generate_with_steps(program).unwrap();
    let moved = module.replace(
        "@group(0) @binding(0) var<uniform> u",
        "@group(0) @binding(2) var<uniform> u",
    );
    assert_ne!(moved, module, "the generated module's uniform block moved");
    assert!(
        moved.contains(&format!("fn {}(", twin.item)),
        "{}: not in the scene's module",
        twin.item
    );
    moved
}

/// The compute shader that evaluates `twin.gpu` once per case after `body`: the inputs as
/// raw 32-bit words (so integer inputs keep their bits), eight numbers out per case.
fn shader(twin: &Twin, body: &str, arity: usize, n: usize) -> String {
    format!(
        "@group(0) @binding(0) var<storage, read> twin_in: array<u32>;
@group(0) @binding(1) var<storage, read_write> twin_out: array<mat2x4<f32>>;
var<private> twin_base: u32;
fn f(k: u32) -> f32 {{ return bitcast<f32>(twin_in[twin_base + k]); }}
fn i(k: u32) -> i32 {{ return bitcast<i32>(twin_in[twin_base + k]); }}
fn v2(k: u32) -> vec2<f32> {{ return vec2<f32>(f(k), f(k + 1u)); }}
fn v3(k: u32) -> vec3<f32> {{ return vec3<f32>(f(k), f(k + 1u), f(k + 2u)); }}
fn o4(x: vec4<f32>) -> mat2x4<f32> {{ return mat2x4<f32>(x, vec4<f32>(0.0)); }}
fn o1(x: f32) -> mat2x4<f32> {{ return o4(vec4<f32>(x, 0.0, 0.0, 0.0)); }}
fn o2(x: vec2<f32>) -> mat2x4<f32> {{ return o4(vec4<f32>(x, 0.0, 0.0)); }}
fn o3(x: vec3<f32>) -> mat2x4<f32> {{ return o4(vec4<f32>(x, 0.0)); }}

{body}
@compute @workgroup_size(64)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
    if (id.x >= {n}u) {{
        return;
    }}
    // Keeps the input binding in the layout when the expression reads no input.
    _ = twin_in[0];
    twin_base = id.x * {arity}u;
    twin_out[id.x] = {expr};
}}
",
        expr = twin.gpu
    )
}

/// `twin.gpu` on every case, on the GPU.
fn run_on_gpu(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    twin: &Twin,
    body: &str,
) -> Vec<[f32; 8]> {
    let arity = twin.cases[0].len();
    assert!(
        twin.cases.iter().all(|c| c.len() == arity),
        "{}: cases of different lengths",
        twin.item
    );
    let n = twin.cases.len();
    let source = shader(twin, body, arity, n);
    if let Err(e) = sdfc_codegen::validate::wgsl_at(&source, twin.item) {
        panic!(
            "{}: the twin shader is invalid:\n{}\n{source}",
            twin.item, e.details
        );
    }
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(twin.item),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some(twin.item),
        layout: None,
        module: &module,
        entry_point: Some("main"),
        compilation_options: Default::default(),
        cache: None,
    });
    let words: Vec<u32> = twin.cases.iter().flatten().map(|x| x.to_bits()).collect();
    let input = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("twin inputs"),
        size: (words.len() * 4) as u64,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    queue.write_buffer(&input, 0, bytemuck::cast_slice(&words));
    let out_size = (n * 32) as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("twin outputs"),
        size: out_size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("twin readback"),
        size: out_size,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let bind = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some(twin.item),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: input.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: output.as_entire_binding(),
            },
        ],
    });
    let mut enc = device.create_command_encoder(&Default::default());
    {
        let mut pass = enc.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind, &[]);
        pass.dispatch_workgroups(n.div_ceil(64) as u32, 1, 1);
    }
    enc.copy_buffer_to_buffer(&output, 0, &readback, 0, out_size);
    queue.submit([enc.finish()]);
    let (tx, rx) = std::sync::mpsc::channel();
    readback.slice(..).map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("poll");
    rx.recv().unwrap().expect("map the readback");
    let bytes = readback.slice(..).get_mapped_range().unwrap().to_vec();
    bytemuck::cast_slice::<u8, [f32; 8]>(&bytes).to_vec()
}

/// Whether `gpu` and `cpu` agree within `tol` (NaN agrees with NaN, infinities by sign).
fn agree(gpu: f32, cpu: f32, tol: Tol) -> bool {
    if gpu.is_nan() || cpu.is_nan() {
        return gpu.is_nan() && cpu.is_nan();
    }
    if gpu.is_infinite() || cpu.is_infinite() {
        return gpu == cpu;
    }
    (gpu - cpu).abs() <= tol.abs + tol.rel * cpu.abs()
}

#[test]
fn every_twinned_prelude_item_agrees_with_its_cpu_twin_on_the_gpu() {
    let Some((device, queue)) = gpu() else { return };
    let mut failures = vec![];
    let pure = twins().into_iter().map(|t| (prelude_body(&t), t));
    let in_scene = scene_twins().into_iter().map(|t| (scene_body(&t), t));
    let finished = finish_twins::scene_twins()
        .into_iter()
        .map(|t| (scene_body_of(finish_twins::scene(), &t), t));
    for (body, twin) in pure.chain(in_scene).chain(finished) {
        let gpu = run_on_gpu(&device, &queue, &twin, &body);
        for (case, got) in twin.cases.iter().zip(&gpu) {
            let want = (twin.cpu)(case);
            let got = &got[..want.len()];
            if !got.iter().zip(&want).all(|(&g, &c)| agree(g, c, twin.tol)) {
                failures.push(format!(
                    "{}({case:?}): GPU {got:?}, CPU {want:?} (tolerance {:?})",
                    twin.item, twin.tol
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "prelude items disagree with their CPU twins:\n{}",
        failures.join("\n")
    );
}

/// The scene code's functions: an item that reaches one exists only inside a scene's shader.
const SCENE_CODE: [&str; 12] = [
    "grid_data",
    "sdf_scene",
    "sample_scene",
    "scene_span",
    "scene_planes",
    "scene_lights",
    "scene_background",
    "scene_fog",
    "scene_output",
    "scene_occlusion",
    "scene_footprint",
    "scene_mirror",
];

/// Whether prelude item `name` may go without a row: a struct, a hook that returns nothing,
/// or an item that calls the generated scene, directly or through other items.
fn may_go_untwinned(name: &str) -> bool {
    let items = prelude::items(Lang::Wgsl);
    let forms: Vec<&Item> = items.iter().filter(|i| i.name == name).collect();
    if forms
        .iter()
        .all(|i| i.text.contains(&format!("struct {name}")) || !i.text.contains("->"))
    {
        return true;
    }
    let mut seen: Vec<&str> = vec![];
    let mut todo = vec![name];
    while let Some(n) = todo.pop() {
        if seen.contains(&n) {
            continue;
        }
        seen.push(n);
        for i in items.iter().filter(|i| i.name == n) {
            if SCENE_CODE.iter().any(|s| i.uses.contains(*s)) {
                return true;
            }
            todo.extend(i.uses.iter().map(String::as_str));
        }
    }
    false
}

#[test]
fn every_prelude_item_is_twinned_or_excused() {
    let pure: Vec<&str> = twins().iter().map(|t| t.item).collect();
    let twinned: Vec<&str> = [
        pure.clone(),
        scene_twins().iter().map(|t| t.item).collect(),
        finish_twins::scene_twins().iter().map(|t| t.item).collect(),
    ]
    .concat();
    let excused: Vec<&str> = NOT_TWINNED.iter().map(|(n, _)| *n).collect();
    let mut names: Vec<&str> = prelude::items(Lang::Wgsl)
        .iter()
        .map(|i| i.name.as_str())
        .collect();
    names.dedup();
    for name in &names {
        assert!(
            twinned.contains(name) || excused.contains(name),
            "prelude item `{name}` has no twin check: add a row for it to twins() in \
             crates/sdfc-render/tests/prelude_twins.rs (its CPU twin on a table of inputs), \
             or add it to NOT_TWINNED with the reason"
        );
    }
    for (name, why) in NOT_TWINNED {
        assert!(
            may_go_untwinned(name),
            "`{name}` is excused ({why}) but is a pure function of its inputs: give it a row \
             in twins()"
        );
    }
    for name in twinned.iter().chain(&excused) {
        assert!(
            names.contains(name),
            "`{name}` is listed in prelude_twins.rs but is no prelude item"
        );
        assert!(
            !(twinned.contains(name) && excused.contains(name)),
            "`{name}` is both twinned and excused"
        );
    }
    // Twinned items must have one form: the shader takes untagged items only.
    for item in prelude::items(Lang::Wgsl) {
        assert!(
            item.tag.is_empty() || !pure.contains(&item.name.as_str()),
            "`{}` has variants; twin each through its tag",
            item.name
        );
    }
}
