//! The rotation as a person types it (a matrix, Euler angles of any convention, an axis and
//! angle, a quaternion), shared by the command line, scene files and the panel, and its
//! parsing into a validated rotation with one clear error naming what is wrong.

use super::{InputError, Origin, shown_text};
use crate::math::rotation::validate_rotation;
use crate::math::{AxisAngle, Sequence, from_rows};
use crate::scene::Construction;
pub use crate::shown::AngleUnit;
use glam::{DMat3, DQuat, DVec3, DVec4};
use serde::{Deserialize, Serialize};

/// Splits on commas and white space, ignoring empty pieces (so "1, 2  3" is three numbers).
fn tokens(text: &str) -> impl Iterator<Item = &str> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty())
}

fn parse_number(label: &str, token: &str) -> Result<f64, InputError> {
    let value: f64 = token.parse().map_err(|_| InputError::NotANumber {
        label: label.to_string(),
        token: shown_text(token),
    })?;
    if !value.is_finite() {
        return Err(InputError::NotFinite {
            label: label.to_string(),
            token: shown_text(token),
        });
    }
    Ok(value)
}

/// Exactly `N` finite numbers separated by commas or spaces; `names` says what they are.
pub fn parse_numbers<const N: usize>(
    label: &str,
    text: &str,
    names: &'static str,
) -> Result<[f64; N], InputError> {
    let values = tokens(text)
        .map(|t| parse_number(label, t))
        .collect::<Result<Vec<f64>, _>>()?;
    values.try_into().map_err(|v: Vec<f64>| InputError::Count {
        label: label.to_string(),
        expected: N,
        names,
        found: v.len(),
    })
}

/// A 3×3 matrix typed as "r11 r12 r13; r21 r22 r23; r31 r32 r33" (entries split by spaces or
/// commas; a trailing ';' is allowed). Not yet checked to be a rotation.
pub fn parse_matrix(label: &str, text: &str) -> Result<DMat3, InputError> {
    let text = text.trim().trim_end_matches(';');
    let rows: Vec<&str> = text.split(';').collect();
    if rows.len() != 3 {
        return Err(InputError::MatrixRows {
            label: label.to_string(),
            found: rows.len(),
        });
    }
    let mut out = [[0.0; 3]; 3];
    for (index, (row, slot)) in rows.iter().zip(out.iter_mut()).enumerate() {
        let values = tokens(row)
            .map(|t| parse_number(label, t))
            .collect::<Result<Vec<f64>, _>>()?;
        *slot = values
            .try_into()
            .map_err(|v: Vec<f64>| InputError::MatrixRow {
                label: label.to_string(),
                row: index + 1,
                found: v.len(),
            })?;
    }
    Ok(from_rows(out))
}

/// One way of giving a rotation, as typed. Angles are in the unit passed to `resolve`.
#[derive(Clone, Debug, PartialEq)]
pub enum RotationText {
    Matrix(String),
    Zyz(String),
    Zyx(String),
    Euler(String),
    AxisAngle(String),
    Quaternion(String),
}

/// Angles typed for the ZYZ or ZYX construction, kept as typed (in radians): at gimbal lock
/// they say more than the matrix does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TypedAngles {
    pub construction: Construction,
    pub angles: [f64; 3],
}

/// A rotation accepted from the user, and the warnings to show about it.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedRotation {
    pub matrix: DMat3,
    /// The angles, where `--zyz` or `--zyx` gave them.
    pub typed: Option<TypedAngles>,
    pub warnings: Vec<String>,
}

