//! Tests of the projection: painting order around the sphere, the split of lines at its front
//! surface, named points, label placement and scale.

use super::*;
use crate::scene::{Params, build_scene};

fn projected(params: &Params) -> (Scene, Projected) {
    let scene = build_scene(params, 800.0 / 600.0);
    let flat = project(&scene, &params.camera, 800, 600, 1.0);
    (scene, flat)
}

#[test]
fn the_sphere_is_painted_once_between_what_it_covers_and_what_is_in_front() {
    let (_, flat) = projected(&Params::default());
    let sphere_at = flat
        .shapes
        .iter()
        .position(|s| matches!(s.kind, ShapeKind::Sphere { .. }))
        .expect("a sphere");
    assert_eq!(
        flat.shapes
            .iter()
            .filter(|s| matches!(s.kind, ShapeKind::Sphere { .. }))
            .count(),
        1
    );
    assert!(flat.shapes[..sphere_at].iter().all(|s| s.behind_sphere));
    assert!(
        flat.shapes[sphere_at + 1..]
            .iter()
            .all(|s| !s.behind_sphere)
    );
    assert!(sphere_at > 0 && sphere_at + 1 < flat.shapes.len());
}

#[test]
fn an_axis_is_split_where_it_leaves_the_sphere() {
    let (_, flat) = projected(&Params::default());
    let z_axis: Vec<&Shape> = flat
        .shapes
        .iter()
        .filter(|s| s.element == Element::Axes && matches!(s.kind, ShapeKind::Stroke { .. }))
        .collect();
    // Three shafts, each partly inside the sphere (covered) and partly outside.
    assert!(z_axis.iter().filter(|s| s.behind_sphere).count() >= 3);
    assert!(z_axis.iter().filter(|s| !s.behind_sphere).count() >= 3);
    // Where a shaft leaves the sphere, the covered run ends where the uncovered one starts.
    let ends = |s: &Shape| match &s.kind {
        ShapeKind::Stroke { points, .. } => (points[0], *points.last().unwrap()),
        _ => unreachable!(),
    };
    let (_, inner_end) = ends(z_axis.iter().find(|s| s.behind_sphere).unwrap());
    assert!(
        z_axis
            .iter()
            .filter(|s| !s.behind_sphere)
            .any(|s| ends(s).0 == inner_end)
    );
}

#[test]
fn without_the_sphere_nothing_is_behind_it() {
    let mut params = Params::default();
    params.show.set(Element::Sphere, false);
    let (_, flat) = projected(&params);
    assert!(flat.shapes.iter().all(|s| !s.behind_sphere));
    assert!(
        !flat
            .shapes
            .iter()
            .any(|s| matches!(s.kind, ShapeKind::Sphere { .. }))
    );
}

#[test]
fn named_points_land_where_the_camera_puts_them() {
    let (scene, flat) = projected(&Params::default());
    assert_eq!(flat.points.len(), scene.named_points.len());
    for point in &flat.points {
        let pixel = pixel_of(&scene.clip_from_world, point.world, 800.0, 600.0).unwrap();
        assert_eq!(point.pixel, pixel);
    }
    let n = flat.points.iter().find(|p| p.name == "N").unwrap();
    assert!(n.visible);
}

#[test]
fn every_label_and_caption_is_placed_without_overlap() {
    let params = Params::from_angles(
        crate::scene::Construction::Zyz,
        [30f64, 0.0, 60.0].map(f64::to_radians),
    );
    let (scene, flat) = projected(&params);
    assert_eq!(flat.texts.len(), scene.labels.len() + scene.notes.len());
    assert!(flat.texts.iter().any(|t| t.caption));
    for (i, a) in flat.texts.iter().enumerate() {
        for b in &flat.texts[i + 1..] {
            let overlap = a.rect.min[0] < b.rect.max[0]
                && b.rect.min[0] < a.rect.max[0]
                && a.rect.min[1] < b.rect.max[1]
                && b.rect.min[1] < a.rect.max[1];
            assert!(!overlap, "'{}' covers '{}'", a.text, b.text);
        }
    }
}

#[test]
fn a_dashed_line_keeps_its_pattern_across_the_split() {
    let (_, flat) = projected(&Params::default());
    let dashed: Vec<(f64, f64, f64)> = flat
        .shapes
        .iter()
        .filter_map(|s| match &s.kind {
            ShapeKind::Stroke {
                points,
                dash: Some(d),
                ..
            } if s.element == Element::Frame => Some((d.offset, d.length, split::length(points))),
            _ => None,
        })
        .collect();
    assert!(dashed.len() >= 6, "each of n, o, a crosses the sphere");
    // A later run of a shaft starts where the run before it stopped the pattern.
    assert!(dashed.iter().any(|later| {
        later.0 > 0.0
            && dashed
                .iter()
                .any(|before| (later.0 - (before.0 + before.2)).abs() < 1e-9)
    }));
    assert!(dashed.iter().all(|d| d.1 > 1.0 && d.1 < 20.0));
}

#[test]
fn scale_grows_widths_and_text_with_the_image() {
    let params = Params::default();
    let scene = build_scene(&params, 4.0 / 3.0);
    let one = project(&scene, &params.camera, 400, 300, 1.0);
    let two = project(&scene, &params.camera, 800, 600, 2.0);
    let width = |p: &Projected| {
        p.shapes
            .iter()
            .find_map(|s| match s.kind {
                ShapeKind::Stroke { width, .. } => Some(width),
                _ => None,
            })
            .unwrap()
    };
    assert_eq!(width(&two), 2.0 * width(&one));
    assert_eq!(two.texts[0].size, 2.0 * one.texts[0].size);
}

