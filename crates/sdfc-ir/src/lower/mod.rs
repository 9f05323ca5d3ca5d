//! Lowering: a checked scene becomes the IR, with every pass applied as nodes are built and
//! the Lipschitz corrections inserted where warps need them. The scene's own rules were all
//! judged by [`sdfc_scene::check`]; the only errors left here are the rules that need the
//! lowered field's bounds (a repeated shape fits its cell, a warp has a bounded shape to work
//! on, the presets can frame the scene).

mod affine;
mod camera;
mod clip;
mod edges;
mod finish;
mod floor;
mod grids;
mod lights;
mod material;
mod node;
mod plane;
mod polar;
mod repeat;
mod rotation;
mod warp;

use std::collections::HashMap;

use sdfc_scene::{self as scene, Checked, Diagnostic, ErrorKind, Span, Tree};

use crate::bounds::Aabb;
use crate::expr::{E, ExprPool, V3};
use crate::node::{Graph, N, Node};
use crate::passes;
use crate::program::*;

pub use camera::focus_bound;
pub use lights::DEFAULT_LIGHT;

/// How to lower.
#[derive(Debug, Clone, Copy)]
pub struct Options {
    /// Fold constants and apply the simplifying passes (off only to test that they are exact).
    pub optimize: bool,
    /// The accelerations to build in.
    pub accel: Accel,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            optimize: true,
            accel: Accel::default(),
        }
    }
}

/// Lowers a checked scene; `source` is its text, for line numbers in comments.
pub fn lower(
    scene: &Checked,
    path: &str,
    source: &str,
    name: &str,
    options: Options,
) -> Result<Program, Diagnostic> {
    let mut l = Lowerer {
        scene,
        pool: ExprPool::new(options.optimize),
        graph: Graph::default(),
        optimize: options.optimize,
        defs: vec![],
        def_index: HashMap::new(),
        materials: vec![],
        origins: HashMap::new(),
        line_starts: source.match_indices('\n').map(|(i, _)| i).collect(),
    };
    l.materials()?;
    for (name, tree) in &scene.defs.0 {
        l.def(&name.value, tree)?;
    }
    let root = l.tree(&scene.root)?;
    let mut program = l.program(root, path, name, options.accel)?;
    if options.accel.bounds {
        passes::bvh::apply(&mut program);
    }
    if options.accel.clip {
        clip::apply(&mut program);
    }
    if options.accel.grid {
        grids::apply(&mut program);
    }
    if options.accel.shadow_exit {
        floor::apply(&mut program);
    }
    Ok(program)
}

/// The state of one lowering: the graph and pool being built, and what is known so far.
struct Lowerer<'a> {
    scene: &'a Checked,
    pool: ExprPool,
    graph: Graph,
    optimize: bool,
    defs: Vec<Definition>,
    def_index: HashMap<String, usize>,
    materials: Vec<Material>,
    origins: HashMap<N, Origin>,
    line_starts: Vec<usize>,
}

fn value_error(span: Span, msg: String) -> Diagnostic {
    Diagnostic::new(ErrorKind::Value, span, msg)
}

impl Lowerer<'_> {
    fn line(&self, span: Span) -> usize {
        self.line_starts.partition_point(|&i| i < span.start) + 1
    }

    fn build(&mut self, node: Node) -> N {
        if self.optimize {
            passes::build(&mut self.pool, &mut self.graph, node)
        } else {
            self.graph.intern(node)
        }
    }

    fn expr(&mut self, e: &scene::expr::Expr) -> E {
        use scene::expr::ExprKind;
        match &e.kind {
            ExprKind::Num(v) => self.pool.c(*v as f32),
            ExprKind::Time => self.pool.time(),
            ExprKind::Neg(a) => {
                let a = self.expr(a);
                self.pool.neg(a)
            }
            ExprKind::Bin(op, a, b) => {
                let (a, b) = (self.expr(a), self.expr(b));
                self.pool.bin(*op, a, b)
            }
            ExprKind::Call(f, args) => {
                let args = args.iter().map(|a| self.expr(a)).collect();
                self.pool.call(*f, args)
            }
            ExprKind::Point(i) => self.pool.point(*i),
        }
    }

    fn scalar(&mut self, s: &scene::Scalar) -> E {
        self.expr(&s.expr)
    }

    fn vector(&mut self, v: &scene::Vector) -> V3 {
        [0, 1, 2].map(|i| self.scalar(&v.components[i]))
    }

    /// The value of a scalar the checker held fixed (it uses no `time`), so its value at
    /// time 0 is its value.
    fn fixed(s: &scene::Scalar) -> f32 {
        s.expr.eval(0.0)
    }

    /// The value of a vector the checker held fixed.
    fn fixed3(v: &scene::Vector) -> [f32; 3] {
        v.components.each_ref().map(Self::fixed)
    }

    /// Definition `name`'s number, lowering it first if it is not yet.
    fn def(&mut self, name: &str, tree: &Tree) -> Result<usize, Diagnostic> {
        if let Some(&i) = self.def_index.get(name) {
            return Ok(i);
        }
        let body = self.tree(tree)?;
        let index = self.defs.len();
        let node = self.graph.intern(Node::Def {
            def: index as u32,
            child: body,
        });
        self.origins.insert(
            node,
            Origin {
                kind: "definition",
                line: self.line(tree.span),
            },
        );
        self.defs.push(Definition {
            name: name.to_string(),
            node,
        });
        self.def_index.insert(name.to_string(), index);
        Ok(index)
    }

    fn tree(&mut self, tree: &Tree) -> Result<N, Diagnostic> {
        let n = self.node(tree)?;
        let origin = Origin {
            kind: tree.value.kind_name(),
            line: self.line(tree.span),
        };
        self.origins.entry(n).or_insert(origin);
        Ok(n)
    }

    fn children(&mut self, c: &[Tree]) -> Result<Vec<N>, Diagnostic> {
        c.iter().map(|t| self.tree(t)).collect()
    }

    fn program(
        mut self,
        root: N,
        path: &str,
        name: &str,
        accel: Accel,
    ) -> Result<Program, Diagnostic> {
        let s = self.scene;
        let lights = self.lights();
        let cameras = self.cameras(root)?;
        let background = match &s.background {
            scene::Background::Sky => Background::Sky,
            scene::Background::Color(c) => Background::Color(Self::fixed3(c)),
            scene::Background::Gradient { top, bottom } => Background::Gradient {
                top: Self::fixed3(top),
                bottom: Self::fixed3(bottom),
            },
        };
        let settings = Settings {
            max_steps: s.render.max_steps.value,
            epsilon: Self::fixed(&s.render.epsilon),
            max_distance: Self::fixed(&s.render.max_distance),
            finish: Self::finish(&s.render, &self.materials),
        };
        Ok(Program {
            name: name.to_string(),
            source_path: path.to_string(),
            pool: self.pool,
            graph: self.graph,
            root,
            defs: self.defs,
            materials: self.materials,
            lights,
            cameras,
            screenshot_camera: s.screenshot_camera()?,
            background,
            settings,
            origins: self.origins,
            accel,
            clip: Aabb::infinite(),
            planes: vec![],
            grids: vec![],
            floor: None,
        })
    }
}
