//! The `&mut` module builder: the functions generated so far in emission order, the helper
//! functions waiting for the function that calls them, and the names they take (naga's
//! `Namer` plays this role in naga's backends).

use std::collections::{BTreeSet, HashMap};

use sdfc_ir::node::N;

use crate::ast::Function;

/// The kinds of helper function, each named `sdf_KINDn`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Helper {
    /// Part of a large union (numbered by every helper emitted before it).
    Part,
    /// A union with bounded children (numbered among these).
    Bounds,
    /// A repeated child evaluated in several cells (numbered among these).
    Cell,
    /// The sample of a baked grid's union: its nearest instance's material (numbered among
    /// these).
    Grid,
}

impl Helper {
    fn prefix(self) -> &'static str {
        match self {
            Helper::Part => "sdf_part",
            Helper::Bounds => "sdf_bounds",
            Helper::Cell => "sdf_cell",
            Helper::Grid => "sample_grid",
        }
    }
}

/// Helpers computed once per node and enclosing definition.
type Key = (Helper, N, Option<usize>);

/// The functions of the generated module and their names.
#[derive(Default)]
pub struct Module {
    functions: Vec<Function>,
    /// Helpers emitted before the next function [`Module::push`] adds, which calls them.
    pending: Vec<Function>,
    helpers: usize,
    /// Parts named but not yet added: their children are still being generated, and a part
    /// among them must not take the same number.
    open_parts: usize,
    taken: BTreeSet<String>,
    memo: HashMap<Key, String>,
    counts: HashMap<Helper, usize>,
}

impl Module {
    /// A module whose functions may not take `reserved` (the definitions' names).
    pub fn new(reserved: &[String]) -> Self {
        let mut taken: BTreeSet<String> = reserved.iter().cloned().collect();
        taken.insert("sdf_scene".into());
        Module {
            taken,
            ..Module::default()
        }
    }

    /// Adds `f` after the helpers generated for it.
    pub fn push(&mut self, f: Function) {
        self.functions.append(&mut self.pending);
        self.functions.push(f);
    }

    /// The helpers waiting for the next pushed function, taken out to be pushed later.
    pub fn take_pending(&mut self) -> Vec<Function> {
        std::mem::take(&mut self.pending)
    }

    /// The functions, in emission order.
    pub fn finish(mut self) -> Vec<Function> {
        self.functions.append(&mut self.pending);
        self.functions
    }

    /// Names the next helper of `kind` (its number, then a suffix where a definition's name
    /// already has it) and returns the name and the number. A part is named before its
    /// children are generated, so it counts every helper added or named before it; the
    /// others are named once their body is done.
    pub fn name_helper(&mut self, kind: Helper) -> (String, usize) {
        let n = match kind {
            Helper::Part => self.helpers + self.open_parts,
            _ => self.counts.get(&kind).copied().unwrap_or(0),
        };
        if kind == Helper::Part {
            self.open_parts += 1;
        }
        let base = format!("{}{n}", kind.prefix());
        let mut name = base.clone();
        let mut k = 0;
        while self.taken.contains(&name) {
            k += 1;
            name = format!("{base}_{k}");
        }
        self.taken.insert(name.clone());
        (name, n)
    }

    /// Adds helper `f`, computed for `key`, to go before the next pushed function.
    pub fn add_helper(&mut self, kind: Helper, key: Option<(N, Option<usize>)>, f: Function) {
        if kind == Helper::Part {
            self.open_parts -= 1;
        }
        if let Some((n, def)) = key {
            self.memo.insert((kind, n, def), f.name.clone());
        }
        *self.counts.entry(kind).or_default() += 1;
        self.helpers += 1;
        self.pending.push(f);
    }

    /// The helper of `kind` already generated for node `n` inside definition `def`.
    pub fn helper_for(&self, kind: Helper, n: N, def: Option<usize>) -> Option<String> {
        self.memo.get(&(kind, n, def)).cloned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ast::Ty;

    fn helper(name: &str) -> Function {
        Function {
            doc: vec![],
            name: name.into(),
            params: vec![],
            ret: Ty::F32,
            body: vec![],
        }
    }

    /// Names and adds a helper of `kind`, with `inside` generated between the two.
    fn add(m: &mut Module, kind: Helper, inside: impl FnOnce(&mut Module)) -> String {
        let (name, _) = m.name_helper(kind);
        inside(m);
        m.add_helper(kind, None, helper(&name));
        name
    }

    #[test]
    fn helpers_are_numbered_per_kind_and_never_share_a_name() {
        let mut m = Module::new(&["sdf_part1".to_string()]);
        let mut names = vec![add(&mut m, Helper::Cell, |_| {})];
        names.push(add(&mut m, Helper::Part, |m| {
            names_inside(m);
        }));
        names.push(add(&mut m, Helper::Bounds, |_| {}));
        names.push(add(&mut m, Helper::Part, |_| {}));
        let functions: Vec<String> = m.finish().into_iter().map(|f| f.name).collect();
        assert_eq!(
            functions,
            [
                "sdf_cell0",
                "sdf_cell1",
                "sdf_part2",
                "sdf_part1_1",
                "sdf_bounds0",
                "sdf_part5"
            ]
        );
        assert_eq!(
            names,
            ["sdf_cell0", "sdf_part1_1", "sdf_bounds0", "sdf_part5"]
        );
    }

    /// A nested part (named while its enclosing part is open) and a cell inside it.
    fn names_inside(m: &mut Module) {
        add(m, Helper::Part, |m| {
            add(m, Helper::Cell, |_| {});
        });
    }
}
