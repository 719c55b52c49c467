//! The named elements of a figure, shown or hidden with `--show` / `--hide` and the panel.

use std::fmt;

/// One named part of the figure; its name (on the command line, in scene files and SVG
/// ids) is the variant's in kebab case.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    strum::VariantArray,
    strum::IntoStaticStr,
)]
#[strum(serialize_all = "kebab-case")]
pub enum Element {
    Sphere,
    Grid,
    Axes,
    Frame,
    Pole,
    Q,
    Path,
    Spin,
    EulerAxis,
    FrameC,
    Gimbal,
    Body,
    Interpolation,
    Legend,
    Labels,
}

impl Element {
    /// Every element, in the order the panel lists them.
    pub const ALL: &'static [Element] = <Element as strum::VariantArray>::VARIANTS;

    /// The name used on the command line and in scene files.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// What the element shows, for the panel and `--help`.
    pub fn description(self) -> &'static str {
        match self {
            Element::Sphere => "the unit sphere",
            Element::Grid => "meridians and circles of latitude",
            Element::Axes => "the base axes x, y, z",
            Element::Frame => "the rotated frame n, o, a",
            Element::Pole => "the north pole N",
            Element::Q => "the point Q = R N",
            Element::Path => "N's path to Q: θ down the meridian, φ along the latitude",
            Element::Spin => "the spin ψ about the axis through Q",
            Element::EulerAxis => "Euler's axis k and the turn θₖ about it",
            Element::FrameC => {
                "Euler's theorem's frame C, dashed: its third axis on k, R = C Rz(θₖ) Cᵀ"
            }
            Element::Gimbal => {
                "three nested rings, one per angle, the frame fixed to the inner one"
            }
            Element::Body => {
                "a solid fixed to the frame (--body aircraft or gripper), its vertices R times the model's"
            }
            Element::Interpolation => {
                "the frame's path from --from to --to by slerp and by linear ZYZ and ZYX angles"
            }
            Element::Legend => "what each colour and line style means, in the lower corner",
            Element::Labels => "text labels",
        }
    }
}

impl Element {
    /// What the element shows under `construction`: the path and the spin follow the
    /// construction drawn (ZYX carries the tip of x to n, and spins about n).
    pub fn description_in(self, construction: super::construction::Construction) -> String {
        use super::construction::Construction;
        match (self, construction) {
            (Element::Path, Construction::Zyx) => {
                "x's point on the sphere carried to n: θ about y along the x–z meridian, then φ about z along the latitude".into()
            }
            (Element::Spin, Construction::Zyx) => "the spin ψ about n".into(),
            _ => self.description().into(),
        }
    }
}

impl fmt::Display for Element {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An element name that does not exist.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown element '{}' (known: {})", .0, known_names())]
pub struct UnknownElement(pub String);

/// Every element's name, for messages.
fn known_names() -> String {
    Element::ALL
        .iter()
        .map(|e| e.name())
        .collect::<Vec<_>>()
        .join(", ")
}

impl std::str::FromStr for Element {
    type Err = UnknownElement;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Element::ALL
            .iter()
            .copied()
            .find(|e| e.name() == s.trim())
            .ok_or_else(|| UnknownElement(crate::shown::shown_text(s.trim())))
    }
}

/// Which elements are shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ElementSet(u16);

impl Default for ElementSet {
    fn default() -> Self {
        ElementSet::standard()
    }
}

impl ElementSet {
    /// Elements drawn only when asked for: they tell stories of their own.
    pub const ON_REQUEST: &'static [Element] = &[
        Element::FrameC,
        Element::Gimbal,
        Element::Body,
        Element::Interpolation,
        Element::Legend,
    ];

    /// What a figure shows unless told otherwise: every element but those on request.
    pub fn standard() -> ElementSet {
        let mut set = ElementSet::all();
        for &e in ElementSet::ON_REQUEST {
            set.set(e, false);
        }
        set
    }

    pub fn all() -> ElementSet {
        ElementSet((1 << Element::ALL.len()) - 1)
    }

    pub fn none() -> ElementSet {
        ElementSet(0)
    }

    /// These elements, less those of `hidden`.
    pub fn without(self, hidden: ElementSet) -> ElementSet {
        ElementSet(self.0 & !hidden.0)
    }

    pub fn contains(self, e: Element) -> bool {
        self.0 & (1 << e as u16) != 0
    }

    pub fn set(&mut self, e: Element, shown: bool) {
        if shown {
            self.0 |= 1 << e as u16;
        } else {
            self.0 &= !(1 << e as u16);
        }
    }

    /// Parses a comma-separated list of element names (spaces allowed).
    pub fn parse_list(list: &str) -> Result<ElementSet, UnknownElement> {
        let mut set = ElementSet::none();
        for name in list.split(',').filter(|n| !n.trim().is_empty()) {
            set.set(name.parse()?, true);
        }
        Ok(set)
    }

    /// The names shown, comma-separated, for provenance.
    pub fn names(self) -> String {
        Element::ALL
            .iter()
            .copied()
            .filter(|e| self.contains(*e))
            .map(Element::name)
            .collect::<Vec<_>>()
            .join(",")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for &e in Element::ALL {
            assert_eq!(e.name().parse::<Element>().unwrap(), e);
        }
        assert!("spheres".parse::<Element>().is_err());
    }

    #[test]
    fn show_then_hide() {
        let set = ElementSet::parse_list("sphere, path,q")
            .unwrap()
            .without(ElementSet::parse_list("q").unwrap());
        assert!(set.contains(Element::Sphere) && set.contains(Element::Path));
        assert!(!set.contains(Element::Q) && !set.contains(Element::Grid));
        let set = ElementSet::all().without(ElementSet::parse_list("euler-axis").unwrap());
        assert!(!set.contains(Element::EulerAxis) && set.contains(Element::Frame));
        assert_eq!(
            ElementSet::parse_list("sphere,bogus")
                .unwrap_err()
                .to_string(),
            "unknown element 'bogus' (known: sphere, grid, axes, frame, pole, q, path, spin, euler-axis, frame-c, gimbal, body, interpolation, legend, labels)"
        );
        assert_eq!(ElementSet::all().names().split(',').count(), 15);
        assert!(!ElementSet::default().contains(Element::Gimbal));
        assert!(ElementSet::default().contains(Element::Labels));
    }
}
