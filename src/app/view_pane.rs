//! The 3D view in the window, drawn by the same `Renderer` as the headless figures into a
//! picture the size of the view (in linear light, an sRGB texture), which a blit pass puts
//! into the window's frame (a draw, not a copy: many surfaces cannot be copied into), the
//! labels painted over it by egui's painter. The frame itself is egui's plain (not sRGB)
//! format, so that the panel and the labels blend as egui means them to, as the PNG's label
//! pass does.
//!
//! While the picture changes from frame to frame (a slider dragged, an animation playing,
//! the camera orbiting) it is drawn with one sample per pixel (its lines and the sphere's
//! outline are anti-aliased by their own coverage); once it holds still it is drawn once
//! more with the adapter's samples per pixel (4× on a GPU, as `render` draws), and later
//! frames (the panel redrawn for a hover, say) only blit it. On a software rasteriser the
//! adapter's samples are 1 too, so the quick frame already is the still one and is kept.
//!
//! Its captions have a band of their own at the top of the view (`CaptionBand`), steady
//! as the angles and the camera move.
//!
//! For a screen reader the view is an image in egui's AccessKit tree, named by the figure's
//! title and described in the figures' own words (`scene::describe`), described again only
//! when what it shows changes (not as the camera orbits).

use crate::render::blit::{Blit, BlitSource};
use crate::render::caption_band::CaptionBand;
use crate::render::draw_data::ViewRect;
use crate::render::labels::paint_labels;
use crate::render::offscreen::texture;
use crate::render::passes::clearing_pass;
use crate::render::{COLOR_FORMAT, DEPTH_FORMAT, GpuContext, PLAIN_FORMAT, Renderer};
use crate::scene::describe::{Description, describe};
use crate::scene::palette::srgb8;
use crate::scene::{Params, Scene, build_raster_scene};
use crate::ui::view_words;

/// What the frame's 3D pass draws: recorded by the UI pass, drawn by `encode`.
#[derive(Clone, Debug, PartialEq)]
struct ViewRequest {
    scene: Scene,
    /// x, y, width, height in framebuffer pixels.
    rect: [u32; 4],
    pixels_per_point: f32,
    full: bool,
}

/// The picture, the size of the view, and what it shows.
struct Picture {
    view: wgpu::TextureView,
    source: BlitSource,
    /// The one-sample depth of the quick frames (and of the still one at one sample).
    depth: wgpu::TextureView,
    /// The still frame's multisampled colour (resolved into `view`) and depth; none at one
    /// sample.
    multisampled: Option<(wgpu::TextureView, wgpu::TextureView)>,
    size: [u32; 2],
    /// The request its still frame was drawn for; `None` until drawn, or after a quick one.
    holds: Option<ViewRequest>,
    /// Where its last 3D pass drew (x, y, width, height): the rest is background, which the
    /// frame's clear already holds, so only this part is blitted (on a software rasteriser
    /// the blit costs by the pixel: 3 ms for all of a 880×720 view).
    painted: [u32; 4],
}

pub struct ViewPane {
    moving: Renderer,
    /// The still frame's renderer, at the adapter's samples; none at one sample, where the
    /// quick frame's renderer draws the still frame too (its pipelines are not made twice:
    /// on WebGL each is a program the browser compiles before the first frame).
    still: Option<Renderer>,
    still_samples: u32,
    blit: Blit,
    picture: Option<Picture>,
    request: Option<ViewRequest>,
    last: Option<(Params, [u32; 4], f32)>,
    /// The view in words, and what it was said for (the params without the camera and the
    /// animation's moment, which the words do not tell).
    words: Option<(Params, Description)>,
    /// The format the blit reads the picture in, where it is not the picture's own.
    plain_view: Option<wgpu::TextureFormat>,
    /// Whether the frames are sRGB (they take the background in linear light, as the
    /// picture does) or plain (they take it encoded).
    srgb_frame: bool,
    /// How many 3D passes it has drawn (quick and still ones).
    passes_drawn: u64,
    /// Blits all of the picture, not only where it was drawn (to test that the two agree).
    blit_whole: bool,
    /// How many picture textures it has made (a new one for each new size).
    pictures_made: u64,
    /// The top of the view kept for the captions.
    caption_band: CaptionBand,
}

