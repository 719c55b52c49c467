//! Helpers shared by the integration tests that run the `eulerlab` binary.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs `eulerlab` with these arguments.
pub fn eulerlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args(args)
        .output()
        .expect("the eulerlab binary runs")
}

pub fn stdout(output: &Output) -> String {
    String::from_utf8_lossy(&output.stdout).into_owned()
}

pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Asserts that a run failed as bad input must: status 2, exactly one line on stderr that
/// contains `needle`, nothing on stdout, no panic.
pub fn assert_bad_input(args: &[&str], needle: &str) {
    let out = eulerlab(args);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
    assert_eq!(err.lines().count(), 1, "{args:?}: one line, got {err:?}");
    assert!(err.contains(needle), "{args:?}: {err:?} lacks {needle:?}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

/// Splits a command line as a POSIX shell would (quotes included).
pub fn shell_words(line: &str) -> Vec<String> {
    shlex::split(line).unwrap_or_else(|| panic!("not a shell command line: {line}"))
}

/// A documentation file of the crate (`README.md`, `docs/guide.md`), as it is now on disk.
pub fn doc(path: &str) -> String {
    let full = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{}: {e}", full.display()))
}

/// The lines of a Markdown text that are not inside a fenced code block, with their numbers
/// (from 1).
pub fn prose_lines(text: &str) -> Vec<(usize, &str)> {
    let mut in_code = false;
    let mut lines = Vec::new();
    for (i, line) in text.lines().enumerate() {
        if line.starts_with("```") {
            in_code = !in_code;
        } else if !in_code {
            lines.push((i + 1, line));
        }
    }
    lines
}

/// The section of a Markdown text under the heading that begins with `heading` (`## Figures
/// for LaTeX notes`), heading included, up to the next heading of its level or above
/// (subsections are part of it). Panics, naming `path`, where there is no such heading.
pub fn section<'a>(text: &'a str, heading: &str, path: &str) -> &'a str {
    let level = heading.chars().take_while(|c| *c == '#').count();
    let prose = prose_lines(text);
    let (start_line, _) = *prose
        .iter()
        .find(|(_, l)| l.starts_with(heading))
        .unwrap_or_else(|| panic!("{path} has no heading {heading:?}"));
    let end_line = prose
        .iter()
        .filter(|(n, _)| *n > start_line)
        .find(|(_, l)| {
            let hashes = l.chars().take_while(|c| *c == '#').count();
            (1..=level).contains(&hashes) && l[hashes..].starts_with(' ')
        })
        .map(|(n, _)| *n);
    let offset = |line: usize| -> usize { text.lines().take(line - 1).map(|l| l.len() + 1).sum() };
    let start = offset(start_line);
    let end = end_line.map_or(text.len(), offset);
    &text[start..end]
}

/// One `$ eulerlab …` command of a `console` block, with what the block shows after it
/// (up to the next command or the block's end): what a terminal shows of the run.
#[derive(Clone, Debug)]
pub struct Example {
    /// Where it is written: the file and the command's line.
    pub place: String,
    pub args: Vec<String>,
    pub shown: String,
}

/// The `$ eulerlab …` commands of the `console` blocks of the documentation file at `path`
/// (relative to the crate: `README.md`, `docs/guide.md`), with the output shown after each.
pub fn console_examples(path: &str) -> Vec<Example> {
    let text = doc(path);
    let mut examples: Vec<Example> = Vec::new();
    let mut in_console = false;
    for (i, line) in text.lines().enumerate() {
        if line.starts_with("```console") {
            in_console = true;
        } else if line.starts_with("```") {
            in_console = false;
        } else if in_console {
            if let Some(command) = line.strip_prefix("$ eulerlab ") {
                examples.push(Example {
                    place: format!("{path}:{}", i + 1),
                    args: shell_words(command),
                    shown: String::new(),
                });
            } else if let Some(example) = examples.last_mut() {
                example.shown.push_str(line);
                example.shown.push('\n');
            }
        }
    }
    examples
}

/// An outside program the test checks its output with (rsvg-convert, pdflatex, …): its
/// name when it is on the PATH. When it is missing the test says why and skips, unless
/// `EULERLAB_REQUIRE_TOOLS=1` (as CI sets it), where a missing tool fails the test.
pub fn outside_tool(name: &str, package: &str) -> Option<&'static str> {
    let found = std::process::Command::new("sh")
        .args(["-c", &format!("command -v {name}")])
        .output()
        .is_ok_and(|o| o.status.success());
    if found {
        return Some(Box::leak(name.to_string().into_boxed_str()));
    }
    skip_or_fail(&format!("{name} is missing (apt-get install {package})"));
    None
}

