//! Distance functions: one per definition, the scene's `sdf_scene`, and the helpers they
//! call (parts of large unions, repeated children evaluated in neighbouring cells).

use sdfc_ir::edges::{EdgeOp, SmoothKind};
use sdfc_ir::expr::BinOp;
use sdfc_ir::node::{N, Node};

use super::body::{Body, Slot};
use super::context::{COMPONENTS, Ctx, swizzle};
use super::module::{Helper, Module};
use super::space::{PAIRS, in_plane, post, space};
use crate::ast::{Ex, Function, St, Ty};
use crate::prelude::Name;

/// The most children of a union computed in one function, which keeps every function small
/// for naga and for GPU compilers.
const PART: usize = 64;

/// Generates distance code into a module.
pub struct Distances<'a, 'p> {
    /// The program and its names.
    pub cx: &'a Ctx<'p>,
    /// Where helper functions go.
    pub module: &'a mut Module,
}

fn min(a: Ex, b: Ex) -> Ex {
    Ex::call("min", vec![a, b])
}

fn neg(e: Ex) -> Ex {
    Ex::Neg(Box::new(e))
}

/// `e`, negated where `sign` is negative.
pub fn signed(sign: f32, e: Ex) -> Ex {
    if sign < 0.0 { neg(e) } else { e }
}

/// An edge operator's distance from its children's `a` and `b`: its prelude item (hg_sdf's
/// formula) divided by its Lipschitz constant where that is above 1.
pub fn edge(op: EdgeOp, a: Ex, b: Ex, r: &Ex, s: &Option<Ex>) -> Ex {
    let name = match op {
        EdgeOp::Xor => Name::OpXor,
        EdgeOp::ChamferUnion => Name::OpUnionChamfer,
        EdgeOp::ChamferIntersection => Name::OpIntersectionChamfer,
        EdgeOp::ChamferDifference => Name::OpDifferenceChamfer,
        EdgeOp::StairsUnion => Name::OpUnionStairs,
        EdgeOp::ColumnsUnion => Name::OpUnionColumns,
        EdgeOp::Groove => Name::OpGroove,
        EdgeOp::Tongue => Name::OpTongue,
        EdgeOp::Pipe => Name::OpPipe,
        EdgeOp::Engrave => Name::OpEngrave,
    };
    let mut args = vec![a, b];
    if op != EdgeOp::Xor {
        args.push(r.clone());
    }
    args.extend(s.clone());
    let hg = Ex::prelude(name, args);
    let l = sdfc_ir::lipschitz::edge_lipschitz(op);
    if l == 1.0 {
        hg
    } else {
        Ex::bin(BinOp::Mul, hg, Ex::F(1.0 / l))
    }
}

/// The prelude item of a smooth-minimum kind.
pub fn smooth_name(kind: SmoothKind) -> Name {
    match kind {
        SmoothKind::Cubic => Name::SmoothMinCubic,
        SmoothKind::Exp => Name::SmoothMinExp,
    }
}

