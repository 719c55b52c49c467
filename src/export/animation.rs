//! Animations as files: the frames of `--animate` as an animated PNG (APNG) or a GIF. The
//! GIF takes one palette for every frame, learned (NeuQuant) from pixels sampled evenly
//! across all of them.

use super::png::{EncodeError, encode_frames};
use image::RgbaImage;
use std::collections::HashMap;

/// The APNG's frame delay for `fps` frames a second: exactly 1/fps seconds.
pub fn apng_delay(fps: u32) -> (u16, u16) {
    (1, fps.clamp(1, 60) as u16)
}

/// The GIF's frame delay for `fps`, in hundredths of a second (GIF's unit), at least 2:
/// viewers slow anything faster to a tenth of a second.
pub fn gif_delay(fps: u32) -> u16 {
    ((100.0 / f64::from(fps.max(1))).round() as u16).max(2)
}

/// The frames as an animated PNG, with `text` chunks.
pub fn encode_apng(
    frames: &[RgbaImage],
    fps: u32,
    text: &[(&str, String)],
) -> Result<Vec<u8>, EncodeError> {
    encode_frames(frames, Some(apng_delay(fps)), text)
}

/// A palette of at most 256 colours for all frames, and the index of each colour.
struct Palette {
    quantizer: color_quant::NeuQuant,
    /// The transparent index, when some pixel is transparent.
    transparent: Option<u8>,
    cache: HashMap<[u8; 3], u8>,
}

impl Palette {
    /// The most pixels the palette is learned from.
    const SAMPLES: usize = 400_000;

    fn learn(frames: &[RgbaImage]) -> Palette {
        let total: usize = frames.iter().map(|f| f.pixels().len()).sum();
        let stride = total.div_ceil(Self::SAMPLES).max(1);
        let transparent = frames.iter().any(|f| f.pixels().any(|p| p.0[3] < 128));
        let mut pixels = Vec::new();
        for frame in frames {
            pixels.extend(
                frame
                    .pixels()
                    .step_by(stride)
                    .filter(|p| p.0[3] >= 128)
                    .flat_map(|p| {
                        let [r, g, b, _] = p.0;
                        [r, g, b, 255]
                    }),
            );
        }
        if pixels.is_empty() {
            pixels.extend_from_slice(&[255, 255, 255, 255]);
        }
        let colors = if transparent { 255 } else { 256 };
        Palette {
            quantizer: color_quant::NeuQuant::new(10, colors, &pixels),
            transparent: transparent.then_some(255),
            cache: HashMap::new(),
        }
    }

    fn rgb(&self) -> Vec<u8> {
        let mut rgb = self.quantizer.color_map_rgb();
        if self.transparent.is_some() {
            rgb.resize(256 * 3, 0);
        }
        rgb
    }

    fn indices(&mut self, frame: &RgbaImage) -> Vec<u8> {
        frame
            .pixels()
            .map(|p| {
                let [r, g, b, a] = p.0;
                match self.transparent {
                    Some(index) if a < 128 => index,
                    _ => *self
                        .cache
                        .entry([r, g, b])
                        .or_insert_with(|| self.quantizer.index_of(&[r, g, b, 255]) as u8),
                }
            })
            .collect()
    }
}

/// Why the GIF could not be made.
#[derive(Debug, thiserror::Error)]
pub enum GifError {
    #[error("a GIF is at most 65535 pixels a side; this one is {0}x{1}")]
    TooLarge(u32, u32),
    #[error("GIF encoding failed: {0}")]
    Encode(#[from] gif::EncodingError),
}

/// The frames as a GIF that loops for ever (one frame: a still GIF).
pub fn encode_gif(frames: &[RgbaImage], fps: u32) -> Result<Vec<u8>, GifError> {
    let Some(first) = frames.first() else {
        return Ok(Vec::new());
    };
    let (Ok(width), Ok(height)) = (u16::try_from(first.width()), u16::try_from(first.height()))
    else {
        return Err(GifError::TooLarge(first.width(), first.height()));
    };
    let mut palette = Palette::learn(frames);
    let mut bytes = Vec::new();
    {
        let mut encoder = gif::Encoder::new(&mut bytes, width, height, &palette.rgb())?;
        if frames.len() > 1 {
            encoder.set_repeat(gif::Repeat::Infinite)?;
        }
        for frame in frames {
            let mut out = gif::Frame::from_indexed_pixels(
                width,
                height,
                palette.indices(frame),
                palette.transparent,
            );
            out.delay = gif_delay(fps);
            encoder.write_frame(&out)?;
        }
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frames() -> Vec<RgbaImage> {
        // A figure's few hues, moving from frame to frame.
        let hues = [
            [255, 255, 255],
            [213, 94, 0],
            [0, 158, 115],
            [0, 114, 178],
            [34, 34, 34],
        ];
        (0..3u32)
            .map(|i| {
                RgbaImage::from_fn(64, 48, |x, y| {
                    let [r, g, b] = hues[((x / 8 + y / 8 + i) % 5) as usize];
                    image::Rgba([r, g, b, 255])
                })
            })
            .collect()
    }

    #[test]
    fn apng_has_the_frames_and_delay_asked_for() {
        let bytes = encode_apng(&frames(), 12, &[]).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
        let reader = decoder.read_info().unwrap();
        let control = reader.info().animation_control.unwrap();
        assert_eq!(control.num_frames, 3);
        assert_eq!(control.num_plays, 0);
        let fc = reader.info().frame_control.unwrap();
        assert_eq!((fc.delay_num, fc.delay_den), (1, 12));
    }

    #[test]
    fn gif_keeps_its_frames_and_colours() {
        let frames = frames();
        let bytes = encode_gif(&frames, 10).unwrap();
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(std::io::Cursor::new(&bytes)).unwrap();
        let mut count = 0;
        while let Some(frame) = decoder.read_next_frame().unwrap() {
            assert_eq!(frame.delay, 10);
            let original = &frames[count];
            for (got, want) in frame.buffer.chunks(4).zip(original.pixels()) {
                for c in 0..3 {
                    assert!((i32::from(got[c]) - i32::from(want.0[c])).abs() <= 12);
                }
            }
            count += 1;
        }
        assert_eq!(count, 3);
        assert_eq!(gif_delay(60), 2);
        assert_eq!(gif_delay(20), 5);
    }

    #[test]
    fn transparent_pixels_stay_transparent() {
        let frame = RgbaImage::from_fn(4, 4, |x, _| {
            image::Rgba(if x < 2 {
                [0, 0, 0, 0]
            } else {
                [200, 10, 10, 255]
            })
        });
        let bytes = encode_gif(&[frame], 10).unwrap();
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(std::io::Cursor::new(&bytes)).unwrap();
        let frame = decoder.read_next_frame().unwrap().unwrap();
        assert_eq!(frame.buffer[3], 0);
        assert_eq!(frame.buffer[4 * 3 + 3], 255);
    }
}
