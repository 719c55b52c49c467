//! The animations of the window, as pure functions of time: what the figure shows at a
//! moment `t ∈ [0, 1]` of (1) the construction, (2) the composition read intrinsically or
//! extrinsically, (3) Euler's theorem's single turn.

use super::params::Params;
use crate::math::AxisAngle;
use crate::math::axis_angle::rodrigues;
use crate::math::rotation::elementary;
use glam::DMat3;

/// Which story the animation tells.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum AnimationKind {
    /// The path: down the meridian by θ, along the latitude by φ, then the spin ψ about Q.
    #[default]
    Construction,
    /// About z by φ, then the new y by θ, then the new z by ψ (moving axes).
    Intrinsic,
    /// About the fixed z by ψ, then the fixed y by θ, then the fixed z by φ.
    Extrinsic,
    /// Euler's theorem: one turn by θ about k.
    EulerTheorem,
}

impl AnimationKind {
    pub const ALL: [AnimationKind; 4] = [
        AnimationKind::Construction,
        AnimationKind::Intrinsic,
        AnimationKind::Extrinsic,
        AnimationKind::EulerTheorem,
    ];

    pub fn title(self) -> &'static str {
        match self {
            AnimationKind::Construction => "Construction: θ, then φ, then ψ about Q",
            AnimationKind::Intrinsic => "Intrinsic: z, new y, new z",
            AnimationKind::Extrinsic => "Extrinsic: fixed z, fixed y, fixed z",
            AnimationKind::EulerTheorem => "Euler's theorem: one turn about k",
        }
    }
}

/// A moment of an animation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnimationFrame {
    pub kind: AnimationKind,
    /// 0 at the start, 1 at the end.
    pub t: f64,
}

/// What the figure shows at one moment.
#[derive(Clone, Debug, PartialEq)]
pub struct Animated {
    /// The frame's rotation now.
    pub rotation: DMat3,
    /// The construction's angles reached so far (φ, θ, ψ), for the path and the spin.
    pub angles: [f64; 3],
    /// The frames after each finished step (drawn faintly).
    pub steps_done: Vec<DMat3>,
    /// Which step (0, 1, 2) is moving, and a caption for it.
    pub caption: String,
}

/// How far along each of three equal steps `t` is.
fn step_fractions(t: f64) -> [f64; 3] {
    let t = t.clamp(0.0, 1.0) * 3.0;
    [
        t.min(1.0),
        (t - 1.0).clamp(0.0, 1.0),
        (t - 2.0).clamp(0.0, 1.0),
    ]
}

