//! No text of a figure is crossed by a stroke: every figure of the lecture's scene file, every
//! lesson step's still figure, the gimbal and interpolation figures, the two bodies, two with
//! the legend and practice's ghost frame, the captions of moments of every animation (in
//! the band its run keeps), and the window's view (its lesson steps, θ dragged through
//! gimbal lock, every animation played, in the band the window keeps), at 400×300, 800×600
//! and 1600×1200, are rendered without their texts, and inside the box of each text (the annotations' `labels`) that picture holds no
//! pixel of any stroke, arrowhead, marker or body face: only the sphere and its faint grid
//! may lie there (the equator counts as a stroke). Every box lies inside the picture, and
//! every text keeps WCAG AA's 4.5:1 against what lies under it (its halo over the
//! label-free picture), labels behind the sphere included. The five labels with the least
//! room around them are printed and kept as crops in target/tmp/label-room/ for a look.

use eulerlab::export::annotations::Annotations;
use eulerlab::input::figure_options::FigureOptions;
use eulerlab::input::scene_file::SceneFile;
use eulerlab::lesson::Lesson;
use eulerlab::projected::obstacles::Frame2d;
use eulerlab::projected::placement::place_texts;
use eulerlab::render::FigureRenderer;
use eulerlab::render::view3d::{Captions, scene_for};
use eulerlab::scene::palette::{contrast_ratio, over_srgb, srgb8};
use eulerlab::scene::{Element, HALO_OPACITY, Params, Rgba, Scene};

/// A pixel differs from the background picture by more than this in some channel: ink.
const INK: u8 = 40;

/// The figures to check, as parameters.
fn figures() -> Vec<(String, Params)> {
    let mut out = Vec::new();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture.toml");
    let text = std::fs::read_to_string(path).unwrap();
    for entry in SceneFile::parse(path, &text).unwrap().figures {
        let spec = entry.options.unwrap().resolve().unwrap();
        out.push((entry.name, spec.params));
    }
    let lesson = Lesson::built_in();
    for (i, step) in lesson.steps.iter().enumerate() {
        let params = step.params(Params::default(), &Params::default());
        out.push((format!("lesson-step-{}", i + 1), params));
    }
    let options = |f: fn(&mut FigureOptions)| {
        let mut o = FigureOptions::default();
        f(&mut o);
        o.resolve().unwrap().params
    };
    out.push((
        "gimbal".into(),
        options(|o| o.show = Some("sphere,axes,frame,gimbal,labels".into())),
    ));
    out.push((
        "legend".into(),
        options(|o| {
            o.show = Some("sphere,grid,axes,frame,pole,q,path,spin,euler-axis,labels,legend".into())
        }),
    ));
    out.push((
        "gimbal-legend".into(),
        options(|o| o.show = Some("sphere,axes,frame,gimbal,labels,legend".into())),
    ));
    let practice = Params {
        ghost: Some(glam::DMat3::from_rotation_z(1.2) * glam::DMat3::from_rotation_x(0.7)),
        ..Params::default()
    };
    out.push(("practice-ghost".into(), practice));
    out.push((
        "aircraft".into(),
        options(|o| {
            o.rotation.zyx = Some("30,45,60".into());
            o.body = Some("aircraft".into());
        }),
    ));
    out.push((
        "gripper".into(),
        options(|o| o.body = Some("gripper".into())),
    ));
    out.push((
        "interpolation".into(),
        options(|o| {
            o.from = Some("ZYZ:10,20,30".into());
            o.to = Some("ZYZ:200,120,300".into());
        }),
    ));
    out
}

/// Moments of every animation, each with the caption band its whole run keeps, at `size`:
/// of these only the captions are checked (a moving label may pass over a moving stroke).
fn animation_moments(size: [u32; 2], scale: f32) -> Vec<(String, Params, Captions)> {
    use eulerlab::figure_format::AnimationSpec;
    use eulerlab::render::view3d::animation_band;
    use eulerlab::scene::AnimationKind;
    let mut out = Vec::new();
    // Every animation of the rotation itself (interpolation and compose need more flags).
    let kinds = AnimationKind::ALL
        .into_iter()
        .filter(|k| !matches!(k, AnimationKind::Interpolation | AnimationKind::Compose));
    for kind in kinds {
        let mut o = FigureOptions {
            animate: Some(eulerlab::figure_format::animation_name(kind).into()),
            ..Default::default()
        };
        o.size = Some(format!("{}x{}", size[0], size[1]));
        let spec = o.resolve().unwrap();
        let animation = AnimationSpec {
            kind,
            frames: 60,
            fps: 20,
            hold: 2.0,
            loops: 0,
        };
        let band = animation_band(&spec.params, &animation, size, scale);
        for index in [6, 25, 40, 52] {
            let mut params = spec.params;
            params.animation = animation.moment(index);
            out.push((
                format!(
                    "--animate {} frame {index}",
                    eulerlab::figure_format::animation_name(kind)
                ),
                params,
                Captions::Band(band),
            ));
        }
    }
    out
}

