//! Where `sdfc render` writes its pictures, in the format `-o` names: a still PNG or JPEG (or
//! PNG on stdout for `-o -`), and for animations numbered PNGs in a folder, an animated GIF
//! or an APNG. The destination is checked before anything is rendered.

use std::io::IsTerminal;

use image::ImageEncoder;
use sdfc_render::Image;
use sdfc_render::replace::Replace;

use crate::diagnostics::Failure;
use crate::output;

/// The temporary file an animation is encoded into.
type File = std::io::BufWriter<std::fs::File>;

/// An image file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// PNG (APNG for an animation).
    Png,
    /// JPEG (stills only).
    Jpeg,
    /// GIF (animated for an animation).
    Gif,
}

/// Where the pictures go.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Destination {
    /// One file, or stdout for `-`, in `Format`.
    File(String, Format),
    /// Numbered PNGs `frame_0000.png`... in a folder (animations only).
    Folder(String),
}

/// Reads `-o` for a still image (`animated` false) or an animation.
pub fn destination(path: &str, animated: bool) -> Result<Destination, Failure> {
    let plain = |m: String| Err(Failure::Plain(m));
    if path == "-" {
        if animated {
            return plain(
                "an animation cannot go to standard output; use -o FOLDER/ for numbered PNGs, -o FILE.gif or -o FILE.png (APNG)".into(),
            );
        }
        if std::io::stdout().is_terminal() {
            return plain(
                "-o - writes PNG data to standard output, which is a terminal; redirect it (`> out.png`) or name a file".into(),
            );
        }
        return Ok(Destination::File(path.into(), Format::Png));
    }
    let is_dir = path.ends_with('/') || std::path::Path::new(path).is_dir();
    if is_dir {
        if !animated {
            return plain(format!(
                "`{path}` is a folder; a single image needs a file name such as `{}/image.png` (a folder is for --time-range or --orbit frames)",
                path.trim_end_matches('/')
            ));
        }
        return Ok(Destination::Folder(path.into()));
    }
    let ext = std::path::Path::new(path)
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let format = match ext.as_deref() {
        Some("png") => Format::Png,
        Some("jpg" | "jpeg") => Format::Jpeg,
        Some("gif") => Format::Gif,
        _ => {
            return plain(format!(
                "cannot tell which image format to write to `{path}`: name a file ending in .png, .jpg, .jpeg or .gif{}",
                if animated {
                    ", or a folder ending in / for numbered PNGs"
                } else {
                    ", or `-` for PNG on standard output"
                }
            ));
        }
    };
    if animated && format == Format::Jpeg {
        return plain(format!(
            "JPEG holds one picture, so `{path}` cannot hold an animation; use -o FOLDER/ for numbered PNGs, -o FILE.gif or -o FILE.png (APNG)"
        ));
    }
    Ok(Destination::File(path.into(), format))
}

/// Writes one still image.
pub fn write_still(dest: &Destination, img: &Image) -> Result<(), Failure> {
    match dest {
        Destination::File(path, format) => {
            let bytes = encode(img, *format).map_err(|e| cannot(path, e))?;
            output::write_bytes(Some(path), &bytes)
        }
        Destination::Folder(path) => Err(Failure::Plain(format!(
            "`{path}` is a folder; a single image needs a file name"
        ))),
    }
}

/// An animation being written frame by frame, so no more than one frame is held in memory:
/// numbered PNGs straight into their folder, or a GIF or APNG encoded into a temporary file
/// that is renamed into place only when the last frame is in.
pub struct Animation {
    sink: Sink,
    frames: usize,
}

enum Sink {
    Folder(String),
    Gif(Box<image::codecs::gif::GifEncoder<File>>, Temp),
    Apng(Box<png::Writer<File>>, Temp),
}

impl Animation {
    /// Starts writing `total` frames of `width`x`height` to `dest`, shown at `fps` frames per
    /// second.
    pub fn create(
        dest: &Destination,
        total: usize,
        (width, height): (u32, u32),
        fps: u32,
    ) -> Result<Animation, Failure> {
        let sink = match dest {
            Destination::Folder(dir) => {
                std::fs::create_dir_all(dir)
                    .map_err(|e| Failure::Plain(format!("cannot create `{dir}`: {e}")))?;
                // `frames/` and `frames` name the same folder; `/` stays itself.
                let dir = match dir.trim_end_matches('/') {
                    "" => "/",
                    d => d,
                };
                Sink::Folder(dir.to_string())
            }
            Destination::File(path, format) => {
                let (tmp, file) = Temp::create(path)?;
                let fail = |e: String| cannot(path, e);
                match format {
                    Format::Gif => {
                        let mut enc = image::codecs::gif::GifEncoder::new_with_speed(file, 10);
                        enc.set_repeat(image::codecs::gif::Repeat::Infinite)
                            .map_err(|e| fail(e.to_string()))?;
                        Sink::Gif(Box::new(enc), tmp)
                    }
                    Format::Png => {
                        let e = |e: png::EncodingError| fail(e.to_string());
                        let mut enc = png::Encoder::new(file, width, height);
                        enc.set_color(png::ColorType::Rgba);
                        enc.set_depth(png::BitDepth::Eight);
                        enc.set_animated(total as u32, 0).map_err(e)?;
                        // APNG delays are a fraction of 16-bit parts: a frame lasts 1/fps s.
                        enc.set_frame_delay(1, fps.clamp(1, u16::MAX as u32) as u16)
                            .map_err(e)?;
                        Sink::Apng(Box::new(enc.write_header().map_err(e)?), tmp)
                    }
                    Format::Jpeg => return Err(fail("JPEG cannot hold an animation".into())),
                }
            }
        };
        Ok(Animation { sink, frames: 0 })
    }

