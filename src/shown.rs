//! How numbers and typed text are shown to people: short numbers in error messages, typed
//! text quoted and cut short, angles in the user's unit at a chosen precision, degrees in
//! labels. A leaf: it uses nothing of the crate.

/// A number as an error message shows it: as typed where short, in e-notation where huge or
/// tiny (never 309 digits).
pub fn shown_number(value: f64) -> String {
    let magnitude = value.abs();
    if value != 0.0 && !(1e-4..1e9).contains(&magnitude) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// A piece of typed text as an error message quotes it: control characters (a line break,
/// say) escaped, so the message stays one line, and cut short where long.
pub fn shown_text(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            escaped.extend(c.escape_default());
        } else {
            escaped.push(c);
        }
    }
    cut_to(&escaped, 40)
}

/// A path as an error message quotes it (as `shown_text`).
pub fn shown_path(path: &std::path::Path) -> String {
    shown_text(&path.to_string_lossy())
}

/// `text`, cut after `most` characters (saying how long it was).
pub fn cut_to(text: &str, most: usize) -> String {
    match text.char_indices().nth(most) {
        None => text.to_string(),
        Some((cut, _)) => format!("{}… ({} characters)", &text[..cut], text.chars().count()),
    }
}

/// Degrees at the edges (the default), or radians.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngleUnit {
    #[default]
    Degrees,
    Radians,
}

impl AngleUnit {
    pub fn from_radians_flag(radians: bool) -> AngleUnit {
        if radians {
            AngleUnit::Radians
        } else {
            AngleUnit::Degrees
        }
    }

    /// An angle in this unit, to radians.
    pub fn to_radians(self, value: f64) -> f64 {
        match self {
            AngleUnit::Degrees => value.to_radians(),
            AngleUnit::Radians => value,
        }
    }

    /// An angle in radians, to this unit.
    pub fn from_radians(self, radians: f64) -> f64 {
        match self {
            AngleUnit::Degrees => radians.to_degrees(),
            AngleUnit::Radians => radians,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            AngleUnit::Degrees => "degrees",
            AngleUnit::Radians => "radians",
        }
    }

    pub fn symbol(self) -> &'static str {
        match self {
            AngleUnit::Degrees => "°",
            AngleUnit::Radians => " rad",
        }
    }

    /// An angle given in radians, shown in this unit with `decimals` decimals: "30.00°",
    /// "0.5236 rad".
    pub fn show(self, radians: f64, decimals: usize) -> String {
        fixed(self.from_radians(radians), decimals) + self.symbol()
    }

    /// The same, but an angle near and not at a singular place (0°, ±90°, 180°, 360°, where
    /// the formulas break) gets the decimals that show it is not there, up to ten: 179.9999°
    /// beside a figure that says so, not 180.00°. Rounding noise (below 1e-9 rad) is at it.
    pub fn show_near_singular(self, radians: f64, decimals: usize) -> String {
        let quarter = std::f64::consts::FRAC_PI_2;
        let off = (radians - (radians / quarter).round() * quarter).abs();
        let mut decimals = decimals;
        while off > 1e-9
            && decimals < 10
            && self.from_radians(off) < 0.5 * 10f64.powi(-(decimals as i32))
        {
            decimals += 1;
        }
        self.show(radians, decimals)
    }
}

/// A number with `decimals` decimals, and no "-0.00".
pub fn fixed(value: f64, decimals: usize) -> String {
    let text = format!("{value:.decimals$}");
    if text
        .trim_start_matches('-')
        .bytes()
        .all(|b| b == b'0' || b == b'.')
    {
        text.trim_start_matches('-').to_string()
    } else {
        text
    }
}

/// A difference that is zero up to rounding, for a reader: "0" where it is exactly zero
/// (not "0.0e0"), else in e-notation with two digits ("1.1e-16").
pub fn residual(value: f64) -> String {
    if value == 0.0 {
        "0".into()
    } else {
        format!("{value:.1e}")
    }
}

/// Degrees for a label, with no needless decimals and a true minus sign: 30°, 98.4°, −60°.
/// An angle near but not at one of the singular places (0°, ±90°, 180°, where the formulas
/// break) gets the decimals that show it is not there: 179.9999°, not 180°.
pub fn degrees_label(radians: f64) -> String {
    true_minus(&degrees_label_ascii(radians))
}

