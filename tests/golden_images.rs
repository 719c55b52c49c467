//! Golden images: small renders of the lecture's figures compared, with a tolerance, against
//! the committed snapshots in tests/snapshots, on every software rasteriser the machine has
//! (llvmpipe through GL, lavapipe through Vulkan). Refresh with `UPDATE_SNAPSHOTS=1`.
//! And a geometry test through the image: Q lands where its annotation says.

use egui_kittest::{SnapshotOptions, try_image_snapshot_options};
use eulerlab::export::annotations::Annotations;
use eulerlab::input::figure_options::FigureOptions;
use eulerlab::render::{FigureRenderer, GpuContext};
use eulerlab::scene::camera::pixel_of;
use eulerlab::scene::{Element, Params};

/// A renderer for each backend that has an adapter here; at least one must.
fn renderers() -> Vec<(String, FigureRenderer)> {
    let found: Vec<(String, FigureRenderer)> = [
        ("gl", wgpu::Backends::GL),
        ("vulkan", wgpu::Backends::VULKAN),
    ]
    .into_iter()
    .filter_map(|(name, backends)| {
        let gpu = GpuContext::headless_on(&[backends]).ok()?;
        println!("{name}: {}", gpu.describe());
        Some((name.to_string(), FigureRenderer::new(gpu)))
    })
    .collect();
    assert!(
        !found.is_empty(),
        "no adapter on GL or Vulkan: install mesa-vulkan-drivers libegl-mesa0"
    );
    found
}

/// The figures, as scene-file options, at 400×300.
fn figures() -> Vec<(&'static str, FigureOptions)> {
    let figure = |f: fn(&mut FigureOptions)| {
        let mut o = FigureOptions {
            size: Some("400x300".into()),
            ..Default::default()
        };
        f(&mut o);
        o
    };
    vec![
        ("lecture-example", figure(|_| {})),
        (
            "gimbal-lock",
            figure(|o| o.rotation.zyz = Some("30,0,60".into())),
        ),
        (
            "half-turn",
            figure(|o| o.rotation.axis_angle = Some("1,1,1,180".into())),
        ),
        (
            "tait-bryan-dark",
            figure(|o| {
                o.rotation.zyx = Some("30,45,60".into());
                o.background = Some("dark".into());
            }),
        ),
        (
            "gimbal",
            figure(|o| {
                o.show = Some("sphere,axes,frame,gimbal,labels".into());
                o.view = Some("65,22".into());
            }),
        ),
        (
            "gimbal-at-lock",
            figure(|o| {
                o.rotation.zyz = Some("30,0,60".into());
                o.show = Some("sphere,axes,frame,gimbal,labels".into());
                o.view = Some("65,22".into());
            }),
        ),
        (
            "aircraft",
            figure(|o| {
                o.rotation.zyx = Some("30,45,60".into());
                o.body = Some("aircraft".into());
                o.show = Some("sphere,axes,frame,body,labels".into());
            }),
        ),
        (
            "gripper",
            figure(|o| {
                o.body = Some("gripper".into());
                o.show = Some("sphere,axes,frame,body,labels".into());
            }),
        ),
        (
            "compose",
            figure(|o| {
                o.compose = Some("ZYZ:90,0,0".into());
                o.then = Some("axis-angle:0,1,0,90".into());
            }),
        ),
        (
            "interpolation",
            figure(|o| {
                o.from = Some("ZYZ:10,20,30".into());
                o.to = Some("ZYZ:200,120,300".into());
                o.show = Some("sphere,grid,axes,labels".into());
            }),
        ),
    ]
}

