//! `eulerlab render` run as a user runs it: PNGs of the right size with their provenance,
//! annotations, scene-file batches, and every bad input with one line, a non-zero status and
//! no file left behind.

mod common;
use common::{assert_bad_input, eulerlab, stderr};
use std::path::Path;

fn arg(path: &Path) -> &str {
    path.to_str().unwrap()
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn renders_a_png_with_its_provenance() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("fig.png");
    let json = dir.path().join("fig.json");
    let out = eulerlab(&[
        "render",
        "--zyz",
        "30,45,60",
        "-o",
        arg(&png),
        "--size",
        "320x240",
        "--scale",
        "2",
        "--annotations",
        arg(&json),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let bytes = std::fs::read(&png).unwrap();
    let image = image::load_from_memory(&bytes).unwrap();
    assert_eq!((image.width(), image.height()), (640, 480));
    let chunks = eulerlab::export::png::read_text_chunks(&bytes).unwrap();
    assert!(
        chunks
            .iter()
            .any(|(k, v)| k == "Software" && v.starts_with("eulerlab "))
    );
    let params = common::png_params(&png);
    assert_eq!(params["options"]["zyz"], "30,45,60");
    assert_eq!(params["size"], serde_json::json!([640, 480]));
    let annotations: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&json).unwrap()).unwrap();
    assert_eq!(annotations["width"], 640);
    for name in ["origin", "N", "Q", "k+", "k-", "x", "y", "z", "n", "o", "a"] {
        let p = &annotations["points"][name];
        assert!(
            p["pixel"][0].is_f64() && p["visible"].is_boolean(),
            "{name}"
        );
    }
    assert_eq!(files_in(dir.path()), ["fig.json", "fig.png"]);
}

#[test]
fn transparent_background_is_transparent() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("t.png");
    let out = eulerlab(&[
        "render",
        "-o",
        arg(&png),
        "--size",
        "200x150",
        "--background",
        "transparent",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let image = image::open(&png).unwrap().to_rgba8();
    assert_eq!(image.get_pixel(0, 0).0[3], 0);
    assert_eq!(
        image.get_pixel(100, 80).0[3],
        255,
        "the sphere's middle is covered"
    );
}

#[test]
fn bad_input_gets_one_line_a_status_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let png = dir.path().join("x.png");
    let out = arg(&png);
    let cases: &[(&[&str], &str)] = &[
        (&["render"], "render needs -o OUT.png"),
        (
            &["render", "-o", out, "--size", "0x600"],
            "--size: '0x600' has a zero side",
        ),
        (
            &["render", "-o", out, "--size", "800by600"],
            "--size: '800by600' is not WIDTHxHEIGHT",
        ),
        (
            &["render", "-o", out, "--size", "100000x100"],
            "over this GPU's limit",
        ),
        (&["render", "-o", out, "--scale", "-1"], "--scale"),
        (&["render", "-o", out, "--view", "10"], "--view"),
        (&["render", "-o", out, "--distance", "0.5"], "--distance"),
        (&["render", "-o", out, "--fov", "0"], "--fov"),
        (
            &["render", "-o", out, "--show", "sphere,ghost"],
            "--show: unknown element 'ghost'",
        ),
        (
            &["render", "-o", out, "--hide", "ghost"],
            "--hide: unknown element 'ghost'",
        ),
        (
            &["render", "-o", out, "--background", "pink"],
            "unknown background 'pink'",
        ),
        (
            &["render", "-o", out, "--zyz", "1,2"],
            "--zyz: expected 3 numbers",
        ),
        (
            &["render", "-o", out, "--matrix", "1 0 0; 0 1 0; 0 0 -1"],
            "reflection",
        ),
        (
            &["render", "-o", "/nonexistent-dir/x.png"],
            "'/nonexistent-dir' does not exist",
        ),
        (&["render", "-o", arg(dir.path())], "not a file name"),
        (
            &["render", "--scene", "/nonexistent.toml"],
            "cannot read scene file '/nonexistent.toml'",
        ),
        (&["render", "--out-dir", "x"], "--scene"),
        (
            &["render", "-o", out, "--view", "25,1e308"],
            "--view: 1e308 is out of range",
        ),
        (
            &[
                "render",
                "-o",
                out,
                "--show",
                "sphere,frame",
                "--hide",
                "fram",
            ],
            "--hide: unknown element 'fram'",
        ),
        (
            &[
                "render",
                "-o",
                out,
                "--zyz",
                &format!("1,2,{}", "9".repeat(400)),
            ],
            "(400 characters)",
        ),
    ];
    for (args, needle) in cases {
        assert_bad_input(args, needle);
    }
    assert!(
        files_in(dir.path()).is_empty(),
        "{:?}",
        files_in(dir.path())
    );
}

/// How far N is drawn above the origin, in pixels, from the figure's annotations.
fn pixels_from_origin_to_n(dir: &Path, extra: &[&str]) -> f64 {
    let png = dir.join("n.png");
    let json = dir.join("n.json");
    let mut args = vec![
        "render",
        "-o",
        arg(&png),
        "--annotations",
        arg(&json),
        "--size",
        "200x200",
    ];
    args.extend_from_slice(extra);
    let out = eulerlab(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    let notes: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let y = |name: &str| notes["points"][name]["pixel"][1].as_f64().unwrap();
    y("origin") - y("N")
}

/// With --ortho, --fov still says how much is framed (what a perspective camera with that
/// field of view frames at the origin), as --help says: half the field of view, about
/// twice the picture.
#[test]
fn the_field_of_view_frames_an_orthographic_view_too() {
    let dir = tempfile::tempdir().unwrap();
    let seen_with = |fov: &str| {
        pixels_from_origin_to_n(dir.path(), &["--ortho", "--fov", fov, "--view", "0,0"])
    };
    let ratio = seen_with("13.5") / seen_with("27");
    let expected = 13.5f64.to_radians().tan() / 6.75f64.to_radians().tan();
    assert!(
        (ratio - expected).abs() < 1e-6,
        "{ratio} against {expected}"
    );
}

#[test]
fn malformed_scene_file_names_the_line() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("bad.toml");
    std::fs::write(&scene, "size = \"100x100\"\n\n[[figure]\nname = \"a\"\n").unwrap();
    assert_bad_input(
        &[
            "render",
            "--scene",
            arg(&scene),
            "--out-dir",
            arg(dir.path()),
        ],
        "bad.toml line 3:",
    );
}

