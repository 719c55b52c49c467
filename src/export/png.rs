//! PNG encoding with the figure's provenance in tEXt chunks: the program and version
//! (`Software`) and the exact parameters (`eulerlab:params`, JSON).

use super::frame_diff::{changed_rect, crop};

/// The tEXt chunk that holds the parameters.
pub const PARAMS_KEY: &str = "eulerlab:params";

/// The chunk that holds the figure's description (alt text), the PNG keyword for it; written
/// as iTXt, since it is UTF-8 (φ, θ, ψ, true minus signs).
pub const DESCRIPTION_KEY: &str = "Description";

/// Why an image could not be encoded (or its chunks read back).
#[derive(Debug, thiserror::Error)]
pub enum EncodeError {
    #[error("PNG encoding failed: {0}")]
    Png(#[from] png::EncodingError),
    #[error("reading the PNG failed: {0}")]
    Read(#[from] png::DecodingError),
    #[error("PNG encoding failed: frames of different sizes")]
    FrameSize,
    #[error("PNG encoding failed: {written} of {count} frames arrived")]
    MissingFrames { written: u32, count: u32 },
}

/// tEXt holds Latin-1: anything else in the JSON is written as a \u escape, which JSON reads
/// back as the same character.
pub fn ascii_json(json: &str) -> String {
    let mut out = String::with_capacity(json.len());
    for c in json.chars() {
        if c.is_ascii() {
            out.push(c);
        } else {
            let mut units = [0u16; 2];
            for unit in c.encode_utf16(&mut units) {
                out.push_str(&format!("\\u{unit:04x}"));
            }
        }
    }
    out
}

/// The image as PNG bytes, with `text` chunks (keyword, value).
pub fn encode_png(
    image: &image::RgbaImage,
    text: &[(&str, String)],
) -> Result<Vec<u8>, EncodeError> {
    let mut bytes = Vec::new();
    let size = [image.width(), image.height()];
    encode_frames(std::iter::once(image), 1, size, None, text, &mut bytes)?;
    Ok(bytes)
}

/// How an animated PNG's frames are timed, in seconds as numerator and denominator: each
/// `delay`, the last `last`, the whole played `plays` times (0: for ever).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ApngTiming {
    pub delay: (u16, u16),
    pub last: (u16, u16),
    pub plays: u32,
}

/// `count` frames of `size` into `out` as PNG, each written as it arrives: one frame is a
/// still PNG; more, with a `timing`, an animated PNG (APNG), each frame after the first
/// stored as the rectangle that changed. Viewers without APNG show the first frame.
pub fn encode_frames<Frame: std::borrow::Borrow<image::RgbaImage>>(
    frames: impl IntoIterator<Item = Frame>,
    count: u32,
    size: [u32; 2],
    timing: Option<ApngTiming>,
    text: &[(&str, String)],
    out: &mut Vec<u8>,
) -> Result<(), EncodeError> {
    let mut encoder = png::Encoder::new(out, size[0], size[1]);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    // An animation's frames are written while the next one renders, so Balanced costs it
    // little and makes it smaller (docs/performance.md, the animations' sizes); a still
    // figure keeps Fast, whose time the figure benchmarks count.
    encoder.set_compression(if count > 1 {
        png::Compression::Balanced
    } else {
        png::Compression::Fast
    });
    encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
    let timing = timing.filter(|_| count > 1);
    if let Some(timing) = timing {
        encoder.set_animated(count, timing.plays)?;
        encoder.set_frame_delay(timing.delay.0, timing.delay.1)?;
    }
    for (key, value) in text {
        if *key == DESCRIPTION_KEY {
            encoder.add_itxt_chunk(key.to_string(), value.clone())?;
        } else {
            encoder.add_text_chunk(key.to_string(), ascii_json(value))?;
        }
    }
    let mut writer = encoder.write_header()?;
    let mut written = 0;
    let mut previous: Option<Frame> = None;
    for frame in frames.into_iter().take(count as usize) {
        if frame.borrow().dimensions() != (size[0], size[1]) {
            return Err(EncodeError::FrameSize);
        }
        if let (Some(timing), true) = (timing, written + 1 == count) {
            writer.set_frame_delay(timing.last.0, timing.last.1)?;
        }
        match &previous {
            None => writer.write_image_data(frame.borrow().as_raw())?,
            Some(before) => {
                let (before, frame) = (before.borrow(), frame.borrow());
                let rect = changed_rect(before, frame);
                writer.reset_frame_position()?;
                writer.set_frame_dimension(rect.width, rect.height)?;
                writer.set_frame_position(rect.x, rect.y)?;
                writer.write_image_data(&crop(frame, rect))?;
            }
        }
        previous = Some(frame);
        written += 1;
    }
    if written != count {
        return Err(EncodeError::MissingFrames { written, count });
    }
    Ok(writer.finish()?)
}

/// The text chunks of a PNG file (the tEXt ones, then the iTXt ones), for tests and for
/// reading provenance back.
pub fn read_text_chunks(bytes: &[u8]) -> Result<Vec<(String, String)>, EncodeError> {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let reader = decoder.read_info()?;
    let info = reader.info();
    let mut chunks: Vec<(String, String)> = info
        .uncompressed_latin1_text
        .iter()
        .map(|chunk| (chunk.keyword.clone(), chunk.text.clone()))
        .collect();
    for chunk in &info.utf8_text {
        chunks.push((chunk.keyword.clone(), chunk.get_text()?));
    }
    Ok(chunks)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_chunks_round_trip() {
        let image = image::RgbaImage::from_pixel(4, 3, image::Rgba([10, 20, 30, 255]));
        let bytes = encode_png(
            &image,
            &[
                ("Software", "eulerlab 0.1.0".into()),
                (PARAMS_KEY, "{\"a\":\"φ\"}".into()),
                (DESCRIPTION_KEY, "φ = −30°".into()),
            ],
        )
        .unwrap();
        let chunks = read_text_chunks(&bytes).unwrap();
        assert_eq!(
            chunks[0],
            ("Software".to_string(), "eulerlab 0.1.0".to_string())
        );
        let json: serde_json::Value = serde_json::from_str(&chunks[1].1).unwrap();
        assert_eq!(json["a"], "φ");
        assert_eq!(
            chunks[2],
            (DESCRIPTION_KEY.to_string(), "φ = −30°".to_string()),
            "UTF-8 as it is, in iTXt"
        );
        let back = image::load_from_memory(&bytes).unwrap().to_rgba8();
        assert_eq!(back, image);
    }
}
