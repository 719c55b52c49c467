//! The command line: clap definitions, and the dispatch of each subcommand to the library.
#![cfg_attr(target_arch = "wasm32", allow(dead_code, unused_imports))]

use crate::convert::ConvertReport;
use crate::export::atomic::check_writable;
use crate::export::batch::render_batch;
use crate::export::figure::{Destination, LazyRenderer, render_figure};
use crate::figure_format::OutputFormat;
use crate::input::figure_options::FigureOptions;
use crate::input::rotation::{AngleUnit, RotationArgs};
use crate::input::{Origin, SceneFile};
use crate::math::Sequence;
use crate::render::FigureRenderer;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

/// A failure and the exit status it earns: 2 for bad usage or input, 1 for anything else.
#[derive(Debug)]
pub struct Failure {
    pub code: u8,
    pub error: anyhow::Error,
}

impl Failure {
    /// Bad usage or input (exit status 2).
    pub fn input(error: impl Into<anyhow::Error>) -> Failure {
        Failure {
            code: 2,
            error: error.into(),
        }
    }

    /// The program could not do what was asked (exit status 1).
    pub fn failed(error: impl Into<anyhow::Error>) -> Failure {
        Failure {
            code: 1,
            error: error.into(),
        }
    }
}

#[derive(Debug, Parser)]
#[command(
    name = "eulerlab",
    version,
    about = "3D rotations as taught in ME/SE 740, lecture 9: Euler angles, Tait–Bryan angles, Euler's theorem",
    long_about = None
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

impl Cli {
    /// Whether this run draws raster images on the GPU (a PNG, GIF or APNG figure, a scene
    /// file's batch, the window): what huge pages speed up (`crate::huge_pages`), where the
    /// text commands and vector figures would only pay for the restart.
    pub fn draws_raster_images(&self) -> bool {
        match &self.command {
            Some(Command::Convert(_) | Command::Interpolate(_)) => false,
            Some(Command::Render(args)) => {
                let format = match (&args.figure.format, args.out.as_deref()) {
                    (Some(name), _) => name.parse::<OutputFormat>().ok(),
                    (None, Some(out)) => OutputFormat::from_path(out).ok(),
                    (None, None) => None,
                };
                args.scene.is_some() || format.is_some_and(|f| !f.is_vector())
            }
            Some(Command::Practice(args)) => args.worksheet.is_none(),
            Some(Command::View(_) | Command::Lesson(_)) | None => true,
        }
    }
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print one rotation in every representation: matrix, ZYZ, ZYX, axis-angle, quaternion, Q
    Convert(ConvertArgs),
    /// Render the lecture's figure to PNG, SVG, PDF, TikZ or an animation, without a screen (or a batch from a scene file)
    Render(Box<RenderArgs>),
    /// Open the interactive window (what `eulerlab` with no command does)
    View(Box<ViewArgs>),
    /// Walk the lecture one idea at a time, in the window: PageDown / PageUp (a clicker), Right / Left, Home / End
    Lesson(Box<LessonArgs>),
    /// Practise alone: find the angles of a target frame, read θₖ and k off a matrix, predict Q (opens the window; --worksheet writes a problem set instead)
    Practice(PracticeArgs),
    /// Print the orientations from one rotation to another: slerp, or linear in ZYZ or ZYX angles
    Interpolate(InterpolateArgs),
}

/// The window's own options, shared by `view` and `practice`.
#[derive(Debug, Default, Args)]
pub struct WindowArgs {
    /// Write the whole window (panel and view) as PNG when --exit-after-frames is reached
    #[arg(long, value_name = "FILE.png", requires = "exit_after_frames")]
    pub screenshot: Option<PathBuf>,
    /// Close the window after this many frames
    #[arg(long, value_name = "N")]
    pub exit_after_frames: Option<u64>,
    /// The window's size in logical pixels [default: 1280x800]
    #[arg(long, value_name = "WxH")]
    pub window_size: Option<String>,
    /// Presenter mode for a projector: full screen, the interface scaled up, dark (P toggles it)
    #[arg(long)]
    pub presenter: bool,
    /// No animation starts by itself (a lesson step's waits for Space); `,` and `.` step one
    #[arg(long)]
    pub reduced_motion: bool,
}

