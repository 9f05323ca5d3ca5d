//! Error recovery for the schema step, so one file reports every independent mistake.
//!
//! serde stops at the first error. After each one, the smallest value around it that can be
//! patched (replaced by a harmless placeholder, or dropped where it is optional) is patched,
//! and the scene is read again. A patch is kept only if the next error is somewhere else, so
//! each diagnostic is one the user wrote; later diagnostics inside a patched range are about
//! the placeholder and are dropped by the caller.

use crate::de;
use crate::error::{Diagnostic, ErrorKind};
use crate::schema::Scene;
use crate::span::{Span, Spanned};
use crate::syntax::{Body, Value, ValueKind};

/// Most schema errors reported for one file.
const MAX_ERRORS: usize = 100;

/// Most times the scene is read again while recovering.
const MAX_ATTEMPTS: usize = 2000;

/// Most source bytes read again in all while recovering, so a large broken file stays fast:
/// a 1 MiB file gets 64 attempts.
const MAX_REREAD_BYTES: usize = 64 << 20;

/// Files larger than this report only their first schema error.
const MAX_RECOVERY_BYTES: usize = 1 << 20;

/// One step from a value to a child.
#[derive(Debug, Clone, Copy)]
enum Step {
    /// The value of a named field.
    Field(usize),
    /// An element of a list or tuple.
    Item(usize),
    /// A map key.
    Key(usize),
    /// A map value.
    Val(usize),
}

/// The outcome of reading a scene with recovery.
pub struct Recovered {
    /// The scene, with placeholders where it was patched; `None` if recovery gave up.
    pub scene: Option<Scene>,
    /// Every schema error found, in the order found.
    pub errors: Vec<Diagnostic>,
    /// The source ranges replaced or dropped; diagnostics inside them are not the user's.
    pub patched: Vec<Span>,
}

/// Reads `value` as a scene, recovering after each schema error. `source_len` is the file's
/// size, which decides whether recovery is attempted at all.
pub fn scene(value: Value, source_len: usize) -> Recovered {
    let mut value = value;
    let mut out = Recovered {
        scene: None,
        errors: vec![],
        patched: vec![],
    };
    let budget = (MAX_REREAD_BYTES / source_len.max(1)).clamp(16, MAX_ATTEMPTS);
    let mut attempts = 0;
    loop {
        let d = match de::from_value::<Scene>(&value) {
            Ok(scene) => {
                out.scene = Some(scene);
                return out;
            }
            Err(d) => d,
        };
        out.errors.push(d.clone());
        if source_len > MAX_RECOVERY_BYTES {
            return out;
        }
        if out.errors.len() >= MAX_ERRORS {
            out.errors.push(
                Diagnostic::new(
                    ErrorKind::Limit,
                    d.span,
                    format!("too many errors: stopped after {MAX_ERRORS}"),
                )
                .with_label("the last one reported")
                .with_help("fix these and check again"),
            );
            return out;
        }
        match patch(&value, &d, &mut attempts, budget) {
            Some((patched, span)) => {
                value = patched;
                out.patched.push(span);
            }
            None => return out,
        }
    }
}

fn children(v: &Value) -> Vec<(Step, &Value)> {
    match &v.kind {
        ValueKind::Struct {
            body: Body::Named(fields),
            ..
        } => fields
            .iter()
            .enumerate()
            .map(|(i, (_, v))| (Step::Field(i), v))
            .collect(),
        ValueKind::Struct {
            body: Body::Tuple(items),
            ..
        }
        | ValueKind::List(items) => items
            .iter()
            .enumerate()
            .map(|(i, v)| (Step::Item(i), v))
            .collect(),
        ValueKind::Map(entries) => entries
            .iter()
            .enumerate()
            .flat_map(|(i, (k, v))| [(Step::Key(i), k), (Step::Val(i), v)])
            .collect(),
        _ => vec![],
    }
}

/// The steps from the root to the innermost value whose span holds `at`.
fn path_to(root: &Value, at: Span) -> Vec<Step> {
    let mut path = vec![];
    let mut v = root;
    'down: loop {
        for (step, c) in children(v) {
            if c.span.start <= at.start && at.end <= c.span.end {
                path.push(step);
                v = c;
                continue 'down;
            }
        }
        return path;
    }
}

fn at<'a>(root: &'a Value, path: &[Step]) -> &'a Value {
    path.iter().fold(root, |v, &s| {
        children(v)
            .into_iter()
            .find(|(c, _)| same_step(*c, s))
            .map(|(_, c)| c)
            .expect("the path was found in this tree")
    })
}

fn same_step(a: Step, b: Step) -> bool {
    matches!(
        (a, b),
        (Step::Field(x), Step::Field(y))
            | (Step::Item(x), Step::Item(y))
            | (Step::Key(x), Step::Key(y))
            | (Step::Val(x), Step::Val(y)) if x == y
    )
}

