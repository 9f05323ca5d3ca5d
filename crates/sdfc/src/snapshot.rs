//! `sdfc compile --check` and `sdfc snapshot`: committed shaders checked against the compiler,
//! as `rustfmt --check` checks formatting.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use crate::diagnostics::Failure;

/// The file name suffix of `target`'s shaders: `.wgsl`, or `.<target>.glsl` for the GLSL
/// dialects, which share one extension.
pub fn suffix(target: sdfc::Target) -> String {
    match target {
        sdfc::Target::Wgsl => ".wgsl".into(),
        t => format!(".{}.glsl", t.name()),
    }
}

/// A unified diff from `expected` (the committed file) to `actual` (what sdfc generates).
pub fn diff(expected_name: &str, expected: &str, actual_name: &str, actual: &str) -> String {
    similar::TextDiff::from_lines(expected, actual)
        .unified_diff()
        .context_radius(3)
        .header(expected_name, actual_name)
        .to_string()
}

/// `compile --check EXPECTED`: nothing and success when the file holds exactly `text`, else
/// the diff on standard output and a failure.
pub fn check_one(
    expected: &str,
    text: &str,
    scene: &str,
    target: sdfc::Target,
) -> Result<(), Failure> {
    let committed = std::fs::read(expected)
        .map_err(|e| Failure::Plain(format!("cannot read `{expected}`: {e}")))?;
    if committed == text.as_bytes() {
        return Ok(());
    }
    let committed = String::from_utf8_lossy(&committed);
    let shown = format!("{scene} --target {}", target.name());
    crate::output::write(None, &diff(expected, &committed, &shown, text))?;
    Err(Failure::Plain(format!(
        "`{expected}` is not what sdfc compiles from `{scene}` (--target {}); the diff is above",
        target.name()
    )))
}

/// `sdfc snapshot DIR --out OUT`: writes, or with `check` compares, every scene's shaders.
pub fn run(
    dir: &str,
    out: &str,
    targets: &[sdfc::Target],
    check: bool,
    accel: sdfc::Accel,
) -> Result<(), Failure> {
    let root = Path::new(dir);
    if !root.is_dir() {
        return Err(Failure::Plain(format!(
            "cannot read `{dir}`: not a folder of scenes"
        )));
    }
    let mut scenes = vec![];
    walk(root, Path::new(""), &mut scenes, &|n| n.ends_with(".ron"))?;
    if scenes.is_empty() {
        return Err(Failure::Plain(format!(
            "`{dir}` holds no `.ron` scene files"
        )));
    }
    let out_root = Path::new(out);
    let mut expected = BTreeSet::new();
    let (mut problems, mut broken, mut written, mut unchanged) = (0usize, 0usize, 0usize, 0usize);
    for rel in &scenes {
        let path = root.join(rel);
        let compiled = sdfc::Scene::load(&path).and_then(|s| s.compile(accel));
        let compiled = match compiled {
            Ok(c) => c,
            Err(e) => {
                Failure::from(e).report();
                broken += 1;
                continue;
            }
        };
        let stem = rel.to_string_lossy();
        let stem = stem.strip_suffix(".ron").unwrap_or(&stem);
        if targets.iter().any(|t| t.reads_grids()) && !compiled.program().grids.is_empty() {
            // Megabytes of words would drown the diffs; the shader's GRIDn constants change
            // whenever the grid does.
            eprintln!(
                "sdfc snapshot: note: {} has baked grids; their words are not snapshotted \
                 (`sdfc compile -o OUT` writes them to OUT.grid)",
                path.display()
            );
        }
        for &target in targets {
            let name = PathBuf::from(format!("{stem}{}", suffix(target)));
            let file = out_root.join(&name);
            let shown = file.to_string_lossy().into_owned();
            expected.insert(name);
            let text = compiled.shader(target, sdfc::Stage::Fragment)?;
            let current = std::fs::read(&file).ok();
            if current.as_deref() == Some(text.as_bytes()) {
                unchanged += 1;
                continue;
            }
            if check {
                problems += 1;
                match current {
                    None => eprintln!("missing: {shown} (from {})", path.display()),
                    Some(bytes) => {
                        eprintln!("stale: {shown} (from {})", path.display());
                        let generated = format!("{} --target {}", path.display(), target.name());
                        let committed = String::from_utf8_lossy(&bytes);
                        crate::output::write(None, &diff(&shown, &committed, &generated, &text))?;
                    }
                }
                continue;
            }
            if let Some(parent) = file.parent() {
                std::fs::create_dir_all(parent).map_err(|e| {
                    Failure::Plain(format!("cannot create `{}`: {e}", parent.display()))
                })?;
            }
            crate::output::write(Some(&shown), &text)?;
            written += 1;
        }
    }
    // Shader files no scene produces any more: a renamed or deleted scene, or a target no
    // longer asked for.
    let mut present = vec![];
    if out_root.is_dir() {
        walk(out_root, Path::new(""), &mut present, &|n| {
            n.ends_with(".wgsl") || n.ends_with(".glsl")
        })?;
    }
    let mut extra = 0;
    for name in present.iter().filter(|n| !expected.contains(*n)) {
        extra += 1;
        let shown = out_root.join(name);
        if check {
            eprintln!(
                "extra: {} (no scene under {dir} compiles to it)",
                shown.display()
            );
        } else {
            eprintln!(
                "warning: extra file {} (no scene under {dir} compiles to it; delete it)",
                shown.display()
            );
        }
    }
    let files = unchanged + written + problems;
    if check {
        problems += extra;
        if problems == 0 && broken == 0 {
            eprintln!("sdfc snapshot: {} up to date", count(files, "file"));
            return Ok(());
        }
    } else {
        eprintln!(
            "sdfc snapshot: {}, {written} written, {unchanged} unchanged",
            count(files, "file")
        );
    }
    match (problems, broken) {
        (0, 0) => Ok(()),
        (0, b) => Err(Failure::Plain(format!(
            "{b} of {} scene files have errors",
            scenes.len()
        ))),
        (p, b) => Err(Failure::Plain(format!(
            "{p} snapshot file{} out of date{}; run `sdfc snapshot` without --check to update",
            if p == 1 { " is" } else { "s are" },
            if b > 0 {
                format!(", and {b} scene files have errors")
            } else {
                String::new()
            }
        ))),
    }
}

