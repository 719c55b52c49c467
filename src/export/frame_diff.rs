//! What changed between two frames of an animation: the smallest rectangle holding every
//! pixel that differs, so each frame after the first is stored as that rectangle alone
//! (APNG and GIF both place a frame's rectangle over the one before).

use image::RgbaImage;

/// A rectangle of pixels: left, top, width, height.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    pub x: u32,
    pub y: u32,
    pub width: u32,
    pub height: u32,
}

/// The smallest rectangle holding every pixel where `next` differs from `previous` (frames
/// of one size); a single pixel when nothing changed, since a frame must hold one.
pub fn changed_rect(previous: &RgbaImage, next: &RgbaImage) -> PixelRect {
    let width = next.width() as usize;
    let rows_differ = |y: usize| {
        let row = y * width * 4..(y + 1) * width * 4;
        previous.as_raw()[row.clone()] != next.as_raw()[row]
    };
    let height = next.height() as usize;
    let Some(top) = (0..height).find(|&y| rows_differ(y)) else {
        return PixelRect {
            x: 0,
            y: 0,
            width: 1,
            height: 1,
        };
    };
    let bottom = (top..height).rev().find(|&y| rows_differ(y)).unwrap_or(top);
    let (mut left, mut right) = (width, 0);
    for y in top..=bottom {
        let span = y * width * 4..(y + 1) * width * 4;
        let (a, b) = (&previous.as_raw()[span.clone()], &next.as_raw()[span]);
        let differs = |x: usize| a[x * 4..x * 4 + 4] != b[x * 4..x * 4 + 4];
        if let Some(first) = (0..left.min(width)).find(|&x| differs(x)) {
            left = first;
        }
        if let Some(last) = (right..width).rev().find(|&x| differs(x)) {
            right = last;
        }
    }
    let right = right.max(left);
    PixelRect {
        x: left as u32,
        y: top as u32,
        width: (right - left + 1) as u32,
        height: (bottom - top + 1) as u32,
    }
}

/// The pixels of `rect`, row by row, as RGBA bytes.
pub fn crop(image: &RgbaImage, rect: PixelRect) -> Vec<u8> {
    let width = image.width() as usize;
    let mut out = Vec::with_capacity((rect.width * rect.height * 4) as usize);
    for y in rect.y..rect.y + rect.height {
        let start = (y as usize * width + rect.x as usize) * 4;
        out.extend_from_slice(&image.as_raw()[start..start + rect.width as usize * 4]);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rectangle_holds_exactly_what_changed() {
        let previous = RgbaImage::from_pixel(10, 8, image::Rgba([255, 255, 255, 255]));
        let mut next = previous.clone();
        next.put_pixel(3, 2, image::Rgba([0, 0, 0, 255]));
        next.put_pixel(6, 5, image::Rgba([0, 0, 0, 255]));
        let rect = changed_rect(&previous, &next);
        assert_eq!(
            rect,
            PixelRect {
                x: 3,
                y: 2,
                width: 4,
                height: 4
            }
        );
        let pixels = crop(&next, rect);
        assert_eq!(pixels.len(), 4 * 4 * 4);
        assert_eq!(&pixels[..4], &[0, 0, 0, 255]);
        assert_eq!(changed_rect(&previous, &previous).width, 1);
    }
}
