//! WGSL tokens for the GLSL translator, trivia (spaces and comments) included, so that the
//! translated text keeps the prelude's layout and comments.

/// What a token is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A name or keyword.
    Ident,
    /// A numeric literal, suffix included.
    Number,
    /// An operator or delimiter (`<=` and `->` are one token).
    Punct,
    /// Spaces and line breaks.
    Space,
    /// A `//` or `/* */` comment.
    Comment,
}

/// One token of the source.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Token<'a> {
    /// What it is.
    pub kind: Kind,
    /// Its text.
    pub text: &'a str,
    /// Its byte offset in the source.
    pub at: usize,
}

impl Token<'_> {
    /// Spaces and comments, which the translator copies as they are.
    pub fn is_trivia(&self) -> bool {
        matches!(self.kind, Kind::Space | Kind::Comment)
    }

    /// Whether this is the punctuation or name `s`.
    pub fn is(&self, s: &str) -> bool {
        !self.is_trivia() && self.text == s
    }
}

/// Operators of two or three characters, longest first so that `>>=` is not `>>` `=`.
const PUNCT: [&str; 22] = [
    ">>=", "<<=", "->", "<=", ">=", "==", "!=", "&&", "||", "<<", ">>", "++", "--", "+=", "-=",
    "*=", "/=", "%=", "&=", "|=", "^=", "::",
];

/// Splits `src` into tokens; the error is the byte offset of a character WGSL has no use for
/// or of an unclosed block comment.
pub fn tokens(src: &str) -> Result<Vec<Token<'_>>, usize> {
    let bytes = src.as_bytes();
    let mut out = vec![];
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let start = i;
        let kind = if c.is_ascii_whitespace() {
            while i < bytes.len() && bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            Kind::Space
        } else if src[i..].starts_with("//") {
            i = src[i..].find('\n').map_or(src.len(), |n| i + n);
            Kind::Comment
        } else if src[i..].starts_with("/*") {
            i = src[i + 2..]
                .find("*/")
                .map(|n| i + 2 + n + 2)
                .ok_or(start)?;
            Kind::Comment
        } else if c.is_ascii_alphabetic() || c == b'_' {
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_') {
                i += 1;
            }
            Kind::Ident
        } else if c.is_ascii_digit()
            || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit))
        {
            i = number_end(bytes, i);
            Kind::Number
        } else if b"()[]{}<>=!+-*/%&|^~.,;:@".contains(&c) {
            i += PUNCT
                .iter()
                .find(|p| src[i..].starts_with(**p))
                .map_or(1, |p| p.len());
            Kind::Punct
        } else {
            return Err(start);
        };
        out.push(Token {
            kind,
            text: &src[start..i],
            at: start,
        });
    }
    Ok(out)
}

/// The end of the number starting at `i`: digits, a fraction, an exponent and a suffix, or a
/// hexadecimal literal.
fn number_end(b: &[u8], mut i: usize) -> usize {
    if b[i..].starts_with(b"0x") || b[i..].starts_with(b"0X") {
        i += 2;
        while i < b.len() && (b[i].is_ascii_hexdigit() || b"._iu".contains(&b[i])) {
            i += 1;
        }
        return i;
    }
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        i += 1;
    }
    if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        i += 1;
        if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
            i += 1;
        }
        while i < b.len() && b[i].is_ascii_digit() {
            i += 1;
        }
    }
    if i < b.len() && b"fhiu".contains(&b[i]) {
        i += 1;
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(src: &str, expected: &[(Kind, &str)]) {
        let got: Vec<(Kind, &str)> = tokens(src)
            .unwrap()
            .into_iter()
            .map(|t| (t.kind, t.text))
            .collect();
        assert_eq!(got, expected, "{src}");
    }

    #[test]
    fn tokens_keep_every_byte() {
        use Kind::*;
        check(
            "let q = abs(p) - h; // why",
            &[
                (Ident, "let"),
                (Space, " "),
                (Ident, "q"),
                (Space, " "),
                (Punct, "="),
                (Space, " "),
                (Ident, "abs"),
                (Punct, "("),
                (Ident, "p"),
                (Punct, ")"),
                (Space, " "),
                (Punct, "-"),
                (Space, " "),
                (Ident, "h"),
                (Punct, ";"),
                (Space, " "),
                (Comment, "// why"),
            ],
        );
        check(
            "a<=b->c",
            &[
                (Ident, "a"),
                (Punct, "<="),
                (Ident, "b"),
                (Punct, "->"),
                (Ident, "c"),
            ],
        );
        check("h>>=16u", &[(Ident, "h"), (Punct, ">>="), (Number, "16u")]);
    }

    #[test]
    fn numbers_take_fractions_exponents_and_suffixes() {
        use Kind::*;
        check("1e-12", &[(Number, "1e-12")]);
        check("1.5f", &[(Number, "1.5f")]);
        check(".5", &[(Number, ".5")]);
        check("3812015801u", &[(Number, "3812015801u")]);
        check("0xFFu", &[(Number, "0xFFu")]);
        check("2.0*x", &[(Number, "2.0"), (Punct, "*"), (Ident, "x")]);
    }

    #[test]
    fn strange_characters_and_open_comments_are_errors() {
        assert_eq!(tokens("a $ b").unwrap_err(), 2);
        assert_eq!(tokens("a /* b").unwrap_err(), 2);
        assert_eq!(tokens("a é").unwrap_err(), 2);
    }
}
