//! Recursive-descent parser from tokens to the spanned [`Value`] tree.

use std::collections::VecDeque;

use super::lexer::{Lexer, Tok, Token};
use super::value::{Body, Value, ValueKind};
use crate::error::{Diagnostic, ErrorKind};
use crate::span::{Span, Spanned};

/// The deepest nesting of brackets a scene may have; deeper input is rejected with a
/// diagnostic instead of risking a stack overflow in this or any later recursive pass.
pub const MAX_DEPTH: usize = 256;

/// Parses a whole document: exactly one value, then end of input.
pub fn parse(src: &str) -> Result<Value, Diagnostic> {
    let mut p = Parser {
        lexer: Lexer::new(src),
        buf: VecDeque::new(),
        depth: 0,
        src_len: src.len(),
    };
    if p.peek()?.tok == Tok::Eof {
        return Err(Diagnostic::new(
            ErrorKind::Syntax,
            Span::new(0, 0),
            "the scene file is empty",
        )
        .with_help("a scene starts with `Scene(root: ...)`; see docs/language.md"));
    }
    let value = p.value()?;
    let next = p.next()?;
    if next.tok != Tok::Eof {
        return Err(Diagnostic::new(
            ErrorKind::Syntax,
            next.span,
            format!(
                "unexpected {} after the end of the scene",
                describe(&next.tok)
            ),
        )
        .with_label("the scene value already ended before this"));
    }
    Ok(value)
}

struct Parser<'a> {
    lexer: Lexer<'a>,
    buf: VecDeque<Token>,
    depth: usize,
    src_len: usize,
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Open(c) | Tok::Close(c) => format!("`{c}`"),
        Tok::Comma => "`,`".into(),
        Tok::Colon => "`:`".into(),
        Tok::Number(n) => format!("number `{n}`"),
        Tok::Str { text, .. } => format!("string {text:?}"),
        Tok::Ident(i) => format!("`{i}`"),
        Tok::Eof => "end of file".into(),
    }
}

