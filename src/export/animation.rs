//! Animations as files: the frames of `--animate`, encoded one by one as they are rendered
//! (on a second thread, so a long animation is never held in memory whole), as an animated
//! PNG (APNG) or a GIF. The GIF takes one palette for every frame: the figure's own colours
//! exactly, and the rest learned (NeuQuant) from the still figure, whose pixels sampled
//! once each and whose every distinct colour weigh alike, so thin lines' saturated hues
//! count as much as the large pale areas.

use super::frame_diff::{PixelRect, changed_rect, crop};
use super::png::{ApngTiming, encode_frames};
use crate::figure_format::Timing;
use image::RgbaImage;

/// The APNG's frame delay for `fps` frames a second: exactly 1/fps seconds.
pub fn apng_delay(fps: u32) -> (u16, u16) {
    (1, fps.clamp(1, 60) as u16)
}

/// The APNG's timing: 1/fps a frame, the last held `hold` seconds (in milliseconds; never
/// shorter than a frame), played `loops` times.
pub fn apng_timing(timing: Timing) -> ApngTiming {
    let frame = 1.0 / f64::from(timing.fps.clamp(1, 60));
    let last_ms = (timing.hold.max(frame) * 1000.0).round().min(65535.0) as u16;
    ApngTiming {
        delay: apng_delay(timing.fps),
        last: (last_ms, 1000),
        plays: timing.loops,
    }
}

/// The GIF's delay for its last frame, in hundredths of a second: `hold`, never shorter
/// than a frame.
fn gif_last_delay(timing: Timing) -> u16 {
    ((timing.hold * 100.0).round() as u16).max(gif_delay(timing.fps))
}

/// GIF's loop count: NETSCAPE's number is the plays after the first (0 for ever), and a GIF
/// played once has none.
fn gif_repeat(loops: u32) -> Option<gif::Repeat> {
    match loops {
        0 => Some(gif::Repeat::Infinite),
        1 => None,
        n => Some(gif::Repeat::Finite(
            u16::try_from(n - 1).unwrap_or(u16::MAX),
        )),
    }
}

/// The GIF's frame delay for `fps`, in hundredths of a second (GIF's unit), at least 2:
/// viewers slow anything faster to a tenth of a second.
pub fn gif_delay(fps: u32) -> u16 {
    ((100.0 / f64::from(fps.max(1))).round() as u16).max(2)
}

/// A palette of at most 256 colours for all frames, and the index of each colour.
pub struct Palette {
    /// The colours, `[r, g, b]`; the transparent index (if any) comes after them.
    colors: Vec<[u8; 3]>,
    /// The index of transparent pixels, for a figure on a transparent background.
    transparent: Option<u8>,
    /// For an opaque figure, the index (shown transparent) of a pixel that did not change
    /// since the frame before, which stays on show beneath: such runs cost LZW little.
    unchanged: Option<u8>,
    /// Colours already looked up, by a hash of the colour: (colour + 1, index), 0 empty.
    cache: Vec<(u32, u8)>,
}

impl Palette {
    /// Entries of the lookup cache (a power of two).
    const CACHE: usize = 1 << 18;

    /// The most pixels the learned part of the palette is learned from.
    const SAMPLES: usize = 25_000;