/// "-0.5" as "−0.5": a hyphen before a digit becomes the minus sign (U+2212), as a textbook
/// sets it. Text for the command line and JSON keeps the ASCII hyphen.
pub fn true_minus(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '-' && chars.peek().is_some_and(|n| n.is_ascii_digit()) {
            out.push('−');
        } else {
            out.push(c);
        }
    }
    out
}

/// Whether `text` writes a minus as a hyphen ("-0.5"), or as the true minus ("−0.5").
pub fn minus_signs(text: &str) -> (bool, bool) {
    let chars: Vec<char> = text.chars().collect();
    let before_digit = |sign: char| {
        chars
            .windows(2)
            .any(|w| w[0] == sign && w[1].is_ascii_digit())
    };
    (before_digit('-'), before_digit('−'))
}

fn degrees_label_ascii(radians: f64) -> String {
    let deg = radians.to_degrees();
    let rounded = (deg * 10.0).round() / 10.0;
    let singular = [0.0, 90.0, -90.0, 180.0, -180.0].contains(&rounded);
    if singular && (deg - rounded).abs() > 1e-9 {
        for decimals in 2..=9 {
            let text = format!("{deg:.decimals$}");
            if text.parse::<f64>().is_ok_and(|v| v != rounded) {
                return format!("{}°", text.trim_end_matches('0'));
            }
        }
    }
    if (rounded - rounded.round()).abs() < 1e-9 {
        format!("{}°", rounded.round() as i64)
    } else {
        format!("{rounded:.1}°")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn readouts_near_a_singular_angle_say_they_are_not_at_it() {
        let show = |deg: f64| AngleUnit::Degrees.show_near_singular(deg.to_radians(), 2);
        assert_eq!(show(179.9999), "179.9999°");
        assert_eq!(show(0.0001), "0.0001°");
        assert_eq!(show(180.0), "180.00°");
        assert_eq!(show(45.004), "45.00°");
        assert_eq!(
            show(90.0 - 1e-13),
            "90.00°",
            "rounding noise is at the lock"
        );
    }

    #[test]
    fn labels_near_a_singular_angle_say_they_are_not_at_it() {
        let label = |deg: f64| degrees_label(deg.to_radians());
        assert_eq!(label(179.9999), "179.9999°");
        assert_eq!(label(0.0001), "0.0001°");
        assert_eq!(label(-89.99), "−89.99°");
        assert_eq!(label(-60.0), "−60°", "a true minus");
        assert_eq!(true_minus("x-ray, -0.5, e-16"), "x-ray, −0.5, e−16");
        assert_eq!(label(180.0), "180°");
        assert_eq!(label(90.0 - 1e-13), "90°", "rounding is not a distance");
        assert_eq!(label(98.4211), "98.4°");
        assert_eq!(label(45.0), "45°");
    }

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(shown_number(95.0), "95");
        assert_eq!(shown_number(-0.5), "-0.5");
        assert_eq!(shown_number(0.0), "0");
        assert_eq!(shown_number(1e308), "1e308");
        assert_eq!(shown_number(-2.5e-300), "-2.5e-300");
        assert!(shown_number(f64::MAX).len() < 30);
    }

    #[test]
    fn fixed_numbers_have_no_negative_zero() {
        assert_eq!(fixed(-0.0000001, 6), "0.000000");
        assert_eq!(fixed(-0.5, 2), "-0.50");
        assert_eq!(
            AngleUnit::Degrees.show(std::f64::consts::FRAC_PI_6, 2),
            "30.00°"
        );
        assert_eq!(AngleUnit::Radians.show(0.5, 4), "0.5000 rad");
    }

    #[test]
    fn long_text_in_messages_is_cut() {
        assert_eq!(shown_text("abc"), "abc");
        assert_eq!(shown_text("a\nb\u{2}"), "a\\nb\\u{2}");
        let shown = shown_text(&"9".repeat(400));
        assert!(
            shown.ends_with("… (400 characters)") && shown.chars().count() < 60,
            "{shown}"
        );
        assert_eq!(
            shown_text(&"θ".repeat(41)).chars().count(),
            40 + "… (41 characters)".chars().count()
        );
    }

    #[test]
    fn degree_labels_read_well() {
        assert_eq!(degrees_label(30f64.to_radians()), "30°");
        assert_eq!(degrees_label(98.421f64.to_radians()), "98.4°");
        assert_eq!(degrees_label(0.0), "0°");
    }
}
