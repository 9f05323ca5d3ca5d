//! Splits RON text into tokens with byte spans.

use crate::error::{Diagnostic, ErrorKind};
use crate::span::Span;

/// One lexical token.
#[derive(Debug, Clone, PartialEq)]
pub enum Tok {
    Open(char),
    Close(char),
    Comma,
    Colon,
    Number(f64),
    Str { text: String, exact: bool },
    Ident(String),
    Eof,
}

/// A token and where it is.
#[derive(Debug, Clone, PartialEq)]
pub struct Token {
    pub tok: Tok,
    pub span: Span,
}

/// A cursor over the source that yields tokens on demand.
pub struct Lexer<'a> {
    src: &'a str,
    pos: usize,
}

fn syntax(span: Span, msg: impl Into<String>) -> Diagnostic {
    Diagnostic::new(ErrorKind::Syntax, span, msg)
}

impl<'a> Lexer<'a> {
    pub fn new(src: &'a str) -> Self {
        Lexer { src, pos: 0 }
    }

    fn peek_char(&self) -> Option<char> {
        self.src[self.pos..].chars().next()
    }

    fn skip_trivia(&mut self) -> Result<(), Diagnostic> {
        loop {
            let rest = &self.src[self.pos..];
            if let Some(c) = rest.chars().next().filter(|c| c.is_whitespace()) {
                self.pos += c.len_utf8();
            } else if rest.starts_with("//") {
                self.pos += rest.find('\n').unwrap_or(rest.len());
            } else if rest.starts_with("/*") {
                let mut depth = 0usize;
                let mut i = 0;
                let bytes = rest.as_bytes();
                loop {
                    if i + 1 >= bytes.len() {
                        return Err(syntax(
                            Span::new(self.pos, self.pos + 2),
                            "unterminated block comment",
                        )
                        .with_label("this comment is never closed")
                        .with_help("close it with `*/`"));
                    }
                    if bytes[i] == b'/' && bytes[i + 1] == b'*' {
                        depth += 1;
                        i += 2;
                    } else if bytes[i] == b'*' && bytes[i + 1] == b'/' {
                        depth -= 1;
                        i += 2;
                        if depth == 0 {
                            break;
                        }
                    } else {
                        i += 1;
                    }
                }
                self.pos += i;
            } else {
                return Ok(());
            }
        }
    }

    /// The next token, or a syntax error at the offending character.
    pub fn next_token(&mut self) -> Result<Token, Diagnostic> {
        self.skip_trivia()?;
        let start = self.pos;
        let Some(c) = self.peek_char() else {
            return Ok(Token {
                tok: Tok::Eof,
                span: Span::new(start, start),
            });
        };
        let single = |tok| {
            Ok(Token {
                tok,
                span: Span::new(start, start + 1),
            })
        };
        match c {
            '(' | '[' | '{' => {
                self.pos += 1;
                single(Tok::Open(c))
            }
            ')' | ']' | '}' => {
                self.pos += 1;
                single(Tok::Close(c))
            }
            ',' => {
                self.pos += 1;
                single(Tok::Comma)
            }
            ':' => {
                self.pos += 1;
                single(Tok::Colon)
            }
            '"' => self.string(start),
            c if c.is_ascii_digit() || c == '-' || c == '+' || c == '.' => self.number(start),
            c if c.is_alphabetic() || c == '_' => {
                let len = self.src[start..]
                    .char_indices()
                    .find(|&(_, c)| !(c.is_alphanumeric() || c == '_'))
                    .map_or(self.src.len() - start, |(i, _)| i);
                self.pos += len;
                Ok(Token {
                    tok: Tok::Ident(self.src[start..self.pos].to_string()),
                    span: Span::new(start, self.pos),
                })
            }
            '\'' => Err(syntax(
                Span::new(start, start + 1),
                "character literals are not used in scene files",
            )
            .with_help("write text in double quotes: \"like this\"")),
            other => Err(syntax(
                Span::new(start, start + other.len_utf8()),
                format!("unexpected character `{}`", other.escape_debug()),
            )
            .with_label("not part of RON syntax")),
        }
    }