fn attachment(
    device: &wgpu::Device,
    size: [u32; 2],
    samples: u32,
    format: wgpu::TextureFormat,
) -> wgpu::TextureView {
    texture(
        device,
        "view attachment",
        size,
        samples,
        format,
        wgpu::TextureUsages::RENDER_ATTACHMENT,
        &[],
    )
    .create_view(&Default::default())
}

impl ViewPane {
    /// A pane drawing into frames of `format` (sRGB or not), its still picture at
    /// `still_samples` per pixel.
    pub fn new(gpu: &GpuContext, format: wgpu::TextureFormat, still_samples: u32) -> ViewPane {
        let device = &gpu.device;
        // Into a plain frame, the picture's sRGB bytes go as they are, through a plain view
        // of it where the device has one (not GL, whose blit encodes them again).
        let plain_view = (!format.is_srgb() && gpu.can_reinterpret_srgb()).then_some(PLAIN_FORMAT);
        ViewPane {
            moving: Renderer::new(device, 1, COLOR_FORMAT),
            still: (still_samples > 1).then(|| Renderer::new(device, still_samples, COLOR_FORMAT)),
            still_samples,
            blit: Blit::new(device, format, plain_view.is_some()),
            plain_view,
            srgb_frame: format.is_srgb(),
            picture: None,
            request: None,
            last: None,
            words: None,
            passes_drawn: 0,
            blit_whole: false,
            pictures_made: 0,
            caption_band: CaptionBand::default(),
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
        let mut scene = build_raster_scene(params, f64::from(rect_px[2]), f64::from(rect_px[3]));
        self.caption_band
            .fit(params, &mut scene, [rect_px[2], rect_px[3]], ppp);
        paint_labels(ui.painter(), &scene, rect);
        let told = Params {
            camera: Default::default(),
            animation: None,
            ..*params
        };
        if self.words.as_ref().is_none_or(|(p, _)| *p != told) {
            self.words = Some((told, describe(params, &scene)));
        }
        if let Some((_, description)) = &self.words {
            view_words::describe_view(ui, rect, description);
        }
        self.request = Some(ViewRequest {
            scene,
            rect: rect_px,
            pixels_per_point: ppp,
            full: same,
        });
        self.last = Some((*params, rect_px, ppp));
    }

    /// The view's picture (sRGB, its whole area drawn), once `draw_picture` has drawn it.
    pub fn picture(&self) -> Option<&wgpu::TextureView> {
        self.picture.as_ref().map(|p| &p.view)
    }

    /// The view in words, as its node in the AccessKit tree says it (after the first `show`).
    pub fn description(&self) -> Option<&Description> {
        self.words.as_ref().map(|(_, d)| d)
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
        let target_view = target.create_view(&Default::default());
        let background = self
            .request
            .as_ref()
            .map_or([1.0; 4], |r| r.scene.background);
        let frame_background = if self.srgb_frame {
            background
        } else {
            srgb8(background).map(|byte| f32::from(byte) / 255.0)
        };
        let blit_whole = self.blit_whole;
        let Some(drawn) = self.draw_picture(gpu, encoder, size) else {
            clearing_pass(encoder, &target_view, None, None, background);
            return;
        };
        let mut pass = clearing_pass(encoder, &target_view, None, None, frame_background);
        let only = if blit_whole {
            [0, 0, drawn.size[0], drawn.size[1]]
        } else {
            drawn.painted
        };
        let source = &self.picture.as_ref().expect("drawn").source;
        self.blit
            .draw(&mut pass, source, drawn.at, drawn.size, only);
    }

    /// Records the 3D pass of this frame's view into its picture (a texture the size of the
    /// view, drawn again only where it changed or gains samples), for a frame of `size`
    /// pixels; `None` where no view is shown. The window blits the picture into its frame;
    /// the web page shows it as an egui image.
    pub fn draw_picture(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        size: [u32; 2],
    ) -> Option<DrawnPicture> {
        let GpuContext { device, queue, .. } = gpu;
        let request = self.request.as_ref()?;
        let background = request.scene.background;
        let [x, y, w, h] = request.rect;
        let (w, h) = (
            w.min(size[0].saturating_sub(x)),
            h.min(size[1].saturating_sub(y)),
        );
        if w == 0 || h == 0 {
            return None;
        }
        let samples = self.still_samples;
        if self.picture.as_ref().is_none_or(|c| c.size != [w, h]) {
            let picture = texture(
                device,
                "view picture",
                [w, h],
                1,
                COLOR_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
                self.plain_view.as_slice(),
            );
            let view = picture.create_view(&Default::default());
            let read = picture.create_view(&wgpu::TextureViewDescriptor {
                format: self.plain_view,
                ..Default::default()
            });
            self.pictures_made += 1;
            self.picture = Some(Picture {
                source: self.blit.source(device, &read),
                view,
                depth: attachment(device, [w, h], 1, DEPTH_FORMAT),
                multisampled: (samples > 1).then(|| {
                    (
                        attachment(device, [w, h], samples, COLOR_FORMAT),
                        attachment(device, [w, h], samples, DEPTH_FORMAT),
                    )
                }),
                size: [w, h],
                holds: None,
                painted: [0, 0, w, h],
            });
        }
        let picture = self.picture.as_mut().expect("just made");
        let whole = ViewRect::whole(w, h, request.pixels_per_point);
        if !request.full {
            self.moving.prepare(device, queue, &request.scene, whole);
            let mut pass = clearing_pass(
                encoder,
                &picture.view,
                None,
                Some(&picture.depth),
                background,
            );
            self.moving.draw(&mut pass);
            drop(pass);
            self.passes_drawn += 1;
            picture.painted = self.moving.painted();
            // At one sample the quick frame is the still frame too: nothing to refine.
            picture.holds = (samples == 1).then(|| ViewRequest {
                full: true,
                ..request.clone()
            });
        } else if picture.holds.as_ref() != Some(request) {
            let still = self.still.as_mut().unwrap_or(&mut self.moving);
            still.prepare(device, queue, &request.scene, whole);
            let (color, resolve, depth) = match &picture.multisampled {
                Some((color, depth)) => (color, Some(&picture.view), depth),
                None => (&picture.view, None, &picture.depth),
            };
            let mut pass = clearing_pass(encoder, color, resolve, Some(depth), background);
            still.draw(&mut pass);
            drop(pass);
            self.passes_drawn += 1;
            picture.painted = still.painted();
            picture.holds = Some(request.clone());
        }
        Some(DrawnPicture {
            at: [x, y],
            size: [w, h],
            painted: picture.painted,
            generation: self.pictures_made,
        })
    }
}

/// Where the view's picture goes in the frame after `draw_picture`, and which texture
/// holds it (`ViewPane::picture`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawnPicture {
    /// Its top-left corner in the frame, in pixels.
    pub at: [u32; 2],
    pub size: [u32; 2],
    /// Where its last 3D pass drew; the rest is background.
    painted: [u32; 4],
    /// Counts the textures the pane has made: a new number is a new texture.
    pub generation: u64,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::build_scene;

