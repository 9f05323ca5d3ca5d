//! The compiled scene: the folded node DAG plus everything the renderer needs.

use crate::expr::ExprPool;
use crate::node::{Graph, N};

mod accel;
pub use accel::{Accel, AccelError, DEFAULT_CONE, DEFAULT_RELAX};

/// A scene lowered to IR, folded and Lipschitz-corrected.
#[derive(Debug, Clone)]
pub struct Program {
    /// The scene's display name.
    pub name: String,
    /// The file it came from, for comments in generated code.
    pub source_path: String,
    /// Every scalar expression.
    pub pool: ExprPool,
    /// Every SDF node.
    pub graph: Graph,
    /// The rendered shape.
    pub root: N,
    /// Named definitions, in file order; each is a `Node::Def` in the graph.
    pub defs: Vec<Definition>,
    /// Materials; index 0 is the default material.
    pub materials: Vec<Material>,
    /// The lights.
    pub lights: Vec<Light>,
    /// Named cameras, the presets first.
    pub cameras: Vec<(String, Camera)>,
    /// Index into `cameras` of the screenshot camera.
    pub screenshot_camera: usize,
    /// What rays that miss see.
    pub background: Background,
    /// March settings.
    pub settings: Settings,
    /// Where each node came from, for comments: the RON construct and its line.
    pub origins: std::collections::HashMap<N, Origin>,
    /// The accelerations the shaders and the CPU renderer apply.
    pub accel: Accel,
    /// The bound of the whole scene over all times (infinite sides unclipped): rays and shadow
    /// rays march only inside it when `accel.clip` is on.
    pub clip: crate::bounds::Aabb,
    /// The planes `dot(p, n) = d` among the root union's children, which rays meet
    /// analytically when `accel.clip` is on; `clip` then bounds the other children only.
    pub planes: Vec<([f32; 3], f32)>,
    /// The baked grids that large unions of instances are evaluated through when
    /// `accel.grid` is on, each with the union node it stands for.
    pub grids: Vec<(N, crate::grid::Grid)>,
    /// The box the field, its root `planes` aside, never comes nearer than (empty where
    /// nothing else is left): outside it the field is at least the box's excess
    /// ([`crate::bounds::Floors`]). Soft shadow rays stop once no later sample can darken
    /// them; `None` where some part of the field may come nearer, or `accel.shadow_exit`
    /// is off.
    pub floor: Option<crate::bounds::Aabb>,
}

impl Program {
    /// The baked grid union `n` is evaluated through, if it has one.
    pub fn grid(&self, n: N) -> Option<&crate::grid::Grid> {
        self.grids.iter().find(|(m, _)| *m == n).map(|(_, g)| g)
    }

    /// The box `scene_span` clips rays to: `None` when nothing but planes is left to march,
    /// everything (±1e18) when clipping is off.
    pub fn span_box(&self) -> Option<([f32; 3], [f32; 3])> {
        if !self.accel.clip {
            Some(([-1e18; 3], [1e18; 3]))
        } else if self.clip_is_empty() {
            None
        } else {
            Some(self.clip_box())
        }
    }

    /// Whether nothing but planes is left to march (the clip box is empty).
    pub fn clip_is_empty(&self) -> bool {
        (0..3).any(|i| self.clip.lo[i] > self.clip.hi[i])
    }

    /// The box rays are clipped to: the scene's bound grown by a margin for rounding, with
    /// infinite sides at ±1e18 (far beyond any march, and finite for every shader compiler).
    pub fn clip_box(&self) -> ([f32; 3], [f32; 3]) {
        self.shader_box(&self.clip)
    }

    /// `b` grown by a margin for rounding, with infinite sides at ±1e18 (far beyond any
    /// march, and finite for every shader compiler).
    fn shader_box(&self, b: &crate::bounds::Aabb) -> ([f32; 3], [f32; 3]) {
        let size = (0..3)
            .map(|i| b.hi[i] - b.lo[i])
            .filter(|v| v.is_finite())
            .fold(0.0f32, f32::max);
        let margin = 2.0 * self.settings.epsilon + 1e-4 * size;
        let side = |v: f32, grow: f32| {
            if v.is_finite() {
                v + grow
            } else {
                1e18f32.copysign(v)
            }
        };
        (
            b.lo.map(|v| side(v, -margin)),
            b.hi.map(|v| side(v, margin)),
        )
    }

    /// The floor box as the shaders take it (grown and capped like the clip box); `None`
    /// where there is no floor or it is infinite on every side (it could never stop a ray),
    /// `Some(None)` where nothing but planes is left.
    pub fn floor_box(&self) -> Option<Option<([f32; 3], [f32; 3])>> {
        let f = self.floor?;
        if f == crate::bounds::Aabb::empty() {
            return Some(None);
        }
        if f.lo.iter().chain(f.hi.iter()).all(|v| v.is_infinite()) {
            return None;
        }
        Some(Some(self.shader_box(&f)))
    }
}

/// Shadow rays that fall below this much light are fully dark (under half a colour step).
pub const SHADOW_DARK: f32 = 0.002;

/// Where an IR node was written in the scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct Origin {
    /// The RON variant, e.g. `Translate`.
    pub kind: &'static str,
    /// 1-based line.
    pub line: usize,
}

/// A named definition.
#[derive(Debug, Clone, PartialEq)]
pub struct Definition {
    /// Its name in the scene file.
    pub name: String,
    /// Its `Node::Def` node.
    pub node: N,
}

