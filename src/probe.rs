//! What every input path keeps, whatever bytes it is given, checked by panicking: the fuzz
//! targets (`fuzz/`) drive these, and `cargo test` replays what they found
//! (`tests/fuzz_regressions/`). No panic inside; an error is one short line; an accepted
//! rotation is a rotation, reported consistently, and reads back from its own printout.

use crate::cli::{Cli, Command, convert_output};
use crate::export::batch::resolve_all;
use crate::input::{AngleUnit, RotationText, SceneFile};
use crate::math::rotation::orthogonality_defect;
use crate::math::{Sequence, max_abs_difference, rows_of};
use clap::Parser;
use glam::DMat3;

/// The longest error line accepted (a message quotes what was typed only cut short).
const LONGEST_MESSAGE: usize = 400;

fn assert_one_line(what: &str, message: &str) {
    assert!(!message.trim().is_empty(), "{what}: an empty message");
    assert!(
        !message.contains('\n'),
        "{what}: more than one line: {message:?}"
    );
    let length = message.chars().count();
    assert!(
        length <= LONGEST_MESSAGE,
        "{what}: a message of {length} characters"
    );
}

fn assert_rotation(what: &str, m: &DMat3) {
    let entries = m.to_cols_array();
    assert!(entries.iter().all(|e| e.is_finite()), "{what}: {m:?}");
    assert!(
        orthogonality_defect(m) <= 1e-9 && m.determinant() > 0.0,
        "{what}: not a rotation: {m:?}"
    );
}

/// A matrix as `--matrix` takes it, every entry at full precision.
fn matrix_text(m: &DMat3) -> String {
    rows_of(m)
        .iter()
        .map(|row| format!("{:?} {:?} {:?}", row[0], row[1], row[2]))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The rotation form and angle unit a fuzz input's first byte picks (`form % 6`: matrix,
/// ZYZ, ZYX, `--euler`, axis-angle, quaternion; bit 3: radians), with `text` in it.
pub fn typed_rotation(form: u8, text: &str) -> (RotationText, AngleUnit) {
    let text = text.to_string();
    let typed = match form % 6 {
        0 => RotationText::Matrix(text),
        1 => RotationText::Zyz(text),
        2 => RotationText::Zyx(text),
        3 => RotationText::Euler(text),
        4 => RotationText::AxisAngle(text),
        _ => RotationText::Quaternion(text),
    };
    (typed, AngleUnit::from_radians_flag(form & 8 != 0))
}

/// One typed rotation in any form: accepted as a rotation that reads back unchanged from
/// its own matrix, or refused in one line.
pub fn check_rotation_text(form: u8, text: &str) {
    let (typed, unit) = typed_rotation(form, text);
    match typed.resolve(unit, None) {
        Ok(resolved) => {
            assert_rotation(&format!("{typed:?}"), &resolved.matrix);
            resolved
                .warnings
                .iter()
                .for_each(|w| assert_one_line("a warning", w));
            let again = RotationText::Matrix(matrix_text(&resolved.matrix))
                .resolve(unit, None)
                .unwrap_or_else(|e| panic!("{typed:?} printed back: {e}"));
            assert_eq!(again.matrix, resolved.matrix, "{typed:?} printed back");
        }
        Err(e) => assert_one_line(&format!("{typed:?}"), &e.to_string()),
    }
}

/// A scene file: parsed and every figure resolved, or each problem said in one line.
pub fn check_scene_file(text: &str) {
    match SceneFile::parse("fuzz.toml", text) {
        Ok(file) => {
            for (entry, resolved) in file.figures.iter().zip(resolve_all(&file)) {
                assert_one_line("a figure's name", &entry.name);
                match resolved {
                    Ok((_, spec)) => {
                        assert_rotation(&entry.name, &spec.params.rotation);
                        assert!(spec.width >= 1 && spec.height >= 1);
                    }
                    Err(e) => assert_one_line(&entry.name, &e.to_string()),
                }
            }
        }
        Err(e) => assert_one_line("the file", &e.to_string()),
    }
}

/// `eulerlab convert ARGS…` from parsing to the printed report: a report whose every
/// representation is the same rotation, or one line saying what is wrong.
pub fn check_convert_args(args: &[String]) {
    let line = ["eulerlab".to_string(), "convert".to_string()]
        .into_iter()
        .chain(args.iter().cloned());
    let Ok(cli) = Cli::try_parse_from(line) else {
        return; // clap's own usage errors (the binary puts them on one line).
    };
    let Some(Command::Convert(args)) = cli.command else {
        panic!("'convert' parsed as another command");
    };
    match convert_output(&args) {
        Ok(output) => {
            let report = &output.report;
            let r = crate::math::from_rows(report.matrix);
            assert_rotation("convert's matrix", &r);
            let unit = AngleUnit::from_radians_flag(args.radians);
            let z = &report.zyz;
            let zyz = Sequence::ZYZ.compose([z.phi, z.theta, z.psi].map(|a| unit.to_radians(a)));
            assert!(max_abs_difference(&zyz, &r) < 1e-9, "ZYZ: {report:?}");
            let x = &report.zyx;
            let zyx = Sequence::ZYX.compose([x.phi, x.theta, x.psi].map(|a| unit.to_radians(a)));
            assert!(max_abs_difference(&zyx, &r) < 1e-9, "ZYX: {report:?}");
            let q = report.quaternion.clone();
            let from_q = DMat3::from_quat(glam::DQuat::from_xyzw(q.x, q.y, q.z, q.w));
            assert!(
                max_abs_difference(&from_q, &r) < 1e-9,
                "quaternion: {report:?}"
            );
            assert!(!output.stdout.is_empty());
            if args.json {
                serde_json::from_str::<serde_json::Value>(&output.stdout)
                    .unwrap_or_else(|e| panic!("--json printed no JSON ({e}): {}", output.stdout));
            }
            output
                .warnings
                .iter()
                .for_each(|w| assert_one_line("a warning", w));
        }
        Err(e) => assert_one_line("convert", &e.to_string()),
    }
}

/// The fuzz targets' bytes, read as each check reads them.
pub mod bytes {
    /// The first byte picks the form and the unit; the rest is the text.
    pub fn rotation_text(data: &[u8]) {
        if let Some((&form, text)) = data.split_first() {
            super::check_rotation_text(form, &String::from_utf8_lossy(text));
        }
    }

    pub fn scene_file(data: &[u8]) {
        super::check_scene_file(&String::from_utf8_lossy(data));
    }

    /// Arguments separated by NUL bytes or line breaks, at most 12.
    pub fn convert_args(data: &[u8]) {
        let text = String::from_utf8_lossy(data);
        let args: Vec<String> = text
            .split(['\0', '\n'])
            .take(12)
            .map(str::to_string)
            .collect();
        super::check_convert_args(&args);
    }
}
