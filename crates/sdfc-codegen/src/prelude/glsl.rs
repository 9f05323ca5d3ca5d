//! One prelude item's WGSL printed as GLSL. The text is rewritten token by token, so its
//! layout and comments stay as written; naga (through [`Typed`]) supplies what the text does
//! not say: the types of `let` and `var` declarations and of literals and `select`s.

use std::collections::{HashMap, HashSet};

use super::glsl_names as names;
use super::lex::{Kind, Token};
use super::typing::{FunctionTypes, Typed};

/// A translation failure: the byte offset in the item's text and what is wrong there.
pub type Failure = (usize, String);

/// What naga says about the module an item was typed in.
pub struct Facts<'a> {
    /// The module.
    pub typed: &'a Typed,
    /// [`Typed::float_literals`].
    pub floats: &'a HashSet<usize>,
    /// [`Typed::vector_selects`].
    pub vector_selects: &'a HashSet<usize>,
    /// Where the item's text starts in the module's source.
    pub base: usize,
}

/// The GLSL text of one item whose WGSL tokens are `toks`.
pub fn item(toks: &[Token<'_>], facts: &Facts<'_>) -> Result<String, Failure> {
    let mut p = Printer {
        toks,
        facts,
        decls: FunctionTypes::default(),
        known: HashMap::new(),
    };
    let mut out = String::new();
    let mut i = 0;
    while i < toks.len() {
        let t = toks[i];
        if t.is_trivia() {
            out.push_str(t.text);
            i += 1;
            continue;
        }
        let (text, next) = match t.text {
            "struct" => p.structure(i)?,
            "fn" => p.function(i)?,
            "const" => p.module_constant(i)?,
            "var" => p.module_variable(i)?,
            _ => return Err(p.unexpected(i, "`fn`, `struct`, `const` or `var<private>`")),
        };
        out.push_str(&text);
        i = next;
    }
    Ok(out)
}

struct Printer<'t, 'a> {
    toks: &'t [Token<'t>],
    facts: &'a Facts<'a>,
    /// The current function's declarations, as naga typed them.
    decls: FunctionTypes,
    /// The GLSL types of the names declared so far in the current function.
    known: HashMap<String, String>,
}

