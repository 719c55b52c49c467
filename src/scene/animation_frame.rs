//! Which animation is playing and how far along it is (`AnimationKind`, `AnimationFrame`):
//! a parameter of the figure, below both `params` (which holds it) and `animation` (which
//! evaluates it, and titles each kind in the words of the construction drawn).

/// Which story the animation tells.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub enum AnimationKind {
    /// The path: for ZYZ N down the meridian by θ, along the latitude by φ to Q, then the
    /// spin ψ about the axis through Q; for ZYX the tip of x carried to n, and ψ about n.
    #[default]
    Construction,
    /// About z by φ, then the new y by θ, then the new z by ψ (moving axes).
    Intrinsic,
    /// About the fixed z by ψ, then the fixed y by θ, then the fixed z by φ.
    Extrinsic,
    /// Euler's theorem: one turn by θ about k.
    EulerTheorem,
    /// The gimbal driven into lock (θ to 0 or 180°; ±90° for ZYX), where turning φ and ψ
    /// against each other leaves the frame still, and back out.
    GimbalLock,
    /// The three ways from A to B at once: slerp, linear ZYZ and linear ZYX angles.
    Interpolation,
    /// Order matters (`--compose A --then B`): from the identity, A then B about the fixed
    /// axes, ending on B·A; then from the identity again B then A, ending on A·B.
    Compose,
    /// Both readings of the product at once: the intrinsic one turns the frame n, o, a about
    /// its moving axes while the extrinsic one turns a second frame n′, o′, a′ about the
    /// fixed axes, step for step, and the two end on the same frame R.
    Readings,
}

impl AnimationKind {
    pub const ALL: [AnimationKind; 8] = [
        AnimationKind::Construction,
        AnimationKind::Intrinsic,
        AnimationKind::Extrinsic,
        AnimationKind::Readings,
        AnimationKind::EulerTheorem,
        AnimationKind::GimbalLock,
        AnimationKind::Interpolation,
        AnimationKind::Compose,
    ];
}

/// A moment of an animation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnimationFrame {
    pub kind: AnimationKind,
    /// 0 at the start, 1 at the end.
    pub t: f64,
}
