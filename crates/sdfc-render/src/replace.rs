//! Files written whole or not at all: the content goes to a temporary file beside the
//! target, renamed onto it once complete, so a failure never leaves a half-written file.

use std::path::{Path, PathBuf};

/// A file being replaced; the temporary file is removed unless [`Replace::commit`] ran.
#[derive(Debug)]
pub struct Replace {
    target: PathBuf,
    temp: PathBuf,
    committed: bool,
}

impl Replace {
    /// Begins replacing `path`: the temporary file is `.NAME.sdfc-tmp` in its folder.
    pub fn new(path: &str) -> Result<Replace, String> {
        let target = Path::new(path);
        let dir = target
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        let name = target.file_name().ok_or("not a file path")?;
        Ok(Replace {
            temp: dir.join(format!(".{}.sdfc-tmp", name.to_string_lossy())),
            target: target.to_path_buf(),
            committed: false,
        })
    }

    /// The temporary file to write.
    pub fn temp(&self) -> &Path {
        &self.temp
    }

    /// Moves the written temporary file onto the target.
    pub fn commit(mut self) -> Result<(), String> {
        std::fs::rename(&self.temp, &self.target).map_err(|e| e.to_string())?;
        self.committed = true;
        Ok(())
    }

    /// Writes `bytes` to the target through the temporary file.
    pub fn write(path: &str, bytes: &[u8]) -> Result<(), String> {
        let r = Replace::new(path)?;
        std::fs::write(r.temp(), bytes).map_err(|e| e.to_string())?;
        r.commit()
    }
}

impl Drop for Replace {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.temp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_appears_only_when_complete() {
        let dir = std::env::temp_dir().join(format!("sdfc-replace-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("out.bin");
        let path = path.to_str().unwrap();
        let r = Replace::new(path).unwrap();
        std::fs::write(r.temp(), b"half").unwrap();
        // Dropped before commit: neither the target nor the temporary file is left.
        drop(r);
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
        Replace::write(path, b"whole").unwrap();
        assert_eq!(std::fs::read(path).unwrap(), b"whole");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
        assert_eq!(Replace::new("/").unwrap_err(), "not a file path");
        // A folder that does not exist fails, and leaves nothing.
        assert!(Replace::write(&format!("{}/missing/x", dir.display()), b"x").is_err());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