impl RotationText {
    /// The scene-file key that gives this form (the flag, without its dashes).
    pub fn key(&self) -> &'static str {
        match self {
            RotationText::Matrix(_) => "matrix",
            RotationText::Zyz(_) => "zyz",
            RotationText::Zyx(_) => "zyx",
            RotationText::Euler(_) => "euler",
            RotationText::AxisAngle(_) => "axis-angle",
            RotationText::Quaternion(_) => "quaternion",
        }
    }

    /// One rotation written as a single word, as `interpolate --from/--to` take it: as
    /// `--euler` writes it (`ZYZ:30,45,60`, lower case for extrinsic), or `matrix:…`,
    /// `axis-angle:…`, `quaternion:…`. `label` names it in errors.
    pub fn from_spec(label: &str, spec: &str) -> Result<RotationText, InputError> {
        let (kind, rest) = spec.split_once(':').ok_or_else(|| {
            InputError::invalid(
                label,
                format!(
                    "'{}' is not a rotation: write SEQ:A,B,C (e.g. ZYZ:30,45,60), matrix:…, axis-angle:… or quaternion:…",
                    shown_text(spec)
                ),
            )
        })?;
        let rest = rest.to_string();
        Ok(match kind.trim() {
            "matrix" => RotationText::Matrix(rest),
            "axis-angle" => RotationText::AxisAngle(rest),
            "quaternion" => RotationText::Quaternion(rest),
            _ => RotationText::Euler(spec.to_string()),
        })
    }

    /// Parses and validates; `label` names the input in errors (defaults to the flag).
    pub fn resolve(
        &self,
        unit: AngleUnit,
        label: Option<&str>,
    ) -> Result<ResolvedRotation, InputError> {
        let flag = Origin::CommandLine.name(self.key());
        let label = label.unwrap_or(&flag);
        let mut warnings = Vec::new();
        let mut typed = None;
        let angles = |text: &str, names| -> Result<[f64; 3], InputError> {
            Ok(parse_numbers::<3>(label, text, names)?.map(|a| unit.to_radians(a)))
        };
        let matrix = match self {
            RotationText::Matrix(text) => {
                let raw = parse_matrix(label, text)?;
                let valid = validate_rotation(&raw).map_err(|reason| InputError::Matrix {
                    label: label.to_string(),
                    reason,
                })?;
                warnings.extend(valid.warning());
                valid.rotation
            }
            RotationText::Zyz(text) | RotationText::Zyx(text) => {
                let (construction, sequence) = match self {
                    RotationText::Zyz(_) => (Construction::Zyz, Sequence::ZYZ),
                    _ => (Construction::Zyx, Sequence::ZYX),
                };
                let angles = angles(text, "PHI,THETA,PSI")?;
                typed = Some(TypedAngles {
                    construction,
                    angles,
                });
                sequence.compose(angles)
            }
            RotationText::Euler(text) => {
                let (name, rest) = text.split_once(':').ok_or_else(|| InputError::EulerForm {
                    label: label.to_string(),
                })?;
                let sequence: Sequence =
                    name.trim().parse().map_err(|reason| InputError::Sequence {
                        label: label.to_string(),
                        reason,
                    })?;
                let given = angles(rest, "A,B,C")?;
                // The lecture's two products, given by name, are drawn with the angles as
                // typed (a lock's φ and ψ kept), where the sliders can hold them.
                let construction = [
                    (Sequence::ZYZ, Construction::Zyz),
                    (Sequence::ZYX, Construction::Zyx),
                ]
                .into_iter()
                .find_map(|(s, c)| (s == sequence).then_some(c));
                if let Some(construction) = construction.filter(|_| on_the_sliders(sequence, given))
                {
                    typed = Some(TypedAngles {
                        construction,
                        angles: given,
                    });
                }
                sequence.compose(given)
            }
            RotationText::AxisAngle(text) => {
                let [kx, ky, kz, angle] = parse_numbers::<4>(label, text, "KX,KY,KZ,ANGLE")?;
                let axis_angle = AxisAngle::new(DVec3::new(kx, ky, kz), unit.to_radians(angle))
                    .ok_or_else(|| InputError::ZeroAxis {
                        label: label.to_string(),
                    })?;
                axis_angle.matrix()
            }
            RotationText::Quaternion(text) => {
                let [w, x, y, z] = parse_numbers::<4>(label, text, "W,X,Y,Z")?;
                // Scaled by its largest component first, so that neither 1e300 nor 1e-300
                // overflows or vanishes in the length.
                let q = DVec4::new(x, y, z, w);
                let largest = q.abs().max_element();
                if largest == 0.0 {
                    return Err(InputError::ZeroQuaternion {
                        label: label.to_string(),
                    });
                }
                let scaled = q / largest;
                let length = scaled.length() * largest;
                if (length - 1.0).abs() > 1e-9 {
                    warnings.push(format!(
                        "{label}: the quaternion has length {}; using it normalised",
                        six_digits(length)
                    ));
                }
                DMat3::from_quat(DQuat::from_vec4(scaled.normalize()))
            }
        };
        Ok(ResolvedRotation {
            matrix,
            typed,
            warnings,
        })
    }
}

