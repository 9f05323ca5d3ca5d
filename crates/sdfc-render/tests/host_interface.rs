//! The host interface's uniform layout has one definition, `sdfc_render::uniforms::Uniforms`,
//! described member by member by `LAYOUT`. Every generated shader must declare exactly that
//! block: WGSL and GLSL 4.50 are reflected through naga (member names, byte offsets and
//! types), GLSL 3.30 and ES 3.00 (which naga does not read) by their `uniform` lines; and the
//! table in docs/host-interface.md must say the same.

use sdfc_codegen::{Stage, Target};
use sdfc_render::uniforms::{Kind, LAYOUT, Uniforms};
use wgpu::naga;

/// Scenes of different shapes: no lights, shadows and textures, animation.
const SCENES: [&str; 3] = [
    "Scene(root: Sphere(radius: 1))",
    "Scene(root: Union([Sphere(radius: 1), Plane(normal: (0, 1, 0), offset: -1)]), lights: [Point(position: (2, 3, 4), shadow: Soft(k: 8))])",
    "Scene(root: Sphere(radius: \"1 + 0.1 * sin(time)\"))",
];

/// One member of a uniform block as a shader declares it.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Declared {
    name: String,
    /// Byte offset; `None` where the language has none (plain GLSL uniforms).
    offset: Option<usize>,
    kind: Kind,
}

fn shader(scene: &str, target: Target) -> String {
    let loaded =
        sdfc_scene::from_bytes("interface.ron", scene.as_bytes()).expect("the scene loads");
    let program = sdfc_ir::compile(&loaded).expect("the scene lowers");
    sdfc_codegen::generate(&program, target, Stage::Fragment).expect("the shader generates")
}

/// What `LAYOUT` says a language must declare: WGSL names (padding included) or GLSL names
/// (padding left to std140), with offsets where the language has them.
fn expected(wgsl: bool, offsets: bool) -> Vec<Declared> {
    LAYOUT
        .iter()
        .filter_map(|m| {
            let name = if wgsl { Some(m.wgsl) } else { m.glsl }?;
            Some(Declared {
                name: name.to_string(),
                offset: offsets.then_some(m.offset),
                kind: m.kind,
            })
        })
        .collect()
}

/// The members of the uniform buffer at group 0, binding 0 of `module`, and its size.
fn reflect(module: &naga::Module) -> (Vec<Declared>, u32) {
    let var = module
        .global_variables
        .iter()
        .map(|(_, v)| v)
        .find(|v| {
            v.space == naga::AddressSpace::Uniform
                && v.binding
                    == Some(naga::ResourceBinding {
                        group: 0,
                        binding: 0,
                    })
        })
        .expect("a uniform buffer at group 0, binding 0");
    let naga::TypeInner::Struct { members, span } = &module.types[var.ty].inner else {
        panic!(
            "the uniform buffer is not a struct: {:?}",
            module.types[var.ty]
        );
    };
    let kind = |ty: naga::Handle<naga::Type>| match module.types[ty].inner {
        naga::TypeInner::Scalar(naga::Scalar::F32) => Kind::F32,
        naga::TypeInner::Scalar(naga::Scalar::I32) => Kind::I32,
        naga::TypeInner::Vector {
            size: naga::VectorSize::Bi,
            scalar: naga::Scalar::F32,
        } => Kind::Vec2F32,
        naga::TypeInner::Vector {
            size: naga::VectorSize::Tri,
            scalar: naga::Scalar::F32,
        } => Kind::Vec3F32,
        ref other => panic!("a uniform of a type the host interface has not: {other:?}"),
    };
    let declared = members
        .iter()
        .map(|m| Declared {
            name: m.name.clone().unwrap_or_default(),
            offset: Some(m.offset as usize),
            kind: kind(m.ty),
        })
        .collect();
    (declared, *span)
}

/// The `uniform TYPE NAME;` lines of a plain-uniform GLSL shader, in order.
fn plain_uniforms(glsl: &str) -> Vec<Declared> {
    glsl.lines()
        .filter_map(|l| l.strip_prefix("uniform "))
        .map(|l| {
            let decl = l.split(';').next().unwrap_or_default();
            let (ty, name) = decl.split_once(' ').expect("`uniform TYPE NAME;`");
            let kind = [Kind::F32, Kind::I32, Kind::Vec2F32, Kind::Vec3F32]
                .into_iter()
                .find(|k| k.glsl() == ty)
                .unwrap_or_else(|| panic!("a uniform of a type the host interface has not: {l}"));
            Declared {
                name: name.trim().to_string(),
                offset: None,
                kind,
            }
        })
        .collect()
}

fn sorted(mut v: Vec<Declared>) -> Vec<Declared> {
    v.sort_by(|a, b| a.name.cmp(&b.name));
    v
}

#[test]
fn wgsl_declares_the_rust_layout() {
    for scene in SCENES {
        let module = naga::front::wgsl::parse_str(&shader(scene, Target::Wgsl)).expect("WGSL");
        let (members, span) = reflect(&module);
        assert_eq!(members, expected(true, true), "{scene}");
        assert_eq!(span as usize, std::mem::size_of::<Uniforms>(), "{scene}");
    }
}

#[test]
fn glsl450_declares_the_rust_layout() {
    for scene in SCENES {
        let glsl = shader(scene, Target::Glsl450);
        let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
        let module = naga::front::glsl::Frontend::default()
            .parse(&options, &glsl)
            .expect("GLSL 4.50");
        let (members, span) = reflect(&module);
        assert_eq!(members, expected(false, true), "{scene}");
        // std140 rounds the block up to 16 bytes: the Rust struct's size.
        assert_eq!(
            (span as usize).next_multiple_of(16),
            std::mem::size_of::<Uniforms>(),
            "{scene}"
        );
    }
}

#[test]
fn plain_glsl_declares_the_rust_members() {
    for target in [Target::Glsl330, Target::Glsl300es] {
        for scene in SCENES {
            let declared = plain_uniforms(&shader(scene, target));
            assert_eq!(
                sorted(declared),
                sorted(expected(false, false)),
                "{target:?}: {scene}"
            );
        }
    }
}

#[test]
fn the_documented_table_is_the_rust_layout() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/host-interface.md");
    let doc = std::fs::read_to_string(path).expect("docs/host-interface.md");
    // | Offset | Size | WGSL field | GLSL 4.50 member | Type |
    let rows: Vec<Vec<String>> = doc
        .lines()
        .skip_while(|l| !l.starts_with("| Offset |"))
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().trim_matches('`').to_string())
                .collect()
        })
        .collect();
    let kind = |k: Kind| match k {
        Kind::F32 => "f32",
        Kind::I32 => "i32",
        Kind::Vec2F32 => "vec2 f32",
        Kind::Vec3F32 => "vec3 f32",
    };
    let want: Vec<Vec<String>> = LAYOUT
        .iter()
        .map(|m| {
            vec![
                m.offset.to_string(),
                m.kind.size().to_string(),
                m.wgsl.to_string(),
                m.glsl.unwrap_or("(padding)").to_string(),
                if m.glsl.is_some() {
                    kind(m.kind)
                } else {
                    "—"
                }
                .to_string(),
            ]
        })
        .collect();
    assert_eq!(rows, want, "the table in {path}");
}
