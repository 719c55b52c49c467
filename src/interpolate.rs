//! `eulerlab interpolate`: the orientations from one rotation to another by one method, each
//! as a matrix, ZYZ and ZYX angles and a quaternion, as text or as one JSON object.

use crate::input::rotation::resolve_spec_as_typed;
use crate::input::{AngleUnit, InputError};
use crate::math::quaternion::quaternion_from_matrix;
use crate::math::{Interpolation, Method, Sequence, rows_of};
use crate::shown::fixed;
use glam::DMat3;
use serde::Serialize;
use std::fmt::Write as _;

/// The most steps one call prints.
pub const MOST_STEPS: usize = 100_000;

/// One orientation along the path.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Step {
    pub t: f64,
    pub matrix: [[f64; 3]; 3],
    /// φ, θ, ψ of `Rz(φ) Ry(θ) Rz(ψ)`.
    pub zyz: [f64; 3],
    /// φ, θ, ψ of `Rz(φ) Ry(θ) Rx(ψ)`.
    pub zyx: [f64; 3],
    /// (w, x, y, z), `w ≥ 0`.
    pub quaternion: [f64; 4],
}

/// Everything `interpolate` prints, angles in the user's unit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InterpolateReport {
    pub units: &'static str,
    pub method: &'static str,
    /// The angle of `Aᵀ B`: how far apart the ends are, the least any path turns.
    pub angle_between_ends: f64,
    /// How far this method's path turns in all.
    pub total_angle: f64,
    pub steps: Vec<Step>,
}

/// The number of steps, both ends included: at least 2.
pub fn check_steps(steps: usize) -> Result<usize, InputError> {
    if (2..=MOST_STEPS).contains(&steps) {
        Ok(steps)
    } else {
        Err(InputError::invalid(
            "--steps",
            format!("{steps} is out of range: give 2 to {MOST_STEPS} (both ends are included)"),
        ))
    }
}

impl InterpolateReport {
    pub fn new(path: &Interpolation, steps: usize, unit: AngleUnit) -> InterpolateReport {
        let angle = |a: f64| unit.from_radians(a);
        // The method's own sequence shows the angles the path moves (at a lock, those typed);
        // the other is read back from R.
        let angles = |sequence: Sequence, t: f64, r: &DMat3| {
            let [p, m, s] = if path.method.sequence() == Some(sequence) {
                path.euler_angles_at(t)
            } else {
                sequence.decompose(r).angles
            };
            let full = crate::math::wrap_full_turn;
            [full(p), m, full(s)].map(angle)
        };
        let step = |(t, r): (f64, DMat3)| {
            let q = quaternion_from_matrix(&r);
            Step {
                t,
                matrix: rows_of(&r),
                zyz: angles(Sequence::ZYZ, t, &r),
                zyx: angles(Sequence::ZYX, t, &r),
                quaternion: [q.w, q.x, q.y, q.z],
            }
        };
        InterpolateReport {
            units: unit.name(),
            method: path.method.name(),
            angle_between_ends: angle(crate::math::interpolation::angle_between(
                &path.from, &path.to,
            )),
            total_angle: angle(path.total_angle()),
            steps: path.samples(steps).into_iter().map(step).collect(),
        }
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("a report of plain numbers serialises")
    }

    /// The readable form: a heading with the two angles, then each step.
    pub fn to_text(&self, unit: AngleUnit) -> String {
        let a = |v: f64| unit.show(unit.to_radians(v), 6);
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{} from A to B in {} steps: the path turns {} in all; A and B are {} apart (the angle of Aᵀ B)",
            self.method,
            self.steps.len(),
            a(self.total_angle),
            a(self.angle_between_ends)
        );
        for (i, s) in self.steps.iter().enumerate() {
            let _ = writeln!(
                out,
                "step {} of {}, t = {}",
                i + 1,
                self.steps.len(),
                fixed(s.t, 6)
            );
            for row in s.matrix {
                let _ = writeln!(
                    out,
                    "  [{}]",
                    row.map(|v| format!("{:>10}", fixed(v, 6))).join(" ")
                );
            }
            let angles = |v: [f64; 3]| format!("φ = {}  θ = {}  ψ = {}", a(v[0]), a(v[1]), a(v[2]));
            let _ = writeln!(out, "  ZYZ: {}", angles(s.zyz));
            let _ = writeln!(out, "  ZYX: {}", angles(s.zyx));
            let _ = writeln!(
                out,
                "  quaternion (w, x, y, z) = ({})",
                s.quaternion.map(|v| fixed(v, 6)).join(", ")
            );
        }
        out
    }
}

/// The whole command without its printing: both ends resolved, the path sampled, formatted.
pub fn interpolate_output(
    from: &str,
    to: &str,
    steps: usize,
    method: Method,
    unit: AngleUnit,
    json: bool,
) -> Result<String, InputError> {
    let a = resolve_spec_as_typed("--from", from, unit)?;
    let b = resolve_spec_as_typed("--to", to, unit)?;
    let steps = check_steps(steps)?;
    // An Euler method starts and ends on the angles typed in its own sequence (at a lock,
    // the φ and ψ written, not the ψ = 0 member R fixes).
    let typed = |r: &crate::input::rotation::ResolvedRotation| {
        r.typed
            .filter(|t| Some(t.construction.sequence()) == method.sequence())
            .map(|t| t.angles)
    };
    let path = Interpolation::with_angles(a.matrix, b.matrix, method, [typed(&a), typed(&b)]);
    let report = InterpolateReport::new(&path, steps, unit);
    Ok(if json {
        report.to_json() + "\n"
    } else {
        report.to_text(unit)
    })
}