/// Whether the sliders hold these angles as they are: φ and ψ in [0°, 360°], the middle
/// angle in the sequence's range.
pub fn on_the_sliders(sequence: Sequence, [first, middle, last]: [f64; 3]) -> bool {
    let (low, high) = sequence.middle_range();
    let turn = 0.0..=std::f64::consts::TAU;
    turn.contains(&first) && turn.contains(&last) && (low..=high).contains(&middle)
}

/// A rotation written as one SPEC (see [`RotationText::from_spec`]), resolved; `label`
/// (`--from`, `to`, …) names it in errors.
pub fn resolve_spec(label: &str, spec: &str, unit: AngleUnit) -> Result<DMat3, InputError> {
    Ok(resolve_spec_as_typed(label, spec, unit)?.matrix)
}

/// The same, keeping the angles where the SPEC is the lecture's ZYZ or ZYX.
pub fn resolve_spec_as_typed(
    label: &str,
    spec: &str,
    unit: AngleUnit,
) -> Result<ResolvedRotation, InputError> {
    RotationText::from_spec(label, spec)?.resolve(unit, Some(label))
}

/// A length in a warning: six decimals, or six significant digits in e-notation where it is
/// huge or tiny.
fn six_digits(value: f64) -> String {
    if (1e-4..1e9).contains(&value.abs()) {
        format!("{value:.6}")
    } else {
        format!("{value:.6e}")
    }
}

/// The rotation flags of the command line (also the rotation keys of a scene file). At most
/// one may be given.
#[serde_with::skip_serializing_none]
#[derive(Clone, Debug, Default, PartialEq, clap::Args, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub struct RotationArgs {
    /// A rotation matrix, rows split by ';', entries by spaces or commas
    #[arg(
        long,
        value_name = "\"r11 r12 r13; r21 r22 r23; r31 r32 r33\"",
        allow_hyphen_values = true
    )]
    pub matrix: Option<String>,
    /// ZYZ Euler angles: R = Rz(PHI) Ry(THETA) Rz(PSI)
    #[arg(long, value_name = "PHI,THETA,PSI", allow_hyphen_values = true)]
    pub zyz: Option<String>,
    /// ZYX Tait–Bryan angles: R = Rz(PHI) Ry(THETA) Rx(PSI)
    #[arg(long, value_name = "PHI,THETA,PSI", allow_hyphen_values = true)]
    pub zyx: Option<String>,
    /// Any of the 24 conventions, named as SciPy does: upper case intrinsic (ZXZ), lower case extrinsic (zxz)
    #[arg(long, value_name = "SEQ:A,B,C", allow_hyphen_values = true)]
    pub euler: Option<String>,
    /// A rotation by ANGLE about the axis (KX, KY, KZ), which need not be unit length
    #[arg(long, value_name = "KX,KY,KZ,ANGLE", allow_hyphen_values = true)]
    pub axis_angle: Option<String>,
    /// A unit quaternion, scalar first
    #[arg(long, value_name = "W,X,Y,Z", allow_hyphen_values = true)]
    pub quaternion: Option<String>,
}

impl RotationArgs {
    /// The one rotation given, `None` if none is, or an error (naming them as typed in
    /// `origin`) if several are.
    pub fn text(&self, origin: Origin) -> Result<Option<RotationText>, InputError> {
        let given: Vec<RotationText> = [
            self.matrix.clone().map(RotationText::Matrix),
            self.zyz.clone().map(RotationText::Zyz),
            self.zyx.clone().map(RotationText::Zyx),
            self.euler.clone().map(RotationText::Euler),
            self.axis_angle.clone().map(RotationText::AxisAngle),
            self.quaternion.clone().map(RotationText::Quaternion),
        ]
        .into_iter()
        .flatten()
        .collect();
        match given.as_slice() {
            [] => Ok(None),
            [one] => Ok(Some(one.clone())),
            [first, second, ..] => Err(InputError::TwoRotations {
                first: origin.name(first.key()),
                second: origin.name(second.key()),
            }),
        }
    }

