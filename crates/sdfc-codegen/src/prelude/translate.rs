//! `shaders/prelude.glsl` derived from `shaders/prelude.wgsl`, the one prelude written by
//! hand. naga parses and types the WGSL (with the scene code's side of the interface from
//! `interface.wgsl`); `glsl.rs` prints each item as the GLSL a person would write, one
//! text for every GLSL dialect the targets emit.

use std::collections::BTreeMap;

use super::glsl::{self, Facts};
use super::lex;
use super::typing::Typed;

/// Where the prelude the translator reads lives, for messages.
pub const WGSL_PATH: &str = "shaders/prelude.wgsl";

/// Where the scene code's declarations live, for messages.
pub const INTERFACE_PATH: &str = "crates/sdfc-codegen/src/prelude/interface.wgsl";

/// The scene code's side of the interface: the constants and functions the prelude calls.
const INTERFACE: &str = include_str!("interface.wgsl");

/// The command that rewrites `shaders/prelude.glsl` (docs/architecture.md).
pub const REGENERATE: &str = "UPDATE_PRELUDE=1 cargo test -p sdfc-codegen prelude";

/// Why the WGSL prelude could not be translated: where, and what is wrong there.
#[derive(Debug, thiserror::Error)]
#[error("{path}:{line}:{column}: {message}")]
pub struct TranslateError {
    /// The file at fault.
    pub path: &'static str,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

/// One `// @item NAME [@TAG]` section of the WGSL prelude.
struct Section<'a> {
    name: &'a str,
    tag: &'a str,
    /// The marker line.
    marker: &'a str,
    /// The item's text, after the marker line.
    text: &'a str,
    /// Where `text` starts in the prelude.
    at: usize,
    /// An `@phase` marker and its comment lines rather than an item.
    phase: bool,
}

/// The GLSL prelude for the WGSL prelude `wgsl`.
pub fn glsl_prelude(wgsl: &str) -> Result<String, TranslateError> {
    let sections = sections(wgsl);
    let mut out = format!(
        "// sdfc runtime prelude (GLSL, shared by every dialect), generated from prelude.wgsl by\n\
         // crates/sdfc-codegen/src/prelude/translate.rs: do not edit; change prelude.wgsl and run\n\
         // `{REGENERATE}`. Each `// @item NAME` section is\n\
         // emitted only when the generated code uses NAME.\n\n"
    );
    let mut translated: Vec<Option<String>> = sections.iter().map(|_| None).collect();
    for set in variant_sets(&sections) {
        let mut source = format!("{INTERFACE}\n");
        let mut bases = vec![];
        for &k in &set {
            bases.push((k, source.len()));
            source.push_str(sections[k].text);
            source.push('\n');
        }
        let locate = |at: usize| -> (&'static str, usize) {
            match bases.iter().rev().find(|(_, base)| *base <= at) {
                Some(&(k, base)) => (WGSL_PATH, sections[k].at + (at - base)),
                None => (INTERFACE_PATH, at),
            }
        };
        let typed = Typed::new(&source).map_err(|r| {
            let (path, at) = locate(r.at.unwrap_or(0));
            error(path, wgsl, at, format!("naga: {}", r.message))
        })?;
        let floats = typed.float_literals();
        let vector_selects = typed.vector_selects();
        for &(k, base) in &bases {
            if translated[k].is_some() {
                continue;
            }
            let s = &sections[k];
            let toks = lex::tokens(s.text).map_err(|at| {
                error(
                    WGSL_PATH,
                    wgsl,
                    s.at + at,
                    "a character WGSL has no use for, or an unclosed comment".into(),
                )
            })?;
            let facts = Facts {
                typed: &typed,
                floats: &floats,
                vector_selects: &vector_selects,
                base,
            };
            let text = glsl::item(&toks, &facts).map_err(|(at, message)| {
                error(
                    WGSL_PATH,
                    wgsl,
                    s.at + at,
                    format!("item {}: {message}", s.name),
                )
            })?;
            translated[k] = Some(text);
        }
    }
    for (s, text) in sections.iter().zip(translated) {
        out.push_str(s.marker);
        if s.phase {
            if let Some(bad) = s.text.lines().find(|l| {
                let l = l.trim();
                !l.is_empty() && !l.starts_with("//")
            }) {
                let at = s.at + bad.as_ptr() as usize - s.text.as_ptr() as usize;
                return Err(error(
                    WGSL_PATH,
                    wgsl,
                    at,
                    "code after an `@phase` marker belongs in an `@item`".into(),
                ));
            }
            out.push_str(s.text);
        } else {
            out.push_str(&text.unwrap_or_default());
        }
    }
    Ok(out)
}

