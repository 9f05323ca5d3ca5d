//! Surfaces: `sample_scene`, the distance and material at the hit, and one function per
//! material the scene paints with.

use std::collections::{BTreeSet, HashMap};

use sdfc_ir::Texture;
use sdfc_ir::edges::Pick;
use sdfc_ir::expr::BinOp;
use sdfc_ir::node::{N, Node};

use super::body::{Body, Slot};
use super::context::{Ctx, lit3};
use super::distance::{Distances, edge, grid_args, grid_comment, signed};
use super::module::Helper;
use super::space::{post, space};
use crate::ast::{Ex, Function, St, Ty};
use crate::prelude::Name;

/// Generates `sample_scene`, collecting the materials it calls.
pub struct Surfaces<'a, 'p> {
    /// Distances of the unpainted parts.
    pub d: Distances<'a, 'p>,
    /// The materials called so far.
    pub used: BTreeSet<u32>,
    paint: HashMap<N, bool>,
}

impl<'a, 'p> Surfaces<'a, 'p> {
    /// A generator writing helpers through `d`.
    pub fn new(d: Distances<'a, 'p>) -> Self {
        Surfaces {
            d,
            used: BTreeSet::new(),
            paint: HashMap::new(),
        }
    }

    /// Whether anything below `n` is painted.
    fn has_paint(&mut self, n: N) -> bool {
        if let Some(&v) = self.paint.get(&n) {
            return v;
        }
        let node = self.d.cx.p.graph.node(n);
        let v = matches!(node, Node::Paint { .. })
            || node.children().into_iter().any(|c| self.has_paint(c));
        self.paint.insert(n, v);
        v
    }

