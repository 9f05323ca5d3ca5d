//! A serde `Deserializer` over the spanned value tree, so the schema can be plain
//! `#[derive(Deserialize)]` types while every error still knows where it happened.

use serde::de::{self, DeserializeSeed, IntoDeserializer, Visitor};

use crate::error::{Diagnostic, ErrorKind};
use crate::span::{Span, Spanned};
use crate::suggest::did_you_mean;
use crate::syntax::{Body, Value, ValueKind};

/// The struct name by which [`Spanned`] asks this deserializer for a value's span.
const SPANNED: &str = "$sdfc::Spanned";
const SPANNED_FIELDS: &[&str] = &["$start", "$end", "$value"];
const MARK: char = '\u{1}';

/// A deserialization error, possibly not yet located.
#[derive(Debug)]
pub struct DeError(pub Diagnostic, bool);

impl DeError {
    fn located(d: Diagnostic) -> Self {
        DeError(d, true)
    }

    fn at(self, span: Span) -> Self {
        if self.1 {
            self
        } else {
            DeError(Diagnostic { span, ..self.0 }, true)
        }
    }

    fn schema(msg: impl Into<String>) -> Self {
        DeError(
            Diagnostic::new(ErrorKind::Schema, Span::default(), msg),
            false,
        )
    }
}

impl std::fmt::Display for DeError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.message)
    }
}

impl std::error::Error for DeError {}

/// Encodes a located diagnostic into a serde custom-error string, for `Deserialize` impls that
/// know a more precise span than the value being read (a column inside an expression string).
pub fn encode(d: &Diagnostic) -> String {
    let kind = d.kind as u8;
    format!(
        "{MARK}{}{MARK}{}{MARK}{kind}{MARK}{}{MARK}{}{MARK}{}",
        d.span.start,
        d.span.end,
        d.label.as_deref().unwrap_or(""),
        d.help.as_deref().unwrap_or(""),
        d.message
    )
}

fn decode(s: &str) -> Option<Diagnostic> {
    let rest = s.strip_prefix(MARK)?;
    let mut parts = rest.splitn(6, MARK);
    let start = parts.next()?.parse().ok()?;
    let end = parts.next()?.parse().ok()?;
    let kind = match parts.next()?.parse::<u8>().ok()? {
        0 => ErrorKind::Syntax,
        1 => ErrorKind::Schema,
        2 => ErrorKind::Value,
        3 => ErrorKind::Expression,
        4 => ErrorKind::Reference,
        _ => ErrorKind::Limit,
    };
    let label = parts.next()?;
    let help = parts.next()?;
    let message = parts.next()?;
    let mut d = Diagnostic::new(kind, Span::new(start, end), message);
    if !label.is_empty() {
        d = d.with_label(label);
    }
    if !help.is_empty() {
        d = d.with_help(help);
    }
    Some(d)
}

impl de::Error for DeError {
    fn custom<T: std::fmt::Display>(msg: T) -> Self {
        let s = msg.to_string();
        match decode(&s) {
            Some(d) => DeError::located(d),
            None => DeError(Diagnostic::new(ErrorKind::Value, Span::default(), s), false),
        }
    }

    fn unknown_variant(variant: &str, expected: &'static [&'static str]) -> Self {
        let mut d = Diagnostic::new(
            ErrorKind::Schema,
            Span::default(),
            format!("unknown name `{variant}`"),
        )
        // `list` already says "one of" when there is a choice.
        .with_label(format!("expected {}", list(expected)));
        if let Some(s) = did_you_mean(variant, expected) {
            d = d.with_help(format!("did you mean `{s}`?"));
        }
        DeError(d, false)
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        let mut d = Diagnostic::new(
            ErrorKind::Schema,
            Span::default(),
            format!("unknown field `{field}`"),
        );
        d = if expected.is_empty() {
            d.with_label("this takes no fields")
        } else {
            d.with_label(format!("expected {}", list(expected)))
        };
        if let Some(s) = did_you_mean(field, expected) {
            d = d.with_help(format!("did you mean `{s}`?"));
        }
        DeError(d, false)
    }

    fn missing_field(field: &'static str) -> Self {
        DeError::schema(format!("missing field `{field}`"))
    }

    fn duplicate_field(field: &'static str) -> Self {
        DeError::schema(format!("field `{field}` is given twice"))
    }

    fn invalid_type(unexp: de::Unexpected, exp: &dyn de::Expected) -> Self {
        DeError::schema(format!("expected {exp}, found {unexp}"))
    }

    fn invalid_value(unexp: de::Unexpected, exp: &dyn de::Expected) -> Self {
        DeError(
            Diagnostic::new(
                ErrorKind::Value,
                Span::default(),
                format!("expected {exp}, found {unexp}"),
            ),
            false,
        )
    }

    fn invalid_length(len: usize, exp: &dyn de::Expected) -> Self {
        DeError::schema(format!(
            "expected {exp}, found {len} element{}",
            if len == 1 { "" } else { "s" }
        ))
    }
}

