//! Lowering: the checked scene becomes the IR, with every pass applied as nodes are built and
//! the Lipschitz corrections inserted where warps need them.

use std::collections::HashMap;

use sdfc_scene::{self as scene, Diagnostic, ErrorKind, Scene, Span, Tree};

use crate::bounds::{Aabb, Bounds, taper_factor_min};
use crate::expr::{E, ExprPool, Func, V3};
use crate::lipschitz::{lipschitz, warp_factor};
use crate::node::{Graph, N, Node};
use crate::passes::{self, transforms::mat_mul};
use crate::program::*;

/// How to lower.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Fold constants and apply the simplifying passes (off only to test that they are exact).
    pub optimize: bool,
    /// The accelerations to build in.
    pub accel: Accel,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            optimize: true,
            accel: Accel::default(),
        }
    }
}

/// Lowers a checked scene; `source` is its text, for line numbers in comments.
pub fn lower(
    scene: &Scene,
    path: &str,
    source: &str,
    name: &str,
    options: Options,
) -> Result<Program, Diagnostic> {
    let mut l = Lowerer {
        scene,
        pool: ExprPool::new(options.optimize),
        graph: Graph::default(),
        optimize: options.optimize,
        defs: vec![],
        def_index: HashMap::new(),
        materials: vec![],
        material_names: vec![],
        origins: HashMap::new(),
        line_starts: source.match_indices('\n').map(|(i, _)| i).collect(),
    };
    l.materials()?;
    for (name, tree) in &scene.defs.0 {
        l.def(&name.value, tree)?;
    }
    let root = l.tree(&scene.root)?;
    let mut program = l.program(root, path, name)?;
    program.accel = options.accel;
    if options.accel.bounds {
        crate::passes::bvh::apply(&mut program);
    }
    if options.accel.clip {
        clip(&mut program);
    }
    Ok(program)
}

/// The root union's constant planes, met analytically, and the bound of everything else.
fn clip(program: &mut Program) {
    let children = match program.graph.node(program.root) {
        Node::Union(c) => c.clone(),
        _ => vec![program.root],
    };
    let mut bounds = Bounds::new(&program.graph, &program.pool);
    let mut rest: Option<Aabb> = None;
    for c in children {
        let mut n = c;
        while let Node::Paint { child, .. } | Node::Def { child, .. } = program.graph.node(n) {
            n = *child;
        }
        if let Node::Plane { n: normal, d } = program.graph.node(n)
            && let (Some(x), Some(y), Some(z), Some(d)) = (
                program.pool.known(normal[0]),
                program.pool.known(normal[1]),
                program.pool.known(normal[2]),
                program.pool.known(*d),
            )
        {
            program.planes.push(([x, y, z], d));
            continue;
        }
        let b = bounds.of(c);
        rest = Some(rest.map_or(b, |r| r.union(&b)));
    }
    program.clip = rest.unwrap_or(Aabb {
        lo: [f32::INFINITY; 3],
        hi: [f32::NEG_INFINITY; 3],
    });
}

struct Lowerer<'a> {
    scene: &'a Scene,
    pool: ExprPool,
    graph: Graph,
    optimize: bool,
    defs: Vec<Definition>,
    def_index: HashMap<String, usize>,
    materials: Vec<(String, Material)>,
    /// Every material's name in index order, known before any texture is lowered, so a
    /// definition that a texture measures may itself be painted with any material.
    material_names: Vec<String>,
    origins: HashMap<N, Origin>,
    line_starts: Vec<usize>,
}

fn value_error(span: Span, msg: String) -> Diagnostic {
    Diagnostic::new(ErrorKind::Value, span, msg)
}

