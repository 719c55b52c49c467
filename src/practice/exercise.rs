//! The three kinds of exercise, how each is made from a seed, checked and hinted. Pure: no
//! egui, no wgpu.

use crate::math::interpolation::angle_between;
use crate::math::{AxisAngle, Readout};
use crate::scene::Construction;
use crate::shown::{degrees_label, fixed};
use glam::{DMat3, DVec3};

/// What the student is asked to do.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, strum::VariantArray, strum::IntoStaticStr)]
#[strum(serialize_all = "kebab-case")]
pub enum Kind {
    /// Move the sliders until the frame lies on a ghost target frame.
    FindAngles,
    /// Read θ and k off a matrix (Euler's theorem).
    ReadMatrix,
    /// Say where N goes: Q for given φ and θ.
    PredictQ,
}

impl Kind {
    pub const ALL: &'static [Kind] = <Kind as strum::VariantArray>::VARIANTS;

    pub fn name(self) -> &'static str {
        self.into()
    }

    pub fn title(self) -> &'static str {
        match self {
            Kind::FindAngles => "Find the angles",
            Kind::ReadMatrix => "Read the matrix",
            Kind::PredictQ => "Predict Q",
        }
    }
}

/// An exercise kind that does not exist.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown kind '{0}' (known: find-angles, read-matrix, predict-q, all)")]
pub struct UnknownKind(pub String);

impl std::str::FromStr for Kind {
    type Err = UnknownKind;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Kind::ALL
            .iter()
            .copied()
            .find(|k| k.name() == s.trim())
            .ok_or_else(|| UnknownKind(crate::shown::shown_text(s.trim())))
    }
}

/// A case where the usual formulas break, put in on purpose.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degenerate {
    /// The target's middle angle is at a lock: only φ ± ψ is fixed.
    GimbalLock,
    /// θ = 180°: k and −k are both right.
    HalfTurn,
    /// θ = 0: R = I, every axis is right.
    NoTurn,
}

/// One exercise.
#[derive(Clone, Debug, PartialEq)]
pub enum Exercise {
    FindAngles {
        construction: Construction,
        /// The angles the target was made from (radians).
        angles: [f64; 3],
        target: DMat3,
        degenerate: Option<Degenerate>,
    },
    ReadMatrix {
        matrix: DMat3,
        degenerate: Option<Degenerate>,
    },
    PredictQ {
        phi: f64,
        theta: f64,
    },
}

/// What the student answered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Answer {
    /// The rotation the sliders make now.
    Rotation(DMat3),
    /// θ (radians) and k as typed (need not be unit).
    AxisAngle { angle: f64, axis: DVec3 },
    /// Q as typed.
    Point(DVec3),
}

/// How an answer did.
#[derive(Clone, Debug, PartialEq)]
pub struct Feedback {
    pub solved: bool,
    /// One or two sentences for the student.
    pub message: String,
    /// How far off, in radians, where it is an angle (find the angles: the angle of
    /// R_targetᵀ R).
    pub error: Option<f64>,
}

/// Solved when the frames agree this closely (the angle of R_targetᵀ R).
pub const FRAME_TOLERANCE_DEG: f64 = 1.0;
/// θ typed within this of the true angle.
pub const ANGLE_TOLERANCE_DEG: f64 = 1.0;
/// k typed within this angle of the true axis.
pub const AXIS_TOLERANCE_DEG: f64 = 2.0;
/// Q typed within this angle of the true Q (seen from the centre), and this close to the
/// unit sphere.
pub const POINT_TOLERANCE_DEG: f64 = 1.5;
pub const LENGTH_TOLERANCE: f64 = 0.02;

impl Exercise {
    pub fn kind(&self) -> Kind {
        match self {
            Exercise::FindAngles { .. } => Kind::FindAngles,
            Exercise::ReadMatrix { .. } => Kind::ReadMatrix,
            Exercise::PredictQ { .. } => Kind::PredictQ,
        }
    }