impl AnimationFrame {
    /// The figure at this moment of animating `params`.
    pub fn evaluate(&self, params: &Params) -> Animated {
        let [phi, theta, psi] = params.angles;
        let axes = params.construction.sequence().axes;
        let r = |axis: usize, angle: f64| elementary(axes[axis], angle);
        let [s0, s1, s2] = step_fractions(self.t);
        let step = if s1 == 0.0 {
            0
        } else if s2 == 0.0 {
            1
        } else {
            2
        };
        let deg = |a: f64| crate::shown::degrees_label(a);
        match self.kind {
            AnimationKind::Construction => {
                // θ first (about y), then φ (about z), then ψ (the spin).
                let angles = [phi * s1, theta * s0, psi * s2];
                let rotation = params.construction.sequence().compose(angles);
                let caption = match step {
                    0 => format!("1. about y by θ: {} of {}", deg(angles[1]), deg(theta)),
                    1 => format!("2. about z by φ: {} of {}", deg(angles[0]), deg(phi)),
                    _ => format!(
                        "3. spin about the carried axis by ψ: {} of {}",
                        deg(angles[2]),
                        deg(psi)
                    ),
                };
                Animated {
                    rotation,
                    angles,
                    steps_done: Vec::new(),
                    caption,
                }
            }
            AnimationKind::Intrinsic | AnimationKind::Extrinsic => {
                let intrinsic = self.kind == AnimationKind::Intrinsic;
                // The turns in the order they happen: the product read left to right about
                // the moving axes, or right to left about the fixed ones.
                let order = if intrinsic { [0, 1, 2] } else { [2, 1, 0] };
                let turn =
                    |k: usize, fraction: f64| r(order[k], params.angles[order[k]] * fraction);
                // A turn about a moving axis multiplies from the right, about a fixed one from the left.
                let then =
                    |done: DMat3, next: DMat3| if intrinsic { done * next } else { next * done };
                let rotation = [s0, s1, s2]
                    .iter()
                    .enumerate()
                    .fold(DMat3::IDENTITY, |done, (k, f)| then(done, turn(k, *f)));
                let steps_done = (0..step)
                    .scan(DMat3::IDENTITY, |done, k| {
                        *done = then(*done, turn(k, 1.0));
                        Some(*done)
                    })
                    .collect();
                let (axis, angle) = (axes[order[step]].letter(), deg(params.angles[order[step]]));
                let caption = if intrinsic {
                    let which = ["the axis", "the new axis", "the newest axis"][step];
                    format!("{}. about {which} {axis} by {angle}", step + 1)
                } else {
                    format!("{}. about the fixed {axis} axis by {angle}", step + 1)
                };
                Animated {
                    rotation,
                    angles: params.angles,
                    steps_done,
                    caption,
                }
            }
            AnimationKind::EulerTheorem => {
                let aa = AxisAngle::from_matrix(&params.rotation);
                let angle = aa.angle * self.t.clamp(0.0, 1.0);
                Animated {
                    rotation: rodrigues(aa.axis, angle),
                    angles: params.angles,
                    steps_done: Vec::new(),
                    caption: format!("one turn about k by θ: {} of {}", deg(angle), deg(aa.angle)),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;

    #[test]
    fn every_animation_ends_at_the_rotation_and_starts_at_identity() {
        let params = Params::default();
        for kind in AnimationKind::ALL {
            let start = AnimationFrame { kind, t: 0.0 }.evaluate(&params);
            assert!(
                max_abs_difference(&start.rotation, &DMat3::IDENTITY) < 1e-15,
                "{kind:?}"
            );
            let end = AnimationFrame { kind, t: 1.0 }.evaluate(&params);
            assert!(
                max_abs_difference(&end.rotation, &params.rotation) < 1e-14,
                "{kind:?}"
            );
        }
    }

    #[test]
    fn intrinsic_and_extrinsic_pass_different_frames_on_the_way() {
        let params = Params::default();
        let intrinsic = AnimationFrame {
            kind: AnimationKind::Intrinsic,
            t: 0.5,
        }
        .evaluate(&params);
        let extrinsic = AnimationFrame {
            kind: AnimationKind::Extrinsic,
            t: 0.5,
        }
        .evaluate(&params);
        assert!(max_abs_difference(&intrinsic.rotation, &extrinsic.rotation) > 0.1);
        assert_eq!(intrinsic.steps_done.len(), 1);
        assert!(
            intrinsic.caption.starts_with("2. about the new axis y"),
            "{}",
            intrinsic.caption
        );
        assert!(
            extrinsic.caption.starts_with("2. about the fixed y axis"),
            "{}",
            extrinsic.caption
        );
    }

    #[test]
    fn construction_goes_theta_then_phi_then_psi() {
        let params = Params::default();
        let third = AnimationFrame {
            kind: AnimationKind::Construction,
            t: 1.0 / 3.0,
        }
        .evaluate(&params);
        assert!((third.angles[1] - params.angles[1]).abs() < 1e-12 && third.angles[0] == 0.0);
        let two_thirds = AnimationFrame {
            kind: AnimationKind::Construction,
            t: 2.0 / 3.0,
        }
        .evaluate(&params);
        assert!(
            (two_thirds.angles[0] - params.angles[0]).abs() < 1e-12 && two_thirds.angles[2] == 0.0
        );
    }
}
