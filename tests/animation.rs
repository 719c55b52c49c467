//! `eulerlab render --animate` as a user runs it: an APNG and a GIF with the frame count and
//! delays asked for, whose first frame shows the unrotated frame and whose last frame is the
//! still figure (within the golden images' tolerance), in the framing the whole animation
//! keeps for its captions; bad animation flags are in cli_vector.rs.

mod common;
use common::{eulerlab, stderr};
use std::path::Path;

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

fn render(args: &[&str]) {
    let out = eulerlab(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
}

/// The still figure (the default rotation at 400×300) as the animation `kind` of `frames`
/// frames frames it: its picture shrunk for the band its captions keep throughout. The band
/// is above zero here: a still PNG would be framed otherwise.
fn still_in_the_animation_s_framing(kind: &str, frames: u32) -> image::RgbaImage {
    use eulerlab::figure_format::{AnimationSpec, parse_animation_kind};
    use eulerlab::render::view3d::{Captions, animation_band};
    let o = eulerlab::input::figure_options::FigureOptions {
        size: Some("400x300".into()),
        ..Default::default()
    };
    let params = o.resolve().unwrap().params;
    let animation = AnimationSpec {
        kind: parse_animation_kind(kind).unwrap(),
        frames,
        fps: 12,
        hold: 2.0,
        loops: 0,
    };
    let band = animation_band(&params, &animation, [400, 300], 1.0);
    assert!(band > 0.02, "{kind}: its captions need room ({band})");
    let mut renderer = eulerlab::render::FigureRenderer::headless().unwrap();
    renderer.place_captions(Captions::Band(band));
    renderer.render(&params, 400, 300, 1.0).unwrap().image
}

/// Places a frame's rectangle of RGBA `pixels` at `[x, y, width, height]` over a copy of
/// `canvas`, as APNG (blending by source: every pixel replaced) and GIF (disposal keep:
/// transparent pixels let the frame before show) show it.
fn composite(
    canvas: &image::RgbaImage,
    pixels: &[u8],
    [x, y, width, height]: [u32; 4],
    see_through: bool,
) -> image::RgbaImage {
    let mut out = canvas.clone();
    let part = image::RgbaImage::from_raw(width, height, pixels.to_vec()).unwrap();
    for (px, py, p) in part.enumerate_pixels() {
        if !(see_through && p.0[3] == 0) {
            out.put_pixel(x + px, y + py, *p);
        }
    }
    out
}

/// The frames of an APNG as shown (each rectangle placed over the frame before), their
/// delays, and the number of plays.
fn apng_frames(path: &Path) -> (Vec<image::RgbaImage>, Vec<(u16, u16)>, u32) {
    let decoder = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let control = reader.info().animation_control.expect("an animated PNG");
    let (width, height) = (reader.info().width, reader.info().height);
    let mut frames = Vec::new();
    let mut delays = Vec::new();
    let mut buffer = vec![0; reader.output_buffer_size().unwrap()];
    let mut canvas = image::RgbaImage::new(width, height);
    for _ in 0..control.num_frames {
        let info = reader.next_frame(&mut buffer).unwrap();
        let fc = reader.info().frame_control.unwrap();
        assert_eq!(fc.blend_op, png::BlendOp::Source);
        delays.push((fc.delay_num, fc.delay_den));
        let rect = [fc.x_offset, fc.y_offset, fc.width, fc.height];
        canvas = composite(&canvas, &buffer[..info.buffer_size()], rect, false);
        frames.push(canvas.clone());
    }
    (frames, delays, control.num_plays)
}

/// The frames of a GIF as shown, RGBA, and their delays (hundredths of a second).
fn gif_frames(path: &Path) -> (Vec<image::RgbaImage>, Vec<u16>) {
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::RGBA);
    let mut decoder = options
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap();
    let (width, height) = (u32::from(decoder.width()), u32::from(decoder.height()));
    let mut frames = Vec::new();
    let mut delays = Vec::new();
    let mut canvas = image::RgbaImage::new(width, height);
    while let Some(frame) = decoder.read_next_frame().unwrap() {
        delays.push(frame.delay);
        let rect = [frame.left, frame.top, frame.width, frame.height].map(u32::from);
        canvas = composite(&canvas, &frame.buffer, rect, true);
        frames.push(canvas.clone());
    }
    (frames, delays)
}

