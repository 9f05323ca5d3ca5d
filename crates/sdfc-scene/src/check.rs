//! Semantic checks on a parsed scene: names resolve, nothing refers to itself, and every
//! constant number is in its allowed range. Each problem becomes a located diagnostic.

use std::collections::HashMap;

use crate::error::{Diagnostic, ErrorKind};
use crate::schema::{
    Background, Light, Node, Render, Scalar, Scene, Shadow, Texture, Tree, Vector,
};
use crate::span::Span;
use crate::suggest::did_you_mean;

/// The largest magnitude a number may have: lengths of vectors square their components, and
/// beyond about 1.8e19 that overflows a 32-bit float.
const MAX_MAGNITUDE: f32 = 1e18;

/// The camera presets every scene has.
pub const CAMERA_PRESETS: [&str; 3] = ["front", "top", "angled"];

/// Most copies a `RepeatLimited` may make in all.
pub const MAX_REPEAT_COPIES: u64 = 1_000_000;

/// Most march steps a scene may ask for.
pub const MAX_STEPS: u32 = 100_000;

/// Every problem in `scene`, in the order found.
pub fn check(scene: &Scene) -> Vec<Diagnostic> {
    let mut c = Checker {
        scene,
        out: vec![],
        in_light: false,
    };
    c.references();
    for (_, node) in &scene.defs.0 {
        c.node(node);
    }
    c.node(&scene.root);
    c.materials();
    c.material_cycles();
    c.lights();
    c.cameras();
    c.background(&scene.background);
    c.render(&scene.render);
    c.out
}

struct Checker<'a> {
    scene: &'a Scene,
    out: Vec<Diagnostic>,
    /// Whether a light is being checked (its colour's help names `intensity`).
    in_light: bool,
}

#[derive(Clone, Copy)]
enum Rule {
    Positive,
    NonNegative,
    /// Strictly between the bounds.
    Between(f32, f32),
    /// A colour channel: from 0 to 1, both included.
    Unit,
}

