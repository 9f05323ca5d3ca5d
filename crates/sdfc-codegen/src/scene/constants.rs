//! The module constants: the march's and the shadow rays' settings, and the accelerations'
//! factors where they are on.

use sdfc_ir::{Program, Shadow};

use crate::ast::{Const, Ex, Ty};

fn constant(name: &str, ty: Ty, value: Ex, doc: &str) -> Const {
    Const {
        name: name.into(),
        ty,
        value,
        doc: doc.into(),
    }
}

/// Every constant the scene's code and the prelude read.
pub fn constants(p: &Program) -> Vec<Const> {
    let s = p.settings;
    let k = p.march_constants();
    let a = p.accel;
    let mut all = vec![
        constant(
            "MAX_STEPS",
            Ty::I32,
            Ex::I(s.max_steps as i32),
            "Most steps a ray takes (the tick's RENDER_DEPTH).",
        ),
        constant(
            "HIT_EPSILON",
            Ty::F32,
            Ex::F(s.epsilon),
            "A ray hits when the distance falls below this.",
        ),
        constant(
            "MAX_DISTANCE",
            Ty::F32,
            Ex::F(s.max_distance),
            "Rays stop this far from the eye.",
        ),
        constant(
            "NORMAL_EPSILON",
            Ty::F32,
            Ex::F(k.normal_epsilon),
            "Offset for the normal's central differences.",
        ),
        constant(
            "SHADOW_BIAS",
            Ty::F32,
            Ex::F(k.shadow_bias),
            "Shadow rays start this far off the surface.",
        ),
        constant(
            "SHADOW_START",
            Ty::F32,
            Ex::F(k.shadow_start),
            "Shadow rays skip this much before testing.",
        ),
        constant(
            "SHADOW_STEPS",
            Ty::I32,
            Ex::I(k.shadow_steps as i32),
            "Most steps a shadow ray takes.",
        ),
        constant(
            "STEP_VIEW_SCALE",
            Ty::F32,
            Ex::F(k.step_view_scale),
            "Step count shown as white in the step view.",
        ),
    ];
    if a.fast_march() {
        all.push(constant(
            "RELAX",
            Ty::F32,
            Ex::F(a.relax),
            "Over-relaxation of the march's steps (1 = plain sphere tracing).",
        ));
        all.push(constant(
            "PIXEL_CONE",
            Ty::F32,
            Ex::F(a.cone),
            "Rays hit within this many pixel footprints (0 = HIT_EPSILON only).",
        ));
    }
    if casts_shadows(p) {
        all.push(constant(
            "SHADOW_EXIT",
            Ty::Bool,
            Ex::B(a.shadow_exit),
            "Shadow rays stop at the scene's bound, at its planes and once fully dark.",
        ));
    }
    if a.shadow_exit || casts_shadows(p) {
        all.push(constant(
            "SHADOW_DARK",
            Ty::F32,
            Ex::F(sdfc_ir::SHADOW_DARK),
            "A shadow ray this dark is fully dark.",
        ));
    }
    all
}

/// Whether any light traces shadow rays, which read SHADOW_EXIT and SHADOW_DARK.
pub fn casts_shadows(p: &Program) -> bool {
    p.lights.iter().any(|l| l.shadow != Shadow::None)
}
