//! Which of the lecture's two decompositions a figure constructs (ZYZ or ZYX), and the words
//! that name what its construction draws. A leaf of the scene: params, elements, legend and
//! animation all use it.

use crate::math::{Axis, Sequence};

/// Which of the lecture's two decompositions the figure constructs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Construction {
    /// `R = Rz(φ) Ry(θ) Rz(ψ)`: the north pole goes down the meridian by θ, along the
    /// latitude by φ to Q, and the frame spins by ψ about Q.
    #[default]
    Zyz,
    /// `R = Rz(φ) Ry(θ) Rx(ψ)`: the tip of x goes by θ about y, by φ about z to n, and the
    /// frame spins by ψ about n.
    Zyx,
}

impl Construction {
    pub fn sequence(self) -> Sequence {
        match self {
            Construction::Zyz => Sequence::ZYZ,
            Construction::Zyx => Sequence::ZYX,
        }
    }

    /// The axis of the last turn, whose tip the first two turns carry along the sphere.
    pub fn carried_axis(self) -> Axis {
        match self {
            Construction::Zyz => Axis::Z,
            Construction::Zyx => Axis::X,
        }
    }

    /// The point the first two turns carry and where they take it, as the figure names them:
    /// N to Q for ZYZ, the tip of x to n for ZYX.
    pub fn carried_point(self) -> (&'static str, &'static str) {
        match self {
            Construction::Zyz => ("N", "Q"),
            Construction::Zyx => ("x's point on the sphere", "n"),
        }
    }

    /// What the θ arc of the path draws, in words.
    pub fn theta_words(self) -> &'static str {
        match self {
            Construction::Zyz => "N down the meridian, about y",
            Construction::Zyx => "x's point on the sphere along the x–z meridian, about y",
        }
    }

    /// What the φ arc of the path draws, in words.
    pub fn phi_words(self) -> &'static str {
        match self {
            Construction::Zyz => "along the latitude to Q, about z",
            Construction::Zyx => "along the latitude to n, about z",
        }
    }

    /// What the spin draws, in words.
    pub fn psi_words(self) -> &'static str {
        match self {
            Construction::Zyz => "the spin about the axis through Q",
            Construction::Zyx => "the spin about n",
        }
    }

    /// The frame axis whose turn shows the spin ψ.
    pub fn spin_reference(self) -> Axis {
        match self {
            Construction::Zyz => Axis::X,
            Construction::Zyx => Axis::Y,
        }
    }
}

impl std::str::FromStr for Construction {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "zyz" => Ok(Construction::Zyz),
            "zyx" => Ok(Construction::Zyx),
            other => Err(format!(
                "unknown construction '{}' (known: zyz, zyx)",
                crate::shown::shown_text(other)
            )),
        }
    }
}
