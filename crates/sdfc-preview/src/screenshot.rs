//! Numbered screenshot files, `<scene stem>-<NNN>.png`, counting up and never overwriting.

use std::fs::OpenOptions;
use std::io;
use std::path::{Path, PathBuf};

/// How many names past the highest existing number to try before giving up (each try is a
/// file another process created between our scan and our claim).
const MAX_TRIES: u32 = 10_000;

/// The stem screenshots of the scene at `path` are named after: its file stem, else `scene`.
pub fn stem(path: &str) -> String {
    Path::new(path)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "scene".into())
}

/// The file name of screenshot number `n`: `task1-007.png` (more digits past 999).
pub fn file_name(stem: &str, n: u32) -> String {
    format!("{stem}-{n:03}.png")
}

/// The number in `name` when it is one of `stem`'s screenshot names.
pub fn number(stem: &str, name: &str) -> Option<u32> {
    let digits = name
        .strip_prefix(stem)?
        .strip_prefix('-')?
        .strip_suffix(".png")?;
    if digits.len() < 3 || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    digits.parse().ok()
}

/// Claims the next free screenshot name in `dir`, above every existing one and at least
/// `from`: the file is created empty (so no other writer takes it) and its path and number
/// returned. Write the image over it, or remove it on failure.
pub fn claim(dir: &Path, stem: &str, from: u32) -> io::Result<(PathBuf, u32)> {
    let highest = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok())
        .filter_map(|e| number(stem, &e.file_name().to_string_lossy()))
        .max()
        .unwrap_or(0);
    let first = from.max(highest.saturating_add(1)).max(1);
    for n in first..first.saturating_add(MAX_TRIES) {
        let path = dir.join(file_name(stem, n));
        // create_new fails when the file exists, so nothing is ever overwritten, even when
        // two previews save into one folder at once.
        match OpenOptions::new().write(true).create_new(true).open(&path) {
            Ok(_) => return Ok((path, n)),
            Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
    Err(io::Error::other(format!(
        "no free screenshot name after {}",
        file_name(stem, first)
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_stem_dash_three_digits() {
        assert_eq!(stem("scenes/task1.ron"), "task1");
        assert_eq!(stem("/tmp/my scene.v2.ron"), "my scene.v2");
        assert_eq!(stem(""), "scene");
        assert_eq!(file_name("task1", 7), "task1-007.png");
        assert_eq!(file_name("task1", 1234), "task1-1234.png");
    }

    #[test]
    fn numbers_are_read_back_only_from_our_names() {
        assert_eq!(number("task1", "task1-007.png"), Some(7));
        assert_eq!(number("task1", "task1-1234.png"), Some(1234));
        assert_eq!(number("task1", "task1-07.png"), None);
        assert_eq!(number("task1", "task1-abc.png"), None);
        assert_eq!(number("task1", "task11-007.png"), None);
        assert_eq!(number("task1", "task1-007.png.tmp"), None);
        assert_eq!(number("task1", "task1-99999999999999.png"), None);
    }

    #[test]
    fn claims_count_up_past_existing_files_and_never_overwrite() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let (p1, n1) = claim(d, "s", 1).unwrap();
        assert_eq!(
            (p1.file_name().unwrap().to_str().unwrap(), n1),
            ("s-001.png", 1)
        );
        let (_, n2) = claim(d, "s", 1).unwrap();
        assert_eq!(n2, 2);
        // Someone else's later file pushes the count past it; it is left alone.
        std::fs::write(d.join("s-010.png"), b"keep").unwrap();
        let (p, n) = claim(d, "s", n2 + 1).unwrap();
        assert_eq!(
            (n, p.file_name().unwrap().to_str().unwrap()),
            (11, "s-011.png")
        );
        assert_eq!(std::fs::read(d.join("s-010.png")).unwrap(), b"keep");
        // Other scenes' screenshots do not count.
        std::fs::write(d.join("t-050.png"), b"").unwrap();
        assert_eq!(claim(d, "s", 1).unwrap().1, 12);
        // A floor above everything is honoured.
        assert_eq!(claim(d, "s", 40).unwrap().1, 40);
    }

    #[test]
    fn a_missing_folder_is_an_error() {
        let dir = tempfile::tempdir().unwrap();
        assert!(claim(&dir.path().join("nope"), "s", 1).is_err());
    }
}
