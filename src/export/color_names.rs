//! The figure's colours named by what they mean (`eulerlab-theta`, `eulerlab-ink`, …) for the
//! TikZ and SVG writers, so a document or a stylesheet can restyle "the θ colour". A shade
//! derived from a named colour (a label's darker tone, a line dimmed behind the sphere) is
//! that colour mixed with black or white, as xcolor writes it (`eulerlab-theta!76!black`).

use crate::projected::{Projected, Shape, ShapeKind};
use crate::scene::Rgba;
use crate::scene::palette::{self, Theme, srgb_hex, srgb8};

/// A colour that means something, as the figure's theme shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NamedColor {
    pub name: &'static str,
    /// What it colours, for the README's table and the TikZ file's comments.
    pub meaning: &'static str,
    pub color: Rgba,
}

/// Every named colour of `theme`, the palette's hues first.
pub fn named_colors(theme: &Theme) -> Vec<NamedColor> {
    let named = |name, meaning, color| NamedColor {
        name,
        meaning,
        color,
    };
    vec![
        named(
            "eulerlab-x",
            "x and n (R's first column)",
            theme.hue(palette::X),
        ),
        named(
            "eulerlab-y",
            "y and o (R's second column)",
            theme.hue(palette::Y),
        ),
        named(
            "eulerlab-z",
            "z and a (R's third column)",
            theme.hue(palette::Z),
        ),
        named(
            "eulerlab-theta",
            "θ and the meridian arc",
            theme.hue(palette::THETA),
        ),
        named(
            "eulerlab-phi",
            "φ and the arc of latitude",
            theme.hue(palette::PHI),
        ),
        named(
            "eulerlab-psi",
            "ψ and its spin (about Q, or n under ZYX)",
            theme.hue(palette::PSI),
        ),
        named("eulerlab-k", "Euler's axis k and its sweep", theme.k),
        named("eulerlab-ink", "N, Q, their markers, captions", theme.ink),
        named("eulerlab-grid", "the sphere's grid", theme.grid),
        named("eulerlab-equator", "the equator", theme.equator),
        named("eulerlab-sphere", "the sphere's shading", theme.sphere),
        named(
            "eulerlab-construction",
            "construction lines (radii, projections)",
            theme.construction,
        ),
        named(
            "eulerlab-background",
            "the background, the labels' halos",
            theme.background,
        ),
    ]
}

/// A colour of the figure as a document names it.
#[derive(Clone, Debug, PartialEq)]
pub enum ColorRef {
    /// A named colour as it is.
    Named(&'static str),
    /// `percent` % of a named colour, the rest black (or white).
    Mix {
        name: &'static str,
        percent: u8,
        white: bool,
    },
    /// A colour that is no mix, by its sRGB hex, and the named colour it is a shade of (a
    /// line dimmed behind the sphere), if any.
    Own {
        hex: String,
        of: Option<&'static str>,
    },
}

impl ColorRef {
    /// The colour as xcolor writes it (`eulerlab-theta`, `eulerlab-theta!76!black`).
    pub fn xcolor(&self) -> String {
        match self {
            ColorRef::Named(name) => name.to_string(),
            ColorRef::Mix {
                name,
                percent,
                white,
            } => format!(
                "{name}!{percent}!{}",
                if *white { "white" } else { "black" }
            ),
            ColorRef::Own { hex, of } => match of {
                Some(name) => format!("{name}-shade-{hex}"),
                None => format!("eulerlab-{hex}"),
            },
        }
    }

    /// The named colour it is or derives from.
    pub fn name(&self) -> Option<&'static str> {
        match self {
            ColorRef::Named(name) | ColorRef::Mix { name, .. } => Some(name),
            ColorRef::Own { of, .. } => *of,
        }
    }

    /// The sRGB hex of a colour that must be defined, not mixed.
    pub fn own_hex(&self) -> Option<&str> {
        match self {
            ColorRef::Own { hex, .. } => Some(hex),
            _ => None,
        }
    }
}

/// The largest difference, in 8-bit sRGB, a mix may have from the shade it stands for: a
/// label's tone is darkened in linear light, which a mix in sRGB matches within 3.
const MIX_TOLERANCE: i32 = 6;

/// Names the colours of one figure.
pub struct Namer {
    theme: Theme,
    named: Vec<NamedColor>,
    sphere: Option<Shape>,
}

impl Namer {
    /// The namer for `figure`: its theme from its background, its sphere (which dims what
    /// it covers) from its shapes.
    pub fn for_figure(figure: &Projected) -> Namer {
        let dark = Theme::dark();
        let theme = if srgb_hex(figure.background) == srgb_hex(dark.background) {
            dark
        } else {
            Theme::light(figure.background[3] == 0.0)
        };
        Namer {
            named: named_colors(&theme),
            theme,
            sphere: figure
                .shapes
                .iter()
                .find(|s| matches!(s.kind, ShapeKind::Sphere { .. }))
                .cloned(),
        }
    }

    /// The named colours, as this figure's theme shows them.
    pub fn named(&self) -> &[NamedColor] {
        &self.named
    }

