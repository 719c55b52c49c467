//! The three kinds of exercise, how each is made from a seed, checked and hinted. Pure: no
//! egui, no wgpu.

use crate::formula::{
    Expr, VectorExpr, entry, given, lock_combination, number, printed, shown, shown_to, zyx_angles,
    zyz_angles,
};
use crate::math::AxisAngle;
use crate::math::euler::Combination;
use crate::math::interpolation::angle_between;
use crate::scene::Construction;
use crate::shown::{degrees_label, fixed};
use glam::{DMat3, DVec3};

/// One hint: the sentence the student reads, and what its formula computes where it has one
/// (the sentence is written from that formula).
#[derive(Clone, Debug, PartialEq)]
pub struct Hint {
    pub text: String,
    pub gives: Option<Gives>,
}

/// What a hint's formula gives a student who evaluates it as written.
#[derive(Clone, Debug, PartialEq)]
pub enum Gives {
    /// One of the exercise's angles: φ (0), θ (1) or ψ (2).
    Angle { index: usize, formula: Expr },
    /// At a gimbal lock: the one combination of φ and ψ that is fixed.
    Lock {
        combination: Combination,
        formula: Expr,
    },
    /// Euler's angle θₖ.
    TurnAngle(Expr),
    /// A vector along k (of any length; scaled to unit length it is k or −k).
    Axis(VectorExpr),
    /// A vector along ±k (`column`), to be turned, where it points against `sign`, the
    /// other way: k from the symmetric part above 90°, its sign from the differences.
    SignedAxis {
        column: VectorExpr,
        sign: VectorExpr,
    },
    /// The point Q.
    Point(VectorExpr),
}

impl Hint {
    fn prose(text: impl Into<String>) -> Hint {
        Hint {
            text: text.into(),
            gives: None,
        }
    }

    fn gives(gives: Gives, text: String) -> Hint {
        Hint {
            text,
            gives: Some(gives),
        }
    }

    /// A hint for angle `index`, its sentence written by `write(symbols, numbers)`.
    fn angle(
        index: usize,
        formula: Expr,
        (r, decimals): (&DMat3, usize),
        write: impl Fn(&str, &str) -> String,
    ) -> Hint {
        let text = write(&formula.symbols(), &formula.numbers_to(r, decimals));
        Hint::gives(Gives::Angle { index, formula }, text)
    }
}

impl std::fmt::Display for Hint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.text)
    }
}

/// A convention's name and its product, as the prompts write them.
pub fn convention_words(construction: Construction) -> (&'static str, &'static str) {
    match construction {
        Construction::Zyz => ("ZYZ", "Rz(φ) Ry(θ) Rz(ψ)"),
        Construction::Zyx => ("ZYX", "Rz(φ) Ry(θ) Rx(ψ)"),
    }
}

/// What a hint adds after an angle that atan2 gives: φ and ψ are given over [0°, 360°).
const FULL_TURN: &str = " (add 360° if it comes out negative: φ and ψ are given from 0° to 360°)";

fn sum_or_difference(combination: Combination) -> &'static str {
    if combination.sign() == '+' {
        "sum"
    } else {
        "difference"
    }
}

/// θₖ = 180°: the differences vanish, and k comes from the symmetric part (R + I)/2 = k kᵀ.
/// Its diagonal gives only k₁², k₂², k₃² (no signs); its column j is k_j k, a multiple of k,
/// and the column with the largest diagonal entry is the one furthest from zero.
fn half_turn_hint(r: &DMat3, decimals: usize) -> Hint {
    let half = |row: usize, col: usize| {
        let e = entry(row, col);
        if row == col {
            e.plus(number(1.0)).over(number(2.0))
        } else {
            e.over(number(2.0))
        }
    };
    let diagonal = [0, 1, 2].map(|i| (r.col(i)[i] + 1.0) / 2.0);
    let j = (0..3)
        .max_by(|a, b| diagonal[*a].total_cmp(&diagonal[*b]))
        .unwrap_or(0)
        + 1;
    let column = VectorExpr([half(1, j), half(2, j), half(3, j)]);
    let text = format!(
        "sin θₖ = 0, so the off-diagonal differences are all 0 and say nothing. Use the symmetric part: (R + I)/2 = k kᵀ. Its diagonal ({}, {}, {}) gives only kx², ky², kz², not their signs; each column is a multiple of k. Take column {j}, the one with the largest diagonal entry (any of them where two tie): {} = {}, and scale it to unit length. k and −k are both right.",
        shown_to(diagonal[0], decimals),
        shown_to(diagonal[1], decimals),
        shown_to(diagonal[2], decimals),
        column.symbols(),
        column.numbers_to(r, decimals)
    );
    Hint::gives(Gives::Axis(column), text)
}

