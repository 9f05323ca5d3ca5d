//! Printers from the AST to WGSL and GLSL source text.

use sdfc_ir::expr::BinOp;

use crate::ast::{Callee, Const, Ex, Function, St, Ty};

/// A shading language family.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Lang {
    /// WGSL.
    Wgsl,
    /// GLSL (every dialect shares the body).
    Glsl,
}

/// Text from the user (a scene name, a file path) made safe for a one-line comment in every
/// dialect: printable ASCII only, so no newline can end the comment and no driver that rejects
/// non-ASCII source sees any.
pub fn comment_text(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c == ' ' || c.is_ascii_graphic() {
                c
            } else {
                '?'
            }
        })
        .collect()
}

/// A number with no literal in any shading language (an infinity or NaN): the printers refuse
/// it rather than write `inf` or `NaN`, which no dialect accepts.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the number {0} has no literal in a shader")]
pub struct NonFinite(pub f32);

/// Formats a float so it reads back as the same f32 and is a float literal in both languages;
/// infinities and NaN are an error, never text.
pub fn float(v: f32) -> Result<String, NonFinite> {
    if !v.is_finite() {
        return Err(NonFinite(v));
    }
    let v = if v == 0.0 { 0.0 } else { v };
    let s = format!("{v:?}");
    Ok(if s.contains(['.', 'e', 'E']) {
        s
    } else {
        format!("{s}.0")
    })
}

/// The name of built-in expression function `name` in `lang`, where the dialects differ.
fn builtin(lang: Lang, name: &str) -> &str {
    match (lang, name) {
        // GLSL spells the two-argument arctangent as an overload of `atan`.
        (Lang::Glsl, "atan2") => "atan",
        // The expression language rounds halves to even (WGSL's `round`); GLSL's `round`
        // leaves halves to the implementation, `roundEven` does not.
        (Lang::Glsl, "round") => "roundEven",
        _ => name,
    }
}

fn ty(lang: Lang, t: Ty) -> &'static str {
    match (lang, t) {
        (Lang::Wgsl, Ty::F32) => "f32",
        (Lang::Wgsl, Ty::I32) => "i32",
        (Lang::Wgsl, Ty::Bool) => "bool",
        (Lang::Wgsl, Ty::Vec2) => "vec2<f32>",
        (Lang::Wgsl, Ty::Vec3) => "vec3<f32>",
        (Lang::Glsl, Ty::F32) => "float",
        (Lang::Glsl, Ty::I32) => "int",
        (Lang::Glsl, Ty::Bool) => "bool",
        (Lang::Glsl, Ty::Vec2) => "vec2",
        (Lang::Glsl, Ty::Vec3) => "vec3",
        (_, Ty::Sample) => "Sample",
    }
}

fn prec(e: &Ex) -> u8 {
    match e {
        Ex::Bin(BinOp::Add | BinOp::Sub, ..) => 1,
        Ex::Bin(BinOp::Mul | BinOp::Div, ..) => 2,
        Ex::Neg(_) => 3,
        Ex::F(v) if *v < 0.0 => 3,
        Ex::I(v) if *v < 0 => 3,
        _ => 4,
    }
}

