//! What the user controls: the rotation, what is shown, the camera and the background. The
//! default is the lecture's example, φ, θ, ψ = 30°, 45°, 60°.

use super::camera::Camera;
use super::elements::ElementSet;
use crate::math::Sequence;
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
                "unknown background '{other}' (known: white, transparent, dark)"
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
    /// The ZYZ angles (radians) the construction is drawn with: those typed, when the
    /// rotation was given as ZYZ angles (so a gimbal-locked φ, ψ stay as typed), else the
    /// decomposition of `rotation`.
    pub zyz: [f64; 3],
    pub show: ElementSet,
    pub camera: Camera,
    pub background: Background,
}

impl Default for Params {
    fn default() -> Self {
        Params::from_zyz(LECTURE_ZYZ_DEG.map(f64::to_radians))
    }
}

impl Params {
    /// The rotation `Rz(φ) Ry(θ) Rz(ψ)` with these angles (radians), drawn with them.
    pub fn from_zyz(zyz: [f64; 3]) -> Params {
        Params {
            rotation: Sequence::ZYZ.compose(zyz),
            zyz,
            show: ElementSet::all(),
            camera: Camera::default(),
            background: Background::White,
        }
    }

    /// A rotation given any other way, drawn with its ZYZ decomposition.
    pub fn from_matrix(rotation: DMat3) -> Params {
        Params {
            rotation,
            zyz: Sequence::ZYZ.decompose(&rotation).angles,
            ..Params::default()
        }
    }

    /// Keeps everything but the rotation, which becomes `rotation`.
    pub fn with_matrix(self, rotation: DMat3) -> Params {
        Params {
            rotation,
            zyz: Sequence::ZYZ.decompose(&rotation).angles,
            ..self
        }
    }
}