impl Lowerer<'_> {
    fn line(&self, span: Span) -> usize {
        self.line_starts.partition_point(|&i| i < span.start) + 1
    }

    fn build(&mut self, node: Node) -> N {
        if self.optimize {
            passes::build(&mut self.pool, &mut self.graph, node)
        } else {
            self.graph.intern(node)
        }
    }

    fn expr(&mut self, e: &scene::expr::Expr) -> E {
        use scene::expr::ExprKind;
        match &e.kind {
            ExprKind::Num(v) => self.pool.c(*v as f32),
            ExprKind::Time => self.pool.time(),
            ExprKind::Neg(a) => {
                let a = self.expr(a);
                self.pool.neg(a)
            }
            ExprKind::Bin(op, a, b) => {
                let (a, b) = (self.expr(a), self.expr(b));
                self.pool.bin(*op, a, b)
            }
            ExprKind::Call(f, args) => {
                let args = args.iter().map(|a| self.expr(a)).collect();
                self.pool.call(*f, args)
            }
        }
    }

    fn scalar(&mut self, s: &scene::Scalar) -> E {
        self.expr(&s.expr)
    }

    /// A scalar that must stay above `min` (or at least `min` when `inclusive`) at every time.
    fn ranged(
        &mut self,
        s: &scene::Scalar,
        what: &str,
        min: f32,
        inclusive: bool,
    ) -> Result<E, Diagnostic> {
        let e = self.scalar(s);
        if s.expr.uses_time() {
            let r = self.pool.range(e);
            let ok = if inclusive { r.lo >= min } else { r.lo > min };
            if !ok {
                return Err(value_error(
                    s.span,
                    format!(
                        "`{what}` can reach {} over time; it must stay {} {min}",
                        r.lo,
                        if inclusive { "at least" } else { "above" }
                    ),
                )
                .with_label("depends on `time`")
                .with_help(
                    "keep the expression's range inside the allowed values, e.g. with max(...)",
                ));
            }
        }
        Ok(e)
    }

    fn positive(&mut self, s: &scene::Scalar, what: &str) -> Result<E, Diagnostic> {
        self.ranged(s, what, 0.0, false)
    }

    fn vector(&mut self, v: &scene::Vector) -> V3 {
        [0, 1, 2].map(|i| self.scalar(&v.components[i]))
    }

    fn positive3(&mut self, v: &scene::Vector, what: &str) -> Result<V3, Diagnostic> {
        Ok([
            self.positive(&v.components[0], what)?,
            self.positive(&v.components[1], what)?,
            self.positive(&v.components[2], what)?,
        ])
    }

    fn constant3(&mut self, v: &scene::Vector, what: &str) -> Result<[f32; 3], Diagnostic> {
        v.as_constant().ok_or_else(|| {
            value_error(v.span, format!("`{what}` must be constant"))
                .with_label("depends on `time`")
        })
    }

    fn constant(&mut self, s: &scene::Scalar, what: &str) -> Result<f32, Diagnostic> {
        s.as_constant().ok_or_else(|| {
            value_error(s.span, format!("`{what}` must be constant"))
                .with_label("depends on `time`")
        })
    }

    fn normalize(&mut self, v: V3) -> V3 {
        let sq: Vec<E> = v.iter().map(|&c| self.pool.mul(c, c)).collect();
        let s01 = self.pool.add(sq[0], sq[1]);
        let s = self.pool.add(s01, sq[2]);
        let len = self.pool.call(Func::Sqrt, vec![s]);
        v.map(|c| self.pool.div(c, len))
    }

    fn radians(&mut self, degrees: E) -> E {
        let k = self.pool.c(std::f32::consts::PI / 180.0);
        self.pool.mul(degrees, k)
    }

    /// Row-major rotation matrix by `angle` radians about unit `axis`.
    fn rotation(&mut self, axis: V3, angle: E) -> [E; 9] {
        let p = &mut self.pool;
        let c = p.call(Func::Cos, vec![angle]);
        let s = p.call(Func::Sin, vec![angle]);
        // About a coordinate axis the matrix is written directly, so a moving angle stays short.
        let unit = axis.map(|e| p.constant(e));
        for k in 0..3 {
            let mut e = [Some(0.0); 3];
            e[k] = Some(1.0);
            if unit == e {
                let (one, zero) = (p.c(1.0), p.c(0.0));
                let ns = p.neg(s);
                let (i, j) = ((k + 1) % 3, (k + 2) % 3);
                let mut m = [zero; 9];
                m[k * 3 + k] = one;
                m[i * 3 + i] = c;
                m[j * 3 + j] = c;
                m[i * 3 + j] = ns;
                m[j * 3 + i] = s;
                return m;
            }
        }
        let one = p.c(1.0);
        let t = p.sub(one, c);
        let [x, y, z] = axis;
        let mut m = [c; 9];
        for r in 0..3 {
            for col in 0..3 {
                let kk = p.mul(axis[r], axis[col]);
                let outer = p.mul(t, kk);
                let diag = if r == col { c } else { p.c(0.0) };
                // The cross-product matrix [k]x.
                let cross = match (r, col) {
                    (0, 1) => p.neg(z),
                    (0, 2) => y,
                    (1, 0) => z,
                    (1, 2) => p.neg(x),
                    (2, 0) => p.neg(y),
                    (2, 1) => x,
                    _ => p.c(0.0),
                };
                let sc = p.mul(s, cross);
                let a = p.add(diag, sc);
                m[r * 3 + col] = p.add(a, outer);
            }
        }
        m
    }

    fn transpose(m: [E; 9]) -> [E; 9] {
        [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]]
    }

    fn identity(&mut self) -> [E; 9] {
        let (o, z) = (self.pool.c(1.0), self.pool.c(0.0));
        [o, z, z, z, o, z, z, z, o]
    }

    fn def(&mut self, name: &str, tree: &Tree) -> Result<N, Diagnostic> {
        if let Some(&i) = self.def_index.get(name) {
            return Ok(self.defs[i].node);
        }
        let body = self.tree(tree)?;
        let index = self.defs.len();
        let node = self.graph.intern(Node::Def {
            def: index as u32,
            child: body,
        });
        self.origins.insert(
            node,
            Origin {
                kind: "definition",
                line: self.line(tree.span),
            },
        );
        self.defs.push(Definition {
            name: name.to_string(),
            node,
        });
        self.def_index.insert(name.to_string(), index);
        Ok(node)
    }

    fn tree(&mut self, tree: &Tree) -> Result<N, Diagnostic> {
        let n = self.node(tree)?;
        let origin = Origin {
            kind: tree.value.kind_name(),
            line: self.line(tree.span),
        };
        self.origins.entry(n).or_insert(origin);
        Ok(n)
    }

    fn children(&mut self, c: &[Tree]) -> Result<Vec<N>, Diagnostic> {
        c.iter().map(|t| self.tree(t)).collect()
    }

    fn node(&mut self, tree: &Tree) -> Result<N, Diagnostic> {
        use scene::Node as S;
        let node = match &tree.value {
            S::Sphere { radius } => Node::Sphere {
                r: self.positive(radius, "radius")?,
            },
            S::Cuboid { half_size } => Node::Box {
                h: self.positive3(half_size, "half_size")?,
            },
            S::CheapBox { half_size } => Node::CheapBox {
                h: self.positive3(half_size, "half_size")?,
            },
            S::RoundBox { half_size, radius } => Node::RoundBox {
                h: self.positive3(half_size, "half_size")?,
                r: self.ranged(radius, "radius", 0.0, true)?,
            },
            S::Plane { normal, offset } => {
                let n = self.vector(normal);
                Node::Plane {
                    n: self.normalize(n),
                    d: self.scalar(offset),
                }
            }
            S::Torus { major, minor, axis } => Node::Torus {
                major: self.positive(major, "major")?,
                minor: self.positive(minor, "minor")?,
                axis: axis.index() as u8,
            },
            S::Cylinder {
                radius,
                half_height,
                axis,
            } => Node::Cylinder {
                r: self.positive(radius, "radius")?,
                h: self.positive(half_height, "half_height")?,
                axis: axis.index() as u8,
            },
            S::Capsule {
                radius,
                half_height,
                axis,
            } => Node::Capsule {
                r: self.positive(radius, "radius")?,
                h: self.ranged(half_height, "half_height", 0.0, true)?,
                axis: axis.index() as u8,
            },
            S::Ellipsoid { radii } => Node::Ellipsoid {
                radii: self.positive3(radii, "radii")?,
            },
            S::Translate { by, child } => {
                let child = self.tree(child)?;
                let v = self.vector(by);
                let t = v.map(|e| self.pool.neg(e));
                Node::Transform {
                    m: self.identity(),
                    t,
                    child,
                }
            }
            S::Rotate {
                axis,
                degrees,
                euler,
                child,
            } => {
                let child = self.tree(child)?;
                let r = match (axis, degrees, euler) {
                    (Some(a), Some(d), _) => {
                        let a = self.vector(a);
                        let a = self.normalize(a);
                        let d = self.scalar(d);
                        let ang = self.radians(d);
                        self.rotation(a, ang)
                    }
                    (_, _, Some(e)) => {
                        let e = self.vector(e);
                        let (o, z) = (self.pool.c(1.0), self.pool.c(0.0));
                        let mut r = self.identity();
                        // World rotation R = Rz * Ry * Rx: X is applied first.
                        for (i, axis) in [[o, z, z], [z, o, z], [z, z, o]].into_iter().enumerate() {
                            let ang = self.radians(e[i]);
                            let ri = self.rotation(axis, ang);
                            r = mat_mul(&mut self.pool, &ri, &r);
                        }
                        r
                    }
                    _ => unreachable!("checked: Rotate has a complete form"),
                };
                // The child sees the inverse rotation, the transpose.
                Node::Transform {
                    m: Self::transpose(r),
                    t: [self.pool.c(0.0); 3],
                    child,
                }
            }
            S::Scale { by, child } => {
                let child = self.tree(child)?;
                let s = self.positive3(by, "by")?;
                if s[0] == s[1] && s[1] == s[2] {
                    Node::Scale { s: s[0], child }
                } else {
                    Node::Stretch { s, child }
                }
            }
            S::Union(c) => Node::Union(self.children(c)?),
            S::Intersection(c) => Node::Intersection(self.children(c)?),
            S::Difference(c) => Node::Difference(self.children(c)?),
            S::SmoothUnion { k, children } => Node::SmoothUnion {
                k: self.ranged(k, "k", 0.0, true)?,
                children: self.children(children)?,
            },
            S::SmoothIntersection { k, children } => Node::SmoothIntersection {
                k: self.ranged(k, "k", 0.0, true)?,
                children: self.children(children)?,
            },
            S::SmoothDifference { k, children } => Node::SmoothDifference {
                k: self.ranged(k, "k", 0.0, true)?,
                children: self.children(children)?,
            },
            S::Round { radius, child } => Node::Round {
                r: self.ranged(radius, "radius", 0.0, true)?,
                child: self.tree(child)?,
            },
            S::Onion { thickness, child } => Node::Onion {
                t: self.positive(thickness, "thickness")?,
                child: self.tree(child)?,
            },
            S::Repeat { period, child } => {
                let child = self.tree(child)?;
                let p = self.vector(period);
                self.fits_cell(child, p, None, period.span, tree.span)?;
                let repeated = p.map(|e| !self.pool.known_is(e, 0.0));
                Node::Repeat {
                    period: p,
                    near: self.near(child, repeated),
                    child,
                }
            }
            S::RepeatLimited {
                period,
                count,
                child,
            } => {
                let child = self.tree(child)?;
                let p = self.vector(period);
                self.fits_cell(child, p, Some(count.value), period.span, tree.span)?;
                Node::RepeatLimited {
                    period: p,
                    count: count.value,
                    near: self.near(child, count.value.map(|c| c > 1)),
                    child,
                }
            }
            S::Mirror { axes, child } => {
                let mut a = [false; 3];
                for x in &axes.value {
                    a[x.index()] = true;
                }
                Node::Mirror {
                    axes: a,
                    child: self.tree(child)?,
                }
            }
            S::Twist {
                axis,
                rate,
                curve,
                child,
            } => {
                let child = self.tree(child)?;
                let (r, c) = (self.scalar(rate), self.scalar(curve));
                let (rate, curve) = (self.radians(r), self.radians(c));
                let warp = self.build(Node::Twist {
                    axis: axis.index() as u8,
                    rate,
                    curve,
                    child,
                });
                return self.correct(warp, child, tree);
            }
            S::Taper {
                axis,
                rate,
                base,
                child,
            } => {
                let child = self.tree(child)?;
                let (rate, base) = (self.scalar(rate), self.positive(base, "base")?);
                let warp = self.build(Node::Taper {
                    axis: axis.index() as u8,
                    base,
                    rate,
                    child,
                });
                return self.correct(warp, child, tree);
            }
            S::Bend { rate, child } => {
                let child = self.tree(child)?;
                let r = self.scalar(rate);
                let rate = self.radians(r);
                let warp = self.build(Node::Bend { rate, child });
                return self.correct(warp, child, tree);
            }
            S::Material { name, child } => {
                let child = self.tree(child)?;
                let index = self
                    .material_names
                    .iter()
                    .position(|n| *n == name.value)
                    .expect("checked: material exists");
                Node::Paint {
                    material: index as u32,
                    child,
                }
            }
            S::Ref(name) => {
                let (_, body) = self
                    .scene
                    .defs
                    .0
                    .iter()
                    .find(|(k, _)| k.value == name.value)
                    .expect("checked: reference resolves");
                return self.def(&name.value, body);
            }
        };
        Ok(self.build(node))
    }

    /// The repeated axes on which `child` is not mirror-symmetric, where repetition must
    /// evaluate the neighbouring cell too.
    fn near(&self, child: N, repeated: [bool; 3]) -> [bool; 3] {
        let mut sym = crate::symmetry::Symmetry::new(&self.graph, &self.pool);
        [0, 1, 2].map(|i| repeated[i] && !sym.about(child, i))
    }

    /// Repetition is a valid bound only if the child stays inside its cell on repeated axes.
    fn fits_cell(
        &mut self,
        child: N,
        period: V3,
        count: Option<[u32; 3]>,
        period_span: Span,
        span: Span,
    ) -> Result<(), Diagnostic> {
        let b = Bounds::new(&self.graph, &self.pool).of(child);
        for i in 0..3 {
            let repeated = match count {
                Some(c) => c[i] > 1,
                None => !self.pool.known_is(period[i], 0.0),
            };
            if !repeated {
                continue;
            }
            let p = self.pool.range(period[i]);
            let axis = ["x", "y", "z"][i];
            if p.lo.is_nan() || p.lo <= 0.0 {
                return Err(value_error(
                    period_span,
                    format!(
                        "the {axis} period can reach {} over time; it must stay above 0",
                        p.lo
                    ),
                ));
            }
            let half = 0.5 * p.lo;
            let reach = b.reach(i);
            if !reach.is_finite() {
                return Err(value_error(
                    span,
                    format!("cannot repeat an unbounded shape along {axis}"),
                )
                .with_label("the repeated shape is infinite along this axis")
                .with_help(format!(
                    "set the {axis} period to 0, or repeat a bounded shape"
                )));
            }
            if reach > half * (1.0 + 1e-4) {
                return Err(value_error(period_span, format!("the shape reaches {reach} from its centre along {axis}, beyond half the period ({half})"))
                    .with_label("the cell is too small for the shape")
                    .with_help(format!("use a period of at least {} on {axis}, or union several repetitions with offsets", 2.0 * reach)));
            }
        }
        Ok(())
    }

    /// Makes a warp a valid bound: its distance is solved for a safe step from the warp's
    /// local stretch ([`Node::Corrected`]), and is at least the distance to its bounding box.
    fn correct(&mut self, warp: N, child: N, tree: &Tree) -> Result<N, Diagnostic> {
        let mut bounds = Bounds::new(&self.graph, &self.pool);
        let child_bound = bounds.of(child);
        if !child_bound.is_finite() {
            return Err(value_error(
                tree.span,
                format!(
                    "`{}` needs a bounded shape to work on",
                    tree.value.kind_name()
                ),
            )
            .with_label("the warped shape is infinite")
            .with_help("warp bounded shapes, then union them with planes or repetitions"));
        }
        let b = bounds.of(warp);
        let (_, half) = b.centre_half();
        let pad = (0.1 * half.iter().copied().fold(0.0, f32::max)).max(1e-3);
        let region = b.expand(pad);
        let node = self.graph.node(warp).clone();
        let Some(factor) = warp_factor(&self.pool, &node, &region) else {
            return Err(value_error(
                tree.span,
                "the taper factor `base + rate * u` reaches 0 or below on the shape".to_string(),
            )
            .with_label("the shape would be turned inside out")
            .with_help(
                "lower `rate` or raise `base` so the factor stays positive across the shape",
            ));
        };
        let l = factor
            * lipschitz(
                &self.graph,
                &self.pool,
                &mut Bounds::new(&self.graph, &self.pool),
                child,
            );
        if !l.is_finite() || l > 1e6 {
            return Err(value_error(
                tree.span,
                format!("the warp stretches space by a factor of {l}, too much to render"),
            )
            .with_help("use a smaller rate"));
        }
        let pool = &self.pool;
        let identity = match *self.graph.node(warp) {
            Node::Twist { rate, curve, .. } => {
                pool.known_is(rate, 0.0) && pool.known_is(curve, 0.0)
            }
            Node::Taper { base, rate, .. } => pool.known_is(base, 1.0) && pool.known_is(rate, 0.0),
            Node::Bend { rate, .. } => pool.known_is(rate, 0.0),
            // Folded away.
            _ => true,
        };
        if identity {
            // Nothing to correct, folded or not (an unfolded program keeps the identity warp,
            // and must compute the folded program's field).
            return Ok(warp);
        }
        // The radius about the warp's axis that holds the warped shape.
        let radius = match *self.graph.node(warp) {
            Node::Taper {
                axis, base, rate, ..
            } => {
                let a = axis as usize;
                let f_min =
                    taper_factor_min(&self.pool, base, rate, child_bound.lo[a], child_bound.hi[a]);
                child_bound.radius_about(a) / f_min
            }
            Node::Twist { axis, .. } => child_bound.radius_about(axis as usize),
            _ => child_bound.radius_about(2),
        };
        Ok(self.build(Node::Corrected {
            radius: radius.to_bits(),
            lc: lipschitz(
                &self.graph,
                &self.pool,
                &mut Bounds::new(&self.graph, &self.pool),
                child,
            )
            .max(1.0)
            .to_bits(),
            lo: b.lo.map(f32::to_bits),
            hi: b.hi.map(f32::to_bits),
            child: warp,
        }))
    }

    fn materials(&mut self) -> Result<(), Diagnostic> {
        let default = self
            .scene
            .materials
            .get("default")
            .cloned()
            .unwrap_or_default();
        let mut all = vec![("default".to_string(), default)];
        for (k, m) in &self.scene.materials.0 {
            if k.value != "default" {
                all.push((k.value.clone(), m.clone()));
            }
        }
        self.material_names = all.iter().map(|(n, _)| n.clone()).collect();
        for (name, m) in all {
            let texture = match &m.texture {
                None => None,
                Some(scene::Texture::DistanceBands {
                    to,
                    from_color,
                    to_color,
                    period,
                    line_every,
                    line_width,
                    line_color,
                }) => {
                    let (_, body) = self
                        .scene
                        .defs
                        .0
                        .iter()
                        .find(|(k, _)| k.value == to.value)
                        .expect("checked: definition exists");
                    self.def(&to.value, body)?;
                    Some(Texture::DistanceBands {
                        def: self.def_index[&to.value],
                        from: self.constant3(from_color, "from_color")?,
                        to: self.constant3(to_color, "to_color")?,
                        period: self.constant(period, "period")?,
                        every: self.constant(line_every, "line_every")?,
                        width: self.constant(line_width, "line_width")?,
                        line: self.constant3(line_color, "line_color")?,
                    })
                }
                Some(scene::Texture::Checker { size, other }) => Some(Texture::Checker {
                    size: self.constant(size, "size")?,
                    other: self.constant3(other, "other")?,
                }),
            };
            let mat = Material {
                name: name.clone(),
                color: self.constant3(&m.color, "color")?,
                ambient: self.constant(&m.ambient, "ambient")?,
                diffuse: self.constant(&m.diffuse, "diffuse")?,
                specular: self.constant(&m.specular, "specular")?,
                shininess: self.constant(&m.shininess, "shininess")?,
                texture,
            };
            self.materials.push((name, mat));
        }
        Ok(())
    }

    fn program(mut self, root: N, path: &str, name: &str) -> Result<Program, Diagnostic> {
        let s = self.scene;
        let lights = match &s.lights {
            None => vec![Light {
                kind: LightKind::Point {
                    position: DEFAULT_LIGHT,
                },
                color: [1.0; 3],
                shadow: Shadow::None,
            }],
            Some(ls) => ls.iter().map(|l| self.light(l)).collect::<Result<_, _>>()?,
        };
        let focus = focus_bound(&self.graph, &self.pool, root);
        let mut cameras = presets(&focus);
        if let Some((name, _)) = cameras.iter().find(|(_, c)| !c.is_finite()) {
            return Err(value_error(
                s.root.span,
                format!(
                    "the scene is too large to frame: the `{name}` camera would sit beyond the largest 32-bit float"
                ),
            )
            .with_label("this shape's bound reaches too far")
            .with_help("keep sizes and offsets well below 1e18"));
        }
        for (k, c) in &s.cameras.0 {
            let cam = Camera {
                position: self.constant3(&c.position, "position")?,
                target: self.constant3(&c.target, "target")?,
                fov_y: self.constant(&c.fov, "fov")?.to_radians(),
            };
            match cameras.iter_mut().find(|(n, _)| *n == k.value) {
                Some(slot) => slot.1 = cam,
                None => cameras.push((k.value.clone(), cam)),
            }
        }
        let wanted = s.camera.as_ref().map_or("angled", |c| c.value.as_str());
        let screenshot_camera = cameras
            .iter()
            .position(|(n, _)| n == wanted)
            .expect("checked: camera exists");
        let background = match &s.background {
            scene::Background::Sky => Background::Sky,
            scene::Background::Color(c) => Background::Color(self.constant3(c, "color")?),
            scene::Background::Gradient { top, bottom } => Background::Gradient {
                top: self.constant3(top, "top")?,
                bottom: self.constant3(bottom, "bottom")?,
            },
        };
        let settings = Settings {
            max_steps: s.render.max_steps.value,
            epsilon: self.constant(&s.render.epsilon, "epsilon")?,
            max_distance: self.constant(&s.render.max_distance, "max_distance")?,
        };
        Ok(Program {
            name: name.to_string(),
            source_path: path.to_string(),
            pool: self.pool,
            graph: self.graph,
            root,
            defs: self.defs,
            materials: self.materials.into_iter().map(|(_, m)| m).collect(),
            lights,
            cameras,
            screenshot_camera,
            background,
            settings,
            origins: self.origins,
            accel: Accel::naive(),
            clip: Aabb::infinite(),
            planes: vec![],
        })
    }

    fn light(&mut self, l: &scene::Light) -> Result<Light, Diagnostic> {
        let shadow = |s: &scene::Shadow, me: &mut Self| -> Result<Shadow, Diagnostic> {
            Ok(match s {
                scene::Shadow::None => Shadow::None,
                scene::Shadow::Hard => Shadow::Hard,
                scene::Shadow::Soft { k, improved } => Shadow::Soft {
                    k: me.constant(k, "k")?,
                    improved: *improved,
                },
            })
        };
        let unit = |v: [f32; 3]| {
            let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            v.map(|c| c / len)
        };
        let (kind, color, intensity, sh) = match l {
            scene::Light::Point {
                position,
                color,
                intensity,
                shadow,
            } => (
                LightKind::Point {
                    position: self.constant3(position, "position")?,
                },
                color,
                intensity,
                shadow,
            ),
            scene::Light::Spot {
                position,
                direction,
                angle,
                softness,
                color,
                intensity,
                shadow,
            } => {
                let outer = self.constant(angle, "angle")?;
                // smoothstep is undefined on GPUs when its edges meet: a softness of 0 is a
                // hard edge 0.01 degrees wide (or half the cone, for a tinier cone).
                let soft = self
                    .constant(softness, "softness")?
                    .min(outer)
                    .max(MIN_SPOT_SOFTNESS.min(outer * 0.5));
                (
                    LightKind::Spot {
                        position: self.constant3(position, "position")?,
                        direction: unit(self.constant3(direction, "direction")?),
                        cos_outer: outer.to_radians().cos(),
                        cos_inner: (outer - soft).to_radians().cos(),
                    },
                    color,
                    intensity,
                    shadow,
                )
            }
            scene::Light::Directional {
                direction,
                color,
                intensity,
                shadow,
            } => (
                LightKind::Directional {
                    direction: unit(self.constant3(direction, "direction")?),
                },
                color,
                intensity,
                shadow,
            ),
        };
        let c = self.constant3(color, "color")?;
        let i = self.constant(intensity, "intensity")?;
        Ok(Light {
            kind,
            color: c.map(|x| x * i),
            shadow: shadow(sh, self)?,
        })
    }
}

