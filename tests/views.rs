//! The views of the figures: in every figure of the lecture's scene file and every lesson
//! step, no two drawn axes (x, y, z, n, o, a, k) that differ in space lie within
//! `SEPARATION_DEG` of each other on screen; the gimbal's default view sees every ring open
//! (its picture at least a third as wide as it is long); axes that are one arrow in space are
//! labelled once, as a pair ("a = z"); and where a user's own view makes two nearly
//! coincide, each keeps its own label beside its own arrowhead. Each number is printed
//! (`cargo test --test views -- --nocapture`), with the view a search would choose where a
//! figure's own falls short.

use eulerlab::input::figure_options::FigureOptions;
use eulerlab::input::scene_file::SceneFile;
use eulerlab::lesson::Lesson;
use eulerlab::projected::obstacles::Frame2d;
use eulerlab::projected::placement::{Role, place_texts};
use eulerlab::scene::camera::pixel_of;
use eulerlab::scene::view_choice::{
    self, RING_OPENNESS, SEPARATION_DEG, Wanted, closest_pair, ring_openness,
};
use eulerlab::scene::{AnimationKind, Element, Params, build_scene};

/// The lecture's figures and the lesson's steps, still, with the animation each plays.
fn figures() -> Vec<(String, Params, Option<AnimationKind>)> {
    let mut out = Vec::new();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture.toml");
    let text = std::fs::read_to_string(path).unwrap();
    for entry in SceneFile::parse(path, &text).unwrap().figures {
        let spec = entry.options.unwrap().resolve().unwrap();
        out.push((entry.name, spec.params, spec.animation.map(|a| a.kind)));
    }
    for (i, step) in Lesson::built_in().steps.iter().enumerate() {
        let params = step.params(Params::default(), &Params::default());
        out.push((
            format!("lesson step {} ({})", i + 1, step.title),
            params,
            step.animate,
        ));
    }
    out
}

fn resolved(f: impl FnOnce(&mut FigureOptions)) -> eulerlab::input::figure_options::FigureSpec {
    let mut o = FigureOptions::default();
    f(&mut o);
    o.resolve().unwrap()
}

#[test]
fn no_two_axes_nearly_coincide_on_screen_in_any_lecture_figure_or_lesson_step() {
    let mut short = Vec::new();
    for (name, params, _) in figures() {
        let view = (params.camera.azimuth_deg, params.camera.elevation_deg);
        let Some(closest) = closest_pair(&params) else {
            println!("{name:<50} view {view:?}: fewer than two axes");
            continue;
        };
        println!(
            "{name:<50} view {:>4},{:<3} closest {} and {}: {:5.1}°, nearest the line of sight {:4.1}°",
            view.0,
            view.1,
            closest.first,
            closest.second,
            closest.angle_deg,
            view_choice::nearest_to_line_of_sight_deg(&params),
        );
        if closest.angle_deg < SEPARATION_DEG {
            let suggested = view_choice::view_near(&params, view, &Wanted::axes_apart());
            short.push(format!(
                "{name}: {} and {} {:.1}° apart on screen from {view:?} (a search suggests {suggested:?})",
                closest.first, closest.second, closest.angle_deg
            ));
        }
    }
    assert!(short.is_empty(), "{short:#?}");
}

