//! A small typed shader AST: just what generated scene code needs, printed per language.

use sdfc_ir::expr::BinOp;

use crate::prelude::Name;

/// A value type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    /// 32-bit float.
    F32,
    /// 32-bit signed integer.
    I32,
    /// A boolean.
    Bool,
    /// Two floats.
    Vec2,
    /// Three floats.
    Vec3,
    /// The prelude's `Sample` struct.
    Sample,
}

/// An expression.
#[derive(Debug, Clone, PartialEq)]
pub enum Ex {
    /// A float literal.
    F(f32),
    /// An integer literal.
    I(i32),
    /// A boolean literal.
    B(bool),
    /// A variable, parameter or constant.
    Var(String),
    /// The time uniform.
    Time,
    /// `vec3(x, y, z)`.
    Vec3(Box<[Ex; 3]>),
    /// A function call.
    Call(Callee, Vec<Ex>),
    /// Arithmetic.
    Bin(BinOp, Box<Ex>, Box<Ex>),
    /// Negation.
    Neg(Box<Ex>),
    /// A swizzle or struct field: `e.xz`, `s.d`.
    Member(Box<Ex>, &'static str),
}

impl Ex {
    /// A variable.
    pub fn var(name: impl Into<String>) -> Ex {
        Ex::Var(name.into())
    }

    /// A call of a built-in function of the shading language.
    pub fn call(name: &'static str, args: Vec<Ex>) -> Ex {
        Ex::Call(Callee::Builtin(name), args)
    }

    /// A call of a prelude function.
    pub fn prelude(name: Name, args: Vec<Ex>) -> Ex {
        Ex::Call(Callee::Prelude(name), args)
    }

    /// A call of a function generated for the scene.
    pub fn scene(name: impl Into<String>, args: Vec<Ex>) -> Ex {
        Ex::Call(Callee::Scene(name.into()), args)
    }

    /// `vec3(x, y, z)`.
    pub fn vec3(x: Ex, y: Ex, z: Ex) -> Ex {
        Ex::Vec3(Box::new([x, y, z]))
    }

    /// `a op b`, dropping multiplications by 1 and additions of 0 so output stays readable.
    pub fn bin(op: BinOp, a: Ex, b: Ex) -> Ex {
        match (op, &a, &b) {
            (BinOp::Mul, Ex::F(v), _) if *v == 1.0 => b,
            (BinOp::Mul | BinOp::Div, _, Ex::F(v)) if *v == 1.0 => a,
            (BinOp::Add, Ex::F(v), _) if *v == 0.0 => b,
            (BinOp::Add | BinOp::Sub, _, Ex::F(v)) if *v == 0.0 => a,
            _ => Ex::Bin(op, Box::new(a), Box::new(b)),
        }
    }

    /// `e.field`.
    pub fn member(self, field: &'static str) -> Ex {
        Ex::Member(Box::new(self), field)
    }

    /// Whether this is a plain name or literal (safe to repeat without a `let`).
    pub fn is_atom(&self) -> bool {
        matches!(self, Ex::F(_) | Ex::I(_) | Ex::B(_) | Ex::Var(_) | Ex::Time)
    }
}

/// The function a call calls.
#[derive(Debug, Clone, PartialEq)]
pub enum Callee {
    /// A built-in of the shading language (`min`, `length`), spelled per dialect.
    Builtin(&'static str),
    /// A prelude item.
    Prelude(Name),
    /// A function generated for the scene.
    Scene(String),
}

/// A statement.
#[derive(Debug, Clone, PartialEq)]
pub enum St {
    /// An immutable binding, with an optional trailing comment.
    Let {
        /// Variable name.
        name: String,
        /// Its type.
        ty: Ty,
        /// Its value.
        value: Ex,
        /// Where it came from.
        comment: Option<String>,
    },
    /// A mutable variable.
    Var {
        /// Variable name.
        name: String,
        /// Its type.
        ty: Ty,
        /// Its first value.
        value: Ex,
    },
    /// `name = value;`.
    Assign {
        /// The variable.
        name: String,
        /// Its new value.
        value: Ex,
    },
    /// `if (lhs < rhs) { then } else { otherwise }` (no `else` when it is empty).
    IfLess {
        /// Left side.
        lhs: Ex,
        /// Right side.
        rhs: Ex,
        /// The block.
        then: Vec<St>,
        /// The other block.
        otherwise: Vec<St>,
    },
    /// A comment line.
    Comment(String),
    /// `return e;`.
    Return(Ex),
}

/// A function.
#[derive(Debug, Clone, PartialEq)]
pub struct Function {
    /// Comment lines above it.
    pub doc: Vec<String>,
    /// Its name.
    pub name: String,
    /// Parameters.
    pub params: Vec<(String, Ty)>,
    /// Return type.
    pub ret: Ty,
    /// Body.
    pub body: Vec<St>,
}

/// A module-level constant.
#[derive(Debug, Clone, PartialEq)]
pub struct Const {
    /// Its name.
    pub name: String,
    /// Its type.
    pub ty: Ty,
    /// Its value.
    pub value: Ex,
    /// What it means.
    pub doc: String,
}
