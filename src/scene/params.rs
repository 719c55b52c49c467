//! What the user controls: the rotation, what is shown, the camera and the background. The
//! default is the lecture's example, φ, θ, ψ = 30°, 45°, 60°.

use super::camera::Camera;
use super::construction::Construction;
use super::elements::ElementSet;
use glam::DMat3;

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
    pub animation: Option<super::animation_frame::AnimationFrame>,
    /// Where the interpolation element's paths start (`--from`; the identity by default).
    pub interpolation_from: DMat3,
    /// Where they end (`--to`); `None` for the rotation itself.
    pub interpolation_to: Option<DMat3>,
    /// A target orientation drawn as a faint ghost frame (an exercise's).
    pub ghost: Option<DMat3>,
    /// The model the `body` element shows (`--body`).
    pub body: super::body::BodyModel,
    /// Two rotations composed both ways (`--compose A --then B`): the rotation is then B·A,
    /// and A·B is drawn beside it as a primed ghost frame.
    pub compose: Option<super::order::Order>,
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
            body: super::body::BodyModel::Aircraft,
            compose: None,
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
