//! `--width`: the printed width of a vector figure as a TeX length (`8cm`, `80mm`, `3.5in`,
//! `240pt`, `170bp`), parsed and checked here; the writers take it in the unit they need.

use super::{InputError, shown_text};

/// A unit of length that TeX, and (but for TeX's `pt`) CSS, know.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LengthUnit {
    Cm,
    Mm,
    In,
    /// TeX's point, 1/72.27 in.
    Pt,
    /// The big (PostScript, PDF) point, 1/72 in: CSS's `pt`.
    Bp,
}

impl LengthUnit {
    const ALL: [(&'static str, LengthUnit); 5] = [
        ("cm", LengthUnit::Cm),
        ("mm", LengthUnit::Mm),
        ("in", LengthUnit::In),
        ("pt", LengthUnit::Pt),
        ("bp", LengthUnit::Bp),
    ];

    fn name(self) -> &'static str {
        LengthUnit::ALL
            .iter()
            .find(|(_, u)| *u == self)
            .map_or("", |(n, _)| n)
    }

    /// Big points in one of this unit.
    fn big_points(self) -> f64 {
        match self {
            LengthUnit::Cm => 72.0 / 2.54,
            LengthUnit::Mm => 7.2 / 2.54,
            LengthUnit::In => 72.0,
            LengthUnit::Pt => 72.0 / 72.27,
            LengthUnit::Bp => 1.0,
        }
    }
}

/// A printed width, as `--width` gives it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PrintWidth {
    pub value: f64,
    pub unit: LengthUnit,
}

/// The widest a figure may be printed: 200 in, the largest PDF page (TeX's largest length
/// is 16383 pt, about 226 in).
const MOST_BIG_POINTS: f64 = 14_400.0;

impl PrintWidth {
    /// Parses `text` (a positive number and a unit, e.g. `8cm`); `label` names the input.
    pub fn parse(label: &str, text: &str) -> Result<PrintWidth, InputError> {
        let trimmed = text.trim();
        let bad = |why: &str| InputError::invalid(label, format!("'{}' {why}", shown_text(text)));
        let split = trimmed
            .find(|c: char| c.is_ascii_alphabetic())
            .unwrap_or(trimmed.len());
        let (number, unit) = trimmed.split_at(split);
        let unit = LengthUnit::ALL
            .iter()
            .find(|(name, _)| name.eq_ignore_ascii_case(unit.trim()))
            .map(|(_, u)| *u)
            .ok_or_else(|| {
                bad("is not a length: give a number and cm, mm, in, pt or bp, e.g. 8cm")
            })?;
        let value: f64 = number
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| bad("is not a length: give a number before the unit, e.g. 8cm"))?;
        if value <= 0.0 {
            return Err(bad("is not a width: give more than 0"));
        }
        let width = PrintWidth { value, unit };
        if width.big_points() > MOST_BIG_POINTS {
            return Err(bad("is wider than 200in, the largest PDF page"));
        }
        Ok(width)
    }

    /// The width in big points (1/72 in), the PDF's unit.
    pub fn big_points(&self) -> f64 {
        self.value * self.unit.big_points()
    }

    /// The width as a TeX length, `8cm`.
    pub fn tex(&self) -> String {
        format!(
            "{}{}",
            crate::export::decimal(self.value, 4),
            self.unit.name()
        )
    }

    /// `factor` times the width as a CSS length, in the unit given where CSS has it (TeX's
    /// `pt` as `px`, CSS's `pt` being TeX's `bp`).
    pub fn css(&self, factor: f64) -> String {
        let (value, unit) = match self.unit {
            LengthUnit::Pt => (self.big_points() * factor * 96.0 / 72.0, "px"),
            LengthUnit::Bp => (self.value * factor, "pt"),
            other => (self.value * factor, other.name()),
        };
        format!("{}{unit}", crate::export::decimal(value, 4))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_in_every_unit() {
        let width = |t: &str| PrintWidth::parse("--width", t).unwrap();
        assert!((width("8cm").big_points() - 226.7717).abs() < 1e-3);
        assert!((width(" 80 mm ").big_points() - 226.7717).abs() < 1e-3);
        assert_eq!(width("3.5in").big_points(), 252.0);
        assert_eq!(width("240pt").tex(), "240pt");
        assert_eq!(width("240pt").css(1.0), "318.8045px");
        assert_eq!(width("170bp").css(0.5), "85pt");
        assert_eq!(width("8cm").css(0.75), "6cm");
    }

    #[test]
    fn bad_widths_name_the_flag() {
        for text in [
            "0cm",
            "-3cm",
            "8furlongs",
            "cm",
            "nan",
            "",
            "8",
            "infcm",
            "1000in",
        ] {
            let err = PrintWidth::parse("--width", text).unwrap_err().to_string();
            assert!(err.starts_with("--width: '"), "{text}: {err}");
        }
    }
}
