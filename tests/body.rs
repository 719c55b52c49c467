//! The `body` element (`--body aircraft|gripper`): a solid carried by the rotated frame, its
//! vertices R times the model's, its nose (tip) on n (a), drawn at its named point in the
//! PNG (GL and Vulkan), the SVG (rsvg-convert) and the PDF (pdftoppm); a bad model is one
//! line of error.

mod common;
use common::{assert_bad_input, eulerlab, outside_tool, run_tool, stderr};
use eulerlab::scene::{BodyModel, Element, Params, body, build_scene, palette::Theme};
use glam::DVec3;
use std::path::Path;

fn shown(model: BodyModel, zyx_deg: [f64; 3]) -> Params {
    let mut params = Params::from_angles(
        eulerlab::scene::Construction::Zyx,
        zyx_deg.map(f64::to_radians),
    );
    params.body = model;
    params.show.set(Element::Body, true);
    params
}

#[test]
fn the_body_is_r_times_the_model() {
    for model in BodyModel::ALL.iter().copied() {
        let params = shown(model, [30.0, 20.0, 10.0]);
        let scene = build_scene(&params, 4.0 / 3.0);
        let theme = Theme::light(false);
        let bare = body::model(model, &theme);
        assert!(!bare.is_empty() && scene.facets.len() == bare.len());
        let r = params.rotation;
        for (carried, own) in scene.facets.iter().zip(&bare) {
            for (p, q) in carried.points.iter().zip(own.points) {
                assert!((*p - r * q).length() < 1e-12, "{model}: {p} vs R {q}");
            }
            assert!((carried.normal - r * own.normal).length() < 1e-12);
        }
        // It stays inside the sphere, clear of Q and the path on it.
        let reach = scene
            .facets
            .iter()
            .flat_map(|f| f.points)
            .map(DVec3::length)
            .fold(0.0, f64::max);
        assert!(reach < 0.8, "{model} reaches {reach}");
    }
}

#[test]
fn the_nose_lies_on_n_and_the_tip_on_a() {
    for (model, name, column) in [
        (BodyModel::Aircraft, "nose", 0),
        (BodyModel::Gripper, "tip", 2),
    ] {
        let params = shown(model, [30.0, 20.0, 10.0]);
        let scene = build_scene(&params, 4.0 / 3.0);
        let point = scene
            .named_points
            .iter()
            .find(|p| p.name == name)
            .unwrap_or_else(|| panic!("{name} is named"))
            .world;
        let axis = params.rotation.col(column);
        assert!(point.length() > 0.3, "{name} at {point}");
        assert!(
            point.normalize().dot(axis) > 1.0 - 1e-12,
            "{name} {point} is off {axis}"
        );
        // And it is drawn in every animation frame.
        for kind in eulerlab::scene::AnimationKind::ALL {
            let mut moving = params;
            moving.animation = Some(eulerlab::scene::AnimationFrame { kind, t: 0.5 });
            assert!(
                !build_scene(&moving, 4.0 / 3.0).facets.is_empty(),
                "{model} in {kind:?}"
            );
        }
    }
    // Without it, nothing.
    let scene = build_scene(&Params::default(), 1.0);
    assert!(scene.facets.is_empty());
    assert!(!scene.named_points.iter().any(|p| p.name == "nose"));
}

/// The figure's nose pixel from `--annotations`, and a render with and one without the
/// body (only the sphere besides) in `format`.
fn nose_pixels(dir: &Path, format: &str, envs: &[(&str, &str)]) -> Option<([u32; 2], [String; 2])> {
    let mut outputs = [String::new(), String::new()];
    let mut pixel = [0, 0];
    for (i, body) in [&["--body", "aircraft"][..], &[]].iter().enumerate() {
        let out = dir.join(format!("{i}.{format}"));
        let json = dir.join(format!("{i}.json"));
        let run = std::process::Command::new(env!("CARGO_BIN_EXE_eulerlab"))
            .args(["render", "--zyx", "30,20,10", "--show", "sphere"])
            .args(*body)
            .arg("-o")
            .arg(&out)
            .arg("--annotations")
            .arg(&json)
            .envs(envs.iter().copied())
            .output()
            .unwrap();
        if !run.status.success() {
            println!("skipped {envs:?}: {}", stderr(&run));
            return None;
        }
        if i == 0 {
            let notes: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
            let at = &notes["points"]["nose"]["pixel"];
            pixel = [0, 1].map(|k| at[k].as_f64().unwrap().round() as u32);
        }
        outputs[i] = out.to_string_lossy().into_owned();
    }
    Some((pixel, outputs))
}