/// Where |cos θₖ| from the printed trace is above this, the hint takes θₖ by atan2: acos's
/// slope 1/sin θₖ magnifies the printing's rounding there (a half turn about (1, 1, 1)/√3
/// printed to three decimals gives acos(−0.9995) = 178.2°).
const NEAR_AN_END_COS: f64 = 0.99;
/// `1 − NEAR_AN_END_COS`, as the hint says it.
const NEAR_ONE: &str = "0.01";

/// θₖ from the trace, as the lecture takes it; near 0° and 180° with the sine from the
/// off-diagonal differences too.
fn turn_angle_hint(r: &DMat3, decimals: usize) -> Hint {
    let cos = Expr::Trace.minus(number(1.0)).over(number(2.0));
    // Half a number with `decimals` decimals needs one more to be shown exactly.
    let cos_value = shown_to(cos.eval(r), decimals + 1);
    if cos.eval(r).abs() <= NEAR_AN_END_COS {
        return Hint::gives(
            Gives::TurnAngle(cos.clone().acos()),
            format!(
                "The trace gives the angle: tr R = 1 + 2 cos θₖ, so θₖ = acos({}) = acos({}) = acos({cos_value}), in [0°, 180°].",
                cos.symbols(),
                cos.numbers_to(r, decimals),
            ),
        );
    }
    let square =
        |a: (usize, usize), b: (usize, usize)| entry(a.0, a.1).minus(entry(b.0, b.1)).squared();
    let sin = square((3, 2), (2, 3))
        .plus(square((1, 3), (3, 1)))
        .plus(square((2, 1), (1, 2)))
        .sqrt()
        .over(number(2.0));
    let sin_value = shown_to(sin.eval(r), decimals + 1);
    Hint::gives(
        Gives::TurnAngle(Expr::atan2(sin.clone(), cos.clone())),
        format!(
            "The trace gives cos θₖ: tr R = 1 + 2 cos θₖ, so cos θₖ = {} = {} = {cos_value}. That is within {NEAR_ONE} of ±1, where acos's slope 1/sin θₖ (here about {slope}) magnifies the printed entries' rounding that many times; take the sine from the off-diagonal differences as well: sin θₖ = {} = {sin_value}, and θₖ = atan2(sin θₖ, cos θₖ) = atan2({sin_value}, {cos_value}), in [0°, 180°].",
            cos.symbols(),
            cos.numbers_to(r, decimals),
            sin.symbols(),
            slope = (1.0 / sin.eval(r).max(1e-3)).round(),
        ),
    )
}

/// The off-diagonal differences, 2 sin θₖ k.
fn differences() -> VectorExpr {
    VectorExpr([
        entry(3, 2).minus(entry(2, 3)),
        entry(1, 3).minus(entry(3, 1)),
        entry(2, 1).minus(entry(1, 2)),
    ])
}

/// Above 90° (tr R < 1) the differences 2 sin θₖ k shrink and their rounding grows in k:
/// k from the symmetric part, (R + Rᵀ)/2 − cos θₖ I = (1 − cos θₖ) k kᵀ, whose column with
/// the largest diagonal entry is a multiple of k; its sign from the differences.
fn symmetric_axis_hint(r: &DMat3, decimals: usize) -> Hint {
    let cos = || Expr::Trace.minus(number(1.0)).over(number(2.0));
    let part = |row: usize, col: usize| {
        if row == col {
            entry(row, col).minus(cos())
        } else {
            entry(row, col).plus(entry(col, row)).over(number(2.0))
        }
    };
    let diagonal = [1, 2, 3].map(|i| part(i, i).eval(r));
    let j = (0..3)
        .max_by(|a, b| diagonal[*a].total_cmp(&diagonal[*b]))
        .unwrap_or(0)
        + 1;
    let column = VectorExpr([part(1, j), part(2, j), part(3, j)]);
    let sign = differences();
    let text = format!(
        "Above 90° the differences 2 sin θₖ k shrink toward 0 as θₖ nears 180° (where they vanish), so their rounding weighs more and more in k; the symmetric part stays accurate all the way: (R + Rᵀ)/2 − cos θₖ I = (1 − cos θₖ) k kᵀ. Its column {j}, the one with the largest diagonal entry (any of them where two tie), is a multiple of k: {} = {}. Scale it to unit length and, if it points against the differences {} = {}, turn it round: that is k.",
        column.symbols(),
        column.numbers_to(r, decimals),
        sign.symbols(),
        sign.numbers_to(r, decimals),
    );
    Hint::gives(Gives::SignedAxis { column, sign }, text)
}

