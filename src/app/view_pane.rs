//! The 3D view in the window, drawn by the same `Renderer` as the headless figures straight
//! into the window's frame (a viewport on the right of the panel), with the labels painted
//! over it by egui's painter.
//!
//! While the picture changes from frame to frame (a slider dragged, an animation playing,
//! the camera orbiting) it is drawn with one sample per pixel (its lines and the sphere's
//! outline are anti-aliased by their own coverage); once it holds still it is drawn once
//! more with the adapter's samples per pixel (4× on a GPU, 1 on a software rasteriser, as
//! `render` draws) into a cache, which later frames (the panel redrawn for a hover, say)
//! draw into place (a blit pass, not a copy: many surfaces cannot be copied into) instead of
//! drawing the view again.

use crate::render::blit::{Blit, BlitSource};
use crate::render::draw_data::ViewRect;
use crate::render::labels::paint_labels;
use crate::render::passes::clearing_pass;
use crate::render::{DEPTH_FORMAT, GpuContext, Renderer};
use crate::scene::{Params, Scene, build_scene};

/// What the frame's 3D pass draws: recorded by the UI pass, drawn by `encode`.
#[derive(Clone, Debug, PartialEq)]
struct ViewRequest {
    scene: Scene,
    /// x, y, width, height in framebuffer pixels.
    rect: [u32; 4],
    pixels_per_point: f32,
    full: bool,
}

/// Window-sized attachments of the quick pass.
struct Attachments {
    size: [u32; 2],
    depth: wgpu::TextureView,
}

/// The still picture, the size of the view, and what it shows.
struct Cache {
    view: wgpu::TextureView,
    source: BlitSource,
    /// The multisampled colour resolved into `view`; none at one sample.
    msaa_color: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
    size: [u32; 2],
    /// The request it was drawn for; `None` until drawn.
    holds: Option<ViewRequest>,
}

pub struct ViewPane {
    format: wgpu::TextureFormat,
    moving: Renderer,
    still: Renderer,
    blit: Blit,
    attachments: Option<Attachments>,
    cache: Option<Cache>,
    request: Option<ViewRequest>,
    last: Option<(Params, [u32; 4], f32)>,
}

fn texture(
    device: &wgpu::Device,
    size: [u32; 2],
    samples: u32,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some("view attachment"),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | usage,
        view_formats: &[],
    })
}

fn attachment(
    device: &wgpu::Device,
    size: [u32; 2],
    samples: u32,
    format: wgpu::TextureFormat,
) -> wgpu::TextureView {
    texture(device, size, samples, format, wgpu::TextureUsages::empty())
        .create_view(&Default::default())
}

impl ViewPane {
    /// A pane drawing into frames of `format` (an sRGB format), its still picture at
    /// `still_samples` per pixel.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, still_samples: u32) -> ViewPane {
        ViewPane {
            format,
            moving: Renderer::new(device, 1, format),
            still: Renderer::new(device, still_samples, format),
            blit: Blit::new(device, format),
            attachments: None,
            cache: None,
            request: None,
            last: None,
        }
    }

    /// Places `params` in `rect` for this frame and paints its labels there.
    pub fn show(&mut self, ui: &mut egui::Ui, rect: egui::Rect, params: &Params) {
        let ppp = ui.ctx().pixels_per_point();
        let px = |v: f32| (v * ppp).round().max(0.0) as u32;
        let rect_px = [
            px(rect.min.x),
            px(rect.min.y),
            px(rect.width()),
            px(rect.height()),
        ];
        if rect_px[2] == 0 || rect_px[3] == 0 {
            self.request = None;
            return;
        }
        let same = self
            .last
            .as_ref()
            .is_some_and(|(p, r, k)| p == params && *r == rect_px && *k == ppp);
        if !same {
            // Moving: a quick frame now, and one more to refine it.
            ui.ctx().request_repaint();
        }
        let scene = build_scene(params, rect_px[2] as f64 / rect_px[3] as f64);
        paint_labels(ui.painter(), &scene, rect);
        self.request = Some(ViewRequest {
            scene,
            rect: rect_px,
            pixels_per_point: ppp,
            full: same,
        });
        self.last = Some((*params, rect_px, ppp));
    }

    /// Records the 3D pass onto `target` (the whole frame, `size` pixels, a render
    /// attachment): clears it and puts the view in its rectangle.
    pub fn encode(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::Texture,
        size: [u32; 2],
    ) {
        let GpuContext { device, queue, .. } = gpu;
        let target_view = target.create_view(&Default::default());
        let background = self
            .request
            .as_ref()
            .map_or([1.0; 4], |r| r.scene.background);
        let Some(request) = &self.request else {
            clearing_pass(encoder, &target_view, None, None, background);
            return;
        };
        let [x, y, w, h] = request.rect;
        let (w, h) = (
            w.min(size[0].saturating_sub(x)),
            h.min(size[1].saturating_sub(y)),
        );
        if w == 0 || h == 0 {
            clearing_pass(encoder, &target_view, None, None, background);
            return;
        }
        if !request.full {
            if self.attachments.as_ref().is_none_or(|a| a.size != size) {
                self.attachments = Some(Attachments {
                    size,
                    depth: attachment(device, size, 1, DEPTH_FORMAT),
                });
            }
            let depth = &self.attachments.as_ref().expect("just made").depth;
            self.moving.prepare(
                device,
                queue,
                &request.scene,
                ViewRect {
                    origin: [x, y],
                    size: [w, h],
                    pixels_per_point: request.pixels_per_point,
                },
            );
            let mut pass = clearing_pass(encoder, &target_view, None, Some(depth), background);
            pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
            pass.set_scissor_rect(x, y, w, h);
            self.moving.draw(&mut pass);
            return;
        }
        let samples = self.still.sample_count;
        if self.cache.as_ref().is_none_or(|c| c.size != [w, h]) {
            let cache_texture = texture(
                device,
                [w, h],
                1,
                self.format,
                wgpu::TextureUsages::TEXTURE_BINDING,
            );
            let view = cache_texture.create_view(&Default::default());
            self.cache = Some(Cache {
                source: self.blit.source(device, &view),
                view,
                msaa_color: (samples > 1).then(|| attachment(device, [w, h], samples, self.format)),
                depth: attachment(device, [w, h], samples, DEPTH_FORMAT),
                size: [w, h],
                holds: None,
            });
        }
        let cache = self.cache.as_mut().expect("just made");
        if cache.holds.as_ref() != Some(request) {
            self.still.prepare(
                device,
                queue,
                &request.scene,
                ViewRect::whole(w, h, request.pixels_per_point),
            );
            let (color, resolve) = match &cache.msaa_color {
                Some(msaa) => (msaa, Some(&cache.view)),
                None => (&cache.view, None),
            };
            let mut pass = clearing_pass(encoder, color, resolve, Some(&cache.depth), background);
            self.still.draw(&mut pass);
            drop(pass);
            cache.holds = Some(request.clone());
        }
        let mut pass = clearing_pass(encoder, &target_view, None, None, background);
        self.blit.draw(&mut pass, &cache.source, [x, y], [w, h]);
    }
}
