//! Property tests on the text parsers, with string strategies: for any text, in any form,
//! the parser never panics, and gives either a one-line error or a valid rotation; every
//! valid rotation round-trips (printed as each form writes it and parsed again, it is the
//! same rotation). The same checks as the fuzz targets (`eulerlab::probe`), over text shaped
//! like what people type rather than raw bytes.

use eulerlab::input::{AngleUnit, RotationText};
use eulerlab::math::{Sequence, max_abs_difference};
use eulerlab::probe::{check_convert_args, check_rotation_text, check_scene_file, typed_rotation};
use proptest::prelude::*;

/// A number as people type it, and as they mistype it.
fn number_text() -> impl Strategy<Value = String> {
    prop_oneof![
        24 => (-400.0..400.0f64).prop_map(|v| format!("{v}")),
        8 => (-1000i64..1000).prop_map(|v| v.to_string()),
        1 => (any::<f64>()).prop_map(|v| format!("{v:e}")),
        1 => Just("1e308".to_string()),
        1 => Just("1e-320".to_string()),
        1 => Just("-0".to_string()),
        1 => Just("nan".to_string()),
        1 => Just("inf".to_string()),
        1 => "[0-9eE.+-]{1,12}",
        1 => "\\PC{0,6}",
    ]
}

/// `n` numbers (or, now and then, a few more or fewer) joined by the separators people use,
/// sometimes badly.
fn numbers(n: usize) -> impl Strategy<Value = String> {
    let count = prop_oneof![8 => Just(n), 1 => 0..n + 3];
    (
        count.prop_flat_map(|n| prop::collection::vec(number_text(), n)),
        prop::sample::select(vec![",", ",", ",", ", ", " ", ",,", ";", "\t"]),
    )
        .prop_map(|(numbers, sep)| numbers.join(sep))
}

fn number_list() -> impl Strategy<Value = String> {
    prop_oneof![numbers(3), numbers(4)]
}

/// Matrix text: a true rotation written to a few decimals (which a repair may take), or
/// rows of anything split by ';' (sometimes the wrong number of them).
fn matrix_text() -> impl Strategy<Value = String> {
    let rotation = (
        -180.0..180.0f64,
        0.0..180.0f64,
        -180.0..180.0f64,
        2usize..17,
    )
        .prop_map(|(a, b, c, decimals)| {
            let m = Sequence::ZYZ.compose([a, b, c].map(f64::to_radians));
            eulerlab::math::rows_of(&m)
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|v| format!("{v:.decimals$}"))
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect::<Vec<_>>()
                .join("; ")
        });
    prop_oneof![
        rotation,
        prop::collection::vec(number_list(), 0..5).prop_map(|rows| rows.join("; ")),
    ]
}

/// `--euler` text: a sequence name (good or bad), a colon, numbers.
fn euler_text() -> impl Strategy<Value = String> {
    let name = prop_oneof![
        3 => (0..24usize).prop_map(|i| Sequence::all()[i].name()),
        1 => "[xyzXYZqQ]{0,4}",
    ];
    (name, prop::option::weighted(0.9, numbers(3))).prop_map(|(name, rest)| match rest {
        Some(rest) => format!("{name}:{rest}"),
        None => name,
    })
}

fn any_form() -> impl Strategy<Value = (u8, String)> {
    prop_oneof![
        (Just(0u8), matrix_text()),
        (1u8..3, numbers(3)),
        (Just(3u8), euler_text()),
        (4u8..6, numbers(4)),
        (any::<u8>(), "\\PC{0,40}"),
    ]
    .prop_flat_map(|(form, text)| (prop_oneof![Just(form), Just(form | 8)], Just(text)))
}

/// Scene-file text: keys of a figure with values of the right and the wrong kinds.
fn scene_text() -> impl Strategy<Value = String> {
    let key = prop::sample::select(vec![
        "zyz",
        "zyx",
        "euler",
        "matrix",
        "axis-angle",
        "quaternion",
        "size",
        "scale",
        "view",
        "distance",
        "fov",
        "ortho",
        "show",
        "hide",
        "msaa",
        "construction",
        "background",
        "format",
        "animate",
        "frames",
        "fps",
        "radians",
        "annotations",
        "name",
        "bogus",
    ]);
    let value = prop_oneof![
        number_list().prop_map(|v| format!("{v:?}")),
        (-1e9..1e9f64).prop_map(|v| format!("{v:?}")),
        any::<i64>().prop_map(|v| v.to_string()),
        any::<bool>().prop_map(|v| v.to_string()),
        Just("[\"sphere\", \"q\"]".to_string()),
        "\"[a-z0-9x,-]{0,12}\"",
    ];
    let table = prop::collection::vec((key, value), 0..6).prop_map(|pairs| {
        pairs
            .into_iter()
            .map(|(k, v)| format!("{k} = {v}\n"))
            .collect::<String>()
    });
    (table.clone(), prop::collection::vec(table, 0..4)).prop_map(|(defaults, figures)| {
        let mut text = defaults;
        for (i, figure) in figures.iter().enumerate() {
            text += &format!("\n[[figure]]\nname = \"f{i}\"\n{figure}");
        }
        text
    })
}

