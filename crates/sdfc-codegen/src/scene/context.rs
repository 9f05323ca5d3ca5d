//! What every part of the generator reads: the program, the names of its definitions and
//! materials, and the translation of IR expressions into shader expressions.

use std::collections::BTreeSet;

use sdfc_ir::Program;
use sdfc_ir::expr::{BinOp, E, ENode, Func, V3};
use sdfc_ir::node::N;

use crate::ast::Ex;
use crate::prelude::Name;

/// The x, y and z swizzles.
pub const COMPONENTS: [&str; 3] = ["x", "y", "z"];

/// The read-only half of the generator: the program and the names fixed before any function
/// is built.
pub struct Ctx<'p> {
    /// The program being generated.
    pub p: &'p Program,
    /// Each definition's function name, by definition index.
    def_names: Vec<String>,
    /// Whether the target reads the baked grids' storage buffer (WGSL, GLSL 4.50); other
    /// targets evaluate a grid's union flat.
    grids: bool,
}

/// `name` as a lower-case identifier, every other character an underscore.
pub fn ident(name: &str) -> String {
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

/// A constant vector.
pub fn lit3(a: [f32; 3]) -> Ex {
    Ex::vec3(Ex::F(a[0]), Ex::F(a[1]), Ex::F(a[2]))
}

/// `p` with `axis` moved to y, where the prelude's axis-aligned shapes have it.
pub fn swizzle(p: Ex, axis: u8) -> Ex {
    match axis {
        0 => p.member("yxz"),
        2 => p.member("xzy"),
        _ => p,
    }
}

impl<'p> Ctx<'p> {
    /// Names the definitions: `sdf_NAME`, with the index where two names map to one
    /// identifier.
    pub fn new(p: &'p Program, grids: bool) -> Self {
        let mut taken: BTreeSet<String> = ["sdf_scene".to_string()].into();
        let def_names = p
            .defs
            .iter()
            .enumerate()
            .map(|(i, d)| {
                let mut name = format!("sdf_{}", ident(&d.name));
                if !taken.insert(name.clone()) {
                    name = format!("{name}_{i}");
                    taken.insert(name.clone());
                }
                name
            })
            .collect();
        Ctx {
            p,
            def_names,
            grids,
        }
    }

    /// The number of the baked grid that union `n` is walked through, where the target
    /// reads grids; its constant is `GRIDn`.
    pub fn grid(&self, n: N) -> Option<usize> {
        if !self.grids {
            return None;
        }
        self.p.grids.iter().position(|(m, _)| *m == n)
    }

    /// The function name of definition `def`.
    pub fn def_name(&self, def: usize) -> &str {
        &self.def_names[def]
    }

    /// Every definition's function name.
    pub fn def_names(&self) -> &[String] {
        &self.def_names
    }

    /// A unique identifier for material `m`: its name, plus its index if an earlier name
    /// maps to the same identifier (`a-b` and `a_b`).
    pub fn material_ident(&self, m: u32) -> String {
        let base = ident(&self.p.materials[m as usize].name);
        let clash = self.p.materials[..m as usize]
            .iter()
            .any(|o| ident(&o.name) == base);
        if clash { format!("{base}_{m}") } else { base }
    }

    /// Where node `n` came from in the scene file, for a trailing comment.
    pub fn origin(&self, n: N) -> Option<String> {
        self.p
            .origins
            .get(&n)
            .map(|o| format!("{}, line {}", o.kind, o.line))
    }

    /// IR expression `e` as a shader expression (one without the point: see [`Ctx::e_at`]).
    pub fn e(&self, e: E) -> Ex {
        self.expr(e, None)
    }

    /// IR expression `e` as a shader expression read at the local point `p`: a
    /// [`ENode::Point`] is `p`'s component, so the expression stays inside the distance
    /// function and is evaluated at every point.
    pub fn e_at(&self, e: E, p: &Ex) -> Ex {
        self.expr(e, Some(p))
    }

    fn expr(&self, e: E, p: Option<&Ex>) -> Ex {
        match self.p.pool.node(e) {
            ENode::Const(b) => Ex::F(f32::from_bits(*b)),
            ENode::Time => Ex::Time,
            ENode::Point(i) => p
                .expect("only a displacement's amount reads the point, at its point")
                .clone()
                .member(COMPONENTS[*i as usize]),
            ENode::Neg(a) => match self.expr(*a, p) {
                Ex::F(v) => Ex::F(-v),
                x => Ex::Neg(Box::new(x)),
            },
            ENode::Bin(op, a, b) => Ex::bin(*op, self.expr(*a, p), self.expr(*b, p)),
            ENode::Call(f, args) => {
                let args = args.iter().map(|&a| self.expr(a, p)).collect();
                if *f == Func::Mod {
                    Ex::prelude(Name::ModF, args)
                } else {
                    Ex::call(f.name(), args)
                }
            }
        }
    }

    /// An IR vector as a shader `vec3`.
    pub fn v(&self, v: V3) -> Ex {
        Ex::vec3(self.e(v[0]), self.e(v[1]), self.e(v[2]))
    }

    /// Whether `e` is the constant `v`.
    pub fn is(&self, e: E, v: f32) -> bool {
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

    /// `m * p + t`, read as `p - offset` where `m` is the identity.
    pub fn transform_point(&self, m: &[E; 9], t: &V3, p: &Ex) -> Ex {
        const ID: [f32; 9] = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0];
        if m.iter().zip(ID).all(|(&e, v)| self.is(e, v)) {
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
}