/// A primitive's distance at `p`; `None` for every other node.
fn leaf(cx: &Ctx, n: N, p: &Ex) -> Option<Ex> {
    let (name, args) = match cx.p.graph.node(n) {
        Node::Sphere { r } => (Name::SdSphere, vec![p.clone(), cx.e(*r)]),
        Node::Box { h } => (Name::SdBox, vec![p.clone(), cx.v(*h)]),
        Node::CheapBox { h } => (Name::SdCheapBox, vec![p.clone(), cx.v(*h)]),
        Node::RoundBox { h, r } => (Name::SdRoundBox, vec![p.clone(), cx.v(*h), cx.e(*r)]),
        Node::Plane { n, d } => (Name::SdPlane, vec![p.clone(), cx.v(*n), cx.e(*d)]),
        Node::Torus { major, minor, axis } => (
            Name::SdTorus,
            vec![swizzle(p.clone(), *axis), cx.e(*major), cx.e(*minor)],
        ),
        Node::Cylinder { r, h, axis } => (
            Name::SdCylinder,
            vec![swizzle(p.clone(), *axis), cx.e(*r), cx.e(*h)],
        ),
        Node::Capsule { r, h, axis } => (
            Name::SdCapsule,
            vec![swizzle(p.clone(), *axis), cx.e(*r), cx.e(*h)],
        ),
        Node::Ellipsoid { radii } => (Name::SdEllipsoid, vec![p.clone(), cx.v(*radii)]),
        Node::Octahedron { s } => (Name::SdOctahedron, vec![p.clone(), cx.e(*s)]),
        Node::HexPrism { r, h, axis } => (
            Name::SdHexPrism,
            vec![swizzle(p.clone(), *axis), cx.e(*r), cx.e(*h)],
        ),
        Node::Segment { a, b, r } => (
            Name::SdSegment,
            vec![p.clone(), cx.v(*a), cx.v(*b), cx.e(*r)],
        ),
        Node::CylinderBetween { a, b, r } => (
            Name::SdCylinderBetween,
            vec![p.clone(), cx.v(*a), cx.v(*b), cx.e(*r)],
        ),
        Node::CappedCone { h, r1, r2, axis } => (
            Name::SdCappedCone,
            vec![swizzle(p.clone(), *axis), cx.e(*h), cx.e(*r1), cx.e(*r2)],
        ),
        Node::Cone { s, c, h, axis } => (
            Name::SdCone,
            vec![swizzle(p.clone(), *axis), cx.e(*s), cx.e(*c), cx.e(*h)],
        ),
        Node::RoundCone { r1, r2, h, axis } => (
            Name::SdRoundCone,
            vec![swizzle(p.clone(), *axis), cx.e(*r1), cx.e(*r2), cx.e(*h)],
        ),
        Node::BoxFrame { h, t } => (Name::SdBoxFrame, vec![p.clone(), cx.v(*h), cx.e(*t)]),
        Node::TriPrism { r, h, axis } => (
            Name::SdTriPrism,
            vec![swizzle(p.clone(), *axis), cx.e(*r), cx.e(*h)],
        ),
        Node::CappedTorus {
            s,
            c,
            major,
            minor,
            axis,
        } => (
            Name::SdCappedTorus,
            vec![
                swizzle(p.clone(), *axis),
                cx.e(*s),
                cx.e(*c),
                cx.e(*major),
                cx.e(*minor),
            ],
        ),
        Node::Link { le, r1, r2, axis } => (
            Name::SdLink,
            vec![swizzle(p.clone(), *axis), cx.e(*le), cx.e(*r1), cx.e(*r2)],
        ),
        Node::Pyramid { h, axis } => (Name::SdPyramid, vec![swizzle(p.clone(), *axis), cx.e(*h)]),
        Node::Gyroid { s, t } => (Name::SdGyroid, vec![p.clone(), cx.e(*s), cx.e(*t)]),
        Node::Circle { r } => (Name::SdCircle, vec![p.clone(), cx.e(*r)]),
        Node::Rect { h } => (Name::SdRect, vec![p.clone(), cx.e(h[0]), cx.e(h[1])]),
        Node::RoundRect { h, r } => (
            Name::SdRoundRect,
            vec![p.clone(), cx.e(h[0]), cx.e(h[1]), cx.e(*r)],
        ),
        Node::Star { r, n, m } => (
            Name::SdStar,
            vec![p.clone(), cx.e(*r), Ex::F(*n as f32), cx.e(*m)],
        ),
        Node::Arc { r, a, t } => (Name::SdArc, vec![p.clone(), cx.e(*a), cx.e(*r), cx.e(*t)]),
        _ => return None,
    };
    Some(Ex::prelude(name, args))
}

