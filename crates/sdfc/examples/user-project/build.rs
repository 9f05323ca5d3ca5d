//! Compiles every scene this crate ships into WGSL at build time, into OUT_DIR.

fn main() {
    let out = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR for build scripts");
    for name in ["ball"] {
        let scene = format!("scenes/{name}.ron");
        println!("cargo::rerun-if-changed={scene}");
        let options = sdfc::Options::new(sdfc::Target::Wgsl);
        // A broken scene fails the build with rustc-style diagnostics naming file:line:column.
        let wgsl = match sdfc::Scene::load(&scene).and_then(|s| s.shader(&options)) {
            Ok(wgsl) => wgsl,
            Err(e) => panic!("\n{e}"),
        };
        std::fs::write(format!("{out}/{name}.wgsl"), wgsl).expect("OUT_DIR is writable");
    }
}