fn list(names: &[&str]) -> String {
    match names {
        [] => "nothing".into(),
        [one] => format!("`{one}`"),
        _ => {
            let shown: Vec<String> = names.iter().take(12).map(|n| format!("`{n}`")).collect();
            let more = if names.len() > 12 {
                format!(", ... ({} in all)", names.len())
            } else {
                String::new()
            };
            format!("one of {}{more}", shown.join(", "))
        }
    }
}

/// Deserializes `T` from a parsed value tree.
pub fn from_value<T: de::DeserializeOwned>(v: &Value) -> Result<T, Diagnostic> {
    T::deserialize(ValueDe(v)).map_err(|e: DeError| e.at(v.head_span()).0)
}

/// A deserializer for one value of the tree.
#[derive(Clone, Copy)]
pub struct ValueDe<'a>(pub &'a Value);

fn type_error(v: &Value, expected: &str) -> DeError {
    DeError::located(
        Diagnostic::new(
            ErrorKind::Schema,
            v.head_span(),
            format!("expected {expected}, found {}", v.describe()),
        )
        .with_label(format!("expected {expected}")),
    )
}

impl ValueDe<'_> {
    fn number(&self) -> Result<f64, DeError> {
        match self.0.kind {
            ValueKind::Number(n) => Ok(n),
            _ => Err(type_error(self.0, "a number")),
        }
    }
}

macro_rules! int_method {
    ($name:ident, $visit:ident, $t:ty) => {
        fn $name<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
            let n = self.number()?;
            if n.fract() != 0.0 || n < <$t>::MIN as f64 || n > <$t>::MAX as f64 {
                return Err(DeError::located(
                    Diagnostic::new(
                        ErrorKind::Value,
                        self.0.span,
                        format!(
                            "expected a whole number from {} to {}, found {n}",
                            <$t>::MIN,
                            <$t>::MAX
                        ),
                    )
                    .with_label("not a whole number in range"),
                ));
            }
            visitor
                .$visit(n as $t)
                .map_err(|e: DeError| e.at(self.0.span))
        }
    };
}