#[test]
fn figures_match_their_snapshots_on_every_backend() {
    let options = SnapshotOptions::new()
        .output_path(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/snapshots"))
        .threshold(1.0)
        .max_failed_pixels(600);
    let mut failures = Vec::new();
    for (backend, mut renderer) in renderers() {
        // As `render` makes a still figure: its captions in a band of their own.
        renderer.place_captions(eulerlab::render::view3d::Captions::OwnBand);
        for (name, figure) in figures() {
            let spec = figure.resolve().unwrap();
            let rendered = renderer
                .render(&spec.params, spec.width, spec.height, spec.scale)
                .unwrap();
            if let Err(e) = try_image_snapshot_options(&rendered.image, name, &options) {
                failures.push(format!("{backend}/{name}: {e}"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn q_lands_on_its_annotated_pixel_and_hiding_it_changes_only_its_neighbourhood() {
    for (backend, mut renderer) in renderers() {
        // Without labels: they keep off Q's marker, so hiding it may move one a little.
        let mut params = Params::default();
        params.show.set(Element::Labels, false);
        let (w, h) = (400, 300);
        let with_q = renderer.render(&params, w, h, 1.0).unwrap();
        let mut hidden = params;
        hidden.show.set(Element::Q, false);
        let without_q = renderer.render(&hidden, w, h, 1.0).unwrap();

        let annotations = Annotations::new(&with_q.scene, &params.camera, w, h, 1.0);
        let q = &annotations.points["Q"];
        // The row-major matrix of the annotations maps Q to its pixel.
        let m = glam::DMat4::from_cols_array_2d(&annotations.clip_from_world).transpose();
        let expected = pixel_of(&m, glam::DVec3::from_array(q.world), w as f64, h as f64).unwrap();
        assert!((expected[0] - q.pixel[0]).abs() < 1e-9 && (expected[1] - q.pixel[1]).abs() < 1e-9);

        let mut changed = 0;
        let mut nearest = f64::INFINITY;
        for (x, y, a) in with_q.image.enumerate_pixels() {
            let b = without_q.image.get_pixel(x, y);
            if a.0.iter().zip(b.0).any(|(p, q)| p.abs_diff(q) > 8) {
                let d = ((x as f64 + 0.5 - q.pixel[0]).powi(2)
                    + (y as f64 + 0.5 - q.pixel[1]).powi(2))
                .sqrt();
                assert!(
                    d < 40.0,
                    "{backend}: pixel ({x}, {y}) changed, {d:.1} px from Q"
                );
                changed += 1;
                nearest = nearest.min(d);
            }
        }
        assert!(changed > 20, "{backend}: hiding Q changed {changed} pixels");
        assert!(
            nearest < 2.0,
            "{backend}: the marker sits on Q's pixel ({nearest:.1} px)"
        );
    }
}

/// The share of pixels of `image` that differ from `reference` by more than 32 levels in some
/// channel.
fn share_off(image: &image::RgbaImage, reference: &image::RgbaImage) -> f64 {
    let off = image
        .pixels()
        .zip(reference.pixels())
        .filter(|(a, b)| a.0.iter().zip(b.0).any(|(p, q)| p.abs_diff(q) > 32))
        .count();
    off as f64 / (image.width() * image.height()) as f64
}

/// `big` shrunk `factor`× by averaging each block in linear light (sRGB decoded and
/// encoded again, as the eye adds light).
fn averaged(big: &image::RgbaImage, factor: u32) -> image::RgbaImage {
    let linear = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 {
            c / 12.92
        } else {
            ((c + 0.055) / 1.055).powf(2.4)
        }
    };
    let srgb = |l: f64| {
        let c = if l <= 0.0031308 {
            l * 12.92
        } else {
            1.055 * l.powf(1.0 / 2.4) - 0.055
        };
        (c * 255.0).round().clamp(0.0, 255.0) as u8
    };
    image::RgbaImage::from_fn(big.width() / factor, big.height() / factor, |x, y| {
        let mut sum = [0.0; 4];
        for dy in 0..factor {
            for dx in 0..factor {
                let p = big.get_pixel(x * factor + dx, y * factor + dy).0;
                for c in 0..3 {
                    sum[c] += linear(p[c]);
                }
                sum[3] += f64::from(p[3]);
            }
        }
        let n = f64::from(factor * factor);
        image::Rgba([
            srgb(sum[0] / n),
            srgb(sum[1] / n),
            srgb(sum[2] / n),
            (sum[3] / n).round() as u8,
        ])
    })
}

/// The anti-aliasing that one sample gets by coverage, against 4× MSAA: against a
/// 16×-supersampled reference (the figure at 4× the size and scale, 4× MSAA, averaged 4×4 in
/// linear light; labels hidden, as text is egui's own), the share of pixels off by more than
/// 32 levels. Issue 8 asks for one sample to be no worse than 4× (it measured 0.47 % at one
/// sample, 0.37 % at 4×, on the lecture example). Every edge now has its own coverage at
/// either count, so the two differ only where 4×'s samples split a pixel between two
/// segments' quads drawn in different order: a few pixels (the numbers are printed). One
/// sample may be off on at most 0.005 % of the pixels (6 of 400×300) more than 4×.
#[test]
fn one_sample_is_as_good_as_4x_msaa_against_a_16x_reference() {
    /// The share of the pixels by which one sample may be off more often than 4×.
    const ONE_SAMPLE_SLACK: f64 = 0.00005;
    /// 4× MSAA's share on the lecture example when issue 8 was filed.
    const ISSUE_4X_LECTURE_EXAMPLE: f64 = 0.0037;
    let mut report = Vec::new();
    let mut failed = false;
    for (backend, mut renderer) in renderers() {
        assert_eq!(
            renderer.gpu.default_sample_count(),
            1,
            "{backend}: a software rasteriser draws one sample by default"
        );
        for (name, figure) in figures() {
            let spec = figure.resolve().unwrap();
            let mut params = spec.params;
            params.show.set(Element::Labels, false);
            let (w, h) = (spec.width, spec.height);
            let big = renderer
                .render_sampled(&params, w * 4, h * 4, 4.0, 4)
                .unwrap();
            let reference = averaged(&big.image, 4);
            let one = renderer.render(&params, w, h, 1.0).unwrap();
            let four = renderer.render_sampled(&params, w, h, 1.0, 4).unwrap();
            // Kept for a look: where each is off.
            let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
            for (what, image) in [
                ("reference", &reference),
                ("1x", &one.image),
                ("4x", &four.image),
            ] {
                image
                    .save(dir.join(format!("aa-{backend}-{name}-{what}.png")))
                    .unwrap();
            }
            let (e1, e4) = (
                share_off(&one.image, &reference),
                share_off(&four.image, &reference),
            );
            report.push(format!(
                "{backend}/{name}: 1 sample {:.3} %, 4× MSAA {:.3} % of pixels off by > 32",
                e1 * 100.0,
                e4 * 100.0
            ));
            failed |= e1 > e4 + ONE_SAMPLE_SLACK;
            // And below what 4× MSAA was when the issue measured it.
            failed |= name == "lecture-example" && e1 > ISSUE_4X_LECTURE_EXAMPLE;
        }
    }
    println!("{}", report.join("\n"));
    assert!(
        !failed,
        "one sample is off on more pixels than 4× MSAA: {report:#?}"
    );
}