/// `convert`'s arguments: a rotation flag or two, sometimes `--json`, `--radians`,
/// `--sequence`.
fn convert_args() -> impl Strategy<Value = Vec<String>> {
    let flag = prop::sample::select(vec![
        "--zyz",
        "--zyx",
        "--euler",
        "--matrix",
        "--axis-angle",
        "--quaternion",
        "--sequence",
        "--json",
        "--radians",
    ]);
    prop::collection::vec(
        (
            flag,
            prop_oneof![number_list(), matrix_text(), euler_text()],
        ),
        1..4,
    )
    .prop_map(|pairs| {
        pairs
            .into_iter()
            .flat_map(|(flag, value)| match flag {
                "--json" | "--radians" => vec![flag.to_string()],
                _ => vec![flag.to_string(), value],
            })
            .collect()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn typed_rotations_are_rotations_or_one_line_errors((form, text) in any_form()) {
        check_rotation_text(form, &text);
    }

    #[test]
    fn scene_files_resolve_or_say_what_is_wrong(text in scene_text()) {
        check_scene_file(&text);
    }

    #[test]
    fn convert_reports_one_rotation_or_one_line(args in convert_args()) {
        check_convert_args(&args);
    }

    /// Angles printed as `--zyz`, `--zyx` and `--euler` write them read back as the same
    /// rotation.
    #[test]
    fn printed_angles_read_back(a in -720.0..720.0f64, b in -720.0..720.0f64, c in -720.0..720.0f64, s in 0..24usize) {
        let text = format!("{a:?},{b:?},{c:?}");
        let sequence = Sequence::all()[s];
        let expected = sequence.compose([a, b, c].map(f64::to_radians));
        let euler = RotationText::Euler(format!("{}:{text}", sequence.name()))
            .resolve(AngleUnit::Degrees, None)
            .unwrap();
        prop_assert_eq!(euler.matrix, expected);
        let zyz = RotationText::Zyz(text.clone()).resolve(AngleUnit::Degrees, None).unwrap();
        prop_assert_eq!(zyz.matrix, Sequence::ZYZ.compose([a, b, c].map(f64::to_radians)));
        let radians = format!("{:?},{:?},{:?}", a.to_radians(), b.to_radians(), c.to_radians());
        let zyx = RotationText::Zyx(radians).resolve(AngleUnit::Radians, None).unwrap();
        let zyx_deg = Sequence::ZYX.compose([a, b, c].map(f64::to_radians));
        prop_assert!(max_abs_difference(&zyx.matrix, &zyx_deg) < 1e-15);
    }

    /// An axis and angle, and a quaternion, printed and read back.
    #[test]
    fn printed_axes_and_quaternions_read_back(x in -1e3..1e3f64, y in -1e3..1e3f64, z in -1e3..1e3f64, w in -1e3..1e3f64, angle in -360.0..360.0f64) {
        prop_assume!(x.abs().max(y.abs()).max(z.abs()) > 1e-6);
        let axis_angle = RotationText::AxisAngle(format!("{x:?},{y:?},{z:?},{angle:?}"))
            .resolve(AngleUnit::Degrees, None)
            .unwrap();
        let k = glam::DVec3::new(x, y, z).normalize();
        let expected = eulerlab::math::axis_angle::rodrigues(k, angle.to_radians());
        prop_assert!(max_abs_difference(&axis_angle.matrix, &expected) < 1e-14);
        let q = RotationText::Quaternion(format!("{w:?},{x:?},{y:?},{z:?}"))
            .resolve(AngleUnit::Degrees, None)
            .unwrap();
        let expected = glam::DMat3::from_quat(glam::DQuat::from_xyzw(x, y, z, w).normalize());
        prop_assert!(max_abs_difference(&q.matrix, &expected) < 1e-14);
    }
}

/// The strategies reach both sides: many typed rotations are accepted, many refused (a
/// strategy that only made garbage would test only the error path).
#[test]
fn the_strategies_make_good_and_bad_input() {
    use proptest::strategy::ValueTree;
    let mut runner = proptest::test_runner::TestRunner::deterministic();
    let (mut accepted, mut refused) = (0, 0);
    for _ in 0..1000 {
        let (form, text) = any_form().new_tree(&mut runner).unwrap().current();
        let (typed, unit) = typed_rotation(form, &text);
        match typed.resolve(unit, None) {
            Ok(_) => accepted += 1,
            Err(_) => refused += 1,
        }
    }
    println!("{accepted} accepted, {refused} refused");
    assert!(
        accepted >= 150 && refused >= 150,
        "{accepted} accepted, {refused} refused"
    );
}
