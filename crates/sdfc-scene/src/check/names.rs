//! The names of definitions, materials and cameras: usable, and each given once.

use super::Checker;
use crate::error::{Diagnostic, ErrorKind};
use crate::schema::Named;

/// Whether `name` may name a definition, material or camera.
fn usable(name: &str) -> bool {
    !name.is_empty()
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
}

/// The names a reference may be suggested, or listed: each usable name once, in file order
/// (a bad or repeated one is reported where it is written).
pub(super) fn known<T>(map: &Named<T>) -> Vec<&str> {
    let mut out: Vec<&str> = vec![];
    for name in map.names() {
        if usable(name) && !out.contains(&name) {
            out.push(name);
        }
    }
    out
}

impl Checker<'_> {
    pub(super) fn names(&mut self) {
        let scene = self.scene;
        self.named(&scene.defs);
        self.named(&scene.materials);
        self.named(&scene.cameras);
    }

    fn named<T>(&mut self, map: &Named<T>) {
        for (i, (key, _)) in map.0.iter().enumerate() {
            if map.0[..i].iter().any(|(k, _)| k.value == key.value) {
                self.push(
                    Diagnostic::new(
                        ErrorKind::Reference,
                        key.span,
                        format!("`{}` is defined twice", key.value),
                    )
                    .with_label("second definition")
                    .with_help("rename one of them"),
                );
            } else if !usable(&key.value) {
                self.push(
                    Diagnostic::new(
                        ErrorKind::Reference,
                        key.span,
                        format!("`{}` is not a usable name", key.value),
                    )
                    .with_label("names use letters, digits, `_` and `-`"),
                );
            }
        }
    }
}