    /// `key_colors` (the figure's own hues, drawn solid in the middle of its lines) are
    /// kept exactly; the rest of the palette is learned (NeuQuant) from `frames`.
    pub fn learn(frames: &[&RgbaImage], key_colors: &[[u8; 3]]) -> Palette {
        let total: usize = frames.iter().map(|f| f.pixels().len()).sum();
        let stride = total.div_ceil(Self::SAMPLES).max(1);
        let transparent = frames.iter().any(|f| f.pixels().any(|p| p.0[3] < 128));
        let mut pixels = Vec::new();
        // One bit for each of the 2^24 colours: whether it is in the sample yet.
        let mut seen = vec![0u64; 1 << 18];
        for frame in frames {
            for (i, p) in frame.pixels().enumerate() {
                let [r, g, b, a] = p.0;
                if a < 128 {
                    continue;
                }
                let color = usize::from(r) << 16 | usize::from(g) << 8 | usize::from(b);
                let (word, bit) = (color >> 6, 1u64 << (color & 63));
                let new = seen[word] & bit == 0;
                seen[word] |= bit;
                if i % stride == 0 || new {
                    pixels.extend_from_slice(&[r, g, b, 255]);
                }
            }
        }
        let mut colors: Vec<[u8; 3]> = Vec::new();
        for key in key_colors.iter().take(64) {
            if !colors.contains(key) {
                colors.push(*key);
            }
        }
        // One entry for transparent pixels, or for unchanged ones in an opaque figure.
        let room = 255 - colors.len();
        if !pixels.is_empty() && room > 0 {
            let learned = color_quant::NeuQuant::new(1, room, &pixels);
            colors.extend(
                learned
                    .color_map_rgb()
                    .chunks_exact(3)
                    .map(|c| [c[0], c[1], c[2]]),
            );
        }
        if colors.is_empty() {
            colors.push([255, 255, 255]);
        }
        let reserved = colors.len() as u8;
        Palette {
            transparent: transparent.then_some(reserved),
            unchanged: (!transparent).then_some(reserved),
            colors,
            cache: vec![(0, 0); Self::CACHE],
        }
    }

    fn rgb(&self) -> Vec<u8> {
        let mut rgb: Vec<u8> = self.colors.iter().flatten().copied().collect();
        // A GIF palette has a power-of-two size, the reserved entry included.
        let entries = (self.colors.len() + 1).next_power_of_two().max(2);
        rgb.resize(entries * 3, 0);
        rgb
    }

    /// The palette entry nearest to `color` (squared distance, weighted as the eye weighs
    /// the channels).
    fn nearest(colors: &[[u8; 3]], color: [u8; 3]) -> u8 {
        let distance = |c: &[u8; 3]| {
            let d = |i: usize| i32::from(c[i]) - i32::from(color[i]);
            2 * d(0) * d(0) + 4 * d(1) * d(1) + 3 * d(2) * d(2)
        };
        colors
            .iter()
            .enumerate()
            .min_by_key(|(_, c)| distance(c))
            .map_or(0, |(i, _)| i as u8)
    }

    /// The palette index of an opaque colour, through the cache.
    fn lookup(&mut self, rgb: [u8; 3]) -> u8 {
        let key = u32::from_le_bytes([rgb[0], rgb[1], rgb[2], 0]) + 1;
        let slot = (key.wrapping_mul(0x9E37_79B1) >> (32 - Self::CACHE.trailing_zeros())) as usize;
        let (stored, index) = self.cache[slot];
        if stored == key {
            return index;
        }
        let index = Self::nearest(&self.colors, rgb);
        self.cache[slot] = (key, index);
        index
    }

