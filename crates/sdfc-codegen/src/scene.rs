//! Generates the scene's own functions from the IR: one distance function per definition,
//! the scene's distance and sample functions, materials, lights, background and constants.

use std::collections::{BTreeSet, HashMap};

use sdfc_ir::expr::{BinOp, E, ENode, Func, V3};
use sdfc_ir::node::{N, Node};
use sdfc_ir::{Background, LightKind, Program, Shadow, Texture};

use crate::ast::{Const, Ex, Function, St, Ty};

/// Everything generated for one scene, language-neutral.
pub struct SceneCode {
    /// Module constants.
    pub consts: Vec<Const>,
    /// Functions before the prelude's march (distances, materials, sample).
    pub early: Vec<Function>,
    /// Functions after the prelude's lighting helpers (lights, background).
    pub late: Vec<Function>,
    /// The prelude variants the program's accelerations select.
    pub tags: [&'static str; 3],
}

/// Builds the scene's functions.
pub fn generate(p: &Program) -> SceneCode {
    let mut g = Gen {
        p,
        names: HashMap::new(),
        parts: Default::default(),
        parts_done: Default::default(),
        bounded_fns: Default::default(),
        cell_fns: Default::default(),
    };
    g.name_defs();
    let mut early = vec![];
    let mut push = |f: Function, g: &Gen| {
        let mut parts = g.parts.borrow_mut();
        g.parts_done.set(g.parts_done.get() + parts.len());
        early.append(&mut parts);
        early.push(f);
    };
    for def in g.def_order() {
        push(g.def_function(def), &g);
    }
    push(g.scene_function(), &g);
    let tags = crate::prelude::tags(&p.accel);
    if tags.contains(&"fast") || tags.contains(&"exit") {
        push(g.span_function(), &g);
        push(g.planes_function(), &g);
    }
    let mut used_materials = BTreeSet::new();
    let sample = g.sample_function(&mut used_materials);
    let materials: Vec<Function> = used_materials
        .into_iter()
        .map(|m| g.material_function(m))
        .collect();
    for m in materials {
        push(m, &g);
    }
    push(sample, &g);
    let late = vec![g.lights_function(), g.background_function()];
    SceneCode {
        consts: g.consts(),
        early,
        late,
        tags,
    }
}

struct Gen<'a> {
    p: &'a Program,
    names: HashMap<usize, String>,
    /// Helper functions split off large unions, emitted before the function that calls them.
    parts: std::cell::RefCell<Vec<Function>>,
    /// How many helper functions were already emitted (for unique names).
    parts_done: std::cell::Cell<usize>,
    /// The functions of unions with bounded children, by node and enclosing definition.
    bounded_fns: std::cell::RefCell<HashMap<(N, Option<usize>), String>>,
    /// The distance functions of repeated children evaluated in several cells, by child and
    /// enclosing definition.
    cell_fns: std::cell::RefCell<HashMap<(N, Option<usize>), String>>,
}

/// Variable numbering and statements of the function being built.
struct Body {
    stmts: Vec<St>,
    next_p: usize,
    next_d: usize,
    next_s: usize,
}

impl Body {
    fn new() -> Self {
        Body {
            stmts: vec![],
            next_p: 0,
            next_d: 0,
            next_s: 0,
        }
    }

    fn bind(&mut self, prefix: char, ty: Ty, value: Ex, comment: Option<String>) -> Ex {
        let counter = match prefix {
            'p' => &mut self.next_p,
            'd' => &mut self.next_d,
            _ => &mut self.next_s,
        };
        *counter += 1;
        let name = format!("{prefix}{counter}");
        self.stmts.push(St::Let {
            name: name.clone(),
            ty,
            value,
            comment,
        });
        Ex::Var(name)
    }
}

fn ident(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect()
}

fn swizzle(p: Ex, axis: u8) -> Ex {
    match axis {
        0 => p.member("yxz"),
        2 => p.member("xzy"),
        _ => p,
    }
}

const COMPONENTS: [&str; 3] = ["x", "y", "z"];