/// The lecture's figures as the scene file sets them, at `width × height`.
fn lecture_figures(width: u32, height: u32) -> Vec<(String, Scene, Projected)> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture.toml");
    let text = std::fs::read_to_string(path).expect("the lecture's scene file");
    let file = crate::input::scene_file::SceneFile::parse(path, &text).expect("parses");
    file.figures
        .into_iter()
        .map(|entry| {
            let spec = entry.options.expect("valid").resolve().expect("resolves");
            let mut scene = build_scene(&spec.params, f64::from(width) / f64::from(height));
            layout::make_room_for_captions(&mut scene, [width, height], 1.0);
            let flat = project(&scene, &spec.params.camera, width, height, 1.0);
            (entry.name, scene, flat)
        })
        .collect()
}

/// What a label must keep off, over the whole picture at one pixel per point.
fn whole_picture_obstacles(scene: &Scene, width: u32, height: u32) -> obstacles::Obstacles {
    obstacles::Obstacles::of(
        scene,
        obstacles::Frame2d {
            origin: [0.0, 0.0],
            size: [f64::from(width), f64::from(height)],
            units_per_point: 1.0,
        },
    )
}

#[test]
fn no_label_covers_another_label_an_arrowhead_or_a_marker() {
    for (width, height) in [(800, 600), (400, 300)] {
        for (name, scene, flat) in lecture_figures(width, height) {
            let keep_off = whole_picture_obstacles(&scene, width, height);
            assert!(!keep_off.boxes.is_empty(), "{name}: arrowheads and markers");
            let labels: Vec<&Text> = flat.texts.iter().filter(|t| !t.caption).collect();
            assert!(!labels.is_empty(), "{name}");
            for (i, a) in labels.iter().enumerate() {
                for b in &labels[i + 1..] {
                    assert!(
                        !a.rect.intersects(&b.rect),
                        "{name} {width}×{height}: '{}' covers '{}'",
                        a.text,
                        b.text
                    );
                }
                assert_eq!(
                    keep_off.boxes_covered(&a.rect),
                    0,
                    "{name} {width}×{height}: '{}' covers an arrowhead or a marker",
                    a.text
                );
            }
        }
    }
}

#[test]
fn captions_have_the_top_band_to_themselves() {
    // At 400×300 the three-line gimbal-lock caption and the half-turn's two lines used to
    // sit on the z axis and its arrowhead; a still figure now shrinks to leave them room.
    let mut captioned = 0;
    for (width, height) in [(800, 600), (400, 300)] {
        for (name, scene, flat) in lecture_figures(width, height) {
            let keep_off = whole_picture_obstacles(&scene, width, height);
            for caption in flat.texts.iter().filter(|t| t.caption) {
                captioned += 1;
                let what = format!("{name} {width}×{height}: caption '{}'", caption.text);
                assert_eq!(
                    keep_off.boxes_covered(&caption.rect),
                    0,
                    "{what} on an arrowhead"
                );
                assert_eq!(
                    keep_off.stroke_length_in(&caption.rect),
                    0.0,
                    "{what} on a line"
                );
            }
        }
    }
    assert!(
        captioned >= 6,
        "the lecture's figures have captions: {captioned}"
    );
}

#[test]
fn room_for_captions_shrinks_the_picture_towards_its_bottom_middle() {
    let mut scene = build_scene(&Params::default(), 4.0 / 3.0);
    let before: Vec<_> = [DVec3::Z, DVec3::X, DVec3::new(0.3, -0.5, 0.8)]
        .map(|p| pixel_of(&scene.clip_from_world, p, 800.0, 600.0).unwrap())
        .to_vec();
    scene.leave_room(0.25, 0.0);
    for (p, [x, y]) in [DVec3::Z, DVec3::X, DVec3::new(0.3, -0.5, 0.8)]
        .into_iter()
        .zip(before)
    {
        let [x2, y2] = pixel_of(&scene.clip_from_world, p, 800.0, 600.0).unwrap();
        assert!(
            (x2 - (400.0 + (x - 400.0) * 0.75)).abs() < 1e-9,
            "{x} -> {x2}"
        );
        assert!((y2 - (150.0 + y * 0.75)).abs() < 1e-9, "{y} -> {y2}");
    }
    assert_eq!(layout::caption_room(&[], [800.0, 600.0]), 0.0);
    let note = ["Gimbal lock (θ = 0°): Rz(φ) and Rz(ψ) turn about one axis".to_string()];
    let wide = layout::caption_room(&note, [800.0, 600.0]);
    assert!(wide > 0.0 && wide < layout::caption_room(&note, [300.0, 600.0]));
}

#[test]
fn a_label_steps_off_any_line_through_its_place() {
    // A line straight through where a label would sit moves it aside, a faint dotted guide
    // as much as a solid axis, and it stays near: a leader line only where it must go far.
    let scene = build_scene(&Params::default(), 4.0 / 3.0);
    let label = &scene.labels[0];
    let frame = obstacles::Frame2d {
        origin: [0.0, 0.0],
        size: [800.0, 600.0],
        units_per_point: 1.0,
    };
    let placed = placement::place_texts(&scene, frame);
    let keep_off = obstacles::Obstacles::of(&scene, frame);
    for text in placed.iter().filter(|t| t.role == placement::Role::Label) {
        assert_eq!(
            keep_off.stroke_length_in(&text.rect),
            0.0,
            "'{}' at {:?}",
            text.text,
            text.rect
        );
    }
    assert!(!label.text.is_empty());
}