/// The window's view (and the page's) as it changes under the hand, its captions in the
/// band it keeps (`CaptionBand`): each lesson step opened, θ dragged through gimbal lock,
/// and every animation played to its end (of its moving moments only the captions are
/// checked).
fn window_views(size: [u32; 2], scale: f32) -> Vec<(String, Params, Scene, bool)> {
    use eulerlab::figure_format::AnimationSpec;
    use eulerlab::render::caption_band::CaptionBand;
    use eulerlab::scene::{AnimationKind, build_raster_scene};
    let view = |band: &mut CaptionBand, params: &Params| {
        let mut scene = build_raster_scene(params, f64::from(size[0]), f64::from(size[1]));
        band.fit(params, &mut scene, size, scale);
        scene
    };
    let mut out = Vec::new();
    let lesson = Lesson::built_in();
    for (i, step) in lesson.steps.iter().enumerate() {
        let params = step.params(Params::default(), &Params::default());
        let scene = view(&mut CaptionBand::default(), &params);
        out.push((
            format!("window, lesson step {}", i + 1),
            params,
            scene,
            true,
        ));
    }
    let mut band = CaptionBand::default();
    for theta in [20.0, 5.0, 0.0, -5.0] {
        let params = Params::from_angles(
            eulerlab::scene::Construction::Zyz,
            [30.0_f64, theta, 60.0].map(f64::to_radians),
        );
        let scene = view(&mut band, &params);
        out.push((
            format!("window, θ dragged to {theta}°"),
            params,
            scene,
            true,
        ));
    }
    let kinds = AnimationKind::ALL
        .into_iter()
        .filter(|k| !matches!(k, AnimationKind::Interpolation | AnimationKind::Compose));
    for kind in kinds {
        let animation = AnimationSpec {
            kind,
            frames: 60,
            fps: 20,
            hold: 2.0,
            loops: 0,
        };
        let mut band = CaptionBand::default();
        let still = Params::default();
        for index in [0, 6, 25, 40, 52, 59] {
            let params = Params {
                animation: animation.moment(index),
                ..still
            };
            let scene = view(&mut band, &params);
            let name = eulerlab::figure_format::animation_name(kind);
            let ended = params.animation.is_none();
            out.push((
                format!("window, {name} played, frame {index}"),
                params,
                scene,
                ended,
            ));
        }
    }
    out
}

/// `scene` with only what may lie under a text: the sphere and its faint grid.
fn background_of(scene: &Scene) -> Scene {
    let mut bare = scene.clone();
    bare.lines.retain(|l| match l.element {
        Element::Sphere => true,
        Element::Grid => l.width <= 1.0,
        _ => false,
    });
    bare.cones.clear();
    bare.markers.clear();
    // The body is ink a label keeps off, as a stroke is.
    bare.facets.clear();
    bare
}

fn rgb(c: Rgba) -> [u8; 3] {
    let [r, g, b, _] = srgb8(c);
    [r, g, b]
}

/// The texts' colours and opacities, in `place_texts`' order (the annotations' order).
fn text_looks(scene: &Scene, size: [u32; 2], scale: f32) -> Vec<([u8; 3], f32)> {
    let frame = Frame2d {
        origin: [0.0, 0.0],
        size: size.map(f64::from),
        units_per_point: f64::from(scale),
    };
    place_texts(scene, frame)
        .iter()
        .map(|t| {
            let look = t.look(scene);
            (rgb(look.color), look.color[3])
        })
        .collect()
}

struct Room {
    figure: String,
    text: String,
    /// Pixels from the box to the nearest ink of a stroke (capped).
    room: u32,
    crop: image::RgbaImage,
}

