//! One figure to files: render it (through the GPU for PNG and GIF, through the projection
//! for SVG, PDF and TikZ), encode it with its provenance, write it (and its annotations)
//! atomically. Shared by `render` and scene-file batches.

use super::animation::{encode_apng, encode_gif};
use super::annotations::Annotations;
use super::atomic::write_atomically;
use super::png::{PARAMS_KEY, encode_png};
use crate::figure_format::OutputFormat;
use crate::figure_options::{FigureOptions, FigureSpec};
use crate::math::rows_of;
use crate::projected::project;
use crate::render::FigureRenderer;
use crate::scene::build_scene;
use std::path::{Path, PathBuf};

/// The program and version, as written into every figure.
pub fn software() -> String {
    format!("eulerlab {}", env!("CARGO_PKG_VERSION"))
}

/// The exact parameters of a figure: the options as given and what they resolved to.
pub fn provenance(options: &FigureOptions, spec: &FigureSpec) -> String {
    let p = &spec.params;
    serde_json::json!({
        "version": env!("CARGO_PKG_VERSION"),
        "options": options,
        "size": [spec.width, spec.height],
        "scale": spec.scale,
        "msaa": spec.msaa,
        "rotation": rows_of(&p.rotation),
        "construction": p.construction,
        "angles_deg": p.angles.map(f64::to_degrees),
        "camera": p.camera,
        "show": p.show.names(),
        "background": p.background,
        "animation": spec.animation,
    })
    .to_string()
}

/// What a figure file says about itself: the program, and the parameters as JSON.
#[derive(Clone, Debug, PartialEq)]
pub struct Provenance {
    pub software: String,
    pub params: String,
}

/// The GPU renderer, made when a figure first needs it: vector figures need none, so they
/// are written on a machine with no adapter at all.
pub struct LazyRenderer<F: FnOnce() -> anyhow::Result<FigureRenderer>> {
    make: Option<F>,
    renderer: Option<FigureRenderer>,
    failure: Option<String>,
}

impl<F: FnOnce() -> anyhow::Result<FigureRenderer>> LazyRenderer<F> {
    pub fn new(make: F) -> Self {
        LazyRenderer {
            make: Some(make),
            renderer: None,
            failure: None,
        }
    }

    pub fn get(&mut self) -> anyhow::Result<&mut FigureRenderer> {
        if let Some(make) = self.make.take() {
            match make() {
                Ok(renderer) => self.renderer = Some(renderer),
                Err(e) => self.failure = Some(format!("{e:#}")),
            }
        }
        match (&mut self.renderer, &self.failure) {
            (Some(renderer), _) => Ok(renderer),
            (None, failure) => Err(anyhow::anyhow!(
                "{}",
                failure.clone().unwrap_or_else(|| "no renderer".into())
            )),
        }
    }
}

/// A figure's content on its way to its file.
pub enum Content {
    /// Rendered frames: one for a still figure.
    Frames(Vec<image::RgbaImage>),
    /// A vector file, already written out.
    Bytes(Vec<u8>),
}

/// A figure ready to be encoded and written: everything the encoder needs, so encoding and
/// writing can run on another thread while the GPU renders the next figure.
pub struct FinishedFigure {
    pub content: Content,
    pub format: OutputFormat,
    pub fps: u32,
    pub provenance: Provenance,
    pub path: PathBuf,
    pub annotations: Option<(PathBuf, Annotations)>,
}

/// Where a figure goes: its file, the format it is written in, and its annotations' file.
pub struct Destination<'a> {
    pub path: &'a Path,
    pub format: OutputFormat,
    pub annotations: Option<&'a Path>,
}

/// Renders `spec` (the GPU or projection part of a figure); `frame_done` is told after each
/// frame an animation renders.
pub fn render_figure<F: FnOnce() -> anyhow::Result<FigureRenderer>>(
    renderer: &mut LazyRenderer<F>,
    options: &FigureOptions,
    spec: &FigureSpec,
    to: &Destination,
    frame_done: &mut dyn FnMut(),
) -> anyhow::Result<FinishedFigure> {
    let provenance = Provenance {
        software: software(),
        params: provenance(options, spec),
    };
    let (width, height) = (spec.width, spec.height);
    let camera = spec.params.camera;
    let annotate = |scene: &crate::scene::Scene| {
        to.annotations.map(|path| {
            (
                path.to_path_buf(),
                Annotations::new(scene, &camera, width, height),
            )
        })
    };
    let (content, annotations) = if to.format.is_vector() {
        let scene = build_scene(&spec.params, f64::from(width) / f64::from(height));
        let flat = project(&scene, &camera, width, height, f64::from(spec.scale));
        let bytes = match to.format {
            OutputFormat::Svg => super::svg::svg_document(&flat, &provenance).into_bytes(),
            OutputFormat::Pdf => super::pdf::pdf_document(&flat, &provenance)?,
            _ => super::tikz::tikz_picture(&flat, &provenance, spec.tikz_standalone).into_bytes(),
        };
        (Content::Bytes(bytes), annotate(&scene))
    } else {
        let renderer = renderer.get()?;
        renderer.gpu.check_size(width, height)?;
        let mut frames = Vec::new();
        let mut still = None;
        let count = spec.animation.map_or(1, |a| a.frames);
        for index in 0..count {
            let mut params = spec.params;
            params.animation = spec.animation.and_then(|a| a.moment(index));
            let figure = renderer.render_sampled(&params, width, height, spec.scale, spec.msaa)?;
            frames.push(figure.image);
            still = Some(figure.scene);
            if spec.animation.is_some() {
                frame_done();
            }
        }
        let annotations = still.as_ref().and_then(annotate);
        (Content::Frames(frames), annotations)
    };
    Ok(FinishedFigure {
        content,
        format: to.format,
        fps: spec.animation.map_or(1, |a| a.fps),
        provenance,
        path: to.path.to_path_buf(),
        annotations,
    })
}

impl FinishedFigure {
    /// Encodes the figure and writes it (and the annotations) atomically.
    pub fn write(&self) -> anyhow::Result<()> {
        let text = [
            ("Software", self.provenance.software.clone()),
            (PARAMS_KEY, self.provenance.params.clone()),
        ];
        let bytes = match (&self.content, self.format) {
            (Content::Bytes(bytes), _) => bytes.clone(),
            (Content::Frames(frames), OutputFormat::Gif) => encode_gif(frames, self.fps)?,
            (Content::Frames(frames), _) if frames.len() > 1 => {
                encode_apng(frames, self.fps, &text)?
            }
            (Content::Frames(frames), _) => match frames.first() {
                Some(image) => encode_png(image, &text)?,
                None => anyhow::bail!("no frames were rendered"),
            },
        };
        write_atomically(&self.path, &bytes)?;
        if let Some((path, annotations)) = &self.annotations {
            write_atomically(path, annotations.to_json().as_bytes())?;
        }
        Ok(())
    }

    /// The files this figure writes.
    pub fn files(&self) -> Vec<PathBuf> {
        std::iter::once(self.path.clone())
            .chain(self.annotations.as_ref().map(|(p, _)| p.clone()))
            .collect()
    }
}