    /// The rotation given, or the error that none or several were.
    pub fn resolve_required(&self, unit: AngleUnit) -> Result<ResolvedRotation, InputError> {
        self.text(Origin::CommandLine)?
            .ok_or(InputError::Missing)?
            .resolve(unit, None)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::max_abs_difference;
    use crate::math::rotation::{rx, rz};

    #[test]
    fn numbers_split_by_commas_or_spaces() {
        assert_eq!(
            parse_numbers::<3>("x", "1, 2  3", "A,B,C").unwrap(),
            [1.0, 2.0, 3.0]
        );
        assert_eq!(
            parse_numbers::<3>("x", "-1,-2e1,+3.5", "A,B,C").unwrap(),
            [-1.0, -20.0, 3.5]
        );
    }

    #[test]
    fn numbers_reject_bad_tokens_and_counts() {
        let e = parse_numbers::<3>("--zyz", "1,2", "PHI,THETA,PSI").unwrap_err();
        assert_eq!(
            e.to_string(),
            "--zyz: expected 3 numbers (PHI,THETA,PSI), found 2"
        );
        let e = parse_numbers::<3>("--zyz", "1,abc,3", "PHI,THETA,PSI").unwrap_err();
        assert_eq!(e.to_string(), "--zyz: 'abc' is not a number");
        for bad in ["nan", "inf", "-inf", "1e999"] {
            let e = parse_numbers::<1>("--zyz", bad, "A").unwrap_err();
            assert!(matches!(e, InputError::NotFinite { .. }), "{bad}");
        }
    }

    #[test]
    fn matrix_rows_split_by_semicolons() {
        let m = parse_matrix("--matrix", "1 0 0; 0 1 0; 0 0 1;").unwrap();
        assert_eq!(m, DMat3::IDENTITY);
        let m = parse_matrix("--matrix", "1,2,3;4,5,6;7,8,9").unwrap();
        assert_eq!(m.col(0), DVec3::new(1.0, 4.0, 7.0));
        assert!(matches!(
            parse_matrix("--matrix", "1 0 0; 0 1 0"),
            Err(InputError::MatrixRows { found: 2, .. })
        ));
        assert!(matches!(
            parse_matrix("--matrix", "1 0 0; 0 1; 0 0 1"),
            Err(InputError::MatrixRow {
                row: 2,
                found: 2,
                ..
            })
        ));
        assert!(matches!(
            parse_matrix("--matrix", ""),
            Err(InputError::MatrixRows { found: 1, .. })
        ));
    }

    #[test]
    fn each_form_resolves_to_its_rotation() {
        let deg = AngleUnit::Degrees;
        let lecture = Sequence::ZYZ.compose([30f64, 45.0, 60.0].map(f64::to_radians));
        let zyz = RotationText::Zyz("30,45,60".into())
            .resolve(deg, None)
            .unwrap();
        assert_eq!(zyz.matrix, lecture);
        let e = RotationText::Euler("ZYZ:30,45,60".into())
            .resolve(deg, None)
            .unwrap();
        assert_eq!(e.matrix, lecture);
        let aa = RotationText::AxisAngle("0,0,2,90".into())
            .resolve(deg, None)
            .unwrap();
        assert!(max_abs_difference(&aa.matrix, &rz(std::f64::consts::FRAC_PI_2)) < 1e-15);
        let q = RotationText::Quaternion("0,1,0,0".into())
            .resolve(deg, None)
            .unwrap();
        assert!(max_abs_difference(&q.matrix, &rx(std::f64::consts::PI)) < 1e-15);
        assert!(q.warnings.is_empty());
        let q = RotationText::Quaternion("2,0,0,0".into())
            .resolve(deg, None)
            .unwrap();
        assert_eq!(q.matrix, DMat3::IDENTITY);
        assert_eq!(q.warnings.len(), 1);
        let rad = RotationText::Zyx("0.5,0.25,1".into())
            .resolve(AngleUnit::Radians, None)
            .unwrap();
        assert_eq!(rad.matrix, Sequence::ZYX.compose([0.5, 0.25, 1.0]));
    }

    #[test]
    fn bad_forms_name_the_problem() {
        let deg = AngleUnit::Degrees;
        let err = |t: RotationText| t.resolve(deg, None).unwrap_err().to_string();
        assert_eq!(
            err(RotationText::Euler("ZQZ:1,2,3".into())),
            "--euler: unknown Euler sequence 'ZQZ': give three of x, y, z, all upper case (intrinsic, e.g. ZYZ) or all lower case (extrinsic, e.g. zyz)"
        );
        assert!(err(RotationText::Euler("30,45,60".into())).contains("SEQ:A,B,C"));
        assert!(err(RotationText::AxisAngle("0,0,0,30".into())).contains("axis is zero"));
        assert!(err(RotationText::Quaternion("0,0,0,0".into())).contains("quaternion is zero"));
        assert!(err(RotationText::Matrix("1 0 0; 0 1 0; 0 0 -1".into())).contains("reflection"));
        assert!(err(RotationText::Matrix("2 0 0; 0 1 0; 0 0 1".into())).contains("not a rotation"));
        let label = RotationText::Zyz("1".into())
            .resolve(deg, Some("φ, θ, ψ"))
            .unwrap_err();
        assert!(label.to_string().starts_with("φ, θ, ψ:"));
    }

    #[test]
    fn huge_and_tiny_axes_and_quaternions_are_accepted() {
        let deg = AngleUnit::Degrees;
        let half_turn_about_xy = crate::math::axis_angle::rodrigues(
            DVec3::new(1.0, 1.0, 0.0).normalize(),
            std::f64::consts::PI,
        );
        for text in [
            "1e300,1e300,0,0",
            "1e-300,1e-300,0,0",
            "1.7e308,1.7e308,0,0",
        ] {
            let q = RotationText::Quaternion(text.into())
                .resolve(deg, None)
                .unwrap();
            // w = x: a quarter turn about x.
            assert!(
                max_abs_difference(&q.matrix, &rx(std::f64::consts::FRAC_PI_2)) < 1e-15,
                "{text}"
            );
            assert_eq!(q.warnings.len(), 1, "{text}");
            assert!(q.warnings[0].len() < 90, "{}", q.warnings[0]);
        }
        for text in [
            "1e300,1e300,0,180",
            "1e-300,1e-300,0,180",
            "1.7e308,1.7e308,0,180",
        ] {
            let aa = RotationText::AxisAngle(text.into())
                .resolve(deg, None)
                .unwrap();
            assert!(
                max_abs_difference(&aa.matrix, &half_turn_about_xy) < 1e-15,
                "{text}"
            );
        }
        let zero = RotationText::AxisAngle("0,0,0,30".into()).resolve(deg, None);
        assert!(matches!(zero, Err(InputError::ZeroAxis { .. })));
        let e = RotationText::Zyz(format!("1,2,{}", "9".repeat(400)))
            .resolve(deg, None)
            .unwrap_err()
            .to_string();
        assert!(
            e.chars().count() < 90 && e.contains("400 characters"),
            "{e}"
        );
    }

    #[test]
    fn typed_zyz_and_zyx_angles_come_back_as_typed() {
        let r = RotationText::Zyx("30,90,60".into())
            .resolve(AngleUnit::Degrees, None)
            .unwrap();
        assert_eq!(
            r.typed,
            Some(TypedAngles {
                construction: Construction::Zyx,
                angles: [30f64, 90.0, 60.0].map(f64::to_radians)
            })
        );
        // The lecture's ZYZ as a SPEC (a lesson step's rotation, interpolate's --from) keeps
        // a lock's φ and ψ too; another sequence, or angles the sliders cannot hold, do not.
        let r = RotationText::Euler("ZYZ:30,0,60".into())
            .resolve(AngleUnit::Degrees, None)
            .unwrap();
        assert_eq!(
            r.typed,
            Some(TypedAngles {
                construction: Construction::Zyz,
                angles: [30f64, 0.0, 60.0].map(f64::to_radians)
            })
        );
        for other in [
            "ZXZ:30,0,60",
            "zyz:30,0,60",
            "ZYZ:30,200,60",
            "ZYX:30,120,0",
        ] {
            let r = RotationText::Euler(other.into())
                .resolve(AngleUnit::Degrees, None)
                .unwrap();
            assert_eq!(r.typed, None, "{other}");
        }
    }

    #[test]
    fn at_most_one_rotation_flag() {
        let args = RotationArgs {
            zyz: Some("1,2,3".into()),
            quaternion: Some("1,0,0,0".into()),
            ..Default::default()
        };
        assert_eq!(
            args.text(Origin::CommandLine).unwrap_err(),
            InputError::TwoRotations {
                first: "--zyz".into(),
                second: "--quaternion".into()
            }
        );
        assert_eq!(
            args.text(Origin::SceneFile).unwrap_err().to_string(),
            "zyz and quaternion both give a rotation: give only one"
        );
        assert_eq!(
            RotationArgs::default().text(Origin::CommandLine).unwrap(),
            None
        );
        assert_eq!(
            RotationArgs::default().resolve_required(AngleUnit::Degrees),
            Err(InputError::Missing)
        );
    }
}