/// Prints one expression.
pub fn expr(lang: Lang, e: &Ex) -> Result<String, NonFinite> {
    Ok(match e {
        Ex::F(v) => float(*v)?,
        Ex::I(v) => v.to_string(),
        Ex::B(v) => v.to_string(),
        Ex::Var(n) => n.clone(),
        Ex::Time => match lang {
            Lang::Wgsl => "u.time".into(),
            Lang::Glsl => "u_time".into(),
        },
        Ex::Vec3(c) => {
            let head = if lang == Lang::Wgsl {
                "vec3<f32>"
            } else {
                "vec3"
            };
            if let [Ex::F(a), Ex::F(b), Ex::F(c)] = c.as_ref()
                && a == b
                && b == c
            {
                return Ok(format!("{head}({})", float(*a)?));
            }
            format!(
                "{head}({}, {}, {})",
                expr(lang, &c[0])?,
                expr(lang, &c[1])?,
                expr(lang, &c[2])?
            )
        }
        Ex::Call(callee, args) => {
            let args: Vec<String> = args
                .iter()
                .map(|a| expr(lang, a))
                .collect::<Result<_, _>>()?;
            let name = match callee {
                Callee::Builtin(name) => builtin(lang, name),
                Callee::Prelude(name) => name.as_str(),
                Callee::Scene(name) => name,
            };
            format!("{name}({})", args.join(", "))
        }
        Ex::Bin(op, a, b) => {
            let p = prec(e);
            let left = wrap(lang, a, prec(a) < p)?;
            // a - (b - c) and a / (b * c) keep their parentheses.
            let right = wrap(
                lang,
                b,
                prec(b) < p
                    || (prec(b) == p && matches!(op, BinOp::Sub | BinOp::Div))
                    || prec(b) == 3,
            )?;
            format!("{left} {} {right}", op.symbol())
        }
        Ex::Neg(a) => format!("-{}", wrap(lang, a, prec(a) < 4)?),
        Ex::Member(a, f) => format!("{}.{f}", wrap(lang, a, prec(a) < 4)?),
    })
}

fn wrap(lang: Lang, e: &Ex, parens: bool) -> Result<String, NonFinite> {
    let s = expr(lang, e)?;
    Ok(if parens { format!("({s})") } else { s })
}

/// Prints a constant declaration.
pub fn constant(lang: Lang, c: &Const) -> Result<String, NonFinite> {
    let value = expr(lang, &c.value)?;
    Ok(match lang {
        Lang::Wgsl => format!(
            "// {}\nconst {}: {} = {value};\n",
            c.doc,
            c.name,
            ty(lang, c.ty)
        ),
        Lang::Glsl => format!(
            "// {}\nconst {} {} = {value};\n",
            c.doc,
            ty(lang, c.ty),
            c.name
        ),
    })
}

/// Prints a function.
pub fn function(lang: Lang, f: &Function) -> Result<String, NonFinite> {
    let mut out = String::new();
    for d in &f.doc {
        out.push_str(&format!("// {d}\n"));
    }
    let params: Vec<String> = f
        .params
        .iter()
        .map(|(n, t)| match lang {
            Lang::Wgsl => format!("{n}: {}", ty(lang, *t)),
            Lang::Glsl => format!("{} {n}", ty(lang, *t)),
        })
        .collect();
    match lang {
        Lang::Wgsl => out.push_str(&format!(
            "fn {}({}) -> {} {{\n",
            f.name,
            params.join(", "),
            ty(lang, f.ret)
        )),
        Lang::Glsl => out.push_str(&format!(
            "{} {}({}) {{\n",
            ty(lang, f.ret),
            f.name,
            params.join(", ")
        )),
    }
    statements(lang, &f.body, 1, &mut out)?;
    out.push_str("}\n");
    Ok(out)
}

