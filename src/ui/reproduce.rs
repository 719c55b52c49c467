//! The `eulerlab render …` command that draws what the window shows now (rotation, camera,
//! elements, background, size), for the notes; `eulerlab view` takes the same flags.

use crate::input::AngleUnit;
use crate::input::rotation::resolve_spec;
use crate::scene::camera::{DEFAULT_DISTANCE, DEFAULT_FOV_DEG};
use crate::scene::order::{ORDER_ELEMENTS, Order};
use crate::scene::{Background, Construction, ElementSet, Params, Projection};
use glam::DMat3;

/// A number with at most `decimals` decimals, trailing zeros dropped ("30", "12.5").
fn short(value: f64, decimals: usize) -> String {
    let text = crate::shown::fixed(value, decimals);
    if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    }
}

/// The rotation as a flag: the construction's angles in degrees where they build it, else
/// the matrix at full precision.
fn rotation_flag(params: &Params) -> Flag {
    let sequence = params.construction.sequence();
    let rebuilt = sequence.compose(params.angles);
    if crate::math::max_abs_difference(&rebuilt, &params.rotation) < 1e-12 {
        let flag = match params.construction {
            Construction::Zyz => "zyz",
            Construction::Zyx => "zyx",
        };
        let angles = params.angles.map(|a| short(a.to_degrees(), 9)).join(",");
        Flag::new(flag, angles)
    } else {
        Flag::quoted("matrix", matrix_text(&params.rotation))
    }
}

fn matrix_text(m: &DMat3) -> String {
    crate::math::rows_of(m)
        .iter()
        .map(|r| r.map(|v| format!("{v:?}")).join(" "))
        .collect::<Vec<_>>()
        .join("; ")
}

/// A word as the shell reads it back: as it is where it holds only plain characters, else in
/// single quotes.
fn shell_word(text: &str) -> String {
    let plain = |c: char| c.is_ascii_alphanumeric() || ":,.+-_=/".contains(c);
    if !text.is_empty() && text.chars().all(plain) {
        text.to_string()
    } else {
        format!("'{}'", text.replace('\'', "'\\''"))
    }
}

/// The comparison the view draws ("Order matters"), if any: `params.compose` while the
/// rotation is its BA, as the scene draws it.
fn compared(params: &Params) -> Option<Order> {
    params
        .compose
        .filter(|order| crate::math::max_abs_difference(&order.ba(), &params.rotation) <= 1e-9)
}

/// The whole command, with `-o figure.png`; flags at their defaults are left out. A
/// comparison drawn in the view is written `--compose A --then B` with A and B as matrix
/// SPECs; the panel writes them as typed ([`render_command_as_typed`]).
pub fn render_command(params: &Params, size: &str) -> String {
    command(params, size, None)
}

/// The panel's command: as [`render_command`], but a comparison drawn in the view is written
/// `--compose A --then B` with the "Order matters" section's SPECs as typed (`typed`, in the
/// editor's `unit`, with `--radians` where that is radians), where they still give the
/// comparison's A and B (else as matrix SPECs).
pub fn render_command_as_typed(
    params: &Params,
    size: &str,
    typed: (&str, &str),
    unit: AngleUnit,
) -> String {
    command(params, size, Some((typed, unit)))
}

/// One flag of the command: its name (without the dashes) and its value, as it is and as
/// the shell reads it back (`None`: a flag alone, as `--ortho`).
struct Flag {
    name: &'static str,
    value: Option<(String, String)>,
}

impl Flag {
    fn new(name: &'static str, raw: impl Into<String>) -> Flag {
        let raw = raw.into();
        let shell = shell_word(&raw);
        Flag {
            name,
            value: Some((raw, shell)),
        }
    }

    /// A value the shell reads back in double quotes (a matrix's spaces and semicolons).
    fn quoted(name: &'static str, raw: String) -> Flag {
        let shell = format!("\"{raw}\"");
        Flag {
            name,
            value: Some((raw, shell)),
        }
    }

