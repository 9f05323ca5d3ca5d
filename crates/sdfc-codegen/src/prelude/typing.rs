//! What naga knows about the prelude and the translator needs but cannot read off the text:
//! the types of `let`, `var` and `const` declarations, which unsuffixed integer literals are
//! floats, and which `select`s choose per component.

use std::collections::{HashMap, HashSet, VecDeque};

use naga::valid::{Capabilities, ModuleInfo, ValidationFlags, Validator};
use naga::{Expression, Literal, TypeInner};

use super::glsl_names;

/// A parsed and validated WGSL module.
pub struct Typed {
    module: naga::Module,
    info: ModuleInfo,
}

/// naga's verdict on a module: what is wrong, and the byte offset it points at.
pub struct Rejected {
    /// naga's message.
    pub message: String,
    /// Where, in the module's source.
    pub at: Option<usize>,
}

/// The declarations of one function, each name's types in source order.
#[derive(Default)]
pub struct FunctionTypes {
    lets: HashMap<String, VecDeque<String>>,
    vars: HashMap<String, VecDeque<String>>,
}

impl FunctionTypes {
    /// The GLSL type of the next `let name` in source order.
    pub fn next_let(&mut self, name: &str) -> Option<String> {
        self.lets.get_mut(name)?.pop_front()
    }

    /// The GLSL type of the next `var name` in source order.
    pub fn next_var(&mut self, name: &str) -> Option<String> {
        self.vars.get_mut(name)?.pop_front()
    }
}

impl Typed {
    /// Parses and validates `source`.
    pub fn new(source: &str) -> Result<Typed, Rejected> {
        let module = naga::front::wgsl::parse_str(source).map_err(|e| Rejected {
            message: e.message().to_string(),
            at: e.labels().find_map(|(s, _)| s.to_range()).map(|r| r.start),
        })?;
        let info = Validator::new(ValidationFlags::all(), Capabilities::all())
            .validate(&module)
            .map_err(|e| Rejected {
                message: e.as_inner().to_string(),
                at: e.spans().find_map(|(s, _)| s.to_range()).map(|r| r.start),
            })?;
        Ok(Typed { module, info })
    }

    /// The declarations of the function `name`, or `None` if there is none.
    pub fn function(&self, name: &str) -> Option<Result<FunctionTypes, String>> {
        let (handle, f) = self
            .module
            .functions
            .iter()
            .find(|(_, f)| f.name.as_deref() == Some(name))?;
        let info = &self.info[handle];
        let types = &self.module.types;
        let run = || -> Result<FunctionTypes, String> {
            let mut out = FunctionTypes::default();
            for (&e, name) in &f.named_expressions {
                let ty = glsl_names::resolved(info[e].ty.inner_with(types), types)?;
                out.lets.entry(name.clone()).or_default().push_back(ty);
            }
            for (_, v) in f.local_variables.iter() {
                if let Some(name) = &v.name {
                    let ty = glsl_names::resolved(&types[v.ty].inner, types)?;
                    out.vars.entry(name.clone()).or_default().push_back(ty);
                }
            }
            Ok(out)
        };
        Some(run())
    }

    /// The GLSL type of the module-scope constant `name`.
    pub fn constant(&self, name: &str) -> Option<Result<String, String>> {
        let (_, c) = self
            .module
            .constants
            .iter()
            .find(|(_, c)| c.name.as_deref() == Some(name))?;
        Some(glsl_names::resolved(
            &self.module.types[c.ty].inner,
            &self.module.types,
        ))
    }

    /// The GLSL type of the module-scope variable `name`, if naga typed one.
    pub fn global(&self, name: &str) -> Option<String> {
        let (_, g) = self
            .module
            .global_variables
            .iter()
            .find(|(_, g)| g.name.as_deref() == Some(name))?;
        glsl_names::resolved(&self.module.types[g.ty].inner, &self.module.types).ok()
    }

    /// The source offsets at which a float literal starts: naga gave these a float type, so
    /// an unsuffixed integer among them must be printed as a float, since GLSL ES converts no
    /// int to float.
    pub fn float_literals(&self) -> HashSet<usize> {
        let mut out = HashSet::new();
        let mut add = |arena: &naga::Arena<Expression>| {
            for (h, e) in arena.iter() {
                if let Expression::Literal(Literal::F32(_) | Literal::F64(_)) = e
                    && let Some(r) = arena.get_span(h).to_range()
                {
                    out.insert(r.start);
                }
            }
        };
        add(&self.module.global_expressions);
        for (_, f) in self.module.functions.iter() {
            add(&f.expressions);
        }
        out
    }

    /// The source offsets of the `select` calls whose condition is a vector: GLSL's `?:`
    /// takes only a scalar condition, so these become `mix`.
    pub fn vector_selects(&self) -> HashSet<usize> {
        let mut out = HashSet::new();
        for (fh, f) in self.module.functions.iter() {
            for (h, e) in f.expressions.iter() {
                if let Expression::Select { condition, .. } = *e {
                    let vector = matches!(
                        self.info[fh][condition].ty.inner_with(&self.module.types),
                        TypeInner::Vector { .. }
                    );
                    if let Some(r) = f.expressions.get_span(h).to_range().filter(|_| vector) {
                        out.insert(r.start);
                    }
                }
            }
        }
        out
    }
}