#[test]
fn no_text_is_crossed_by_a_stroke_at_three_sizes() {
    let mut renderer = FigureRenderer::headless().expect("an adapter (llvmpipe or lavapipe)");
    let samples = renderer.gpu.default_sample_count();
    let mut failures = Vec::new();
    let mut rooms: Vec<Room> = Vec::new();
    let mut checked = 0;
    let mut least_contrast = (f64::INFINITY, String::new());
    for (size, scale) in [([400, 300], 1.0), ([800, 600], 1.0), ([1600, 1200], 1.0)] {
        let stills = figures().into_iter().map(|(name, params)| {
            let scene = scene_for(&params, size, scale, Captions::OwnBand);
            (name, params, scene, true)
        });
        let moments = animation_moments(size, scale)
            .into_iter()
            .map(|(name, params, captions)| {
                let scene = scene_for(&params, size, scale, captions);
                (name, params, scene, false)
            });
        for (name, params, scene, every_text) in
            stills.chain(moments).chain(window_views(size, scale))
        {
            let figure = format!("{name} {}×{}", size[0], size[1]);
            let bare = renderer
                .render_scene(scene.clone(), size, scale, samples, false)
                .unwrap()
                .image;
            let under = renderer
                .render_scene(background_of(&scene), size, scale, samples, false)
                .unwrap()
                .image;
            let labelled = renderer
                .render_scene(scene.clone(), size, scale, samples, true)
                .unwrap()
                .image;
            let annotations =
                Annotations::new(&scene, &params.camera, size[0], size[1], f64::from(scale));
            let looks = text_looks(&scene, size, scale);
            assert_eq!(looks.len(), annotations.labels.len(), "{figure}");
            let halo = rgb(scene.halo_color());
            let ink = |x: u32, y: u32| {
                let (a, b) = (bare.get_pixel(x, y), under.get_pixel(x, y));
                a.0.iter().zip(b.0).any(|(p, q)| p.abs_diff(q) > INK)
            };
            // The check sees strokes: a box of a label's size on the origin, where the axes
            // meet, holds their ink.
            let origin = annotations.points["origin"].pixel;
            let probe = (origin[1] as u32 - 6..origin[1] as u32 + 6)
                .flat_map(|y| (origin[0] as u32 - 20..origin[0] as u32 + 20).map(move |x| (x, y)))
                .filter(|&(x, y)| ink(x, y))
                .count();
            assert!(
                probe > 20,
                "{figure}: the axes' ink at the origin: {probe} pixels"
            );
            for (label, &(color, alpha)) in annotations.labels.iter().zip(&looks) {
                if !every_text && label.kind != "caption" {
                    continue;
                }
                checked += 1;
                let [x0, y0, x1, y1] = label.bounds;
                let what = format!(
                    "{figure}: {} '{}' at {:?}",
                    label.kind, label.text, label.bounds
                );
                if x0 < 0.0 || y0 < 0.0 || x1 > f64::from(size[0]) || y1 > f64::from(size[1]) {
                    failures.push(format!("{what} leaves the picture"));
                    continue;
                }
                let (x0, y0) = (x0.floor() as u32, y0.floor() as u32);
                let (x1, y1) = (
                    (x1.ceil() as u32).min(size[0]),
                    (y1.ceil() as u32).min(size[1]),
                );
                let crossed = (y0..y1)
                    .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                    .filter(|&(x, y)| ink(x, y))
                    .count();
                if crossed > 0 {
                    failures.push(format!("{what}: {crossed} pixels of stroke under it"));
                }
                let contrast = (y0..y1)
                    .flat_map(|y| (x0..x1).map(move |x| (x, y)))
                    .map(|(x, y)| {
                        let [r, g, b, _] = bare.get_pixel(x, y).0;
                        let under = over_srgb(halo, HALO_OPACITY * alpha, [r, g, b]);
                        contrast_ratio(over_srgb(color, alpha, under), under)
                    })
                    .fold(f64::INFINITY, f64::min);
                if contrast < least_contrast.0 {
                    least_contrast = (contrast, what.clone());
                }
                if contrast < 4.5 {
                    failures.push(format!("{what}: contrast {contrast:.2}:1"));
                }
                let room = (0..12u32)
                    .find(|&r| {
                        let (a0, b0) = (x0.saturating_sub(r), y0.saturating_sub(r));
                        let (a1, b1) = ((x1 + r).min(size[0]), (y1 + r).min(size[1]));
                        (b0..b1).any(|y| (a0..a1).any(|x| ink(x, y)))
                    })
                    .unwrap_or(12);
                if label.kind == "label" {
                    let pad = 16;
                    let (cx, cy) = (x0.saturating_sub(pad), y0.saturating_sub(pad));
                    let cw = ((x1 + pad).min(size[0]) - cx).max(1);
                    let ch = ((y1 + pad).min(size[1]) - cy).max(1);
                    let crop = image::imageops::crop_imm(&labelled, cx, cy, cw, ch).to_image();
                    rooms.push(Room {
                        figure: figure.clone(),
                        text: label.text.clone(),
                        room,
                        crop,
                    });
                }
            }
        }
    }
    rooms.sort_by_key(|r| r.room);
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/target/tmp/label-room");
    std::fs::create_dir_all(dir).unwrap();
    for (i, room) in rooms.iter().take(5).enumerate() {
        eprintln!(
            "least room {}: {} '{}': {} px to the nearest stroke",
            i + 1,
            room.figure,
            room.text,
            room.room
        );
        let scaled = image::imageops::resize(
            &room.crop,
            room.crop.width() * 3,
            room.crop.height() * 3,
            image::imageops::FilterType::Nearest,
        );
        scaled.save(format!("{dir}/{}.png", i + 1)).unwrap();
    }
    eprintln!(
        "{checked} texts checked; the least contrast {:.2}:1 ({}); {} failures",
        least_contrast.0,
        least_contrast.1,
        failures.len()
    );
    assert!(checked > 300, "{checked}");
    assert!(failures.is_empty(), "{failures:#?}");
}