impl<'de> de::Deserializer<'de> for ValueDe<'_> {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let v = self.0;
        let r = match &v.kind {
            ValueKind::Number(n) if n.fract() == 0.0 && n.abs() < 9.0e15 => {
                visitor.visit_i64(*n as i64)
            }
            ValueKind::Number(n) => visitor.visit_f64(*n),
            ValueKind::Str { text, .. } => visitor.visit_str(text),
            ValueKind::Bool(b) => visitor.visit_bool(*b),
            ValueKind::Ident(i) => visitor.visit_str(i),
            ValueKind::Struct {
                body: Body::Tuple(items),
                ..
            } => visitor.visit_seq(Seq::new(items)),
            ValueKind::Struct {
                body: Body::Named(fields),
                ..
            } => visitor.visit_map(Fields::new(fields)),
            ValueKind::List(items) => visitor.visit_seq(Seq::new(items)),
            ValueKind::Map(entries) => visitor.visit_map(Entries::new(entries)),
        };
        r.map_err(|e: DeError| e.at(v.head_span()))
    }

    fn deserialize_bool<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match self.0.kind {
            ValueKind::Bool(b) => visitor
                .visit_bool(b)
                .map_err(|e: DeError| e.at(self.0.span)),
            _ => Err(type_error(self.0, "`true` or `false`")),
        }
    }

    int_method!(deserialize_u8, visit_u8, u8);
    int_method!(deserialize_u16, visit_u16, u16);
    int_method!(deserialize_u32, visit_u32, u32);
    int_method!(deserialize_u64, visit_u64, u64);
    int_method!(deserialize_i8, visit_i8, i8);
    int_method!(deserialize_i16, visit_i16, i16);
    int_method!(deserialize_i32, visit_i32, i32);
    int_method!(deserialize_i64, visit_i64, i64);

    fn deserialize_f32<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_f64(visitor)
    }

    fn deserialize_f64<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let n = self.number()?;
        visitor.visit_f64(n).map_err(|e: DeError| e.at(self.0.span))
    }

    fn deserialize_char<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }

    fn deserialize_str<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.0.kind {
            ValueKind::Str { text, .. } => visitor
                .visit_str(text)
                .map_err(|e: DeError| e.at(self.0.span)),
            _ => Err(type_error(self.0, "a string in double quotes")),
        }
    }

    fn deserialize_string<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        self.deserialize_str(visitor)
    }

    fn deserialize_bytes<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, DeError> {
        Err(type_error(self.0, "bytes"))
    }

    fn deserialize_byte_buf<V: Visitor<'de>>(self, _visitor: V) -> Result<V::Value, DeError> {
        Err(type_error(self.0, "bytes"))
    }

    fn deserialize_option<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let v = self.0;
        let r = match &v.kind {
            ValueKind::Ident(i) if i == "None" => visitor.visit_none(),
            ValueKind::Struct {
                name: Some(n),
                body: Body::Tuple(items),
            } if n.value == "Some" => match items.as_slice() {
                [inner] => visitor.visit_some(ValueDe(inner)),
                _ => return Err(type_error(v, "`Some(value)` with exactly one value")),
            },
            _ => visitor.visit_some(self),
        };
        r.map_err(|e: DeError| e.at(v.head_span()))
    }

    fn deserialize_unit<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.0.kind {
            ValueKind::Struct {
                name: None,
                body: Body::Tuple(items),
            } if items.is_empty() => visitor.visit_unit(),
            _ => Err(type_error(self.0, "`()`")),
        }
    }

    fn deserialize_unit_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        match &self.0.kind {
            ValueKind::Ident(i) if i == name => visitor.visit_unit(),
            _ => self.deserialize_unit(visitor),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        visitor.visit_newtype_struct(self)
    }

    fn deserialize_seq<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let v = self.0;
        match &v.kind {
            ValueKind::List(items)
            | ValueKind::Struct {
                name: None,
                body: Body::Tuple(items),
            } => visitor
                .visit_seq(Seq::new(items))
                .map_err(|e: DeError| e.at(v.head_span())),
            _ => Err(type_error(v, "a list `[...]`")),
        }
    }

    fn deserialize_tuple<V: Visitor<'de>>(
        self,
        len: usize,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        let v = self.0;
        match &v.kind {
            ValueKind::List(items)
            | ValueKind::Struct {
                name: None,
                body: Body::Tuple(items),
            } => {
                if items.len() != len {
                    return Err(DeError::located(
                        Diagnostic::new(
                            ErrorKind::Schema,
                            v.head_span(),
                            format!("expected a tuple of {len} elements, found {}", items.len()),
                        )
                        .with_label(format!("expected {len} elements")),
                    ));
                }
                visitor
                    .visit_seq(Seq::new(items))
                    .map_err(|e: DeError| e.at(v.head_span()))
            }
            _ => Err(type_error(v, &format!("a tuple of {len} elements"))),
        }
    }

    fn deserialize_tuple_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        len: usize,
        visitor: V,
    ) -> Result<V::Value, DeError> {
        self.deserialize_tuple(len, visitor)
    }

    fn deserialize_map<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        let v = self.0;
        match &v.kind {
            ValueKind::Map(entries) => visitor
                .visit_map(Entries::new(entries))
                .map_err(|e: DeError| e.at(v.head_span())),
            _ => Err(type_error(v, "a map `{\"name\": ...}`")),
        }
    }

    fn deserialize_struct<V: Visitor<'de>>(
        self,
        name: &'static str,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        let v = self.0;
        if name == SPANNED {
            return visitor.visit_map(SpannedAccess { value: v, state: 0 });
        }
        let r = match &v.kind {
            ValueKind::Struct { name: n, body } => {
                if let Some(n) = n.as_ref().filter(|n| n.value != name) {
                    return Err(DeError::located(
                        Diagnostic::new(
                            ErrorKind::Schema,
                            n.span,
                            format!("expected `{name}(...)` here, found `{}(...)`", n.value),
                        )
                        .with_label(format!("expected `{name}` or a bare `(...)`")),
                    ));
                }
                match body {
                    Body::Named(fs) => visitor.visit_map(Fields::new(fs)),
                    Body::Tuple(items) if items.is_empty() => visitor.visit_map(Fields::new(&[])),
                    Body::Tuple(_) => {
                        return Err(type_error(
                            v,
                            &format!(
                                "named fields `({}: ...)`",
                                fields.first().unwrap_or(&"field")
                            ),
                        ));
                    }
                }
            }
            ValueKind::Ident(i) if i == name => visitor.visit_map(Fields::new(&[])),
            _ => {
                return Err(type_error(
                    v,
                    &format!("`({}: ...)`", fields.first().unwrap_or(&"field")),
                ));
            }
        };
        r.map_err(|e: DeError| in_context(e, name).at(v.head_span()))
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        variants: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        let v = self.0;
        let (tag, body) = match &v.kind {
            ValueKind::Ident(i) => (Spanned::new(i.as_str(), v.span), None),
            ValueKind::Str { text, .. } => (Spanned::new(text.as_str(), v.span), None),
            ValueKind::Struct {
                name: Some(n),
                body,
            } => (Spanned::new(n.value.as_str(), n.span), Some(body)),
            _ => {
                let shown = list(variants);
                return Err(DeError::located(
                    Diagnostic::new(
                        ErrorKind::Schema,
                        v.head_span(),
                        format!(
                            "expected a named value such as `{}(...)`, found {}",
                            variants.first().unwrap_or(&"Name"),
                            v.describe()
                        ),
                    )
                    .with_label(format!("expected {shown}")),
                ));
            }
        };
        let name = tag.value;
        visitor
            .visit_enum(Variant {
                tag,
                body,
                whole: v,
            })
            .map_err(|e: DeError| in_context(e, name).at(v.head_span()))
    }

    fn deserialize_identifier<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        match &self.0.kind {
            ValueKind::Ident(s) | ValueKind::Str { text: s, .. } => {
                visitor.visit_str(s).map_err(|e: DeError| e.at(self.0.span))
            }
            _ => Err(type_error(self.0, "a name")),
        }
    }

    fn deserialize_ignored_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        visitor.visit_unit()
    }
}