    fn alone(name: &'static str) -> Flag {
        Flag { name, value: None }
    }
}

fn command(params: &Params, size: &str, typed: Option<((&str, &str), AngleUnit)>) -> String {
    let mut words = vec!["eulerlab render".to_string()];
    for flag in flags(params, typed) {
        match flag.value {
            Some((_, shell)) => words.push(format!("--{} {shell}", flag.name)),
            None => words.push(format!("--{}", flag.name)),
        }
    }
    words.push(format!("--size {size} -o figure.png"));
    words.join(" ")
}

/// The view's link for the web page: the query string (`zyz=30,45,60&view=25,20`, no `?`)
/// with the flags of [`render_command`] under the same names, values percent-encoded, a flag
/// alone written `=1`; the page reads it back into those flags (`crate::link`).
pub fn link_query(params: &Params) -> String {
    flags(params, None)
        .into_iter()
        .map(|flag| match flag.value {
            Some((raw, _)) => format!("{}={}", flag.name, crate::link::percent_encode(&raw)),
            None => format!("{}=1", flag.name),
        })
        .collect::<Vec<_>>()
        .join("&")
}

/// The flags that draw `params` again, at their defaults left out.
fn flags(params: &Params, typed: Option<((&str, &str), AngleUnit)>) -> Vec<Flag> {
    let order = compared(params);
    let mut flags = Vec::new();
    match order {
        None => flags.push(rotation_flag(params)),
        Some(order) => {
            let same = |name: &str, text: &str, m: &DMat3, unit: AngleUnit| {
                resolve_spec(name, text, unit)
                    .is_ok_and(|r| crate::math::max_abs_difference(&r, m) <= 1e-12)
            };
            match typed {
                Some(((a, b), unit))
                    if same("A", a, &order.a, unit) && same("B", b, &order.b, unit) =>
                {
                    if unit == AngleUnit::Radians {
                        flags.push(Flag::alone("radians"));
                    }
                    flags.push(Flag::new("compose", a));
                    flags.push(Flag::new("then", b));
                }
                _ => {
                    let spec = |m: &DMat3| format!("matrix:{}", matrix_text(m));
                    flags.push(Flag::quoted("compose", spec(&order.a)));
                    flags.push(Flag::quoted("then", spec(&order.b)));
                }
            }
        }
    }
    let camera = &params.camera;
    flags.push(Flag::new(
        "view",
        format!(
            "{},{}",
            short(camera.azimuth_deg, 4),
            short(camera.elevation_deg, 4)
        ),
    ));
    if (camera.distance - DEFAULT_DISTANCE).abs() > 1e-9 {
        flags.push(Flag::new("distance", short(camera.distance, 4)));
    }
    let (fov, ortho) = match camera.projection {
        Projection::Perspective { fov_deg } => (fov_deg, false),
        Projection::Orthographic { fov_deg } => (fov_deg, true),
    };
    if (fov - DEFAULT_FOV_DEG).abs() > 1e-9 {
        flags.push(Flag::new("fov", short(fov, 4)));
    }
    if ortho {
        flags.push(Flag::alone("ortho"));
    }
    // The comparison's figure shows its own elements unless told.
    let default_show = match order {
        Some(_) => ElementSet::parse_list(ORDER_ELEMENTS).expect("the order figure's elements"),
        None => ElementSet::standard(),
    };
    if params.show != default_show {
        flags.push(Flag::new("show", params.show.names()));
    }
    if params.show.contains(crate::scene::Element::Body) {
        flags.push(Flag::new("body", params.body.name()));
    }
    match params.background {
        Background::White => {}
        Background::Transparent => flags.push(Flag::new("background", "transparent")),
        Background::Dark => flags.push(Flag::new("background", "dark")),
    }
    if params.show.contains(crate::scene::Element::Interpolation)
        && params.interpolation_from != DMat3::IDENTITY
    {
        flags.push(Flag::quoted(
            "from",
            format!("matrix:{}", matrix_text(&params.interpolation_from)),
        ));
    }
    flags
}