/// Whether a missing outside program fails the test (`EULERLAB_REQUIRE_TOOLS=1`, as CI sets
/// it) rather than skips it.
pub fn tools_required() -> bool {
    std::env::var("EULERLAB_REQUIRE_TOOLS").is_ok_and(|v| v == "1")
}

/// Says why a test cannot run and skips it, or fails where the tools are required.
pub fn skip_or_fail(why: &str) {
    assert!(!tools_required(), "{why}, and EULERLAB_REQUIRE_TOOLS=1");
    println!("skipped: {why}");
}

/// Runs an outside program and asserts that it succeeded.
pub fn run_tool(program: &str, args: &[&str], dir: &std::path::Path) -> Output {
    let out = Command::new(program)
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap_or_else(|e| panic!("{program} runs: {e}"));
    assert!(
        out.status.success(),
        "{program} {args:?} failed: {}{}",
        stdout(&out),
        stderr(&out)
    );
    out
}

/// A scene file's figures rendered into a fresh folder: `scene.toml` holding `text`, the
/// figures in `out/`, with these environment variables set.
pub struct SceneRun {
    pub dir: tempfile::TempDir,
    pub out_dir: std::path::PathBuf,
    pub output: Output,
}

pub fn render_scene(text: &str, envs: &[(&str, &str)]) -> SceneRun {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.toml");
    std::fs::write(&scene, text).unwrap();
    let out_dir = dir.path().join("out");
    let output = Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args(["render", "--scene"])
        .arg(&scene)
        .arg("--out-dir")
        .arg(&out_dir)
        .envs(envs.iter().copied())
        .output()
        .expect("the eulerlab binary runs");
    SceneRun {
        dir,
        out_dir,
        output,
    }
}

/// Runs `eulerlab` with these arguments in `dir`.
pub fn eulerlab_in(dir: &std::path::Path, args: &[String]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the eulerlab binary runs")
}

/// The parameters a PNG (or APNG) carries in its `eulerlab:params` chunk.
pub fn png_params(path: &std::path::Path) -> serde_json::Value {
    let bytes = std::fs::read(path).unwrap();
    let chunks = eulerlab::export::png::read_text_chunks(&bytes).unwrap();
    let (_, params) = chunks
        .iter()
        .find(|(k, _)| k == "eulerlab:params")
        .expect("an eulerlab:params chunk");
    serde_json::from_str(params).unwrap()
}

/// Opens the real window (`command` runs eulerlab, directly or under xvfb-run) on `backend`
/// (as `WGPU_BACKEND` names it) at `size` with the `view` flags `args`, lets it draw `frames`
/// frames and save its screenshot to `png`; checks that it drew on `backend`. The
/// screenshot's `eulerlab:params`.
pub fn window_screenshot(
    mut command: Command,
    backend: &str,
    args: &[&str],
    size: (u32, u32),
    frames: u32,
    png: &std::path::Path,
) -> serde_json::Value {
    let out = command
        .env("WGPU_BACKEND", backend)
        .args(["view", "--zyz", "30,45,60"])
        .args(args)
        .args(["--window-size", &format!("{}x{}", size.0, size.1)])
        .args(["--exit-after-frames", &frames.to_string(), "--screenshot"])
        .arg(png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "the window on {backend} {args:?} (DISPLAY={:?}): {}",
        std::env::var("DISPLAY"),
        String::from_utf8_lossy(&out.stderr)
    );
    let params = png_params(png);
    let adapter = params["adapter"].as_str().unwrap().to_lowercase();
    assert!(
        adapter.ends_with(backend),
        "asked for {backend}, drew on {adapter}"
    );
    params
}

/// The roles of the controls a student operates, for the tests that walk the panel's
/// AccessKit tree (names, Tab, the presenter's panel).
pub const CONTROLS: [egui::accesskit::Role; 7] = [
    egui::accesskit::Role::Button,
    egui::accesskit::Role::Slider,
    egui::accesskit::Role::TextInput,
    egui::accesskit::Role::CheckBox,
    egui::accesskit::Role::ComboBox,
    egui::accesskit::Role::SpinButton,
    egui::accesskit::Role::RadioButton,
];

/// Whether the panel shows a text containing `text`, read as a screen reader reads it (the
/// readouts' non-breaking spaces, which keep their parts whole, as spaces).
pub fn shows<State>(harness: &egui_kittest::Harness<'_, State>, text: &str) -> bool {
    use egui_kittest::kittest::{NodeT, Queryable};
    harness.query_all_by_label_contains("").any(|node| {
        let node = node.accesskit_node();
        // A label keeps its text in its value (AccessKit's way), other widgets in the label.
        let words = if node.role() == egui::accesskit::Role::Label {
            node.value()
        } else {
            node.label()
        };
        words.is_some_and(|words| words.replace('\u{a0}', " ").contains(text))
    })
}