#[derive(Debug, Args)]
pub struct LessonArgs {
    /// A lesson of your own, in the format of assets/lesson/lecture-9.toml (see assets/lesson/example.toml) [default: the built-in lecture]
    #[arg(long, value_name = "FILE.toml")]
    pub file: Option<PathBuf>,
    /// The step to open at, from 1 (of --file's steps where given) [default: 1]
    #[arg(long, value_name = "N", allow_hyphen_values = true)]
    pub step: Option<String>,
    /// The rotation the steps without one of their own show [default: the lecture's example]
    #[command(flatten)]
    pub rotation: RotationArgs,
    /// Angles of the rotation are in radians (default: degrees)
    #[arg(long)]
    pub radians: bool,
    #[command(flatten)]
    pub window: WindowArgs,
}

#[derive(Debug, Args)]
#[command(group(clap::ArgGroup::new("written").args(["worksheet", "notebook"])))]
pub struct PracticeArgs {
    /// find-angles, read-matrix, predict-q, or all (in turn) [default: all]
    #[arg(long, value_name = "KIND")]
    pub kind: Option<String>,
    /// The same seed gives the same exercises, in the same order, on every machine [default: a new one each time]
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub seed: Option<String>,
    /// Write a problem set instead of opening the window: OUT.tex (a LaTeX document) or OUT.json, the window's exercises for this seed and kind
    #[arg(
        long,
        value_name = "OUT.tex|OUT.json",
        conflicts_with_all = ["screenshot", "exit_after_frames", "window_size", "presenter"]
    )]
    pub worksheet: Option<PathBuf>,
    /// Write the same problems as a Jupyter notebook to solve in code: OUT.ipynb, a function to write for each kind and checks that run it on the set, degenerate cases included
    #[arg(
        long,
        value_name = "OUT.ipynb",
        conflicts_with_all = ["screenshot", "exit_after_frames", "window_size", "presenter", "answers"]
    )]
    pub notebook: Option<PathBuf>,
    /// With --worksheet or --notebook: how many problems, 1 to 200 [default: 10]
    #[arg(
        long,
        value_name = "N",
        requires = "written",
        allow_hyphen_values = true
    )]
    pub count: Option<String>,
    /// With --worksheet: add the answer key (each answer and its hints), for the teacher
    #[arg(long, requires = "worksheet")]
    pub answers: bool,
    #[command(flatten)]
    pub window: WindowArgs,
}

#[derive(Debug, Args)]
pub struct InterpolateArgs {
    /// The first rotation: SEQ:A,B,C as --euler takes it (ZYZ:30,45,60; lower case extrinsic), matrix:…, axis-angle:… or quaternion:…
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub from: String,
    /// The last rotation, written as --from
    #[arg(long, value_name = "SPEC", allow_hyphen_values = true)]
    pub to: String,
    /// How many orientations to print, both ends included (at least 2)
    #[arg(long, value_name = "N", default_value_t = 11)]
    pub steps: usize,
    /// slerp (one turn about one axis), zyz or zyx (each angle moved at a constant rate)
    #[arg(long, value_name = "METHOD", default_value = "slerp")]
    pub method: crate::math::Method,
    /// Print exactly one JSON object on stdout, numbers at full precision
    #[arg(long)]
    pub json: bool,
    /// Angles are in radians, in and out (default: degrees)
    #[arg(long)]
    pub radians: bool,
}

#[derive(Debug, Default, Args)]
pub struct ViewArgs {
    /// The figure flags of `render` (the rotation, --view, --show, --size for the screenshot button, …), so a view found in class opens again exactly
    #[command(flatten)]
    pub figure: FigureOptions,
    #[command(flatten)]
    pub window: WindowArgs,
    /// Play an animation on opening: construction, intrinsic, extrinsic, readings, euler-turn, gimbal-lock, interpolation, compose (with --compose and --then), or all (in turn)
    #[arg(long, value_name = "KIND")]
    pub play: Option<String>,
    /// With --play: start over when it ends, for ever (a display stand; the soak benchmark)
    #[arg(long, requires = "play")]
    pub repeat: bool,
}

