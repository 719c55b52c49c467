//! The web page (`web/build.sh` writes it to target/web/) in a real headless Chromium, on
//! software WebGL2: it loads with no console error and shows the panel and the sphere; keys
//! and a dragged slider change the rotation; a link opens a lesson step in presenter mode,
//! gimbal lock, or reports a bad value in one line while the page goes on working; the SVG
//! download is what `render` writes for the same view, and rsvg-convert draws it; the PNG
//! download is a PNG of the view; the address bar follows the view, and Back returns to the
//! lesson step before; phones at a device scale of 3 with touch, upright and turned, show the
//! view, orbit under one finger every time and scroll the panel by a swipe that starts on a
//! slider; a browser with no WebGL gets a sentence, not a blank canvas.
//!
//! tests/data/web_probe.py drives the browser (Selenium, chromium-driver) and reports; this
//! file judges. Without Chromium, Selenium or the built page the test says why and skips
//! (and fails under EULERLAB_REQUIRE_TOOLS=1). The screenshots are kept as
//! target/figures/web-*.png.

mod common;
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Why the browser test cannot run here, if it cannot.
fn missing() -> Option<String> {
    // `outside_tool` is None where the tool is missing: that is a reason to skip.
    for (tool, package) in [
        ("chromium", "chromium"),
        ("chromedriver", "chromium-driver"),
    ] {
        if common::outside_tool(tool, package).is_none() {
            return Some(format!("{tool} is missing (apt-get install {package})"));
        }
    }
    let selenium = std::process::Command::new("python3")
        .args(["-c", "import selenium"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !selenium {
        return Some("Selenium is missing (pip install selenium)".into());
    }
    let site = root().join("target/web");
    if !site.join("index.html").exists() || !site.join("eulerlab_web_bg.wasm").exists() {
        return Some("the page is not built (bash web/build.sh writes target/web/)".into());
    }
    None
}

fn image(path: &Path) -> image::RgbaImage {
    image::open(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// What the page must show, as the window test checks the window: the panel's dark text
/// on the left, the sphere's blue-grey tint in the middle of the view.
fn assert_panel_and_view(path: &Path) {
    let image = image(path);
    assert_eq!(
        (image.width(), image.height()),
        (1280, 800),
        "{}",
        path.display()
    );
    common::assert_panel_and_sphere(&image, 380, (840, 400));
}

fn no_errors(report: &Value, step: &str) {
    let errors = report[step]["errors"].as_array().expect("errors listed");
    assert!(errors.is_empty(), "{step}: console errors {errors:?}");
}

fn angles(state: &Value) -> [f64; 3] {
    let a = state["angles_deg"].as_array().expect("angles");
    [0, 1, 2].map(|i| a[i].as_f64().unwrap())
}

fn q(state: &Value) -> [f64; 3] {
    let a = state["q"].as_array().expect("Q");
    [0, 1, 2].map(|i| a[i].as_f64().unwrap())
}

fn near(a: [f64; 3], b: [f64; 3], tolerance: f64) -> bool {
    a.iter().zip(&b).all(|(x, y)| (x - y).abs() <= tolerance)
}

#[test]
fn the_page_works_in_headless_chromium() {
    if let Some(why) = missing() {
        common::skip_or_fail(&why);
        return;
    }
    let figures = root().join("target/figures");
    std::fs::create_dir_all(&figures).unwrap();
    let out = std::process::Command::new("python3")
        .arg(root().join("tests/data/web_probe.py"))
        .arg(root().join("target/web"))
        .arg(&figures)
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "the probe failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: Value = serde_json::from_slice(&out.stdout).expect("the probe's report");

    // Opened with no link: the lecture's example, drawn on WebGL2, the panel and the sphere.
    let first = &report["default"]["state"];
    no_errors(&report, "default");
    assert_eq!(report["default"]["note"], "", "no note on a plain visit");
    assert!(near(angles(first), [30.0, 45.0, 60.0], 1e-9), "{first}");
    assert_eq!(
        first["backend"], "Gl",
        "headless Chromium gives no WebGPU adapter: {first}"
    );
    assert!(first["first_frame_ms"].as_f64().is_some(), "{first}");
    assert!(
        first["description"]
            .as_str()
            .is_some_and(|d| d.contains("θ = 45°")),
        "the view's words: {first}"
    );
    assert_panel_and_view(&figures.join("web-default.png"));
    // While the program loads the page says what it is, with a bar of the download; once
    // it runs, that line gives the view its room.
    let page = std::fs::read_to_string(root().join("web/index.html")).unwrap();
    assert!(page.contains("Loading the program"), "the loading line");
    assert_eq!(
        report["default"]["loading_hidden"], true,
        "{}",
        report["default"]
    );
    assert_eq!(
        report["default"]["loaded"].as_f64(),
        Some(1.0),
        "the bar full: {}",
        report["default"]
    );

    // Five presses of Right turn θ (the angle the arrows move first) 45° → 50°, and Q moves.
    let keyed = &report["keys"]["state"];
    no_errors(&report, "keys");
    assert!(near(angles(keyed), [30.0, 50.0, 60.0], 1e-9), "{keyed}");
    assert!(!near(q(keyed), q(first), 1e-3), "Q moves: {keyed}");
    assert!(
        keyed["description"]
            .as_str()
            .is_some_and(|d| d.contains("θ = 50°")),
        "{keyed}"
    );

    // Shift+Right orbits the camera about z by 5° and leaves the rotation alone.
    let orbited = &report["shift_key"]["state"];
    no_errors(&report, "shift_key");
    assert!(near(angles(orbited), angles(keyed), 1e-9), "{orbited}");
    let (view, before_view) = (&orbited["view"], &keyed["view"]);
    assert!(
        (view[0].as_f64().unwrap() - (before_view[0].as_f64().unwrap() + 5.0)).abs() < 1e-9,
        "Shift+Right: azimuth from {before_view} to {view}"
    );

    // θ's slider dragged to the right: θ grows, Q moves again, φ and ψ stay.
    let before = &report["drag"]["before"];
    let dragged = &report["drag"]["state"];
    no_errors(&report, "drag");
    let (a, b) = (angles(before), angles(dragged));
    assert!(b[1] > a[1] + 5.0, "θ from {} to {}", a[1], b[1]);
    assert!(
        near([a[0], a[2], 0.0], [b[0], b[2], 0.0], 1e-9),
        "{before} → {dragged}"
    );
    assert!(!near(q(dragged), q(before), 1e-3), "Q moves: {dragged}");

    // A link: step 5 in presenter mode (its dark view), gimbal lock, a bad value.
    let lesson = &report["lesson"]["state"];
    no_errors(&report, "lesson");
    assert_eq!(lesson["step"], 5, "{lesson}");
    assert_eq!(lesson["presenter"], true, "{lesson}");
    let presenter = image(&figures.join("web-lesson-5-presenter.png"));
    let dark = presenter
        .pixels()
        .filter(|p| p.0[0] < 60 && p.0[1] < 60)
        .count();
    assert!(
        dark > presenter.pixels().len() / 2,
        "presenter mode is dark: {dark} dark pixels"
    );
    let locked = &report["gimbal_lock"]["state"];
    no_errors(&report, "gimbal_lock");
    assert!(near(angles(locked), [30.0, 0.0, 60.0], 1e-9), "{locked}");
    assert!(
        locked["description"]
            .as_str()
            .is_some_and(|d| d.contains("Gimbal lock at θ = 0°")),
        "the gimbal lock caption: {locked}"
    );
    let bad = &report["bad_link"];
    let said = bad["note"].as_str().unwrap();
    assert!(
        said.contains("abc") && !said.contains('\n'),
        "one line naming the value: {said:?}"
    );
    assert!(
        near(angles(&bad["state"]), [30.0, 45.0, 60.0], 1e-9),
        "{bad}"
    );
    let after = angles(&bad["after_a_key"]);
    assert!(
        (after[1] - 46.0).abs() < 1e-9,
        "the page still works: {after:?}"
    );

    // The address bar says the view in use once it has settled, with no new history entry,
    // and a reload opens it again: the angles and the view's direction.
    let address = &report["address_bar"];
    no_errors(&report, "address_bar");
    let url = address["url"].as_str().unwrap();
    assert!(url.contains("?zyz=30,50,60&view="), "{url}");
    assert_eq!(address["history_added"], 0, "replaced, not pushed");
    let (reloaded, before) = (&address["reloaded"], &address["before"]);
    assert!(
        near(angles(reloaded), angles(before), 1e-6),
        "a reload keeps the angles: {reloaded} after {before}"
    );
    for i in 0..2 {
        let [now, was] = [reloaded, before].map(|s| s["view"][i].as_f64().unwrap());
        assert!(
            (now - was).abs() < 1e-6,
            "a reload keeps the view: {now} after {was}"
        );
    }

    // The SVG download is what `render` writes for the same view and size.
    let downloads = &report["downloads"];
    no_errors(&report, "downloads");
    let svg = PathBuf::from(downloads["svg"].as_str().expect("the SVG was downloaded"));
    let dir = tempfile::tempdir().unwrap();
    let native = rendered_as(dir.path(), "figure.svg");
    let (page_svg, render_svg) = (
        std::fs::read_to_string(&svg).unwrap(),
        std::fs::read_to_string(&native).unwrap(),
    );
    assert_eq!(
        without_provenance(&page_svg),
        without_provenance(&render_svg),
        "the page's SVG and render's differ"
    );
    if let Some(rsvg) = common::outside_tool("rsvg-convert", "librsvg2-bin") {
        let png = dir.path().join("svg.png");
        common::run_tool(
            rsvg,
            &[svg.to_str().unwrap(), "-o", png.to_str().unwrap()],
            dir.path(),
        );
        let drawn = image(&png);
        assert_eq!((drawn.width(), drawn.height()), (1600, 1200));
    }
    // The PNG download (S): the view at the panel's size, with its provenance.
    let png = PathBuf::from(downloads["png"].as_str().expect("the PNG was downloaded"));
    let picture = image(&png);
    assert_eq!((picture.width(), picture.height()), (1600, 1200));
    let colours: std::collections::HashSet<[u8; 4]> = picture.pixels().map(|p| p.0).collect();
    assert!(colours.len() > 100, "not blank: {} colours", colours.len());
    // It is the figure, on its white ground (WebGL2 once refused the copy of the 3D image
    // into the label pass: the PNG held only its labels, 99.8 % transparent), and the
    // figure `render` draws for the same view, to within the rasterisers' differences.
    let clear = picture.pixels().filter(|p| p.0[3] < 255).count();
    assert_eq!(clear, 0, "{clear} pixels not opaque");
    let native = image(&rendered_as(dir.path(), "figure.png"));
    let differing = picture
        .pixels()
        .zip(native.pixels())
        .filter(|(a, b)| a.0.iter().zip(b.0.iter()).any(|(x, y)| x.abs_diff(*y) > 48))
        .count();
    let share = differing as f64 / f64::from(picture.width() * picture.height());
    println!(
        "the page's PNG and render's: {:.3} % of pixels differ",
        share * 100.0
    );
    assert!(
        share < 0.01,
        "the page's PNG and render's differ in {:.2} % of pixels",
        share * 100.0
    );

    // A lesson step is its own history entry: Back goes to the step before.
    let back = &report["back"];
    no_errors(&report, "back");
    assert_eq!(back["stepped"]["step"], 4, "PageDown: {back}");
    assert!(
        back["url"].as_str().unwrap().ends_with("?lesson=4"),
        "{back}"
    );
    assert_eq!(back["history_added"], 1, "one entry for the step: {back}");
    assert_eq!(back["returned"]["step"], 3, "Back: {back}");
    assert!(
        back["url_returned"]
            .as_str()
            .unwrap()
            .ends_with("?lesson=3"),
        "{back}"
    );

    assert_screen_reader(&report);

    for name in ["phone", "phone-turned"] {
        assert_phone(&report, name, &figures.join(format!("web-{name}.png")));
    }

    // No WebGL, no WebGPU: a sentence where the canvas would be.
    let none = &report["no_webgl"];
    let sentence = none["note"].as_str().unwrap();
    assert!(sentence.contains("WebGPU or WebGL2"), "{none}");
    assert_eq!(none["canvas_shown"], false, "{none}");
}

/// What a screen reader is given on lesson step 1 (the browser's accessibility tree): the
/// three angle sliders named with their values and units, the step's title and text, the
/// figure's description; Tab moving the focus the tree reports from control to control;
/// and the next step, which Right turns to, said in the live region.
fn assert_screen_reader(report: &Value) {
    let reader = &report["screen_reader"];
    no_errors(report, "screen_reader");
    let tree = reader["tree"].as_array().expect("the tree");
    let with = |role: &str, name: &str| {
        tree.iter()
            .filter(|n| n["role"] == role && n["name"].as_str().is_some_and(|t| t.contains(name)))
            .collect::<Vec<_>>()
    };
    let step = &eulerlab::lesson::Lesson::built_in().steps[0];
    for (name, degrees) in ["φ", "θ", "ψ"].into_iter().zip(angles(&reader["state"])) {
        let sliders = with("slider", name);
        let [slider] = sliders.as_slice() else {
            panic!("one slider named {name}: {sliders:?}");
        };
        assert!(
            (slider["value"].as_f64().unwrap() - degrees).abs() < 1e-6,
            "{slider}"
        );
        let said = format!("{degrees:.2}°").replace('-', "−");
        assert_eq!(slider["description"], said.as_str(), "{slider}");
    }
    let text = |words: &str| {
        tree.iter().any(|n| {
            ["name", "description"]
                .iter()
                .any(|k| n[k].as_str().is_some_and(|t| t.contains(words)))
        })
    };
    assert!(text(&step.title), "the step's title {:?}", step.title);
    let opening: String = step
        .text
        .split_whitespace()
        .take(6)
        .collect::<Vec<_>>()
        .join(" ");
    assert!(text(&opening), "the step's text, from {opening:?}");
    assert!(
        text("The unit sphere with its meridians"),
        "the figure's description"
    );
    let focused = reader["focused_after_tabs"].as_array().unwrap();
    let named: Vec<&str> = focused.iter().filter_map(|n| n["name"].as_str()).collect();
    assert_eq!(
        named.len(),
        focused.len(),
        "each Tab reached a named control: {focused:?}"
    );
    let mut distinct = named.clone();
    distinct.dedup();
    assert_eq!(
        distinct.len(),
        named.len(),
        "each Tab moved the focus: {named:?}"
    );
    let heard = reader["heard"].as_str().unwrap_or_default();
    assert!(
        heard.starts_with("step 2 of "),
        "Right's news (the next step) is heard: {heard:?}"
    );
}

/// A phone at a device scale of 3 with touch (`name` in the probe's report, its screenshot
/// at `screenshot`): the canvas drawn at the screen's own pixels, the view on screen with
/// the sphere in it, one finger orbiting every time (after resting too), and on θ's slider
/// a swipe up that scrolls the panel and leaves θ, and a swipe along it that moves θ.
fn assert_phone(report: &Value, name: &str, screenshot: &Path) {
    let phone = &report[name];
    no_errors(report, name);
    let screen = &phone["screen"];
    let number = |v: &Value, i: usize| v[i].as_f64().unwrap();
    let (width, height) = (number(&screen["inner"], 0), number(&screen["inner"], 1));
    assert_eq!(screen["ratio"].as_f64(), Some(3.0), "{name}: {screen}");
    for i in 0..2 {
        let css = number(&screen["css"], i);
        let buffer = number(&screen["buffer"], i);
        assert!(
            (buffer - 3.0 * css).abs() <= 4.0,
            "{name}: the canvas draws {buffer} pixels for {css} CSS pixels at 3 to 1: {screen}"
        );
    }
    let state = &phone["state"];
    let view = [0, 1, 2, 3].map(|i| number(&state["view_rect"], i));
    assert!(
        view[0] >= 0.0 && view[1] >= 0.0 && view[2] <= width + 0.5 && view[3] <= height + 0.5,
        "{name}: the view {view:?} lies on the {width}×{height} screen"
    );
    let share = (view[2] - view[0]) * (view[3] - view[1]) / (width * height);
    assert!(
        share >= 0.45,
        "{name}: the view takes {:.0} % of the screen",
        share * 100.0
    );
    let image = image(screenshot);
    assert_eq!(
        (f64::from(image.width()), f64::from(image.height())),
        (3.0 * width, 3.0 * height),
        "{name}'s screenshot"
    );
    let pixels = |a: f64, b: f64| (3.0 * a) as u32..(3.0 * b) as u32;
    let tinted = pixels(view[1], view[3])
        .flat_map(|y| pixels(view[0], view[2]).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let [r, _, b, _] = image.get_pixel(x, y).0;
            b >= r.saturating_add(3) && b > 150
        })
        .count();
    let tint = tinted as f64 / (9.0 * (view[2] - view[0]) * (view[3] - view[1]));
    assert!(
        tint > 0.1,
        "{name}: the sphere's tint over {:.1} % of the view",
        tint * 100.0
    );
    let orbits = phone["orbits"].as_array().unwrap();
    let orbited = orbits.iter().filter(|o| o.as_bool() == Some(true)).count();
    assert_eq!(
        orbited,
        orbits.len(),
        "{name}: one finger orbited {orbited} of {} times (the last ones rest a second first): {orbits:?}",
        orbits.len()
    );
    let theta = |v: &Value| angles(v)[1];
    let rail_top = |v: &Value| v["slider_rails"][1][1].as_f64().unwrap();
    let up = &phone["swipe_up"];
    assert_eq!(
        theta(&up["state"]),
        theta(&up["before"]),
        "{name}: a swipe up on θ's slider left θ"
    );
    let scrolled = rail_top(&up["before"]) - rail_top(&up["state"]);
    assert!(
        scrolled > 40.0,
        "{name}: the swipe up scrolled the panel {scrolled} CSS px"
    );
    let along = &phone["swipe_along"];
    let moved = theta(&along["state"]) - theta(&along["before"]);
    assert!(
        moved > 5.0,
        "{name}: a swipe along θ's slider moved θ {moved}°"
    );
}

/// The page's default view as `render` writes it at the downloads' size, to `dir/name`.
fn rendered_as(dir: &Path, name: &str) -> PathBuf {
    let path = dir.join(name);
    let rendered = common::eulerlab(&[
        "render",
        "--size",
        "1600x1200",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert!(rendered.status.success(), "{}", common::stderr(&rendered));
    path
}

/// An SVG without its provenance's record of the flags as given (the page gives none; the
/// command line gave `--size`): every other line, the parameters' JSON among them, is kept.
fn without_provenance(svg: &str) -> String {
    svg.lines()
        .map(
            |line| match (line.find("\"options\":{"), line.find("},\"rotation\"")) {
                (Some(start), Some(end)) if start < end => {
                    format!("{}{}", &line[..start], &line[end + 2..])
                }
                _ => line.to_string(),
            },
        )
        .collect::<Vec<_>>()
        .join("\n")
}