/// How many pixels differ by more than `levels` in some channel.
fn pixels_off(a: &image::RgbaImage, b: &image::RgbaImage, levels: u8) -> usize {
    assert_eq!(a.dimensions(), b.dimensions());
    a.pixels()
        .zip(b.pixels())
        .filter(|(p, q)| p.0.iter().zip(q.0).any(|(x, y)| x.abs_diff(y) > levels))
        .count()
}

/// The golden images' tolerance: at most 600 pixels of a 400×300 figure off.
const TOLERANCE_PIXELS: usize = 600;

#[test]
fn apng_has_the_frames_and_delays_asked_for_and_ends_on_the_still_figure() {
    let dir = tempfile::tempdir().unwrap();
    let animation = dir.path().join("a.png");
    let size = ["--size", "400x300"];
    render(
        &[
            &[
                "render",
                "--animate",
                "construction",
                "--frames",
                "12",
                "--fps",
                "12",
                "-o",
                arg(&animation),
            ][..],
            &size,
        ]
        .concat(),
    );
    let (frames, delays, plays) = apng_frames(&animation);
    assert_eq!(frames.len(), 12);
    let (last, each) = delays.split_last().unwrap();
    assert!(each.iter().all(|d| *d == (1, 12)), "{delays:?}");
    assert_eq!(*last, (2000, 1000), "the still figure held 2 s: {delays:?}");
    assert_eq!(plays, 0, "loops for ever");
    let still = still_in_the_animation_s_framing("construction", 12);
    let off = pixels_off(frames.last().unwrap(), &still, 8);
    println!("APNG: the last frame differs from the still PNG in {off} pixels");
    assert!(off <= TOLERANCE_PIXELS, "{off} pixels off");
    assert!(
        pixels_off(&frames[0], &still, 8) > 5000,
        "the first frame is not the still one"
    );
    let params = common::png_params(&animation);
    assert_eq!(params["animation"]["kind"], "construction");
    assert_eq!(params["animation"]["frames"], 12);
}

#[test]
fn gif_has_the_frames_and_delays_asked_for_and_ends_on_the_still_figure() {
    let dir = tempfile::tempdir().unwrap();
    let animation = dir.path().join("a.gif");
    let size = ["--size", "400x300"];
    render(
        &[
            &[
                "render",
                "--animate",
                "euler-turn",
                "--frames",
                "7",
                "--fps",
                "25",
                "-o",
                arg(&animation),
            ][..],
            &size,
        ]
        .concat(),
    );
    let (frames, delays) = gif_frames(&animation);
    assert_eq!(frames.len(), 7);
    let (last, each) = delays.split_last().unwrap();
    assert!(
        each.iter().all(|d| *d == 4),
        "1/25 s is 4 hundredths: {delays:?}"
    );
    assert_eq!(*last, 200, "the still figure held 2 s");
    let still = still_in_the_animation_s_framing("euler-turn", 7);
    // A palette of 256 colours moves pale shades by a few levels.
    let off = pixels_off(frames.last().unwrap(), &still, 24);
    println!("GIF: the last frame differs from the still PNG in {off} pixels");
    assert!(off <= TOLERANCE_PIXELS, "{off} pixels off");
}

#[test]
fn every_animation_starts_from_the_unrotated_frame() {
    let dir = tempfile::tempdir().unwrap();
    let unrotated = dir.path().join("identity.png");
    // One view for all: left to itself the intrinsic reading takes the gimbal's.
    let common = [
        "--size", "400x300", "--show", "frame", "--msaa", "1", "--view", "25,20",
    ];
    render(
        &[
            &["render", "--zyz", "0,0,0", "-o", arg(&unrotated)][..],
            &common,
        ]
        .concat(),
    );
    let unrotated = image::open(&unrotated).unwrap().to_rgba8();
    for kind in [
        "construction",
        "intrinsic",
        "extrinsic",
        "readings",
        "euler-turn",
    ] {
        let path = dir.path().join(format!("{kind}.png"));
        render(
            &[
                &[
                    "render",
                    "--animate",
                    kind,
                    "--frames",
                    "3",
                    "-o",
                    arg(&path),
                ][..],
                &common,
            ]
            .concat(),
        );
        let (frames, _, _) = apng_frames(&path);
        let off = pixels_off(&frames[0], &unrotated, 8);
        println!("{kind}: the first frame differs from R = I in {off} pixels");
        assert!(off <= TOLERANCE_PIXELS, "{kind}: {off} pixels off");
        assert!(
            pixels_off(&frames[2], &unrotated, 8) > 1000,
            "{kind} moves the frame"
        );
    }
}