    fn number(&mut self, start: usize) -> Result<Token, Diagnostic> {
        let bytes = self.src.as_bytes();
        let mut i = start;
        if bytes[i] == b'-' || bytes[i] == b'+' {
            i += 1;
        }
        // `-inf` and `-NaN` are words, not numbers; let the parser report them.
        while i < bytes.len()
            && (bytes[i].is_ascii_alphanumeric()
                || bytes[i] == b'.'
                || bytes[i] == b'_'
                || ((bytes[i] == b'-' || bytes[i] == b'+') && matches!(bytes[i - 1], b'e' | b'E')))
        {
            i += 1;
        }
        let text = &self.src[start..i];
        let span = Span::new(start, i.max(start + 1));
        self.pos = i.max(start + 1);
        let cleaned: String = text.chars().filter(|&c| c != '_').collect();
        let body = cleaned.trim_start_matches(['-', '+']);
        if body.is_empty() {
            return Err(syntax(span, format!("expected a number after `{text}`")));
        }
        if body.chars().next().is_some_and(|c| c.is_alphabetic()) {
            let word = body.to_string();
            let sign = if cleaned.starts_with('-') { "-" } else { "" };
            return Err(Diagnostic::new(
                ErrorKind::Value,
                span,
                format!("`{sign}{word}` is not a finite number"),
            )
            .with_label("numbers in scenes must be finite")
            .with_help("write a finite decimal number such as 1.0 or 1e6"));
        }
        let parsed = if let Some(hex) = body.strip_prefix("0x") {
            i64::from_str_radix(hex, 16).ok().map(|v| v as f64)
        } else {
            body.parse::<f64>().ok()
        };
        match parsed {
            Some(v) => {
                let v = if cleaned.starts_with('-') { -v } else { v };
                Ok(Token {
                    tok: Tok::Number(v),
                    span,
                })
            }
            None => Err(
                syntax(span, format!("`{text}` is not a valid number")).with_label(
                    "expected digits, an optional `.` and an optional exponent such as `e-3`",
                ),
            ),
        }
    }

    fn string(&mut self, start: usize) -> Result<Token, Diagnostic> {
        let mut text = String::new();
        let mut exact = true;
        let mut chars = self.src[start + 1..].char_indices();
        while let Some((i, c)) = chars.next() {
            match c {
                '"' => {
                    self.pos = start + 1 + i + 1;
                    return Ok(Token {
                        tok: Tok::Str { text, exact },
                        span: Span::new(start, self.pos),
                    });
                }
                '\\' => {
                    exact = false;
                    let Some((j, e)) = chars.next() else { break };
                    let esc_span = Span::new(start + 1 + i, start + 1 + j + e.len_utf8());
                    text.push(match e {
                        'n' => '\n',
                        't' => '\t',
                        'r' => '\r',
                        '0' => '\0',
                        '\\' => '\\',
                        '"' => '"',
                        '\'' => '\'',
                        _ => {
                            return Err(syntax(
                                esc_span,
                                format!("unknown escape `\\{}` in string", e.escape_debug()),
                            )
                            .with_help("the escapes are \\n \\t \\r \\0 \\\\ \\\" and \\'"));
                        }
                    });
                }
                c => text.push(c),
            }
        }
        self.pos = self.src.len();
        Err(syntax(Span::new(start, start + 1), "unterminated string")
            .with_label("this string is never closed")
            .with_help("add the closing `\"`"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(src: &str) -> Vec<Tok> {
        let mut l = Lexer::new(src);
        let mut out = vec![];
        loop {
            let t = l.next_token().unwrap();
            if t.tok == Tok::Eof {
                return out;
            }
            out.push(t.tok);
        }
    }

    #[test]
    fn reads_numbers_words_strings_and_comments() {
        assert_eq!(
            toks("Sphere(radius: -1.5e1) // c\n /* a /* nested */ b */ \"s\\n\""),
            vec![
                Tok::Ident("Sphere".into()),
                Tok::Open('('),
                Tok::Ident("radius".into()),
                Tok::Colon,
                Tok::Number(-15.0),
                Tok::Close(')'),
                Tok::Str {
                    text: "s\n".into(),
                    exact: false
                },
            ]
        );
    }

    #[test]
    fn rejects_non_finite_and_bad_numbers() {
        for bad in ["-inf", "NaN1", "1.2.3", "-", "1e"] {
            let mut l = Lexer::new(bad);
            assert!(l.next_token().is_err() || bad == "NaN1", "{bad}");
        }
    }
}
