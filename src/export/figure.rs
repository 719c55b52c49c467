//! One figure to files: render it (through the GPU for PNG and GIF, through the projection
//! for SVG, PDF and TikZ), encode it with its provenance, write it (and its annotations)
//! atomically. Shared by `render` and scene-file batches.

use super::ExportError;
use super::animation::{FrameFormat, encode_animation, encode_gif};
use super::annotations::Annotations;
use super::atomic::write_atomically;
use super::png::encode_png;
use super::provenance::{Provenance, software};
use super::tikz::TikzWidth;
use crate::figure_format::OutputFormat;
use crate::input::figure_options::{FigureOptions, FigureSpec};
use crate::math::rows_of;
use crate::projected::project;
use crate::render::view3d::{Captions, scene_for};
use crate::render::{FigureRenderer, RenderError};
use crate::scene::describe::describe;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The exact parameters of a figure: the options as given and what they resolved to
/// (`msaa`: the samples per pixel it was rendered with; none for a vector figure).
pub fn provenance(options: &FigureOptions, spec: &FigureSpec, msaa: Option<u32>) -> String {
    let p = &spec.params;
    serde_json::json!({
        "version": env!("CARGO_PKG_VERSION"),
        "options": options,
        "size": [spec.width, spec.height],
        "scale": spec.scale,
        "msaa": msaa,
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

/// The GPU renderer, made when a figure first needs it: vector figures need none, so they
/// are written on a machine with no adapter at all.
pub struct LazyRenderer<F: FnOnce() -> Result<FigureRenderer, RenderError>> {
    make: Option<F>,
    renderer: Option<FigureRenderer>,
    failure: Option<Arc<RenderError>>,
}

/// Whatever gives a figure its GPU renderer: one made on first use (`LazyRenderer`), or one
/// already at hand (the window's).
pub trait RendererSource {
    fn get(&mut self) -> Result<&mut FigureRenderer, ExportError>;
}

impl RendererSource for FigureRenderer {
    fn get(&mut self) -> Result<&mut FigureRenderer, ExportError> {
        Ok(self)
    }
}

impl<F: FnOnce() -> Result<FigureRenderer, RenderError>> RendererSource for LazyRenderer<F> {
    fn get(&mut self) -> Result<&mut FigureRenderer, ExportError> {
        LazyRenderer::get(self)
    }
}

impl<F: FnOnce() -> Result<FigureRenderer, RenderError>> LazyRenderer<F> {
    pub fn new(make: F) -> Self {
        LazyRenderer {
            make: Some(make),
            renderer: None,
            failure: None,
        }
    }

    pub fn get(&mut self) -> Result<&mut FigureRenderer, ExportError> {
        if let Some(make) = self.make.take() {
            match make() {
                Ok(renderer) => self.renderer = Some(renderer),
                Err(e) => self.failure = Some(Arc::new(e)),
            }
        }
        match (&mut self.renderer, &self.failure) {
            (Some(renderer), _) => Ok(renderer),
            (None, Some(failure)) => Err(ExportError::NoRenderer(failure.clone())),
            (None, None) => unreachable!("made on the first call"),
        }
    }
}

/// A figure's content on its way to its file.
pub enum Content {
    /// A rendered still figure, and its own colours (sRGB), which a GIF's palette keeps
    /// exactly.
    Still(image::RgbaImage, Vec<[u8; 3]>),
    /// A file already encoded: a vector figure, or an animation.
    Bytes(Vec<u8>),
}

/// A figure ready to be written: everything the encoder needs, so encoding and writing can
/// run on another thread while the GPU renders the next figure.
pub struct FinishedFigure {
    pub content: Content,
    pub format: OutputFormat,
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
pub fn render_figure(
    renderer: &mut impl RendererSource,
    options: &FigureOptions,
    spec: &FigureSpec,
    to: &Destination,
    frame_done: &mut dyn FnMut(),
) -> Result<FinishedFigure, ExportError> {
    let (width, height) = (spec.width, spec.height);
    let camera = spec.params.camera;
    let annotate = |scene: &crate::scene::Scene, description: &str| {
        to.annotations.map(|path| {
            (
                path.to_path_buf(),
                Annotations::new(scene, &camera, width, height, f64::from(spec.scale))
                    .with_description(description.to_string()),
            )
        })
    };
    let finished = |content, provenance, annotations| FinishedFigure {
        content,
        format: to.format,
        provenance,
        path: to.path.to_path_buf(),
        annotations,
    };
    if to.format.is_vector() {
        let captions = Captions::for_figure(
            &spec.params,
            spec.animation.as_ref(),
            [width, height],
            spec.scale,
        );
        let scene = scene_for(&spec.params, [width, height], spec.scale, captions);
        let description = describe(&spec.params, &scene);
        let annotations = annotate(&scene, &description.text);
        let provenance = Provenance {
            software: software(),
            params: provenance(options, spec, None),
            description: Some(description),
        };
        let flat = project(&scene, &camera, width, height, f64::from(spec.scale));
        let bytes = match to.format {
            OutputFormat::Svg => {
                super::svg::svg_document(&flat, &provenance, spec.print_width).into_bytes()
            }
            OutputFormat::Pdf => super::pdf::pdf_document(&flat, &provenance, spec.print_width)?,
            _ => super::tikz::tikz_picture(
                &flat,
                &provenance,
                spec.tikz_standalone,
                TikzWidth::for_figure(spec.print_width, spec.tikz_standalone),
            )
            .into_bytes(),
        };
        return Ok(finished(Content::Bytes(bytes), provenance, annotations));
    }
    let renderer = renderer.get()?;
    renderer.gpu.check_size(width, height)?;
    let samples = spec.msaa.unwrap_or(renderer.gpu.default_sample_count());
    let mut provenance = Provenance {
        software: software(),
        params: provenance(options, spec, Some(samples)),
        description: None,
    };
    // The still figure: the whole figure, or an animation's last frame (rendered first, so
    // its annotations and a GIF's palette are known before the frames stream out).
    // A still figure leaves its captions room; an animation keeps one band for all its
    // frames' captions, so its framing stays put.
    renderer.place_captions(Captions::for_figure(
        &spec.params,
        spec.animation.as_ref(),
        [width, height],
        spec.scale,
    ));
    let still = renderer.render_sampled(&spec.params, width, height, spec.scale, samples)?;
    let mut description = describe(&spec.params, &still.scene);
    if let Some(animation) = spec.animation {
        // An animation's words: what it plays, then its last frame (the still above).
        description.text = format!(
            "An animation of {} frames at {} per second ({}). Its last frame: {}",
            animation.frames,
            animation.fps,
            animation.kind.title(spec.params.construction),
            description.text
        );
    }
    let annotations = annotate(&still.scene, &description.text);
    provenance.description = Some(description);
    let colors = key_colors(&still.scene);
    let content = match spec.animation {
        None => Content::Still(still.image, colors),
        Some(animation) => {
            let format = match to.format {
                OutputFormat::Gif => FrameFormat::Gif {
                    still: still.image.clone(),
                    key_colors: colors,
                    description: described(&provenance),
                },
                _ => FrameFormat::Apng {
                    text: provenance.text_chunks(),
                },
            };
            let moments = (0..animation.frames.saturating_sub(1)).map(|index| {
                let mut params = spec.params;
                params.animation = animation.moment(index);
                params
            });
            let size = [width, height];
            Content::Bytes(encode_while_rendering(
                format,
                animation.frames,
                size,
                animation.timing(),
                |send| {
                    for params in moments {
                        let figure =
                            renderer.render_sampled(&params, width, height, spec.scale, samples)?;
                        frame_done();
                        if !send(figure.image) {
                            return Ok(());
                        }
                    }
                    frame_done();
                    send(still.image);
                    Ok(())
                },
            )?)
        }
    };
    Ok(finished(content, provenance, annotations))
}

/// Runs `render` here, which hands each frame to the function it is given (false: stop),
/// while a second thread encodes the frames, two in flight at most.
fn encode_while_rendering(
    format: FrameFormat,
    count: u32,
    size: [u32; 2],
    timing: crate::figure_format::Timing,
    render: impl FnOnce(&mut dyn FnMut(image::RgbaImage) -> bool) -> Result<(), RenderError>,
) -> Result<Vec<u8>, ExportError> {
    let mut bytes = Vec::new();
    let out = &mut bytes;
    std::thread::scope(|scope| {
        let (to_encoder, received) = std::sync::mpsc::sync_channel(2);
        let encoder =
            scope.spawn(move || encode_animation(format, received, count, size, timing, out));
        let rendered = render(&mut |frame| to_encoder.send(frame).is_ok());
        drop(to_encoder);
        let encoded = encoder.join().unwrap_or(Err(ExportError::EncoderStopped));
        rendered?;
        encoded
    })?;
    Ok(bytes)
}

/// The figure's description, as a GIF's comment carries it (its title, then its text).
fn described(provenance: &Provenance) -> String {
    provenance
        .description
        .as_ref()
        .map_or_else(String::new, |d| format!("{}. {}", d.title, d.text))
}

/// The colours a figure draws solid: its background, lines, markers and text, in sRGB.
fn key_colors(scene: &crate::scene::Scene) -> Vec<[u8; 3]> {
    let linear = std::iter::once(scene.background)
        .chain(scene.lines.iter().map(|l| l.color))
        .chain(scene.markers.iter().map(|m| m.color))
        .chain(scene.labels.iter().map(|l| l.color))
        .chain(std::iter::once(scene.text_color));
    let mut colors: Vec<[u8; 3]> = Vec::new();
    for color in linear.filter(|c| c[3] >= 1.0) {
        let [r, g, b, _] = crate::scene::palette::srgb8(color);
        if !colors.contains(&[r, g, b]) {
            colors.push([r, g, b]);
        }
    }
    colors
}

impl FinishedFigure {
    /// The file's bytes, encoded (what `write` writes; the web page's download).
    pub fn encoded(&self) -> Result<std::borrow::Cow<'_, [u8]>, ExportError> {
        Ok(match (&self.content, self.format) {
            (Content::Bytes(bytes), _) => bytes.into(),
            (Content::Still(image, colors), OutputFormat::Gif) => {
                let still = crate::figure_format::Timing {
                    fps: 1,
                    hold: 0.0,
                    loops: 0,
                };
                let description = described(&self.provenance);
                encode_gif(
                    std::slice::from_ref(image),
                    still,
                    colors,
                    Some(&description),
                )?
                .into()
            }
            (Content::Still(image, _), _) => {
                encode_png(image, &self.provenance.text_chunks())?.into()
            }
        })
    }

    /// Encodes the figure and writes it (and the annotations) atomically.
    pub fn write(&self) -> Result<(), ExportError> {
        write_atomically(&self.path, &self.encoded()?)?;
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
