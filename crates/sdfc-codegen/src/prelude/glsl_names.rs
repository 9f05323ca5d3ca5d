//! How WGSL's names are spelled in the GLSL every dialect shares (3.30 core and ES 3.00 are
//! the smallest): types, builtin functions, and the words GLSL keeps for itself.

use naga::{ScalarKind, TypeInner, VectorSize};

/// The GLSL name of a WGSL scalar type, or `None` for one GLSL 3.30 / ES 3.00 lack.
pub fn scalar(name: &str) -> Option<&'static str> {
    Some(match name {
        "f32" => "float",
        "i32" => "int",
        "u32" => "uint",
        "bool" => "bool",
        _ => return None,
    })
}

/// The GLSL name of a vector or matrix type written with a WGSL shorthand (`vec3f`,
/// `vec2i`, `mat3x3f`), or `None` if `name` is not one.
pub fn shorthand(name: &str) -> Option<String> {
    let (base, suffix) = name.split_at(name.len().checked_sub(1)?);
    let scalar = match suffix {
        "f" => "f32",
        "i" => "i32",
        "u" => "u32",
        _ => return None,
    };
    generic(base, scalar).ok()
}

/// The GLSL name of the WGSL type `base<scalar>` (`vec3<f32>`, `mat2x3<f32>`).
pub fn generic(base: &str, scalar: &str) -> Result<String, String> {
    let prefix = match scalar {
        "f32" => "",
        "i32" => "i",
        "u32" => "u",
        "bool" => "b",
        _ => {
            return Err(format!(
                "`{base}<{scalar}>` has no GLSL 3.30 / ES 3.00 type"
            ));
        }
    };
    if let Some(n @ ("2" | "3" | "4")) = base.strip_prefix("vec") {
        return Ok(format!("{prefix}vec{n}"));
    }
    if let Some((c, r)) = base.strip_prefix("mat").and_then(|m| m.split_once('x')) {
        let size = |s: &str| matches!(s, "2" | "3" | "4");
        if size(c) && size(r) && prefix.is_empty() {
            return Ok(if c == r {
                format!("mat{c}")
            } else {
                format!("mat{c}x{r}")
            });
        }
    }
    Err(format!(
        "`{base}<{scalar}>` is not a type the translator knows (vectors and float matrices)"
    ))
}

/// Whether `name` opens a WGSL type with `<...>` parameters.
pub fn is_generic(name: &str) -> bool {
    let size = |b: u8| (b'2'..=b'4').contains(&b);
    let matrix = name
        .strip_prefix("mat")
        .is_some_and(|m| matches!(m.as_bytes(), [c, b'x', r] if size(*c) && size(*r)));
    matrix
        || matches!(
            name,
            "vec2" | "vec3" | "vec4" | "array" | "ptr" | "atomic" | "bitcast"
        )
}

/// The GLSL spelling of a type naga resolved.
pub fn resolved(
    inner: &TypeInner,
    types: &naga::UniqueArena<naga::Type>,
) -> Result<String, String> {
    let scalar = |s: naga::Scalar| -> Result<&'static str, String> {
        match (s.kind, s.width) {
            (ScalarKind::Float, 4) => Ok(""),
            (ScalarKind::Sint, 4) => Ok("i"),
            (ScalarKind::Uint, 4) => Ok("u"),
            (ScalarKind::Bool, _) => Ok("b"),
            _ => Err(format!("{s:?} has no GLSL 3.30 / ES 3.00 type")),
        }
    };
    let n = |v: VectorSize| v as u8;
    Ok(match *inner {
        TypeInner::Scalar(s) => match scalar(s)? {
            "" => "float",
            "i" => "int",
            "u" => "uint",
            _ => "bool",
        }
        .to_string(),
        TypeInner::Vector { size, scalar: s } => format!("{}vec{}", scalar(s)?, n(size)),
        TypeInner::Matrix {
            columns,
            rows,
            scalar: s,
        } if scalar(s)?.is_empty() => {
            if columns == rows {
                format!("mat{}", n(columns))
            } else {
                format!("mat{}x{}", n(columns), n(rows))
            }
        }
        TypeInner::Struct { .. } => {
            let named = types.iter().find(|(_, t)| t.inner == *inner);
            match named.and_then(|(_, t)| t.name.clone()) {
                Some(name) => name,
                None => return Err("an unnamed struct".to_string()),
            }
        }
        ref other => return Err(format!("the type {other:?} has no GLSL spelling here")),
    })
}

