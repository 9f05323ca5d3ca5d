//! Every format is read back by an independent reader crate and must hold exactly the mesh:
//! STL by `nom_stl`, OBJ by `tobj`, PLY by `ply-rs`, glTF binary by `gltf` (which validates the
//! document).

mod common;

use std::io::Cursor;

use sdfc_mesh::Mesh;
use sdfc_mesh::write::Format;

/// A red ball beside a blue box, coarse enough to be quick.
fn sample() -> Mesh {
    let program = common::program(
        r#"Scene(
            root: Union([
                Material(name: "red", child: Translate(by: (-1.2, 0, 0), child: Sphere(radius: 1))),
                Material(name: "blue", child: Translate(by: (1.2, 0, 0), child: Box(half_size: 0.8))),
            ]),
            materials: {"red": (color: (1, 0, 0)), "blue": (color: (0, 0, 1))},
        )"#,
    );
    let mesh = common::mesh(&program, 24, None);
    assert!(mesh.triangles.len() > 500);
    mesh
}

/// The triangles as corner positions, which every format must give back.
fn soup(mesh: &Mesh) -> Vec<[[f32; 3]; 3]> {
    mesh.triangles
        .iter()
        .map(|t| t.map(|i| mesh.positions[i as usize]))
        .collect()
}

#[test]
fn stl_reads_back_as_the_same_triangles() {
    let mesh = sample();
    let bytes = Format::Stl.bytes(&mesh);
    assert_eq!(bytes.len(), 84 + 50 * mesh.triangles.len());
    let read = nom_stl::parse_stl(&mut Cursor::new(&bytes)).expect("nom_stl reads it");
    let got: Vec<[[f32; 3]; 3]> = read.triangles().iter().map(|t| t.vertices()).collect();
    assert!(got == soup(&mesh), "the triangles differ");
    for t in read.triangles() {
        let n = t.normal();
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        assert!(len == 0.0 || (len - 1.0).abs() < 1e-5, "facet normal {n:?}");
    }
}

#[test]
fn obj_reads_back_as_the_same_indexed_mesh() {
    let mesh = sample();
    let bytes = Format::Obj.bytes(&mesh);
    let (models, _) = tobj::load_obj_buf(
        &mut Cursor::new(&bytes),
        &tobj::LoadOptions {
            single_index: true,
            ..Default::default()
        },
        |_| Err(tobj::LoadError::OpenFileFailed),
    )
    .expect("tobj reads it");
    assert_eq!(models.len(), 1);
    let m = &models[0].mesh;
    // tobj renumbers vertices in the order the faces first use them.
    let at = |i: u32| {
        let i = 3 * i as usize;
        [m.positions[i], m.positions[i + 1], m.positions[i + 2]]
    };
    let got: Vec<[[f32; 3]; 3]> = m
        .indices
        .chunks(3)
        .map(|c| [at(c[0]), at(c[1]), at(c[2])])
        .collect();
    assert!(got == soup(&mesh), "the triangles differ");
}

#[test]
fn ply_reads_back_with_the_materials_colours() {
    use ply_rs::ply::{DefaultElement, Property};
    let mesh = sample();
    let bytes = Format::Ply.bytes(&mesh);
    let ply = ply_rs::parser::Parser::<DefaultElement>::new()
        .read_ply(&mut Cursor::new(&bytes))
        .expect("ply-rs reads it");
    let float = |e: &DefaultElement, k: &str| match e.get(k) {
        Some(Property::Float(v)) => *v,
        other => panic!("{k}: {other:?}"),
    };
    let byte = |e: &DefaultElement, k: &str| match e.get(k) {
        Some(Property::UChar(v)) => *v,
        other => panic!("{k}: {other:?}"),
    };
    let vertices = &ply.payload["vertex"];
    let positions: Vec<[f32; 3]> = vertices
        .iter()
        .map(|e| [float(e, "x"), float(e, "y"), float(e, "z")])
        .collect();
    assert_eq!(positions, mesh.positions);
    let faces: Vec<[u32; 3]> = ply.payload["face"]
        .iter()
        .map(|e| match e.get("vertex_indices") {
            Some(Property::ListInt(v)) if v.len() == 3 => [v[0] as u32, v[1] as u32, v[2] as u32],
            other => panic!("vertex_indices: {other:?}"),
        })
        .collect();
    assert_eq!(faces, mesh.triangles);
    // The ball's vertices are red and the box's blue.
    for (e, p) in vertices.iter().zip(&mesh.positions) {
        let rgb = [byte(e, "red"), byte(e, "green"), byte(e, "blue")];
        let want = if p[0] < 0.0 { [255, 0, 0] } else { [0, 0, 255] };
        assert_eq!(rgb, want, "vertex at {p:?}");
    }
}

#[test]
fn glb_is_valid_gltf_with_positions_colours_and_indices() {
    let mesh = sample();
    let bytes = Format::Glb.bytes(&mesh);
    let gltf = gltf::Gltf::from_slice(&bytes).expect("gltf validates it");
    let blob = gltf.blob.as_deref().expect("a BIN chunk");
    let meshes: Vec<_> = gltf.meshes().collect();
    assert_eq!(meshes.len(), 1);
    let primitive = meshes[0].primitives().next().expect("a primitive");
    assert_eq!(primitive.mode(), gltf::mesh::Mode::Triangles);
    let reader = primitive.reader(|_| Some(blob));
    let positions: Vec<[f32; 3]> = reader.read_positions().expect("positions").collect();
    assert_eq!(positions, mesh.positions);
    let colors: Vec<[f32; 3]> = reader
        .read_colors(0)
        .expect("colours")
        .into_rgb_f32()
        .collect();
    assert_eq!(colors, mesh.colors);
    let indices: Vec<u32> = reader.read_indices().expect("indices").into_u32().collect();
    assert_eq!(indices, mesh.triangles.concat());
    let bounds = primitive.bounding_box();
    for i in 0..3 {
        let lo = mesh
            .positions
            .iter()
            .map(|p| p[i])
            .fold(f32::INFINITY, f32::min);
        assert_eq!(bounds.min[i], lo);
    }
}

#[test]
fn an_empty_mesh_is_still_a_valid_file_in_every_format() {
    let empty = Mesh::default();
    assert!(gltf::Gltf::from_slice(&Format::Glb.bytes(&empty)).is_ok());
    assert_eq!(
        nom_stl::parse_stl(&mut Cursor::new(Format::Stl.bytes(&empty)))
            .map(|m| m.triangles().len())
            .ok(),
        Some(0)
    );
    let ply = ply_rs::parser::Parser::<ply_rs::ply::DefaultElement>::new()
        .read_ply(&mut Cursor::new(Format::Ply.bytes(&empty)))
        .expect("ply-rs reads it");
    assert!(ply.payload.get("vertex").is_none_or(|v| v.is_empty()));
}

#[test]
fn the_format_follows_the_extension() {
    let cases = [
        ("out.stl", Some(Format::Stl)),
        ("a/b/MODEL.STL", Some(Format::Stl)),
        ("m.obj", Some(Format::Obj)),
        ("m.ply", Some(Format::Ply)),
        ("m.glb", Some(Format::Glb)),
        ("m.gltf", None),
        ("m.png", None),
        ("m", None),
        ("stl", None),
    ];
    for (path, want) in cases {
        assert_eq!(Format::from_path(path).ok(), want, "{path}");
    }
    let e = Format::from_path("m.gltf").unwrap_err().to_string();
    assert!(e.contains(".stl, .obj, .ply or .glb"), "{e}");
}
