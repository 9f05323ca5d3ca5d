//! Scalar expressions as a hash-consed DAG, folded as they are built.

use std::collections::HashMap;

pub use sdfc_scene::expr::{BinOp, Func};

/// An expression's index in its [`ExprPool`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct E(pub u32);

/// A 3-vector of expressions.
pub type V3 = [E; 3];

/// One expression node; constants are stored as bits so nodes can be hashed.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum ENode {
    /// A constant.
    Const(u32),
    /// Seconds since the start.
    Time,
    /// `-a`.
    Neg(E),
    /// `a op b`.
    Bin(BinOp, E, E),
    /// `f(args)`.
    Call(Func, Vec<E>),
}

/// All expressions of a program, each distinct node stored once.
#[derive(Debug, Clone)]
pub struct ExprPool {
    nodes: Vec<ENode>,
    index: HashMap<ENode, E>,
    /// Whether constants are folded and identities removed while building (off only to test
    /// that folding does not change results).
    pub fold: bool,
}

impl Default for ExprPool {
    fn default() -> Self {
        ExprPool::new(true)
    }
}

impl ExprPool {
    /// An empty pool.
    pub fn new(fold: bool) -> Self {
        ExprPool {
            nodes: vec![],
            index: HashMap::new(),
            fold,
        }
    }

    /// The node behind `e`.
    pub fn node(&self, e: E) -> &ENode {
        &self.nodes[e.0 as usize]
    }

    fn intern(&mut self, n: ENode) -> E {
        if let Some(&e) = self.index.get(&n) {
            return e;
        }
        let e = E(self.nodes.len() as u32);
        self.nodes.push(n.clone());
        self.index.insert(n, e);
        e
    }

    /// A constant.
    pub fn c(&mut self, v: f32) -> E {
        // One zero: -0.0 and 0.0 print and behave alike here.
        let v = if v == 0.0 { 0.0 } else { v };
        self.intern(ENode::Const(v.to_bits()))
    }

    /// `time`.
    pub fn time(&mut self) -> E {
        self.intern(ENode::Time)
    }

    /// The constant value of `e`, if it is one.
    pub fn constant(&self, e: E) -> Option<f32> {
        match self.node(e) {
            ENode::Const(b) => Some(f32::from_bits(*b)),
            _ => None,
        }
    }

    /// Whether `e` is the constant `v`.
    pub fn is(&self, e: E, v: f32) -> bool {
        self.constant(e) == Some(v)
    }

    /// The value of `e` if it never changes, folded or not: analyses (bounds, Lipschitz) use
    /// this so an unfolded program is analysed exactly like its folded twin.
    pub fn known(&self, e: E) -> Option<f32> {
        let r = self.range(e);
        (r.lo == r.hi).then_some(r.lo)
    }

    /// Whether `e` always equals `v`, folded or not.
    pub fn known_is(&self, e: E, v: f32) -> bool {
        self.known(e) == Some(v)
    }

    /// `-a`.
    pub fn neg(&mut self, a: E) -> E {
        if self.fold {
            if let Some(v) = self.constant(a) {
                return self.c(-v);
            }
            if let ENode::Neg(inner) = *self.node(a) {
                return inner;
            }
        }
        self.intern(ENode::Neg(a))
    }

    /// `a op b`, folded.
    pub fn bin(&mut self, op: BinOp, a: E, b: E) -> E {
        if self.fold {
            if let (Some(x), Some(y)) = (self.constant(a), self.constant(b)) {
                return self.c(op.apply(x, y));
            }
            match op {
                BinOp::Add if self.is(a, 0.0) => return b,
                BinOp::Add | BinOp::Sub if self.is(b, 0.0) => return a,
                BinOp::Sub if self.is(a, 0.0) => return self.neg(b),
                BinOp::Mul if self.is(a, 1.0) => return b,
                BinOp::Mul | BinOp::Div if self.is(b, 1.0) => return a,
                BinOp::Mul if self.is(a, 0.0) || self.is(b, 0.0) => return self.c(0.0),
                BinOp::Mul if self.is(a, -1.0) => return self.neg(b),
                BinOp::Mul if self.is(b, -1.0) => return self.neg(a),
                _ => {}
            }
            // (x * c1) * c2 = x * (c1 * c2): keeps unit conversions such as degrees folded.
            if let (BinOp::Mul, Some(c2), ENode::Bin(BinOp::Mul, x, c1)) =
                (op, self.constant(b), self.node(a).clone())
                && let Some(c1) = self.constant(c1)
            {
                let c = self.c(c1 * c2);
                return self.mul(x, c);
            }
        }
        self.intern(ENode::Bin(op, a, b))
    }

    /// `a + b`.
    pub fn add(&mut self, a: E, b: E) -> E {
        self.bin(BinOp::Add, a, b)
    }