impl Checker<'_> {
    fn push(&mut self, d: Diagnostic) {
        self.out.push(d);
    }

    fn value_error(&mut self, span: Span, message: String, label: String) {
        self.push(Diagnostic::new(ErrorKind::Value, span, message).with_label(label));
    }

    fn scalar(&mut self, s: &Scalar, what: &str, rule: Option<Rule>) {
        if let Some(at) = s.expr.constant_division_by_zero() {
            self.push(
                Diagnostic::new(
                    ErrorKind::Expression,
                    at,
                    format!("division by zero in `{what}`"),
                )
                .with_label("this is always 0"),
            );
            return;
        }
        if let Some(d) = s.expr.domain_error() {
            self.push(d);
            return;
        }
        let Some(v) = s.as_constant() else { return };
        if !v.is_finite() {
            self.value_error(
                s.span,
                format!("`{what}` is not a finite number ({v})"),
                "evaluates to infinity or NaN".into(),
            );
            return;
        }
        if v.abs() > MAX_MAGNITUDE {
            self.value_error(
                s.span,
                format!("`{what}` is {v:e}, beyond the largest size sdfc renders (1e18)"),
                "32-bit float distances overflow when squared beyond this".into(),
            );
            return;
        }
        let Some(rule) = rule else { return };
        let (ok, expected) = match rule {
            Rule::Positive => (v > 0.0, "greater than 0".to_string()),
            Rule::NonNegative => (v >= 0.0, "0 or more".to_string()),
            Rule::Between(lo, hi) => (v > lo && v < hi, format!("between {lo} and {hi}")),
            Rule::Unit => ((0.0..=1.0).contains(&v), "from 0 to 1".to_string()),
        };
        if !ok {
            let mut d = Diagnostic::new(
                ErrorKind::Value,
                s.span,
                format!("`{what}` must be {expected}, found {v}"),
            )
            .with_label(format!("expected a value {expected}"));
            if matches!(rule, Rule::Unit) {
                d = d.with_help(if what.starts_with("color") && self.in_light {
                    "colour channels are 0..1; use the light's `intensity` to make it brighter"
                } else {
                    "colour channels are 0..1"
                });
            }
            self.push(d);
        }
    }

    fn vector(&mut self, v: &Vector, what: &str, rule: Option<Rule>) {
        let names = ["x", "y", "z"];
        // A splat shares one span: report it once.
        let splat = v.components.iter().all(|c| c.span == v.span);
        for (i, c) in v.components.iter().enumerate() {
            let label = if splat {
                what.to_string()
            } else {
                format!("{what}.{}", names[i])
            };
            let before = self.out.len();
            self.scalar(c, &label, rule);
            if splat && self.out.len() > before {
                return;
            }
        }
    }

    fn nonzero(&mut self, v: &Vector, what: &str) {
        self.vector(v, what, None);
        if let Some(c) = v.as_constant() {
            let len = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            if len.is_nan() || len <= 1e-6 || !len.is_finite() {
                self.value_error(
                    v.span,
                    format!("`{what}` must have a non-zero length"),
                    "a direction cannot be (0, 0, 0)".into(),
                );
            }
        }
    }

    fn children(&mut self, kind: &str, children: &[Tree], span_of: Span) {
        if children.is_empty() {
            self.push(
                Diagnostic::new(
                    ErrorKind::Value,
                    span_of,
                    format!("`{kind}` needs at least one child"),
                )
                .with_label("empty list")
                .with_help(format!("write `{kind}([a, b])`")),
            );
        }
    }

    fn node(&mut self, tree: &Tree) {
        use Rule::*;
        let node = &tree.value;
        match node {
            Node::Sphere { radius } => self.scalar(radius, "radius", Some(Positive)),
            Node::Cuboid { half_size } | Node::CheapBox { half_size } => self.vector(half_size, "half_size", Some(Positive)),
            Node::RoundBox { half_size, radius } => {
                self.vector(half_size, "half_size", Some(Positive));
                self.scalar(radius, "radius", Some(NonNegative));
                if let (Some(h), Some(r)) = (half_size.as_constant(), radius.as_constant()) {
                    let min = h[0].min(h[1]).min(h[2]);
                    if r > min {
                        self.value_error(radius.span, format!("`radius` {r} is larger than the smallest half-size {min}"), format!("expected at most {min}"));
                    }
                }
            }
            Node::Plane { normal, offset } => {
                self.nonzero(normal, "normal");
                self.scalar(offset, "offset", None);
            }
            Node::Torus { major, minor, .. } => {
                self.scalar(major, "major", Some(Positive));
                self.scalar(minor, "minor", Some(Positive));
            }
            Node::Cylinder { radius, half_height, .. } => {
                self.scalar(radius, "radius", Some(Positive));
                self.scalar(half_height, "half_height", Some(Positive));
            }
            Node::Capsule { radius, half_height, .. } => {
                self.scalar(radius, "radius", Some(Positive));
                self.scalar(half_height, "half_height", Some(NonNegative));
            }
            Node::Ellipsoid { radii } => self.vector(radii, "radii", Some(Positive)),
            Node::Translate { by, .. } => self.vector(by, "by", None),
            Node::Rotate { axis, degrees, euler, .. } => match (axis, degrees, euler) {
                (Some(a), Some(d), None) => {
                    self.nonzero(a, "axis");
                    self.scalar(d, "degrees", None);
                }
                (None, None, Some(e)) => self.vector(e, "euler", None),
                (None, Some(d), None) => self.push(
                    Diagnostic::new(ErrorKind::Schema, d.span, "`degrees` needs an `axis`")
                        .with_label("rotation about which axis?")
                        .with_help("write `Rotate(axis: (0, 1, 0), degrees: 45, child: ...)` or use `euler: (x, y, z)`"),
                ),
                (Some(a), None, None) => self.push(
                    Diagnostic::new(ErrorKind::Schema, a.span, "`axis` needs `degrees`")
                        .with_label("by how much?")
                        .with_help("write `Rotate(axis: (0, 1, 0), degrees: 45, child: ...)`"),
                ),
                (_, _, Some(e)) => self.push(
                    Diagnostic::new(ErrorKind::Schema, e.span, "give either `axis` and `degrees`, or `euler`, not both")
                        .with_label("second form of rotation"),
                ),
                // At the node's name, like serde's missing-field errors.
                (None, None, None) => self.push(
                    Diagnostic::new(ErrorKind::Schema, Span::new(tree.span.start, tree.span.start + "Rotate".len()), "`Rotate` needs `axis` and `degrees`, or `euler`")
                        .with_label("this needs a rotation")
                        .with_help("write `Rotate(axis: (0, 1, 0), degrees: 45, child: ...)`"),
                ),
            },
            Node::Scale { by, .. } => self.vector(by, "by", Some(Positive)),
            Node::Union(c) | Node::Intersection(c) | Node::Difference(c) => self.children(node.kind_name(), c, tree.span),
            Node::SmoothUnion { k, children } | Node::SmoothIntersection { k, children } | Node::SmoothDifference { k, children } => {
                self.scalar(k, "k", Some(NonNegative));
                self.children(node.kind_name(), children, tree.span);
            }
            Node::Round { radius, .. } => self.scalar(radius, "radius", Some(NonNegative)),
            Node::Onion { thickness, .. } => self.scalar(thickness, "thickness", Some(Positive)),
            Node::Repeat { period, .. } => {
                self.vector(period, "period", Some(NonNegative));
                if period.as_constant().is_some_and(|p| p.iter().all(|&x| x == 0.0)) {
                    self.value_error(period.span, "`period` repeats along no axis".into(), "at least one component must be greater than 0".into());
                }
            }
            Node::RepeatLimited { period, count, .. } => {
                self.vector(period, "period", Some(NonNegative));
                let total: u64 = count.value.iter().map(|&c| c as u64).product();
                if count.value.contains(&0) {
                    self.value_error(count.span, "`count` must be at least 1 on every axis".into(), "a count of 0 makes no copies".into());
                } else if total > MAX_REPEAT_COPIES {
                    self.push(
                        Diagnostic::new(ErrorKind::Limit, count.span, format!("{total} copies is more than the limit of {MAX_REPEAT_COPIES}"))
                            .with_label("too many copies")
                            .with_help("use `Repeat` for an unbounded field"),
                    );
                }
                if let Some(p) = period.as_constant() {
                    for i in 0..3 {
                        if count.value[i] > 1 && p[i] <= 0.0 {
                            self.value_error(period.span, format!("`period` must be greater than 0 on the {} axis, where `count` is {}", ["x", "y", "z"][i], count.value[i]), "copies would coincide".into());
                        }
                    }
                }
            }
            Node::Mirror { axes, .. } => {
                if axes.value.is_empty() {
                    self.value_error(axes.span, "`axes` is empty".into(), "name at least one of X, Y, Z".into());
                }
                let mut seen = axes.value.clone();
                seen.sort();
                seen.dedup();
                if seen.len() != axes.value.len() {
                    self.value_error(axes.span, "`axes` names an axis twice".into(), "each axis at most once".into());
                }
            }
            Node::Twist { rate, curve, .. } => {
                self.scalar(rate, "rate", None);
                self.scalar(curve, "curve", None);
            }
            Node::Bend { rate, .. } => self.scalar(rate, "rate", None),
            Node::Taper { rate, base, .. } => {
                self.scalar(rate, "rate", None);
                self.scalar(base, "base", Some(Positive));
            }
            Node::Material { .. } | Node::Ref(_) => {}
        }
        for child in node.children() {
            self.node(child);
        }
    }

    /// Every `Ref` resolves, and no definition reaches itself.
    fn references(&mut self) {
        let names = self.scene.defs.names();
        let mut refs_of: HashMap<&str, Vec<(&str, Span)>> = HashMap::new();
        for (name, node) in &self.scene.defs.0 {
            let mut refs = vec![];
            collect_refs(node, &mut refs);
            refs_of.insert(name.value.as_str(), refs);
        }
        let mut root_refs = vec![];
        collect_refs(&self.scene.root, &mut root_refs);
        for (r, span) in refs_of
            .values()
            .flatten()
            .chain(root_refs.iter())
            .copied()
            .collect::<Vec<_>>()
        {
            if !names.contains(&r) {
                let mut d = Diagnostic::new(
                    ErrorKind::Reference,
                    span,
                    format!("no definition named `{r}`"),
                )
                .with_label("not a key of `defs`");
                d = match did_you_mean(r, &names) {
                    Some(s) => d.with_help(format!("did you mean `{s}`?")),
                    None if names.is_empty() => {
                        d.with_help("add it under `defs: { \"name\": ... }`")
                    }
                    None => d.with_help(format!(
                        "the definitions are {}",
                        names
                            .iter()
                            .map(|n| format!("`{n}`"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    )),
                };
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
        refs_of: &HashMap<&'s str, Vec<(&'s str, Span)>>,
        state: &mut HashMap<&'s str, u8>,
        path: &mut Vec<&'s str>,
    ) {
        match state.get(name) {
            Some(2) => return,
            Some(1) => return,
            _ => {}
        }
        state.insert(name, 1);
        path.push(name);
        for &(r, span) in refs_of.get(name).map(Vec::as_slice).unwrap_or(&[]) {
            if state.get(r) == Some(&1) {
                let start = path.iter().position(|&p| p == r).unwrap_or(0);
                let mut cycle: Vec<&str> = path[start..].to_vec();
                cycle.push(r);
                self.push(
                    Diagnostic::new(
                        ErrorKind::Reference,
                        span,
                        format!("definition `{r}` refers to itself"),
                    )
                    .with_label(format!("the cycle is {}", cycle.join(" → ")))
                    .with_help("a shape cannot contain itself; use `Repeat` for repetition"),
                );
            } else if refs_of.contains_key(r) {
                self.visit(r, refs_of, state, path);
            }
        }
        path.pop();
        state.insert(name, 2);
    }

    fn materials(&mut self) {
        let names = self.scene.materials.names();
        let mut used = vec![];
        collect_materials(&self.scene.root, &mut used);
        for (_, n) in &self.scene.defs.0 {
            collect_materials(n, &mut used);
        }
        for (name, span) in used {
            if !names.contains(&name) {
                let mut d = Diagnostic::new(
                    ErrorKind::Reference,
                    span,
                    format!("no material named `{name}`"),
                )
                .with_label("not a key of `materials`");
                if let Some(s) = did_you_mean(name, &names) {
                    d = d.with_help(format!("did you mean `{s}`?"));
                }
                self.push(d);
            }
        }
        let defs = self.scene.defs.names();
        for (_, m) in &self.scene.materials.0 {
            self.vector(&m.color, "color", Some(Rule::Unit));
            self.scalar(&m.ambient, "ambient", Some(Rule::NonNegative));
            self.scalar(&m.diffuse, "diffuse", Some(Rule::NonNegative));
            self.scalar(&m.specular, "specular", Some(Rule::NonNegative));
            self.scalar(&m.shininess, "shininess", Some(Rule::Positive));
            match &m.texture {
                Some(Texture::DistanceBands {
                    to,
                    from_color,
                    to_color,
                    period,
                    line_every,
                    line_width,
                    line_color,
                }) => {
                    if !defs.contains(&to.value.as_str()) {
                        let mut d = Diagnostic::new(
                            ErrorKind::Reference,
                            to.span,
                            format!("no definition named `{}`", to.value),
                        )
                        .with_label("the bands measure the distance to a key of `defs`");
                        if let Some(s) = did_you_mean(&to.value, &defs) {
                            d = d.with_help(format!("did you mean `{s}`?"));
                        }
                        self.push(d);
                    }
                    self.vector(from_color, "from_color", Some(Rule::Unit));
                    self.vector(to_color, "to_color", Some(Rule::Unit));
                    self.vector(line_color, "line_color", Some(Rule::Unit));
                    self.scalar(period, "period", Some(Rule::Positive));
                    self.scalar(line_every, "line_every", Some(Rule::Positive));
                    self.scalar(line_width, "line_width", Some(Rule::NonNegative));
                }
                Some(Texture::Checker { size, other }) => {
                    self.scalar(size, "size", Some(Rule::Positive));
                    self.vector(other, "other", Some(Rule::Unit));
                }
                None => {}
            }
        }
    }

    /// No material's `DistanceBands` measures a definition painted, through any chain of
    /// `Ref`s and other materials' bands, with that material itself: lowering a material
    /// needs the definitions it measures, so such a chain has no order to build in.
    fn material_cycles(&mut self) {
        let defs: HashMap<&str, &Tree> = self
            .scene
            .defs
            .0
            .iter()
            .map(|(k, v)| (k.value.as_str(), v))
            .collect();
        // material → (the definition its bands measure, where that is written)
        let measures: HashMap<&str, (&str, Span)> = self
            .scene
            .materials
            .0
            .iter()
            .filter_map(|(name, m)| match &m.texture {
                Some(Texture::DistanceBands { to, .. }) => {
                    Some((name.value.as_str(), (to.value.as_str(), to.span)))
                }
                _ => None,
            })
            .collect();
        let mut reported: Vec<&str> = vec![];
        for (name, _) in &self.scene.materials.0 {
            let start = name.value.as_str();
            if reported.contains(&start) {
                continue;
            }
            let Some(&(_, at)) = measures.get(start) else {
                continue;
            };
            // Breadth-first over material → measured definition → its materials, for the
            // shortest chain back to `start`.
            let mut came_from: HashMap<&str, (&str, &str)> = HashMap::new();
            let mut queue = std::collections::VecDeque::from([start]);
            let mut closed = None;
            while let Some(m) = queue.pop_front() {
                let Some(&(def, _)) = measures.get(m) else {
                    continue;
                };
                for painted in painted_with(def, &defs) {
                    if painted == start {
                        closed = Some((m, def));
                        break;
                    }
                    if !came_from.contains_key(painted) && measures.contains_key(painted) {
                        came_from.insert(painted, (m, def));
                        queue.push_back(painted);
                    }
                }
                if closed.is_some() {
                    break;
                }
            }
            let Some((mut m, mut def)) = closed else {
                continue;
            };
            // Walk back to `start`: the chain, as alternating materials and definitions.
            let mut chain = vec![start.to_string()];
            loop {
                chain.push(format!("definition `{def}`"));
                chain.push(format!("material `{m}`"));
                if m == start {
                    break;
                }
                (m, def) = came_from[m];
            }
            chain.reverse();
            chain.pop();
            let first_def = &chain[1];
            let message = if chain.len() == 2 {
                format!(
                    "material `{start}` measures {first_def}, which is painted with `{start}` itself"
                )
            } else {
                format!(
                    "material `{start}` measures {first_def}, which is painted, through other materials' bands, with `{start}` itself"
                )
            };
            let cycle = chain.join(" → ") + &format!(" → material `{start}`");
            reported.push(start);
            for c in &chain {
                if let Some(n) = c
                    .strip_prefix("material `")
                    .and_then(|c| c.strip_suffix('`'))
                {
                    reported.extend(measures.get_key_value(n).map(|(k, _)| *k));
                }
            }
            self.push(
                Diagnostic::new(ErrorKind::Reference, at, message)
                    .with_label(format!("the cycle is {cycle}"))
                    .with_help("measure a definition that is not painted with this material, e.g. an unpainted copy of the shape"),
            );
        }
    }

    fn lights(&mut self) {
        for light in self.scene.lights.iter().flatten() {
            let (color, intensity, shadow) = match light {
                Light::Point {
                    position,
                    color,
                    intensity,
                    shadow,
                } => {
                    self.vector(position, "position", None);
                    (color, intensity, shadow)
                }
                Light::Spot {
                    position,
                    direction,
                    angle,
                    softness,
                    color,
                    intensity,
                    shadow,
                } => {
                    self.vector(position, "position", None);
                    self.nonzero(direction, "direction");
                    self.scalar(angle, "angle", Some(Rule::Between(0.0, 90.0)));
                    self.scalar(softness, "softness", Some(Rule::NonNegative));
                    (color, intensity, shadow)
                }
                Light::Directional {
                    direction,
                    color,
                    intensity,
                    shadow,
                } => {
                    self.nonzero(direction, "direction");
                    (color, intensity, shadow)
                }
            };
            self.in_light = true;
            self.vector(color, "color", Some(Rule::Unit));
            self.in_light = false;
            self.scalar(intensity, "intensity", Some(Rule::NonNegative));
            if let Shadow::Soft { k, .. } = shadow {
                self.scalar(k, "k", Some(Rule::Positive));
            }
        }
    }

    fn cameras(&mut self) {
        for (name, cam) in &self.scene.cameras.0 {
            self.vector(&cam.position, "position", None);
            self.vector(&cam.target, "target", None);
            self.scalar(&cam.fov, "fov", Some(Rule::Between(0.0, 180.0)));
            if let (Some(p), Some(t)) = (cam.position.as_constant(), cam.target.as_constant())
                && p == t
            {
                self.push(
                    Diagnostic::new(
                        ErrorKind::Value,
                        cam.target.span,
                        format!("camera `{}` looks at its own position", name.value),
                    )
                    .with_label("the target equals the position")
                    .with_help("move the target away from the eye"),
                );
            }
        }
        if let Some(cam) = &self.scene.camera {
            let mut names: Vec<&str> = CAMERA_PRESETS.to_vec();
            names.extend(self.scene.cameras.names());
            if !names.contains(&cam.value.as_str()) {
                let mut d = Diagnostic::new(
                    ErrorKind::Reference,
                    cam.span,
                    format!("no camera named `{}`", cam.value),
                )
                .with_label("not a preset or a key of `cameras`");
                d = match did_you_mean(&cam.value, &names) {
                    Some(s) => d.with_help(format!("did you mean `{s}`?")),
                    None => d.with_help(format!("the cameras are {}", names.join(", "))),
                };
                self.push(d);
            }
        }
    }

    fn background(&mut self, b: &Background) {
        match b {
            Background::Sky => {}
            Background::Color(c) => self.vector(c, "color", Some(Rule::Unit)),
            Background::Gradient { top, bottom } => {
                self.vector(top, "top", Some(Rule::Unit));
                self.vector(bottom, "bottom", Some(Rule::Unit));
            }
        }
    }

    fn render(&mut self, r: &Render) {
        let steps = r.max_steps.value;
        if steps == 0 || steps > MAX_STEPS {
            self.push(
                Diagnostic::new(
                    ErrorKind::Value,
                    r.max_steps.span,
                    format!("`max_steps` must be from 1 to {MAX_STEPS}, found {steps}"),
                )
                .with_label("out of range")
                .with_help("the tick uses 800"),
            );
        }
        self.scalar(&r.epsilon, "epsilon", Some(Rule::Between(0.0, 1.0)));
        self.scalar(
            &r.max_distance,
            "max_distance",
            Some(Rule::Between(0.0, 1.0e6)),
        );
        for s in [&r.epsilon, &r.max_distance] {
            if s.expr.uses_time() {
                self.push(
                    Diagnostic::new(ErrorKind::Value, s.span, "render settings must be constant")
                        .with_label("depends on `time`"),
                );
            }
        }
    }
}

fn collect_refs<'a>(n: &'a Tree, out: &mut Vec<(&'a str, Span)>) {
    if let Node::Ref(r) = &n.value {
        out.push((r.value.as_str(), r.span));
    }
    for c in n.children() {
        collect_refs(c, out);
    }
}

/// Every material that paints definition `def`, following `Ref`s into other definitions.
fn painted_with<'a>(def: &str, defs: &HashMap<&str, &'a Tree>) -> Vec<&'a str> {
    let mut out = vec![];
    let mut seen: Vec<&str> = vec![];
    let mut stack: Vec<&'a Tree> = defs.get(def).copied().into_iter().collect();
    while let Some(t) = stack.pop() {
        match &t.value {
            Node::Material { name, .. } => out.push(name.value.as_str()),
            Node::Ref(r) => {
                // A definition reached twice (or a `Ref` cycle, reported elsewhere) is read once.
                if let Some((k, d)) = defs.get_key_value(r.value.as_str())
                    && !seen.contains(k)
                {
                    seen.push(k);
                    stack.push(d);
                }
            }
            _ => {}
        }
        stack.extend(t.value.children());
    }
    out
}

fn collect_materials<'a>(n: &'a Tree, out: &mut Vec<(&'a str, Span)>) {
    if let Node::Material { name, .. } = &n.value {
        out.push((name.value.as_str(), name.span));
    }
    for c in n.children() {
        collect_materials(c, out);
    }
}