/// The sections of `src` after its opening comment, in order.
fn sections(src: &str) -> Vec<Section<'_>> {
    let mut marks = vec![];
    let mut at = 0;
    for line in src.split_inclusive('\n') {
        if line.starts_with("// @item ") || line.starts_with("// @phase ") {
            marks.push((at, line));
        }
        at += line.len();
    }
    let mut out = vec![];
    for (n, &(start, marker)) in marks.iter().enumerate() {
        let text_at = start + marker.len();
        let end = marks.get(n + 1).map_or(src.len(), |m| m.0);
        let header = marker.trim_end();
        let (name, tag) = match header.strip_prefix("// @item ") {
            Some(h) => h.split_once(" @").unwrap_or((h, "")),
            None => ("", ""),
        };
        out.push(Section {
            name: name.trim(),
            tag: tag.trim(),
            marker,
            text: &src[text_at..end],
            at: text_at,
            phase: header.starts_with("// @phase "),
        });
    }
    out
}

/// Sets of items that form a valid module each (one variant of every tagged item, chosen
/// consistently: the k-th tag of each variant group), together covering every item.
fn variant_sets(sections: &[Section<'_>]) -> Vec<Vec<usize>> {
    let mut groups: BTreeMap<&str, Vec<&str>> = BTreeMap::new();
    for s in sections.iter().filter(|s| !s.tag.is_empty()) {
        groups.entry(s.name).or_default().push(s.tag);
    }
    let count = groups.values().map(Vec::len).max().unwrap_or(1);
    (0..count)
        .map(|k| {
            let chosen: Vec<&str> = groups
                .values()
                .map(|tags| tags[k.min(tags.len() - 1)])
                .collect();
            (0..sections.len())
                .filter(|&i| {
                    let s = &sections[i];
                    !s.phase && (s.tag.is_empty() || chosen.contains(&s.tag))
                })
                .collect()
        })
        .collect()
}

fn error(path: &'static str, wgsl: &str, at: usize, message: String) -> TranslateError {
    let src = if path == WGSL_PATH { wgsl } else { INTERFACE };
    let before = &src[..at.min(src.len())];
    let line_start = before.rfind('\n').map_or(0, |n| n + 1);
    TranslateError {
        path,
        line: before.matches('\n').count() + 1,
        column: before[line_start..].chars().count() + 1,
        message,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Translates `item` (WGSL, after a `Sample` item that the interface needs) and checks
    /// its GLSL against `expected`.
    fn check(item: &str, expected: &str) {
        let src = format!("// @item Sample\nstruct Sample {{ d: f32 }}\n// @item x\n{item}\n");
        let glsl = glsl_prelude(&src).unwrap_or_else(|e| panic!("{e}\n{item}"));
        let (_, text) = glsl.split_once("// @item x\n").unwrap();
        assert_eq!(text.trim_end(), expected.trim_end(), "\n{item}");
    }

    fn check_error(item: &str, expected: &str) {
        let src = format!("// @item Sample\nstruct Sample {{ d: f32 }}\n// @item x\n{item}\n");
        let e = glsl_prelude(&src).expect_err(item).to_string();
        assert_eq!(e, expected, "\n{item}");
    }

    #[test]
    fn declarations_take_the_types_naga_infers() {
        check(
            "fn f(p: vec3<f32>, h: vec3f) -> f32 {\n    let q = abs(p) - h;\n    var n = 0;\n    let s = dot(q, q);\n    return s + f32(n);\n}",
            "float f(vec3 p, vec3 h) {\n    vec3 q = abs(p) - h;\n    int n = 0;\n    float s = dot(q, q);\n    return s + float(n);\n}",
        );
        check(
            "fn f(x: i32) -> f32 {\n    var h = u32(x) * 3u;\n    var v: vec2<i32> = vec2<i32>(x, 1);\n    return f32(h >> 8u) + f32(v.x);\n}",
            "float f(int x) {\n    uint h = uint(x) * 3u;\n    ivec2 v = ivec2(x, 1);\n    return float(h >> 8u) + float(v.x);\n}",
        );
        check(
            "fn f(a: Sample) -> Sample {\n    var s = a;\n    let b = s;\n    return b;\n}",
            "Sample f(Sample a) {\n    Sample s = a;\n    Sample b = s;\n    return b;\n}",
        );
    }

    #[test]
    fn a_float_read_of_a_word_is_uint_bits_to_float() {
        check(
            "fn f(w: u32) -> f32 {\n    return bitcast<f32>(w) + bitcast< f32 >(w >> 1u);\n}",
            "float f(uint w) {\n    return uintBitsToFloat(w) + uintBitsToFloat(w >> 1u);\n}",
        );
    }

    #[test]
    fn a_var_without_a_value_starts_at_zero_as_in_wgsl() {
        check(
            "fn f() -> vec3<f32> {\n    var v: vec3<f32>;\n    var i: i32;\n    return v * f32(i);\n}",
            "vec3 f() {\n    vec3 v = vec3(0.0);\n    int i = 0;\n    return v * float(i);\n}",
        );
    }

    #[test]
    fn loops_and_branches_keep_their_shape() {
        check(
            "fn f(n: f32) -> f32 {\n    var t = 0.0;\n    for (var i = 0; i < 4; i++) {\n        if (t > n) {\n            break;\n        } else if t < 0.0 {\n            continue;\n        }\n        t = t + 1.0;\n    }\n    while t > 8.0 {\n        t -= 1.0;\n    }\n    return t;\n}",
            "float f(float n) {\n    float t = 0.0;\n    for (int i = 0; i < 4; i++) {\n        if (t > n) {\n            break;\n        } else if (t < 0.0) {\n            continue;\n        }\n        t = t + 1.0;\n    }\n    while (t > 8.0) {\n        t -= 1.0;\n    }\n    return t;\n}",
        );
    }

    #[test]
    fn select_becomes_a_conditional_and_mix_for_vector_conditions() {
        check(
            "fn f(a: f32, b: f32) -> vec2<f32> {\n    return select(vec2<f32>(b, 0.0), vec2<f32>(a, 1.0), a < b);\n}",
            "vec2 f(float a, float b) {\n    return a < b ? vec2(a, 1.0) : vec2(b, 0.0);\n}",
        );
        check(
            "fn f(a: f32, b: f32) -> f32 {\n    return 2.0 * select(b, a, a < b) + select(select(1.0, 2.0, a > 0.0), 3.0, b > 0.0);\n}",
            "float f(float a, float b) {\n    return 2.0 * (a < b ? a : b) + (b > 0.0 ? 3.0 : (a > 0.0 ? 2.0 : 1.0));\n}",
        );
        check(
            "fn f(a: vec3<f32>, b: vec3<f32>) -> vec3<f32> {\n    return select(a, b, a < b);\n}",
            "vec3 f(vec3 a, vec3 b) {\n    return mix(a, b, a < b);\n}",
        );
    }

    #[test]
    fn builtins_literals_and_trailing_commas_are_spelled_for_glsl() {
        check(
            "fn f(x: f32) -> f32 {\n    return round(x) + atan2(x, 1.0) + inverseSqrt(x) + 2 * x + 1.5f + f32(3i);\n}",
            "float f(float x) {\n    return roundEven(x) + atan(x, 1.0) + inversesqrt(x) + 2.0 * x + 1.5 + float(3);\n}",
        );
        check(
            "fn f(x: f32) -> vec3<f32> {\n    return normalize(vec3<f32>(\n        x,\n        1.0,\n        2.0,\n    ));\n}",
            "vec3 f(float x) {\n    return normalize(vec3(\n        x,\n        1.0,\n        2.0\n    ));\n}",
        );
    }

    #[test]
    fn private_globals_become_plain_globals() {
        check(
            "var<private> COUNT: f32 = 0.0;\nvar<private> SEEN: i32;\n\nfn f() {\n    COUNT = COUNT + 1.0;\n}",
            "float COUNT = 0.0;\nint SEEN = 0;\n\nvoid f() {\n    COUNT = COUNT + 1.0;\n}",
        );
        check_error(
            "var<workgroup> SHARED: f32;",
            "shaders/prelude.wgsl:4:5: item x: `var<workgroup>` has no GLSL counterpart here (only `var<private>`)",
        );
    }

    #[test]
    fn structs_constants_and_comments_come_through() {
        check(
            "/// A pair.\nstruct Pair {\n    /// First.\n    a: f32,\n    b: vec2<f32>,\n}\n\n// Half of one.\nconst HALF: f32 = 0.5;",
            "/// A pair.\nstruct Pair {\n    /// First.\n    float a;\n    vec2 b;\n};\n\n// Half of one.\nconst float HALF = 0.5;",
        );
    }

    #[test]
    fn what_glsl_cannot_say_is_an_error_at_its_place() {
        check_error(
            "fn f(x: f32) -> f32 {\n    return x % 2.0;\n}",
            "shaders/prelude.wgsl:5:14: item x: `%` truncates in WGSL and has no float form in GLSL: call mod_f or write the integer form out",
        );
        check_error(
            "fn f(sample: f32) -> f32 {\n    return sample;\n}",
            "shaders/prelude.wgsl:4:6: item x: `sample` is a reserved word in GLSL: rename it",
        );
        check_error(
            "fn f(x: f32) -> f32 {\n    return fma(x, x, x);\n}",
            "shaders/prelude.wgsl:5:12: item x: `fma` has no GLSL 3.30 / ES 3.00 equivalent",
        );
        check_error(
            "fn f(x: f32) -> f32 {\n    loop {\n        break;\n    }\n    return x;\n}",
            "shaders/prelude.wgsl:5:5: item x: `loop` is outside what the translator handles (fn, struct, const, let, var, if, for, while, break, continue, return, bitcast<f32> of a u32)",
        );
        check_error(
            "fn f(x: f32) -> u32 {\n    return bitcast<u32>(x);\n}",
            "shaders/prelude.wgsl:5:12: item x: `bitcast` is outside what the translator handles (fn, struct, const, let, var, if, for, while, break, continue, return, bitcast<f32> of a u32)",
        );
        check_error(
            "fn f(x: f32) -> f32 {\n    return x + UNKNOWN;\n}",
            "shaders/prelude.wgsl:5:16: naga: no definition in scope for identifier: `UNKNOWN`",
        );
    }
}

#[cfg(test)]
mod fresh {
    use super::*;

    const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../");

    /// The committed `shaders/prelude.glsl` is what the translator makes of
    /// `shaders/prelude.wgsl`; with `UPDATE_PRELUDE=1` this test rewrites it instead.
    #[test]
    fn prelude_glsl_is_derived_from_prelude_wgsl() {
        let wgsl = std::fs::read_to_string(format!("{ROOT}{WGSL_PATH}")).unwrap();
        let glsl = glsl_prelude(&wgsl).unwrap_or_else(|e| panic!("{e}"));
        let path = format!("{ROOT}shaders/prelude.glsl");
        if std::env::var("UPDATE_PRELUDE").is_ok_and(|v| v == "1") {
            std::fs::write(&path, &glsl).unwrap();
            return;
        }
        let committed = std::fs::read_to_string(&path).unwrap();
        assert!(
            committed == glsl,
            "shaders/prelude.glsl is stale: run `{REGENERATE}` (it would change line {})",
            committed
                .lines()
                .zip(glsl.lines())
                .position(|(a, b)| a != b)
                .map_or(committed.lines().count().min(glsl.lines().count()), |n| n)
                + 1
        );
    }
}