impl Distances<'_, '_> {
    /// The distance of node `n` at point `p`, emitting statements into `b`; `own_def` is the
    /// definition whose function is being built (its body is inlined, not called).
    pub fn dist(&mut self, b: &mut Body, n: N, p: &Ex, own_def: Option<usize>) -> Ex {
        let cx = self.cx;
        let node = cx.p.graph.node(n);
        if let Node::Def { def, child } = node {
            if own_def == Some(*def as usize) {
                return self.dist(b, *child, p, own_def);
            }
            return Ex::scene(cx.def_name(*def as usize), vec![p.clone()]);
        }
        if let Some(leaf) = leaf(cx, n, p) {
            return leaf;
        }
        if let Node::Polygon { points } = node {
            return super::shapes2d::polygon(cx, b, points, p, cx.origin(n));
        }
        let comment = cx.origin(n);
        let nary = |g: &mut Self, b: &mut Body, c: &[N], combine: &dyn Fn(Ex, Ex) -> Ex| {
            b.chain(
                g,
                Slot::Distance,
                c,
                |g, b, &child| g.dist(b, child, p, own_def),
                combine,
            )
        };
        if let Some(g) = cx.grid(n) {
            // The instances through the grid, the union's other children as they are.
            let walk = Ex::prelude(Name::GridDistance, grid_args(p.clone(), g));
            let mut d = b.bind(Slot::Distance, walk, Some(grid_comment(cx, g)));
            for &r in &cx.p.grids[g].1.rest {
                let e = self.dist(b, r, p, own_def);
                d = min(d, e);
            }
            return if d.is_atom() {
                d
            } else {
                b.bind(Slot::Distance, d, comment)
            };
        }
        let value = match node {
            Node::Union(c) if self.has_bounded(c) => {
                let name = self.bounded_union(n, c, own_def);
                Ex::scene(name, vec![p.clone(), Ex::F(super::culling::FAR)])
            }
            Node::Union(c) if c.len() > PART => {
                let calls: Vec<Ex> = c
                    .chunks(PART)
                    .map(|chunk| self.part(chunk, p, own_def))
                    .collect();
                let acc = b.chain(&mut (), Slot::Distance, &calls, |_, _, c| c.clone(), min);
                return b.bind(Slot::Distance, acc, comment);
            }
            Node::Repeat { .. } | Node::RepeatLimited { .. } | Node::RepeatPolar { .. }
                if sdfc_ir::node::has_neighbours(node) =>
            {
                let (cells, f) = self.cells(b, n, p, own_def);
                cells
                    .into_iter()
                    .map(|q| Ex::scene(f.clone(), vec![q]))
                    .reduce(min)
                    .expect("at least the own cell")
            }
            Node::Union(c) => nary(self, b, c, &min),
            Node::Intersection(c) => nary(self, b, c, &|a, d| Ex::call("max", vec![a, d])),
            Node::Difference(c) => nary(self, b, c, &|a, d| Ex::call("max", vec![a, neg(d)])),
            Node::SmoothUnion { k, children } => {
                let k = cx.e(*k);
                nary(self, b, children, &|a, d| {
                    Ex::prelude(Name::SmoothMin, vec![a, d, k.clone()]).member("x")
                })
            }
            Node::SmoothIntersection { k, children } => {
                let k = cx.e(*k);
                nary(self, b, children, &|a, d| {
                    neg(Ex::prelude(Name::SmoothMin, vec![neg(a), neg(d), k.clone()]).member("x"))
                })
            }
            Node::SmoothDifference { k, children } => {
                let k = cx.e(*k);
                nary(self, b, children, &|a, d| {
                    neg(Ex::prelude(Name::SmoothMin, vec![neg(a), d, k.clone()]).member("x"))
                })
            }
            Node::SmoothBlend {
                op,
                kind,
                k,
                children,
            } => {
                let (k, f, (sa, sb)) = (cx.e(*k), smooth_name(*kind), op.signs());
                nary(self, b, children, &|a, d| {
                    signed(
                        sa,
                        Ex::prelude(f, vec![signed(sa, a), signed(sb, d), k.clone()]).member("x"),
                    )
                })
            }
            Node::Edge { op, r, s, children } => {
                let (r, s) = (cx.e(*r), s.map(|s| cx.e(s)));
                nary(self, b, children, &|a, d| edge(*op, a, d, &r, &s))
            }
            _ => {
                let (q, child) = space(cx, b, n, p).expect("every non-leaf node maps space");
                let d = self.dist(b, child, &q, own_def);
                post(cx, n, p, d)
            }
        };
        if value.is_atom() {
            return value;
        }
        b.bind(Slot::Distance, value, comment)
    }