/// A half turn's axis as its hint finds it: the column of (R + I)/2 with the largest
/// diagonal entry, scaled to unit length.
fn half_turn_column(r: &DMat3) -> DVec3 {
    let half = (*r + DMat3::IDENTITY) * 0.5;
    let j = (0..3)
        .max_by(|a, b| half.col(*a)[*a].total_cmp(&half.col(*b)[*b]))
        .unwrap_or(0);
    half.col(j).normalize()
}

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
    /// Predict Q at θ = 0 or 180°: Q = ±N, and φ does nothing.
    AtPole,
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

/// Within this of a lock (and not at it) the hints take ψ from φ and the fixed combination.
pub const NEAR_LOCK_DEG: f64 = 5.0;

/// Decimals of a matrix on a worksheet, and in the window's practice panel.
pub const PAPER_DECIMALS: usize = 3;
pub const WINDOW_DECIMALS: usize = 4;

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
                let (name, product) = convention_words(*construction);
                format!(
                    "Move the {name} sliders (R = {product}) until the frame n, o, a lies on the faint target frame nₜ, oₜ, aₜ."
                )
            }
            Exercise::ReadMatrix { .. } => {
                "By Euler's theorem this R is one turn by an angle θₖ in [0°, 180°] about a unit axis k. Find θₖ and k.".into()
            }
            Exercise::PredictQ { phi, theta } => format!(
                "N = (0, 0, 1) is turned about y by θ = {}, then about z by φ = {}. Where is Q = R N?",
                degrees_label(*theta),
                degrees_label(*phi)
            ),
        }
    }

    /// What to do on paper (a worksheet), where there are no sliders and no window.
    pub fn paper_prompt(&self) -> String {
        match self {
            Exercise::FindAngles { construction, .. } => {
                let (name, product) = convention_words(*construction);
                format!(
                    "Find the {name} angles φ, θ, ψ, R = {product}, of the target frame n, o, a drawn beside, the columns of"
                )
            }
            _ => self.prompt(),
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
                (theta.sin().abs() < 1e-12).then_some(Degenerate::AtPole)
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
                "The frames are {} apart (the angle of the one turn that takes the target to your frame); below {FRAME_TOLERANCE_DEG}° is solved.",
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
        let e = construction.sequence().decompose(target);
        let lock = e.gimbal_lock?;
        Some(format!(
            "The target is at gimbal lock (θ = {}): Rz(φ) and the last turn are about one axis, so only {} = {} is fixed, and every φ, ψ with that {} is right.",
            degrees_label(e.angles[1]),
            lock.combination.between("φ", "ψ"),
            degrees_label(lock.value),
            sum_or_difference(lock.combination)
        ))
    }

    /// The hints, one at a time: the lecture's formulas with this exercise's numbers. Each
    /// hint that computes something carries its formula (`Hint::gives`), from which its text
    /// is written, so that a test can follow it.
    pub fn hints(&self) -> Vec<Hint> {
        self.hints_as_printed(PAPER_DECIMALS)
    }

    /// The hints beside a matrix printed to `decimals` decimals: every number they quote,
    /// and every value their formulas give, is computed from the printed entries, as a
    /// student who follows them computes.
    pub fn hints_as_printed(&self, decimals: usize) -> Vec<Hint> {
        let r = printed(&self.rotation(), decimals);
        let at = (&r, decimals);
        let show = |v: f64| shown_to(v, decimals);
        let n = |row: usize, col: usize| show(r.col(col - 1)[row - 1]);
        match self {
            Exercise::FindAngles {
                construction: Construction::Zyz,
                ..
            } => {
                let mut hints = vec![
                    Hint::prose(format!(
                        "In these hints R is the target's matrix, its columns the target frame's axes. Its third column is Q = (cos φ sin θ, sin φ sin θ, cos θ) = ({}, {}, {}).",
                        n(1, 3),
                        n(2, 3),
                        n(3, 3)
                    )),
                    Hint::angle(1, zyz_angles().theta, at, |f, v| {
                        format!(
                            "So cos θ = R₃₃ and sin θ = √(R₁₃² + R₂₃²): θ = {f} = {v}, in [0°, 180°] (atan2 of both, because near 0° and 180° acos(R₃₃) magnifies the rounding of the printed R₃₃). Set θ first."
                        )
                    }),
                ];
                if self.degenerate() == Some(Degenerate::GimbalLock) {
                    hints.push(self.lock_hint(&r, decimals));
                } else {
                    hints.push(Hint::angle(0, zyz_angles().phi, at, |f, v| {
                        format!("φ from the third column: φ = {f} = {v}{FULL_TURN}.")
                    }));
                    hints.push(self.near_lock_psi(at).unwrap_or_else(|| {
                        Hint::angle(2, zyz_angles().psi, at, |f, v| {
                            format!("ψ from the third row: ψ = {f} = {v}{FULL_TURN}.")
                        })
                    }));
                }
                hints
            }
            Exercise::FindAngles {
                construction: Construction::Zyx,
                ..
            } => {
                let mut hints = vec![Hint::angle(1, zyx_angles().theta, at, |f, v| {
                    format!(
                        "In these hints R is the target's matrix, its columns the target frame's axes: R = Rz(φ) Ry(θ) Rx(ψ). Its bottom-left entry is R₃₁ = −sin θ, and its first column's length across z is √(R₁₁² + R₂₁²) = cos θ: θ = {f} = {v}, in [−90°, 90°] (atan2 of both, because near ±90° asin(−R₃₁) magnifies the rounding). Set θ first."
                    )
                })];
                if self.degenerate() == Some(Degenerate::GimbalLock) {
                    hints.push(self.lock_hint(&r, decimals));
                } else {
                    hints.push(Hint::angle(0, zyx_angles().phi, at, |f, v| {
                        format!("φ from the first column: φ = {f} = {v}{FULL_TURN}.")
                    }));
                    hints.push(self.near_lock_psi(at).unwrap_or_else(|| {
                        Hint::angle(2, zyx_angles().psi, at, |f, v| {
                            format!("ψ from the third row: ψ = {f} = {v}{FULL_TURN}.")
                        })
                    }));
                }
                hints
            }
            Exercise::ReadMatrix { degenerate, .. } => {
                let mut hints = vec![turn_angle_hint(&r, decimals)];
                match degenerate {
                    Some(Degenerate::NoTurn) => hints.push(Hint::prose(
                        "cos θₖ = 1: θₖ = 0, R = I turns nothing, and every axis k is right.",
                    )),
                    Some(Degenerate::HalfTurn) => hints.push(half_turn_hint(&r, decimals)),
                    _ if Expr::Trace.eval(&r) < 1.0 => {
                        hints.push(symmetric_axis_hint(&r, decimals))
                    }
                    _ => {
                        let differences = differences();
                        hints.push(Hint::gives(
                            Gives::Axis(differences.clone()),
                            format!(
                                "The axis from the off-diagonal differences: 2 sin θₖ k = {} = {}. Scale it to unit length: that is k.",
                                differences.symbols(),
                                differences.numbers_to(&r, decimals)
                            ),
                        ));
                    }
                }
                hints
            }
            Exercise::PredictQ { phi, theta } => {
                let q = VectorExpr([
                    given("φ", *phi).cos().times(given("θ", *theta).sin()),
                    given("φ", *phi).sin().times(given("θ", *theta).sin()),
                    given("θ", *theta).cos(),
                ]);
                let mut hints = vec![Hint::prose(
                    "Q = R N is the third column of Rz(φ) Ry(θ): Ry(θ) takes N down the meridian in the x–z plane, then Rz(φ) turns it along its circle of latitude. (The lecture's prose names the turn about z first; its matrices, which this follows, turn about y first.)",
                )];
                if self.degenerate().is_some() {
                    let (first, q) = if theta.cos() > 0.0 {
                        ("leaves N where it is", "N = (0, 0, 1)")
                    } else {
                        ("takes N to the south pole −N", "−N = (0, 0, −1)")
                    };
                    hints.push(Hint::prose(format!(
                        "Here θ = {}: the turn about y {first}, and a turn about z leaves every point of the z axis where it is. So φ does nothing: Q = {q}.",
                        degrees_label(*theta),
                    )));
                }
                hints.push(Hint::gives(
                    Gives::Point(q.clone()),
                    format!("Q = {} = {}.", q.symbols(), q.numbers_to(&r, decimals)),
                ));
                hints
            }
        }
    }

    /// At a gimbal-lock target: the one combination of φ and ψ the upper-left block fixes,
    /// with the formula and sign right for this lock (atan2(−R₁₂, R₂₂) is φ + ψ at ZYZ θ = 0
    /// and ZYX θ = −90°, φ − ψ at ZYZ θ = 180° and ZYX θ = +90°).
    fn lock_hint(&self, r: &DMat3, decimals: usize) -> Hint {
        let e = self.construction_sequence().decompose(r);
        let lock = e
            .gimbal_lock
            .expect("a gimbal-lock exercise's target is at a lock");
        let which = lock.combination.between("φ", "ψ");
        let formula = lock_combination();
        let text = format!(
            "At θ = {} the first and last turns are about one axis, so only {which} is fixed: {which} = {} = {}{FULL_TURN}. Any φ and ψ with that {} are right; ψ = 0 is the simplest.",
            degrees_label(e.angles[1]),
            formula.symbols(),
            formula.numbers_to(r, decimals),
            sum_or_difference(lock.combination)
        );
        Hint::gives(
            Gives::Lock {
                combination: lock.combination,
                formula,
            },
            text,
        )
    }

    /// Near a lock (θ within `NEAR_LOCK_DEG` of it, as the printed entries give θ), the
    /// entries that give φ and ψ are small and their rounding moves each by degrees, while
    /// φ ± ψ comes from large ones: ψ from φ and that combination, as at the lock itself.
    fn near_lock_psi(&self, (r, decimals): (&DMat3, usize)) -> Option<Hint> {
        let Exercise::FindAngles { construction, .. } = self else {
            return None;
        };
        let sequence = construction.sequence();
        let theta = match construction {
            Construction::Zyz => zyz_angles().theta,
            Construction::Zyx => zyx_angles().theta,
        }
        .eval(r);
        let lock = sequence
            .lock_angles()
            .into_iter()
            .find(|l| (theta - l).abs().to_degrees() < NEAR_LOCK_DEG)?;
        // atan2(−R₁₂, R₂₂) is φ + ψ next to ZYZ θ = 0 and ZYX θ = −90°, φ − ψ next to ZYZ
        // θ = 180° and ZYX θ = +90°.
        let sum = lock <= 0.0;
        let phi = match construction {
            Construction::Zyz => zyz_angles().phi,
            Construction::Zyx => zyx_angles().phi,
        };
        let combination = lock_combination();
        let (formula, which) = if sum {
            (combination.clone().minus(phi), "φ + ψ")
        } else {
            (phi.minus(combination.clone()), "φ − ψ")
        };
        // The entries that give φ and ψ are about sin θ (cos θ for ZYX) in size; a rounding
        // of half a unit in the last printed decimal turns them by up to this much.
        let small = (theta - lock).abs().sin();
        let spread = (0.5 * 10f64.powi(-(decimals as i32)) / small).atan();
        let text = format!(
            "θ is {} from the lock at {}: the entries φ and ψ come from are only about {} in size, and their printed rounding can move each by up to {}, while {which} = {} = {} comes from entries near 1 and barely moves. So take ψ from φ and that: ψ = {} = {}{FULL_TURN}. Near the lock the rotation depends mostly on {which}: a φ and ψ apart from the key's by equal and opposite amounts give nearly the same R.",
            degrees_label((theta - lock).abs()),
            degrees_label(lock),
            shown_to(small, 3),
            degrees_label(spread),
            combination.symbols(),
            combination.numbers_to(r, decimals),
            formula.symbols(),
            formula.numbers_to(r, decimals),
        );
        Some(Hint::gives(Gives::Angle { index: 2, formula }, text))
    }

    fn construction_sequence(&self) -> crate::math::Sequence {
        match self {
            Exercise::FindAngles { construction, .. } => construction.sequence(),
            _ => Construction::Zyz.sequence(),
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
                let k = aa.axis.to_array().map(shown).join(", ");
                match degenerate {
                    Some(Degenerate::NoTurn) => "θₖ = 0°: R = I, and any axis k is right.".into(),
                    Some(Degenerate::HalfTurn) => {
                        // The sign the hint's column gives, so that key and hint agree.
                        let column = half_turn_column(&r);
                        let k = column.to_array().map(shown).join(", ");
                        format!("θₖ = 180° about k = ({k}); −k is just as right.")
                    }
                    _ => format!("θₖ = {} about k = ({k}).", degrees_label(aa.angle)),
                }
            }
            Exercise::PredictQ { .. } => {
                let q = r.z_axis.to_array().map(shown).join(", ");
                format!("Q = ({q}).")
            }
        }
    }
}