/// The narrowest soft edge of a spot light's cone, in degrees.
const MIN_SPOT_SOFTNESS: f32 = 0.01;

/// Where the default light is when a scene names none: above, right and in front.
pub const DEFAULT_LIGHT: [f32; 3] = [6.0, 10.0, 8.0];

/// The bound of the finite part of the scene, which the preset cameras frame.
pub fn focus_bound(graph: &Graph, pool: &ExprPool, root: N) -> Aabb {
    let mut bounds = Bounds::new(graph, pool);
    let mut finite: Option<Aabb> = None;
    let mut stack = vec![root];
    while let Some(n) = stack.pop() {
        let b = bounds.of(n);
        if b.is_finite() {
            finite = Some(finite.map_or(b, |f| f.union(&b)));
            continue;
        }
        match graph.node(n) {
            Node::Union(c) | Node::SmoothUnion { children: c, .. } => stack.extend(c),
            Node::Paint { child, .. } | Node::Def { child, .. } => stack.push(*child),
            Node::Repeat { child, .. } => {
                let cb = bounds.of(*child);
                if cb.is_finite() {
                    // Frame a few cells of an infinite field.
                    finite = Some(
                        finite.map_or(cb.expand(cb.radius()), |f| f.union(&cb.expand(cb.radius()))),
                    );
                }
            }
            _ => {}
        }
    }
    finite.unwrap_or(Aabb::centred([2.0; 3]))
}

/// The `front`, `top` and `angled` cameras, framing `focus` with a 45° field of view.
fn presets(focus: &Aabb) -> Vec<(String, Camera)> {
    let (c, h) = focus.centre_half();
    // In f64: the squared half-extents of a huge (but representable) scene overflow f32.
    let radius = h
        .iter()
        .map(|&x| f64::from(x).powi(2))
        .sum::<f64>()
        .sqrt()
        .max(0.5) as f32;
    let fov = 45f32.to_radians();
    // 5 % beyond the distance at which the bounding sphere just fills the view.
    let dist = radius / (fov * 0.5).sin() * 1.05;
    let at = |d: [f32; 3]| {
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        Camera {
            position: [0, 1, 2].map(|i| c[i] + d[i] / len * dist),
            target: c,
            fov_y: fov,
        }
    };
    vec![
        ("front".into(), at([0.0, 0.0, 1.0])),
        ("top".into(), at([0.0, 1.0, 0.0])),
        ("angled".into(), at([0.55, 0.5, 0.7])),
    ]
}