#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub figure: FigureOptions,
    /// The file to write: .png, .svg, .pdf, .tex (TikZ) or .gif (or see --format)
    #[arg(short = 'o', long = "out", value_name = "OUT")]
    pub out: Option<PathBuf>,
    /// Also write the pixel position of every named point (N, Q, k+, k-, x, y, z, n, o, a, origin) as JSON
    #[arg(long, value_name = "OUT.json")]
    pub annotations: Option<PathBuf>,
    /// Render every figure of a scene file (TOML); flags given here apply over the whole file
    #[arg(long, value_name = "FILE.toml", conflicts_with_all = ["out", "annotations"])]
    pub scene: Option<PathBuf>,
    /// Where the scene file's figures are written (created if missing) [default: .]
    #[arg(long, value_name = "DIR", requires = "scene")]
    pub out_dir: Option<PathBuf>,
    /// With --animate: write the frames as DIR/frame-000.png, … (created if missing), the last held for --hold, and DIR/animation.tex, which plays them in a beamer slide (\usepackage{animate})
    #[arg(long, value_name = "DIR", conflicts_with_all = ["out", "annotations", "scene"])]
    pub frames_dir: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ConvertArgs {
    #[command(flatten)]
    pub rotation: RotationArgs,
    /// Print exactly one JSON object on stdout, numbers at full precision
    #[arg(long)]
    pub json: bool,
    /// Angles are in radians, in and out (default: degrees)
    #[arg(long)]
    pub radians: bool,
    /// Also decompose into this convention (repeatable), e.g. ZXZ (intrinsic) or zxz (extrinsic)
    #[arg(long = "sequence", value_name = "SEQ")]
    pub sequences: Vec<Sequence>,
}

/// Runs the parsed command line.
#[cfg(not(target_arch = "wasm32"))]
pub fn run(cli: Cli) -> Result<(), Failure> {
    match cli.command {
        Some(Command::Convert(args)) => convert(&args),
        Some(Command::Render(args)) => match &args.scene {
            Some(scene) => render_scene_file(&args, scene),
            None => render_one(&args),
        },
        Some(Command::View(args)) => view(&args),
        Some(Command::Interpolate(args)) => interpolate(&args),
        Some(Command::Practice(args)) => practice(&args),
        Some(Command::Lesson(args)) => lesson(&args),
        None => view(&ViewArgs::default()),
    }
}

fn warn(message: &str) {
    eprintln!("eulerlab: warning: {message}");
}

/// What `convert` prints: its report (text or JSON) for stdout, the warnings for stderr.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvertOutput {
    pub report: ConvertReport,
    pub stdout: String,
    pub warnings: Vec<String>,
}

/// `convert` without its printing: the rotation resolved, reported and formatted.
pub fn convert_output(args: &ConvertArgs) -> Result<ConvertOutput, crate::input::InputError> {
    let unit = AngleUnit::from_radians_flag(args.radians);
    let resolved = args.rotation.resolve_required(unit)?;
    let report = ConvertReport::new(
        &crate::math::Readout::of(&resolved.matrix),
        unit,
        &args.sequences,
    );
    let mut warnings = resolved.warnings;
    warnings.extend(report.notes());
    let stdout = if args.json {
        report.to_json() + "\n"
    } else {
        report.to_text()
    };
    Ok(ConvertOutput {
        report,
        stdout,
        warnings,
    })
}

fn convert(args: &ConvertArgs) -> Result<(), Failure> {
    let output = convert_output(args).map_err(Failure::input)?;
    output.warnings.iter().for_each(|w| warn(w));
    print!("{}", output.stdout);
    Ok(())
}

fn interpolate(args: &InterpolateArgs) -> Result<(), Failure> {
    let out = crate::interpolate::interpolate_output(
        &args.from,
        &args.to,
        args.steps,
        args.method,
        AngleUnit::from_radians_flag(args.radians),
        args.json,
    )
    .map_err(Failure::input)?;
    print!("{out}");
    Ok(())
}

