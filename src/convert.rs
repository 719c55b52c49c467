//! `eulerlab convert`: one rotation in every representation the lecture uses, as a readable
//! summary or as one JSON object.

use crate::math::euler::{Combination, EulerAngles};
use crate::math::{Readout, Sequence, rows_of};
use crate::shown::AngleUnit;
use serde::Serialize;
use std::fmt::Write as _;

/// The fixed combination at gimbal lock, for the JSON and the summary.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LockReport {
    /// "a + c" or "a - c" in the convention's own names ("phi + psi" for ZYZ and ZYX).
    pub fixed: String,
    pub value: f64,
    #[serde(skip)]
    pub combination: Combination,
}

/// Near (not at) gimbal lock: how far, and how much faster the outer angles move than R.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct NearLockReport {
    /// The lock angle it is near, in the user's unit.
    pub lock: f64,
    /// How far θ is from it, in the user's unit.
    pub distance: f64,
    /// 1 / sin(distance): how many times as far as R a small turn can move φ and ψ.
    pub gain: f64,
    /// The combination that stays well defined ("phi + psi" or "phi - psi").
    pub steady: String,
    #[serde(skip)]
    pub combination: Combination,
}

/// φ, θ, ψ of the lecture's two conventions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LectureAngles {
    pub phi: f64,
    pub theta: f64,
    pub psi: f64,
    pub gimbal_lock: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub family: Option<LockReport>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub near_gimbal_lock: Option<NearLockReport>,
}

/// a, b, c of any convention.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SequenceAngles {
    pub a: f64,
    pub b: f64,
    pub c: f64,
    pub gimbal_lock: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub family: Option<LockReport>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AxisAngleReport {
    /// The axis; null at θₖ = 0, where every axis is right.
    pub axis: Option<[f64; 3]>,
    pub angle: f64,
    pub axis_defined: bool,
    /// θ = 180°: k and −k are both right (the sign shown is the convention).
    pub sign_arbitrary: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct QuaternionReport {
    pub w: f64,
    pub x: f64,
    pub y: f64,
    pub z: f64,
}

/// A number for the readable summary: six decimals, and no "-0.000000".
fn fixed(value: f64) -> String {
    crate::shown::fixed(value, 6)
}

/// Everything `convert` prints, in the user's angle unit.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ConvertReport {
    pub units: &'static str,
    pub matrix: [[f64; 3]; 3],
    pub zyz: LectureAngles,
    pub zyx: LectureAngles,
    pub axis_angle: AxisAngleReport,
    pub quaternion: QuaternionReport,
    pub north_pole_image: [f64; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    pub euler: Option<EulerTable>,
}

/// The conventions asked for with `--sequence`, in the order asked, as a JSON object keyed
/// by the sequence's name.
#[derive(Clone, Debug, PartialEq)]
pub struct EulerTable(pub Vec<(String, SequenceAngles)>);

impl Serialize for EulerTable {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, angles) in &self.0 {
            map.serialize_entry(name, angles)?;
        }
        map.end()
    }
}

fn lock_report(e: &EulerAngles, first: &str, last: &str, unit: AngleUnit) -> Option<LockReport> {
    e.gimbal_lock.map(|lock| LockReport {
        fixed: format!("{first} {} {last}", lock.combination.ascii_sign()),
        value: unit.from_radians(lock.value),
        combination: lock.combination,
    })
}

fn lecture_angles(readout: &Readout, sequence: Sequence, unit: AngleUnit) -> LectureAngles {
    let e = readout.angles_in(sequence);
    let [phi, theta, psi] = e.angles.map(|a| unit.from_radians(a));
    LectureAngles {
        phi,
        theta,
        psi,
        gimbal_lock: e.gimbal_lock.is_some(),
        family: lock_report(&e, "phi", "psi", unit),
        near_gimbal_lock: readout.near_lock(sequence).map(|near| NearLockReport {
            lock: unit.from_radians(near.lock),
            distance: unit.from_radians(near.distance),
            gain: near.gain,
            steady: format!("phi {} psi", near.steady.ascii_sign()),
            combination: near.steady,
        }),
    }
}

fn sequence_angles(e: &EulerAngles, unit: AngleUnit) -> SequenceAngles {
    let [a, b, c] = e.angles.map(|a| unit.from_radians(a));
    SequenceAngles {
        a,
        b,
        c,
        gimbal_lock: e.gimbal_lock.is_some(),
        family: lock_report(e, "a", "c", unit),
    }
}

