//! Points as users type them: `x y z`, `x,y,z` or `x, y, z`, the same on the command line
//! and on `eval`'s standard input.

/// Parses three finite numbers separated by commas and/or white space; on failure, the
/// 1-based column (in characters) of the offending text and what is wrong there.
pub fn parse(text: &str) -> Result<[f32; 3], (usize, String)> {
    let mut values = Vec::with_capacity(3);
    let mut rest = text;
    let mut at = 0; // byte offset of `rest` in `text`
    let mut commas = 0;
    loop {
        let skipped = rest.len() - rest.trim_start().len();
        at += skipped;
        rest = &text[at..];
        if let Some(r) = rest.strip_prefix(',') {
            // A comma separates numbers but never stands in for one: "1,,2" is an error.
            commas += 1;
            if commas > values.len() {
                return Err((column(text, at), "expected a number before `,`".into()));
            }
            at += 1;
            rest = r;
            continue;
        }
        if rest.is_empty() {
            break;
        }
        let len = rest
            .find(|c: char| c == ',' || c.is_whitespace())
            .unwrap_or(rest.len());
        let word = &rest[..len];
        if values.len() == 3 {
            return Err((
                column(text, at),
                format!("expected three numbers `x y z`, found a fourth, `{word}`"),
            ));
        }
        match word.parse::<f32>() {
            Ok(v) if v.is_finite() => values.push(v),
            _ => {
                return Err((
                    column(text, at),
                    format!("expected a finite number, found `{word}`"),
                ));
            }
        }
        at += len;
        rest = &text[at..];
    }
    match values.as_slice() {
        [x, y, z] => Ok([*x, *y, *z]),
        _ => Err((
            column(text, text.len()),
            format!(
                "expected three numbers `x y z` or `x,y,z`, found {}",
                values.len()
            ),
        )),
    }
}

fn column(text: &str, byte: usize) -> usize {
    text[..byte].chars().count() + 1
}

#[cfg(test)]
mod tests {
    use super::parse;

    #[test]
    fn spaces_and_commas_are_both_separators() {
        for t in ["1 2 3", "1,2,3", "1, 2, 3", " 1\t2 ,3 ", "-1,-2e0,3.0"] {
            let p = parse(t).unwrap();
            assert_eq!(p[0].abs(), 1.0, "{t}");
            assert_eq!(p[2], 3.0, "{t}");
        }
    }

    #[test]
    fn errors_point_at_the_bad_text() {
        assert_eq!(parse("1 2").unwrap_err().0, 4);
        assert_eq!(parse("1 x 3").unwrap_err().0, 3);
        assert_eq!(parse("1,,2,3").unwrap_err().0, 3);
        assert_eq!(parse(",1,2,3").unwrap_err().0, 1);
        assert_eq!(parse("1 2 3 4").unwrap_err().0, 7);
        assert_eq!(parse("1 inf 3").unwrap_err().0, 3);
    }
}