#[cfg(not(target_arch = "wasm32"))]
fn render_one(args: &RenderArgs) -> Result<(), Failure> {
    let spec = args.figure.resolve().map_err(Failure::input)?;
    spec.warnings.iter().for_each(|w| warn(w));
    if let Some(dir) = &args.frames_dir {
        return render_frames(&spec, dir);
    }
    let out = args.out.as_deref().ok_or_else(|| {
        Failure::input(anyhow::anyhow!(
            "render needs -o OUT.png (or .svg, .pdf, .tex, .gif; or --scene FILE.toml)"
        ))
    })?;
    check_writable(out).map_err(Failure::input)?;
    let format = spec
        .format_for(out, Origin::CommandLine)
        .map_err(Failure::input)?;
    if let Some(path) = &args.annotations {
        check_writable(path).map_err(Failure::input)?;
    }
    let size = [spec.width, spec.height];
    // The first figure's labels are set early only to have their glyphs ready, whatever the
    // framing: an animation's caption band is worked out where its frames are drawn.
    let captions = crate::render::view3d::Captions::OwnBand;
    let mut renderer = LazyRenderer::new(|| {
        FigureRenderer::headless_for(&spec.params, size, spec.scale, captions)
    });
    if !format.is_vector() {
        let gpu = &renderer.get().map_err(Failure::failed)?.gpu;
        gpu.check_size(spec.width, spec.height)
            .map_err(|e| Failure::input(anyhow::anyhow!("--size: {e}")))?;
    }
    let bar = progress_bar(spec.animation.map_or(0, |a| u64::from(a.frames)), "frames");
    let to = Destination {
        path: out,
        format,
        annotations: args.annotations.as_deref(),
    };
    let figure = render_figure(&mut renderer, &args.figure, &spec, &to, &mut || bar.inc(1))
        .map_err(Failure::failed)?;
    bar.finish_and_clear();
    // The device is torn down (Mesa joins its threads and frees its compiled shaders, about
    // 6 ms) while the figure is encoded and written.
    std::thread::scope(|scope| {
        scope.spawn(move || drop(renderer));
        figure.write().map_err(Failure::failed)
    })
}

/// `render --animate KIND --frames-dir DIR`: the frames as PNG files and the LaTeX that
/// plays them; everything checked before the first file is written.
#[cfg(not(target_arch = "wasm32"))]
fn render_frames(
    spec: &crate::input::figure_options::FigureSpec,
    dir: &std::path::Path,
) -> Result<(), Failure> {
    use crate::export::frames::{PLAYER, file_count, file_name, player};
    let animation = spec
        .animation
        .ok_or_else(|| Failure::input(anyhow::anyhow!("--frames-dir: goes with --animate KIND")))?;
    if spec.format.is_some_and(|f| f != OutputFormat::Png) {
        return Err(Failure::input(anyhow::anyhow!(
            "--frames-dir: the frames are PNG; leave out --format"
        )));
    }
    let unwritable = |e: std::io::Error| {
        Failure::input(anyhow::anyhow!(
            "--frames-dir: {}: {e}",
            crate::shown::shown_path(dir)
        ))
    };
    std::fs::create_dir_all(dir).map_err(unwritable)?;
    check_writable(&dir.join(PLAYER)).map_err(Failure::input)?;
    let size = [spec.width, spec.height];
    let captions = crate::render::view3d::Captions::for_figure(
        &spec.params,
        Some(&animation),
        size,
        spec.scale,
    );
    let mut renderer = FigureRenderer::headless_for(&spec.params, size, spec.scale, captions)
        .map_err(Failure::failed)?;
    renderer.place_captions(captions);
    renderer
        .gpu
        .check_size(spec.width, spec.height)
        .map_err(|e| Failure::input(anyhow::anyhow!("--size: {e}")))?;
    let count = file_count(&animation);
    let bar = progress_bar(u64::from(count), "frames");
    // The still figure (the last frame), rendered once however long it is held.
    let mut still: Option<Vec<u8>> = None;
    for index in 0..count {
        let mut params = spec.params;
        params.animation = animation.moment(index.min(animation.frames - 1));
        if params.animation.is_some() || still.is_none() {
            let figure = renderer
                .render(&params, spec.width, spec.height, spec.scale)
                .map_err(Failure::failed)?;
            let png = crate::export::png::encode_png(&figure.image, &[])
                .map_err(|e| Failure::failed(anyhow::anyhow!(e)))?;
            if params.animation.is_some() {
                let path = dir.join(file_name(index, count));
                crate::export::atomic::write_atomically(&path, &png).map_err(Failure::input)?;
                bar.inc(1);
                continue;
            }
            still = Some(png);
        }
        let path = dir.join(file_name(index, count));
        let bytes = still.as_deref().expect("the still figure is rendered");
        crate::export::atomic::write_atomically(&path, bytes).map_err(Failure::input)?;
        bar.inc(1);
    }
    bar.finish_and_clear();
    crate::export::atomic::write_atomically(&dir.join(PLAYER), player(dir, &animation).as_bytes())
        .map_err(Failure::input)?;
    eprintln!(
        "eulerlab: wrote {count} frames and {PLAYER} to {}",
        crate::shown::shown_path(dir)
    );
    Ok(())
}