impl Parser<'_> {
    fn peek_at(&mut self, n: usize) -> Result<&Token, Diagnostic> {
        while self.buf.len() <= n {
            let t = self.lexer.next_token()?;
            self.buf.push_back(t);
        }
        Ok(&self.buf[n])
    }

    fn peek(&mut self) -> Result<&Token, Diagnostic> {
        self.peek_at(0)
    }

    fn next(&mut self) -> Result<Token, Diagnostic> {
        self.peek()?;
        Ok(self.buf.pop_front().expect("just filled"))
    }

    fn unexpected(&self, t: &Token, expected: &str) -> Diagnostic {
        let d = Diagnostic::new(
            ErrorKind::Syntax,
            t.span,
            format!("expected {expected}, found {}", describe(&t.tok)),
        );
        if t.tok == Tok::Eof {
            Diagnostic {
                span: Span::new(self.src_len, self.src_len),
                ..d
            }
            .with_label("the file ends here")
            .with_help("the file looks truncated: close every open bracket")
        } else {
            d.with_label(format!("expected {expected}"))
        }
    }

    fn enter(&mut self, span: Span) -> Result<(), Diagnostic> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(Diagnostic::new(ErrorKind::Limit, span, format!("brackets nested deeper than {MAX_DEPTH} levels"))
                .with_help("flatten the scene: unions take lists, and definitions can be referenced with Ref(\"name\")"));
        }
        Ok(())
    }

    fn value(&mut self) -> Result<Value, Diagnostic> {
        let t = self.next()?;
        match t.tok {
            Tok::Number(n) => Ok(Value {
                kind: ValueKind::Number(n),
                span: t.span,
            }),
            Tok::Str { text, exact } => Ok(Value {
                kind: ValueKind::Str { text, exact },
                span: t.span,
            }),
            Tok::Ident(name) => {
                match name.as_str() {
                    "true" | "false" => {
                        return Ok(Value {
                            kind: ValueKind::Bool(name == "true"),
                            span: t.span,
                        });
                    }
                    "inf" | "NaN" | "nan" | "infinity" | "Infinity" => {
                        return Err(Diagnostic::new(
                            ErrorKind::Value,
                            t.span,
                            format!("`{name}` is not a finite number"),
                        )
                        .with_label("numbers in scenes must be finite")
                        .with_help("write a finite decimal number such as 1.0 or 1e6"));
                    }
                    _ => {}
                }
                if matches!(self.peek()?.tok, Tok::Open('(')) {
                    let open = self.next()?;
                    let (body, end) = self.body(open.span)?;
                    Ok(Value {
                        kind: ValueKind::Struct {
                            name: Some(Spanned::new(name, t.span)),
                            body,
                        },
                        span: t.span.join(end),
                    })
                } else {
                    Ok(Value {
                        kind: ValueKind::Ident(name),
                        span: t.span,
                    })
                }
            }
            Tok::Open('(') => {
                let (body, end) = self.body(t.span)?;
                Ok(Value {
                    kind: ValueKind::Struct { name: None, body },
                    span: t.span.join(end),
                })
            }
            Tok::Open('[') => self.list(t.span),
            Tok::Open('{') => self.map(t.span),
            _ => Err(self.unexpected(&t, "a value")),
        }
    }

    /// After `(`: either `name: value, ...` or `value, ...`, then `)`.
    fn body(&mut self, open: Span) -> Result<(Body, Span), Diagnostic> {
        self.enter(open)?;
        let first = self.peek()?.clone();
        if let Tok::Close(')') = first.tok {
            self.next()?;
            self.depth -= 1;
            return Ok((Body::Tuple(vec![]), first.span));
        }
        // A named body starts with `ident :`; look at the token after the identifier.
        let named =
            matches!(first.tok, Tok::Ident(_)) && matches!(self.peek_at(1)?.tok, Tok::Colon);
        let result = if named {
            self.named_items(open)
        } else {
            self.tuple_items(open)
        };
        self.depth -= 1;
        result
    }

    fn named_items(&mut self, open: Span) -> Result<(Body, Span), Diagnostic> {
        let mut fields: Vec<(Spanned<String>, Value)> = vec![];
        loop {
            let t = self.next()?;
            match t.tok {
                Tok::Close(')') => return Ok((Body::Named(fields), t.span)),
                Tok::Ident(name) => {
                    if fields.iter().any(|(f, _)| f.value == name) {
                        return Err(Diagnostic::new(
                            ErrorKind::Schema,
                            t.span,
                            format!("field `{name}` is given twice"),
                        )
                        .with_label("second value for this field")
                        .with_help("remove one of the two"));
                    }
                    let colon = self.next()?;
                    if colon.tok != Tok::Colon {
                        return Err(
                            self.unexpected(&colon, &format!("`:` after the field name `{name}`"))
                        );
                    }
                    let v = self.value()?;
                    fields.push((Spanned::new(name, t.span), v));
                    self.separator(')', open)?;
                }
                _ => return Err(self.unexpected(&t, "a field name or `)`")),
            }
        }
    }

    fn tuple_items(&mut self, open: Span) -> Result<(Body, Span), Diagnostic> {
        let mut items = vec![];
        loop {
            if let Tok::Close(')') = self.peek()?.tok {
                let t = self.next()?;
                return Ok((Body::Tuple(items), t.span));
            }
            items.push(self.value()?);
            self.separator(')', open)?;
        }
    }

    fn list(&mut self, open: Span) -> Result<Value, Diagnostic> {
        self.enter(open)?;
        let mut items = vec![];
        loop {
            if let Tok::Close(']') = self.peek()?.tok {
                let t = self.next()?;
                self.depth -= 1;
                return Ok(Value {
                    kind: ValueKind::List(items),
                    span: open.join(t.span),
                });
            }
            items.push(self.value()?);
            self.separator(']', open)?;
        }
    }

    fn map(&mut self, open: Span) -> Result<Value, Diagnostic> {
        self.enter(open)?;
        let mut entries = vec![];
        loop {
            if let Tok::Close('}') = self.peek()?.tok {
                let t = self.next()?;
                self.depth -= 1;
                return Ok(Value {
                    kind: ValueKind::Map(entries),
                    span: open.join(t.span),
                });
            }
            let k = self.value()?;
            let colon = self.next()?;
            if colon.tok != Tok::Colon {
                return Err(self.unexpected(&colon, "`:` between a map key and its value"));
            }
            let v = self.value()?;
            entries.push((k, v));
            self.separator('}', open)?;
        }
    }

    /// After an item: a `,` (optionally followed by the closer) or the closer itself.
    fn separator(&mut self, close: char, open: Span) -> Result<(), Diagnostic> {
        let t = self.peek()?.clone();
        match t.tok {
            Tok::Comma => {
                self.next()?;
                if let Tok::Comma = self.peek()?.tok {
                    let extra = self.peek()?.span;
                    return Err(
                        Diagnostic::new(ErrorKind::Syntax, extra, "two commas in a row")
                            .with_label("stray comma")
                            .with_help("remove the extra `,`"),
                    );
                }
                Ok(())
            }
            Tok::Close(c) if c == close => Ok(()),
            Tok::Close(c) => {
                Err(
                    Diagnostic::new(ErrorKind::Syntax, t.span, format!("mismatched `{c}`"))
                        .with_label(format!(
                            "expected `{close}` to close the bracket opened earlier"
                        ))
                        .with_help(format!(
                            "check the brackets: each `{}` needs a matching `{close}`",
                            closer_of(close)
                        )),
                )
            }
            Tok::Eof => Err(Diagnostic::new(
                ErrorKind::Syntax,
                open,
                format!("unclosed `{}`", closer_of(close)),
            )
            .with_label(format!("this is never closed with `{close}`"))
            .with_help("the file looks truncated: close every open bracket")),
            _ => Err(self.unexpected(&t, &format!("`,` or `{close}`"))),
        }
    }
}

fn closer_of(close: char) -> char {
    match close {
        ')' => '(',
        ']' => '[',
        _ => '{',
    }
}