/// Names the struct a missing field belongs to, so "missing field `radius`" says where.
fn in_context(e: DeError, name: &str) -> DeError {
    if !e.1 && e.0.message.starts_with("missing field") && !e.0.message.contains(" in `") {
        let msg = format!("{} in `{name}(...)`", e.0.message);
        DeError(
            Diagnostic {
                message: msg,
                ..e.0
            },
            false,
        )
        .label_if_none("this needs the missing field")
    } else {
        e
    }
}

impl DeError {
    fn label_if_none(mut self, label: &str) -> Self {
        if self.0.label.is_none() {
            self.0.label = Some(label.into());
        }
        self
    }
}

/// A field name or variant name, located.
struct Name<'a>(&'a str, Span);

impl<'de> de::Deserializer<'de> for Name<'_> {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, DeError> {
        visitor.visit_str(self.0).map_err(|e: DeError| e.at(self.1))
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string
        bytes byte_buf option unit unit_struct newtype_struct seq tuple
        tuple_struct map struct enum identifier ignored_any
    }
}

struct Seq<'a> {
    items: std::slice::Iter<'a, Value>,
}

impl<'a> Seq<'a> {
    fn new(items: &'a [Value]) -> Self {
        Seq {
            items: items.iter(),
        }
    }
}

impl<'de> de::SeqAccess<'de> for Seq<'_> {
    type Error = DeError;

    fn next_element_seed<T: DeserializeSeed<'de>>(
        &mut self,
        seed: T,
    ) -> Result<Option<T::Value>, DeError> {
        match self.items.next() {
            Some(v) => seed
                .deserialize(ValueDe(v))
                .map(Some)
                .map_err(|e: DeError| e.at(v.head_span())),
            None => Ok(None),
        }
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len())
    }
}

