//! The statements of the function being built and its variable numbering.

use crate::ast::{Ex, St, Ty};

/// How many operands one expression combines before the running value is bound to a
/// variable: long unions become a flat run of bindings, not one deeply nested expression.
const CHAIN: usize = 8;

/// What a binding holds, which picks its name's letter.
#[derive(Debug, Clone, Copy)]
pub enum Slot {
    /// A point (`p1`, `p2`, ...).
    Point,
    /// A distance (`d1`, ...).
    Distance,
    /// A sample (`s1`, ...).
    Sample,
}

impl Slot {
    fn ty(self) -> Ty {
        match self {
            Slot::Point => Ty::Vec3,
            Slot::Distance => Ty::F32,
            Slot::Sample => Ty::Sample,
        }
    }
}

/// Statements and variable counters of one function.
#[derive(Default)]
pub struct Body {
    /// The statements so far.
    pub stmts: Vec<St>,
    next: [usize; 3],
}

impl Body {
    /// Binds `value` to a fresh variable of `slot`'s kind and returns the variable.
    pub fn bind(&mut self, slot: Slot, value: Ex, comment: Option<String>) -> Ex {
        self.bind_as(slot, slot.ty(), value, comment)
    }

    /// [`Body::bind`] with another type than the slot's own (a rotated pair is a point
    /// binding of two components).
    pub fn bind_as(&mut self, slot: Slot, ty: Ty, value: Ex, comment: Option<String>) -> Ex {
        let (letter, counter) = match slot {
            Slot::Point => ('p', &mut self.next[0]),
            Slot::Distance => ('d', &mut self.next[1]),
            Slot::Sample => ('s', &mut self.next[2]),
        };
        *counter += 1;
        let name = format!("{letter}{counter}");
        self.stmts.push(St::Let {
            name: name.clone(),
            ty,
            value,
            comment,
        });
        Ex::Var(name)
    }

    /// Folds `operands` with `combine`, generating each operand in order with `operand` (which
    /// gets `state`, the generator, and this body) and
    /// binding the running value to a `slot` variable after every [`CHAIN`] operands (never
    /// after the last): the one chain binding of n-ary operations.
    pub fn chain<T, G>(
        &mut self,
        state: &mut G,
        slot: Slot,
        operands: &[T],
        mut operand: impl FnMut(&mut G, &mut Body, &T) -> Ex,
        combine: impl Fn(Ex, Ex) -> Ex,
    ) -> Ex {
        let mut acc = operand(state, self, &operands[0]);
        for (i, o) in operands[1..].iter().enumerate() {
            let next = operand(state, self, o);
            acc = combine(acc, next);
            if i % CHAIN == CHAIN - 1 && i + 2 < operands.len() {
                acc = self.bind(slot, acc, None);
            }
        }
        acc
    }
}
