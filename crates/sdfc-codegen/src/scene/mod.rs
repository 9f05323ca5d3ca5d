//! Generates the scene's own functions from the IR, in the order the shader reads them:
//! distances ([`distance`], with [`culling`]), surfaces ([`surface`]), lights and background
//! ([`lights`]) and the module constants ([`constants`]). Helper functions and their names
//! live in the [`module`] builder; [`space`] maps points through single-child nodes.

mod body;
mod constants;
mod context;
mod culling;
mod distance;
mod finish;
mod lights;
mod module;
mod shapes2d;
mod space;
mod surface;

use std::collections::BTreeSet;

use sdfc_ir::Program;
use sdfc_ir::Texture;
use sdfc_ir::node::{N, Node};

use crate::ast::{Const, Function};
use crate::prelude::Variant;
use context::Ctx;
use distance::Distances;
use module::Module;
use surface::Surfaces;

/// Everything generated for one scene, language-neutral.
pub struct SceneCode {
    /// Module constants.
    pub consts: Vec<Const>,
    /// Functions before the prelude's march (distances, materials, sample).
    pub early: Vec<Function>,
    /// Functions after the prelude's lighting helpers (lights, background).
    pub late: Vec<Function>,
    /// The mirror hook, after the prelude's bounce and before the finished pixel.
    pub finish: Vec<Function>,
    /// The prelude variants the program's accelerations select.
    pub variants: [Variant; 4],
    /// Whether the code reads the baked grids' storage buffer, which the host binds.
    pub reads_grids: bool,
}

/// Builds the scene's functions; `counted` selects the step-statistics prelude, and `grids`
/// walks the baked grids through the storage buffer instead of their unions' flat code.
pub fn generate(p: &Program, counted: bool, grids: bool) -> SceneCode {
    let cx = Ctx::new(p, grids);
    let mut module = Module::new(cx.def_names());
    let mut d = Distances {
        cx: &cx,
        module: &mut module,
    };
    for def in def_order(p) {
        let f = d.def_function(def);
        d.module.push(f);
    }
    let f = d.scene_function();
    d.module.push(f);
    // The fast march reads the bound and the planes, and so does every shadow ray when
    // SHADOW_EXIT is on (a constant, so they are dead code where it is off).
    if p.accel.fast_march() || p.accel.shadow_exit || constants::casts_shadows(p) {
        d.module.push(culling::span_function(&cx));
        d.module.push(culling::planes_function(&cx));
    }
    if constants::casts_shadows(p) {
        d.module.push(culling::floor_function(&cx));
    }
    let mut surfaces = Surfaces::new(d);
    let sample = surfaces.sample_function();
    let used = std::mem::take(&mut surfaces.used);
    // The helpers sample_scene calls may call the materials (a grid's sample does), and
    // GLSL needs a function defined before its use.
    let waiting = module.take_pending();
    for m in used {
        module.push(surface::material_function(&cx, m));
    }
    for f in waiting {
        module.push(f);
    }
    module.push(sample);
    SceneCode {
        consts: constants::constants(p, grids),
        early: module.finish(),
        // The finishing hooks first: a sky light calls scene_occlusion.
        late: [
            finish::functions(p),
            vec![
                lights::lights_function(&cx),
                lights::background_function(&cx),
            ],
        ]
        .concat(),
        finish: finish::mirror_function(p).into_iter().collect(),
        variants: Variant::select(&p.accel, counted, !p.settings.finish.is_plain()),
        reads_grids: grids && !p.grids.is_empty(),
    }
}

/// Definitions reachable from the root or a texture, dependencies first.
fn def_order(p: &Program) -> Vec<usize> {
    let mut order = vec![];
    let mut seen = BTreeSet::new();
    let mut visited = BTreeSet::new();
    let mut roots = vec![p.root];
    for m in reachable_materials(p) {
        if let Some(Texture::DistanceBands { def, .. }) = &p.materials[m as usize].texture {
            roots.push(p.defs[*def].node);
        }
    }
    for r in roots {
        visit_defs(p, r, &mut seen, &mut visited, &mut order);
    }
    order
}

/// Depth first, children before parents, so that a definition's callees precede it.
fn visit_defs(
    p: &Program,
    n: N,
    seen: &mut BTreeSet<usize>,
    visited: &mut BTreeSet<N>,
    order: &mut Vec<usize>,
) {
    if !visited.insert(n) {
        return;
    }
    let node = p.graph.node(n);
    for c in node.children() {
        visit_defs(p, c, seen, visited, order);
    }
    if let Node::Def { def, .. } = node
        && seen.insert(*def as usize)
    {
        order.push(*def as usize);
    }
}

/// The materials the root's paint nodes use.
fn reachable_materials(p: &Program) -> BTreeSet<u32> {
    let mut out = BTreeSet::new();
    let mut stack = vec![p.root];
    let mut seen = BTreeSet::new();
    while let Some(n) = stack.pop() {
        if seen.insert(n) {
            if let Node::Paint { material, .. } = p.graph.node(n) {
                out.insert(*material);
            }
            stack.extend(p.graph.node(n).children());
        }
    }
    out
}