/// The key-value pairs of named fields (`(a: 1)`, keys `Spanned<String>`) or of a map
/// (`{"a": 1}`, keys `Value`): one reader for both.
struct Pairs<'a, K> {
    pairs: std::slice::Iter<'a, (K, Value)>,
    /// The value of the key just read.
    value: Option<&'a Value>,
}

type Fields<'a> = Pairs<'a, Spanned<String>>;
type Entries<'a> = Pairs<'a, Value>;

impl<'a, K> Pairs<'a, K> {
    fn new(pairs: &'a [(K, Value)]) -> Self {
        Pairs {
            pairs: pairs.iter(),
            value: None,
        }
    }
}

/// How a pair's key is read.
trait Key {
    fn read<'de, S: DeserializeSeed<'de>>(&self, seed: S) -> Result<S::Value, DeError>;
}

impl Key for Spanned<String> {
    fn read<'de, S: DeserializeSeed<'de>>(&self, seed: S) -> Result<S::Value, DeError> {
        seed.deserialize(Name(&self.value, self.span))
    }
}

impl Key for Value {
    fn read<'de, S: DeserializeSeed<'de>>(&self, seed: S) -> Result<S::Value, DeError> {
        seed.deserialize(ValueDe(self))
            .map_err(|e: DeError| e.at(self.span))
    }
}

impl<'de, K: Key> de::MapAccess<'de> for Pairs<'_, K> {
    type Error = DeError;

    fn next_key_seed<S: DeserializeSeed<'de>>(
        &mut self,
        seed: S,
    ) -> Result<Option<S::Value>, DeError> {
        let Some((k, v)) = self.pairs.next() else {
            return Ok(None);
        };
        self.value = Some(v);
        k.read(seed).map(Some)
    }

    fn next_value_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<T::Value, DeError> {
        let v = self
            .value
            .take()
            .ok_or_else(|| DeError::schema("internal: a map value was asked for before its key"))?;
        seed.deserialize(ValueDe(v))
            .map_err(|e: DeError| e.at(v.head_span()))
    }
}

struct SpannedAccess<'a> {
    value: &'a Value,
    state: u8,
}

impl<'de> de::MapAccess<'de> for SpannedAccess<'_> {
    type Error = DeError;

    fn next_key_seed<K: DeserializeSeed<'de>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, DeError> {
        let key = match self.state {
            0 => SPANNED_FIELDS[0],
            1 => SPANNED_FIELDS[1],
            2 => SPANNED_FIELDS[2],
            _ => return Ok(None),
        };
        seed.deserialize(key.into_deserializer()).map(Some)
    }

    fn next_value_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<T::Value, DeError> {
        self.state += 1;
        match self.state {
            1 => seed.deserialize((self.value.span.start as u64).into_deserializer()),
            2 => seed.deserialize((self.value.span.end as u64).into_deserializer()),
            _ => seed.deserialize(ValueDe(self.value)),
        }
    }
}

struct Variant<'a> {
    tag: Spanned<&'a str>,
    body: Option<&'a Body>,
    whole: &'a Value,
}

impl<'de, 'a> de::EnumAccess<'de> for Variant<'a> {
    type Error = DeError;
    type Variant = Payload<'a>;

    fn variant_seed<V: DeserializeSeed<'de>>(
        self,
        seed: V,
    ) -> Result<(V::Value, Payload<'a>), DeError> {
        let tag = seed.deserialize(Name(self.tag.value, self.tag.span))?;
        Ok((
            tag,
            Payload {
                tag: self.tag,
                body: self.body,
                whole: self.whole,
            },
        ))
    }
}

struct Payload<'a> {
    tag: Spanned<&'a str>,
    body: Option<&'a Body>,
    whole: &'a Value,
}