/// What a picture of the window or the web page must show: not blank, the panel's dark text
/// in its first `panel_width` columns, and the sphere's translucent blue-grey tint around
/// `centre` (the view's middle), not the background: at the centre or, where a body sits
/// there, around it.
pub fn assert_panel_and_sphere(image: &image::RgbaImage, panel_width: u32, centre: (u32, u32)) {
    let distinct: std::collections::HashSet<[u8; 4]> = image.pixels().map(|p| p.0).collect();
    assert!(
        distinct.len() > 200,
        "not blank: {} colours",
        distinct.len()
    );
    let height = image.height();
    let dark_in_panel = (0..panel_width)
        .flat_map(|x| (0..height).map(move |y| (x, y)))
        .filter(|&(x, y)| image.get_pixel(x, y).0[0] < 90)
        .count();
    assert!(
        dark_in_panel > 500,
        "panel text: {dark_in_panel} dark pixels"
    );
    let (x, y) = centre;
    let around = [
        (x, y),
        (x, y - 100),
        (x - 100, y),
        (x + 100, y),
        (x, y + 100),
    ];
    let tinted: Vec<[u8; 4]> = around
        .iter()
        .map(|&(x, y)| image.get_pixel(x, y).0)
        .collect();
    assert!(
        tinted.iter().filter(|p| p[2] >= p[0] + 3).count() >= 2,
        "sphere tint (blue over red) in the view's middle: {tinted:?}"
    );
}

/// A PDF string object at the start of `text` (`<FEFF…>` in hex or `(…)` literal), decoded:
/// UTF-16BE after a byte order mark, else PDFDocEncoding (ASCII here).
pub fn pdf_string(text: &str) -> String {
    let bytes: Vec<u8> = if let Some(hex) = text.strip_prefix('<') {
        let hex: String = hex[..hex.find('>').expect("a closed hex string")]
            .chars()
            .filter(|c| !c.is_whitespace())
            .collect();
        (0..hex.len())
            .step_by(2)
            .map(|i| u8::from_str_radix(&hex[i..(i + 2).min(hex.len())], 16).unwrap())
            .collect()
    } else if let Some(literal) = text.strip_prefix('(') {
        let mut out = Vec::new();
        let mut chars = literal.bytes();
        while let Some(b) = chars.next() {
            match b {
                b')' => break,
                b'\\' => out.push(chars.next().expect("an escape")),
                _ => out.push(b),
            }
        }
        out
    } else {
        panic!("not a PDF string: {}", &text[..text.len().min(40)]);
    };
    match bytes.strip_prefix(&[0xFE, 0xFF]) {
        Some(utf16) => {
            let units: Vec<u16> = utf16
                .chunks(2)
                .map(|c| u16::from_be_bytes([c[0], c[1]]))
                .collect();
            String::from_utf16(&units).expect("UTF-16")
        }
        None => bytes.iter().map(|&b| char::from(b)).collect(),
    }
}

/// A node's name as a screen reader has it: its label, or the text of the nodes that label
/// it (a slider is labelled by its text).
pub fn name_in(update: &egui::accesskit::TreeUpdate, node: &egui::accesskit::Node) -> String {
    if let Some(label) = node.label() {
        return label.to_string();
    }
    node.labelled_by()
        .iter()
        .filter_map(|id| update.nodes.iter().find(|(n, _)| n == id))
        .filter_map(|(_, n)| n.label().or(n.value()))
        .collect::<Vec<_>>()
        .join(" ")
}

/// The node of `role` whose name starts with `name`, in a frame's AccessKit tree.
pub fn node_named<'a>(
    update: &'a egui::accesskit::TreeUpdate,
    role: egui::accesskit::Role,
    name: &str,
) -> Option<(egui::accesskit::NodeId, &'a egui::accesskit::Node)> {
    update
        .nodes
        .iter()
        .find(|(_, n)| n.role() == role && name_in(update, n).starts_with(name))
        .map(|(id, n)| (*id, n))
}

/// One frame of the studio on a screen of `size` points, with these input events; its whole
/// AccessKit tree.
pub fn studio_frame(
    studio: &mut eulerlab::app::Studio,
    size: [f32; 2],
    events: Vec<egui::Event>,
) -> egui::accesskit::TreeUpdate {
    let size = egui::vec2(size[0], size[1]);
    let input = egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
        events,
        ..Default::default()
    };
    let mut frame = studio.run_ui(input, [size.x as u32, size.y as u32]);
    frame
        .platform_output
        .accesskit_update
        .take()
        .expect("a tree each frame while AccessKit is on")
}
