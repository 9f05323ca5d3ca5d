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
}

impl Helper {
    fn prefix(self) -> &'static str {
        match self {
            Helper::Part => "sdf_part",
            Helper::Bounds => "sdf_bounds",
            Helper::Cell => "sdf_cell",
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

    /// The functions, in emission order.
    pub fn finish(mut self) -> Vec<Function> {
        self.functions.append(&mut self.pending);
        self.functions
    }

    /// The name the next helper of `kind` takes (its number, then a suffix where a
    /// definition's name already has it), and the number.
    pub fn helper_name(&self, kind: Helper) -> (String, usize) {
        let n = match kind {
            Helper::Part => self.helpers,
            _ => self.counts.get(&kind).copied().unwrap_or(0),
        };
        let base = format!("{}{n}", kind.prefix());
        let mut name = base.clone();
        let mut k = 0;
        while self.taken.contains(&name) {
            k += 1;
            name = format!("{base}_{k}");
        }
        (name, n)
    }

    /// Adds helper `f`, computed for `key`, to go before the next pushed function.
    pub fn add_helper(&mut self, kind: Helper, key: Option<(N, Option<usize>)>, f: Function) {
        self.taken.insert(f.name.clone());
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
