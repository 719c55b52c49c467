//! The PNG against the rasterised SVG of the same figure (rsvg-convert): inside every stroke
//! of the SVG (a pixel whose neighbourhood is all in the stroke's colour), the PNG has no
//! pixel in the colour of what lies behind the stroke (the background, or the sphere there:
//! a sphere-only PNG of the same view), such as a speck where two lines at one depth fight,
//! or an arrowhead dimmed by the sphere that the SVG paints in front of it; and the named
//! points' markers are whole (their centre disc dark) in both. Over the lecture's figures,
//! the gimbal and the interpolation, at 400×300 and 800×600, labels left out (their text is
//! set apart by each format). Run on one backend at a time: `WGPU_BACKEND=gl` or `vulkan`.

mod common;
use common::{eulerlab, outside_tool, stderr};
use std::path::{Path, PathBuf};

type Rgb = [f64; 3];

fn load(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// A pixel composited over white (the figures' background), as 0–255 floats.
fn over_white(image: &image::RgbaImage, x: u32, y: u32) -> Rgb {
    let [r, g, b, a] = image.get_pixel(x, y).0.map(f64::from);
    let a = a / 255.0;
    [r, g, b].map(|c| c * a + 255.0 * (1.0 - a))
}

fn distance(a: Rgb, b: Rgb) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// An SVG pixel counts as inside a stroke when all its 8 neighbours are within this of its
/// colour in every channel…
const SAME_COLOUR: f64 = 8.0;
/// … and its colour lies this far (RGB distance) from what is behind the stroke.
const STROKE_CONTRAST: f64 = 60.0;
/// A PNG pixel there is in the backdrop's colour when it lies less than this share of the
/// way from the backdrop to the SVG's colour.
const BACKDROP_SHARE: f64 = 0.5;
/// A marker's centre disc (radius in pixels at scale 1; the markers are 5 across) is dark:
/// every channel below this.
const MARKER_DISC: f64 = 2.5;
const DARK: f64 = 110.0;

/// What one figure was checked for.
#[derive(Default)]
struct Counts {
    inside: usize,
    backdrop_coloured: usize,
    markers: usize,
    broken_markers: Vec<String>,
}

/// `png` against `svg` (rasterised, composited over white), `backdrop` the same view with
/// only the sphere; `points` the named points' pixels that the sphere does not hide.
fn compare(
    png: &image::RgbaImage,
    svg: &image::RgbaImage,
    backdrop: &image::RgbaImage,
    points: &[(String, [f64; 2])],
) -> Counts {
    assert_eq!(png.dimensions(), svg.dimensions());
    assert_eq!(png.dimensions(), backdrop.dimensions());
    let (w, h) = png.dimensions();
    let mut counts = Counts::default();
    for y in 1..h - 1 {
        for x in 1..w - 1 {
            let s = over_white(svg, x, y);
            let behind = over_white(backdrop, x, y);
            let contrast = distance(s, behind);
            if contrast < STROKE_CONTRAST {
                continue;
            }
            let uniform = (-1..=1).all(|dy: i32| {
                (-1..=1).all(|dx: i32| {
                    let n = over_white(svg, x.wrapping_add_signed(dx), y.wrapping_add_signed(dy));
                    n.iter().zip(s).all(|(p, q)| (p - q).abs() <= SAME_COLOUR)
                })
            });
            if !uniform {
                continue;
            }
            counts.inside += 1;
            let p = over_white(png, x, y);
            if distance(p, behind) < BACKDROP_SHARE * contrast {
                counts.backdrop_coloured += 1;
                if counts.backdrop_coloured <= 5 {
                    eprintln!("    ({x}, {y}): PNG {p:?}, SVG {s:?}, behind {behind:?}");
                }
            }
        }
    }
    for (name, [px, py]) in points {
        let disc = |image: &image::RgbaImage| {
            let mut dark = true;
            let r = MARKER_DISC.ceil() as i64;
            for dy in -r..=r {
                for dx in -r..=r {
                    let (x, y) = (px.floor() as i64 + dx, py.floor() as i64 + dy);
                    let d = ((x as f64 + 0.5 - px).powi(2) + (y as f64 + 0.5 - py).powi(2)).sqrt();
                    if d > MARKER_DISC || x < 0 || y < 0 || x >= w as i64 || y >= h as i64 {
                        continue;
                    }
                    let c = over_white(image, x as u32, y as u32);
                    dark &= c.iter().all(|v| *v < DARK);
                }
            }
            dark
        };
        // A point with an ink marker in the SVG (N and Q where shown; the SVG paints them
        // over every stroke): whole in the PNG too.
        if disc(svg) {
            counts.markers += 1;
            if !disc(png) {
                counts.broken_markers.push(name.clone());
            }
        }
    }
    counts
}

/// The named points the sphere does not hide, from an annotations file.
fn visible_points(json: &Path) -> Vec<(String, [f64; 2])> {
    let text = std::fs::read(json).unwrap_or_else(|e| panic!("{}: {e}", json.display()));
    let value: serde_json::Value = serde_json::from_slice(&text).unwrap();
    let points = value["points"].as_object().expect("points");
    points
        .iter()
        .filter(|(_, p)| p["visible"].as_bool() == Some(true))
        .map(|(name, p)| {
            let at = |i: usize| p["pixel"][i].as_f64().unwrap();
            (name.clone(), [at(0), at(1)])
        })
        .collect()
}

fn run(args: &[&str]) {
    let out = eulerlab(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
}

fn rasterise(rsvg: &str, svg: &Path) -> image::RgbaImage {
    let png = svg.with_extension("svg.png");
    let out = std::process::Command::new(rsvg)
        .arg(svg)
        .arg("-o")
        .arg(&png)
        .output()
        .expect("rsvg-convert runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    load(&png)
}

/// A figure: its name, and the flags that draw it (without labels); `show` the elements
/// it shows, or None for a figure of the lecture's scene file.
struct Figure {
    name: String,
    png: PathBuf,
    svg: PathBuf,
    backdrop: PathBuf,
    json: PathBuf,
}

/// Renders the lecture's scene file at `size` into `dir`: PNGs, SVGs and sphere-only PNGs,
/// with the annotations of every figure.
fn lecture(dir: &Path, size: &str) -> Vec<Figure> {
    let scene = std::fs::read_to_string("assets/scenes/lecture.toml").unwrap();
    let scene = scene.replacen("annotations = false", "annotations = true", 1);
    let file = dir.join("lecture.toml");
    std::fs::write(&file, scene).unwrap();
    let file = file.to_str().unwrap();
    let out = |kind: &str| {
        let d = dir.join(kind);
        std::fs::create_dir_all(&d).unwrap();
        d
    };
    let (png, svg, backdrop) = (out("png"), out("svg"), out("backdrop"));
    let common = ["render", "--scene", file, "--size", size];
    let flags = |extra: &[&str], to: &Path| {
        let mut args: Vec<&str> = common.to_vec();
        args.extend(["--out-dir", to.to_str().unwrap()]);
        args.extend(extra);
        run(&args);
    };
    flags(&["--hide", "labels"], &png);
    flags(&["--hide", "labels", "--format", "svg"], &svg);
    flags(&["--show", "sphere"], &backdrop);
    let mut figures = Vec::new();
    for entry in std::fs::read_dir(&png).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "png") {
            let name = path.file_stem().unwrap().to_str().unwrap().to_string();
            figures.push(Figure {
                png: path.clone(),
                svg: svg.join(format!("{name}.svg")),
                backdrop: backdrop.join(format!("{name}.png")),
                json: png.join(format!("{name}.json")),
                name: format!("lecture {name}"),
            });
        }
    }
    figures.sort_by(|a, b| a.name.cmp(&b.name));
    figures
}

/// One figure drawn by these flags (with `show`, its elements) at `size` into `dir`.
fn single(dir: &Path, name: &str, size: &str, flags: &[&str], view: &[&str], show: &str) -> Figure {
    let path = |ext: &str| dir.join(format!("{name}.{ext}"));
    let figure = Figure {
        name: name.to_string(),
        png: path("png"),
        svg: path("svg"),
        backdrop: path("backdrop.png"),
        json: path("json"),
    };
    for (out, shown, flags) in [
        (&figure.png, show, flags),
        (&figure.svg, show, flags),
        // (The interpolation's ends would show it.)
        (&figure.backdrop, "sphere", &[][..]),
    ] {
        let mut args = vec!["render", "--size", size, "--show", shown];
        args.extend(flags);
        args.extend(view);
        args.extend(["-o", out.to_str().unwrap()]);
        args.extend(["--annotations", figure.json.to_str().unwrap()]);
        run(&args);
    }
    figure
}

#[test]
fn inside_every_stroke_of_the_svg_the_png_shows_the_stroke_and_markers_are_whole() {
    let Some(rsvg) = outside_tool("rsvg-convert", "librsvg2-bin") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    let (mut inside, mut markers) = (0, 0);
    for size in ["400x300", "800x600"] {
        let at = dir.path().join(size);
        std::fs::create_dir_all(&at).unwrap();
        let mut figures = lecture(&at, size);
        figures.push(single(
            &at,
            "gimbal",
            size,
            &["--zyz", "30,45,60"],
            &[],
            "sphere,axes,frame,gimbal",
        ));
        figures.push(single(
            &at,
            "gimbal-side",
            size,
            &["--zyz", "30,45,60"],
            &["--view", "65,22"],
            "sphere,axes,frame,gimbal,pole,q",
        ));
        figures.push(single(
            &at,
            "interpolation",
            size,
            &["--from", "ZYZ:10,20,30", "--to", "ZYZ:200,120,300"],
            &[],
            "sphere,grid,axes,interpolation,pole,q",
        ));
        for figure in figures {
            let counts = compare(
                &load(&figure.png),
                &rasterise(rsvg, &figure.svg),
                &load(&figure.backdrop),
                &visible_points(&figure.json),
            );
            eprintln!(
                "{size} {}: {} of {} stroke pixels in the backdrop's colour; {} markers, broken {:?}",
                figure.name,
                counts.backdrop_coloured,
                counts.inside,
                counts.markers,
                counts.broken_markers
            );
            inside += counts.inside;
            markers += counts.markers;
            if counts.backdrop_coloured > 0 || !counts.broken_markers.is_empty() {
                failures.push(format!(
                    "{size} {}: {} of {} stroke pixels in the backdrop's colour; broken markers {:?}",
                    figure.name, counts.backdrop_coloured, counts.inside, counts.broken_markers
                ));
            }
        }
    }
    assert!(inside > 10_000, "strokes to look inside: {inside}");
    assert!(markers >= 10, "markers checked: {markers}");
    assert!(failures.is_empty(), "{failures:#?}");
}
