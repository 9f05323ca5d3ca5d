//! Arbitrary bytes through the whole pipeline: parse, check, lower, fold, generate every target
//! (each validated by naga) and evaluate. Any panic, and any naga rejection of generated code,
//! is a bug.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(loaded) = sdfc_scene::from_bytes("fuzz.ron", data) else {
        return;
    };
    let Ok(program) = sdfc_ir::compile(&loaded) else {
        return;
    };
    for target in sdfc_codegen::Target::ALL {
        if let Err(e) = sdfc_codegen::generate(&program, target, sdfc_codegen::Stage::Fragment) {
            panic!("generated {} failed validation: {e}", target.name());
        }
    }
    let frame = sdfc_ir::eval::Frame::new(&program, 0.5);
    for p in [
        glam::Vec3::ZERO,
        glam::Vec3::new(1.0, -2.0, 3.0),
        glam::Vec3::splat(40.0),
    ] {
        let _ = frame.distance(p);
        let _ = frame.sample(p);
    }
});
