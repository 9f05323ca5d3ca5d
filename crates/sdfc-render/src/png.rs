//! PNG output, written through a temporary file so a failure leaves nothing half-written.

use crate::replace::Replace;
use crate::{Image, RenderError};

/// Writes `image` as an RGBA PNG at `path`.
pub fn write(image: &Image, path: &str) -> Result<(), RenderError> {
    let written = Replace::new(path).and_then(|r| {
        image::save_buffer_with_format(
            r.temp(),
            &image.rgba,
            image.width,
            image.height,
            image::ExtendedColorType::Rgba8,
            image::ImageFormat::Png,
        )
        .map_err(|e| e.to_string())?;
        r.commit()
    });
    written.map_err(|reason| RenderError::Write {
        path: path.to_string(),
        reason,
    })
}

/// Reads a PNG as RGBA8 (for golden-image tests).
pub fn read(path: &str) -> Result<(u32, u32, Vec<u8>), String> {
    let img = image::open(path)
        .map_err(|e| format!("{path}: {e}"))?
        .to_rgba8();
    Ok((img.width(), img.height(), img.into_raw()))
}