/// θₖ and k typed for the rotation `matrix`.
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
        if let Some(message) = past_half_turn(&truth, angle, axis) {
            return not_right(message);
        }
        let hint = if angle > truth.angle {
            "too large"
        } else {
            "too small"
        };
        // How far, in bands: the exact distance, added to what was typed, would be the
        // answer.
        let by = match angle_off.to_degrees() {
            d if d < 10.0 => "by less than 10°",
            d if d < 45.0 => "by 10° to 45°",
            _ => "by more than 45°",
        };
        return not_right(format!("θₖ = {} is {hint}, {by}.", degrees_label(angle)));
    }
    if !truth.axis_defined {
        return Feedback {
            solved: true,
            message: "Solved: θₖ = 0, R = I, and every axis is right, yours too.".into(),
            error: Some(angle_off),
        };
    }
    let Some(k) = axis.try_normalize() else {
        return not_right("θₖ is right; now give k, a direction such as 0, 0, 1.".into());
    };
    let off = |candidate: DVec3| k.dot(candidate).clamp(-1.0, 1.0).acos();
    let mut axis_off = off(truth.axis);
    if truth.sign_arbitrary {
        axis_off = axis_off.min(off(-truth.axis));
    }
    if axis_off.to_degrees() < AXIS_TOLERANCE_DEG {
        let both = if truth.sign_arbitrary {
            " At θₖ = 180° k and −k are the same turn, so either sign is right."
        } else {
            ""
        };
        Feedback {
            solved: true,
            message: format!("Solved: θₖ and k are right.{both}"),
            error: Some(axis_off),
        }
    } else if off(-truth.axis).to_degrees() < AXIS_TOLERANCE_DEG {
        not_right(
            "θₖ is right and k points the wrong way: −k with θₖ is the turn the other way round. Check the sign of the off-diagonal differences.".into(),
        )
    } else {
        not_right(format!(
            "θₖ is right; k is {} off.",
            degrees_label(axis_off)
        ))
    }
}