    /// A repetition with neighbour axes: the points its child is evaluated at (the own
    /// cell's, and each combination with the neighbouring cell on the point's side, in the
    /// CPU evaluator's order) and the name of the child's distance function.
    pub fn cells(
        &mut self,
        b: &mut Body,
        n: N,
        p: &Ex,
        own_def: Option<usize>,
    ) -> (Vec<Ex>, String) {
        let cx = self.cx;
        let (own, child) = space(cx, b, n, p).expect("a repetition maps space");
        let node = cx.p.graph.node(n);
        if let Node::RepeatPolar { axis, count, .. } = node {
            let child_fn = self.cell_function(child, own_def);
            let (u, v) = sdfc_ir::node::polar_plane(*axis);
            let f = Ex::prelude(
                Name::PolarNear,
                vec![own.clone().member(PAIRS[u][v]), Ex::F(*count as f32)],
            );
            let f = b.bind_as(
                Slot::Point,
                Ty::Vec2,
                f,
                Some("the neighbouring sector".into()),
            );
            let neighbour = in_plane(&own, u, v, f);
            return (vec![own, neighbour], child_fn);
        }
        let near = match node {
            Node::Repeat { near, .. } | Node::RepeatLimited { near, .. } => *near,
            _ => unreachable!("only repetitions have cells"),
        };
        let child_fn = self.cell_function(child, own_def);
        let axes: Vec<usize> = (0..3).filter(|&i| near[i]).collect();
        let neighbour: Vec<Ex> = axes
            .iter()
            .map(|&i| {
                let value = match node {
                    Node::RepeatLimited { period, count, .. } => Ex::prelude(
                        Name::RepeatLimitedNear,
                        vec![
                            p.clone().member(COMPONENTS[i]),
                            cx.e(period[i]),
                            Ex::F(count[i] as f32),
                        ],
                    ),
                    Node::Repeat { period, .. } => Ex::prelude(
                        Name::RepeatNear,
                        vec![own.clone().member(COMPONENTS[i]), cx.e(period[i])],
                    ),
                    _ => unreachable!(),
                };
                b.bind(Slot::Distance, value, Some("the neighbouring cell".into()))
            })
            .collect();
        let cells = (0..1u32 << axes.len())
            .map(|mask| {
                if mask == 0 {
                    return own.clone();
                }
                let mut c = COMPONENTS.map(|k| own.clone().member(k));
                for (bit, &i) in axes.iter().enumerate() {
                    if mask >> bit & 1 == 1 {
                        c[i] = neighbour[bit].clone();
                    }
                }
                let [x, y, z] = c;
                Ex::vec3(x, y, z)
            })
            .collect();
        (cells, child_fn)
    }