/// The GLSL name of a WGSL builtin function, where it differs.
pub fn builtin(name: &str) -> Option<&'static str> {
    Some(match name {
        // WGSL rounds halves to even; GLSL's round may go either way.
        "round" => "roundEven",
        "atan2" => "atan",
        "inverseSqrt" => "inversesqrt",
        "faceForward" => "faceforward",
        "dpdx" => "dFdx",
        "dpdy" => "dFdy",
        _ => return None,
    })
}

/// WGSL builtins without a spelling in GLSL 3.30 or ES 3.00.
pub fn unavailable(name: &str) -> bool {
    matches!(
        name,
        "fma"
            | "countOneBits"
            | "countLeadingZeros"
            | "countTrailingZeros"
            | "reverseBits"
            | "extractBits"
            | "insertBits"
            | "firstLeadingBit"
            | "firstTrailingBit"
            | "quantizeToF16"
            | "arrayLength"
            | "modf"
            | "frexp"
            | "ldexp"
    )
}

/// Whether GLSL keeps `name` for itself (a keyword or reserved word of GLSL 4.50 or ES 3.00,
/// or a `gl_` or `__` name), so that a WGSL name cannot be copied as it is.
pub fn reserved(name: &str) -> bool {
    #[rustfmt::skip]
    const WORDS: &[&str] = &[
        "active", "asm", "atomic_uint", "attribute", "buffer", "case", "cast", "centroid",
        "class", "coherent", "common", "const", "default", "do", "double", "dvec2", "dvec3",
        "dvec4", "enum", "extern", "external", "filter", "fixed", "flat", "float", "goto",
        "half", "highp", "in", "inline", "inout", "input", "int", "interface", "invariant",
        "layout", "long", "lowp", "mediump", "namespace", "noinline", "noperspective", "out",
        "output", "partition", "patch", "precise", "precision", "public", "readonly",
        "resource", "restrict", "sample", "shared", "short", "sizeof", "smooth", "static",
        "subroutine", "superp", "switch", "template", "this", "typedef", "uint", "uniform",
        "union", "unsigned", "using", "varying", "void", "volatile", "writeonly",
    ];
    const TYPE_PREFIXES: &[&str] = &[
        "vec", "ivec", "uvec", "bvec", "dvec", "hvec", "fvec", "mat", "dmat", "sampler",
        "isampler", "usampler", "image", "iimage", "uimage",
    ];
    WORDS.contains(&name)
        || name.starts_with("gl_")
        || name.contains("__")
        || TYPE_PREFIXES.iter().any(|p| {
            name.strip_prefix(p)
                .is_some_and(|rest| rest.starts_with(|c: char| c.is_ascii_digit()))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_are_spelled_as_glsl_does() {
        let check = |base: &str, scalar: &str, expected: &str| {
            assert_eq!(generic(base, scalar).unwrap(), expected, "{base}<{scalar}>");
        };
        check("vec3", "f32", "vec3");
        check("vec2", "i32", "ivec2");
        check("vec4", "u32", "uvec4");
        check("vec3", "bool", "bvec3");
        check("mat3x3", "f32", "mat3");
        check("mat2x3", "f32", "mat2x3");
        assert!(generic("vec3", "f16").is_err());
        assert!(generic("mat3x3", "i32").is_err());
        assert!(generic("vec5", "f32").is_err());
        assert_eq!(shorthand("vec3f").as_deref(), Some("vec3"));
        assert_eq!(shorthand("vec2u").as_deref(), Some("uvec2"));
        assert_eq!(shorthand("mat4x4f").as_deref(), Some("mat4"));
        assert_eq!(shorthand("vecf"), None);
        assert_eq!(shorthand("radius"), None);
    }

    #[test]
    fn reserved_words_are_caught() {
        for w in [
            "sample",
            "input",
            "filter",
            "gl_Position",
            "a__b",
            "mat2",
            "vec3",
            "uint",
        ] {
            assert!(reserved(w), "{w}");
        }
        for w in ["line", "mask", "matrix", "vector", "sample_scene", "Sample"] {
            assert!(!reserved(w), "{w}");
        }
    }
}