impl Payload<'_> {
    /// "`Name` `problem`", with the variant's fields shown as the way to write it.
    fn fields_error(&self, problem: &str, fields: &[&str]) -> DeError {
        DeError::located(
            Diagnostic::new(
                ErrorKind::Schema,
                self.tag.span,
                format!("`{}` {problem}", self.tag.value),
            )
            .with_label(format!(
                "write `{}({}: ...)`",
                self.tag.value,
                fields.first().unwrap_or(&"field")
            ))
            .with_help(format!("its fields are {}", list(fields))),
        )
    }

    fn needs_args(&self, example: &str) -> DeError {
        DeError::located(
            Diagnostic::new(
                ErrorKind::Schema,
                self.tag.span,
                format!("`{}` needs arguments", self.tag.value),
            )
            .with_label(format!("write `{}{example}`", self.tag.value)),
        )
    }
}

impl<'de> de::VariantAccess<'de> for Payload<'_> {
    type Error = DeError;

    fn unit_variant(self) -> Result<(), DeError> {
        match self.body {
            None => Ok(()),
            Some(Body::Tuple(items)) if items.is_empty() => Ok(()),
            Some(_) => Err(DeError::located(
                Diagnostic::new(
                    ErrorKind::Schema,
                    self.tag.span,
                    format!("`{}` takes no arguments", self.tag.value),
                )
                .with_label(format!("write just `{}`", self.tag.value)),
            )),
        }
    }

    fn newtype_variant_seed<T: DeserializeSeed<'de>>(self, seed: T) -> Result<T::Value, DeError> {
        match self.body {
            None => Err(self.needs_args("(...)")),
            Some(Body::Tuple(items)) if items.len() == 1 => seed.deserialize(ValueDe(&items[0])),
            // `Point(position: ...)`: the payload struct's fields written directly in the variant.
            Some(Body::Named(_)) | Some(Body::Tuple(_)) => {
                let inner = Value {
                    kind: ValueKind::Struct {
                        name: None,
                        body: self.body.cloned().expect("matched Some"),
                    },
                    span: self.whole.span,
                };
                seed.deserialize(ValueDe(&inner))
                    .map_err(|e: DeError| e.at(self.tag.span))
            }
        }
    }

    fn tuple_variant<V: Visitor<'de>>(self, len: usize, visitor: V) -> Result<V::Value, DeError> {
        match self.body {
            Some(Body::Tuple(items)) if items.len() == len => visitor.visit_seq(Seq::new(items)),
            Some(Body::Tuple(items)) => Err(DeError::located(
                Diagnostic::new(
                    ErrorKind::Schema,
                    self.tag.span,
                    format!(
                        "`{}` takes {len} arguments, found {}",
                        self.tag.value,
                        items.len()
                    ),
                )
                .with_label(format!("expected {len} arguments")),
            )),
            _ => Err(self.needs_args("(a, b, ...)")),
        }
    }

    fn struct_variant<V: Visitor<'de>>(
        self,
        fields: &'static [&'static str],
        visitor: V,
    ) -> Result<V::Value, DeError> {
        match self.body {
            Some(Body::Named(fs)) => visitor.visit_map(Fields::new(fs)),
            Some(Body::Tuple(items)) if items.is_empty() => visitor.visit_map(Fields::new(&[])),
            Some(Body::Tuple(_)) => Err(self.fields_error("takes named fields", fields)),
            None => Err(self.fields_error("needs its fields", fields)),
        }
    }
}

impl<'de, T: de::Deserialize<'de>> de::Deserialize<'de> for Spanned<T> {
    fn deserialize<D: de::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(std::marker::PhantomData<T>);
        impl<'de, T: de::Deserialize<'de>> Visitor<'de> for V<T> {
            type Value = Spanned<T>;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a value")
            }
            fn visit_map<A: de::MapAccess<'de>>(self, mut map: A) -> Result<Spanned<T>, A::Error> {
                let mut start = 0u64;
                let mut end = 0u64;
                let mut value = None;
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "$start" => start = map.next_value()?,
                        "$end" => end = map.next_value()?,
                        _ => value = Some(map.next_value()?),
                    }
                }
                let value =
                    value.ok_or_else(|| de::Error::custom("internal: spanned value missing"))?;
                Ok(Spanned::new(value, Span::new(start as usize, end as usize)))
            }
        }
        d.deserialize_struct(SPANNED, SPANNED_FIELDS, V(std::marker::PhantomData))
    }
}