/// A progress bar on stderr (drawn only on a terminal) for `length` steps.
#[cfg(not(target_arch = "wasm32"))]
fn progress_bar(length: u64, unit: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(length);
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:30}} {{pos}}/{{len}} {unit} {{msg}}"
        ))
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

#[cfg(not(target_arch = "wasm32"))]
fn render_scene_file(args: &RenderArgs, path: &std::path::Path) -> Result<(), Failure> {
    let shown = crate::shown::shown_path(path);
    let text = std::fs::read_to_string(path)
        .map_err(|e| Failure::input(anyhow::anyhow!("cannot read scene file '{shown}': {e}")))?;
    let mut file = SceneFile::parse(&shown, &text).map_err(Failure::input)?;
    for entry in &mut file.figures {
        if let Ok(options) = &entry.options {
            entry.options = Ok(args.figure.over(options));
        }
    }
    let out_dir = args.out_dir.clone().unwrap_or_else(|| PathBuf::from("."));
    std::fs::create_dir_all(&out_dir).map_err(|e| {
        Failure::input(anyhow::anyhow!(
            "cannot create --out-dir '{}': {e}",
            crate::shown::shown_path(&out_dir)
        ))
    })?;
    let bar = progress_bar(file.figures.len() as u64, "figures");
    let report = render_batch(&file, &out_dir, FigureRenderer::headless, |name| {
        bar.set_message(name.to_string());
        bar.inc(1);
    });
    bar.finish_and_clear();
    report.warnings.iter().for_each(|w| warn(w));
    for failure in &report.failures {
        eprintln!("eulerlab: error: {failure}");
    }
    let figures = file.figures.len();
    let failed = report.failures.len();
    if failed > 0 {
        return Err(Failure::failed(anyhow::anyhow!(
            "{failed} of {figures} figures failed; the other {} were written to {}",
            figures - failed,
            out_dir.display()
        )));
    }
    eprintln!(
        "eulerlab: wrote {} files for {figures} figures to {}",
        report.written.len(),
        out_dir.display()
    );
    Ok(())
}

/// The panel's state for `view`'s figure flags: the figure as `render` would draw it, the
/// screenshot button at its size.
pub fn view_state(
    figure: &FigureOptions,
) -> Result<crate::ui::PanelState, crate::input::InputError> {
    use crate::input::InputError;
    if let Some(key) = figure.render_only_given() {
        return Err(InputError::invalid(
            format!("--{key}"),
            "goes with render, not the window (the window plays animations with --play, and its screenshot takes --size)",
        ));
    }
    let mut spec = figure.resolve()?;
    spec.warnings.extend(onto_the_sliders(&mut spec.params));
    let mut state = crate::ui::PanelState::new(spec.params);
    if let Some(given) = figure.rotation.text(Origin::CommandLine)? {
        state.editor.open_on(&given, &mut state.params);
    }
    if let Some(size) = &figure.size {
        state.screenshot_size = size.clone();
    }
    state.warnings = spec.warnings;
    Ok(state)
}

