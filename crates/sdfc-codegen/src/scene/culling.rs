//! Bounding-box culling: unions whose bounded children are skipped while their box is
//! farther than the best distance so far, and the scene's bound and planes, which let rays
//! start late, stop early and skip shadow rays.

use sdfc_ir::node::{N, Node};

use super::body::Body;
use super::context::{Ctx, lit3};
use super::distance::Distances;
use super::module::Helper;
use crate::ast::{Ex, Function, St, Ty};
use crate::prelude::Name;

/// The starting "best distance" of a bounded union: farther than any box.
pub const FAR: f32 = 1e30;

impl Distances<'_, '_> {
    /// Whether any of `children` carries a bounding box.
    pub fn has_bounded(&self, children: &[N]) -> bool {
        children
            .iter()
            .any(|&c| matches!(self.cx.p.graph.node(c), Node::Bounded { .. }))
    }

    /// The function `fn(p, best) -> f32` for union `n`: `min(best, union)`, where each
    /// bounded child is computed only while its box is nearer than the best distance so far.
    pub fn bounded_union(&mut self, n: N, children: &[N], own_def: Option<usize>) -> String {
        if let Some(name) = self.module.helper_for(Helper::Bounds, n, own_def) {
            return name;
        }
        let p = Ex::var("p");
        let best = "dmin";
        let mut body = vec![St::Var {
            name: best.into(),
            ty: Ty::F32,
            value: Ex::var("best"),
        }];
        let mut b = Body::default();
        let mut boxes = 0;
        for &c in children {
            let box_var = format!("b{boxes}");
            let Some((box_distance, block)) = self.bounded_block(c, &p, best, &box_var, own_def)
            else {
                let d = self.dist(&mut b, c, &p, own_def);
                b.stmts.push(St::Assign {
                    name: best.into(),
                    value: Ex::call("min", vec![Ex::var(best), d]),
                });
                continue;
            };
            boxes += 1;
            body.append(&mut b.stmts);
            body.push(St::Let {
                name: box_var.clone(),
                ty: Ty::F32,
                value: box_distance,
                comment: None,
            });
            body.push(St::IfLess {
                lhs: Ex::var(&box_var),
                rhs: Ex::var(best),
                then: block,
                otherwise: vec![],
            });
        }
        body.append(&mut b.stmts);
        body.push(St::Return(Ex::var(best)));
        let (name, _) = self.module.name_helper(Helper::Bounds);
        let f = Function {
            doc: vec![format!(
                "min(best, a union of {} children), skipping the {boxes} boxed ones while their box is farther than the best distance so far.",
                children.len()
            )],
            name: name.clone(),
            params: vec![("p".into(), Ty::Vec3), ("best".into(), Ty::F32)],
            ret: Ty::F32,
            body,
        };
        self.module
            .add_helper(Helper::Bounds, Some((n, own_def)), f);
        name
    }

    /// For a bounded child: the distance to its box, and the block that lowers `best` to
    /// the child's distance, counted as at least the box distance `box_var` (which keeps the
    /// field 1-Lipschitz, so skipping a far box changes nothing).
    fn bounded_block(
        &mut self,
        c: N,
        p: &Ex,
        best: &str,
        box_var: &str,
        own_def: Option<usize>,
    ) -> Option<(Ex, Vec<St>)> {
        let Node::Bounded { lo, hi, child } = *self.cx.p.graph.node(c) else {
            return None;
        };
        let (centre, half) = sdfc_ir::node::box_centre_half(lo, hi);
        let local = if centre == [0.0; 3] {
            p.clone()
        } else {
            Ex::bin(sdfc_ir::expr::BinOp::Sub, p.clone(), lit3(centre))
        };
        let mut inner = Body::default();
        let value = match self.cx.p.graph.node(child) {
            Node::Union(ic) => {
                // min(best, max(b, u)) = max(b, min(best, u)) when b < best.
                let name = self.bounded_union(child, ic, own_def);
                Ex::call(
                    "max",
                    vec![
                        Ex::var(box_var),
                        Ex::scene(name, vec![p.clone(), Ex::var(best)]),
                    ],
                )
            }
            _ => {
                let d = self.dist(&mut inner, child, p, own_def);
                Ex::call(
                    "min",
                    vec![Ex::var(best), Ex::call("max", vec![Ex::var(box_var), d])],
                )
            }
        };
        inner.stmts.push(St::Assign {
            name: best.to_string(),
            value,
        });
        Some((
            Ex::prelude(Name::SdBox, vec![local, lit3(half)]),
            inner.stmts,
        ))
    }
}

