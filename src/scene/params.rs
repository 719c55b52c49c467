//! What the user controls: the rotation, what is shown, the camera and the background. The
//! default is the lecture's example, φ, θ, ψ = 30°, 45°, 60°.

use super::camera::Camera;
use super::elements::ElementSet;
use crate::math::{Axis, Sequence};
use glam::DMat3;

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

/// The figure's background.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Background {
    #[default]
    White,
    Transparent,
    Dark,
}

impl std::str::FromStr for Background {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "white" => Ok(Background::White),
            "transparent" => Ok(Background::Transparent),
            "dark" => Ok(Background::Dark),
            other => Err(format!(
                "unknown background '{}' (known: white, transparent, dark)",
                crate::shown::shown_text(other)
            )),
        }
    }
}

/// The lecture's example, in degrees.
pub const LECTURE_ZYZ_DEG: [f64; 3] = [30.0, 45.0, 60.0];

/// What a figure shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// The rotation R.
    pub rotation: DMat3,
    pub construction: Construction,
    /// The angles φ, θ, ψ (radians) of the construction's sequence it is drawn with: those
    /// typed, when the rotation was given in that sequence (so gimbal-locked φ and ψ stay
    /// as typed), else the decomposition of `rotation`.
    pub angles: [f64; 3],
    pub show: ElementSet,
    pub camera: Camera,
    pub background: Background,
    /// A moment of an animation, when one is playing (the window only).
    pub animation: Option<super::animation::AnimationFrame>,
    /// Where the interpolation element's paths start (`--from`; the identity by default).
    pub interpolation_from: DMat3,
    /// Where they end (`--to`); `None` for the rotation itself.
    pub interpolation_to: Option<DMat3>,
    /// A target orientation drawn as a faint ghost frame (an exercise's).
    pub ghost: Option<DMat3>,
}

impl Default for Params {
    fn default() -> Self {
        Params::from_angles(Construction::Zyz, LECTURE_ZYZ_DEG.map(f64::to_radians))
    }
}

impl Params {
    /// The rotation with these angles (radians) of the construction's sequence, drawn with them.
    pub fn from_angles(construction: Construction, angles: [f64; 3]) -> Params {
        Params {
            rotation: construction.sequence().compose(angles),
            construction,
            angles,
            show: ElementSet::standard(),
            camera: Camera::default(),
            background: Background::White,
            animation: None,
            interpolation_from: DMat3::IDENTITY,
            interpolation_to: None,
            ghost: None,
        }
    }

    /// A rotation given any other way, drawn with its ZYZ decomposition.
    pub fn from_matrix(rotation: DMat3) -> Params {
        Params::default().with_matrix(rotation)
    }

    /// Keeps everything but the rotation, which becomes `rotation` (drawn with its
    /// decomposition in the same construction).
    pub fn with_matrix(self, rotation: DMat3) -> Params {
        Params {
            rotation,
            angles: self.construction.sequence().decompose(&rotation).angles,
            ..self
        }
    }

    /// The two ends of the interpolation element's paths.
    pub fn interpolation_ends(&self) -> (DMat3, DMat3) {
        (
            self.interpolation_from,
            self.interpolation_to.unwrap_or(self.rotation),
        )
    }

    /// Keeps the rotation, drawn with another construction.
    pub fn with_construction(self, construction: Construction) -> Params {
        Params {
            construction,
            ..self
        }
        .with_matrix(self.rotation)
    }
}
impl Params {
    /// These parameters with the camera, the elements shown and the background of `other`.
    pub fn keeping_view_of(self, other: &Params) -> Params {
        Params {
            show: other.show,
            camera: other.camera,
            background: other.background,
            ..self
        }
    }
}