/// Angles the sliders cannot hold (θ = 200°, φ = −30°) open as the same rotation's angles
/// in the sliders' ranges, with a line that says so: the sliders and the figure then agree.
fn onto_the_sliders(params: &mut crate::scene::Params) -> Option<String> {
    let sequence = params.construction.sequence();
    if crate::input::rotation::on_the_sliders(sequence, params.angles) {
        return None;
    }
    let (low, high) = sequence.middle_range();
    let typed = params.angles.map(crate::shown::degrees_label).join(", ");
    *params = params.with_matrix(params.rotation);
    let names = ["φ", "θ", "ψ"];
    let kept = params.angles.map(crate::shown::degrees_label).join(", ");
    Some(format!(
        "{} = {typed} is outside the sliders' ranges ({} in [{}, {}]): the same rotation opens as {kept}",
        names.join(", "),
        names[1],
        crate::shown::degrees_label(low),
        crate::shown::degrees_label(high),
    ))
}

/// The panel's state for all of `view`'s own flags: `view_state`'s figure, and the animation
/// `--play` starts (the browser's page reads its link into the same flags).
pub fn view_args_state(args: &ViewArgs) -> Result<crate::ui::PanelState, crate::input::InputError> {
    use crate::input::InputError;
    let mut state = view_state(&args.figure)?;
    if let Some(name) = &args.play {
        let stories = match name.trim() {
            // "Order matters" plays only where --compose and --then give its two rotations.
            "all" => crate::scene::AnimationKind::ALL
                .into_iter()
                .filter(|k| {
                    *k != crate::scene::AnimationKind::Compose || state.params.compose.is_some()
                })
                .collect(),
            one => vec![
                crate::figure_format::parse_animation_kind(one).map_err(|_| {
                    InputError::invalid(
                        "--play",
                        format!(
                            "unknown animation '{}' (known: {}, all)",
                            crate::shown::shown_text(one),
                            crate::figure_format::KNOWN_ANIMATIONS
                        ),
                    )
                })?,
            ],
        };
        if stories.contains(&crate::scene::AnimationKind::Compose) && state.params.compose.is_none()
        {
            return Err(InputError::invalid(
                "--play",
                "compose plays the two orders of --compose A --then B: give both",
            ));
        }
        state.animation.play(&stories, args.repeat);
    }
    Ok(state)
}

/// What the window's flags change in the panel's state: presenter mode, reduced motion.
pub fn apply_window_flags(state: &mut crate::ui::PanelState, args: &WindowArgs) {
    if args.presenter {
        state.presenter.toggle(&mut state.params);
    }
    if args.reduced_motion {
        state.animation.set_reduced_motion(true);
    }
}

/// clap's message for a command line it refused, without its usage block, on one line
/// (for stderr, and for the web page's note on a link it could not read).
pub fn one_line(e: &clap::Error) -> String {
    let text = e.to_string();
    let message: Vec<&str> = text
        .lines()
        .take_while(|l| !l.trim().is_empty() && !l.starts_with("Usage:"))
        .map(str::trim)
        .collect();
    message.join(" ").trim_start_matches("error: ").to_string()
}

#[cfg(not(target_arch = "wasm32"))]
fn view(args: &ViewArgs) -> Result<(), Failure> {
    let state = view_args_state(args).map_err(Failure::input)?;
    state.warnings.iter().for_each(|w| warn(w));
    open_window(state, &args.window)
}

