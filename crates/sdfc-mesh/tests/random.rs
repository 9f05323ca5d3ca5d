//! Random bounded scenes (proptest): the octree never prunes a block the surface passes
//! through, the mesh is closed and consistently oriented, its vertices lie on the surface, and
//! its volume agrees with the field's own inside test.

mod common;

use glam::Vec3;
use proptest::prelude::*;
use sdfc_mesh::Strategy as Grid;
use sdfc_mesh::{Clipped, Field, Resolution, SceneField, topology};

fn size() -> impl Strategy<Value = f32> {
    (3u32..15).prop_map(|v| v as f32 * 0.1)
}

fn offset() -> impl Strategy<Value = f32> {
    (-8i32..=8).prop_map(|v| v as f32 * 0.1)
}

/// A solid primitive, as scene text.
fn solid() -> impl Strategy<Value = String> {
    prop_oneof![
        size().prop_map(|r| format!("Sphere(radius: {r})")),
        (size(), size(), size()).prop_map(|(x, y, z)| format!("Box(half_size: ({x}, {y}, {z}))")),
        size().prop_map(|h| format!("RoundBox(half_size: {h}, radius: {})", h * 0.3)),
        (size(), size()).prop_map(|(a, b)| format!(
            "Torus(major: {}, minor: {})",
            a + 0.3,
            b * 0.25
        )),
        (size(), size())
            .prop_map(|(r, h)| format!("Cylinder(radius: {r}, half_height: {h}, axis: X)")),
        (size(), size())
            .prop_map(|(r, h)| format!("Capsule(radius: {}, half_height: {h})", r * 0.5)),
    ]
}

/// Solids combined by CSG and rigid motions.
fn shape() -> impl Strategy<Value = String> {
    solid().prop_recursive(3, 12, 2, |inner| {
        prop_oneof![
            (offset(), offset(), offset(), inner.clone())
                .prop_map(|(x, y, z, c)| format!("Translate(by: ({x}, {y}, {z}), child: {c})")),
            ((0i32..12), inner.clone()).prop_map(|(d, c)| format!(
                "Rotate(axis: (1, 0.5, 0.2), degrees: {}, child: {c})",
                d * 15
            )),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("Union([{a}, {b}])")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("Difference([{a}, {b}])")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("Intersection([{a}, {b}])")),
            (size(), inner.clone(), inner.clone())
                .prop_map(|(k, a, b)| format!("SmoothUnion(k: {}, children: [{a}, {b}])", k * 0.3)),
            ((1i32..6), inner.clone())
                .prop_map(|(r, c)| format!("Twist(axis: Y, rate: {}, child: {c})", r * 20)),
        ]
    })
}

proptest! {
    // 48 cases in CI; PROPTEST_CASES=400 (say) for a longer exploration.
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(48)
    ))]

    #[test]
    fn random_scenes_mesh_closed_on_the_surface(root in shape(), seed in 0u64..1000) {
        let program = common::program(&format!("Scene(root: {root})"));
        let Some(region) = sdfc_mesh::bound(&program, program.root) else {
            return Ok(()); // an empty intersection
        };
        let field = SceneField::root(&program, 0.0);
        let mesh = sdfc_mesh::mesh(&field, region, Resolution::Cells(40), Grid::Adaptive).unwrap();
        prop_assert_eq!(mesh.stats.missing_quads, 0, "the octree pruned surface");
        let t = topology::check(&mesh);
        prop_assert!(t.is_closed(), "{}: {:?}", t.verdict(), t);
        let clipped = Clipped::new(&field, region);
        let h = mesh.stats.cell_size;
        for p in &mesh.positions {
            let d = clipped.distance(Vec3::from(*p));
            prop_assert!(d.abs() < 0.01 * h, "vertex {:?} is {} off (cell {})", p, d, h);
        }
        // The same meshing on the uniform grid: the octree only skips work.
        let uniform = sdfc_mesh::mesh(&field, region, Resolution::Cells(40), Grid::Uniform).unwrap();
        prop_assert_eq!(uniform.triangles.len(), mesh.triangles.len());
        // (The blocks come in another order, so only the sums' rounding differs.)
        prop_assert!((uniform.volume() - mesh.volume()).abs() <= 1e-9 * mesh.volume().abs().max(1.0));
        // The volume against a sampled estimate of the inside (a loose, statistical check).
        let (lo, hi) = (Vec3::from(region.lo), Vec3::from(region.hi));
        let mut state = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        let mut next = move || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        };
        let samples = 4000;
        let inside = (0..samples)
            .filter(|_| clipped.distance(lo + (hi - lo) * Vec3::new(next(), next(), next())) < 0.0)
            .count();
        let box_volume = f64::from((hi - lo).element_product());
        let estimate = box_volume * inside as f64 / samples as f64;
        let sigma = box_volume * (0.25 / samples as f64).sqrt();
        prop_assert!((mesh.volume() - estimate).abs() < 5.0 * sigma + 0.01 * box_volume,
            "volume {} against the sampled {} (sigma {})", mesh.volume(), estimate, sigma);
    }
}