/// A copy of `root` with the value at `path` replaced by `with`, or removed when `with` is
/// `None` (a named field, a list element or a whole map entry); `None` if it cannot be removed.
fn edit(root: &Value, path: &[Step], with: Option<Value>) -> Option<Value> {
    let mut copy = root.clone();
    let (last, parents) = path.split_last()?;
    let mut parent = &mut copy;
    for &s in parents {
        parent = child_mut(parent, s)?;
    }
    match with {
        Some(v) => *child_mut(parent, *last)? = v,
        None => match (&mut parent.kind, *last) {
            (
                ValueKind::Struct {
                    body: Body::Named(fields),
                    ..
                },
                Step::Field(i),
            ) => {
                fields.remove(i);
            }
            (ValueKind::List(items), Step::Item(i)) => {
                items.remove(i);
            }
            (ValueKind::Map(entries), Step::Key(i)) => {
                entries.remove(i);
            }
            _ => return None,
        },
    }
    Some(copy)
}

fn child_mut(v: &mut Value, s: Step) -> Option<&mut Value> {
    match (&mut v.kind, s) {
        (
            ValueKind::Struct {
                body: Body::Named(fields),
                ..
            },
            Step::Field(i),
        ) => fields.get_mut(i).map(|(_, v)| v),
        (
            ValueKind::Struct {
                body: Body::Tuple(items),
                ..
            }
            | ValueKind::List(items),
            Step::Item(i),
        ) => items.get_mut(i),
        (ValueKind::Map(entries), Step::Key(i)) => entries.get_mut(i).map(|(k, _)| k),
        (ValueKind::Map(entries), Step::Val(i)) => entries.get_mut(i).map(|(_, v)| v),
        _ => None,
    }
}

/// Placeholders that fit most positions of the schema, each located at `span`.
fn placeholders(span: Span) -> Vec<Value> {
    let v = |kind| Value { kind, span };
    vec![
        // A shape.
        v(ValueKind::Struct {
            name: Some(Spanned::new("Sphere".into(), span)),
            body: Body::Named(vec![(
                Spanned::new("radius".into(), span),
                v(ValueKind::Number(1.0)),
            )]),
        }),
        // A scalar, a vector (as a splat) or a count.
        v(ValueKind::Number(1.0)),
        // A name.
        v(ValueKind::Str {
            text: "_".into(),
            exact: false,
        }),
        // A struct whose fields all have defaults (a material, render settings).
        v(ValueKind::Struct {
            name: None,
            body: Body::Tuple(vec![]),
        }),
        // An optional value.
        v(ValueKind::Ident("None".into())),
    ]
}

fn inside(inner: Span, outer: Span) -> bool {
    outer.start <= inner.start && inner.end <= outer.end
}

/// A patched tree and the range patched, after which the first error is no longer `d`.
fn patch(
    root: &Value,
    d: &Diagnostic,
    attempts: &mut usize,
    budget: usize,
) -> Option<(Value, Span)> {
    let path = path_to(root, d.span);
    // Where the ancestors' own errors (a missing field) would be reported: a patch that makes
    // one of those appear has caused it, so it is not kept.
    let heads: Vec<Span> = (0..=path.len())
        .map(|n| at(root, &path[..n]).head_span())
        .collect();
    let mut try_edit = |edited: Option<Value>, span: Span| -> Option<(Value, Span)> {
        let edited = edited?;
        if *attempts >= budget {
            return None;
        }
        *attempts += 1;
        let kept = match de::from_value::<Scene>(&edited) {
            Ok(_) => true,
            Err(e) => !inside(e.span, span) && !heads.contains(&e.span) && e != *d,
        };
        kept.then_some((edited, span))
    };
    for depth in (1..=path.len()).rev() {
        let target = &path[..depth];
        let value = at(root, target);
        // An unknown or repeated field: drop that field.
        if let ValueKind::Struct {
            body: Body::Named(fields),
            ..
        } = &value.kind
            && let Some(i) = fields.iter().position(|(k, _)| inside(d.span, k.span))
        {
            let mut field_path = target.to_vec();
            field_path.push(Step::Field(i));
            let span = fields[i].0.span.join(fields[i].1.span);
            if let Some(found) = try_edit(edit(root, &field_path, None), span) {
                return Some(found);
            }
        }
        // A map key (a repeated name): drop the entry.
        if let Some(Step::Key(i)) = target.last() {
            let parent = at(root, &target[..depth - 1]);
            if let ValueKind::Map(entries) = &parent.kind {
                let span = entries[*i].0.span.join(entries[*i].1.span);
                if let Some(found) = try_edit(edit(root, target, None), span) {
                    return Some(found);
                }
            }
            continue;
        }
        for p in placeholders(value.span) {
            if let Some(found) = try_edit(edit(root, target, Some(p)), value.span) {
                return Some(found);
            }
        }
        if let Some(found) = try_edit(edit(root, target, None), value.span) {
            return Some(found);
        }
    }
    None
}