    /// Adds the next frame, shown for `1 / fps` seconds.
    pub fn push(&mut self, img: &Image, fps: u32) -> Result<(), Failure> {
        match &mut self.sink {
            Sink::Folder(dir) => {
                let path = format!("{dir}/frame_{:04}.png", self.frames);
                let bytes = encode(img, Format::Png).map_err(|e| cannot(&path, e))?;
                output::write_bytes(Some(&path), &bytes)?;
            }
            Sink::Gif(enc, tmp) => {
                let buf = image::RgbaImage::from_raw(img.width, img.height, img.rgba.clone())
                    .ok_or_else(|| cannot(&tmp.path, "a frame's size does not match".into()))?;
                let delay = image::Delay::from_numer_denom_ms(1000, fps.max(1));
                enc.encode_frame(image::Frame::from_parts(buf, 0, 0, delay))
                    .map_err(|e| cannot(&tmp.path, e.to_string()))?;
            }
            Sink::Apng(w, tmp) => w
                .write_image_data(&img.rgba)
                .map_err(|e| cannot(&tmp.path, e.to_string()))?,
        }
        self.frames += 1;
        Ok(())
    }

    /// Finishes the file; returns what was written, for the summary.
    pub fn finish(self) -> Result<String, Failure> {
        match self.sink {
            Sink::Folder(dir) => Ok(format!(
                "{dir}/frame_0000.png ... frame_{:04}.png",
                self.frames.saturating_sub(1)
            )),
            Sink::Gif(enc, tmp) => {
                // The encoder writes the GIF trailer when it is dropped.
                drop(enc);
                tmp.commit()
            }
            Sink::Apng(w, tmp) => {
                w.finish().map_err(|e| cannot(&tmp.path, e.to_string()))?;
                tmp.commit()
            }
        }
    }
}

/// A temporary file beside `path`, renamed onto it by `commit` and removed if dropped first.
struct Temp {
    path: String,
    replace: Replace,
}

impl Temp {
    /// The guard and the file to write.
    fn create(path: &str) -> Result<(Temp, File), Failure> {
        let replace = Replace::new(path).map_err(|e| cannot(path, e))?;
        let file =
            std::fs::File::create(replace.temp()).map_err(|e| cannot(path, e.to_string()))?;
        let guard = Temp {
            path: path.into(),
            replace,
        };
        Ok((guard, File::new(file)))
    }

    fn commit(self) -> Result<String, Failure> {
        self.replace.commit().map_err(|e| cannot(&self.path, e))?;
        Ok(self.path)
    }
}

fn cannot(path: &str, e: String) -> Failure {
    Failure::Plain(format!("cannot write `{path}`: {e}"))
}

/// The bytes of `img` in `format`.
pub fn encode(img: &Image, format: Format) -> Result<Vec<u8>, String> {
    let mut bytes = Vec::new();
    let (w, h) = (img.width, img.height);
    match format {
        Format::Png => image::codecs::png::PngEncoder::new(&mut bytes).write_image(
            &img.rgba,
            w,
            h,
            image::ExtendedColorType::Rgba8,
        ),
        Format::Jpeg => {
            // JPEG has no alpha channel; sdfc's images are opaque anyway.
            let rgb: Vec<u8> = img
                .rgba
                .chunks_exact(4)
                .flat_map(|p| [p[0], p[1], p[2]])
                .collect();
            image::codecs::jpeg::JpegEncoder::new_with_quality(&mut bytes, 92).write_image(
                &rgb,
                w,
                h,
                image::ExtendedColorType::Rgb8,
            )
        }
        Format::Gif => {
            let buf = image::RgbaImage::from_raw(w, h, img.rgba.clone())
                .ok_or("the image's size does not match its pixels")?;
            image::codecs::gif::GifEncoder::new(&mut bytes).encode_frame(image::Frame::new(buf))
        }
    }
    .map_err(|e| e.to_string())?;
    Ok(bytes)
}