    /// `a - b`.
    pub fn sub(&mut self, a: E, b: E) -> E {
        self.bin(BinOp::Sub, a, b)
    }

    /// `a * b`.
    pub fn mul(&mut self, a: E, b: E) -> E {
        self.bin(BinOp::Mul, a, b)
    }

    /// `a / b`.
    pub fn div(&mut self, a: E, b: E) -> E {
        self.bin(BinOp::Div, a, b)
    }

    /// `f(args)`, folded when every argument is constant.
    pub fn call(&mut self, f: Func, args: Vec<E>) -> E {
        if self.fold {
            let vals: Option<Vec<f32>> = args.iter().map(|&a| self.constant(a)).collect();
            if let Some(vals) = vals {
                return self.c(f.apply(&vals));
            }
        }
        self.intern(ENode::Call(f, args))
    }

    /// Whether `e` depends on `time`.
    pub fn uses_time(&self, e: E) -> bool {
        match self.node(e) {
            ENode::Const(_) => false,
            ENode::Time => true,
            ENode::Neg(a) => self.uses_time(*a),
            ENode::Bin(_, a, b) => self.uses_time(*a) || self.uses_time(*b),
            ENode::Call(_, args) => args.iter().any(|&a| self.uses_time(a)),
        }
    }

    /// The value of `e` at `time`.
    pub fn eval(&self, e: E, time: f32) -> f32 {
        match self.node(e) {
            ENode::Const(b) => f32::from_bits(*b),
            ENode::Time => time,
            ENode::Neg(a) => -self.eval(*a, time),
            ENode::Bin(op, a, b) => op.apply(self.eval(*a, time), self.eval(*b, time)),
            ENode::Call(f, args) => {
                let vals: Vec<f32> = args.iter().map(|&a| self.eval(a, time)).collect();
                f.apply(&vals)
            }
        }
    }

    /// Evaluates a vector.
    pub fn eval3(&self, v: V3, time: f32) -> [f32; 3] {
        [
            self.eval(v[0], time),
            self.eval(v[1], time),
            self.eval(v[2], time),
        ]
    }

    /// A range containing every value `e` takes over all times (possibly infinite).
    pub fn range(&self, e: E) -> Interval {
        match self.node(e) {
            ENode::Const(b) => Interval::point(f32::from_bits(*b)),
            ENode::Time => Interval::new(f32::NEG_INFINITY, f32::INFINITY),
            ENode::Neg(a) => {
                let r = self.range(*a);
                Interval::new(-r.hi, -r.lo)
            }
            ENode::Bin(op, a, b) => {
                let (x, y) = (self.range(*a), self.range(*b));
                match op {
                    BinOp::Add => Interval::new(x.lo + y.lo, x.hi + y.hi),
                    BinOp::Sub => Interval::new(x.lo - y.hi, x.hi - y.lo),
                    BinOp::Mul => {
                        Interval::hull(&[x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi])
                    }
                    BinOp::Div if y.lo > 0.0 || y.hi < 0.0 => {
                        Interval::hull(&[x.lo / y.lo, x.lo / y.hi, x.hi / y.lo, x.hi / y.hi])
                    }
                    BinOp::Div => Interval::everything(),
                }
            }
            ENode::Call(f, args) => {
                let r: Vec<Interval> = args.iter().map(|&a| self.range(a)).collect();
                match f {
                    Func::Sin | Func::Cos => trig_range(*f, r[0]),
                    Func::Abs => {
                        let x = r[0];
                        if x.lo >= 0.0 {
                            x
                        } else if x.hi <= 0.0 {
                            Interval::new(-x.hi, -x.lo)
                        } else {
                            Interval::new(0.0, (-x.lo).max(x.hi))
                        }
                    }
                    Func::Min => Interval::new(r[0].lo.min(r[1].lo), r[0].hi.min(r[1].hi)),
                    Func::Max => Interval::new(r[0].lo.max(r[1].lo), r[0].hi.max(r[1].hi)),
                    Func::Clamp => Interval::new(
                        r[0].lo.max(r[1].lo).min(r[2].hi),
                        r[0].hi.max(r[1].lo).min(r[2].hi),
                    ),
                    Func::Sqrt => Interval::new(r[0].lo.max(0.0).sqrt(), r[0].hi.max(0.0).sqrt()),
                    Func::Floor => Interval::new(r[0].lo.floor(), r[0].hi.floor()),
                    Func::Fract | Func::Smoothstep => Interval::new(0.0, 1.0),
                    Func::Sign => Interval::new(-1.0, 1.0),
                    Func::Exp => Interval::new(r[0].lo.exp(), r[0].hi.exp()),
                    Func::Mod if r[1].lo > 0.0 => Interval::new(0.0, r[1].hi),
                    Func::Mix => {
                        let t = r[2];
                        let ends = [r[0].lo, r[0].hi, r[1].lo, r[1].hi];
                        if t.lo >= 0.0 && t.hi <= 1.0 {
                            Interval::hull(&ends)
                        } else {
                            Interval::everything()
                        }
                    }
                    _ => Interval::everything(),
                }
            }
        }
    }