/// `scene_span(ro, rd)`: where a ray is inside the scene's bound.
pub fn span_function(cx: &Ctx) -> Function {
    let value = match cx.p.span_box() {
        None => Ex::prelude(Name::EmptySpan, vec![]),
        Some((lo, hi)) => Ex::prelude(
            Name::BoxSpan,
            vec![Ex::var("ro"), Ex::var("rd"), lit3(lo), lit3(hi)],
        ),
    };
    Function {
        doc: vec![
            "The part (t_in, t_out) of a ray inside the scene's bound, which no surface leaves."
                .into(),
        ],
        name: "scene_span".into(),
        params: vec![("ro".into(), Ty::Vec3), ("rd".into(), Ty::Vec3)],
        ret: Ty::Vec2,
        body: vec![St::Return(value)],
    }
}

/// `scene_planes(ro, rd)`: where a ray first meets one of the root union's planes.
pub fn planes_function(cx: &Ctx) -> Function {
    let mut body = vec![St::Var {
        name: "t".into(),
        ty: Ty::F32,
        value: Ex::F(FAR),
    }];
    for &(n, d) in &cx.p.planes {
        body.push(St::Assign {
            name: "t".into(),
            value: Ex::prelude(
                Name::PlaneHit,
                vec![
                    Ex::var("t"),
                    Ex::var("ro"),
                    Ex::var("rd"),
                    lit3(n),
                    Ex::F(d),
                ],
            ),
        });
    }
    body.push(St::Return(Ex::var("t")));
    Function {
        doc: vec![format!(
            "Where a ray first meets one of the scene's {} planes, exactly (1e30: none).",
            cx.p.planes.len()
        )],
        name: "scene_planes".into(),
        params: vec![("ro".into(), Ty::Vec3), ("rd".into(), Ty::Vec3)],
        ret: Ty::F32,
        body,
    }
}

/// `scene_floor(ro, rd, t, end)`: the least `h / t'` the field can give a shadow-ray sample
/// at `t'` in `t..end`, from the program's floor box and its planes (`Program::floor`).
pub fn floor_function(cx: &Ctx) -> Function {
    let args = || ["ro", "rd", "t", "end"].map(Ex::var).to_vec();
    let (body, doc) = match cx.p.floor_box() {
        None => (
            vec![St::Return(Ex::F(-1.0))],
            "Never: some part of the scene's field may come nearer than any box (-1).",
        ),
        Some(b) => {
            let first = match b {
                Some((lo, hi)) => {
                    Ex::prelude(Name::BoxFloor, [args(), vec![lit3(lo), lit3(hi)]].concat())
                }
                None => Ex::F(FAR),
            };
            let mut body = vec![St::Var {
                name: "f".into(),
                ty: Ty::F32,
                value: first,
            }];
            for &(n, d) in &cx.p.planes {
                body.push(St::Assign {
                    name: "f".into(),
                    value: Ex::prelude(
                        Name::PlaneFloor,
                        [vec![Ex::var("f")], args(), vec![lit3(n), Ex::F(d)]].concat(),
                    ),
                });
            }
            body.push(St::Return(Ex::var("f")));
            (
                body,
                "The least field over distance any shadow-ray sample from t to end can see: the scene is never nearer than its floor box, and its planes are linear.",
            )
        }
    };
    Function {
        doc: vec![doc.into()],
        name: "scene_floor".into(),
        params: vec![
            ("ro".into(), Ty::Vec3),
            ("rd".into(), Ty::Vec3),
            ("t".into(), Ty::F32),
            ("end".into(), Ty::F32),
        ],
        ret: Ty::F32,
        body,
    }
}
