//! Inputs that once broke the compiler (most found by fuzzing), kept in tests/regressions: each
//! must either be rejected with a located diagnostic or compile to naga-valid code for every
//! target, and never panic.

use sdfc_codegen::{Stage, Target};

#[test]
fn every_regression_input_is_handled() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../tests/regressions");
    let mut count = 0;
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let bytes = std::fs::read(&path).unwrap();
        let name = path.display().to_string();
        count += 1;
        let Ok(loaded) = sdfc_scene::from_bytes(&name, &bytes) else {
            continue;
        };
        let Ok(program) = sdfc_ir::compile(&loaded) else {
            continue;
        };
        for target in Target::ALL {
            if let Err(e) = sdfc_codegen::generate(&program, target, Stage::Fragment) {
                panic!("{name}: {}: {e}", target.name());
            }
        }
    }
    assert!(count > 0, "no regression inputs found");
}