#[test]
fn scene_files_hold_animated_figures() {
    let run = common::render_scene(
        "size = \"200x150\"\nanimate = \"construction\"\nframes = 4\n\n[[figure]]\nname = \"apng\"\n\n[[figure]]\nname = \"gif\"\nformat = \"gif\"\nfps = 10\n\n[[figure]]\nname = \"bad\"\nformat = \"svg\"\n",
        &[],
    );
    let (out, out_dir) = (&run.output, &run.out_dir);
    assert_eq!(out.status.code(), Some(1), "one figure is bad");
    let err = stderr(out);
    assert!(
        err.contains(
            "figure 'bad' (line 13): animate: an animation is written as PNG (APNG) or GIF, not svg"
        ),
        "{err}"
    );
    let (frames, delays, _) = apng_frames(&out_dir.join("apng.png"));
    assert_eq!((frames.len(), delays[0]), (4, (1, 20)));
    let (frames, delays) = gif_frames(&out_dir.join("gif.gif"));
    assert_eq!((frames.len(), delays[0]), (4, 10));
    assert!(!out_dir.join("bad.svg").exists());
}

#[test]
fn frames_for_beamer_are_numbered_held_and_play_in_pdflatex() {
    let dir = tempfile::tempdir().unwrap();
    let args = [
        "render",
        "--animate",
        "construction",
        "--frames",
        "6",
        "--fps",
        "10",
        "--hold",
        "0.5",
        "--size",
        "200x150",
        "--frames-dir",
        "anim",
    ]
    .map(String::from);
    let out = common::eulerlab_in(dir.path(), &args);
    assert!(out.status.success(), "{}", stderr(&out));
    // Six frames, the last of them held half a second at 10 a second: 000 to 009.
    let frame = |i: u32| std::fs::read(dir.path().join(format!("anim/frame-{i:03}.png")));
    for i in 0..10 {
        let bytes = frame(i).unwrap_or_else(|e| panic!("frame {i}: {e}"));
        let image = image::load_from_memory(&bytes).unwrap();
        assert_eq!((image.width(), image.height()), (200, 150));
    }
    assert!(frame(10).is_err(), "no more");
    assert_eq!(
        frame(5).unwrap(),
        frame(9).unwrap(),
        "the hold is the still figure"
    );
    assert_ne!(frame(0).unwrap(), frame(5).unwrap());
    let player = std::fs::read_to_string(dir.path().join("anim/animation.tex")).unwrap();
    assert!(
        player.contains(
            "\\animategraphics[loop,controls,autoplay,width=\\linewidth]{10}{anim/frame-}{000}{009}"
        ),
        "{player}"
    );
    let (Some(pdflatex), Some(pdfinfo)) = (
        common::outside_tool("pdflatex", "texlive-latex-extra"),
        common::outside_tool("pdfinfo", "poppler-utils"),
    ) else {
        return;
    };
    std::fs::write(
        dir.path().join("slides.tex"),
        "\\documentclass{beamer}\n\\usepackage{animate}\n\\begin{document}\n\\begin{frame}{The construction}\n\\input{anim/animation.tex}\n\\end{frame}\n\\end{document}\n",
    )
    .unwrap();
    // The animate package settles its page on the second run.
    for _ in 0..2 {
        common::run_tool(
            pdflatex,
            &["-interaction=nonstopmode", "-halt-on-error", "slides.tex"],
            dir.path(),
        );
    }
    let info = common::stdout(&common::run_tool(pdfinfo, &["slides.pdf"], dir.path()));
    assert!(
        info.contains("JavaScript:      yes"),
        "the player's script: {info}"
    );
    assert!(
        info.lines()
            .any(|l| l.starts_with("Pages:") && l.ends_with(" 1")),
        "one slide: {info}"
    );
}
