//! glTF 2.0 binary (`.glb`), written by hand: one mesh of one indexed triangle primitive with
//! `POSITION` and `COLOR_0` (linear RGB floats), in one buffer that is the GLB's BIN chunk.
//! The document is small and fixed, so a JSON library would add a dependency and no safety;
//! the tests read every file back with the `gltf` crate, which validates it.

use std::io::Write;

use crate::Mesh;

const MAGIC: u32 = 0x4654_6c67; // "glTF"
const JSON: u32 = 0x4e4f_534a; // "JSON"
const BIN: u32 = 0x004e_4942; // "BIN\0"
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;
const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

/// Writes `mesh` as GLB.
pub(super) fn write(mesh: &Mesh, out: &mut dyn Write) -> std::io::Result<()> {
    let (json, bin) = if mesh.triangles.is_empty() {
        // glTF accessors may not be empty: an empty mesh is a scene with no nodes.
        (r#"{"asset":{"version":"2.0","generator":"sdfc mesh"},"scene":0,"scenes":[{"nodes":[]}]}"#.to_string(), vec![])
    } else {
        document(mesh)
    };
    let mut json = json.into_bytes();
    // Chunks are 4-byte aligned: JSON padded with spaces, BIN with zeros.
    json.resize(json.len().next_multiple_of(4), b' ');
    let bin_chunk = if bin.is_empty() { 0 } else { 8 + bin.len() };
    let total = 12 + 8 + json.len() + bin_chunk;
    let mut bytes = Vec::with_capacity(total);
    for v in [MAGIC, 2, total as u32, json.len() as u32, JSON] {
        bytes.extend_from_slice(&v.to_le_bytes());
    }
    bytes.extend_from_slice(&json);
    if !bin.is_empty() {
        bytes.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        bytes.extend_from_slice(&BIN.to_le_bytes());
        bytes.extend_from_slice(&bin);
    }
    out.write_all(&bytes)?;
    out.flush()
}

/// The JSON document and the binary buffer (positions, colours, indices; each a multiple of 4
/// bytes, so every view is aligned).
fn document(mesh: &Mesh) -> (String, Vec<u8>) {
    let mut bin = Vec::new();
    for p in &mesh.positions {
        p.iter()
            .for_each(|v| bin.extend_from_slice(&v.to_le_bytes()));
    }
    let positions = bin.len();
    for c in &mesh.colors {
        c.iter()
            .for_each(|v| bin.extend_from_slice(&v.clamp(0.0, 1.0).to_le_bytes()));
    }
    let colors = bin.len() - positions;
    for t in &mesh.triangles {
        t.iter()
            .for_each(|v| bin.extend_from_slice(&v.to_le_bytes()));
    }
    let indices = bin.len() - positions - colors;
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for p in &mesh.positions {
        for i in 0..3 {
            lo[i] = lo[i].min(p[i]);
            hi[i] = hi[i].max(p[i]);
        }
    }
    let list = |v: [f32; 3]| format!("[{},{},{}]", v[0], v[1], v[2]);
    let n = mesh.positions.len();
    let json = format!(
        concat!(
            r#"{{"asset":{{"version":"2.0","generator":"sdfc mesh"}},"scene":0,"scenes":[{{"nodes":[0]}}],"#,
            r#""nodes":[{{"mesh":0}}],"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"COLOR_0":1}},"indices":2,"mode":4}}]}}],"#,
            r#""buffers":[{{"byteLength":{total}}}],"bufferViews":["#,
            r#"{{"buffer":0,"byteOffset":0,"byteLength":{positions},"target":{array}}},"#,
            r#"{{"buffer":0,"byteOffset":{positions},"byteLength":{colors},"target":{array}}},"#,
            r#"{{"buffer":0,"byteOffset":{color_end},"byteLength":{indices},"target":{element}}}],"#,
            r#""accessors":["#,
            r#"{{"bufferView":0,"componentType":{float},"count":{n},"type":"VEC3","min":{lo},"max":{hi}}},"#,
            r#"{{"bufferView":1,"componentType":{float},"count":{n},"type":"VEC3"}},"#,
            r#"{{"bufferView":2,"componentType":{uint},"count":{count},"type":"SCALAR"}}]}}"#
        ),
        total = bin.len(),
        positions = positions,
        colors = colors,
        color_end = positions + colors,
        indices = indices,
        array = ARRAY_BUFFER,
        element = ELEMENT_ARRAY_BUFFER,
        float = FLOAT,
        uint = UNSIGNED_INT,
        n = n,
        lo = list(lo),
        hi = list(hi),
        count = mesh.triangles.len() * 3,
    );
    (json, bin)
}