    /// What to do, in a sentence or two.
    pub fn prompt(&self) -> String {
        match self {
            Exercise::FindAngles { construction, .. } => {
                let (name, product) = match construction {
                    Construction::Zyz => ("ZYZ", "Rz(φ) Ry(θ) Rz(ψ)"),
                    Construction::Zyx => ("ZYX", "Rz(φ) Ry(θ) Rx(ψ)"),
                };
                format!(
                    "Move the {name} sliders (R = {product}) until the frame n, o, a lies on the faint target frame n′, o′, a′."
                )
            }
            Exercise::ReadMatrix { .. } => {
                "By Euler's theorem this R is one turn by θ about an axis k. Find θ and k.".into()
            }
            Exercise::PredictQ { phi, theta } => format!(
                "N = (0, 0, 1) is turned about y by θ = {}, then about z by φ = {}. Where is Q = R N?",
                degrees_label(*theta),
                degrees_label(*phi)
            ),
        }
    }

    /// The rotation the exercise is about.
    pub fn rotation(&self) -> DMat3 {
        match self {
            Exercise::FindAngles { target, .. } => *target,
            Exercise::ReadMatrix { matrix, .. } => *matrix,
            Exercise::PredictQ { phi, theta } => {
                Construction::Zyz.sequence().compose([*phi, *theta, 0.0])
            }
        }
    }

    pub fn degenerate(&self) -> Option<Degenerate> {
        match self {
            Exercise::FindAngles { degenerate, .. } | Exercise::ReadMatrix { degenerate, .. } => {
                *degenerate
            }
            Exercise::PredictQ { theta, .. } => {
                (theta.sin().abs() < 1e-12).then_some(Degenerate::NoTurn)
            }
        }
    }

    /// Checks an answer of the right shape; another shape is simply not solved.
    pub fn check(&self, answer: &Answer) -> Feedback {
        match (self, answer) {
            (Exercise::FindAngles { .. }, Answer::Rotation(r)) => self.check_frame(r),
            (Exercise::ReadMatrix { matrix, .. }, Answer::AxisAngle { angle, axis }) => {
                check_axis_angle(matrix, *angle, *axis)
            }
            (Exercise::PredictQ { .. }, Answer::Point(q)) => {
                check_point(self.rotation().z_axis, *q)
            }
            _ => Feedback {
                solved: false,
                message: "That answer does not fit this exercise.".into(),
                error: None,
            },
        }
    }

    fn check_frame(&self, r: &DMat3) -> Feedback {
        let target = self.rotation();
        let error = angle_between(&target, r);
        let solved = error.to_degrees() < FRAME_TOLERANCE_DEG;
        let lock = self.lock_sentence();
        let message = match (solved, lock) {
            (true, Some(lock)) => format!(
                "Solved: the frames agree to {}. {lock}",
                degrees_label(error)
            ),
            (true, None) => format!("Solved: the frames agree to {}.", degrees_label(error)),
            (false, _) => format!(
                "The frames are {} apart (the angle of R_targetᵀ R); below {FRAME_TOLERANCE_DEG}° is solved.",
                degrees_label(error)
            ),
        };
        Feedback {
            solved,
            message,
            error: Some(error),
        }
    }

    /// At a gimbal-lock target: why every member of the family is right.
    fn lock_sentence(&self) -> Option<String> {
        let Exercise::FindAngles {
            construction,
            target,
            ..
        } = self
        else {
            return None;
        };
        let readout = Readout::of(target);
        let e = readout.angles_in(construction.sequence());
        let lock = e.gimbal_lock?;
        Some(format!(
            "The target is at gimbal lock (θ = {}): Rz(φ) and the last turn are about one axis, so only {} = {} is fixed, and every φ, ψ with that {} is right.",
            degrees_label(e.angles[1]),
            lock.combination.between("φ", "ψ"),
            degrees_label(lock.value),
            if lock.combination.sign() == '+' {
                "sum"
            } else {
                "difference"
            }
        ))
    }