/// The pixel's RGB over white.
fn rgb(path: &Path, [x, y]: [u32; 2]) -> [f64; 3] {
    let image = image::open(path).unwrap().to_rgba8();
    let [r, g, b, a] = image.get_pixel(x, y).0.map(f64::from);
    [r, g, b].map(|c| c * a / 255.0 + 255.0 * (1.0 - a / 255.0))
}

/// The body's colour at the nose is not what lies behind it (the sphere over white).
fn assert_body_at(with: &Path, without: &Path, pixel: [u32; 2], what: &str) {
    let (a, b) = (rgb(with, pixel), rgb(without, pixel));
    let d = a
        .iter()
        .zip(b)
        .map(|(p, q)| (p - q).powi(2))
        .sum::<f64>()
        .sqrt();
    println!("{what}: nose {pixel:?} {a:?} against {b:?}: {d:.0}");
    assert!(
        d > 40.0,
        "{what}: the nose pixel {a:?} is the backdrop's {b:?}"
    );
    // The nose is tinted with n's red: red over blue.
    assert!(a[0] > a[2] + 10.0, "{what}: {a:?} is not the nose's colour");
}

#[test]
fn the_png_shows_the_body_at_its_nose_on_gl_and_vulkan() {
    for backend in ["gl", "vulkan"] {
        let dir = tempfile::tempdir().unwrap();
        let Some((pixel, [with, without])) =
            nose_pixels(dir.path(), "png", &[("WGPU_BACKEND", backend)])
        else {
            continue;
        };
        assert_body_at(Path::new(&with), Path::new(&without), pixel, backend);
    }
}

#[test]
fn the_svg_and_the_pdf_show_the_body_at_its_nose() {
    let dir = tempfile::tempdir().unwrap();
    if let Some(rsvg) = outside_tool("rsvg-convert", "librsvg2-bin") {
        let (pixel, svgs) = nose_pixels(dir.path(), "svg", &[]).expect("SVG needs no GPU");
        let pngs = svgs.map(|svg| {
            let png = format!("{svg}.png");
            run_tool(rsvg, &[&svg, "-o", &png], dir.path());
            png
        });
        assert_body_at(Path::new(&pngs[0]), Path::new(&pngs[1]), pixel, "svg");
    }
    if let Some(pdftoppm) = outside_tool("pdftoppm", "poppler-utils") {
        let (pixel, pdfs) = nose_pixels(dir.path(), "pdf", &[]).expect("PDF needs no GPU");
        // At 96 dpi a PDF page's points are the figure's pixels.
        let pngs = pdfs.map(|pdf| {
            let stem = format!("{pdf}-page");
            run_tool(
                pdftoppm,
                &["-png", "-r", "96", "-singlefile", &pdf, &stem],
                dir.path(),
            );
            format!("{stem}.png")
        });
        assert_body_at(Path::new(&pngs[0]), Path::new(&pngs[1]), pixel, "pdf");
    }
}

#[test]
fn the_body_is_listed_and_documented_and_a_bad_one_is_one_line() {
    assert_bad_input(
        &["render", "--body", "boat", "-o", "/tmp/never.png"],
        "--body: unknown body 'boat' (known: aircraft, gripper)",
    );
    let out = eulerlab(&["render", "--help"]);
    assert!(common::stdout(&out).contains("--body"));
    // A lesson step's body is checked.
    let lesson = eulerlab::lesson::Lesson::built_in();
    let tait_bryan = lesson
        .steps
        .iter()
        .find(|s| s.title.starts_with("Tait"))
        .unwrap();
    assert_eq!(tait_bryan.body, Some(BodyModel::Aircraft));
    let params = tait_bryan.params(Params::default(), &Params::default());
    assert!(params.show.contains(Element::Body));
}