impl ConvertReport {
    pub fn new(readout: &Readout, unit: AngleUnit, sequences: &[Sequence]) -> ConvertReport {
        let axis_angle = &readout.axis_angle;
        let q = readout.quaternion;
        let euler = (!sequences.is_empty()).then(|| {
            EulerTable(
                sequences
                    .iter()
                    .map(|s| (s.name(), sequence_angles(&readout.angles_in(*s), unit)))
                    .collect(),
            )
        });
        ConvertReport {
            units: unit.name(),
            matrix: rows_of(&readout.rotation),
            zyz: lecture_angles(readout, Sequence::ZYZ, unit),
            zyx: lecture_angles(readout, Sequence::ZYX, unit),
            axis_angle: AxisAngleReport {
                axis: axis_angle.axis_defined.then(|| axis_angle.axis.to_array()),
                angle: unit.from_radians(axis_angle.angle),
                axis_defined: axis_angle.axis_defined,
                sign_arbitrary: axis_angle.sign_arbitrary,
            },
            quaternion: QuaternionReport {
                w: q.w,
                x: q.x,
                y: q.y,
                z: q.z,
            },
            north_pole_image: readout.north_pole_image.to_array(),
            euler,
        }
    }

    /// The one JSON object, numbers at full precision.
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain numbers serialise")
    }

    /// The readable summary.
    pub fn to_text(&self) -> String {
        let u = if self.units == "degrees" {
            "°"
        } else {
            " rad"
        };
        let mut out = String::new();
        let _ = writeln!(out, "Rotation matrix R = [n o a]:");
        for row in &self.matrix {
            let _ = writeln!(
                out,
                "  [{:>10} {:>10} {:>10}]",
                fixed(row[0]),
                fixed(row[1]),
                fixed(row[2])
            );
        }
        let lecture = [
            ("ZYZ Euler     R = Rz(φ) Ry(θ) Rz(ψ)", &self.zyz),
            ("ZYX Tait–Bryan R = Rz(φ) Ry(θ) Rx(ψ)", &self.zyx),
        ];
        for (title, a) in lecture {
            let _ = writeln!(
                out,
                "{title}:  φ = {}{u}  θ = {}{u}  ψ = {}{u}",
                fixed(a.phi),
                fixed(a.theta),
                fixed(a.psi)
            );
            if let Some(f) = &a.family {
                let _ = writeln!(
                    out,
                    "  gimbal lock: only {} = {}{u} is fixed; ψ = 0 was chosen",
                    f.combination.between("φ", "ψ"),
                    fixed(f.value)
                );
            }
            if let Some(near) = &a.near_gimbal_lock {
                let _ = writeln!(
                    out,
                    "  near gimbal lock: θ is {}{u} from {}{u}; a small turn of R can move φ and ψ {:.1} times as far (only {} moves slowly)",
                    fixed(near.distance),
                    if u == "°" {
                        crate::shown::shown_number(near.lock)
                    } else {
                        fixed(near.lock)
                    },
                    near.gain,
                    near.combination.between("φ", "ψ")
                );
            }
        }
        if let Some(k) = self.axis_angle.axis {
            let _ = writeln!(
                out,
                "Euler's theorem: θₖ = {}{u} about k = ({}, {}, {})",
                fixed(self.axis_angle.angle),
                fixed(k[0]),
                fixed(k[1]),
                fixed(k[2])
            );
        } else {
            let _ = writeln!(
                out,
                "Euler's theorem: θₖ = 0, the identity: every axis k works"
            );
        }
        let q = &self.quaternion;
        let _ = writeln!(
            out,
            "Quaternion (w, x, y, z) = ({}, {}, {}, {})",
            fixed(q.w),
            fixed(q.x),
            fixed(q.y),
            fixed(q.z)
        );
        let p = self.north_pole_image;
        let _ = writeln!(
            out,
            "Q = R (0,0,1)ᵀ = ({}, {}, {})",
            fixed(p[0]),
            fixed(p[1]),
            fixed(p[2])
        );
        for (name, a) in self.euler.iter().flat_map(|table| &table.0) {
            let _ = writeln!(
                out,
                "{name}:  a = {}{u}  b = {}{u}  c = {}{u}",
                fixed(a.a),
                fixed(a.b),
                fixed(a.c)
            );
            if let Some(f) = &a.family {
                let _ = writeln!(
                    out,
                    "  gimbal lock: only {} = {}{u} is fixed; c = 0 was chosen",
                    f.combination.between("a", "c"),
                    fixed(f.value)
                );
            }
        }
        out
    }

    /// The warnings about the rotation itself (gimbal lock, an arbitrary axis sign), for stderr.
    pub fn notes(&self) -> Vec<String> {
        let mut notes = Vec::new();
        if self.axis_angle.sign_arbitrary {
            notes.push("θₖ = 180°: k and −k give the same rotation; the sign shown is the convention (first non-zero component positive)".to_string());
        }
        notes
    }
}
