//! The figure's colours: the Okabe–Ito palette, which viewers with any common colour-vision
//! deficiency can tell apart, with line style (solid for the base frame, dashed for the
//! rotated one) as a second cue.

use super::Rgba;

/// The sRGB transfer function, inverted: an encoded value in [0, 1] to linear light.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// The sRGB transfer function: linear light (clamped to [0, 1]) to an encoded value.
pub fn linear_to_srgb(c: f32) -> f32 {
    let c = c.clamp(0.0, 1.0);
    if c <= 0.0031308 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// An sRGB colour given as `0xRRGGBB`, as linear RGBA.
pub fn srgb(hex: u32) -> Rgba {
    let channel = |shift: u32| srgb_to_linear(((hex >> shift) & 0xff) as f32 / 255.0);
    [channel(16), channel(8), channel(0), 1.0]
}

/// A linear RGBA colour as 8-bit sRGB with straight alpha.
pub fn srgb8(c: Rgba) -> [u8; 4] {
    let encode = |v: f32| (linear_to_srgb(v) * 255.0 + 0.5) as u8;
    [
        encode(c[0]),
        encode(c[1]),
        encode(c[2]),
        (c[3].clamp(0.0, 1.0) * 255.0 + 0.5) as u8,
    ]
}

/// A linear RGBA colour as an sRGB hex triple, `RRGGBB` (the alpha left out).
pub fn srgb_hex(c: Rgba) -> String {
    let [r, g, b, _] = srgb8(c);
    format!("{r:02X}{g:02X}{b:02X}")
}

/// WCAG 2.1's relative luminance of an 8-bit sRGB colour.
pub fn relative_luminance([r, g, b]: [u8; 3]) -> f64 {
    let channel = |c: u8| f64::from(srgb_to_linear(f32::from(c) / 255.0));
    0.2126 * channel(r) + 0.7152 * channel(g) + 0.0722 * channel(b)
}

/// WCAG 2.1's contrast ratio of two 8-bit sRGB colours, from 1 to 21.
pub fn contrast_ratio(a: [u8; 3], b: [u8; 3]) -> f64 {
    let (la, lb) = (relative_luminance(a), relative_luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// `top` at opacity `alpha` over `under`, blended in sRGB as egui and SVG viewers blend.
pub fn over_srgb(top: [u8; 3], alpha: f32, under: [u8; 3]) -> [u8; 3] {
    let mix = |t: u8, u: u8| (f32::from(t) * alpha + f32::from(u) * (1.0 - alpha) + 0.5) as u8;
    [
        mix(top[0], under[0]),
        mix(top[1], under[1]),
        mix(top[2], under[2]),
    ]
}

/// The least contrast a figure's text keeps against its background: WCAG 2.1 AA for text
/// under 24 px, with a margin for the blending's rounding.
pub const TEXT_CONTRAST: f64 = 4.8;

/// WCAG AA's least contrast for text: what every text keeps against whatever lies under it.
pub const WCAG_AA_TEXT: f64 = 4.5;

/// The contrast a text tone takes against the background, above `TEXT_CONTRAST` so that the
/// sphere's shading under a label's halo leaves it readable.
pub const TONE_CONTRAST: f64 = 5.0;

/// The same colour with another opacity.
pub fn with_alpha(color: Rgba, alpha: f32) -> Rgba {
    [color[0], color[1], color[2], alpha]
}

/// x and n (the first column of R): vermillion.
pub const X: u32 = 0xD55E00;
/// y and o: bluish green.
pub const Y: u32 = 0x009E73;
/// z and a: blue.
pub const Z: u32 = 0x0072B2;
/// The meridian arc and θ: orange.
pub const THETA: u32 = 0xE69F00;
/// The arc of latitude and φ: reddish purple.
pub const PHI: u32 = 0xCC79A7;
/// The spin ψ about Q: sky blue.
pub const PSI: u32 = 0x56B4E9;
/// Euler's axis k and its sweep: near black.
pub const K: u32 = 0x222222;

/// Colours that depend on the background.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Theme {
    pub background: Rgba,
    pub ink: Rgba,
    pub grid: Rgba,
    pub equator: Rgba,
    pub sphere: Rgba,
    pub k: Rgba,
    /// Thin construction lines (radii, projections).
    pub construction: Rgba,
}

impl Theme {
    /// A palette hue as this background shows it: as it is on a light background, a third
    /// of the way to white on a dark one (the palette's blue is too dark to read on it).
    pub fn hue(&self, hex: u32) -> Rgba {
        let color = srgb(hex);
        if self.is_dark() {
            let lift = |c: f32| c + (1.0 - c) * 0.33;
            [lift(color[0]), lift(color[1]), lift(color[2]), color[3]]
        } else {
            color
        }
    }

    fn is_dark(&self) -> bool {
        self.background[3] > 0.0 && self.background[0] < 0.2
    }

    /// A hue as text: darker on a light background, lighter on a dark one, so thin glyphs
    /// keep the contrast of the thicker lines they label, and at least as far as the text
    /// keeps `TONE_CONTRAST` against the background (WCAG AA's 4.5:1 with room for the
    /// sphere's shading under a label): θ's orange and ψ's sky blue needed more than the
    /// 0.55 that suits the rest.
    pub fn text_tone(&self, color: Rgba) -> Rgba {
        let dark_background = self.is_dark();
        let background = if self.background[3] > 0.0 {
            self.background
        } else {
            [1.0; 4]
        };
        let toned = |strength: f32| {
            let tone = |c: f32| {
                if dark_background {
                    c + (1.0 - c) * strength
                } else {
                    c * (1.0 - strength)
                }
            };
            [tone(color[0]), tone(color[1]), tone(color[2]), color[3]]
        };
        let rgb = |c: Rgba| {
            let [r, g, b, _] = srgb8(c);
            [r, g, b]
        };
        let first = if dark_background { 0.35 } else { 0.45 };
        (0..=20)
            .map(|step| first + (0.95 - first) * step as f32 / 20.0)
            .map(toned)
            .find(|tone| contrast_ratio(rgb(*tone), rgb(background)) >= TONE_CONTRAST)
            .unwrap_or_else(|| toned(0.95))
    }

    pub fn light(transparent: bool) -> Theme {
        let mut background = srgb(0xFFFFFF);
        if transparent {
            background = [0.0; 4];
        }
        Theme {
            background,
            ink: srgb(0x1A1A1A),
            grid: srgb(0x9AA3B3),
            equator: srgb(0x5A6476),
            sphere: with_alpha(srgb(0xC9D6EA), 0.30),
            k: srgb(K),
            construction: srgb(0x707070),
        }
    }

    pub fn dark() -> Theme {
        Theme {
            background: srgb(0x15181E),
            ink: srgb(0xEDEDED),
            grid: srgb(0x5B6577),
            equator: srgb(0xA4ADBD),
            sphere: with_alpha(srgb(0x3C5478), 0.35),
            k: srgb(0xF0F0F0),
            construction: srgb(0xA0A0A0),
        }
    }
}
