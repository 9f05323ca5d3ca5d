//! docs/gallery/meshes.png: scenes meshed, written as glTF binary, read back with the `gltf`
//! crate and drawn by the small software rasterizer below (flat shading times the vertex
//! colours, back faces culled so a flipped orientation would show, facet edges darkened so the
//! sharp features can be seen). `cargo run --release -p sdfc-mesh --example gallery [OUT.png]`.

use glam::{Mat4, Vec3, Vec4Swizzles};
use sdfc_mesh::write::Format;
use sdfc_mesh::{Region, Resolution, SceneField, Strategy};

const TILE: (u32, u32) = (480, 360);

/// A scene file, the definition to mesh (or the root), the region (or its bound) and cells.
type Entry = (&'static str, Option<&'static str>, Option<Region>, u32);

fn main() -> Result<(), String> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/gallery/meshes.png".into());
    let cut = |lo: [f32; 3], hi: [f32; 3]| Some(Region { lo, hi });
    let entries: [Entry; 6] = [
        ("scenes/task2.ron", None, None, 128),
        ("scenes/task4.ron", Some("torus"), None, 96),
        ("scenes/appendix/unicorn_horn.ron", None, None, 128),
        ("scenes/appendix/rounded_box.ron", None, None, 48),
        (
            "scenes/task6.ron",
            None,
            cut([-7.0, -4.0, -7.0], [7.0, 4.0, 7.0]),
            128,
        ),
        (
            "scenes/task5.ron",
            None,
            cut([-5.0, -1.6, -3.0], [5.0, 4.2, 3.0]),
            96,
        ),
    ];
    let (cols, rows) = (3, 2);
    let mut canvas =
        image::RgbImage::from_pixel(TILE.0 * cols, TILE.1 * rows, image::Rgb([250, 250, 250]));
    for (i, (path, def, region, cells)) in entries.iter().enumerate() {
        let glb = export(path, *def, *region, *cells)?;
        let tile = draw(&read_glb(&glb)?);
        let (x0, y0) = ((i as u32 % cols) * TILE.0, (i as u32 / cols) * TILE.1);
        for (x, y, p) in tile.enumerate_pixels() {
            canvas.put_pixel(x0 + x, y0 + y, *p);
        }
        eprintln!("{path}: {} bytes of glb", glb.len());
    }
    canvas.save(&out).map_err(|e| format!("{out}: {e}"))?;
    eprintln!("wrote {out}");
    Ok(())
}

/// The scene meshed as `sdfc mesh` does, as GLB bytes.
fn export(
    path: &str,
    def: Option<&str>,
    region: Option<Region>,
    cells: u32,
) -> Result<Vec<u8>, String> {
    let loaded = sdfc_scene::load(path).map_err(|e| format!("{path}: {e:?}"))?;
    let accel = sdfc_ir::Accel {
        bounds: true,
        ..sdfc_ir::Accel::default()
    };
    let program = sdfc_ir::compile_with(&loaded, accel).map_err(|e| format!("{path}: {e:?}"))?;
    let node = match def {
        Some(name) => sdfc_mesh::definition(&program, name).ok_or("no such definition")?,
        None => program.root,
    };
    let region = region
        .or_else(|| sdfc_mesh::bound(&program, node))
        .ok_or("unbounded")?;
    let field = SceneField::node(&program, node, 0.0);
    let mesh = sdfc_mesh::mesh(&field, region, Resolution::Cells(cells), Strategy::Adaptive)
        .map_err(|e| e.to_string())?;
    Ok(Format::Glb.bytes(&mesh))
}

/// Triangles as (corner positions, corner colours), from a GLB file.
type Soup = Vec<([Vec3; 3], [Vec3; 3])>;

fn read_glb(bytes: &[u8]) -> Result<Soup, String> {
    let gltf = gltf::Gltf::from_slice(bytes).map_err(|e| e.to_string())?;
    let blob = gltf.blob.as_deref().ok_or("no BIN chunk")?;
    let mut soup = vec![];
    for mesh in gltf.meshes() {
        for primitive in mesh.primitives() {
            let reader = primitive.reader(|_| Some(blob));
            let p: Vec<Vec3> = reader
                .read_positions()
                .ok_or("no positions")?
                .map(Vec3::from)
                .collect();
            let c: Vec<Vec3> = reader
                .read_colors(0)
                .ok_or("no colours")?
                .into_rgb_f32()
                .map(Vec3::from)
                .collect();
            let idx: Vec<usize> = reader
                .read_indices()
                .ok_or("no indices")?
                .into_u32()
                .map(|i| i as usize)
                .collect();
            soup.extend(
                idx.chunks(3)
                    .map(|t| ([p[t[0]], p[t[1]], p[t[2]]], [c[t[0]], c[t[1]], c[t[2]]])),
            );
        }
    }
    Ok(soup)
}