    /// The 3D passes drawn for a quick frame and then the same view held still.
    fn passes_for_a_move_then_a_pause(still_samples: u32) -> u64 {
        let gpu = GpuContext::headless().expect("an adapter (Mesa's software ones do)");
        let format = wgpu::TextureFormat::Rgba8Unorm;
        let mut pane = ViewPane::new(&gpu, format, still_samples);
        let size = [64, 48];
        let target = crate::app::studio::frame_texture(&gpu.device, format, size);
        let scene = build_scene(&Params::default(), 64.0 / 48.0);
        for full in [false, true, true] {
            pane.request = Some(ViewRequest {
                scene: scene.clone(),
                rect: [0, 0, size[0], size[1]],
                pixels_per_point: 1.0,
                full,
            });
            let mut encoder = gpu.device.create_command_encoder(&Default::default());
            pane.encode(&gpu, &mut encoder, &target, size);
            gpu.queue.submit([encoder.finish()]);
        }
        pane.passes_drawn
    }

    /// The frame a pane draws for `params` at `size`, read back; `blit_whole`: all of the
    /// picture blitted, not only where it was drawn.
    fn frame_bytes(
        gpu: &GpuContext,
        format: wgpu::TextureFormat,
        params: &Params,
        blit_whole: bool,
    ) -> (Vec<u8>, [u32; 4]) {
        let size = [240, 180];
        let mut pane = ViewPane::new(gpu, format, 1);
        pane.blit_whole = blit_whole;
        let target = crate::app::studio::frame_texture(&gpu.device, format, size);
        // The view beside a panel, as in the window.
        let rect = [40, 0, 200, 180];
        pane.request = Some(ViewRequest {
            scene: build_scene(params, 200.0 / 180.0),
            rect,
            pixels_per_point: 1.0,
            full: false,
        });
        let mut encoder = gpu.device.create_command_encoder(&Default::default());
        pane.encode(gpu, &mut encoder, &target, size);
        gpu.queue.submit([encoder.finish()]);
        let bytes = crate::render::offscreen::read_texture(
            &gpu.device,
            &gpu.queue,
            &target,
            size[0],
            size[1],
            &mut None,
        )
        .expect("read back");
        let painted = pane.picture.expect("drawn").painted;
        (bytes, painted)
    }