fn statements(lang: Lang, body: &[St], depth: usize, out: &mut String) -> Result<(), NonFinite> {
    let pad = "    ".repeat(depth);
    for s in body {
        match s {
            St::Let {
                name,
                ty: t,
                value,
                comment,
            } => {
                let v = expr(lang, value)?;
                let c = comment
                    .as_ref()
                    .map_or(String::new(), |c| format!(" // {c}"));
                match lang {
                    Lang::Wgsl => {
                        out.push_str(&format!("{pad}let {name}: {} = {v};{c}\n", ty(lang, *t)))
                    }
                    Lang::Glsl => {
                        out.push_str(&format!("{pad}{} {name} = {v};{c}\n", ty(lang, *t)))
                    }
                }
            }
            St::Var { name, ty: t, value } => {
                let v = expr(lang, value)?;
                match lang {
                    Lang::Wgsl => {
                        out.push_str(&format!("{pad}var {name}: {} = {v};\n", ty(lang, *t)))
                    }
                    Lang::Glsl => out.push_str(&format!("{pad}{} {name} = {v};\n", ty(lang, *t))),
                }
            }
            St::Assign { name, value } => {
                out.push_str(&format!("{pad}{name} = {};\n", expr(lang, value)?))
            }
            St::IfLess {
                lhs,
                rhs,
                then,
                otherwise,
            } => {
                out.push_str(&format!(
                    "{pad}if ({} < {}) {{\n",
                    expr(lang, lhs)?,
                    expr(lang, rhs)?
                ));
                statements(lang, then, depth + 1, out)?;
                if !otherwise.is_empty() {
                    out.push_str(&format!("{pad}}} else {{\n"));
                    statements(lang, otherwise, depth + 1, out)?;
                }
                out.push_str(&format!("{pad}}}\n"));
            }
            St::Comment(c) => out.push_str(&format!("{pad}// {c}\n")),
            St::Return(e) => out.push_str(&format!("{pad}return {};\n", expr(lang, e)?)),
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comment_text_cannot_break_out_of_a_comment() {
        assert_eq!(comment_text("Task 6:\nrings"), "Task 6:?rings");
        assert_eq!(comment_text("Tâche\u{2028}1"), "T?che?1");
    }

    #[test]
    fn floats_read_back_exactly() {
        for v in [1.0f32, 0.2, -3.0, 1e-5, 3.4e38, 0.1 + 0.2] {
            let s = float(v).unwrap();
            assert_eq!(s.parse::<f32>().unwrap(), v, "{s}");
            assert!(s.contains(['.', 'e']), "{s}");
        }
    }

    #[test]
    fn parentheses_follow_precedence() {
        let a = || Ex::var("a");
        let b = || Ex::var("b");
        let sum = Ex::bin(BinOp::Add, a(), b());
        assert_eq!(
            expr(Lang::Glsl, &Ex::bin(BinOp::Mul, sum.clone(), a())).unwrap(),
            "(a + b) * a"
        );
        assert_eq!(
            expr(Lang::Glsl, &Ex::bin(BinOp::Sub, a(), sum)).unwrap(),
            "a - (a + b)"
        );
        assert_eq!(
            expr(Lang::Glsl, &Ex::bin(BinOp::Sub, a(), Ex::F(-2.0))).unwrap(),
            "a - (-2.0)"
        );
        assert_eq!(
            expr(Lang::Wgsl, &Ex::vec3(Ex::F(1.0), Ex::F(1.0), Ex::F(1.0))).unwrap(),
            "vec3<f32>(1.0)"
        );
        assert_eq!(expr(Lang::Wgsl, &Ex::Time).unwrap(), "u.time");
    }

    #[test]
    fn no_printer_writes_a_non_finite_literal() {
        for bad in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            assert!(float(bad).is_err(), "{bad} printed");
            for lang in [Lang::Wgsl, Lang::Glsl] {
                // Deep inside an expression, a vector or a function body: still an error.
                let inside = Ex::bin(BinOp::Add, Ex::var("a"), Ex::call("sin", vec![Ex::F(bad)]));
                assert!(expr(lang, &inside).is_err());
                assert!(expr(lang, &Ex::vec3(Ex::F(bad), Ex::F(bad), Ex::F(bad))).is_err());
                let f = Function {
                    name: "f".into(),
                    doc: vec![],
                    params: vec![],
                    ret: Ty::F32,
                    body: vec![St::Return(inside.clone())],
                };
                assert!(function(lang, &f).is_err());
            }
        }
    }

    #[test]
    fn atan2_and_round_are_spelled_per_dialect() {
        let call = |n: &'static str| Ex::call(n, vec![Ex::var("y"), Ex::var("x")]);
        assert_eq!(expr(Lang::Wgsl, &call("atan2")).unwrap(), "atan2(y, x)");
        assert_eq!(expr(Lang::Glsl, &call("atan2")).unwrap(), "atan(y, x)");
        let round = Ex::call("round", vec![Ex::var("x")]);
        assert_eq!(expr(Lang::Wgsl, &round).unwrap(), "round(x)");
        assert_eq!(expr(Lang::Glsl, &round).unwrap(), "roundEven(x)");
    }
}
