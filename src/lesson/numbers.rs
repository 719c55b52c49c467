//! The live numbers of a lesson step: the step's formula with the rotation in hand put in,
//! named in the lesson file by a key. Pure: lines of text from a `Readout`.

use crate::math::axis_angle::frame_with_third_column;
use crate::math::{Readout, rows_of};
use crate::shown::{AngleUnit, fixed};
use glam::DVec3;

/// The keys a step's `numbers` may name.
pub const KEYS: [&str; 7] = [
    "north-pole",
    "isotropy",
    "zyz",
    "zyx",
    "gimbal-lock",
    "euler-theorem",
    "recovery",
];

fn vector(v: DVec3) -> String {
    let [x, y, z] = v.to_array().map(|c| fixed(c, 3));
    format!("({x}, {y}, {z})")
}

fn matrix(m: &glam::DMat3) -> String {
    rows_of(m)
        .iter()
        .map(|r| r.map(|v| fixed(v, 3)).join(" "))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The lines for `key` (one of [`KEYS`]); an unknown key gives none (the lesson file is
/// checked when it is read).
pub fn live_numbers(key: &str, readout: &Readout, unit: AngleUnit) -> Vec<String> {
    let a = |radians: f64| unit.show(radians, 2);
    let [phi, theta, psi] = readout.zyz.angles;
    match key {
        "north-pole" => vec![
            format!("φ = {}, θ = {}", a(phi), a(theta)),
            format!(
                "Ry(θ) N = {}  (down the meridian)",
                vector(crate::math::lecture::meridian_point(theta))
            ),
            format!("Q = Rz(φ) Ry(θ) N = {}", vector(readout.north_pole_image)),
        ],
        "isotropy" => {
            let iso = &readout.isotropy;
            vec![
                format!("φ = {}, θ = {} from Q", a(iso.phi), a(iso.theta)),
                format!("T = [{}]", matrix(&iso.t)),
                format!(
                    "T = Rz(ψ) with ψ = {} (off by {:.1e})",
                    a(iso.psi),
                    iso.residual
                ),
            ]
        }
        "zyz" => vec![
            format!("φ = {}, θ = {}, ψ = {}", a(phi), a(theta), a(psi)),
            format!("R = [{}]", matrix(&readout.rotation)),
        ],
        "zyx" => {
            let [phi, theta, psi] = readout.zyx.angles;
            let r31 = readout.rotation.x_axis.z;
            vec![
                format!("φ = {}, θ = {}, ψ = {}", a(phi), a(theta), a(psi)),
                format!(
                    "R₃₁ = {} = −sin θ, so θ = {}",
                    fixed(r31, 3),
                    a((-r31).clamp(-1.0, 1.0).asin())
                ),
                if theta < 0.0 {
                    "θ < 0: the lecture's range [0°, 180°] does not reach this rotation".into()
                } else {
                    "θ ≥ 0: the lecture's range [0°, 180°] reaches this one".into()
                },
            ]
        }
        "gimbal-lock" => {
            let mut lines = vec![format!(
                "ZYZ: φ = {}, θ = {}, ψ = {}",
                a(phi),
                a(theta),
                a(psi)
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
            lines
        }
        "euler-theorem" => {
            let aa = readout.axis_angle;
            if !aa.axis_defined {
                return vec!["θₖ = 0: R = I, and every axis k works".into()];
            }
            let c = frame_with_third_column(aa.axis);
            vec![
                format!("θₖ = {} about k = {}", a(aa.angle), vector(aa.axis)),
                format!("C = [{}]", matrix(&c)),
                format!(
                    "C Rz(θₖ) Cᵀ = R to {:.1e}",
                    crate::math::max_abs_difference(
                        &(c * crate::math::rotation::rz(aa.angle) * c.transpose()),
                        &readout.rotation
                    )
                ),
            ]
        }
        "recovery" => {
            let rec = &readout.recovery;
            // Enough digits to see acos lose them near 0° and 180°.
            let deg = |r: f64| format!("{:.10}°", r.to_degrees());
            vec![
                format!(
                    "tr X = {}, cos θₖ = {}",
                    fixed(rec.trace, 6),
                    fixed(rec.cos_theta, 6)
                ),
                format!("acos: θₖ = {}", deg(rec.theta_acos)),
                format!(
                    "atan2: θₖ = {} (they differ by {:.1e}°)",
                    deg(rec.theta),
                    (rec.theta_acos - rec.theta).to_degrees().abs()
                ),
                format!("2 sin θₖ k = {}", vector(rec.k_sin_theta * 2.0)),
            ]
        }
        _ => Vec::new(),
    }
}