    #[test]
    fn blitting_only_where_the_view_was_drawn_changes_no_pixel() {
        use crate::scene::params::Background;
        let mut tried = 0;
        for backends in [wgpu::Backends::GL, wgpu::Backends::VULKAN] {
            let Ok(gpu) = GpuContext::headless_on(&[backends]) else {
                continue;
            };
            tried += 1;
            let dark = Params {
                background: Background::Dark,
                ..Params::default()
            };
            let mut near = Params::default();
            near.camera.distance = 2.6;
            for format in [
                wgpu::TextureFormat::Rgba8Unorm,
                wgpu::TextureFormat::Rgba8UnormSrgb,
            ] {
                for (name, params) in [
                    ("default", Params::default()),
                    ("dark", dark),
                    ("near", near),
                ] {
                    let (whole, _) = frame_bytes(&gpu, format, &params, true);
                    let (part, painted) = frame_bytes(&gpu, format, &params, false);
                    let differing = whole.iter().zip(&part).filter(|(a, b)| a != b).count();
                    assert_eq!(
                        differing, 0,
                        "{backends:?} {format:?} {name}: {differing} bytes differ (painted {painted:?})"
                    );
                    if name != "near" {
                        assert!(
                            painted[2] * painted[3] < 200 * 180 * 9 / 10,
                            "{name}: the painted box {painted:?} should leave some of the view out"
                        );
                    }
                }
            }
        }
        assert!(tried > 0, "no adapter on GL or Vulkan");
    }

    #[test]
    fn a_still_view_is_drawn_again_only_where_it_gains_samples() {
        assert_eq!(
            passes_for_a_move_then_a_pause(1),
            1,
            "one sample: the quick frame is kept"
        );
        assert_eq!(
            passes_for_a_move_then_a_pause(4),
            2,
            "4×: refined once, then only blitted"
        );
    }
}