    /// The largest absolute value `e` takes.
    pub fn max_abs(&self, e: E) -> f32 {
        let r = self.range(e);
        r.lo.abs().max(r.hi.abs())
    }
}

fn trig_range(f: Func, x: Interval) -> Interval {
    if (x.hi - x.lo).is_nan() || x.hi - x.lo >= std::f32::consts::TAU || !x.lo.is_finite() {
        return Interval::new(-1.0, 1.0);
    }
    // Sample the ends and every extremum inside.
    let shift = if f == Func::Cos {
        0.0
    } else {
        std::f32::consts::FRAC_PI_2
    };
    let mut vals = vec![f.apply(&[x.lo]), f.apply(&[x.hi])];
    let first = ((x.lo - shift) / std::f32::consts::PI).ceil() as i64;
    let last = ((x.hi - shift) / std::f32::consts::PI).floor() as i64;
    for k in first..=last {
        vals.push(if k % 2 == 0 { 1.0 } else { -1.0 });
    }
    Interval::hull(&vals)
}

/// A closed range of reals, with infinite ends allowed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower end.
    pub lo: f32,
    /// Upper end.
    pub hi: f32,
}

impl Interval {
    /// `[lo, hi]`; NaN ends widen to everything.
    pub fn new(lo: f32, hi: f32) -> Self {
        if lo.is_nan() || hi.is_nan() {
            Interval::everything()
        } else {
            Interval { lo, hi }
        }
    }

    /// A single value.
    pub fn point(v: f32) -> Self {
        Interval::new(v, v)
    }

    /// All reals.
    pub fn everything() -> Self {
        Interval {
            lo: f32::NEG_INFINITY,
            hi: f32::INFINITY,
        }
    }

    /// The smallest interval holding `vals`.
    pub fn hull(vals: &[f32]) -> Self {
        if vals.iter().any(|v| v.is_nan()) {
            return Interval::everything();
        }
        Interval {
            lo: vals.iter().copied().fold(f32::INFINITY, f32::min),
            hi: vals.iter().copied().fold(f32::NEG_INFINITY, f32::max),
        }
    }
}

impl ExprPool {
    /// How many expressions the pool holds.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the pool is empty.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Evaluates `e` given the values of every earlier expression.
    pub fn eval_with(&self, e: E, time: f32, earlier: &[f32]) -> f32 {
        let v = |x: &E| earlier[x.0 as usize];
        match self.node(e) {
            ENode::Const(b) => f32::from_bits(*b),
            ENode::Time => time,
            ENode::Neg(a) => -v(a),
            ENode::Bin(op, a, b) => op.apply(v(a), v(b)),
            ENode::Call(f, args) => {
                let vals: Vec<f32> = args.iter().map(v).collect();
                f.apply(&vals)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folds_constants_and_identities() {
        let mut p = ExprPool::default();
        let two = p.c(2.0);
        let three = p.c(3.0);
        let t = p.time();
        let six = p.mul(two, three);
        assert_eq!(p.constant(six), Some(6.0));
        let zero = p.c(0.0);
        let one = p.c(1.0);
        assert_eq!(p.add(t, zero), t);
        assert_eq!(p.mul(one, t), t);
        let nn = p.neg(t);
        assert_eq!(p.neg(nn), t);
        let s = p.call(Func::Sin, vec![zero]);
        assert_eq!(p.constant(s), Some(0.0));
        // Hash-consing: the same expression twice is one node.
        let a = p.call(Func::Sin, vec![t]);
        let b = p.call(Func::Sin, vec![t]);
        assert_eq!(a, b);
    }

    #[test]
    fn unfolded_pool_keeps_the_arithmetic() {
        let mut p = ExprPool::new(false);
        let two = p.c(2.0);
        let three = p.c(3.0);
        let six = p.mul(two, three);
        assert_eq!(p.constant(six), None);
        assert_eq!(p.eval(six, 0.0), 6.0);
    }

    #[test]
    fn ranges_cover_all_times() {
        let mut p = ExprPool::default();
        let t = p.time();
        let s = p.call(Func::Sin, vec![t]);
        let half = p.c(0.5);
        let e = p.mul(s, half);
        assert_eq!(p.range(e), Interval::new(-0.5, 0.5));
        let q = p.c(0.25);
        let c = p.call(Func::Cos, vec![q]);
        assert_eq!(p.range(c), Interval::point(0.25f32.cos()));
        assert_eq!(
            trig_range(Func::Sin, Interval::new(0.0, 2.0)),
            Interval::new(0.0, 1.0)
        );
    }
}