    /// The sample (distance and surface) of node `n` at `p`, painted with `material` unless
    /// a node below paints it.
    fn sample(&mut self, b: &mut Body, n: N, p: &Ex, material: u32) -> Ex {
        let cx = self.d.cx;
        if !self.has_paint(n) {
            self.used.insert(material);
            let d = if n == cx.p.root {
                Ex::scene("sdf_scene", vec![p.clone()])
            } else {
                self.d.dist(b, n, p, None)
            };
            return Ex::scene(material_name(cx, material), vec![Ex::var("pw"), d]);
        }
        let node = cx.p.graph.node(n);
        let comment = cx.origin(n);
        if let Some(g) = cx.grid(n) {
            // The nearest instance's material through the grid, then the other children.
            let f = self.grid_sample_function(g, material);
            let mut acc = Ex::scene(f, vec![p.clone(), Ex::var("pw")]);
            for &r in &cx.p.grids[g].1.rest {
                let s = self.sample(b, r, p, material);
                acc = Ex::prelude(Name::SampleUnion, vec![acc, s]);
            }
            return b.bind(Slot::Sample, acc, comment);
        }
        let value = match node {
            Node::Paint { material, child } => return self.sample(b, *child, p, *material),
            Node::Def { child, .. } => return self.sample(b, *child, p, material),
            Node::Repeat { child, .. }
            | Node::RepeatLimited { child, .. }
            | Node::RepeatPolar { child, .. }
                if sdfc_ir::node::has_neighbours(node) =>
            {
                // Shade the nearest copy: pick its cell by distance, then sample it once.
                let (cells, f) = self.d.cells(b, n, p, None);
                let mut best: Option<(Ex, Ex)> = None;
                for q in cells {
                    let d = b.bind(Slot::Distance, Ex::scene(f.clone(), vec![q.clone()]), None);
                    best = Some(match best {
                        None => (q, d),
                        Some((bq, bd)) => {
                            let nearer =
                                Ex::prelude(Name::NearerPoint, vec![bq, bd.clone(), q, d.clone()]);
                            let nq = b.bind(Slot::Point, nearer, None);
                            let nd = b.bind(Slot::Distance, Ex::call("min", vec![bd, d]), None);
                            (nq, nd)
                        }
                    });
                }
                let q = best.expect("at least the own cell").0;
                return self.sample(b, *child, &q, material);
            }
            Node::Union(c) | Node::Intersection(c) | Node::Difference(c) => {
                let f = match node {
                    Node::Union(_) => Name::SampleUnion,
                    Node::Intersection(_) => Name::SampleIntersection,
                    _ => Name::SampleDifference,
                };
                b.chain(
                    self,
                    Slot::Sample,
                    c,
                    |g, b, &child| g.sample(b, child, p, material),
                    |acc, s| Ex::prelude(f, vec![acc, s]),
                )
            }
            Node::SmoothUnion { k, children }
            | Node::SmoothIntersection { k, children }
            | Node::SmoothDifference { k, children } => {
                let (sa, sb) = match node {
                    Node::SmoothUnion { .. } => (1.0, 1.0),
                    Node::SmoothIntersection { .. } => (-1.0, -1.0),
                    _ => (-1.0, 1.0),
                };
                let k = cx.e(*k);
                let mut acc = self.sample(b, children[0], p, material);
                for &c in &children[1..] {
                    let s = self.sample(b, c, p, material);
                    acc = Ex::prelude(
                        Name::SampleSmooth,
                        vec![acc, s, k.clone(), Ex::F(sa), Ex::F(sb)],
                    );
                }
                acc
            }
            Node::SmoothBlend {
                op,
                kind,
                k,
                children,
            } => {
                let ((sa, sb), k) = (op.signs(), cx.e(*k));
                let f = super::distance::smooth_name(*kind);
                // Each sample is read twice: once for its distance, once blended.
                let atom = |b: &mut Body, s: Ex| {
                    if s.is_atom() {
                        s
                    } else {
                        b.bind(Slot::Sample, s, None)
                    }
                };
                let mut acc = self.sample(b, children[0], p, material);
                for &c in &children[1..] {
                    let a = atom(b, acc);
                    let s = self.sample(b, c, p, material);
                    let s = atom(b, s);
                    let m = Ex::prelude(
                        f,
                        vec![
                            signed(sa, a.clone().member("d")),
                            signed(sb, s.clone().member("d")),
                            k.clone(),
                        ],
                    );
                    acc = Ex::prelude(Name::SampleBlend, vec![a, s, m, Ex::F(sa)]);
                }
                acc
            }
            Node::Edge { op, r, s, children } => {
                let (r, s) = (cx.e(*r), s.map(|s| cx.e(s)));
                let pick = match op.pick() {
                    Pick::Union => Name::SampleUnion,
                    Pick::Intersection => Name::SampleIntersection,
                    Pick::Difference => Name::SampleDifference,
                };
                let mut acc = self.sample(b, children[0], p, material);
                for &c in &children[1..] {
                    let a = if acc.is_atom() {
                        acc
                    } else {
                        b.bind(Slot::Sample, acc, None)
                    };
                    let s2 = self.sample(b, c, p, material);
                    let s2 = if s2.is_atom() {
                        s2
                    } else {
                        b.bind(Slot::Sample, s2, None)
                    };
                    let d = edge(*op, a.clone().member("d"), s2.clone().member("d"), &r, &s);
                    let picked = Ex::prelude(pick, vec![a, s2]);
                    acc = Ex::prelude(Name::WithDistance, vec![picked, d]);
                }
                acc
            }
            _ => {
                let (q, child) = space(cx, b, n, p).expect("every non-leaf node maps space");
                let s = self.sample(b, child, &q, material);
                let s = if s.is_atom() {
                    s
                } else {
                    b.bind(Slot::Sample, s, None)
                };
                let d = post(cx, n, p, s.clone().member("d"));
                if d == s.clone().member("d") {
                    return s;
                }
                Ex::prelude(Name::WithDistance, vec![s, d])
            }
        };
        b.bind(Slot::Sample, value, comment)
    }

    /// `sample_gridN(p, pw)`: baked grid `g`'s sample at its local point `p` (world point
    /// `pw`), painted with its nearest instance's material, `inherited` where that has none.
    fn grid_sample_function(&mut self, g: usize, inherited: u32) -> String {
        let cx = self.d.cx;
        let grid = &cx.p.grids[g].1;
        let nearest = Ex::prelude(Name::GridNearest, grid_args(Ex::var("p"), g));
        let mut body = vec![St::Let {
            name: "g".into(),
            ty: Ty::Vec2,
            value: nearest,
            comment: Some(format!("{}; y: its material code", grid_comment(cx, g))),
        }];
        let codes = crate::grid::codes(grid);
        let mut sample = |code: u32| {
            let m = code.checked_sub(1).unwrap_or(inherited);
            self.used.insert(m);
            Ex::scene(
                material_name(cx, m),
                vec![Ex::var("pw"), Ex::var("g").member("x")],
            )
        };
        let (last, first) = codes.split_last().expect("a grid has instances");
        for &code in first {
            body.push(St::IfLess {
                lhs: Ex::var("g").member("y"),
                rhs: Ex::F(code as f32 + 0.5),
                then: vec![St::Return(sample(code))],
                otherwise: vec![],
            });
        }
        body.push(St::Return(sample(*last)));
        let (name, _) = self.d.module.name_helper(Helper::Grid);
        let f = Function {
            doc: vec![format!(
                "Baked grid {g}'s sample: its nearest instance's distance and material."
            )],
            name: name.clone(),
            params: vec![("p".into(), Ty::Vec3), ("pw".into(), Ty::Vec3)],
            ret: Ty::Sample,
            body,
        };
        self.d.module.add_helper(Helper::Grid, None, f);
        name
    }

