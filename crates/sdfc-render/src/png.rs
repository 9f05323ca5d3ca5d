//! PNG output, written through a temporary file so a failure leaves nothing half-written.

use crate::{Image, RenderError};

/// Writes `image` as an RGBA PNG at `path`.
pub fn write(image: &Image, path: &str) -> Result<(), RenderError> {
    let target = std::path::Path::new(path);
    let err = |reason: String| RenderError::Write {
        path: path.to_string(),
        reason,
    };
    let dir = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(std::path::Path::new("."));
    let name = target
        .file_name()
        .ok_or_else(|| err("not a file path".into()))?;
    let tmp = dir.join(format!(".{}.sdfc-tmp.png", name.to_string_lossy()));
    let saved = image::save_buffer_with_format(
        &tmp,
        &image.rgba,
        image.width,
        image.height,
        image::ExtendedColorType::Rgba8,
        image::ImageFormat::Png,
    );
    let result = saved
        .map_err(|e| e.to_string())
        .and_then(|_| std::fs::rename(&tmp, target).map_err(|e| e.to_string()));
    if let Err(reason) = result {
        let _ = std::fs::remove_file(&tmp);
        return Err(err(reason));
    }
    Ok(())
}

/// Reads a PNG as RGBA8 (for golden-image tests).
pub fn read(path: &str) -> Result<(u32, u32, Vec<u8>), String> {
    let img = image::open(path)
        .map_err(|e| format!("{path}: {e}"))?
        .to_rgba8();
    Ok((img.width(), img.height(), img.into_raw()))
}