/// A constant material.
#[derive(Debug, Clone, PartialEq)]
pub struct Material {
    /// Its name (`default` for index 0).
    pub name: String,
    /// Albedo.
    pub color: [f32; 3],
    /// Ambient coefficient.
    pub ambient: f32,
    /// Diffuse coefficient.
    pub diffuse: f32,
    /// Specular coefficient.
    pub specular: f32,
    /// Specular exponent.
    pub shininess: f32,
    /// The mirror image's share of the colour (one bounce), 0..1.
    pub reflectance: f32,
    /// A procedural albedo, replacing `color`.
    pub texture: Option<Texture>,
}

/// A procedural texture.
#[derive(Debug, Clone, PartialEq)]
pub enum Texture {
    /// Bands of colour by the distance to a definition.
    DistanceBands {
        /// The definition's index in `Program::defs`.
        def: usize,
        /// Colour at the start of a band.
        from: [f32; 3],
        /// Colour at the end of a band.
        to: [f32; 3],
        /// Band width.
        period: f32,
        /// Line spacing.
        every: f32,
        /// Line width.
        width: f32,
        /// Line colour.
        line: [f32; 3],
    },
    /// A 3D checkerboard.
    Checker {
        /// Cell edge.
        size: f32,
        /// The second colour.
        other: [f32; 3],
    },
}

/// A constant light.
#[derive(Debug, Clone, PartialEq)]
pub struct Light {
    /// Its shape.
    pub kind: LightKind,
    /// Colour times intensity.
    pub color: [f32; 3],
    /// How it is blocked.
    pub shadow: Shadow,
}

/// Where light comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum LightKind {
    /// A point.
    Point {
        /// Its position.
        position: [f32; 3],
    },
    /// A cone from a point.
    Spot {
        /// Its position.
        position: [f32; 3],
        /// Unit direction it shines in.
        direction: [f32; 3],
        /// Cosine of the cone's half-angle.
        cos_outer: f32,
        /// Cosine where the soft edge ends inside the cone.
        cos_inner: f32,
    },
    /// Parallel light.
    Directional {
        /// Unit direction the light travels in.
        direction: [f32; 3],
    },
    /// Light from the sky above, a hemisphere: no direction, no shadow ray.
    Sky,
}

/// Shadow mode of a light.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shadow {
    /// Unshadowed.
    None,
    /// Lit or not.
    Hard,
    /// Penumbra of sharpness `k`.
    Soft {
        /// Sharpness.
        k: f32,
        /// The 2018 variant.
        improved: bool,
    },
}

/// A camera: look-at with world up +Y and a vertical field of view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// The eye.
    pub position: [f32; 3],
    /// The point looked at.
    pub target: [f32; 3],
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Camera {
    /// Whether every number is finite, so the printers can write it.
    pub fn is_finite(&self) -> bool {
        self.position
            .iter()
            .chain(&self.target)
            .chain([&self.fov_y])
            .all(|v| v.is_finite())
    }
}

/// The background.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Background {
    /// Procedural cloudy sky.
    Sky,
    /// Flat colour.
    Color([f32; 3]),
    /// Vertical gradient.
    Gradient {
        /// Looking up.
        top: [f32; 3],
        /// Looking down.
        bottom: [f32; 3],
    },
}

/// Ray-march settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Step limit.
    pub max_steps: u32,
    /// Hit threshold.
    pub epsilon: f32,
    /// Far limit.
    pub max_distance: f32,
    /// Fog, tone and the other finishing settings (issue 17).
    pub finish: crate::finish::Finish,
}

impl Program {
    /// The camera called `name`.
    pub fn camera(&self, name: &str) -> Option<Camera> {
        self.cameras
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, c)| *c)
    }

    /// Whether anything in the field depends on time.
    pub fn uses_time(&self) -> bool {
        let mut seen = std::collections::HashSet::new();
        let mut stack = vec![self.root];
        let mut exprs = vec![];
        while let Some(n) = stack.pop() {
            if !seen.insert(n) {
                continue;
            }
            let node = self.graph.node(n);
            crate::visit::exprs_of(node, &mut exprs);
            stack.extend(node.children());
        }
        exprs.iter().any(|&e| self.pool.uses_time(e))
    }
}

impl Program {
    /// How many expressions the program has.
    pub fn pool_len(&self) -> usize {
        self.pool.len()
    }
}

/// Constants of the march, shading and step view derived from the settings; the shaders and
/// the CPU renderer both read them from here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarchConstants {
    /// Offset of the normal's central differences.
    pub normal_epsilon: f32,
    /// Shadow rays start this far off the surface, along the normal.
    pub shadow_bias: f32,
    /// Shadow rays skip this much before testing.
    pub shadow_start: f32,
    /// Most steps a shadow ray takes.
    pub shadow_steps: u32,
    /// The step count shown as white in the step view.
    pub step_view_scale: f32,
}

impl Program {
    /// The derived march constants.
    pub fn march_constants(&self) -> MarchConstants {
        let e = self.settings.epsilon;
        MarchConstants {
            normal_epsilon: e,
            shadow_bias: 2.0 * e,
            shadow_start: 10.0 * e,
            shadow_steps: 256,
            step_view_scale: self.settings.max_steps.min(256) as f32,
        }
    }
}