    /// `sample_scene(pw)`.
    pub fn sample_function(&mut self) -> Function {
        let mut b = Body::default();
        let root = self.d.cx.p.root;
        let value = self.sample(&mut b, root, &Ex::var("pw"), 0);
        b.stmts.push(St::Return(value));
        Function {
            doc: vec!["The scene's distance and surface at world point pw, evaluated once per pixel at the hit.".into()],
            name: "sample_scene".into(),
            params: vec![("pw".into(), Ty::Vec3)],
            ret: Ty::Sample,
            body: b.stmts,
        }
    }
}

fn material_name(cx: &Ctx, m: u32) -> String {
    format!("material_{}", cx.material_ident(m))
}

/// `material_NAME(pw, d)`: material `m`'s sample at world point `pw` and distance `d`.
pub fn material_function(cx: &Ctx, m: u32) -> Function {
    let mat = &cx.p.materials[m as usize];
    let filter = cx.p.settings.finish.texture_filter;
    let mut body = vec![];
    let albedo = match &mat.texture {
        None => lit3(mat.color),
        Some(Texture::DistanceBands {
            def,
            from,
            to,
            period,
            every,
            width,
            line,
        }) => {
            let to_def = |at: Ex| Ex::scene(cx.def_name(*def), vec![at]);
            body.push(St::Let {
                name: "to_def".into(),
                ty: Ty::F32,
                value: to_def(Ex::var("pw")),
                comment: Some(format!("distance to \"{}\"", cx.p.defs[*def].name)),
            });
            let mut args = vec![
                Ex::var("to_def"),
                lit3(*from),
                lit3(*to),
                Ex::F(*period),
                Ex::F(*every),
                Ex::F(*width),
                lit3(*line),
            ];
            if filter {
                // How much the distance changes across the pixel's footprint.
                let change = |side: Name| {
                    let at = Ex::bin(BinOp::Add, Ex::var("pw"), Ex::var(side.as_str()));
                    let diff = Ex::bin(BinOp::Sub, to_def(at), Ex::var("to_def"));
                    Ex::call("abs", vec![diff])
                };
                let spread = Ex::bin(
                    BinOp::Add,
                    change(Name::FootprintX),
                    change(Name::FootprintY),
                );
                body.push(St::Let {
                    name: "spread".into(),
                    ty: Ty::F32,
                    value: spread,
                    comment: Some("the distances the pixel spans".into()),
                });
                args.insert(1, Ex::var("spread"));
                Ex::prelude(Name::DistanceBandsFiltered, args)
            } else {
                Ex::prelude(Name::DistanceBands, args)
            }
        }
        Some(Texture::Checker { size, other }) if filter => {
            let side = |n: Name| Ex::call("abs", vec![Ex::var(n.as_str())]);
            let extent = Ex::bin(BinOp::Add, side(Name::FootprintX), side(Name::FootprintY));
            Ex::prelude(
                Name::CheckerFiltered,
                vec![
                    Ex::var("pw"),
                    extent,
                    Ex::F(*size),
                    lit3(mat.color),
                    lit3(*other),
                ],
            )
        }
        Some(Texture::Checker { size, other }) => Ex::prelude(
            Name::Checker,
            vec![Ex::var("pw"), Ex::F(*size), lit3(mat.color), lit3(*other)],
        ),
    };
    body.push(St::Return(Ex::prelude(
        Name::Sample,
        vec![
            Ex::var("d"),
            albedo,
            Ex::F(mat.ambient),
            Ex::F(mat.diffuse),
            Ex::F(mat.specular),
            Ex::F(mat.shininess),
            Ex::F(mat.reflectance),
        ],
    )));
    Function {
        doc: vec![format!(
            "Material \"{}\": albedo, ambient, diffuse, specular, shininess, reflectance.",
            mat.name
        )],
        name: material_name(cx, m),
        params: vec![("pw".into(), Ty::Vec3), ("d".into(), Ty::F32)],
        ret: Ty::Sample,
        body,
    }
}
