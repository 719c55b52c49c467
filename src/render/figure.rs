//! The headless path: a figure rendered offscreen (3D pass, then the label pass) and read
//! back as an RGBA image. It keeps its device, pipelines, fonts and target between figures,
//! so a batch pays for them once.

use super::labels::{LabelOverlay, LabelText};
use super::offscreen::unpremultiply_srgb;
use super::view3d::{Captions, View3d, scene_for};
use super::{GpuContext, RenderError};
use crate::scene::{Params, Scene};

/// A rendered figure: its pixels and the scene they show (for annotations).
pub struct RenderedFigure {
    pub image: image::RgbaImage,
    pub scene: Scene,
}

pub struct FigureRenderer {
    pub gpu: GpuContext,
    view: View3d,
    labels: LabelOverlay,
    /// Whether a figure waits for its pixels (natively) or, where nothing may wait (a web
    /// page), returns `RenderError::NotYetRead` and is asked for again.
    waits: bool,
    /// The figure whose pixels are on their way back, where it does not wait.
    pending: Option<(FigureRequest, super::offscreen::Readback)>,
    /// What puts the 3D image into the label pass's texture where the device cannot view
    /// one texture as two formats (GL), made on first use.
    label_copy: Option<super::blit::Blit>,
}

/// What `render_scene` was asked for, to know the same figure asked for again.
#[derive(Clone, Debug, PartialEq)]
struct FigureRequest {
    scene: Scene,
    size: [u32; 2],
    scale: f32,
    sample_count: u32,
    with_texts: bool,
}

impl FigureRenderer {
    pub fn new(gpu: GpuContext) -> FigureRenderer {
        FigureRenderer::with_text(gpu, LabelText::default())
    }

    fn with_text(gpu: GpuContext, text: LabelText) -> FigureRenderer {
        // The label pass's pipeline is compiled on another thread beside the 3D pass's.
        let (labels, view) = crate::side_by_side::join(
            || LabelOverlay::new(&gpu.device, super::PLAIN_FORMAT, text),
            || View3d::new(&gpu.device, gpu.default_sample_count()),
        );
        FigureRenderer {
            gpu,
            view,
            labels,
            waits: true,
            pending: None,
            label_copy: None,
        }
    }

    /// A renderer that never waits for the GPU (a web page's): a figure is asked for again,
    /// at a later frame, until its pixels have come (`RenderError::NotYetRead` until then).
    pub fn answering_later(mut self) -> FigureRenderer {
        self.waits = false;
        self
    }

    /// A renderer on the machine's default adapter.
    pub fn headless() -> Result<FigureRenderer, RenderError> {
        Ok(FigureRenderer::new(GpuContext::headless()?))
    }

    /// `headless` for a first figure known in advance (`params` at `size` and `scale`, its
    /// captions placed as `captions` says): the device starts on another thread while this one loads
    /// the fonts and sets that figure's labels, which took 8 ms of a 1600×1200 figure's 140.
    pub fn headless_for(
        params: &Params,
        size: [u32; 2],
        scale: f32,
        captions: Captions,
    ) -> Result<FigureRenderer, RenderError> {
        let (gpu, text) = crate::side_by_side::join(GpuContext::headless, || {
            let mut text = LabelText::default();
            text.warm_up(&scene_for(params, size, scale, captions), size, scale);
            text
        });
        Ok(FigureRenderer::with_text(gpu?, text))
    }

    /// Where the captions of the figures rendered from now on go.
    pub fn place_captions(&mut self, captions: Captions) {
        self.view.captions = captions;
    }

    /// Renders `params` at `width × height` pixels, `scale` pixels per point (line widths
    /// and text grow with it), with the adapter's default samples per pixel.
    pub fn render(
        &mut self,
        params: &Params,
        width: u32,
        height: u32,
        scale: f32,
    ) -> Result<RenderedFigure, RenderError> {
        let samples = self.gpu.default_sample_count();
        self.render_sampled(params, width, height, scale, samples)
    }

    /// `render` with another multisample count (1 or 4).
    pub fn render_sampled(
        &mut self,
        params: &Params,
        width: u32,
        height: u32,
        scale: f32,
        sample_count: u32,
    ) -> Result<RenderedFigure, RenderError> {
        let scene = scene_for(params, [width, height], scale, self.view.captions);
        self.render_scene(scene, [width, height], scale, sample_count, true)
    }

    /// Renders `scene` as it is, with its texts (the label pass) or without: the same
    /// picture under them, for checking what lies under each text.
    pub fn render_scene(
        &mut self,
        scene: Scene,
        [width, height]: [u32; 2],
        scale: f32,
        sample_count: u32,
        with_texts: bool,
    ) -> Result<RenderedFigure, RenderError> {
        // Only a renderer that does not wait keeps what it was asked for (a scene's copy).
        let request = (!self.waits).then(|| FigureRequest {
            scene: scene.clone(),
            size: [width, height],
            scale,
            sample_count,
            with_texts,
        });
        if let (Some((asked, readback)), Some(request)) = (&self.pending, &request)
            && asked == request
        {
            let Some(pixels) = readback.try_finish(&self.gpu.device)? else {
                return Err(RenderError::NotYetRead);
            };
            self.pending = None;
            let scene = self.view.scene().expect("drawn").clone();
            return figure_of(pixels, scene, [width, height]);
        }
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.view.draw_scene(
            &self.gpu,
            &mut encoder,
            scene,
            [width, height],
            scale,
            sample_count,
        )?;
        let GpuContext { device, queue, .. } = &self.gpu;
        let scene = self.view.scene().expect("just drawn").clone();
        let target = self.view.target_mut().expect("just drawn");
        if target.needs_label_copy() {
            let blit = self
                .label_copy
                .get_or_insert_with(|| super::blit::Blit::new(device, super::PLAIN_FORMAT, false));
            target.copy_for_labels(device, &mut encoder, blit);
        }
        if with_texts {
            self.labels.draw(
                device,
                queue,
                &mut encoder,
                &target.labelled_view,
                &scene,
                [width, height],
                scale,
            );
        }
        queue.submit([encoder.finish()]);
        if let Some(request) = request {
            let readback = target.start_read_back(device, queue);
            self.pending = Some((request, readback));
            return Err(RenderError::NotYetRead);
        }
        let pixels = target.read_back(device, queue)?;
        figure_of(pixels, scene, [width, height])
    }
}

/// The figure of the pixels read back for `scene`.
fn figure_of(
    mut pixels: Vec<u8>,
    scene: Scene,
    [width, height]: [u32; 2],
) -> Result<RenderedFigure, RenderError> {
    if scene.background[3] < 1.0 {
        unpremultiply_srgb(&mut pixels);
    }
    let got = pixels.len();
    let image = image::RgbaImage::from_raw(width, height, pixels)
        .ok_or(RenderError::ShortImage { got, width, height })?;
    Ok(RenderedFigure { image, scene })
}
