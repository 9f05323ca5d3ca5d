use std::time::Instant;
fn main() {
    let path = std::env::args().nth(1).unwrap();
    let text = std::fs::read(&path).unwrap();
    let n = 100;
    let t = Instant::now();
    for _ in 0..n {
        let _ = sdfc_scene::from_bytes(&path, &text).unwrap();
    }
    let parse = t.elapsed() / n;
    let loaded = sdfc_scene::from_bytes(&path, &text).unwrap();
    let t = Instant::now();
    for _ in 0..n {
        let _ = sdfc_ir::compile(&loaded).unwrap();
    }
    let lower = t.elapsed() / n;
    let p = sdfc_ir::compile(&loaded).unwrap();
    let t = Instant::now();
    for _ in 0..n {
        let _ = sdfc_codegen::generate(
            &p,
            sdfc_codegen::Target::Wgsl,
            sdfc_codegen::Stage::Fragment,
        )
        .unwrap();
    }
    let wgsl = t.elapsed() / n;
    let text = sdfc_codegen::generate(
        &p,
        sdfc_codegen::Target::Wgsl,
        sdfc_codegen::Stage::Fragment,
    )
    .unwrap();
    let t = Instant::now();
    for _ in 0..n {
        let _ = sdfc_codegen::validate::wgsl(&text).unwrap();
    }
    let val = t.elapsed() / n;
    let t = Instant::now();
    for _ in 0..n {
        let _ = naga::front::wgsl::parse_str(&text).unwrap();
    }
    let parse_only = t.elapsed() / n;
    let t = Instant::now();
    for _ in 0..n {
        let _ = sdfc_codegen::generate(
            &p,
            sdfc_codegen::Target::Glsl330,
            sdfc_codegen::Stage::Fragment,
        )
        .unwrap();
    }
    let glsl = t.elapsed() / n;
    println!(
        "parse {parse:?} lower {lower:?} wgsl {wgsl:?} (validate {val:?}, naga parse {parse_only:?}) glsl {glsl:?}"
    );
}