    /// The function computing `child`'s distance at its argument (a definition's own
    /// function where the child is one).
    fn cell_function(&mut self, child: N, own_def: Option<usize>) -> String {
        let cx = self.cx;
        if let Node::Def { def, .. } = cx.p.graph.node(child)
            && own_def != Some(*def as usize)
        {
            return cx.def_name(*def as usize).to_string();
        }
        if let Some(name) = self.module.helper_for(Helper::Cell, child, own_def) {
            return name;
        }
        let mut b = Body::default();
        let value = self.dist(&mut b, child, &Ex::var("p"), own_def);
        b.stmts.push(St::Return(value));
        let (name, _) = self.module.name_helper(Helper::Cell);
        let f = Function {
            doc: vec![format!(
                "A repeated shape ({}), evaluated in its own cell and the neighbouring ones.",
                cx.origin(child).unwrap_or_else(|| "child".into())
            )],
            name: name.clone(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        };
        self.module
            .add_helper(Helper::Cell, Some((child, own_def)), f);
        name
    }

    /// A helper function computing the union of `children` at the caller's point `p`.
    fn part(&mut self, children: &[N], p: &Ex, own_def: Option<usize>) -> Ex {
        let (name, index) = self.module.name_helper(Helper::Part);
        let mut b = Body::default();
        let q = Ex::var("p");
        let acc = b.chain(
            self,
            Slot::Distance,
            children,
            |g, b, &c| g.dist(b, c, &q, own_def),
            min,
        );
        b.stmts.push(St::Return(acc));
        let f = Function {
            doc: vec![format!(
                "Part {index} of a large union: {} of its children.",
                children.len()
            )],
            name: name.clone(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        };
        self.module.add_helper(Helper::Part, None, f);
        Ex::scene(name, vec![p.clone()])
    }

    /// The function of definition `def`.
    pub fn def_function(&mut self, def: usize) -> Function {
        let cx = self.cx;
        let d = &cx.p.defs[def];
        let mut b = Body::default();
        let value = self.dist(&mut b, d.node, &Ex::var("p"), Some(def));
        b.stmts.push(St::Return(value));
        let line = cx.p.origins.get(&d.node).map(|o| o.line);
        let mut doc = vec![format!(
            "Definition \"{}\"{}.",
            d.name,
            line.map_or(String::new(), |l| format!(
                " ({}:{l})",
                crate::print::comment_text(&cx.p.source_path)
            ))
        )];
        doc.extend(contains_correction(cx, d.node));
        Function {
            doc,
            name: cx.def_name(def).to_string(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        }
    }

    /// `sdf_scene(p)`: the whole scene's distance.
    pub fn scene_function(&mut self) -> Function {
        let cx = self.cx;
        let mut b = Body::default();
        let value = self.dist(&mut b, cx.p.root, &Ex::var("p"), None);
        b.stmts.push(St::Return(value));
        let mut doc = vec![format!(
            "The whole scene's distance bound: {}.",
            crate::print::comment_text(&cx.p.name)
        )];
        doc.extend(contains_correction(cx, cx.p.root));
        Function {
            doc,
            name: "sdf_scene".into(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        }
    }
}

/// The arguments after the point of a walk of baked grid `g`: its constants `GRIDg`,
/// `GRIDg_LO`, `GRIDg_CELL`, `GRIDg_RES`, `GRIDg_RECORDS` and `GRIDg_KINDS`.
pub fn grid_args(p: Ex, g: usize) -> Vec<Ex> {
    let mut args = vec![p];
    for suffix in ["", "_LO", "_CELL", "_RES", "_RECORDS", "_KINDS"] {
        args.push(Ex::var(format!("GRID{g}{suffix}")));
    }
    args
}

/// The trailing comment of a grid walk: what the grid holds.
pub fn grid_comment(cx: &Ctx, g: usize) -> String {
    let grid = &cx.p.grids[g].1;
    format!(
        "{} instances through baked grid {g} ({}x{}x{} cells)",
        grid.children.len(),
        grid.res[0],
        grid.res[1],
        grid.res[2]
    )
}

/// A doc line naming the Lipschitz correction inside `start`'s own body, if any.
fn contains_correction(cx: &Ctx, start: N) -> Option<String> {
    let mut stack = vec![start];
    let mut seen = std::collections::BTreeSet::new();
    while let Some(n) = stack.pop() {
        let node = cx.p.graph.node(n);
        if !seen.insert(n) || (n != start && matches!(node, Node::Def { .. })) {
            continue;
        }
        if let Node::Corrected { .. } = node {
            return Some(
                "Contains a warp whose distance sdfc corrects from its local stretch (warp_bound)."
                    .to_string(),
            );
        }
        stack.extend(node.children());
    }
    None
}
