//! The headless path: a figure rendered offscreen (3D pass, then the label pass) and read
//! back as an RGBA image. It keeps its device, pipelines, fonts and target between figures,
//! so a batch pays for them once.

use super::labels::LabelOverlay;
use super::offscreen::{OffscreenTarget, unpremultiply_srgb};
use super::{GpuContext, RenderError, Renderer};
use crate::scene::{Params, Scene, build_scene};

/// A rendered figure: its pixels and the scene they show (for annotations).
pub struct RenderedFigure {
    pub image: image::RgbaImage,
    pub scene: Scene,
}

pub struct FigureRenderer {
    pub gpu: GpuContext,
    renderer: Renderer,
    labels: LabelOverlay,
    target: Option<OffscreenTarget>,
}

impl FigureRenderer {
    pub fn new(gpu: GpuContext) -> FigureRenderer {
        let renderer = Renderer::new(&gpu.device, super::DEFAULT_SAMPLE_COUNT);
        let labels = LabelOverlay::new(&gpu.device);
        FigureRenderer {
            gpu,
            renderer,
            labels,
            target: None,
        }
    }

    /// A renderer on the machine's default adapter.
    pub fn headless(workload: super::gpu::Workload) -> Result<FigureRenderer, RenderError> {
        Ok(FigureRenderer::new(GpuContext::headless(workload)?))
    }

    /// Renders `params` at `width × height` pixels, `scale` pixels per point (line widths
    /// and text grow with it), with 4× MSAA.
    pub fn render(
        &mut self,
        params: &Params,
        width: u32,
        height: u32,
        scale: f32,
    ) -> Result<RenderedFigure, RenderError> {
        self.render_sampled(params, width, height, scale, super::DEFAULT_SAMPLE_COUNT)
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
        self.gpu.check_size(width, height)?;
        let scene = build_scene(params, width as f64 / height as f64);
        let GpuContext { device, queue, .. } = &self.gpu;
        if self.renderer.sample_count != sample_count {
            self.renderer = Renderer::new(device, sample_count);
        }
        if self
            .target
            .as_ref()
            .is_none_or(|t| (t.width, t.height, t.sample_count) != (width, height, sample_count))
        {
            self.target = Some(OffscreenTarget::new(device, width, height, sample_count));
        }
        let target = self.target.as_mut().expect("target just made");
        self.renderer
            .prepare(device, queue, &scene, width, height, scale);
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = target.begin_pass(&mut encoder, scene.background);
            self.renderer.draw(&mut pass);
        }
        let extra = self.labels.draw(
            device,
            queue,
            &mut encoder,
            &target.resolved_view,
            &scene,
            [width, height],
            scale,
        );
        queue.submit(extra.into_iter().chain([encoder.finish()]));
        let mut pixels = target.read_back(device, queue)?;
        if scene.background[3] < 1.0 {
            unpremultiply_srgb(&mut pixels);
        }
        let image = image::RgbaImage::from_raw(width, height, pixels)
            .ok_or_else(|| RenderError::Readback("short image".into()))?;
        Ok(RenderedFigure { image, scene })
    }
}
