//! Definitions: every `Ref` resolves, and no definition reaches itself.

use std::collections::HashMap;

use super::{Checker, names};
use crate::error::{Diagnostic, ErrorKind};
use crate::schema::{Node, Scene, Tree};
use crate::span::Spanned;
use crate::suggest::did_you_mean;

/// The definition `name` names, or the diagnostic for a name that is not one.
pub(super) fn definition<'a>(
    scene: &'a Scene,
    name: &Spanned<String>,
) -> Result<&'a Tree, Diagnostic> {
    scene.defs.get(&name.value).ok_or_else(|| {
        let names = names::known(&scene.defs);
        let d = Diagnostic::new(
            ErrorKind::Reference,
            name.span,
            format!("no definition named `{}`", name.value),
        )
        .with_label("not a key of `defs`");
        match did_you_mean(&name.value, &names) {
            Some(s) => d.with_help(format!("did you mean `{s}`?")),
            None if names.is_empty() => d.with_help("add it under `defs: { \"name\": ... }`"),
            None => d.with_help(format!(
                "the definitions are {}",
                names
                    .iter()
                    .map(|n| format!("`{n}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        }
    })
}

impl Checker<'_> {
    /// Every `Ref` resolves, and no definition reaches itself.
    pub(super) fn references(&mut self) {
        let mut refs_of: HashMap<&str, Vec<&Spanned<String>>> = HashMap::new();
        for (name, node) in &self.scene.defs.0 {
            let mut refs = vec![];
            collect_refs(node, &mut refs);
            // A name defined twice is reported as such; its first definition is the one used.
            refs_of.entry(name.value.as_str()).or_insert(refs);
        }
        let mut root_refs = vec![];
        collect_refs(&self.scene.root, &mut root_refs);
        for r in refs_of
            .values()
            .flatten()
            .chain(root_refs.iter())
            .copied()
            .collect::<Vec<_>>()
        {
            if let Err(d) = definition(self.scene, r) {
                self.push(d);
            }
        }
        // Depth-first search for a cycle, reporting each cycle once at the reference that closes it.
        let mut state: HashMap<&str, u8> = HashMap::new();
        for (name, _) in &self.scene.defs.0 {
            let mut path = vec![];
            self.visit(name.value.as_str(), &refs_of, &mut state, &mut path);
        }
    }

    fn visit<'s>(
        &mut self,
        name: &'s str,
        refs_of: &HashMap<&'s str, Vec<&'s Spanned<String>>>,
        state: &mut HashMap<&'s str, u8>,
        path: &mut Vec<&'s str>,
    ) {
        if state.contains_key(name) {
            return;
        }
        state.insert(name, 1);
        path.push(name);
        for r in refs_of.get(name).map(Vec::as_slice).unwrap_or(&[]) {
            let r_name = r.value.as_str();
            if state.get(r_name) == Some(&1) {
                let start = path.iter().position(|&p| p == r_name).unwrap_or(0);
                let mut cycle: Vec<&str> = path[start..].to_vec();
                cycle.push(r_name);
                self.push(
                    Diagnostic::new(
                        ErrorKind::Reference,
                        r.span,
                        format!("definition `{r_name}` refers to itself"),
                    )
                    .with_label(format!("the cycle is {}", cycle.join(" → ")))
                    .with_help("a shape cannot contain itself; use `Repeat` for repetition"),
                );
            } else if refs_of.contains_key(r_name) {
                self.visit(r_name, refs_of, state, path);
            }
        }
        path.pop();
        state.insert(name, 2);
    }
}

fn collect_refs<'a>(n: &'a Tree, out: &mut Vec<&'a Spanned<String>>) {
    if let Node::Ref(r) = &n.value {
        out.push(r);
    }
    for c in n.children() {
        collect_refs(c, out);
    }
}