    /// The hints, one at a time: the lecture's formulas with this exercise's numbers.
    pub fn hints(&self) -> Vec<String> {
        let r = self.rotation();
        let x = |row: usize, col: usize| r.col(col - 1)[row - 1];
        let n = |v: f64| fixed(v, 3);
        match self {
            Exercise::FindAngles { construction: Construction::Zyz, .. } => {
                let mut hints = vec![
                    format!(
                        "a′, the target's third column, is (cos φ sin θ, sin φ sin θ, cos θ) = ({}, {}, {}).",
                        n(x(1, 3)), n(x(2, 3)), n(x(3, 3))
                    ),
                    format!("So cos θ = R₃₃ = {}: set θ first.", n(x(3, 3))),
                ];
                if self.degenerate() == Some(Degenerate::GimbalLock) {
                    hints.push(format!(
                        "At θ = 0 or 180° a′ is ±z and φ, ψ turn about one axis: the upper-left block gives only φ ± ψ, tan(φ ± ψ) = R₂₁ / R₁₁ = {} / {}.",
                        n(x(2, 1)), n(x(1, 1))
                    ));
                } else {
                    hints.push(format!(
                        "φ from the third column: φ = atan2(R₂₃, R₁₃) = atan2({}, {}).",
                        n(x(2, 3)), n(x(1, 3))
                    ));
                    hints.push(format!(
                        "ψ from the third row: ψ = atan2(R₃₂, −R₃₁) = atan2({}, {}).",
                        n(x(3, 2)), n(-x(3, 1))
                    ));
                }
                hints
            }
            Exercise::FindAngles { construction: Construction::Zyx, .. } => {
                let mut hints = vec![
                    format!(
                        "In R = Rz(φ) Ry(θ) Rx(ψ) the bottom-left entry is R₃₁ = −sin θ = {}: set θ first (it lies in [−90°, 90°]).",
                        n(x(3, 1))
                    ),
                ];
                if self.degenerate() == Some(Degenerate::GimbalLock) {
                    hints.push(format!(
                        "At θ = 90° the first and last turns are about one axis: only φ − ψ is fixed, φ − ψ = atan2(−R₁₂, R₂₂) = atan2({}, {}).",
                        n(-x(1, 2)), n(x(2, 2))
                    ));
                } else {
                    hints.push(format!(
                        "φ from the first column: φ = atan2(R₂₁, R₁₁) = atan2({}, {}).",
                        n(x(2, 1)), n(x(1, 1))
                    ));
                    hints.push(format!(
                        "ψ from the third row: ψ = atan2(R₃₂, R₃₃) = atan2({}, {}).",
                        n(x(3, 2)), n(x(3, 3))
                    ));
                }
                hints
            }
            Exercise::ReadMatrix { degenerate, .. } => {
                let trace = x(1, 1) + x(2, 2) + x(3, 3);
                let mut hints = vec![format!(
                    "The trace gives the angle: cos θ = (tr R − 1) / 2 = ({} − 1) / 2 = {}.",
                    n(trace),
                    n((trace - 1.0) / 2.0)
                )];
                match degenerate {
                    Some(Degenerate::NoTurn) => hints.push(
                        "cos θ = 1: R = I turns nothing, and every axis k is right.".into(),
                    ),
                    Some(Degenerate::HalfTurn) => hints.push(format!(
                        "sin θ = 0, so the off-diagonal differences are all 0 and say nothing. Use the symmetric part: (R + I)/2 = k kᵀ; its diagonal ({}, {}, {}) is (k₁², k₂², k₃²), and k and −k are both right.",
                        n((x(1, 1) + 1.0) / 2.0), n((x(2, 2) + 1.0) / 2.0), n((x(3, 3) + 1.0) / 2.0)
                    )),
                    _ => hints.push(format!(
                        "The axis from the off-diagonals: 2 sin θ k = (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂) = ({}, {}, {}).",
                        n(x(3, 2) - x(2, 3)), n(x(1, 3) - x(3, 1)), n(x(2, 1) - x(1, 2))
                    )),
                }
                hints
            }
            Exercise::PredictQ { phi, theta } => vec![
                "Q = R N is the third column of Rz(φ) Ry(θ): Ry(θ) takes N down the meridian in the x–z plane, then Rz(φ) turns it along the latitude (ERRATA 1: θ first).".into(),
                "Q = (cos φ sin θ, sin φ sin θ, cos θ).".into(),
                format!(
                    "cos θ = {}, sin θ = {}; cos φ = {}, sin φ = {}.",
                    n(theta.cos()), n(theta.sin()), n(phi.cos()), n(phi.sin())
                ),
            ],
        }
    }

