//! Random valid scenes, generated from a grammar of every node kind, through the pipeline: they
//! must compile, validate with naga for every target, and evaluate to finite distances that are
//! valid bounds (|f(a) - f(b)| <= |a - b|).
#![no_main]

use arbitrary::{Arbitrary, Unstructured};
use libfuzzer_sys::fuzz_target;

/// A small positive number.
fn pos(u: &mut Unstructured) -> arbitrary::Result<f32> {
    Ok(0.2 + (u.int_in_range(0..=40)? as f32) * 0.1)
}

/// Any number in a modest range.
fn num(u: &mut Unstructured) -> arbitrary::Result<f32> {
    Ok((u.int_in_range(-40..=40)? as f32) * 0.25)
}

fn axis(u: &mut Unstructured) -> arbitrary::Result<&'static str> {
    Ok(*u.choose(&["X", "Y", "Z"])?)
}

/// A random node of depth at most `depth`, as scene text.
fn node(u: &mut Unstructured, depth: u32) -> arbitrary::Result<String> {
    let leaf = depth == 0 || u.ratio(1, 3)?;
    if leaf {
        return Ok(match u.int_in_range(0..=7)? {
            0 => format!("Sphere(radius: {})", pos(u)?),
            1 => format!("Box(half_size: ({}, {}, {}))", pos(u)?, pos(u)?, pos(u)?),
            2 => format!("CheapBox(half_size: {})", pos(u)?),
            3 => {
                let h = pos(u)?;
                format!("RoundBox(half_size: {h}, radius: {})", h * 0.3)
            }
            4 => format!(
                "Torus(major: {}, minor: {}, axis: {})",
                pos(u)? + 1.0,
                pos(u)? * 0.3,
                axis(u)?
            ),
            5 => format!(
                "Cylinder(radius: {}, half_height: {}, axis: {})",
                pos(u)?,
                pos(u)?,
                axis(u)?
            ),
            6 => format!("Capsule(radius: {}, half_height: {})", pos(u)?, pos(u)?),
            _ => format!("Ellipsoid(radii: ({}, {}, {}))", pos(u)?, pos(u)?, pos(u)?),
        });
    }
    let d = depth - 1;
    Ok(match u.int_in_range(0..=14)? {
        0 => format!(
            "Translate(by: ({}, {}, {}), child: {})",
            num(u)?,
            num(u)?,
            num(u)?,
            node(u, d)?
        ),
        1 => format!(
            "Rotate(axis: ({}, 1, {}), degrees: {}, child: {})",
            num(u)?,
            num(u)?,
            num(u)? * 20.0,
            node(u, d)?
        ),
        2 => format!(
            "Rotate(euler: ({}, {}, {}), child: {})",
            num(u)? * 10.0,
            num(u)? * 10.0,
            num(u)? * 10.0,
            node(u, d)?
        ),
        3 => format!("Scale(by: {}, child: {})", pos(u)?, node(u, d)?),
        4 => format!(
            "Scale(by: ({}, {}, {}), child: {})",
            pos(u)?,
            pos(u)?,
            pos(u)?,
            node(u, d)?
        ),
        5 => format!("Union([{}, {}])", node(u, d)?, node(u, d)?),
        6 => format!("Intersection([{}, {}])", node(u, d)?, node(u, d)?),
        7 => format!("Difference([{}, {}])", node(u, d)?, node(u, d)?),
        8 => format!(
            "SmoothUnion(k: {}, children: [{}, {}])",
            pos(u)? * 0.5,
            node(u, d)?,
            node(u, d)?
        ),
        9 => format!(
            "SmoothDifference(k: {}, children: [{}, {}])",
            pos(u)? * 0.5,
            node(u, d)?,
            node(u, d)?
        ),
        10 => format!("Round(radius: {}, child: {})", pos(u)? * 0.2, node(u, d)?),
        11 => format!(
            "Onion(thickness: {}, child: {})",
            pos(u)? * 0.1,
            node(u, d)?
        ),
        12 => format!(
            "Twist(axis: {}, rate: {}, child: {})",
            axis(u)?,
            num(u)? * 10.0,
            node(u, d)?
        ),
        13 => format!("Mirror(axes: [{}], child: {})", axis(u)?, node(u, d)?),
        _ => format!("Bend(rate: {}, child: {})", num(u)? * 4.0, node(u, d)?),
    })
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let Ok(root) = node(&mut u, 4) else { return };
    let Ok(time) = u.int_in_range(0..=20).map(|t| t as f32 * 0.3) else {
        return;
    };
    let src = format!("Scene(root: {root})");
    let loaded = sdfc_scene::from_bytes("structured.ron", src.as_bytes())
        .unwrap_or_else(|e| panic!("{src}: {e:?}"));
    let program = match sdfc_ir::compile(&loaded) {
        Ok(p) => p,
        // Rejections with a diagnostic are fine (for instance a warp too strong to render).
        Err(_) => return,
    };
    for target in sdfc_codegen::Target::ALL {
        if let Err(e) = sdfc_codegen::generate(&program, target, sdfc_codegen::Stage::Fragment) {
            panic!("{src}: generated {} failed validation: {e}", target.name());
        }
    }
    let frame = sdfc_ir::eval::Frame::new(&program, time);
    let mut pts = vec![];
    for _ in 0..8 {
        let Ok(c) = <[i8; 3]>::arbitrary(&mut u) else {
            break;
        };
        pts.push(glam::Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32) * 0.08);
    }
    for w in pts.windows(2) {
        let (a, b) = (frame.distance(w[0]), frame.distance(w[1]));
        assert!(a.is_finite() && b.is_finite(), "{src}: non-finite distance");
        assert!(
            (a - b).abs() <= (w[0] - w[1]).length() * 1.001 + 1e-3,
            "{src}: |f({:?}) - f({:?})| = {} > {}",
            w[0],
            w[1],
            (a - b).abs(),
            (w[0] - w[1]).length()
        );
    }
});
