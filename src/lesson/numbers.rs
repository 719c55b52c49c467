//! The live numbers of a lesson step: the step's formula with the rotation in hand put in,
//! named in the lesson file by a key. Pure: lines of text from a `Readout`.

use crate::formula::Expr;
use crate::math::axis_angle::{frame_with_third_column, rodrigues, skew_vector};
use crate::math::max_abs_difference;
use crate::math::rotation::{ry, rz};
use crate::math::{Readout, rows_of};
use crate::scene::{AnimationFrame, Construction, Params};
use crate::shown::{AngleUnit, fixed, residual};
use glam::{DMat3, DVec3};

/// What the figure shows now: the frame's rotation and the construction's angles that made
/// it (the sliders', or the animation's at this moment), so that the numbers follow the
/// picture, not the rotation the step started from.
#[derive(Clone, Debug, PartialEq)]
pub struct OnScreen {
    pub readout: Readout,
    pub angles: [f64; 3],
    pub construction: Construction,
    /// The rotation the step is about, whatever moment an animation is at.
    pub whole: Readout,
    /// Its angles as the sliders hold them (at a lock, the φ and ψ typed, not those read
    /// back from R).
    pub whole_angles: [f64; 3],
    /// While a reading of the product plays: the angles each reading has turned so far
    /// (the moving axes' first, then the fixed axes'), as the product's three angles.
    pub so_far: Vec<(&'static str, [f64; 3])>,
}

impl OnScreen {
    /// The figure of `params`, at `animation`'s moment where one is playing.
    pub fn of(params: &Params, animation: Option<AnimationFrame>) -> OnScreen {
        use crate::scene::AnimationKind;
        let (rotation, angles): (DMat3, [f64; 3]) = match animation {
            Some(frame) => {
                let animated = frame.evaluate(params);
                (animated.rotation, animated.angles)
            }
            None => (params.rotation, params.angles),
        };
        let so_far = match animation {
            Some(frame) => {
                let at = |kind| AnimationFrame { kind, t: frame.t }.evaluate(params).angles;
                let moving = ("moving axes", at(AnimationKind::Intrinsic));
                let fixed = ("fixed axes", at(AnimationKind::Extrinsic));
                match frame.kind {
                    AnimationKind::Intrinsic => vec![moving],
                    AnimationKind::Extrinsic => vec![fixed],
                    AnimationKind::Readings => vec![moving, fixed],
                    _ => Vec::new(),
                }
            }
            None => Vec::new(),
        };
        OnScreen {
            readout: Readout::of(&rotation),
            angles,
            construction: params.construction,
            whole: Readout::of(&params.rotation),
            whole_angles: params.angles,
            so_far,
        }
    }