impl Gen<'_> {
    fn name_defs(&mut self) {
        let mut taken: BTreeSet<String> = ["scene".to_string()].into();
        for (i, d) in self.p.defs.iter().enumerate() {
            let mut name = format!("sdf_{}", ident(&d.name));
            if !taken.insert(name.clone()) {
                name = format!("{name}_{i}");
                taken.insert(name.clone());
            }
            self.names.insert(i, name);
        }
    }

    /// Definitions reachable from the root or a texture, dependencies first.
    fn def_order(&self) -> Vec<usize> {
        let mut order = vec![];
        let mut seen = BTreeSet::new();
        let mut visited = BTreeSet::new();
        let mut roots = vec![self.p.root];
        for m in self.reachable_materials() {
            if let Some(Texture::DistanceBands { def, .. }) = &self.p.materials[m as usize].texture
            {
                roots.push(self.p.defs[*def].node);
            }
        }
        for r in roots {
            self.visit_defs(r, &mut seen, &mut visited, &mut order);
        }
        order
    }

    fn visit_defs(
        &self,
        n: N,
        seen: &mut BTreeSet<usize>,
        visited: &mut BTreeSet<N>,
        order: &mut Vec<usize>,
    ) {
        if !visited.insert(n) {
            return;
        }
        let node = self.p.graph.node(n);
        for c in node.children() {
            self.visit_defs(c, seen, visited, order);
        }
        if let Node::Def { def, .. } = node
            && seen.insert(*def as usize)
        {
            order.push(*def as usize);
        }
    }

    fn reachable_materials(&self) -> BTreeSet<u32> {
        let mut out = BTreeSet::new();
        let mut stack = vec![self.p.root];
        let mut seen = BTreeSet::new();
        while let Some(n) = stack.pop() {
            if seen.insert(n) {
                if let Node::Paint { material, .. } = self.p.graph.node(n) {
                    out.insert(*material);
                }
                stack.extend(self.p.graph.node(n).children());
            }
        }
        out
    }

    fn origin(&self, n: N) -> Option<String> {
        self.p
            .origins
            .get(&n)
            .map(|o| format!("{}, line {}", o.kind, o.line))
    }

    fn e(&self, e: E) -> Ex {
        match self.p.pool.node(e) {
            ENode::Const(b) => Ex::F(f32::from_bits(*b)),
            ENode::Time => Ex::Time,
            ENode::Neg(a) => match self.e(*a) {
                Ex::F(v) => Ex::F(-v),
                x => Ex::Neg(Box::new(x)),
            },
            ENode::Bin(op, a, b) => Ex::bin(*op, self.e(*a), self.e(*b)),
            ENode::Call(f, args) => {
                let name = if *f == Func::Mod { "mod_f" } else { f.name() };
                Ex::call(name, args.iter().map(|&a| self.e(a)).collect())
            }
        }
    }

    fn v(&self, v: V3) -> Ex {
        Ex::vec3(self.e(v[0]), self.e(v[1]), self.e(v[2]))
    }

    fn is(&self, e: E, v: f32) -> bool {
        self.p.pool.is(e, v)
    }

    /// `sum_k m[r][k] * p.k + t[r]`, skipping zero terms.
    fn row(&self, m: &[E; 9], t: &V3, r: usize, p: &Ex) -> Ex {
        let mut acc: Option<Ex> = None;
        let push = |term: Ex, acc: &mut Option<Ex>| {
            *acc = Some(match acc.take() {
                None => term,
                Some(Ex::F(0.0)) => term,
                Some(a) => match term {
                    Ex::Neg(inner) => Ex::bin(BinOp::Sub, a, *inner),
                    Ex::F(v) if v < 0.0 => Ex::bin(BinOp::Sub, a, Ex::F(-v)),
                    term => Ex::bin(BinOp::Add, a, term),
                },
            });
        };
        for k in 0..3 {
            let coef = m[r * 3 + k];
            if self.is(coef, 0.0) {
                continue;
            }
            let pk = p.clone().member(COMPONENTS[k]);
            let term = if self.is(coef, 1.0) {
                pk
            } else if self.is(coef, -1.0) {
                Ex::Neg(Box::new(pk))
            } else {
                Ex::bin(BinOp::Mul, self.e(coef), pk)
            };
            push(term, &mut acc);
        }
        if !self.is(t[r], 0.0) {
            push(self.e(t[r]), &mut acc);
        }
        acc.unwrap_or(Ex::F(0.0))
    }

    fn transform_point(&self, m: &[E; 9], t: &V3, p: &Ex) -> Ex {
        const ID: [f32; 9] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        if m.iter().zip(ID).all(|(&e, v)| self.is(e, v)) {
            // A translation reads best as p - offset.
            let offset = t.map(|e| {
                self.p
                    .pool
                    .constant(e)
                    .map(|v| Ex::F(-v))
                    .unwrap_or_else(|| Ex::Neg(Box::new(self.e(e))))
            });
            let [x, y, z] = offset;
            return Ex::bin(BinOp::Sub, p.clone(), Ex::vec3(x, y, z));
        }
        Ex::vec3(
            self.row(m, t, 0, p),
            self.row(m, t, 1, p),
            self.row(m, t, 2, p),
        )
    }

    /// The point a single-child node's child sees, bound to a variable when non-trivial.
    fn space(&self, b: &mut Body, n: N, p: &Ex) -> Option<(Ex, N)> {
        let comment = self.origin(n);
        let node = self.p.graph.node(n);
        let (q, child) = match node {
            Node::Transform { m, t, child } => (self.transform_point(m, t, p), *child),
            Node::Scale { s, child } => (Ex::bin(BinOp::Div, p.clone(), self.e(*s)), *child),
            Node::Stretch { s, child } => (Ex::bin(BinOp::Div, p.clone(), self.v(*s)), *child),
            Node::Repeat { period, child, .. } => {
                let c = |i: usize| {
                    if self.is(period[i], 0.0) {
                        p.clone().member(COMPONENTS[i])
                    } else {
                        Ex::call(
                            "repeat_axis",
                            vec![p.clone().member(COMPONENTS[i]), self.e(period[i])],
                        )
                    }
                };
                (Ex::vec3(c(0), c(1), c(2)), *child)
            }
            Node::RepeatLimited {
                period,
                count,
                child,
                ..
            } => {
                let c = |i: usize| {
                    if count[i] <= 1 {
                        p.clone().member(COMPONENTS[i])
                    } else {
                        Ex::call(
                            "repeat_limited_axis",
                            vec![
                                p.clone().member(COMPONENTS[i]),
                                self.e(period[i]),
                                Ex::F(count[i] as f32),
                            ],
                        )
                    }
                };
                (Ex::vec3(c(0), c(1), c(2)), *child)
            }
            Node::Mirror { axes, child } => {
                let c = |i: usize| {
                    let pc = p.clone().member(COMPONENTS[i]);
                    if axes[i] {
                        Ex::call("abs", vec![pc])
                    } else {
                        pc
                    }
                };
                (Ex::vec3(c(0), c(1), c(2)), *child)
            }
            Node::Twist {
                axis,
                rate,
                curve,
                child,
            } => {
                let a = *axis as usize;
                let u = p.clone().member(COMPONENTS[a]);
                let linear = Ex::bin(BinOp::Mul, self.e(*rate), u.clone());
                let angle = if self.is(*curve, 0.0) {
                    linear
                } else {
                    let quad = Ex::bin(
                        BinOp::Mul,
                        self.e(*curve),
                        Ex::bin(BinOp::Mul, u.clone(), u),
                    );
                    if self.is(*rate, 0.0) {
                        quad
                    } else {
                        Ex::bin(BinOp::Add, linear, quad)
                    }
                };
                (self.rotated_across(b, p, a, angle, comment.clone()), *child)
            }
            Node::Taper {
                axis,
                base,
                rate,
                child,
            } => {
                let a = *axis as usize;
                let f = Ex::bin(
                    BinOp::Add,
                    self.e(*base),
                    Ex::bin(BinOp::Mul, self.e(*rate), p.clone().member(COMPONENTS[a])),
                );
                let f = b.bind('d', Ty::F32, f, Some("taper factor".into()));
                let c = |i: usize| {
                    let pc = p.clone().member(COMPONENTS[i]);
                    if i == a {
                        pc
                    } else {
                        Ex::bin(BinOp::Mul, pc, f.clone())
                    }
                };
                (Ex::vec3(c(0), c(1), c(2)), *child)
            }
            Node::Bend { rate, child } => {
                let angle = Ex::bin(BinOp::Mul, self.e(*rate), p.clone().member("x"));
                (self.rotated_across(b, p, 2, angle, comment.clone()), *child)
            }
            Node::Round { child, .. }
            | Node::Onion { child, .. }
            | Node::Corrected { child, .. }
            | Node::Bounded { child, .. }
            | Node::Paint { child, .. }
            | Node::Def { child, .. } => return Some((p.clone(), *child)),
            _ => return None,
        };
        let q = if q.is_atom() {
            q
        } else {
            b.bind('p', Ty::Vec3, q, comment)
        };
        Some((q, child))
    }

    /// `p` with its two coordinates across axis `a` rotated by `angle`.
    fn rotated_across(
        &self,
        b: &mut Body,
        p: &Ex,
        a: usize,
        angle: Ex,
        comment: Option<String>,
    ) -> Ex {
        let (i, j) = ((a + 1) % 3, (a + 2) % 3);
        let pair: &'static str = match (i, j) {
            (1, 2) => "yz",
            (2, 0) => "zx",
            _ => "xy",
        };
        let r = b.bind(
            'p',
            Ty::Vec2,
            Ex::call("rotate_2d", vec![p.clone().member(pair), angle]),
            comment,
        );
        let mut c = [
            p.clone().member("x"),
            p.clone().member("y"),
            p.clone().member("z"),
        ];
        c[i] = r.clone().member("x");
        c[j] = r.member("y");
        let [x, y, z] = c;
        Ex::vec3(x, y, z)
    }

    /// Post-processing of a single-child node's distance.
    fn post(&self, n: N, p: &Ex, d: Ex) -> Ex {
        match self.p.graph.node(n) {
            Node::Scale { s, .. } => Ex::bin(BinOp::Mul, d, self.e(*s)),
            Node::Stretch { s, .. } => {
                let min = self
                    .p
                    .pool
                    .constant(s[0])
                    .zip(self.p.pool.constant(s[1]))
                    .zip(self.p.pool.constant(s[2]))
                    .map(|((a, b), c)| a.min(b).min(c));
                let m = match min {
                    Some(v) => Ex::F(v),
                    None => Ex::call(
                        "min",
                        vec![
                            self.e(s[0]),
                            Ex::call("min", vec![self.e(s[1]), self.e(s[2])]),
                        ],
                    ),
                };
                Ex::bin(BinOp::Mul, d, m)
            }
            Node::Round { r, .. } => Ex::bin(BinOp::Sub, d, self.e(*r)),
            Node::Onion { t, .. } => Ex::bin(BinOp::Sub, Ex::call("abs", vec![d]), self.e(*t)),
            Node::Corrected {
                lc,
                lo,
                hi,
                radius,
                child,
            } => {
                let (centre, half) = sdfc_ir::node::box_centre_half(*lo, *hi);
                let v = |a: [f32; 3]| Ex::vec3(Ex::F(a[0]), Ex::F(a[1]), Ex::F(a[2]));
                let local = if centre == [0.0; 3] {
                    p.clone()
                } else {
                    Ex::bin(BinOp::Sub, p.clone(), v(centre))
                };
                let warp = self.p.graph.node(*child);
                let axis = sdfc_ir::node::warp_axis(warp).expect("lowering corrects only warps");
                let mut args = vec![d, Ex::F(f32::from_bits(*lc))];
                args.extend(self.stretch(warp, p));
                let bounds = Ex::call(
                    "max",
                    vec![
                        Ex::call("sd_box", vec![local.clone(), v(half)]),
                        Ex::call(
                            "sd_cylinder",
                            vec![
                                swizzle(local, axis),
                                Ex::F(f32::from_bits(*radius)),
                                Ex::F(half[axis as usize]),
                            ],
                        ),
                    ],
                );
                Ex::call("max", vec![bounds, Ex::call("warp_bound", args)])
            }
            _ => d,
        }
    }

    /// `d0, d1, alpha, beta, rho` of a warp's stretch at `p`, as `sdfc_ir::lipschitz::Stretch::of`
    /// computes them on the CPU.
    fn stretch(&self, warp: &Node, p: &Ex) -> Vec<Ex> {
        let abs = |e: Ex| match e {
            Ex::F(v) => Ex::F(v.abs()),
            e => Ex::call("abs", vec![e]),
        };
        let across = |a: usize| {
            let pair = ["yz", "zx", "xy"][a];
            Ex::call("length", vec![p.clone().member(pair)])
        };
        // `c * u + k`, leaving out what is zero.
        let affine = |k: E, c: E, u: Ex| {
            if self.is(c, 0.0) {
                self.e(k)
            } else {
                let cu = Ex::bin(BinOp::Mul, self.e(c), u);
                if self.is(k, 0.0) {
                    cu
                } else {
                    Ex::bin(BinOp::Add, self.e(k), cu)
                }
            }
        };
        match *warp {
            Node::Twist {
                axis, rate, curve, ..
            } => {
                let a = axis as usize;
                let u = p.clone().member(COMPONENTS[a]);
                let twice = Ex::bin(BinOp::Mul, Ex::F(2.0), u);
                let beta = match self.e(curve) {
                    Ex::F(c) => Ex::F(2.0 * c.abs()),
                    c => Ex::bin(BinOp::Mul, Ex::F(2.0), abs(c)),
                };
                vec![
                    Ex::F(1.0),
                    Ex::F(0.0),
                    abs(affine(rate, curve, twice)),
                    beta,
                    across(a),
                ]
            }
            Node::Taper {
                axis, base, rate, ..
            } => {
                let a = axis as usize;
                let u = p.clone().member(COMPONENTS[a]);
                vec![
                    abs(affine(base, rate, u)),
                    abs(self.e(rate)),
                    abs(self.e(rate)),
                    Ex::F(0.0),
                    across(a),
                ]
            }
            Node::Bend { rate, .. } => {
                let k = abs(self.e(rate));
                vec![
                    Ex::bin(
                        BinOp::Add,
                        Ex::F(1.0),
                        Ex::bin(BinOp::Mul, k.clone(), across(2)),
                    ),
                    k,
                    Ex::F(0.0),
                    Ex::F(0.0),
                    Ex::F(0.0),
                ]
            }
            _ => unreachable!("lowering corrects only warps"),
        }
    }

    fn leaf(&self, n: N, p: &Ex) -> Option<Ex> {
        Some(match self.p.graph.node(n) {
            Node::Sphere { r } => Ex::call("sd_sphere", vec![p.clone(), self.e(*r)]),
            Node::Box { h } => Ex::call("sd_box", vec![p.clone(), self.v(*h)]),
            Node::CheapBox { h } => Ex::call("sd_cheap_box", vec![p.clone(), self.v(*h)]),
            Node::RoundBox { h, r } => {
                Ex::call("sd_round_box", vec![p.clone(), self.v(*h), self.e(*r)])
            }
            Node::Plane { n, d } => Ex::call("sd_plane", vec![p.clone(), self.v(*n), self.e(*d)]),
            Node::Torus { major, minor, axis } => Ex::call(
                "sd_torus",
                vec![swizzle(p.clone(), *axis), self.e(*major), self.e(*minor)],
            ),
            Node::Cylinder { r, h, axis } => Ex::call(
                "sd_cylinder",
                vec![swizzle(p.clone(), *axis), self.e(*r), self.e(*h)],
            ),
            Node::Capsule { r, h, axis } => Ex::call(
                "sd_capsule",
                vec![swizzle(p.clone(), *axis), self.e(*r), self.e(*h)],
            ),
            Node::Ellipsoid { radii } => Ex::call("sd_ellipsoid", vec![p.clone(), self.v(*radii)]),
            _ => return None,
        })
    }

    /// The distance of node `n` at point `p`, emitting statements into `b`.
    fn dist(&self, b: &mut Body, n: N, p: &Ex, own_def: Option<usize>) -> Ex {
        let node = self.p.graph.node(n);
        if let Node::Def { def, child } = node {
            if own_def == Some(*def as usize) {
                return self.dist(b, *child, p, own_def);
            }
            return Ex::call(self.names[&(*def as usize)].clone(), vec![p.clone()]);
        }
        if let Some(leaf) = self.leaf(n, p) {
            return leaf;
        }
        let comment = self.origin(n);
        let nary = |b: &mut Body, c: &[N], f: &dyn Fn(Ex, Ex) -> Ex| {
            let mut acc = self.dist(b, c[0], p, own_def);
            for (i, &child) in c[1..].iter().enumerate() {
                let d = self.dist(b, child, p, own_def);
                acc = f(acc, d);
                // Long unions become a flat run of bindings, not one deeply nested expression.
                if i % CHAIN == CHAIN - 1 && i + 2 < c.len() {
                    acc = b.bind('d', Ty::F32, acc, None);
                }
            }
            acc
        };
        let value = match node {
            Node::Union(c) if self.has_bounded(c) => {
                let name = self.bounded_union(n, c, own_def);
                Ex::call(name, vec![p.clone(), Ex::F(FAR)])
            }
            Node::Union(c) if c.len() > PART => {
                // A union of many children is split into helper functions of PART children,
                // which keeps every function small for naga and for GPU compilers.
                let calls: Vec<Ex> = c
                    .chunks(PART)
                    .map(|chunk| self.part(chunk, p, own_def))
                    .collect();
                let mut acc = calls[0].clone();
                for (i, call) in calls[1..].iter().enumerate() {
                    acc = Ex::call("min", vec![acc, call.clone()]);
                    if i % CHAIN == CHAIN - 1 && i + 2 < calls.len() {
                        acc = b.bind('d', Ty::F32, acc, None);
                    }
                }
                return b.bind('d', Ty::F32, acc, comment);
            }
            Node::Repeat { near, .. } | Node::RepeatLimited { near, .. }
                if near.contains(&true) =>
            {
                let (cells, f) = self.cells(b, n, p, own_def);
                let mut acc: Option<Ex> = None;
                for q in cells {
                    let d = Ex::call(f.clone(), vec![q]);
                    acc = Some(match acc {
                        None => d,
                        Some(a) => Ex::call("min", vec![a, d]),
                    });
                }
                acc.expect("at least the own cell")
            }
            Node::Union(c) => nary(b, c, &|a, d| Ex::call("min", vec![a, d])),
            Node::Intersection(c) => nary(b, c, &|a, d| Ex::call("max", vec![a, d])),
            Node::Difference(c) => {
                nary(b, c, &|a, d| Ex::call("max", vec![a, Ex::Neg(Box::new(d))]))
            }
            Node::SmoothUnion { k, children } => nary(b, children, &|a, d| {
                Ex::call("smooth_min", vec![a, d, self.e(*k)]).member("x")
            }),
            Node::SmoothIntersection { k, children } => nary(b, children, &|a, d| {
                Ex::Neg(Box::new(
                    Ex::call(
                        "smooth_min",
                        vec![Ex::Neg(Box::new(a)), Ex::Neg(Box::new(d)), self.e(*k)],
                    )
                    .member("x"),
                ))
            }),
            Node::SmoothDifference { k, children } => nary(b, children, &|a, d| {
                Ex::Neg(Box::new(
                    Ex::call("smooth_min", vec![Ex::Neg(Box::new(a)), d, self.e(*k)]).member("x"),
                ))
            }),
            _ => {
                let (q, child) = self.space(b, n, p).expect("every non-leaf node maps space");
                let d = self.dist(b, child, &q, own_def);
                let out = self.post(n, p, d);
                if out.is_atom() {
                    return out;
                }
                out
            }
        };
        if value.is_atom() {
            return value;
        }
        b.bind('d', Ty::F32, value, comment)
    }

    /// A repetition with neighbour axes: the points its child is evaluated at (the own
    /// cell's, and each combination with the neighbouring cell on the point's side, in the
    /// CPU evaluator's order) and the name of the child's distance function.
    fn cells(&self, b: &mut Body, n: N, p: &Ex, own_def: Option<usize>) -> (Vec<Ex>, String) {
        let (own, child) = self.space(b, n, p).expect("a repetition maps space");
        let node = self.p.graph.node(n);
        let (near, child_fn) = match node {
            Node::Repeat { near, .. } | Node::RepeatLimited { near, .. } => {
                (*near, self.cell_function(child, own_def))
            }
            _ => unreachable!("only repetitions have cells"),
        };
        let axes: Vec<usize> = (0..3).filter(|&i| near[i]).collect();
        let neighbour: Vec<Ex> = axes
            .iter()
            .map(|&i| {
                let value = match node {
                    Node::RepeatLimited { period, count, .. } => Ex::call(
                        "repeat_limited_near",
                        vec![
                            p.clone().member(COMPONENTS[i]),
                            self.e(period[i]),
                            Ex::F(count[i] as f32),
                        ],
                    ),
                    Node::Repeat { period, .. } => Ex::call(
                        "repeat_near",
                        vec![own.clone().member(COMPONENTS[i]), self.e(period[i])],
                    ),
                    _ => unreachable!(),
                };
                b.bind('d', Ty::F32, value, Some("the neighbouring cell".into()))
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
    fn cell_function(&self, child: N, own_def: Option<usize>) -> String {
        if let Node::Def { def, .. } = self.p.graph.node(child)
            && own_def != Some(*def as usize)
        {
            return self.names[&(*def as usize)].clone();
        }
        if let Some(name) = self.cell_fns.borrow().get(&(child, own_def)) {
            return name.clone();
        }
        let mut b = Body::new();
        let value = self.dist(&mut b, child, &Ex::var("p"), own_def);
        b.stmts.push(St::Return(value));
        let index = self.cell_fns.borrow().len();
        let name = format!("sdf_cell{index}");
        self.parts.borrow_mut().push(Function {
            doc: vec![format!(
                "A repeated shape ({}), evaluated in its own cell and the neighbouring ones.",
                self.origin(child).unwrap_or_else(|| "child".into())
            )],
            name: name.clone(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        });
        self.cell_fns
            .borrow_mut()
            .insert((child, own_def), name.clone());
        name
    }

    fn has_bounded(&self, children: &[N]) -> bool {
        children
            .iter()
            .any(|&c| matches!(self.p.graph.node(c), Node::Bounded { .. }))
    }

    /// The function `fn(p, best) -> f32` for union `n`: `min(best, union)`, where each
    /// bounded child is computed only while its box is nearer than the best distance so far.
    fn bounded_union(&self, n: N, children: &[N], own_def: Option<usize>) -> String {
        if let Some(name) = self.bounded_fns.borrow().get(&(n, own_def)) {
            return name.clone();
        }
        let p = Ex::var("p");
        let best = "dmin".to_string();
        let mut body = vec![St::Var {
            name: best.clone(),
            ty: Ty::F32,
            value: Ex::var("best"),
        }];
        let mut b = Body::new();
        let mut boxes = 0;
        for &c in children {
            let box_var = format!("b{boxes}");
            let Some((box_distance, block)) = self.bounded_block(c, &p, &best, &box_var, own_def)
            else {
                let d = self.dist(&mut b, c, &p, own_def);
                b.stmts.push(St::Assign {
                    name: best.clone(),
                    value: Ex::call("min", vec![Ex::var(&best), d]),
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
                rhs: Ex::var(&best),
                then: block,
                otherwise: vec![],
            });
        }
        body.append(&mut b.stmts);
        body.push(St::Return(Ex::var(&best)));
        let index = self.bounded_fns.borrow().len();
        let name = format!("sdf_bounds{index}");
        self.parts.borrow_mut().push(Function {
            doc: vec![format!(
                "min(best, a union of {} children), skipping the {boxes} boxed ones while their box is farther than the best distance so far.",
                children.len()
            )],
            name: name.clone(),
            params: vec![("p".into(), Ty::Vec3), ("best".into(), Ty::F32)],
            ret: Ty::F32,
            body,
        });
        self.bounded_fns
            .borrow_mut()
            .insert((n, own_def), name.clone());
        name
    }

    /// For a bounded child: the distance to its box, and the block that lowers `best` to
    /// the child's distance, counted as at least the box distance `box_var` (which keeps the
    /// field 1-Lipschitz, so skipping a far box changes nothing).
    fn bounded_block(
        &self,
        c: N,
        p: &Ex,
        best: &str,
        box_var: &str,
        own_def: Option<usize>,
    ) -> Option<(Ex, Vec<St>)> {
        let Node::Bounded { lo, hi, child } = *self.p.graph.node(c) else {
            return None;
        };
        let (centre, half) = sdfc_ir::node::box_centre_half(lo, hi);
        let v = |a: [f32; 3]| Ex::vec3(Ex::F(a[0]), Ex::F(a[1]), Ex::F(a[2]));
        let local = if centre == [0.0; 3] {
            p.clone()
        } else {
            Ex::bin(BinOp::Sub, p.clone(), v(centre))
        };
        let mut inner = Body::new();
        let value = match self.p.graph.node(child) {
            Node::Union(ic) => {
                // min(best, max(b, u)) = max(b, min(best, u)) when b < best.
                let name = self.bounded_union(child, ic, own_def);
                Ex::call(
                    "max",
                    vec![
                        Ex::var(box_var),
                        Ex::call(name, vec![p.clone(), Ex::var(best)]),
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
        Some((Ex::call("sd_box", vec![local, v(half)]), inner.stmts))
    }

    /// A helper function computing the union of `children` at the caller's point `p`.
    fn part(&self, children: &[N], p: &Ex, own_def: Option<usize>) -> Ex {
        let index = self.parts.borrow().len() + self.parts_done.get();
        let name = format!("sdf_part{index}");
        let mut b = Body::new();
        let q = Ex::var("p");
        let mut acc = self.dist(&mut b, children[0], &q, own_def);
        for (i, &c) in children[1..].iter().enumerate() {
            let d = self.dist(&mut b, c, &q, own_def);
            acc = Ex::call("min", vec![acc, d]);
            if i % CHAIN == CHAIN - 1 && i + 2 < children.len() {
                acc = b.bind('d', Ty::F32, acc, None);
            }
        }
        b.stmts.push(St::Return(acc));
        self.parts.borrow_mut().push(Function {
            doc: vec![format!(
                "Part {index} of a large union: {} of its children.",
                children.len()
            )],
            name: name.clone(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        });
        Ex::call(name, vec![p.clone()])
    }

    fn def_function(&self, def: usize) -> Function {
        let d = &self.p.defs[def];
        let mut b = Body::new();
        let p = Ex::var("p");
        let value = self.dist(&mut b, d.node, &p, Some(def));
        b.stmts.push(St::Return(value));
        let line = self.p.origins.get(&d.node).map(|o| o.line);
        let mut doc = vec![format!(
            "Definition \"{}\"{}.",
            d.name,
            line.map_or(String::new(), |l| format!(
                " ({}:{l})",
                crate::print::comment_text(&self.p.source_path)
            ))
        )];
        doc.extend(self.contains_correction(d.node));
        Function {
            doc,
            name: self.names[&def].clone(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        }
    }

    /// A doc line naming the Lipschitz correction inside `start`'s own body, if any.
    fn contains_correction(&self, start: N) -> Option<String> {
        let mut stack = vec![start];
        let mut seen = BTreeSet::new();
        while let Some(n) = stack.pop() {
            let node = self.p.graph.node(n);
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

    /// `scene_span(ro, rd)`: where a ray is inside the scene's bound.
    fn span_function(&self) -> Function {
        let v = |a: [f32; 3]| Ex::vec3(Ex::F(a[0]), Ex::F(a[1]), Ex::F(a[2]));
        let value = match self.p.span_box() {
            None => Ex::call("empty_span", vec![]),
            Some((lo, hi)) => {
                Ex::call("box_span", vec![Ex::var("ro"), Ex::var("rd"), v(lo), v(hi)])
            }
        };
        Function {
            doc: vec![
                "The part (t_in, t_out) of a ray inside the scene's bound, which no surface leaves.".into(),
            ],
            name: "scene_span".into(),
            params: vec![("ro".into(), Ty::Vec3), ("rd".into(), Ty::Vec3)],
            ret: Ty::Vec2,
            body: vec![St::Return(value)],
        }
    }

    /// `scene_planes(ro, rd)`: where a ray first meets one of the root union's planes.
    fn planes_function(&self) -> Function {
        let v = |a: [f32; 3]| Ex::vec3(Ex::F(a[0]), Ex::F(a[1]), Ex::F(a[2]));
        let mut body = vec![St::Var {
            name: "t".into(),
            ty: Ty::F32,
            value: Ex::F(FAR),
        }];
        for &(n, d) in &self.p.planes {
            body.push(St::Assign {
                name: "t".into(),
                value: Ex::call(
                    "plane_hit",
                    vec![Ex::var("t"), Ex::var("ro"), Ex::var("rd"), v(n), Ex::F(d)],
                ),
            });
        }
        body.push(St::Return(Ex::var("t")));
        Function {
            doc: vec![format!(
                "Where a ray first meets one of the scene's {} planes, exactly (1e30: none).",
                self.p.planes.len()
            )],
            name: "scene_planes".into(),
            params: vec![("ro".into(), Ty::Vec3), ("rd".into(), Ty::Vec3)],
            ret: Ty::F32,
            body,
        }
    }

    fn scene_function(&self) -> Function {
        let mut b = Body::new();
        let p = Ex::var("p");
        let value = self.dist(&mut b, self.p.root, &p, None);
        b.stmts.push(St::Return(value));
        let mut doc = vec![format!(
            "The whole scene's distance bound: {}.",
            crate::print::comment_text(&self.p.name)
        )];
        doc.extend(self.contains_correction(self.p.root));
        Function {
            doc,
            name: "sdf_scene".into(),
            params: vec![("p".into(), Ty::Vec3)],
            ret: Ty::F32,
            body: b.stmts,
        }
    }

    fn has_paint(&self, n: N, memo: &mut HashMap<N, bool>) -> bool {
        if let Some(&v) = memo.get(&n) {
            return v;
        }
        let node = self.p.graph.node(n);
        let v = matches!(node, Node::Paint { .. })
            || node.children().into_iter().any(|c| self.has_paint(c, memo));
        memo.insert(n, v);
        v
    }

    /// The sample (distance and surface) of node `n`.
    fn sample(
        &self,
        b: &mut Body,
        n: N,
        p: &Ex,
        material: u32,
        used: &mut BTreeSet<u32>,
        memo: &mut HashMap<N, bool>,
    ) -> Ex {
        if !self.has_paint(n, memo) {
            used.insert(material);
            let d = if n == self.p.root {
                Ex::call("sdf_scene", vec![p.clone()])
            } else {
                self.dist(b, n, p, None)
            };
            return Ex::call(
                format!("material_{}", self.material_ident(material)),
                vec![Ex::var("pw"), d],
            );
        }
        let node = self.p.graph.node(n);
        let comment = self.origin(n);
        let value = match node {
            Node::Paint { material, child } => {
                return self.sample(b, *child, p, *material, used, memo);
            }
            Node::Def { child, .. } => return self.sample(b, *child, p, material, used, memo),
            Node::Repeat { near, child, .. } | Node::RepeatLimited { near, child, .. }
                if near.contains(&true) =>
            {
                // Shade the nearest copy: pick its cell by distance, then sample it once.
                let (cells, f) = self.cells(b, n, p, None);
                let mut best: Option<(Ex, Ex)> = None;
                for q in cells {
                    let d = b.bind('d', Ty::F32, Ex::call(f.clone(), vec![q.clone()]), None);
                    best = Some(match best {
                        None => (q, d),
                        Some((bq, bd)) => {
                            let nq = b.bind(
                                'p',
                                Ty::Vec3,
                                Ex::call("nearer_point", vec![bq, bd.clone(), q, d.clone()]),
                                None,
                            );
                            (nq, b.bind('d', Ty::F32, Ex::call("min", vec![bd, d]), None))
                        }
                    });
                }
                let q = best.expect("at least the own cell").0;
                return self.sample(b, *child, &q, material, used, memo);
            }
            Node::Union(c) | Node::Intersection(c) | Node::Difference(c) => {
                let f = match node {
                    Node::Union(_) => "sample_union",
                    Node::Intersection(_) => "sample_intersection",
                    _ => "sample_difference",
                };
                let mut acc = self.sample(b, c[0], p, material, used, memo);
                for (i, &child) in c[1..].iter().enumerate() {
                    let s = self.sample(b, child, p, material, used, memo);
                    acc = Ex::call(f, vec![acc, s]);
                    if i % CHAIN == CHAIN - 1 && i + 2 < c.len() {
                        acc = b.bind('s', Ty::Sample, acc, None);
                    }
                }
                acc
            }
            Node::SmoothUnion { k, children }
            | Node::SmoothIntersection { k, children }
            | Node::SmoothDifference { k, children } => {
                let (sa, sb) = match node {
                    Node::SmoothUnion { .. } => (1.0, 1.0),
                    Node::SmoothIntersection { .. } => (-1.0, -1.0),
                    _ => (-1.0, 1.0),
                };
                let mut acc = self.sample(b, children[0], p, material, used, memo);
                for &c in &children[1..] {
                    let s = self.sample(b, c, p, material, used, memo);
                    acc = Ex::call(
                        "sample_smooth",
                        vec![acc, s, self.e(*k), Ex::F(sa), Ex::F(sb)],
                    );
                }
                acc
            }
            _ => {
                let (q, child) = self.space(b, n, p).expect("every non-leaf node maps space");
                let s = self.sample(b, child, &q, material, used, memo);
                let s = if s.is_atom() {
                    s
                } else {
                    b.bind('s', Ty::Sample, s, None)
                };
                let d = self.post(n, p, s.clone().member("d"));
                if d == s.clone().member("d") {
                    return s;
                }
                Ex::call("with_distance", vec![s, d])
            }
        };
        b.bind('s', Ty::Sample, value, comment)
    }

    /// A unique identifier for material `m`: its name, plus its index if an earlier name maps
    /// to the same identifier (`a-b` and `a_b`).
    fn material_ident(&self, m: u32) -> String {
        let base = ident(&self.p.materials[m as usize].name);
        let clash = self.p.materials[..m as usize]
            .iter()
            .any(|o| ident(&o.name) == base);
        if clash { format!("{base}_{m}") } else { base }
    }

    fn sample_function(&self, used: &mut BTreeSet<u32>) -> Function {
        let mut b = Body::new();
        let p = Ex::var("pw");
        let mut memo = HashMap::new();
        let value = self.sample(&mut b, self.p.root, &p, 0, used, &mut memo);
        b.stmts.push(St::Return(value));
        Function {
            doc: vec!["The scene's distance and surface at world point pw, evaluated once per pixel at the hit.".into()],
            name: "sample_scene".into(),
            params: vec![("pw".into(), Ty::Vec3)],
            ret: Ty::Sample,
            body: b.stmts,
        }
    }

    fn material_function(&self, m: u32) -> Function {
        let mat = &self.p.materials[m as usize];
        let c = |v: [f32; 3]| Ex::vec3(Ex::F(v[0]), Ex::F(v[1]), Ex::F(v[2]));
        let mut body = vec![];
        let albedo = match &mat.texture {
            None => c(mat.color),
            Some(Texture::DistanceBands {
                def,
                from,
                to,
                period,
                every,
                width,
                line,
            }) => {
                let dist = Ex::call(self.names[def].clone(), vec![Ex::var("pw")]);
                body.push(St::Let {
                    name: "to_def".into(),
                    ty: Ty::F32,
                    value: dist,
                    comment: Some(format!("distance to \"{}\"", self.p.defs[*def].name)),
                });
                Ex::call(
                    "distance_bands",
                    vec![
                        Ex::var("to_def"),
                        c(*from),
                        c(*to),
                        Ex::F(*period),
                        Ex::F(*every),
                        Ex::F(*width),
                        c(*line),
                    ],
                )
            }
            Some(Texture::Checker { size, other }) => Ex::call(
                "checker",
                vec![Ex::var("pw"), Ex::F(*size), c(mat.color), c(*other)],
            ),
        };
        body.push(St::Return(Ex::call(
            "Sample",
            vec![
                Ex::var("d"),
                albedo,
                Ex::F(mat.ambient),
                Ex::F(mat.diffuse),
                Ex::F(mat.specular),
                Ex::F(mat.shininess),
            ],
        )));
        Function {
            doc: vec![format!(
                "Material \"{}\": albedo, ambient, diffuse, specular, shininess.",
                mat.name
            )],
            name: format!("material_{}", self.material_ident(m)),
            params: vec![("pw".into(), Ty::Vec3), ("d".into(), Ty::F32)],
            ret: Ty::Sample,
            body,
        }
    }

    fn lights_function(&self) -> Function {
        let c = |v: [f32; 3]| Ex::vec3(Ex::F(v[0]), Ex::F(v[1]), Ex::F(v[2]));
        let mut body = vec![];
        let mut terms = vec![];
        for (i, light) in self.p.lights.iter().enumerate() {
            let (dir, maxt, cone, what) = match &light.kind {
                LightKind::Point { position } => {
                    body.push(St::Let {
                        name: format!("to_light{i}"),
                        ty: Ty::Vec3,
                        value: Ex::bin(BinOp::Sub, c(*position), Ex::var("p")),
                        comment: None,
                    });
                    (None, None, None, "point")
                }
                LightKind::Spot {
                    position,
                    direction,
                    cos_outer,
                    cos_inner,
                } => {
                    body.push(St::Let {
                        name: format!("to_light{i}"),
                        ty: Ty::Vec3,
                        value: Ex::bin(BinOp::Sub, c(*position), Ex::var("p")),
                        comment: None,
                    });
                    (
                        None,
                        None,
                        Some((c(*direction), *cos_outer, *cos_inner)),
                        "spot",
                    )
                }
                LightKind::Directional { direction } => (
                    Some(c(direction.map(|x| -x))),
                    Some(Ex::var("MAX_DISTANCE")),
                    None,
                    "directional",
                ),
            };
            let (l, maxt) = match (dir, maxt) {
                (Some(d), Some(m)) => (d, m),
                _ => {
                    body.push(St::Let {
                        name: format!("dist{i}"),
                        ty: Ty::F32,
                        value: Ex::call("length", vec![Ex::var(format!("to_light{i}"))]),
                        comment: None,
                    });
                    body.push(St::Let {
                        name: format!("l{i}"),
                        ty: Ty::Vec3,
                        value: Ex::bin(
                            BinOp::Div,
                            Ex::var(format!("to_light{i}")),
                            Ex::var(format!("dist{i}")),
                        ),
                        comment: None,
                    });
                    (Ex::var(format!("l{i}")), Ex::var(format!("dist{i}")))
                }
            };
            let mut term = Ex::bin(
                BinOp::Mul,
                c(light.color),
                Ex::call(
                    "blinn_phong",
                    vec![Ex::var("n"), Ex::var("v"), l.clone(), Ex::var("s")],
                ),
            );
            if let Some((d, co, ci)) = cone {
                term = Ex::bin(
                    BinOp::Mul,
                    term,
                    Ex::call("spot_cone", vec![l.clone(), d, Ex::F(co), Ex::F(ci)]),
                );
            }
            let ro = Ex::bin(
                BinOp::Add,
                Ex::var("p"),
                Ex::bin(BinOp::Mul, Ex::var("n"), Ex::var("SHADOW_BIAS")),
            );
            let l_dir = l.clone();
            let shadow = match light.shadow {
                Shadow::None => None,
                Shadow::Hard => Some(Ex::call("shadow_hard", vec![ro, l, maxt])),
                Shadow::Soft { k, improved } => Some(Ex::call(
                    if improved {
                        "shadow_soft_improved"
                    } else {
                        "shadow_soft"
                    },
                    vec![ro, l, maxt, Ex::F(k)],
                )),
            };
            let name = format!("c{i}");
            match shadow {
                // The fast lights trace no shadow ray towards a light the surface faces away
                // from: its term is zero anyway.
                Some(s) if self.p.accel.shadow_exit => {
                    body.push(St::Comment(format!("{what} light {i}")));
                    body.push(St::Var {
                        name: name.clone(),
                        ty: Ty::Vec3,
                        value: term,
                    });
                    body.push(St::IfLess {
                        lhs: Ex::F(0.0),
                        rhs: Ex::call("dot", vec![Ex::var("n"), l_dir]),
                        then: vec![St::Assign {
                            name: name.clone(),
                            value: Ex::bin(BinOp::Mul, Ex::var(&name), s),
                        }],
                        otherwise: vec![],
                    });
                }
                shadow => {
                    if let Some(s) = shadow {
                        term = Ex::bin(BinOp::Mul, term, s);
                    }
                    body.push(St::Let {
                        name: name.clone(),
                        ty: Ty::Vec3,
                        value: term,
                        comment: Some(format!("{what} light {i}")),
                    });
                }
            }
            terms.push(Ex::var(format!("c{i}")));
        }
        let total = terms
            .into_iter()
            .reduce(|a, b| Ex::bin(BinOp::Add, a, b))
            .unwrap_or(Ex::vec3(Ex::F(0.0), Ex::F(0.0), Ex::F(0.0)));
        body.push(St::Return(total));
        Function {
            doc: vec!["Diffuse and specular light from every light, with shadows.".into()],
            name: "scene_lights".into(),
            params: vec![
                ("p".into(), Ty::Vec3),
                ("n".into(), Ty::Vec3),
                ("v".into(), Ty::Vec3),
                ("s".into(), Ty::Sample),
            ],
            ret: Ty::Vec3,
            body,
        }
    }

    fn background_function(&self) -> Function {
        let c = |v: [f32; 3]| Ex::vec3(Ex::F(v[0]), Ex::F(v[1]), Ex::F(v[2]));
        let value = match self.p.background {
            Background::Sky => Ex::call("sky", vec![Ex::var("rd")]),
            Background::Color(col) => c(col),
            Background::Gradient { top, bottom } => {
                let t = Ex::bin(
                    BinOp::Add,
                    Ex::bin(BinOp::Mul, Ex::var("rd").member("y"), Ex::F(0.5)),
                    Ex::F(0.5),
                );
                Ex::call("mix", vec![c(bottom), c(top), t])
            }
        };
        Function {
            doc: vec!["What a ray that hits nothing sees.".into()],
            name: "scene_background".into(),
            params: vec![("rd".into(), Ty::Vec3)],
            ret: Ty::Vec3,
            body: vec![St::Return(value)],
        }
    }

    fn consts(&self) -> Vec<Const> {
        let s = self.p.settings;
        let k = self.p.march_constants();
        let c = |name: &str, ty, value, doc: &str| Const {
            name: name.into(),
            ty,
            value,
            doc: doc.into(),
        };
        let a = self.p.accel;
        let tags = crate::prelude::tags(&a);
        let mut fast = vec![];
        if tags.contains(&"fast") {
            fast.push(c(
                "RELAX",
                Ty::F32,
                Ex::F(a.relax),
                "Over-relaxation of the march's steps (1 = plain sphere tracing).",
            ));
            fast.push(c(
                "PIXEL_CONE",
                Ty::F32,
                Ex::F(a.cone),
                "Rays hit within this many pixel footprints (0 = HIT_EPSILON only).",
            ));
        }
        if tags.contains(&"exit") {
            fast.push(c(
                "SHADOW_DARK",
                Ty::F32,
                Ex::F(sdfc_ir::SHADOW_DARK),
                "A shadow ray this dark is fully dark.",
            ));
        }
        let mut all = vec![
            c(
                "MAX_STEPS",
                Ty::I32,
                Ex::I(s.max_steps as i32),
                "Most steps a ray takes (the tick's RENDER_DEPTH).",
            ),
            c(
                "HIT_EPSILON",
                Ty::F32,
                Ex::F(s.epsilon),
                "A ray hits when the distance falls below this.",
            ),
            c(
                "MAX_DISTANCE",
                Ty::F32,
                Ex::F(s.max_distance),
                "Rays stop this far from the eye.",
            ),
            c(
                "NORMAL_EPSILON",
                Ty::F32,
                Ex::F(k.normal_epsilon),
                "Offset for the normal's central differences.",
            ),
            c(
                "SHADOW_BIAS",
                Ty::F32,
                Ex::F(k.shadow_bias),
                "Shadow rays start this far off the surface.",
            ),
            c(
                "SHADOW_START",
                Ty::F32,
                Ex::F(k.shadow_start),
                "Shadow rays skip this much before testing.",
            ),
            c(
                "SHADOW_STEPS",
                Ty::I32,
                Ex::I(k.shadow_steps as i32),
                "Most steps a shadow ray takes.",
            ),
            c(
                "STEP_VIEW_SCALE",
                Ty::F32,
                Ex::F(k.step_view_scale),
                "Step count shown as white in the step view.",
            ),
        ];
        all.append(&mut fast);
        all
    }
}

/// How many children an n-ary operation combines in one expression before binding a variable.
const CHAIN: usize = 8;

/// The starting "best distance" of a bounded union: farther than any box.
const FAR: f32 = 1e30;

/// The most children of a union computed in one function.
const PART: usize = 64;