/// Opens the window on `state`, with its screenshot and size options checked first.
#[cfg(not(target_arch = "wasm32"))]
fn open_window(mut state: crate::ui::PanelState, args: &WindowArgs) -> Result<(), Failure> {
    let (settings, unreadable) = crate::app::settings::Settings::load();
    unreadable.iter().for_each(|w| warn(w));
    state.single_keys = settings.single_key_shortcuts;
    apply_window_flags(&mut state, args);
    let size = match &args.window_size {
        Some(text) => crate::input::parse_size("--window-size", text).map_err(Failure::input)?,
        None => (1280, 800),
    };
    if let Some(path) = &args.screenshot {
        check_writable(path).map_err(Failure::input)?;
    }
    crate::app::run(crate::app::ViewOptions {
        state,
        screenshot: args.screenshot.clone(),
        exit_after_frames: args.exit_after_frames,
        size,
    })
    .map_err(Failure::failed)
}

/// `--kind` and `--seed` of `practice`, checked; a new seed from the clock where none is given.
pub fn practice_set(
    args: &PracticeArgs,
) -> Result<(Vec<crate::practice::Kind>, u64), crate::input::InputError> {
    use crate::input::InputError;
    let kinds = match args.kind.as_deref().map(str::trim) {
        None | Some("all") => Vec::new(),
        Some(name) => vec![
            name.parse::<crate::practice::Kind>()
                .map_err(|e| InputError::invalid("--kind", e.to_string()))?,
        ],
    };
    let seed = match &args.seed {
        Some(text) => text.trim().parse::<u64>().map_err(|_| {
            InputError::invalid(
                "--seed",
                format!(
                    "'{}' is not a whole number from 0 to {}",
                    crate::shown::shown_text(text),
                    u64::MAX
                ),
            )
        })?,
        None => std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs() % 100_000),
    };
    Ok((kinds, seed))
}

/// The lesson `--file` names (read and checked, an error naming the file and its line), or
/// the built-in one.
fn chosen_lesson(
    file: Option<&std::path::Path>,
) -> Result<crate::lesson::Lesson, crate::input::InputError> {
    let Some(path) = file else {
        return Ok(crate::lesson::Lesson::built_in());
    };
    let shown = crate::shown::shown_path(path);
    let text = std::fs::read_to_string(path).map_err(|e| {
        crate::input::InputError::invalid(
            "--file",
            format!("cannot read lesson file '{shown}': {e}"),
        )
    })?;
    crate::lesson::Lesson::parse_file(&shown, &text)
}

/// The lesson's state for `lesson`'s flags: the lesson (`--file`'s or the built-in one), the
/// step, and the student's own rotation.
pub fn lesson_state(args: &LessonArgs) -> Result<crate::ui::PanelState, crate::input::InputError> {
    let lesson = chosen_lesson(args.file.as_deref())?;
    let index = match &args.step {
        Some(text) => lesson.step_index(text)?,
        None => 0,
    };
    let options = FigureOptions {
        rotation: args.rotation.clone(),
        radians: Some(args.radians),
        ..Default::default()
    };
    let own = options.resolve()?.params;
    Ok(crate::ui::PanelState::in_lesson(lesson, index, own))
}

#[cfg(not(target_arch = "wasm32"))]
fn lesson(args: &LessonArgs) -> Result<(), Failure> {
    let state = lesson_state(args).map_err(Failure::input)?;
    open_window(state, &args.window)
}

#[cfg(not(target_arch = "wasm32"))]
fn practice(args: &PracticeArgs) -> Result<(), Failure> {
    let (kinds, seed) = practice_set(args).map_err(Failure::input)?;
    if args.worksheet.is_some() || args.notebook.is_some() {
        return write_problems(args, &kinds, seed);
    }
    let practice = crate::ui::practice::PracticeState::new(&kinds, seed);
    open_window(crate::ui::PanelState::practising(practice), &args.window)
}

