//! The module constants: the march's and the shadow rays' settings, and the accelerations'
//! factors where they are on.

use sdfc_ir::{Program, Shadow};

use crate::ast::{Const, Ex, Ty};
use crate::scene::context::lit3;

/// A constant whose type is its literal's.
fn constant(name: &str, value: Ex, doc: &str) -> Const {
    let ty = match value {
        Ex::I(_) => Ty::I32,
        Ex::B(_) => Ty::Bool,
        _ => Ty::F32,
    };
    Const {
        name: name.into(),
        ty,
        value,
        doc: doc.into(),
    }
}

/// `NAME = value, "what it means";` rows as constants, in order.
macro_rules! table {
    ($($name:ident = $value:expr, $doc:literal;)*) => {
        vec![$(constant(stringify!($name), $value, $doc)),*]
    };
}

/// Every constant the scene's code and the prelude read; `grids`: each baked grid's first
/// word in the storage buffer, `GRIDn`.
pub fn constants(p: &Program, grids: bool) -> Vec<Const> {
    let s = p.settings;
    let k = p.march_constants();
    let a = p.accel;
    let mut all = table! {
        MAX_STEPS = Ex::I(s.max_steps as i32), "Most steps a ray takes (the tick's RENDER_DEPTH).";
        HIT_EPSILON = Ex::F(s.epsilon), "A ray hits when the distance falls below this.";
        MAX_DISTANCE = Ex::F(s.max_distance), "Rays stop this far from the eye.";
        NORMAL_EPSILON = Ex::F(k.normal_epsilon), "Offset for the normal's central differences.";
        SHADOW_BIAS = Ex::F(k.shadow_bias), "Shadow rays start this far off the surface.";
        SHADOW_START = Ex::F(k.shadow_start), "Shadow rays skip this much before testing.";
        SHADOW_STEPS = Ex::I(k.shadow_steps as i32), "Most steps a shadow ray takes.";
        STEP_VIEW_SCALE = Ex::F(k.step_view_scale), "Step count shown as white in the step view.";
    };
    if a.fast_march() {
        all.extend(table! {
            RELAX = Ex::F(a.relax), "Largest over-relaxation of the march's verified steps (1 = plain sphere tracing).";
            PIXEL_CONE = Ex::F(a.cone), "Rays hit within this many pixel footprints (0 = HIT_EPSILON only).";
        });
    }
    if !p.settings.finish.is_plain() {
        all.extend(table! {
            AA_SAMPLES = Ex::I(p.settings.finish.samples as i32), "Rays per pixel, spread by aa_offset.";
        });
    }
    if casts_shadows(p) {
        all.extend(table! {
            SHADOW_EXIT = Ex::B(a.shadow_exit), "Shadow rays stop at the scene's bound, at its planes and once fully dark.";
        });
    }
    if a.shadow_exit || casts_shadows(p) {
        all.extend(table! {
            SHADOW_DARK = Ex::F(sdfc_ir::SHADOW_DARK), "A shadow ray this dark is fully dark.";
        });
    }
    if grids {
        for (g, base) in crate::grid::bases(p).into_iter().enumerate() {
            let (_, grid) = &p.grids[g];
            let name = |suffix: &str| format!("GRID{g}{suffix}");
            let f = |v: u32| Ex::F(v as f32);
            let rows = [
                (
                    name(""),
                    Ty::I32,
                    Ex::I(base as i32),
                    format!(
                        "Where baked grid {g} starts in grid_data: {} instances in {} cells.",
                        grid.children.len(),
                        grid.cells()
                    ),
                ),
                (
                    name("_LO"),
                    Ty::Vec3,
                    lit3(grid.lo),
                    "Its lowest corner.".into(),
                ),
                (
                    name("_CELL"),
                    Ty::F32,
                    Ex::F(grid.cell),
                    "Its cells' side.".into(),
                ),
                (
                    name("_RES"),
                    Ty::Vec3,
                    Ex::vec3(f(grid.res[0]), f(grid.res[1]), f(grid.res[2])),
                    "Its cells along x, y and z.".into(),
                ),
                (
                    name("_RECORDS"),
                    Ty::I32,
                    Ex::I(crate::grid::records_start(grid) as i32),
                    format!("Where its instance records start, in words from GRID{g}."),
                ),
                (
                    name("_KINDS"),
                    Ty::I32,
                    Ex::I(crate::grid::kinds(grid) as i32),
                    "Its records' form: 0 balls only, 1 rounded turned boxes (balls among them)."
                        .into(),
                ),
            ];
            all.extend(rows.into_iter().map(|(name, ty, value, doc)| Const {
                name,
                ty,
                value,
                doc,
            }));
        }
    }
    all
}

/// Whether any light traces shadow rays, which read SHADOW_EXIT and SHADOW_DARK.
pub fn casts_shadows(p: &Program) -> bool {
    p.lights.iter().any(|l| l.shadow != Shadow::None)
}