    /// A still rotation, made from the lecture's ZYZ angles read back from it.
    pub fn still(rotation: &DMat3) -> OnScreen {
        let readout = Readout::of(rotation);
        OnScreen {
            angles: readout.zyz.angles,
            whole_angles: readout.zyz.angles,
            whole: readout.clone(),
            readout,
            construction: Construction::Zyz,
            so_far: Vec::new(),
        }
    }
}

/// The keys a step's `numbers` may name.
pub const KEYS: [&str; 12] = [
    "north-pole",
    "columns",
    "stabilizer",
    "isotropy",
    "zyz",
    "orders",
    "zyz-recovery",
    "zyx",
    "gimbal-lock",
    "euler-theorem",
    "rodrigues",
    "recovery",
];

/// "name = formula = numbers = value": a formula of the lecture as a line, with the
/// rotation's numbers put in and the value it gives.
fn formula_line(name: &str, formula: &Expr, r: &DMat3, unit: AngleUnit) -> String {
    let value = formula.eval(r);
    let shown = unit.show(value, 2);
    let mut line = format!(
        "{name} = {} = {} = {shown}",
        formula.symbols(),
        formula.numbers(r),
    );
    // atan2 answers in (−180°, 180°]; φ, ψ and their sum or difference are given over
    // [0°, 360°). A value that shows as zero needs no second form.
    if shown.starts_with('-') && name != "θ" {
        line += &format!(
            ", that is {}",
            unit.show(crate::math::wrap_full_turn(value), 2)
        );
    }
    line
}

/// A vector whose entries may be tiny, in e-notation where three decimals would show 0.
fn small_vector(v: DVec3) -> String {
    if v.abs().max_element() >= 1e-3 {
        return vector(v);
    }
    let [x, y, z] = v.to_array().map(|c| format!("{c:.3e}"));
    format!("({x}, {y}, {z})")
}

fn vector(v: DVec3) -> String {
    let [x, y, z] = v.to_array().map(|c| fixed(c, 3));
    format!("({x}, {y}, {z})")
}

/// How many significant digits of `truth` an approximation gets right; none where it is
/// exact.
fn significant_digits(approximation: f64, truth: f64) -> Option<f64> {
    let error = (approximation - truth).abs();
    (error != 0.0).then(|| {
        (truth.abs().max(f64::MIN_POSITIVE) / error)
            .log10()
            .floor()
            .max(0.0)
    })
}

/// How far acos of the trace and atan2 agree, in words: in how many significant digits.
pub fn agreement(acos: f64, atan2: f64) -> String {
    match significant_digits(acos, atan2) {
        None => "acos and atan2 agree in every digit".into(),
        Some(digits) => format!(
            "acos and atan2 agree to {digits} significant digits (they differ by {:.1e}°)",
            (acos - atan2).abs().to_degrees()
        ),
    }
}

/// Within this of 0° or 180° the recovery lines show the distance to that end, where acos
/// of the trace loses its digits.
const NEAR_END_DEG: f64 = 1.0;

/// The lecture's recovery of θₖ and k, with acos and atan2 side by side to ten decimals and,
/// near an end, the distance to it by each (where acos's loss shows), and the way k was
/// actually found.
fn recovery_lines(readout: &Readout) -> Vec<String> {
    use std::f64::consts::{FRAC_PI_2, PI};
    let rec = &readout.recovery;
    let deg = |r: f64| format!("{:.10}°", r.to_degrees());
    let near_half_turn = rec.theta > FRAC_PI_2;
    let mut lines = vec![if near_half_turn {
        format!(
            "tr X = {}, cos θₖ = {}, cos θₖ + 1 = {:.3e}",
            fixed(rec.trace, 6),
            fixed(rec.cos_theta, 6),
            rec.cos_theta + 1.0
        )
    } else {
        format!(
            "tr X = {}, cos θₖ = {}, 1 − cos θₖ = {:.3e}",
            fixed(rec.trace, 6),
            fixed(rec.cos_theta, 6),
            1.0 - rec.cos_theta
        )
    }];
    let distance_from_end = |r: f64| if near_half_turn { PI - r } else { r };
    let near_end = distance_from_end(rec.theta).to_degrees() < NEAR_END_DEG;
    if near_end && readout.axis_angle.axis_defined && !readout.axis_angle.sign_arbitrary {
        let end = if near_half_turn {
            "180° − θₖ"
        } else {
            "θₖ"
        };
        // Twelve digits: enough to show where θₖ's own rounding ends (about ten digits).
        let gap = |g: f64| format!("{:.12e}°", g.to_degrees());
        let from_end = |r: f64| gap(distance_from_end(r));
        lines.push(format!(
            "acos:  θₖ = {}, {end} = {}",
            deg(rec.theta_acos),
            from_end(rec.theta_acos)
        ));
        lines.push(format!(
            "atan2: θₖ = {}, {end} = {}",
            deg(rec.theta),
            from_end(rec.theta)
        ));
        lines.push(agreement(rec.theta_acos, rec.theta));
        if near_half_turn {
            lines.push(format!(
                "directly: {end} = atan2(‖vee(X − Xᵀ)‖/2, −(tr X − 1)/2) = {}",
                gap(rec.from_end)
            ));
        }
        // The yardstick: the same gap in 32-digit arithmetic on the same entries, not one
        // of the formulas it measures.
        if let Some(truth) =
            crate::math::double_double::gap_from_end(&readout.rotation, near_half_turn)
        {
            let of = |approximation: f64| digits_of(approximation, truth);
            // What the matrix itself holds: its entries are rounded to about 1.1e−16, which
            // leaves the small angle uncertain by as much whatever the formula (acos, asin
            // and atan2 of exact entries differ by that much, as the matrix is not quite
            // orthogonal).
            let held = (truth / f64::EPSILON).log10().round().max(0.0);
            lines.push(format!(
                "the entries are rounded to 16 digits, which leaves {end} uncertain in its {}th digit whatever the formula: the matrix holds about {held} digits of it",
                held + 1.0
            ));
            let mut against = format!(
                "against 32-digit arithmetic on these entries ({end} = {}, to within that): acos gets {}, atan2's θₖ{} {}",
                gap(truth),
                of(distance_from_end(rec.theta_acos)),
                if near_half_turn {
                    ", then 180° minus it,"
                } else {
                    ""
                },
                of(distance_from_end(rec.theta)),
            );
            if near_half_turn {
                against += &format!(", atan2 formed directly {}", of(rec.from_end));
            }
            lines.push(against);
        }
    } else {
        lines.push(format!("acos:  θₖ = {}", deg(rec.theta_acos)));
        lines.push(format!("atan2: θₖ = {}", deg(rec.theta)));
        lines.push(agreement(rec.theta_acos, rec.theta));
    }
    lines.push(format!(
        "2 sin θₖ k = {}",
        small_vector(rec.k_sin_theta * 2.0)
    ));
    let axis = vector(readout.axis_angle.axis);
    if !readout.axis_angle.axis_defined {
        lines.push("θₖ = 0: X = I, and every axis k is right".into());
    } else if readout.axis_angle.sign_arbitrary {
        lines.push(format!(
            "θₖ = 180°: the differences vanish; k = {axis} from (X + I)/2 = k kᵀ, and k and −k are both right"
        ));
    } else if near_half_turn {
        lines.push(format!(
            "k = {axis} from ((X + Xᵀ)/2 − cos θₖ I)/(1 − cos θₖ) = k kᵀ, its sign from the differences (above 90°)"
        ));
    } else {
        lines.push(format!(
            "k = {axis} from the differences, as used up to 90°"
        ));
    }
    lines.extend(the_two_ends(readout));
    lines
}

/// The cases at the two ends of [0°, 180°], made now from this rotation's axis: the half
/// turn, whose differences vanish, and a tiny turn, whose axis an entry's rounding moves.
fn the_two_ends(readout: &Readout) -> Vec<String> {
    use crate::math::AxisAngle;
    let k = if readout.axis_angle.axis_defined {
        readout.axis_angle.axis
    } else {
        DVec3::Z
    };
    let half = crate::math::axis_angle::half_turn(k);
    let read = AxisAngle::from_matrix(&half);
    let tiny_angle = 1e-4f64.to_radians();
    let mut tiny = rodrigues(k, tiny_angle);
    tiny.y_axis.x += 1e-9;
    let moved = AxisAngle::from_matrix(&tiny)
        .axis
        .dot(k)
        .clamp(-1.0, 1.0)
        .acos();
    vec![
        format!(
            "at 180° about the same k: X = 2 k kᵀ − I, the differences {}, k = {} from (X + I)/2, −k as right",
            small_vector(skew_vector(&half)),
            vector(read.axis)
        ),
        format!(
            "at 0.0001° about it, R₁₂ off by 1e−9 moves k by {:.3}°: near θₖ = 0 an error ε in an entry moves k by up to about ε/θₖ = {:.3}°",
            moved.to_degrees(),
            (1e-9 / tiny_angle).to_degrees()
        ),
    ]
}

/// The keys whose lines read the ZYZ angles back from R (the isotropy step says it in its
/// own first line; the orders step takes the sliders' angles).
const READ_BACK: [&str; 1] = ["zyz-recovery"];

/// At a ZYZ lock the angles read back from R are one member of a family: said wherever they
/// are, so that a φ, ψ that differ from the sliders' do not look like an error.
fn read_back_at_a_lock(key: &str, readout: &Readout, unit: AngleUnit) -> Option<String> {
    let lock = readout.zyz.gimbal_lock?;
    READ_BACK.contains(&key).then(|| {
        format!(
            "gimbal lock: the φ, θ, ψ read back from R take ψ = 0; only {} = {} is fixed, and every φ, ψ with it is as right",
            lock.combination.between("φ", "ψ"),
            unit.show(lock.value, 2)
        )
    })
}

/// An angle of [0°, 360°) that rounding left a hair below 360°, as 0.
fn below_full_turn(angle: f64) -> f64 {
    if std::f64::consts::TAU - angle < 1e-9 {
        0.0
    } else {
        angle
    }
}

/// How many significant digits of `truth` an approximation gets right, in words.
fn digits_of(approximation: f64, truth: f64) -> String {
    match significant_digits(approximation, truth) {
        None => "every digit".into(),
        Some(digits) => format!("{digits} significant digits"),
    }
}

fn matrix(m: &glam::DMat3) -> String {
    rows_of(m)
        .iter()
        .map(|r| r.map(|v| fixed(v, 3)).join(" "))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The lines for `key` (one of [`KEYS`]); an unknown key gives none (the lesson file is
/// checked when it is read). Negative numbers carry a true minus sign, as the lesson's text.
pub fn live_numbers(key: &str, on_screen: &OnScreen, unit: AngleUnit) -> Vec<String> {
    live_lines(key, on_screen, unit)
        .iter()
        .map(NumberLine::text)
        .collect()
}

/// One line of a step's live numbers: text, or a matrix set as a 3×3 grid.
#[derive(Clone, Debug, PartialEq)]
pub enum NumberLine {
    Text(String),
    Matrix { name: &'static str, matrix: DMat3 },
}

impl NumberLine {
    /// The line as one line of text ("T = [0.500 −0.866 0.000; …]" for a matrix).
    pub fn text(&self) -> String {
        match self {
            NumberLine::Text(text) => text.clone(),
            NumberLine::Matrix { name, matrix: m } => {
                crate::shown::true_minus(&format!("{name} = [{}]", matrix(m)))
            }
        }
    }
}

/// The lines for `key` as the panel shows them: text, and matrices as grids.
pub fn live_lines(key: &str, on_screen: &OnScreen, unit: AngleUnit) -> Vec<NumberLine> {
    matrix_lines(key, on_screen, unit).unwrap_or_else(|| {
        let mut lines = lines_for(key, on_screen, unit);
        lines.extend(read_back_at_a_lock(key, &on_screen.readout, unit));
        lines
            .into_iter()
            .map(|line| NumberLine::Text(crate::shown::true_minus(&line)))
            .collect()
    })
}

/// The keys whose numbers hold a matrix: T (isotropy), R (zyz), C (Euler's theorem).
fn matrix_lines(key: &str, on_screen: &OnScreen, unit: AngleUnit) -> Option<Vec<NumberLine>> {
    let readout = &on_screen.readout;
    let a = |radians: f64| unit.show_near_singular(radians, 2);
    let text = |line: String| NumberLine::Text(crate::shown::true_minus(&line));
    let [phi, theta, psi] = readout.zyz.angles;
    Some(match key {
        "isotropy" => {
            let iso = &readout.isotropy;
            vec![
                text(match readout.zyz.gimbal_lock {
                    // Q = ±N fixes θ, not φ: the φ read back is the lock's ψ = 0 member.
                    Some(lock) => format!(
                        "Q = {}N fixes θ = {} but not φ: only {} is fixed, and φ = {} is taken with ψ = 0",
                        if iso.theta > std::f64::consts::FRAC_PI_2 {
                            "−"
                        } else {
                            ""
                        },
                        a(iso.theta),
                        lock.combination.between("φ", "ψ"),
                        a(iso.phi)
                    ),
                    None => format!("φ = {}, θ = {} from Q", a(iso.phi), a(iso.theta)),
                }),
                NumberLine::Matrix {
                    name: "T",
                    matrix: iso.t,
                },
                text(format!(
                    "T = Rz(ψ) with ψ = {} (off by {})",
                    a(below_full_turn(iso.psi)),
                    residual(iso.residual)
                )),
            ]
        }
        "zyz" => vec![
            text(format!("φ = {}, θ = {}, ψ = {}", a(phi), a(theta), a(psi))),
            NumberLine::Matrix {
                name: "R",
                matrix: readout.rotation,
            },
        ],
        "euler-theorem" => {
            let aa = readout.axis_angle;
            if !aa.axis_defined {
                return Some(vec![text("θₖ = 0: R = I, and every axis k works".into())]);
            }
            let c = frame_with_third_column(aa.axis);
            vec![
                text(format!(
                    "θₖ = {} about k = {}",
                    a(aa.angle),
                    vector(aa.axis)
                )),
                NumberLine::Matrix {
                    name: "C",
                    matrix: c,
                },
                text(format!(
                    "C Rz(θₖ) Cᵀ = X (that is R) to {}",
                    residual(max_abs_difference(
                        &(c * rz(aa.angle) * c.transpose()),
                        &readout.rotation
                    ))
                )),
            ]
        }
        _ => return None,
    })
}

fn lines_for(key: &str, on_screen: &OnScreen, unit: AngleUnit) -> Vec<String> {
    let readout = &on_screen.readout;
    let a = |radians: f64| unit.show_near_singular(radians, 2);
    let [phi, theta, psi] = readout.zyz.angles;
    match key {
        "north-pole" => {
            // The angles on screen (the sliders', at a lock too, where Q does not fix φ).
            let [phi, theta] = match on_screen.construction {
                Construction::Zyz => [on_screen.angles[0], on_screen.angles[1]],
                Construction::Zyx => [phi, theta],
            };
            vec![
                format!("φ = {}, θ = {}", a(phi), a(theta)),
                format!(
                    "Ry(θ) N = {}  (down the meridian)",
                    vector(crate::math::lecture::meridian_point(theta))
                ),
                format!("Q = Rz(φ) Ry(θ) N = {}", vector(readout.north_pole_image)),
            ]
        }
        "columns" => {
            let r = readout.rotation;
            vec![
                // No combining hats here: the monospace face sets them apart from the letter.
                format!("n = {}, the image of x", vector(r.x_axis)),
                format!("o = {}, the image of y", vector(r.y_axis)),
                format!("a = {}, the image of z: Q", vector(r.z_axis)),
                format!(
                    "n × o − a: largest entry {}; n · o = {}",
                    residual((r.x_axis.cross(r.y_axis) - r.z_axis).abs().max_element()),
                    fixed(r.x_axis.dot(r.y_axis), 3)
                ),
            ]
        }
        "stabilizer" => {
            // The turn about N itself, by the ψ on screen: Q's own stabilizer, the conjugate
            // A Rz(ψ) Aᵀ, comes with the three readings.
            let psi = match on_screen.construction {
                Construction::Zyz => on_screen.angles[2],
                Construction::Zyx => psi,
            };
            let g = rz(psi);
            vec![
                format!(
                    "g = Rz(ψ) with ψ = {}: g N = {} = N",
                    a(below_full_turn(crate::math::wrap_full_turn(psi))),
                    vector(g.z_axis)
                ),
                format!(
                    "its first two columns {} and {} lie in the x–y plane",
                    vector(g.x_axis),
                    vector(g.y_axis)
                ),
                format!(
                    "det g = {}: and every g with g N = N is such a turn",
                    fixed(g.determinant(), 3)
                ),
            ]
        }
        "orders" => {
            // The rotation the step is about, not a moment of the readings' animation: mid-run
            // its ψ is 0 and the check is empty.
            let whole = &on_screen.whole;
            // The sliders' angles where they are ZYZ's: at a lock they, not the ψ = 0 member
            // read back, are what the identity is checked on.
            let [phi, theta, psi] = match on_screen.construction {
                Construction::Zyz => on_screen.whole_angles,
                Construction::Zyx => whole.zyz.angles,
            };
            let q = whole.north_pole_image;
            let product = whole.rotation;
            let third_way = rodrigues(q, psi) * rz(phi) * ry(theta);
            let mut lines = vec![
                format!("φ = {}, θ = {}, ψ = {}", a(phi), a(theta), a(psi)),
                "intrinsic: about z by φ, the new y by θ, the newest z by ψ".into(),
                "extrinsic: about the fixed z by ψ, the fixed y by θ, the fixed z by φ".into(),
                format!(
                    "Rot(Q, ψ) Rz(φ) Ry(θ) − Rz(φ) Ry(θ) Rz(ψ): largest entry {}, with Q = {}",
                    residual(max_abs_difference(&third_way, &product)),
                    vector(q)
                ),
            ];
            let last = on_screen.construction.sequence().axes[2].letter();
            for (reading, [p, t, s]) in &on_screen.so_far {
                lines.push(format!(
                    "{reading} so far: Rz({}) Ry({}) R{last}({})",
                    a(*p),
                    a(*t),
                    a(*s)
                ));
            }
            lines
        }
        "zyz-recovery" => {
            let r = readout.rotation;
            let mut lines = vec![format!("φ = {}, θ = {}, ψ = {}", a(phi), a(theta), a(psi))];
            lines.extend(
                crate::formula::zyz_angles()
                    .named()
                    .iter()
                    .map(|(name, f)| formula_line(name, f, &r, unit)),
            );
            if let Some(lock) = readout.zyz.gimbal_lock {
                lines.truncate(2);
                lines.push("R₁₃ = R₂₃ = 0, and atan2(0, 0) decides nothing".into());
                let which = lock.combination.between("φ", "ψ");
                lines.push(format!("only {which} is fixed:"));
                lines.push(formula_line(
                    &which,
                    &crate::formula::lock_combination(),
                    &r,
                    unit,
                ));
            } else {
                let [phi, theta, psi] = readout.zyz.angles;
                let pi = std::f64::consts::PI;
                let other = crate::math::Sequence::ZYZ.compose([phi + pi, -theta, psi + pi]);
                lines.push(format!(
                    "(φ + 180°, −θ, ψ + 180°) gives the same R to {}, with θ = {} out of range",
                    residual(max_abs_difference(&other, &r)),
                    a(-theta)
                ));
            }
            lines
        }
        "zyx" => {
            let [phi, theta, psi] = readout.zyx.angles;
            let r = readout.rotation;
            let mut lines = vec![format!(
                "yaw φ = {}, pitch θ = {}, roll ψ = {}",
                a(phi),
                a(theta),
                a(psi)
            )];
            lines.extend(
                crate::formula::zyx_angles()
                    .named()
                    .iter()
                    .map(|(name, f)| formula_line(name, f, &r, unit)),
            );
            if let Some(lock) = readout.zyx.gimbal_lock {
                // At θ = ±90° the φ and ψ formulas read atan2 of rounding: only one
                // combination can be read.
                lines.truncate(2);
                let which = lock.combination.between("φ", "ψ");
                lines.push(format!("locked at θ = ±90°: only {which} is fixed:"));
                lines.push(formula_line(
                    &which,
                    &crate::formula::lock_combination(),
                    &r,
                    unit,
                ));
            }
            lines.push(if theta < 0.0 {
                "θ < 0: the lecture's range [0°, 180°] does not reach this rotation".into()
            } else {
                "θ ≥ 0: the lecture's range [0°, 180°] reaches this one".into()
            });
            lines
        }
        "gimbal-lock" => {
            let name = on_screen.construction.sequence().name();
            let [p, t, q] = on_screen.angles;
            let mut lines = vec![format!(
                "{name} on screen: φ = {}, θ = {}, ψ = {}",
                a(p),
                a(t),
                a(q)
            )];
            for (name, e) in [("ZYZ", &readout.zyz), ("ZYX", &readout.zyx)] {
                match e.gimbal_lock {
                    Some(lock) => lines.push(format!(
                        "{name} is locked: only {} = {} is fixed",
                        lock.combination.between("φ", "ψ"),
                        a(lock.value)
                    )),
                    None => lines.push(format!("{name} is not locked here")),
                }
            }
            let sequence = on_screen.construction.sequence();
            if let Some(near) = readout.near_lock(sequence) {
                lines.push(format!(
                    "Near the lock: θ is {} from {}; a small turn of R moves φ and ψ up to {:.0} times as far, only {} slowly",
                    a(near.distance),
                    a(near.lock),
                    near.gain,
                    near.steady.between("φ", "ψ")
                ));
            }
            // Every lock, with the φ, ψ on screen: each family's matrix checked, live.
            let (zyz, zyx) = (crate::math::Sequence::ZYZ, crate::math::Sequence::ZYX);
            let half = std::f64::consts::FRAC_PI_2;
            let off = |a: DMat3, b: DMat3| residual(max_abs_difference(&a, &b));
            lines.push(format!(
                "ZYZ θ = 0: Rz(φ) Rz(ψ) = Rz(φ + ψ) = Rz({}), off by {}; θ = 180°: Rz(φ) Ry(180°) Rz(ψ) = Rz(φ − ψ) Ry(180°) = Rz({}) Ry(180°), off by {}",
                a(crate::math::wrap_full_turn(p + q)),
                off(zyz.compose([p, 0.0, q]), rz(p + q)),
                a(crate::math::wrap_full_turn(p - q)),
                off(zyz.compose([p, std::f64::consts::PI, q]), rz(p - q) * ry(std::f64::consts::PI)),
            ));
            lines.push(format!(
                "ZYX θ = −90°: only φ + ψ = {} is fixed, off by {}; θ = +90°: only φ − ψ = {}, off by {}",
                a(crate::math::wrap_full_turn(p + q)),
                off(zyx.compose([p, -half, q]), zyx.compose([p + q, -half, 0.0])),
                a(crate::math::wrap_full_turn(p - q)),
                off(zyx.compose([p, half, q]), zyx.compose([p - q, half, 0.0])),
            ));
            let j = crate::math::lecture::angle_rate_matrix(sequence, on_screen.angles);
            let third = sequence.axes[2].letter();
            // The rates as d/dt: a combining dot over φ is lost in the panel's monospace font.
            lines.push(format!(
                "ω = J (dφ/dt, dθ/dt, dψ/dt)ᵀ, J's columns z, Rz(φ) y, Rz(φ) Ry(θ) {third}:"
            ));
            lines.push(format!("J = [{}]", matrix(&j)));
            lines.push(format!(
                "det J = {} = {}: {}",
                if third == 'z' {
                    "−sin θ"
                } else {
                    "−cos θ"
                },
                fixed(j.determinant(), 3),
                if j.determinant().abs() < 1e-9 {
                    "no rates turn the frame one way, and J⁻¹ does not exist"
                } else {
                    "J⁻¹ carries 1/det J, the gain near the lock"
                }
            ));
            if j.determinant().abs() >= 1e-9 {
                // The angles' rates for a wanted ω: (φ̇, θ̇, ψ̇)ᵀ = J⁻¹ ω.
                lines.push(format!(
                    "(dφ/dt, dθ/dt, dψ/dt)ᵀ = J⁻¹ ω, J⁻¹ = [{}]",
                    matrix(&j.inverse())
                ));
            }
            let own = sequence.decompose(&readout.rotation);
            if own.gimbal_lock.is_some() {
                lines.push(format!(
                    "Read back from R: ψ = 0 is chosen, so φ = {}; the φ, ψ on screen are just as right",
                    a(own.angles[0])
                ));
            }
            lines
        }
        "rodrigues" => {
            let aa = readout.axis_angle;
            if !aa.axis_defined {
                return vec!["θₖ = 0: X = I, and every axis k gives it".into()];
            }
            let k = aa.axis;
            let c = frame_with_third_column(k);
            // Another frame with the same third column: C turned about its own z.
            let c_other = c * rz(40f64.to_radians());
            let conjugate = |c: DMat3| c * rz(aa.angle) * c.transpose();
            vec![
                format!("θₖ = {} about k = {}", a(aa.angle), vector(k)),
                format!(
                    "cos θₖ I + sin θₖ [k]× + (1 − cos θₖ) k kᵀ − X: largest entry {}",
                    residual(max_abs_difference(
                        &rodrigues(k, aa.angle),
                        &readout.rotation
                    ))
                ),
                format!(
                    "C and C′ = C Rz(40°), both with third column k: C Rz(θₖ) Cᵀ − C′ Rz(θₖ) C′ᵀ: largest entry {}",
                    residual(max_abs_difference(&conjugate(c), &conjugate(c_other)))
                ),
            ]
        }
        "recovery" => recovery_lines(readout),
        _ => Vec::new(),
    }
}