/// `practice --worksheet` or `--notebook`: every input checked before anything is written,
/// then the set written whole, or nothing.
#[cfg(not(target_arch = "wasm32"))]
fn write_problems(
    args: &PracticeArgs,
    kinds: &[crate::practice::Kind],
    seed: u64,
) -> Result<(), Failure> {
    use crate::export::worksheet::{Worksheet, WorksheetFormat, parse_count};
    let count = parse_count(args.count.as_deref()).map_err(Failure::input)?;
    let sheet = Worksheet::new(kinds, seed, count, args.answers);
    let (flag, out, bytes, what) = match (&args.worksheet, &args.notebook) {
        (Some(out), _) => {
            let format = WorksheetFormat::from_path(out).map_err(Failure::input)?;
            ("--worksheet", out, sheet.to_bytes(format), "")
        }
        (None, Some(out)) => {
            let extension = out
                .extension()
                .map(|e| e.to_string_lossy().to_ascii_lowercase());
            if extension.as_deref() != Some("ipynb") {
                return Err(Failure::input(anyhow::anyhow!(
                    "--notebook: '{}' is not an .ipynb file",
                    crate::shown::shown_path(out)
                )));
            }
            let text = crate::export::notebook::notebook(&sheet);
            ("--notebook", out, text.into_bytes(), " as a notebook")
        }
        (None, None) => unreachable!("practice writes a set only when one is asked for"),
    };
    let unwritable =
        |e: crate::export::atomic::WriteError| Failure::input(anyhow::anyhow!("{flag}: {e}"));
    check_writable(out).map_err(unwritable)?;
    crate::export::atomic::write_atomically(out, &bytes).map_err(unwritable)?;
    eprintln!(
        "eulerlab: wrote {count} problems (seed {seed}){what} to {}",
        crate::shown::shown_path(out)
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    fn draws(args: &[&str]) -> bool {
        let cli = Cli::try_parse_from(std::iter::once("eulerlab").chain(args.iter().copied()))
            .unwrap_or_else(|e| panic!("{args:?}: {e}"));
        cli.draws_raster_images()
    }

    #[test]
    fn only_runs_that_draw_raster_images_start_again_with_huge_pages() {
        for raster in [
            &[][..],
            &["view"],
            &["render", "-o", "a.png"],
            &["render", "-o", "a.gif", "--animate", "construction"],
            &["render", "--scene", "s.toml"],
            &["lesson"],
            &["practice", "--seed", "3"],
        ] {
            assert!(draws(raster), "{raster:?}");
        }
        for text_or_vector in [
            &["convert", "--zyz", "30,45,60"][..],
            &["interpolate", "--from", "ZYZ:0,0,0", "--to", "ZYZ:0,90,0"],
            &["render", "-o", "a.svg"],
            &["render", "-o", "a.pdf"],
            &["render", "-o", "a.tex"],
            &["render", "-o", "a.png", "--format", "svg"],
            &["render"],
            &["practice", "--worksheet", "sheet.tex"],
        ] {
            assert!(!draws(text_or_vector), "{text_or_vector:?}");
        }
    }

    /// `eulerlab lesson` with these flags, as clap reads them.
    fn lesson_args(args: &[&str]) -> LessonArgs {
        let all = ["eulerlab", "lesson"]
            .into_iter()
            .chain(args.iter().copied());
        match Cli::try_parse_from(all).map(|cli| cli.command) {
            Ok(Some(Command::Lesson(args))) => *args,
            other => panic!("{args:?}: {other:?}"),
        }
    }

    #[test]
    fn a_lesson_file_opens_on_its_own_steps() {
        let example = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/lesson/example.toml");
        let state = lesson_state(&lesson_args(&["--file", example, "--step", "3"])).unwrap();
        let lesson = state.lesson.as_ref().expect("in Lesson mode");
        assert_eq!(lesson.position(), "3 / 3");
        assert!(lesson.step().title.starts_with("A half turn"));
        let own = lesson.step().rotation.expect("the step's own rotation");
        assert!(crate::math::max_abs_difference(&state.params.rotation, &own) < 1e-12);
        let first = lesson_state(&lesson_args(&["--file", example])).unwrap();
        assert_eq!(first.step_index(), Some(0));
        // --step counts within the file's steps.
        let e = lesson_state(&lesson_args(&["--file", example, "--step", "4"])).unwrap_err();
        assert!(e.to_string().contains("give 1 to 3"), "{e}");
        // The window's flags go with it.
        let slide = lesson_args(&["--file", example, "--presenter", "--step", "2"]);
        assert!(slide.window.presenter);
        assert_eq!(lesson_state(&slide).unwrap().step_index(), Some(1));
    }
}