    /// A shape's colour: a named colour, a cone's shade of one, or either dimmed behind
    /// the sphere.
    pub fn shape(&self, shape: &Shape) -> ColorRef {
        let sphere = self.sphere.as_ref().filter(|_| shape.behind_sphere);
        let cone = matches!(shape.kind, ShapeKind::Polygon { .. });
        self.derived(shape.color, |base| {
            let base = if cone {
                let shade = crate::projected::CONE_SHADE;
                [base[0] * shade, base[1] * shade, base[2] * shade, base[3]]
            } else {
                base
            };
            match sphere {
                Some(sphere) => {
                    let mut covered = shape.clone();
                    covered.color = palette::with_alpha(base, shape.color[3]);
                    crate::projected::split::compensate_for_srgb_blending(&mut covered, sphere);
                    covered.color
                }
                None => base,
            }
        })
    }

    /// A label's colour: the tone of a named colour that labels take.
    pub fn text(&self, color: Rgba) -> ColorRef {
        self.derived(color, |base| self.theme.text_tone(base))
    }

    /// A colour used as it is (the background, a halo).
    pub fn plain(&self, color: Rgba) -> ColorRef {
        self.derived(color, |base| base)
    }

    /// `color` as the named colour that `shade` turns into it, then as a mix of that named
    /// colour; else as the named colour it is or is the closest mix of (a cone's darker
    /// shade), else its own.
    fn derived(&self, color: Rgba, shade: impl Fn(Rgba) -> Rgba) -> ColorRef {
        let target = rgb(color);
        let closest = || {
            self.named
                .iter()
                .filter_map(|n| Some((closest_mix(rgb(n.color), target)?.0, n)))
                .min_by_key(|(error, _)| *error)
                .map(|(_, n)| n)
        };
        let source = self
            .named
            .iter()
            .find(|n| rgb(shade(n.color)) == target)
            .or_else(closest);
        let Some(named) = source else {
            // Better no meaning than a wrong one.
            return ColorRef::Own {
                hex: srgb_hex(color),
                of: None,
            };
        };
        let base = rgb(named.color);
        if base == target {
            return ColorRef::Named(named.name);
        }
        match closest_mix(base, target) {
            Some((_, percent, white)) => ColorRef::Mix {
                name: named.name,
                percent,
                white,
            },
            None => ColorRef::Own {
                hex: srgb_hex(color),
                of: Some(named.name),
            },
        }
    }
}

fn rgb(color: Rgba) -> [u8; 3] {
    let [r, g, b, _] = srgb8(color);
    [r, g, b]
}

/// The percentage of `base` mixed with black or white (in sRGB, as xcolor mixes) that comes
/// closest to `target`, if within `MIX_TOLERANCE`: (the difference, the percentage, white).
fn closest_mix(base: [u8; 3], target: [u8; 3]) -> Option<(i32, u8, bool)> {
    let mut best: Option<(i32, u8, bool)> = None;
    for white in [false, true] {
        let other = if white { 255.0 } else { 0.0 };
        for percent in 0..=100u8 {
            let p = f64::from(percent) / 100.0;
            let error = base
                .iter()
                .zip(target)
                .map(|(b, t)| {
                    ((p * f64::from(*b) + (1.0 - p) * other).round() as i32 - i32::from(t)).abs()
                })
                .max()
                .unwrap_or(0);
            if best.is_none_or(|(e, ..)| error < e) {
                best = Some((error, percent, white));
            }
        }
    }
    best.filter(|(e, ..)| *e <= MIX_TOLERANCE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lecture_example_names_its_colours_by_meaning() {
        let figure = crate::projected::lecture_example();
        let namer = Namer::for_figure(&figure);
        let shapes: Vec<ColorRef> = figure.shapes.iter().map(|s| namer.shape(s)).collect();
        let unnamed: Vec<&ColorRef> = shapes.iter().filter(|c| c.name().is_none()).collect();
        assert!(unnamed.is_empty(), "{unnamed:?}");
        assert!(shapes.contains(&ColorRef::Named("eulerlab-theta")));
        assert!(shapes.contains(&ColorRef::Named("eulerlab-x")));
        let texts: Vec<ColorRef> = figure.texts.iter().map(|t| namer.text(t.color)).collect();
        assert!(
            texts.iter().all(|c| c.name().is_some()),
            "every label's tone is a named colour's: {texts:?}"
        );
        assert_eq!(
            namer.plain(figure.background),
            ColorRef::Named("eulerlab-background")
        );
    }

    #[test]
    fn mixes_are_as_xcolor_writes_them() {
        assert_eq!(
            closest_mix([200, 100, 0], [100, 50, 0]),
            Some((0, 50, false))
        );
        assert_eq!(closest_mix([0, 0, 0], [255, 255, 255]), Some((0, 0, true)));
        assert_eq!(closest_mix([255, 0, 0], [0, 255, 0]), None);
        let mix = ColorRef::Mix {
            name: "eulerlab-theta",
            percent: 76,
            white: false,
        };
        assert_eq!(mix.xcolor(), "eulerlab-theta!76!black");
    }
}