impl<'t> Printer<'t, '_> {
    /// The index of the first token at or after `i` that is not trivia.
    fn sig(&self, mut i: usize) -> usize {
        while i < self.toks.len() && self.toks[i].is_trivia() {
            i += 1;
        }
        i
    }

    fn at(&self, i: usize) -> usize {
        self.toks.get(i).map_or_else(
            || self.toks.last().map_or(0, |t| t.at + t.text.len()),
            |t| t.at,
        )
    }

    fn text(&self, i: usize) -> &str {
        self.toks.get(i).map_or("the end of the item", |t| t.text)
    }

    fn unexpected(&self, i: usize, wanted: &str) -> Failure {
        (
            self.at(i),
            format!("expected {wanted}, found `{}`", self.text(i)),
        )
    }

    /// Skips trivia to `s` and past it.
    fn expect(&self, i: usize, s: &str) -> Result<usize, Failure> {
        let i = self.sig(i);
        if self.toks.get(i).is_some_and(|t| t.is(s)) {
            Ok(i + 1)
        } else {
            Err(self.unexpected(i, &format!("`{s}`")))
        }
    }

    /// A name that GLSL can take as it is, and the index after it.
    fn name(&self, i: usize) -> Result<(&'t str, usize), Failure> {
        let i = self.sig(i);
        let toks: &'t [Token<'t>] = self.toks;
        match toks.get(i) {
            Some(t) if t.kind == Kind::Ident => {
                if names::reserved(t.text) {
                    return Err((
                        t.at,
                        format!("`{}` is a reserved word in GLSL: rename it", t.text),
                    ));
                }
                Ok((t.text, i + 1))
            }
            _ => Err(self.unexpected(i, "a name")),
        }
    }

    /// The index of the bracket that closes the one at `open`.
    fn closing(&self, open: usize) -> Result<usize, Failure> {
        let mut depth = 0usize;
        for (j, t) in self.toks.iter().enumerate().skip(open) {
            match t.text {
                "(" | "[" | "{" if !t.is_trivia() => depth += 1,
                ")" | "]" | "}" if !t.is_trivia() => {
                    depth -= 1;
                    if depth == 0 {
                        return Ok(j);
                    }
                }
                _ => {}
            }
        }
        Err((
            self.at(open),
            format!("`{}` is never closed", self.text(open)),
        ))
    }

    /// A WGSL type written at `i`, in GLSL, and the index after it.
    fn ty(&self, i: usize) -> Result<(String, usize), Failure> {
        let i = self.sig(i);
        let Some(t) = self.toks.get(i).filter(|t| t.kind == Kind::Ident) else {
            return Err(self.unexpected(i, "a type"));
        };
        let open = self.sig(i + 1);
        if names::is_generic(t.text) && self.toks.get(open).is_some_and(|o| o.is("<")) {
            let (inner, after) = self.name(open + 1)?;
            let close = self.expect(after, ">")?;
            let glsl = names::generic(t.text, inner).map_err(|e| (t.at, e))?;
            return Ok((glsl, close));
        }
        if let Some(s) = names::scalar(t.text) {
            return Ok((s.to_string(), i + 1));
        }
        if let Some(s) = names::shorthand(t.text) {
            return Ok((s, i + 1));
        }
        if matches!(t.text, "f16" | "f64" | "i64" | "u64") || names::is_generic(t.text) {
            return Err((
                t.at,
                format!("`{}` has no GLSL 3.30 / ES 3.00 spelling", t.text),
            ));
        }
        self.name(i).map(|(n, next)| (n.to_string(), next))
    }

    /// `struct NAME { member: type, ... }` as `struct NAME { type member; ... };`.
    fn structure(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let (name, after) = self.name(i + 1)?;
        let mut out = format!("struct {name} {{");
        let mut j = self.expect(after, "{")?;
        loop {
            while self.toks.get(j).is_some_and(|t| t.is_trivia()) {
                out.push_str(self.toks[j].text);
                j += 1;
            }
            if self.toks.get(j).is_some_and(|t| t.is("}")) {
                out.push_str("};");
                j += 1;
                let semi = self.sig(j);
                if self.toks.get(semi).is_some_and(|t| t.is(";")) {
                    j = semi + 1;
                }
                return Ok((out, j));
            }
            let (member, colon) = self.name(j)?;
            let (ty, next) = self.ty(self.expect(colon, ":")?)?;
            out.push_str(&format!("{ty} {member};"));
            j = next;
            let sep = self.sig(j);
            if self.toks.get(sep).is_some_and(|t| t.is(",")) {
                j = sep + 1;
            } else if !self.toks.get(sep).is_some_and(|t| t.is("}")) {
                return Err(self.unexpected(sep, "`,` or `}`"));
            }
        }
    }

    /// `fn NAME(a: T, ...) -> R { ... }` as `R NAME(T a, ...) { ... }`.
    fn function(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let (name, after) = self.name(i + 1)?;
        self.decls = match self.facts.typed.function(name) {
            Some(d) => d.map_err(|e| (self.at(i), format!("fn {name}: {e}")))?,
            None => return Err((self.at(i), format!("naga found no fn {name}"))),
        };
        self.known.clear();
        let mut params = vec![];
        let mut j = self.expect(after, "(")?;
        while !self.toks[self.sig(j)].is(")") {
            let (param, colon) = self.name(j)?;
            let (ty, next) = self.ty(self.expect(colon, ":")?)?;
            params.push(format!("{ty} {param}"));
            self.known.insert(param.to_string(), ty);
            j = self.sig(next);
            if self.toks.get(j).is_some_and(|t| t.is(",")) {
                j += 1;
            } else if !self.toks.get(j).is_some_and(|t| t.is(")")) {
                return Err(self.unexpected(j, "`,` or `)`"));
            }
        }
        j = self.expect(j, ")")?;
        let mut result = "void".to_string();
        let arrow = self.sig(j);
        if self.toks.get(arrow).is_some_and(|t| t.is("->")) {
            (result, j) = self.ty(arrow + 1)?;
        }
        let open = self.sig(j);
        if !self.toks.get(open).is_some_and(|t| t.is("{")) {
            return Err(self.unexpected(open, "`{` (attributes are not translated)"));
        }
        let close = self.closing(open)?;
        let body = self.code(open, close + 1)?;
        Ok((
            format!("{result} {name}({}) {body}", params.join(", ")),
            close + 1,
        ))
    }

    /// `const NAME: T = value;` at module scope.
    fn module_constant(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let (name, after) = self.name(i + 1)?;
        let ty = match self.facts.typed.constant(name) {
            Some(t) => t.map_err(|e| (self.at(i), format!("const {name}: {e}")))?,
            None => return Err((self.at(i), format!("naga found no const {name}"))),
        };
        let mut j = self.sig(after);
        if self.toks[j].is(":") {
            j = self.ty(j + 1)?.1;
        }
        let end = (j..self.toks.len())
            .find(|&k| self.toks[k].is(";"))
            .ok_or_else(|| self.unexpected(self.toks.len(), "`;`"))?;
        Ok((
            format!("const {ty} {name}{}", self.code(j, end + 1)?),
            end + 1,
        ))
    }

    /// `var<private> NAME: T = value;`: a plain GLSL global, one per invocation as in WGSL.
    fn module_variable(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let space = self.expect(i + 1, "<")?;
        let (space_name, close) = self.name(space)?;
        if space_name != "private" {
            return Err((
                self.at(space),
                format!("`var<{space_name}>` has no GLSL counterpart here (only `var<private>`)"),
            ));
        }
        let (name, after) = self.name(self.expect(close, ">")?)?;
        let mut j = self.sig(after);
        let written = if self.toks[j].is(":") {
            let (ty, next) = self.ty(j + 1)?;
            j = next;
            Some(ty)
        } else {
            None
        };
        let ty = match written.or_else(|| self.facts.typed.global(name)) {
            Some(ty) => ty,
            None => return Err((self.at(i), format!("cannot tell the type of `var {name}`"))),
        };
        let end = (j..self.toks.len())
            .find(|&k| self.toks[k].is(";"))
            .ok_or_else(|| self.unexpected(self.toks.len(), "`;`"))?;
        let mut text = format!("{ty} {name}");
        if self.toks[self.sig(j)].is(";") {
            let zero = zero(&ty).ok_or_else(|| {
                (
                    self.at(i),
                    format!("`var {name}` of type {ty} needs a value: write it"),
                )
            })?;
            text.push_str(&format!(" = {zero}"));
        }
        text.push_str(&self.code(j, end + 1)?);
        Ok((text, end + 1))
    }

    /// Statements and expressions in `start..end`, rewritten.
    fn code(&mut self, start: usize, end: usize) -> Result<String, Failure> {
        let mut out = String::new();
        let mut i = start;
        while i < end {
            let t = self.toks[i];
            match t.kind {
                Kind::Space | Kind::Comment => out.push_str(t.text),
                Kind::Number => out.push_str(&self.number(t)?),
                Kind::Punct => match t.text {
                    "%" | "%=" => {
                        return Err((
                            t.at,
                            "`%` truncates in WGSL and has no float form in GLSL: call mod_f or write the integer form out".to_string(),
                        ));
                    }
                    // GLSL takes no trailing comma in an argument list.
                    "," if self.toks.get(self.sig(i + 1)).is_some_and(|n| n.is(")")) => {}
                    "@" => return Err((t.at, "attributes are not translated".to_string())),
                    _ => out.push_str(t.text),
                },
                Kind::Ident => {
                    let (text, next) = self.ident(i)?;
                    out.push_str(&text);
                    i = next;
                    continue;
                }
            }
            i += 1;
        }
        Ok(out)
    }

    /// The name or keyword at `i` and what follows it where that changes too.
    fn ident(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let t = self.toks[i];
        let call = self.toks.get(self.sig(i + 1)).is_some_and(|n| n.is("("));
        match t.text {
            "let" | "var" | "const" => return self.declaration(i),
            "select" if call => return self.select(i),
            "if" | "while" => return self.condition(i),
            "bitcast" if self.is_float_bitcast(i) => {
                // The grids' words are u32s; GLSL 3.30 and ES 3.00 have the same reading.
                let close = self.expect(self.expect(self.expect(i + 1, "<")?, "f32")?, ">")?;
                return Ok(("uintBitsToFloat".to_string(), close));
            }
            "loop" | "continuing" | "switch" | "override" | "alias" | "discard" | "ptr"
            | "bitcast" | "array" | "atomic" | "const_assert" => {
                return Err((
                    t.at,
                    format!(
                        "`{}` is outside what the translator handles (fn, struct, const, let, var, if, for, while, break, continue, return, bitcast<f32> of a u32)",
                        t.text
                    ),
                ));
            }
            "true" | "false" | "for" | "else" | "return" | "break" | "continue" => {}
            _ if names::is_generic(t.text) => {
                if self.toks.get(self.sig(i + 1)).is_some_and(|n| n.is("<")) {
                    return self.ty(i);
                }
                return Err((
                    t.at,
                    format!("write `{}`'s component type (`vec3<f32>(...)`)", t.text),
                ));
            }
            _ => {
                if let Some(s) = names::scalar(t.text) {
                    return Ok((s.to_string(), i + 1));
                }
                if let Some(s) = names::shorthand(t.text) {
                    return Ok((s, i + 1));
                }
                if call && names::unavailable(t.text) {
                    return Err((
                        t.at,
                        format!("`{}` has no GLSL 3.30 / ES 3.00 equivalent", t.text),
                    ));
                }
                if let Some(g) = names::builtin(t.text).filter(|_| call) {
                    return Ok((g.to_string(), i + 1));
                }
                self.name(i)?;
            }
        }
        Ok((t.text.to_string(), i + 1))
    }

    /// Whether `bitcast` at `i` is `bitcast<f32>(...)`: its argument must be a u32, which
    /// naga checks when it types the item.
    fn is_float_bitcast(&self, i: usize) -> bool {
        let lt = self.sig(i + 1);
        let ty = self.sig(lt + 1);
        let gt = self.sig(ty + 1);
        let at = |k: usize, s: &str| self.toks.get(k).is_some_and(|t| t.is(s));
        at(lt, "<") && at(ty, "f32") && at(gt, ">")
    }

    /// `if`/`while` with the parentheses GLSL needs (WGSL may leave them out).
    fn condition(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let start = self.sig(i + 1);
        let brace = (start..self.toks.len())
            .try_fold(0i32, |depth, k| {
                let t = self.toks[k];
                match t.text {
                    _ if t.is_trivia() => Ok(depth),
                    "(" | "[" => Ok(depth + 1),
                    ")" | "]" => Ok(depth - 1),
                    "{" if depth == 0 => Err(k),
                    _ => Ok(depth),
                }
            })
            .err()
            .ok_or_else(|| self.unexpected(self.toks.len(), "`{`"))?;
        let wrapped = self.toks[start].is("(") && self.closing(start)? == self.last_sig(brace);
        let cond = self.code(start, brace)?;
        let cond = cond.trim_end();
        let kw = self.toks[i].text;
        let text = if wrapped {
            format!("{kw} {cond} ")
        } else {
            format!("{kw} ({cond}) ")
        };
        Ok((text, brace))
    }

    /// The index of the last token before `i` that is not trivia (0 if none).
    fn last_sig(&self, i: usize) -> usize {
        (0..i)
            .rev()
            .find(|&k| !self.toks[k].is_trivia())
            .unwrap_or(0)
    }

    /// `let`/`var`/`const NAME` as `TYPE NAME`, with the type naga gave it; a `var` without a
    /// value gets WGSL's zero.
    fn declaration(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let kw = self.toks[i].text;
        if self.toks[self.sig(i + 1)].is("<") {
            return Err((
                self.at(i),
                "address spaces (`var<...>`) are outside what the translator handles".to_string(),
            ));
        }
        let (name, mut j) = self.name(i + 1)?;
        let mut written = None;
        let colon = self.sig(j);
        if self.toks.get(colon).is_some_and(|t| t.is(":")) {
            let (ty, next) = self.ty(colon + 1)?;
            written = Some(ty);
            j = next;
        }
        let from_naga = match kw {
            "let" => self.decls.next_let(name),
            "var" => self.decls.next_var(name),
            _ => None,
        };
        let value = self.sig(j);
        let alias = || {
            // naga gives `let a = b;` b's expression and so one name to both.
            let k = self.sig(value + 1);
            let single = self.toks.get(self.sig(k + 1)).is_some_and(|t| t.is(";"));
            self.toks
                .get(k)
                .filter(|_| single)
                .and_then(|t| self.known.get(t.text).cloned())
        };
        let Some(ty) = written.or(from_naga).or_else(alias) else {
            return Err((
                self.at(i),
                format!(
                    "cannot tell the type of `{kw} {name}`: write it (`{kw} {name}: f32 = ...`)"
                ),
            ));
        };
        self.known.insert(name.to_string(), ty.clone());
        let prefix = if kw == "const" { "const " } else { "" };
        let mut text = format!("{prefix}{ty} {name}");
        if self.toks.get(value).is_some_and(|t| t.is(";")) {
            let zero = zero(&ty).ok_or_else(|| {
                (
                    self.at(i),
                    format!("`var {name}` of type {ty} needs a value: GLSL leaves it undefined"),
                )
            })?;
            text.push_str(&format!(" = {zero}"));
        }
        Ok((text, j))
    }

    /// `select(f, t, c)` as `c ? t : f`, or `mix(f, t, c)` for a vector condition.
    fn select(&mut self, i: usize) -> Result<(String, usize), Failure> {
        let open = self.sig(i + 1);
        let close = self.closing(open)?;
        let mut args = vec![];
        let mut from = open + 1;
        let mut depth = 0;
        for k in open + 1..=close {
            let t = self.toks[k];
            match t.text {
                _ if t.is_trivia() => {}
                "(" | "[" => depth += 1,
                ")" | "]" if depth > 0 => depth -= 1,
                "," | ")" if depth == 0 => {
                    let arg = self.code(from, k)?;
                    let arg = arg.trim();
                    if !arg.is_empty() || t.text == "," {
                        args.push(if arg.contains('?') {
                            format!("({arg})")
                        } else {
                            arg.to_string()
                        });
                    }
                    from = k + 1;
                }
                _ => {}
            }
        }
        let [f, t, c] = args.as_slice() else {
            return Err((
                self.at(i),
                format!("select takes 3 arguments, found {}", args.len()),
            ));
        };
        if self
            .facts
            .vector_selects
            .contains(&(self.facts.base + self.at(i)))
        {
            return Ok((format!("mix({f}, {t}, {c})"), close + 1));
        }
        let ternary = format!("{c} ? {t} : {f}");
        let before = Some(self.toks[self.last_sig(i)].text).filter(|_| i > 0);
        let after = self.toks.get(self.sig(close + 1)).map(|t| t.text);
        let alone = matches!(
            before,
            Some("return" | "=" | "+=" | "-=" | "*=" | "/=" | "(" | ",")
        ) && matches!(after, Some(";" | ")" | ","));
        let text = if alone {
            ternary
        } else {
            format!("({ternary})")
        };
        Ok((text, close + 1))
    }

    /// A literal in GLSL's spelling.
    fn number(&self, t: Token<'_>) -> Result<String, Failure> {
        let text = t.text;
        let hex = text.starts_with("0x") || text.starts_with("0X");
        if hex && (text.contains('.') || text.contains(['p', 'P'])) {
            return Err((t.at, "hexadecimal floats have no GLSL spelling".to_string()));
        }
        if !hex && text.ends_with('h') {
            return Err((
                t.at,
                "f16 literals have no GLSL 3.30 / ES 3.00 spelling".to_string(),
            ));
        }
        let plain = text.strip_suffix('i').unwrap_or(text);
        let plain = if hex {
            plain
        } else {
            plain.strip_suffix('f').unwrap_or(plain)
        };
        let integer = plain.bytes().all(|b| b.is_ascii_digit());
        if integer && self.facts.floats.contains(&(self.facts.base + t.at)) {
            return Ok(format!("{plain}.0"));
        }
        Ok(plain.to_string())
    }
}

/// WGSL's zero value of a GLSL type, where GLSL can write it in one constructor.
fn zero(ty: &str) -> Option<String> {
    Some(match ty {
        "float" => "0.0".into(),
        "int" => "0".into(),
        "uint" => "0u".into(),
        "bool" => "false".into(),
        _ if ty.starts_with("vec") || ty.starts_with("mat") => format!("{ty}(0.0)"),
        _ if ty.starts_with("ivec") => format!("{ty}(0)"),
        _ if ty.starts_with("uvec") => format!("{ty}(0u)"),
        _ if ty.starts_with("bvec") => format!("{ty}(false)"),
        _ => return None,
    })
}
