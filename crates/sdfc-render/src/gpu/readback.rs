//! Offscreen targets and reading them back: texture copies pad each row to 256 bytes, and a
//! mapped buffer is only readable once the GPU is done with it.

use std::time::Duration;

use crate::RenderError;

/// A texture to render into and the buffer its pixels are copied to.
#[derive(Debug)]
pub struct Offscreen {
    texture: wgpu::Texture,
    buffer: wgpu::Buffer,
    /// Bytes of one row in the buffer, padded.
    padded_row: u32,
    /// Bytes of one row of pixels.
    row: u32,
}

impl Offscreen {
    /// A `width` by `height` target of `format` (a colour format with a fixed texel size).
    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
    ) -> Self {
        Self::with_usage(
            device,
            width,
            height,
            format,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        )
    }

    /// A target written as `usage` says (`STORAGE_BINDING` for a compute kernel).
    pub fn with_usage(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        format: wgpu::TextureFormat,
        usage: wgpu::TextureUsages,
    ) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("sdfc target"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: usage | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let texel = format.block_copy_size(None).unwrap_or(4);
        let row = width * texel;
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded_row = row.div_ceil(align) * align;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("sdfc readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        Offscreen {
            texture,
            buffer,
            padded_row,
            row,
        }
    }

    /// Width and height in pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.texture.width(), self.texture.height())
    }

    /// A view to render into.
    pub fn view(&self) -> wgpu::TextureView {
        self.texture
            .create_view(&wgpu::TextureViewDescriptor::default())
    }

    /// Records the copy of the texture into the readback buffer (after the draw).
    pub fn copy(&self, encoder: &mut wgpu::CommandEncoder) {
        let size = self.texture.size();
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &self.buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(self.padded_row),
                    rows_per_image: Some(size.height),
                },
            },
            size,
        );
    }

    /// The copied pixels, rows top to bottom without padding, waiting at most `timeout`
    /// (`None`: as long as it takes) for the GPU.
    pub fn read(
        &self,
        device: &wgpu::Device,
        timeout: Option<Duration>,
    ) -> Result<Vec<u8>, RenderError> {
        let padded = map(device, &self.buffer, timeout)?;
        let mut out = Vec::with_capacity(self.row as usize * self.texture.height() as usize);
        for chunk in padded.chunks_exact(self.padded_row as usize) {
            out.extend_from_slice(&chunk[..self.row as usize]);
        }
        Ok(out)
    }
}

/// Waits at most `timeout` (`None`: as long as it takes) for the work submitted so far.
pub fn wait(device: &wgpu::Device, timeout: Option<Duration>) -> Result<(), RenderError> {
    device
        .poll(wgpu::PollType::Wait {
            submission_index: None,
            timeout,
        })
        .map(|_| ())
        .map_err(|e| RenderError::Gpu(format!("waiting for the GPU: {e}")))
}

/// The contents of a `MAP_READ` buffer once the work submitted so far is done.
pub fn map(
    device: &wgpu::Device,
    buffer: &wgpu::Buffer,
    timeout: Option<Duration>,
) -> Result<Vec<u8>, RenderError> {
    let (tx, rx) = std::sync::mpsc::channel();
    buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    wait(device, timeout)?;
    let failed = |e: &dyn std::fmt::Display| RenderError::Gpu(format!("reading back: {e}"));
    // The wait ran the mapping's callback, so the answer is already there.
    rx.try_recv()
        .map_err(|e| failed(&e))?
        .map_err(|e| failed(&e))?;
    let out = buffer
        .slice(..)
        .get_mapped_range()
        .map_err(|e| failed(&e))?
        .to_vec();
    buffer.unmap();
    Ok(out)
}