    /// The palette index of each RGBA pixel; with `before` (the same pixels in the frame
    /// before), `unchanged` where a pixel is as it was.
    fn indices(&mut self, rgba: &[u8], before: Option<&[u8]>) -> Vec<u8> {
        let unchanged = before.zip(self.unchanged);
        let mut out = Vec::with_capacity(rgba.len() / 4);
        // Most pixels repeat their left neighbour: look those up once.
        let (mut last, mut index) = (None, 0);
        for (i, p) in rgba.chunks_exact(4).enumerate() {
            if let Some((before, same)) = unchanged
                && before[i * 4..i * 4 + 4] == *p
            {
                out.push(same);
                continue;
            }
            let pixel = [p[0], p[1], p[2], p[3]];
            if last != Some(pixel) {
                index = match self.transparent {
                    Some(transparent) if pixel[3] < 128 => transparent,
                    _ => self.lookup([pixel[0], pixel[1], pixel[2]]),
                };
                last = Some(pixel);
            }
            out.push(index);
        }
        out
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

/// The frames as a GIF timed by `timing` (one frame: a still GIF), with `key_colors`
/// exactly in its palette (learned from all the frames), and `description` as its comment.
pub fn encode_gif(
    frames: &[RgbaImage],
    timing: Timing,
    key_colors: &[[u8; 3]],
    description: Option<&str>,
) -> Result<Vec<u8>, GifError> {
    let mut out = Vec::new();
    let Some(first) = frames.first() else {
        return Ok(out);
    };
    let palette = Palette::learn(&frames.iter().collect::<Vec<_>>(), key_colors);
    let size = [first.width(), first.height()];
    encode_gif_frames(
        frames.iter().cloned(),
        size,
        timing,
        palette,
        description,
        &mut out,
    )?;
    Ok(out)
}

/// Frames of `size` into `out` as a GIF in `palette`, each written as it arrives, each after
/// the first as the rectangle that changed; more than one timed by `timing`. The figure's
/// `description` goes in a comment extension, where GIF keeps text.
pub fn encode_gif_frames(
    frames: impl IntoIterator<Item = RgbaImage>,
    size: [u32; 2],
    timing: Timing,
    mut palette: Palette,
    description: Option<&str>,
    out: &mut Vec<u8>,
) -> Result<(), GifError> {
    let (Ok(width), Ok(height)) = (u16::try_from(size[0]), u16::try_from(size[1])) else {
        return Err(GifError::TooLarge(size[0], size[1]));
    };
    let mut encoder = gif::Encoder::new(out, width, height, &palette.rgb())?;
    if let Some(text) = description {
        encoder.write_raw_extension(gif::Extension::Comment.into(), &[text.as_bytes()])?;
    }
    let mut frames = frames.into_iter().peekable();
    let mut previous: Option<RgbaImage> = None;
    while let Some(frame) = frames.next() {
        let last = frames.peek().is_none();
        if let (None, false, Some(repeat)) = (&previous, last, gif_repeat(timing.loops)) {
            encoder.set_repeat(repeat)?;
        }
        let rect = match &previous {
            None => PixelRect {
                x: 0,
                y: 0,
                width: size[0],
                height: size[1],
            },
            Some(before) => changed_rect(before, &frame),
        };
        let before = previous.as_ref().map(|b| crop(b, rect));
        let indices = palette.indices(&crop(&frame, rect), before.as_deref());
        let see_through = match before {
            Some(_) => palette.unchanged.or(palette.transparent),
            None => palette.transparent,
        };
        // A rectangle of a GIF no wider than 65535 fits its u16 fields.
        let mut out = gif::Frame::from_indexed_pixels(
            rect.width as u16,
            rect.height as u16,
            indices,
            see_through,
        );
        (out.left, out.top) = (rect.x as u16, rect.y as u16);
        out.dispose = gif::DisposalMethod::Keep;
        out.delay = if last && previous.is_some() {
            gif_last_delay(timing)
        } else {
            gif_delay(timing.fps)
        };
        encoder.write_frame(&out)?;
        previous = Some(frame);
    }
    Ok(())
}

/// An animation's encoder, fed frame by frame.
pub enum FrameFormat {
    Apng {
        text: Vec<(&'static str, String)>,
    },
    /// A GIF whose palette is learned (on the encoder's thread) from `still` and keeps
    /// `key_colors`, with the figure's description as its comment.
    Gif {
        still: RgbaImage,
        key_colors: Vec<[u8; 3]>,
        description: String,
    },
}

/// Encodes `count` frames of `size` from `frames` in `format` into `out`.
pub fn encode_animation(
    format: FrameFormat,
    frames: impl IntoIterator<Item = RgbaImage>,
    count: u32,
    size: [u32; 2],
    timing: Timing,
    out: &mut Vec<u8>,
) -> Result<(), super::ExportError> {
    match format {
        FrameFormat::Apng { text } => {
            encode_frames(frames, count, size, Some(apng_timing(timing)), &text, out)?
        }
        FrameFormat::Gif {
            still,
            key_colors,
            description,
        } => {
            let palette = Palette::learn(&[&still], &key_colors);
            encode_gif_frames(frames, size, timing, palette, Some(&description), out)?
        }
    }
    Ok(())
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

    fn timing(fps: u32, hold: f64, loops: u32) -> Timing {
        Timing { fps, hold, loops }
    }

    #[test]
    fn apng_has_the_frames_delay_hold_and_plays_asked_for() {
        let mut bytes = Vec::new();
        let format = FrameFormat::Apng { text: Vec::new() };
        encode_animation(
            format,
            frames(),
            3,
            [64, 48],
            timing(12, 2.5, 3),
            &mut bytes,
        )
        .unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(&bytes));
        let mut reader = decoder.read_info().unwrap();
        let control = reader.info().animation_control.unwrap();
        assert_eq!(control.num_frames, 3);
        assert_eq!(control.num_plays, 3);
        let mut delays = Vec::new();
        let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
        while reader.next_frame(&mut buffer).is_ok() {
            let fc = reader.info().frame_control.unwrap();
            delays.push((fc.delay_num, fc.delay_den));
        }
        assert_eq!(
            delays,
            [(1, 12), (1, 12), (2500, 1000)],
            "the last frame held 2.5 s"
        );
        // A hold shorter than a frame is a frame.
        assert_eq!(apng_timing(timing(10, 0.0, 0)).last, (100, 1000));
    }

    #[test]
    fn gif_holds_its_last_frame_plays_as_often_as_asked_and_says_what_it_shows() {
        let frames = frames();
        let gif = |t: Timing| encode_gif(&frames, t, &[], Some("A test figure")).unwrap();
        let read = |bytes: &[u8]| {
            let mut options = gif::DecodeOptions::new();
            options.set_color_output(gif::ColorOutput::RGBA);
            let mut decoder = options.read_info(std::io::Cursor::new(bytes)).unwrap();
            let mut delays = Vec::new();
            while let Some(frame) = decoder.read_next_frame().unwrap() {
                delays.push(frame.delay);
            }
            (delays, decoder.repeat())
        };
        let (delays, repeat) = read(&gif(timing(10, 2.0, 0)));
        assert_eq!(delays, [10, 10, 200]);
        assert_eq!(repeat, gif::Repeat::Infinite);
        assert_eq!(
            read(&gif(timing(10, 2.0, 3))).1,
            gif::Repeat::Finite(2),
            "3 plays"
        );
        assert_eq!(
            read(&gif(timing(10, 2.0, 1))).1,
            gif::Repeat::Finite(0),
            "once"
        );
        let bytes = gif(timing(10, 2.0, 0));
        let comment = bytes.windows(13).any(|w| w == b"A test figure");
        assert!(comment, "the description is in the GIF");
    }

    #[test]
    fn gif_keeps_its_frames_and_colours() {
        let frames = frames();
        let bytes = encode_gif(&frames, timing(10, 0.0, 0), &[[213, 94, 0]], None).unwrap();
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(std::io::Cursor::new(&bytes)).unwrap();
        let mut count = 0;
        while let Some(frame) = decoder.read_next_frame().unwrap() {
            assert_eq!(frame.delay, 10);
            let original = &frames[count];
            for (got, want) in frame.buffer.chunks(4).zip(original.pixels()) {
                if want.0[..3] == [213, 94, 0] {
                    assert_eq!(got[..3], want.0[..3], "a key colour is kept exactly");
                }
                for (g, w) in got.iter().zip(want.0).take(3) {
                    assert!(g.abs_diff(w) <= 12);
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
        let bytes = encode_gif(&[frame], timing(10, 0.0, 0), &[], None).unwrap();
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::RGBA);
        let mut decoder = options.read_info(std::io::Cursor::new(&bytes)).unwrap();
        let frame = decoder.read_next_frame().unwrap().unwrap();
        assert_eq!(frame.buffer[3], 0);
        assert_eq!(frame.buffer[4 * 3 + 3], 255);
    }
}
