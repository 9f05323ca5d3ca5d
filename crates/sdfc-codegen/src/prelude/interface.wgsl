// What the generated scene code gives the prelude, declared with dummy bodies so that naga
// can parse and type the prelude on its own when the GLSL translator derives prelude.glsl
// (crates/sdfc-codegen/src/prelude/translate.rs). Never emitted: a name the prelude takes
// from the scene code is added here with its generated type.

// The baked grids' words (crates/sdfc-codegen/src/grid.rs), which the host binds where the
// program has grids; only the grid items read them.
@group(0) @binding(2) var<storage, read> grid_data: array<u32>;

const MAX_STEPS: i32 = 1;
const HIT_EPSILON: f32 = 1.0;
const MAX_DISTANCE: f32 = 1.0;
const NORMAL_EPSILON: f32 = 1.0;
const SHADOW_BIAS: f32 = 1.0;
const SHADOW_START: f32 = 1.0;
const SHADOW_STEPS: i32 = 1;
const STEP_VIEW_SCALE: f32 = 1.0;
const RELAX: f32 = 1.0;
const PIXEL_CONE: f32 = 1.0;
const SHADOW_DARK: f32 = 1.0;
const SHADOW_EXIT: bool = false;
const AA_SAMPLES: i32 = 1;

fn sdf_scene(p: vec3<f32>) -> f32 {
    return 0.0;
}

fn sample_scene(p: vec3<f32>) -> Sample {
    var s: Sample;
    return s;
}

fn scene_span(ro: vec3<f32>, rd: vec3<f32>) -> vec2<f32> {
    return vec2<f32>(0.0);
}

fn scene_planes(ro: vec3<f32>, rd: vec3<f32>) -> f32 {
    return 0.0;
}

fn scene_floor(ro: vec3<f32>, rd: vec3<f32>, t: f32, end: f32) -> f32 {
    return 0.0;
}

fn scene_lights(p: vec3<f32>, n: vec3<f32>, v: vec3<f32>, s: Sample) -> vec3<f32> {
    return vec3<f32>(0.0);
}

fn scene_background(rd: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(0.0);
}

fn scene_fog(col: vec3<f32>, t: f32) -> vec3<f32> {
    return col;
}

fn scene_occlusion(p: vec3<f32>, n: vec3<f32>) -> f32 {
    return 1.0;
}

fn scene_output(col: vec3<f32>) -> vec3<f32> {
    return col;
}

fn scene_footprint(eye: vec3<f32>, p: vec3<f32>, n: vec3<f32>, rd2: vec3<f32>) -> vec3<f32> {
    return vec3<f32>(0.0);
}

fn scene_mirror(col: vec3<f32>, p: vec3<f32>, n: vec3<f32>, rd: vec3<f32>, reflectance: f32) -> vec3<f32> {
    return col;
}