#[test]
fn the_gimbal_s_default_view_sees_every_ring_open() {
    type Case = (&'static str, fn(&mut FigureOptions));
    let cases: [Case; 4] = [
        ("the lecture's example", |o| {
            o.show = Some("sphere,axes,frame,gimbal,labels".into())
        }),
        ("at gimbal lock, ZYZ 30,0,60", |o| {
            o.rotation.zyz = Some("30,0,60".into());
            o.show = Some("sphere,axes,frame,gimbal,labels".into());
        }),
        ("ZYX 30,-90,60 (locked)", |o| {
            o.rotation.zyx = Some("30,-90,60".into());
            o.show = Some("sphere,axes,frame,gimbal,labels".into());
        }),
        ("--animate gimbal-lock", |o| {
            o.animate = Some("gimbal-lock".into());
            o.show = Some("sphere,axes,frame,labels".into());
        }),
    ];
    for (name, f) in cases {
        let spec = resolved(f);
        let params = spec.params;
        let camera = params.camera;
        let animation = spec.animation.map(|a| a.kind);
        let worst = view_choice::gimbal_angles(&params, animation)
            .into_iter()
            .map(|angles| ring_openness(&params, angles, &camera))
            .fold([1.0f64; 3], |w, o| [0, 1, 2].map(|i| w[i].min(o[i])));
        let still = ring_openness(&params, params.angles, &camera);
        let axes = closest_pair(&params).unwrap();
        println!(
            "{name:<30} default view {},{}: rings (outer, middle, inner) open {:.3} {:.3} {:.3} (least over the animation {:.3} {:.3} {:.3}); axes {} and {} {:.1}° apart",
            camera.azimuth_deg,
            camera.elevation_deg,
            still[0],
            still[1],
            still[2],
            worst[0],
            worst[1],
            worst[2],
            axes.first,
            axes.second,
            axes.angle_deg
        );
        assert!(
            worst.iter().all(|&o| o >= RING_OPENNESS),
            "{name}: {worst:?}"
        );
        assert!(axes.angle_deg >= SEPARATION_DEG, "{name}: {axes:?}");
    }
    // From the textbook view the middle ring of the lecture's example is nearly edge-on.
    let mut textbook = resolved(|o| o.show = Some("sphere,axes,frame,gimbal,labels".into())).params;
    textbook.camera = textbook.camera.looking_from(25.0, 20.0);
    let open = ring_openness(&textbook, textbook.angles, &textbook.camera);
    println!("the textbook view 25,20: rings open {open:.3?}");
    assert!(open[1] < 0.1);
    // A view given is kept.
    let given = resolved(|o| {
        o.show = Some("sphere,axes,frame,gimbal,labels".into());
        o.view = Some("25,20".into());
    });
    assert_eq!(given.params.camera.azimuth_deg, 25.0);
    // Without the gimbal the default view is the textbook's.
    assert_eq!(
        resolved(|_| {}).params.camera,
        eulerlab::scene::Camera::default()
    );
}

#[test]
fn the_lesson_s_gimbal_step_sees_every_ring_open_all_along() {
    let lesson = Lesson::built_in();
    let mut found = false;
    for (i, step) in lesson.steps.iter().enumerate() {
        let drawn =
            step.show.contains(Element::Gimbal) || step.animate == Some(AnimationKind::GimbalLock);
        if !drawn {
            continue;
        }
        found = true;
        let params = step.params(Params::default(), &Params::default());
        let worst = view_choice::gimbal_angles(&params, step.animate)
            .into_iter()
            .flat_map(|angles| ring_openness(&params, angles, &params.camera))
            .fold(1.0f64, f64::min);
        println!(
            "lesson step {} ({}), view {:?}: the least open ring {worst:.3}",
            i + 1,
            step.title,
            step.view
        );
        assert!(worst >= RING_OPENNESS, "step {}", i + 1);
    }
    assert!(found, "a step shows the gimbal");
}

fn label_texts(params: &Params) -> Vec<String> {
    build_scene(params, 4.0 / 3.0)
        .labels
        .into_iter()
        .map(|l| l.text)
        .collect()
}

#[test]
fn axes_that_are_one_arrow_in_space_are_labelled_once_as_a_pair() {
    // ZYZ 30,0,60 is Rz(90°): a = z, n = y, and o = −x (opposite, not one arrow).
    let locked = resolved(|o| {
        o.rotation.zyz = Some("30,0,60".into());
        o.hide = Some("euler-axis".into());
    })
    .params;
    let texts = label_texts(&locked);
    println!("at gimbal lock: {texts:?}");
    for pair in ["a = z", "n = y", "o", "x"] {
        assert_eq!(texts.iter().filter(|t| *t == pair).count(), 1, "{pair}");
    }
    for alone in ["a", "z", "n", "y"] {
        assert!(
            !texts.iter().any(|t| t == alone),
            "{alone} alone: {texts:?}"
        );
    }
    // One arrowhead on z, not a's just short of it.
    let scene = build_scene(&locked, 4.0 / 3.0);
    let frame_heads = scene
        .cones
        .iter()
        .filter(|c| c.element == Element::Frame)
        .count();
    assert_eq!(frame_heads, 1, "only o's");
    // With Euler's axis, k = z too.
    let with_k = resolved(|o| o.rotation.zyz = Some("30,0,60".into())).params;
    let texts = label_texts(&with_k);
    println!("with k: {texts:?}");
    assert!(texts.iter().any(|t| t == "a = z = k"), "{texts:?}");
    assert!(!texts.iter().any(|t| t == "k"), "{texts:?}");
    // Without the frame the base axes keep their own names; off the lock, every axis too.
    let mut no_frame = locked;
    no_frame.show.set(Element::Frame, false);
    assert!(label_texts(&no_frame).iter().any(|t| t == "z"));
    let texts = label_texts(&Params::default());
    for name in ["x", "y", "z", "n", "o", "a", "k"] {
        assert!(texts.iter().any(|t| t == name), "{name}: {texts:?}");
    }
}

#[test]
fn where_a_user_s_view_makes_two_axes_nearly_coincide_each_keeps_its_own_label() {
    // The lecture's example with k from the textbook view: o lies within 0.7° of k.
    let params = resolved(|o| {
        o.show = Some("sphere,grid,axes,frame,pole,q,euler-axis,labels".into());
        o.view = Some("25,20".into());
    })
    .params;
    let closest = closest_pair(&params).unwrap();
    assert!(closest.angle_deg < 1.0, "{closest:?}");
    let (w, h) = (800.0, 600.0);
    let scene = build_scene(&params, w / h);
    let placed = place_texts(
        &scene,
        Frame2d {
            origin: [0.0, 0.0],
            size: [w, h],
            units_per_point: 1.0,
        },
    );
    let label = |text: &str| {
        let (index, l) = scene
            .labels
            .iter()
            .enumerate()
            .find(|(_, l)| l.text == text)
            .unwrap();
        let box_ = placed
            .iter()
            .find(|p| p.role == Role::Label && p.index == index)
            .unwrap()
            .rect;
        let anchor = pixel_of(&scene.clip_from_world, l.anchor, w, h).unwrap();
        (box_, anchor)
    };
    let ((o_box, o_at), (k_box, k_at)) = (label("o"), label("k"));
    let apart = o_box.max[0] <= k_box.min[0]
        || k_box.max[0] <= o_box.min[0]
        || o_box.max[1] <= k_box.min[1]
        || k_box.max[1] <= o_box.min[1];
    assert!(apart, "o {o_box:?} and k {k_box:?} overlap");
    let distance = |b: &eulerlab::projected::rect::Rect, p: [f64; 2]| {
        let c = b.center();
        (c[0] - p[0]).hypot(c[1] - p[1])
    };
    println!(
        "o's label {:.0} px from o's point, {:.0} from k's; k's {:.0} from k's, {:.0} from o's",
        distance(&o_box, o_at),
        distance(&o_box, k_at),
        distance(&k_box, k_at),
        distance(&k_box, o_at)
    );
    assert!(distance(&o_box, o_at) < distance(&o_box, k_at));
    assert!(distance(&k_box, k_at) < distance(&k_box, o_at));
}

/// The spin's faint circle and bold arc on screen at 800×600: how open the circle's ellipse
/// is (its short axis over its long one) and how long the arc is in pixels.
fn spin_on_screen(params: &Params) -> Option<(f64, f64)> {
    let (w, h) = (800.0, 600.0);
    let scene = build_scene(params, w / h);
    let spin: Vec<_> = scene
        .lines
        .iter()
        .filter(|l| l.element == Element::Spin && l.dash.is_none())
        .collect();
    let ring = spin.iter().find(|l| {
        l.points.len() > 2 && l.points[0].distance(l.points[l.points.len() - 1]) < 1e-9
    })?;
    let arc = spin.iter().max_by(|a, b| a.width.total_cmp(&b.width))?;
    let pixels = |points: &[glam::DVec3]| -> Vec<[f64; 2]> {
        points
            .iter()
            .filter_map(|p| pixel_of(&scene.clip_from_world, *p, w, h))
            .collect()
    };
    let ring_px = pixels(&ring.points);
    let n = ring_px.len() as f64;
    let mean = ring_px
        .iter()
        .fold([0.0, 0.0], |m, p| [m[0] + p[0] / n, m[1] + p[1] / n]);
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for p in &ring_px {
        let (dx, dy) = (p[0] - mean[0], p[1] - mean[1]);
        sxx += dx * dx / n;
        syy += dy * dy / n;
        sxy += dx * dy / n;
    }
    let half = ((sxx - syy).powi(2) / 4.0 + sxy * sxy).sqrt();
    let (long, short) = ((sxx + syy) / 2.0 + half, (sxx + syy) / 2.0 - half);
    let open = (short.max(0.0) / long).sqrt();
    let arc_px = pixels(&arc.points);
    let length = arc_px
        .windows(2)
        .map(|p| ((p[1][0] - p[0][0]).powi(2) + (p[1][1] - p[0][1]).powi(2)).sqrt())
        .sum();
    Some((open, length))
}

#[test]
fn the_spin_is_drawn_open_and_long_enough_to_read_from_the_view_in_use() {
    let mut cases: Vec<(String, Params)> = figures()
        .into_iter()
        .map(|(name, params, _)| (name, params))
        .collect();
    // The issue's: at the south pole, seen edge-on, and near the line of sight (both ways).
    type Case = (&'static str, fn(&mut FigureOptions));
    let issue_cases: [Case; 4] = [
        ("--zyx 30,45,60", |o| {
            o.rotation.zyx = Some("30,45,60".into())
        }),
        ("--zyx 40,-60,25", |o| {
            o.rotation.zyx = Some("40,-60,25".into())
        }),
        ("--zyz 25,70,40 (Q toward the eye)", |o| {
            o.rotation.zyz = Some("25,70,40".into())
        }),
        ("--zyz 205,110,40 (Q away from it)", |o| {
            o.rotation.zyz = Some("205,110,40".into())
        }),
    ];
    for (name, f) in issue_cases {
        cases.push((name.to_string(), resolved(f).params));
    }
    let mut measured = 0;
    for (name, params) in cases {
        let Some((open, length)) = spin_on_screen(&params) else {
            println!("{name:<50} no spin circle (not shown, or at gimbal lock)");
            continue;
        };
        let psi = params.angles[2].to_degrees();
        println!("{name:<50} ψ = {psi:6.1}°: circle open {open:.2}, arc {length:5.1} px");
        measured += 1;
        assert!(
            open >= 0.45,
            "{name}: the spin's circle is seen nearly edge-on ({open})"
        );
        if psi.abs() >= 25.0 {
            assert!(
                length >= 30.0,
                "{name}: the spin's arc is a stub ({length} px)"
            );
        }
    }
    assert!(measured >= 6, "only {measured} figures draw the spin");
}

/// The intrinsic reading turns about the gimbal's ring axes (z, the new y, the newest z):
/// wherever it plays (`render --animate intrinsic` with no view, and the lesson's step that
/// plays both readings), each turn of either reading is seen open all along, and a's
/// arrowhead never passes over N.
#[test]
fn the_intrinsic_reading_s_turns_are_seen_open_and_a_keeps_off_n() {
    let mut cases: Vec<(String, Params)> = figures()
        .into_iter()
        .filter(|(_, _, animation)| {
            matches!(
                animation,
                Some(AnimationKind::Intrinsic | AnimationKind::Readings)
            )
        })
        .map(|(name, params, _)| (name, params))
        .collect();
    assert!(
        !cases.is_empty(),
        "a lesson step plays the intrinsic reading"
    );
    let rendered = resolved(|o| o.animate = Some("intrinsic".into()));
    cases.push(("render --animate intrinsic".into(), rendered.params));
    let (w, h) = (800.0, 600.0);
    for (name, params) in cases {
        let camera = params.camera;
        let clip = camera.clip_from_world(w / h);
        let n_pixel = pixel_of(&clip, glam::DVec3::Z, w, h).unwrap();
        let (mut least_open, mut nearest_n) = (1.0f64, f64::INFINITY);
        for i in 0..=120 {
            let t = f64::from(i) / 120.0;
            // Both readings' turns: where only the intrinsic plays, the extrinsic's are the
            // base axes z and y, open from every view these figures take.
            let [now, fixed] = eulerlab::scene::animation::readings(&params, t);
            for turning in [now.turning, fixed.turning].into_iter().flatten() {
                let open = turning.axis.dot(camera.toward_eye_from(glam::DVec3::ZERO));
                least_open = least_open.min(open.abs());
            }
            let a = now.rotation.z_axis;
            if a.dot(glam::DVec3::Z) < 1.0 - 1e-9 {
                // Its arrowhead: the last tenth of the frame's arrow.
                for s in [1.2, 1.26, 1.32] {
                    let head = pixel_of(&clip, a * s, w, h).unwrap();
                    let d =
                        ((head[0] - n_pixel[0]).powi(2) + (head[1] - n_pixel[1]).powi(2)).sqrt();
                    nearest_n = nearest_n.min(d);
                }
            }
        }
        println!(
            "{name:<50} view {},{}: the least open turn {least_open:.3}, a's head at least {nearest_n:.1} px from N",
            camera.azimuth_deg, camera.elevation_deg
        );
        assert!(least_open >= RING_OPENNESS, "{name}: {least_open}");
        assert!(
            nearest_n >= 15.0,
            "{name}: a's head passes over N ({nearest_n} px)"
        );
    }
}

/// Wherever the body is drawn (the lesson's steps that show it, and a figure given only
/// `--body`, whose default view is chosen for it), it reads: the aircraft's nose and the
/// gripper's approach across the line of sight, the wings open, the fingers apart.
#[test]
fn the_body_reads_from_the_view_of_every_figure_that_draws_it() {
    use eulerlab::scene::view_choice::body_reads;
    let mut cases: Vec<(String, Params)> = figures()
        .into_iter()
        .filter(|(_, params, _)| params.show.contains(Element::Body))
        .map(|(name, params, _)| (name, params))
        .collect();
    assert!(!cases.is_empty(), "a lesson step shows the body");
    for (rotation, body) in [
        ("zyx", "aircraft"),
        ("zyz", "aircraft"),
        ("zyz", "gripper"),
        ("zyx", "gripper"),
    ] {
        let spec = resolved(|o| {
            o.body = Some(body.into());
            if rotation == "zyx" {
                o.rotation.zyx = Some("30,45,60".into());
            }
        });
        cases.push((format!("--{rotation} 30,45,60 --body {body}"), spec.params));
    }
    // The gripper from the textbook view: its approach a points nearly at the eye.
    let mut textbook = resolved(|o| o.body = Some("gripper".into())).params;
    textbook.camera = textbook.camera.looking_from(25.0, 20.0);
    assert!(!body_reads(
        textbook.body,
        textbook.rotation,
        &textbook.camera
    ));
    for (name, params) in cases {
        let camera = params.camera;
        let toward_eye = camera.toward_eye_from(glam::DVec3::ZERO);
        let r = params.rotation;
        println!(
            "{name:<50} {:?} from {},{}: |n·v| {:.2}, |o·v| {:.2}, |a·v| {:.2}",
            params.body,
            camera.azimuth_deg,
            camera.elevation_deg,
            r.x_axis.dot(toward_eye).abs(),
            r.y_axis.dot(toward_eye).abs(),
            r.z_axis.dot(toward_eye).abs()
        );
        assert!(body_reads(params.body, r, &camera), "{name}");
    }
}

/// The spin's arc turns on screen as ψ turns about its axis seen from the eye: counter-
/// clockwise where the axis's tip faces the eye, clockwise where it faces away, even where
/// the circle is tilted toward the eye because the axis is seen nearly side-on (n · v = ±0.10
/// here, ZYX with θ = 0 from 25,20).
#[test]
fn the_spin_turns_the_way_psi_turns_seen_from_the_eye() {
    let (w, h) = (800.0, 600.0);
    let mut near_side_on = [false; 2];
    for phi in [100.0, 109.0, 112.0, 115.0, 118.0, 121.0, 130.0, 30.0, 250.0] {
        for psi in [60.0f64, -60.0] {
            let spec = resolved(|o| {
                o.rotation.zyx = Some(format!("{phi},0,{psi}"));
                o.view = Some("25,20".into());
            });
            let params = spec.params;
            let n = params.rotation.x_axis;
            // Seen from the curl, just outside the sphere along n (the line of sight there).
            let facing = n.dot(params.camera.toward_eye_from(n * 1.2));
            let tip_toward_eye = facing > 0.0;
            if facing.abs() < 0.15 {
                near_side_on[usize::from(tip_toward_eye)] = true;
            }
            let scene = build_scene(&params, w / h);
            let spin: Vec<_> = scene
                .lines
                .iter()
                .filter(|l| l.element == Element::Spin && l.dash.is_none())
                .collect();
            let ring = spin
                .iter()
                .find(|l| {
                    l.points.len() > 2 && l.points[0].distance(l.points[l.points.len() - 1]) < 1e-9
                })
                .unwrap();
            let arc = spin
                .iter()
                .max_by(|a, b| a.width.total_cmp(&b.width))
                .unwrap();
            // Screen coordinates with y up, so that counter-clockwise is positive.
            let screen = |p: glam::DVec3| {
                let [x, y] = pixel_of(&scene.clip_from_world, p, w, h).unwrap();
                glam::DVec2::new(x, -y)
            };
            let ring_px: Vec<_> = ring.points.iter().map(|p| screen(*p)).collect();
            let center = ring_px.iter().sum::<glam::DVec2>() / ring_px.len() as f64;
            let sweep: f64 = arc
                .points
                .windows(2)
                .map(|p| (screen(p[0]) - center).perp_dot(screen(p[1]) - center))
                .sum();
            let counter_clockwise = sweep > 0.0;
            println!(
                "ZYX {phi},0,{psi}: n · v {facing:+.2}, the arc turns {} on screen",
                if counter_clockwise {
                    "counter-clockwise"
                } else {
                    "clockwise"
                }
            );
            assert_eq!(
                counter_clockwise,
                tip_toward_eye == (psi > 0.0),
                "ZYX {phi},0,{psi}"
            );
        }
    }
    assert_eq!(near_side_on, [true, true], "both sides seen nearly side-on");
}