#[test]
fn a_bad_figure_fails_alone() {
    let run = common::render_scene(
        "size = \"160x120\"\n\n[[figure]]\nname = \"good\"\nzyz = \"10,20,30\"\nannotations = true\n\n[[figure]]\nname = \"bad\"\nzyz = \"10,20\"\n\n[[figure]]\nname = \"also-good\"\nhide = \"grid\"\n",
        &[],
    );
    let (out, out_dir) = (run.output, run.out_dir.clone());
    assert_eq!(out.status.code(), Some(1));
    let err = stderr(&out);
    assert!(
        err.contains("figure 'bad' (line 8): zyz: expected 3 numbers"),
        "{err}"
    );
    assert!(err.contains("1 of 3 figures failed"), "{err}");
    assert_eq!(
        files_in(&out_dir),
        ["also-good.png", "good.json", "good.png"]
    );
}

#[test]
fn the_lecture_scene_file_renders() {
    let dir = tempfile::tempdir().unwrap();
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/scenes/lecture.toml");
    let out = eulerlab(&[
        "render",
        "--scene",
        scene,
        "--out-dir",
        arg(dir.path()),
        "--size",
        "200x150",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let files = files_in(dir.path());
    for name in [
        "figure-1-north-pole",
        "figure-2-euler-axis",
        "zyz-decomposition",
        "tait-bryan",
        "gimbal-lock",
        "half-turn",
    ] {
        assert!(files.contains(&format!("{name}.png")), "{name}: {files:?}");
        let image = image::open(dir.path().join(format!("{name}.png"))).unwrap();
        assert_eq!((image.width(), image.height()), (200, 150));
    }
}

/// The `eulerlab render …` lines of the README's and the manual's `sh` blocks (those of
/// `console` blocks, `$ eulerlab render …`, are run by `tests/docs.rs`).
#[test]
fn the_docs_render_examples_work() {
    let docs = common::doc("README.md") + &common::doc("docs/guide.md");
    let commands: Vec<Vec<String>> = docs
        .lines()
        .filter_map(|l| l.strip_prefix("eulerlab render "))
        .filter(|l| !l.contains('[')) // the synopsis, not an example
        .map(common::shell_words)
        .collect();
    assert!(
        commands.len() >= 8,
        "render examples in README.md and docs/guide.md: {}",
        commands.len()
    );
    for args in commands {
        let dir = tempfile::tempdir().unwrap();
        let mut all = vec!["render".to_string()];
        all.extend(args.iter().cloned());
        let out = common::eulerlab_in(dir.path(), &all);
        assert!(out.status.success(), "{args:?}: {}", stderr(&out));
        // What it writes: -o FILE, or --frames-dir DIR's frames and their player.
        let written = |flag: &str| args.iter().skip_while(|a| *a != flag).nth(1);
        let file = match (written("-o"), written("--frames-dir")) {
            (Some(file), _) => dir.path().join(file),
            (None, Some(frames)) => dir.path().join(frames).join("animation.tex"),
            (None, None) => panic!("{args:?} writes neither -o FILE nor --frames-dir DIR"),
        };
        assert!(file.is_file(), "{args:?} wrote {}", file.display());
    }
}

/// The program starts itself again with glibc's huge-page tunable (`eulerlab::huge_pages`)
/// and its own arguments: seen in its environment while it renders a batch, which then
/// succeeds as ever. (glibc rewrites that variable in place where it holds several
/// tunables, so that the user's are kept is tested on `tunables_with_huge_pages`.)
#[cfg(all(target_os = "linux", target_env = "gnu"))]
#[test]
fn the_program_runs_with_huge_pages_asked_of_glibc() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("batch.toml");
    let figures: String = (0..40)
        .map(|i| format!("\n[[figure]]\nname = \"f{i:02}\"\nzyz = \"{i},20,30\"\n"))
        .collect();
    std::fs::write(&scene, format!("size = \"64x48\"\n{figures}")).unwrap();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_eulerlab"))
        .args([
            "render",
            "--scene",
            arg(&scene),
            "--out-dir",
            arg(dir.path()),
        ])
        .env_remove("GLIBC_TUNABLES")
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let environ = format!("/proc/{}/environ", child.id());
    let tunables_of = |bytes: &[u8]| {
        bytes
            .split(|&b| b == 0)
            .find_map(|entry| entry.strip_prefix(b"GLIBC_TUNABLES="))
            .map(|v| String::from_utf8_lossy(v).into_owned())
    };
    let mut seen = None;
    while child.try_wait().unwrap().is_none() {
        let now = std::fs::read(&environ).ok().and_then(|b| tunables_of(&b));
        if now.as_ref().is_some_and(|v| v.contains("hugetlb")) {
            seen = now;
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    assert!(child.wait().unwrap().success());
    assert_eq!(seen.as_deref(), Some("glibc.malloc.hugetlb=1"));
    assert_eq!(files_in(dir.path()).len(), 41, "40 figures and the scene");
}