/// `n` and `noun`, plural unless `n` is 1.
fn count(n: usize, noun: &str) -> String {
    format!("{n} {noun}{}", if n == 1 { "" } else { "s" })
}

/// Collects the files under `root/rel` whose names `keep` accepts, as paths relative to `root`,
/// in sorted order so reports and writes are the same on every machine.
fn walk(
    root: &Path,
    rel: &Path,
    found: &mut Vec<PathBuf>,
    keep: &dyn Fn(&str) -> bool,
) -> Result<(), Failure> {
    let dir = root.join(rel);
    let entries = std::fs::read_dir(&dir)
        .map_err(|e| Failure::Plain(format!("cannot read `{}`: {e}", dir.display())))?;
    let mut entries: Vec<_> = entries.filter_map(Result::ok).collect();
    entries.sort_by_key(|e| e.file_name());
    for entry in entries {
        let name = entry.file_name();
        let child = rel.join(&name);
        let is_dir = entry.file_type().is_ok_and(|t| t.is_dir());
        if is_dir {
            walk(root, &child, found, keep)?;
        } else if keep(&name.to_string_lossy()) {
            found.push(child);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn glsl_dialects_share_an_extension_and_keep_distinct_names() {
        let names: Vec<String> = sdfc::Target::ALL.into_iter().map(suffix).collect();
        assert_eq!(
            names,
            [
                ".wgsl",
                ".glsl450.glsl",
                ".glsl330.glsl",
                ".glsl300es.glsl",
                ".shadertoy.glsl"
            ]
        );
    }

    #[test]
    fn the_diff_is_unified_and_names_both_sides() {
        let d = diff("old.wgsl", "a\nb\nc\n", "new", "a\nB\nc\n");
        assert!(
            d.starts_with("--- old.wgsl\n+++ new\n@@ -1,3 +1,3 @@\n"),
            "{d}"
        );
        assert!(d.contains("-b\n+B\n"), "{d}");
    }
}