    /// The answer, for Reveal.
    pub fn solution(&self) -> String {
        let r = self.rotation();
        match self {
            Exercise::FindAngles {
                construction,
                angles,
                ..
            } => {
                let [phi, theta, psi] = angles.map(degrees_label);
                let name = match construction {
                    Construction::Zyz => "ZYZ",
                    Construction::Zyx => "ZYX",
                };
                let mut text = format!("{name}: φ = {phi}, θ = {theta}, ψ = {psi}.");
                if let Some(lock) = self.lock_sentence() {
                    text = format!("{text} {lock}");
                }
                text
            }
            Exercise::ReadMatrix { degenerate, .. } => {
                let aa = AxisAngle::from_matrix(&r);
                let k = aa.axis.to_array().map(|v| fixed(v, 3)).join(", ");
                match degenerate {
                    Some(Degenerate::NoTurn) => "θ = 0°: R = I, and any axis k is right.".into(),
                    Some(Degenerate::HalfTurn) => {
                        format!("θ = 180° about k = ({k}); −k is just as right.")
                    }
                    _ => format!("θ = {} about k = ({k}).", degrees_label(aa.angle)),
                }
            }
            Exercise::PredictQ { .. } => {
                let q = r.z_axis.to_array().map(|v| fixed(v, 3)).join(", ");
                format!("Q = ({q}).")
            }
        }
    }
}

/// θ and k typed for the rotation `matrix`.
fn check_axis_angle(matrix: &DMat3, angle: f64, axis: DVec3) -> Feedback {
    let truth = AxisAngle::from_matrix(matrix);
    let angle_off = (angle - truth.angle).abs();
    let angle_right = angle_off.to_degrees() < ANGLE_TOLERANCE_DEG;
    let not_right = |message: String| Feedback {
        solved: false,
        message,
        error: Some(angle_off),
    };
    if !angle_right {
        let hint = if angle > truth.angle {
            "too large"
        } else {
            "too small"
        };
        return not_right(format!(
            "θ = {} is {hint}: it is {} off.",
            degrees_label(angle),
            degrees_label(angle_off)
        ));
    }
    if !truth.axis_defined {
        return Feedback {
            solved: true,
            message: "Solved: θ = 0, R = I, and every axis is right, yours too.".into(),
            error: Some(angle_off),
        };
    }
    let Some(k) = axis.try_normalize() else {
        return not_right("θ is right; now give k, a direction such as 0, 0, 1.".into());
    };
    let off = |candidate: DVec3| k.dot(candidate).clamp(-1.0, 1.0).acos();
    let mut axis_off = off(truth.axis);
    if truth.sign_arbitrary {
        axis_off = axis_off.min(off(-truth.axis));
    }
    if axis_off.to_degrees() < AXIS_TOLERANCE_DEG {
        let both = if truth.sign_arbitrary {
            " At θ = 180° k and −k are the same turn, so either sign is right."
        } else {
            ""
        };
        Feedback {
            solved: true,
            message: format!("Solved: θ and k are right.{both}"),
            error: Some(axis_off),
        }
    } else if off(-truth.axis).to_degrees() < AXIS_TOLERANCE_DEG {
        not_right(
            "θ is right and k points the wrong way: −k with θ is the turn the other way round. Check the sign of the off-diagonal differences.".into(),
        )
    } else {
        not_right(format!("θ is right; k is {} off.", degrees_label(axis_off)))
    }
}

/// Q typed for the true `q`.
fn check_point(q: DVec3, typed: DVec3) -> Feedback {
    let length = typed.length();
    if (length - 1.0).abs() > LENGTH_TOLERANCE {
        return Feedback {
            solved: false,
            message: format!(
                "Q lies on the unit sphere (a rotation keeps lengths), and yours has length {}.",
                fixed(length, 3)
            ),
            error: None,
        };
    }
    let off = (typed / length).dot(q).clamp(-1.0, 1.0).acos();
    let solved = off.to_degrees() < POINT_TOLERANCE_DEG;
    Feedback {
        solved,
        message: if solved {
            "Solved: that is Q.".into()
        } else {
            format!(
                "Your point is {} from Q, seen from the centre.",
                degrees_label(off)
            )
        },
        error: Some(off),
    }
}
