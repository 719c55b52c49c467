//! The `eulerlab render …` command that draws what the window shows now (rotation, camera,
//! elements, background, size), for the notes; `eulerlab view` takes the same flags.

use crate::scene::camera::{DEFAULT_DISTANCE, DEFAULT_FOV_DEG};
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
fn rotation_flag(params: &Params) -> String {
    let sequence = params.construction.sequence();
    let rebuilt = sequence.compose(params.angles);
    if crate::math::max_abs_difference(&rebuilt, &params.rotation) < 1e-12 {
        let flag = match params.construction {
            Construction::Zyz => "--zyz",
            Construction::Zyx => "--zyx",
        };
        let angles = params.angles.map(|a| short(a.to_degrees(), 9)).join(",");
        format!("{flag} {angles}")
    } else {
        format!("--matrix \"{}\"", matrix_text(&params.rotation))
    }
}

fn matrix_text(m: &DMat3) -> String {
    crate::math::rows_of(m)
        .iter()
        .map(|r| r.map(|v| format!("{v:?}")).join(" "))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The whole command, with `-o figure.png`; flags at their defaults are left out.
pub fn render_command(params: &Params, size: &str) -> String {
    let mut words = vec!["eulerlab render".to_string(), rotation_flag(params)];
    let camera = &params.camera;
    words.push(format!(
        "--view {},{}",
        short(camera.azimuth_deg, 4),
        short(camera.elevation_deg, 4)
    ));
    if (camera.distance - DEFAULT_DISTANCE).abs() > 1e-9 {
        words.push(format!("--distance {}", short(camera.distance, 4)));
    }
    let (fov, ortho) = match camera.projection {
        Projection::Perspective { fov_deg } => (fov_deg, false),
        Projection::Orthographic { fov_deg } => (fov_deg, true),
    };
    if (fov - DEFAULT_FOV_DEG).abs() > 1e-9 {
        words.push(format!("--fov {}", short(fov, 4)));
    }
    if ortho {
        words.push("--ortho".into());
    }
    if params.show != ElementSet::standard() {
        let names = params.show.names();
        words.push(format!(
            "--show {}",
            if names.is_empty() {
                "\"\"".into()
            } else {
                names
            }
        ));
    }
    if params.show.contains(crate::scene::Element::Body) {
        words.push(format!("--body {}", params.body.name()));
    }
    match params.background {
        Background::White => {}
        Background::Transparent => words.push("--background transparent".into()),
        Background::Dark => words.push("--background dark".into()),
    }
    if params.show.contains(crate::scene::Element::Interpolation)
        && params.interpolation_from != DMat3::IDENTITY
    {
        words.push(format!(
            "--from \"matrix:{}\"",
            matrix_text(&params.interpolation_from)
        ));
    }
    words.push(format!("--size {size} -o figure.png"));
    words.join(" ")
}
