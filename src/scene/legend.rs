//! The `legend` element: what each colour and line style of the figure means, one coloured
//! line per element shown, for the corner of the picture (PNG, vector figures, the window).

use super::construction::Construction;
use super::elements::{Element, ElementSet};
use super::palette::{self, Theme};
use super::{EULER_TURN, LegendEntry};

/// The legend's lines for the elements in `show` (none without `legend` or `labels`), in the
/// words of the construction drawn.
pub fn legend(show: ElementSet, construction: Construction, theme: &Theme) -> Vec<LegendEntry> {
    if !show.contains(Element::Legend) || !show.contains(Element::Labels) {
        return Vec::new();
    }
    // In the tones labels take, which read on the background (the raw hues of θ and ψ do
    // not, on white).
    let entry = |text: String, color| LegendEntry {
        text,
        color: theme.text_tone(color),
    };
    let mut out = Vec::new();
    if show.contains(Element::Axes) {
        out.push(entry("x, y, z: the fixed base frame".into(), theme.ink));
    }
    if show.contains(Element::Frame) {
        out.push(entry(
            "n, o, a (dashed): the rotated frame, R's columns, coloured as x, y, z".into(),
            theme.ink,
        ));
    }
    if show.contains(Element::Path) {
        out.push(entry(
            format!("θ: {}", construction.theta_words()),
            theme.hue(palette::THETA),
        ));
        out.push(entry(
            format!("φ: {}", construction.phi_words()),
            theme.hue(palette::PHI),
        ));
    }
    if show.contains(Element::Spin) {
        out.push(entry(
            format!("ψ: {}", construction.psi_words()),
            theme.hue(palette::PSI),
        ));
    }
    if show.contains(Element::EulerAxis) {
        out.push(entry(
            format!("k, {EULER_TURN}: Euler's axis and the one turn about it (not θ)"),
            theme.k,
        ));
    }
    if show.contains(Element::FrameC) {
        out.push(entry(
            format!("C (dashed, in k's colour): k its z axis, R = C Rz({EULER_TURN}) Cᵀ"),
            palette::with_alpha(theme.k, 0.7),
        ));
    }
    if show.contains(Element::Gimbal) {
        out.push(entry("rings: φ outer, θ middle, ψ inner".into(), theme.ink));
    }
    out
}

/// What a primed frame n′, o′, a′ is, where one is drawn: primes mean a different frame in
/// practice, in the order figure and in the readings, so the legend says which.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Primed {
    /// Practice's target, to be reached.
    Target,
    /// The order figure's A·B beside B·A.
    OtherOrder,
    /// The readings: the same product's turns about the fixed axes.
    FixedAxes,
}

/// The primed frame's line, after the frame's.
pub fn primed_legend(out: &mut Vec<LegendEntry>, primed: Primed, theme: &Theme) {
    let text = match primed {
        Primed::Target => "nₜ, oₜ, aₜ (faint, fine dashes): the target frame to reach",
        Primed::OtherOrder => {
            "n′, o′, a′ (faint, fine dashes): A·B, B then A; n, o, a: B·A, A then B"
        }
        Primed::FixedAxes => "n′, o′, a′ (faint, fine dashes): the same turns about the fixed axes",
    };
    out.push(LegendEntry {
        text: text.into(),
        color: theme.ink,
    });
}

/// The body's lines, after the others: which of its axes is which.
pub fn body_legend(out: &mut Vec<LegendEntry>, body: super::BodyModel, theme: &Theme) {
    for text in body.legend() {
        out.push(LegendEntry {
            text: (*text).into(),
            color: theme.ink,
        });
    }
}

#[cfg(test)]
mod tests {
    use crate::scene::{Element, Params, build_scene};

    #[test]
    fn the_legend_names_only_what_is_drawn_and_says_what_a_primed_frame_is() {
        let mut params = Params::from_matrix(glam::DMat3::IDENTITY);
        for e in [Element::Legend, Element::EulerAxis, Element::FrameC] {
            params.show.set(e, true);
        }
        let texts = |p: &Params| -> Vec<String> {
            build_scene(p, 1.0)
                .legend
                .into_iter()
                .map(|e| e.text)
                .collect()
        };
        // θₖ = 0: neither k nor C is drawn, so neither is named.
        let none = texts(&params);
        assert!(
            !none
                .iter()
                .any(|t| t.starts_with("k, ") || t.starts_with("C ")),
            "{none:?}"
        );
        params.ghost = Some(crate::math::rotation::rz(1.0));
        let target = texts(&params);
        assert!(
            target.iter().any(|t| t.contains("the target frame")),
            "{target:?}"
        );
    }

    #[test]
    fn the_legend_lists_what_is_shown_and_tells_the_two_thetas_apart() {
        let mut params = Params::default();
        assert!(build_scene(&params, 1.0).legend.is_empty(), "on request");
        params.show.set(Element::Legend, true);
        let scene = build_scene(&params, 1.0);
        let texts: Vec<&str> = scene.legend.iter().map(|e| e.text.as_str()).collect();
        assert!(
            texts.iter().any(|t| t.starts_with("θ: N down")),
            "{texts:?}"
        );
        assert!(texts.iter().any(|t| t.contains("θₖ")), "{texts:?}");
        assert!(
            !texts.iter().any(|t| t.starts_with("rings")),
            "no gimbal shown"
        );
        params.show.set(Element::EulerAxis, false);
        let scene = build_scene(&params, 1.0);
        assert!(!scene.legend.iter().any(|e| e.text.contains("θₖ")));
        // Under ZYX the figure draws the tip of x carried to n and the spin about n: the
        // legend says so, and names neither N nor Q.
        let zyx = params.with_construction(crate::scene::Construction::Zyx);
        let texts: Vec<String> = build_scene(&zyx, 1.0)
            .legend
            .into_iter()
            .map(|e| e.text)
            .collect();
        assert!(
            texts
                .iter()
                .any(|t| t == "θ: x's point on the sphere along the x–z meridian, about y"),
            "{texts:?}"
        );
        assert!(
            texts
                .iter()
                .any(|t| t == "φ: along the latitude to n, about z"),
            "{texts:?}"
        );
        assert!(
            texts.iter().any(|t| t == "ψ: the spin about n"),
            "{texts:?}"
        );
        assert!(
            texts.iter().all(|t| !t.contains(" N ") && !t.contains('Q')),
            "{texts:?}"
        );
        params.show.set(Element::Labels, false);
        assert!(
            build_scene(&params, 1.0).legend.is_empty(),
            "no text at all"
        );
    }
}
