//! The baked grids' words reach binding 2 of group 0 (docs/host-interface.md, "Baked grids"):
//! a hand-written module colours every pixel from the last word it finds there, through the
//! fragment pass and the compute kernel; and programs with grids render through both.

mod common;

use sdfc_ir::Accel;
use sdfc_render::View;
use sdfc_render::gpu::{Pass, ShaderPath};

use common::{program, program_with};

/// Every pixel is the last grid word unpacked as RGBA8 (red in the low byte), so a missing
/// binding, a short buffer or a wrong offset all show.
const LAST_WORD: &str = "
@group(0) @binding(2) var<storage, read> grid_data: array<u32>;

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let xy = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    return vec4<f32>(xy * 2.0 - 1.0, 0.0, 1.0);
}

@fragment
fn fs_main(@builtin(position) frag: vec4<f32>) -> @location(0) vec4<f32> {
    return unpack4x8unorm(grid_data[arrayLength(&grid_data) - 1u]);
}
";

const SPHERES: &str = "scenes/bench/spheres_100.ron";

fn grid() -> Accel {
    Accel {
        grid: true,
        ..Default::default()
    }
}

/// The pixels `LAST_WORD` draws with `words` bound, through `pass`.
fn last_word_pixels(gpu: &sdfc_render::gpu::Gpu, words: &[u32], pass: Pass) -> Vec<u8> {
    let p = program("scenes/task1.ron");
    let req = common::request(&p, 19, 13, 0.0, View::Shaded);
    let prepared = gpu
        .prepare_wgsl_with_grid(LAST_WORD, "last_word.wgsl", words)
        .unwrap()
        .with_pass(pass)
        .unwrap();
    assert_eq!(prepared.pass_name(), format!("{pass:?}").to_lowercase());
    prepared.render(&req).unwrap().rgba
}

#[test]
fn a_shader_reads_the_words_at_binding_2_in_both_passes() {
    let Some(gpu) = common::gpu("the grid binding") else {
        return;
    };
    let real = sdfc_codegen::grid_data(&program_with(SPHERES, grid()));
    assert!(
        real.len() > 100,
        "{SPHERES} with grid has {} words",
        real.len()
    );
    let mut made_up = vec![0xdead_beef; 37];
    made_up.push(0xff80_4020);
    for words in [made_up, real] {
        let last = words.last().unwrap().to_le_bytes();
        for pass in [Pass::Fragment, Pass::Compute] {
            let rgba = last_word_pixels(&gpu, &words, pass);
            assert_eq!(rgba.len(), 19 * 13 * 4);
            for (i, px) in rgba.chunks_exact(4).enumerate() {
                assert_eq!(px, last, "{pass:?}, pixel {i} of {} words", words.len());
            }
        }
    }
}

#[test]
fn without_words_binding_2_holds_zeros() {
    let Some(gpu) = common::gpu("the grid binding") else {
        return;
    };
    for pass in [Pass::Fragment, Pass::Compute] {
        // The clear colour is opaque black: transparent black is the shader's zero word.
        let rgba = last_word_pixels(&gpu, &[], pass);
        assert!(rgba.iter().all(|&c| c == 0), "{pass:?}");
    }
}

#[test]
fn a_program_with_grids_renders_on_both_paths_and_passes() {
    let Some(gpu) = common::gpu("the grid binding") else {
        return;
    };
    let p = program_with(SPHERES, grid());
    assert_eq!(p.grids.len(), 1, "{SPHERES} gets no grid");
    let req = common::request(&p, 48, 32, 0.0, View::Shaded);
    let wgsl = |pass| {
        let prepared = gpu.prepare(&p, ShaderPath::Wgsl).unwrap();
        prepared.with_pass(pass).unwrap().render(&req).unwrap()
    };
    let f = wgsl(Pass::Fragment);
    let c = wgsl(Pass::Compute);
    let d = f
        .rgba
        .iter()
        .zip(&c.rgba)
        .map(|(a, b)| a.abs_diff(*b))
        .max();
    assert!(
        d <= Some(1),
        "the kernel and the fragment pass differ by {d:?}"
    );
    assert!(f.rgba.chunks_exact(4).any(|px| px[..3] != [0, 0, 0]));
    let glsl = gpu.prepare(&p, ShaderPath::Glsl450).unwrap();
    let g = glsl.render(&req).unwrap();
    assert_eq!(g.rgba.len(), f.rgba.len());
    assert!(g.stats.mean > 0.0);
}