/// The triangles seen from above, front and right, filling a tile.
fn draw(soup: &Soup) -> image::RgbImage {
    let (w, h) = TILE;
    let (lo, hi) = soup
        .iter()
        .flat_map(|t| t.0)
        .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p), hi.max(p))
        });
    let centre = (lo + hi) * 0.5;
    let radius = (hi - lo).length() * 0.5;
    let fov = 35f32.to_radians();
    let eye = centre + Vec3::new(0.55, 0.5, 0.7).normalize() * radius / (fov * 0.5).sin() * 1.02;
    let view_proj = Mat4::perspective_rh(fov, w as f32 / h as f32, radius * 0.1, radius * 10.0)
        * Mat4::look_at_rh(eye, centre, Vec3::Y);
    let light = Vec3::new(0.4, 0.8, 0.5).normalize();
    let mut depth = vec![f32::INFINITY; (w * h) as usize];
    let mut img = image::RgbImage::from_pixel(w, h, image::Rgb([250, 250, 250]));
    for (p, c) in soup {
        let n = (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero();
        if n.dot(eye - p[0]) <= 0.0 {
            continue; // a back face
        }
        let shade = 0.3 + 0.7 * n.dot(light).max(0.0);
        let s = p.map(|q| {
            let clip = view_proj * q.extend(1.0);
            let ndc = clip.xyz() / clip.w;
            Vec3::new(
                (ndc.x * 0.5 + 0.5) * w as f32,
                (0.5 - ndc.y * 0.5) * h as f32,
                ndc.z,
            )
        });
        let area = (s[1].x - s[0].x) * (s[2].y - s[0].y) - (s[1].y - s[0].y) * (s[2].x - s[0].x);
        if area.abs() < 1e-9 {
            continue;
        }
        // Each edge's length on screen, to darken a pixel-wide line along it.
        let len = [s[1] - s[2], s[2] - s[0], s[0] - s[1]].map(|e| e.truncate().length());
        let (x0, x1) = span(s.map(|q| q.x), w);
        let (y0, y1) = span(s.map(|q| q.y), h);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
                let edge = |a: Vec3, b: Vec3| (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
                let bary = [
                    edge(s[1], s[2]) / area,
                    edge(s[2], s[0]) / area,
                    edge(s[0], s[1]) / area,
                ];
                if bary.iter().any(|&b| b < 0.0) {
                    continue;
                }
                let z = bary[0] * s[0].z + bary[1] * s[1].z + bary[2] * s[2].z;
                let k = (y * w + x) as usize;
                if z >= depth[k] {
                    continue;
                }
                depth[k] = z;
                // Distance in pixels to the nearest edge: barycentric times height.
                let near = (0..3)
                    .map(|i| bary[i] * area.abs() / len[i].max(1e-6))
                    .fold(f32::INFINITY, f32::min);
                let line = if near < 0.5 { 0.72 } else { 1.0 };
                let colour = (c[0] * bary[0] + c[1] * bary[1] + c[2] * bary[2]) * shade * line;
                img.put_pixel(
                    x,
                    y,
                    image::Rgb(
                        colour
                            .to_array()
                            .map(|v| (v.clamp(0.0, 1.0).powf(1.0 / 2.2) * 255.0) as u8),
                    ),
                );
            }
        }
    }
    img
}

/// The pixels a triangle's three coordinates cover along one axis of `size` pixels.
fn span(v: [f32; 3], size: u32) -> (u32, u32) {
    let lo = v.iter().fold(f32::INFINITY, |a, &b| a.min(b));
    let hi = v.iter().fold(0.0f32, |a, &b| a.max(b));
    (
        lo.floor().max(0.0) as u32,
        hi.ceil().min(size as f32 - 1.0) as u32,
    )
}