/// θₖ typed past 180° whose 360° − θₖ is right: what that turn is, with the k the student
/// typed. A turn by θ about k is the turn by 360° − θ about −k, so the typed pair is this
/// rotation only where the typed k is −k; with k itself it is the inverse.
fn past_half_turn(truth: &AxisAngle, angle: f64, axis: DVec3) -> Option<String> {
    let other_way = std::f64::consts::TAU - angle;
    let in_range = degrees_label(other_way);
    if angle <= std::f64::consts::PI
        || (other_way - truth.angle).abs().to_degrees() >= ANGLE_TOLERANCE_DEG
    {
        return None;
    }
    let typed = degrees_label(angle);
    let within = |k: DVec3, candidate: DVec3| {
        k.dot(candidate).clamp(-1.0, 1.0).acos().to_degrees() < AXIS_TOLERANCE_DEG
    };
    let written = |v: DVec3| v.to_array().map(shown).join(", ");
    Some(match axis.try_normalize() {
        Some(k) if within(k, -truth.axis) => format!(
            "θₖ = {typed} about your k is this rotation the long way round: the same turn as {in_range} about your k reversed. Euler's theorem takes θₖ in [0°, 180°]: give {in_range} and ({}).",
            written(-k)
        ),
        Some(k) if within(k, truth.axis) => format!(
            "θₖ = {typed} about your k is the same turn as {in_range} about your k reversed, which turns the other way from R (its inverse, Rᵀ). R turns {in_range} about your k: give {in_range} and keep k = ({}).",
            written(k)
        ),
        _ => format!(
            "Euler's theorem takes θₖ in [0°, 180°], and {typed} is past 180°: the turn by {typed} about k is the turn by 360° − {typed} = {in_range} about −k. Give the angle in range, then check k."
        ),
    })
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
