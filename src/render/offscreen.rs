//! An offscreen target (multisampled colour, its resolved copy, depth, the copy the labels
//! are drawn on) and the readback of the labelled image, rows padded to 256 bytes as wgpu
//! copies them.

use super::{COLOR_FORMAT, DEPTH_FORMAT, PLAIN_FORMAT, RenderError};
use crate::scene::Rgba;

pub struct OffscreenTarget {
    pub width: u32,
    pub height: u32,
    pub sample_count: u32,
    /// The multisampled colour target; `None` when the pass draws straight into `resolved`.
    msaa_view: Option<wgpu::TextureView>,
    pub resolved: wgpu::Texture,
    pub resolved_view: wgpu::TextureView,
    /// The label pass's own copy of the 3D image; `None` where the pass draws on a plain
    /// view of `resolved` itself.
    labelled: Option<wgpu::Texture>,
    /// Where the label pass draws, over the 3D image.
    pub labelled_view: wgpu::TextureView,
    depth_view: wgpu::TextureView,
    /// The buffer the image is copied into for reading, made on the first readback.
    readback: Option<wgpu::Buffer>,
}

/// A 2D texture of `size` pixels; `view_formats` are the other formats it may be viewed in.
pub fn texture(
    device: &wgpu::Device,
    label: &str,
    size: [u32; 2],
    samples: u32,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
    view_formats: &[wgpu::TextureFormat],
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: samples,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats,
    })
}

impl OffscreenTarget {
    /// A target of `width × height` at `sample_count`; `reinterpret`: whether the device can
    /// view a texture without its sRGB-ness (`GpuContext::can_reinterpret_srgb`).
    pub fn new(
        device: &wgpu::Device,
        width: u32,
        height: u32,
        sample_count: u32,
        reinterpret: bool,
    ) -> OffscreenTarget {
        let attachment = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let msaa = (sample_count > 1).then(|| {
            texture(
                device,
                "msaa colour",
                [width, height],
                sample_count,
                COLOR_FORMAT,
                attachment,
                &[],
            )
        });
        let resolved = texture(
            device,
            "resolved colour",
            [width, height],
            1,
            COLOR_FORMAT,
            attachment | wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::TEXTURE_BINDING,
            if reinterpret { &[PLAIN_FORMAT] } else { &[] },
        );
        // The same bytes without sRGB decoding, for the label pass: egui blends its
        // premultiplied sRGB colours in sRGB space, and through an sRGB target a glyph's edge
        // in the background's colour comes out darker than the background (a grey smear
        // round every haloed label). A plain view of `resolved` where the device allows
        // one; a copy where it cannot reinterpret a texture's format (GL).
        let labelled = (!reinterpret).then(|| {
            texture(
                device,
                "labelled colour",
                [width, height],
                1,
                PLAIN_FORMAT,
                attachment | wgpu::TextureUsages::COPY_SRC | wgpu::TextureUsages::COPY_DST,
                &[],
            )
        });
        let labelled_view = match &labelled {
            Some(copy) => copy.create_view(&Default::default()),
            None => resolved.create_view(&wgpu::TextureViewDescriptor {
                format: Some(PLAIN_FORMAT),
                ..Default::default()
            }),
        };
        let depth = texture(
            device,
            "depth",
            [width, height],
            sample_count,
            DEPTH_FORMAT,
            attachment,
            &[],
        );
        OffscreenTarget {
            width,
            height,
            sample_count,
            msaa_view: msaa.map(|t: wgpu::Texture| t.create_view(&Default::default())),
            resolved_view: resolved.create_view(&Default::default()),
            resolved,
            labelled_view,
            labelled,
            depth_view: depth.create_view(&Default::default()),
            readback: None,
        }
    }

    /// Begins the 3D pass: clears to `background` (linear), resolves into `resolved`.
    pub fn begin_pass<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        background: Rgba,
    ) -> wgpu::RenderPass<'e> {
        let (color, resolve) = match &self.msaa_view {
            Some(msaa) => (msaa, Some(&self.resolved_view)),
            None => (&self.resolved_view, None),
        };
        super::passes::clearing_pass(encoder, color, resolve, Some(&self.depth_view), background)
    }

    /// Whether the label pass draws into a texture of its own, which the 3D image is first
    /// put into (`copy_for_labels`).
    pub fn needs_label_copy(&self) -> bool {
        self.labelled.is_some()
    }

    /// Records the 3D image put into the label pass's texture, where it has one: drawn by
    /// `blit` (made for `PLAIN_FORMAT`, encoding as it stores), byte for byte. Not a texture
    /// copy: WebGL2 refuses one from an sRGB texture into a plain one (glCopyTexSubImage2D's
    /// "invalid copy texture format combination"), which left a page's PNG with only its
    /// labels.
    pub fn copy_for_labels(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        blit: &super::blit::Blit,
    ) {
        if self.labelled.is_none() {
            return;
        }
        let source = blit.source(device, &self.resolved_view);
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("3d image for the labels"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.labelled_view,
                resolve_target: None,
                depth_slice: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let size = [self.width, self.height];
        blit.draw(&mut pass, &source, [0, 0], size, [0, 0, size[0], size[1]]);
    }

    /// Copies the labelled image back: RGBA8, sRGB-encoded, rows top to bottom.
    pub fn read_back(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Result<Vec<u8>, RenderError> {
        self.start_read_back(device, queue).finish(device)
    }

    /// Begins `read_back`: the copy is submitted and the buffer asked for; `Readback`
    /// gives the pixels once the GPU has answered.
    pub fn start_read_back(&mut self, device: &wgpu::Device, queue: &wgpu::Queue) -> Readback {
        start_read(
            device,
            queue,
            self.labelled.as_ref().unwrap_or(&self.resolved),
            self.width,
            self.height,
            &mut self.readback,
        )
    }
}

/// Copies a 4-byte-per-texel texture back, rows top to bottom, through the buffer in `cache`
/// (made on first use).
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
    cache: &mut Option<wgpu::Buffer>,
) -> Result<Vec<u8>, RenderError> {
    start_read(device, queue, texture, width, height, cache).finish(device)
}

/// A texture's copy on its way back from the GPU.
pub struct Readback {
    buffer: wgpu::Buffer,
    unpadded: usize,
    padded: usize,
    height: u32,
    /// The mapping's answer, once it has come.
    answer: std::sync::Arc<std::sync::Mutex<Option<Result<(), wgpu::BufferAsyncError>>>>,
}

/// Submits the copy of `texture` into the buffer in `cache` (made on first use) and asks
/// for the buffer's mapping.
fn start_read(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    width: u32,
    height: u32,
    cache: &mut Option<wgpu::Buffer>,
) -> Readback {
    let unpadded = width as usize * 4;
    let padded = unpadded.div_ceil(256) * 256;
    let size = (padded * height as usize) as u64;
    let buffer = cache
        .get_or_insert_with(|| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("readback"),
                size,
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            })
        })
        .clone();
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture,
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded as u32),
                rows_per_image: Some(height),
            },
        },
        wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let answer = std::sync::Arc::new(std::sync::Mutex::new(None));
    let told = answer.clone();
    buffer
        .slice(..)
        .map_async(wgpu::MapMode::Read, move |result| {
            if let Ok(mut answer) = told.lock() {
                *answer = Some(result);
            }
        });
    Readback {
        buffer,
        unpadded,
        padded,
        height,
        answer,
    }
}

impl Readback {
    /// Waits for the GPU and returns the pixels.
    pub fn finish(self, device: &wgpu::Device) -> Result<Vec<u8>, RenderError> {
        device.poll(wgpu::PollType::wait_indefinitely())?;
        self.try_finish(device)?.ok_or(RenderError::NotYetRead)
    }

    /// The pixels if the GPU has answered, else `None` without waiting (a web page cannot
    /// wait: WebGL tells a copy finished only between the page's tasks, so the page asks again
    /// at its next frame).
    pub fn try_finish(&self, device: &wgpu::Device) -> Result<Option<Vec<u8>>, RenderError> {
        device.poll(wgpu::PollType::Poll)?;
        let answer = self.answer.lock().map_or(None, |mut a| a.take());
        let Some(answer) = answer else {
            return Ok(None);
        };
        answer?;
        let slice = self.buffer.slice(..);
        let mapped = slice.get_mapped_range()?;
        let mut pixels = vec![0u8; self.unpadded * self.height as usize];
        copy_rows(&mapped, self.padded, &mut pixels, self.unpadded);
        drop(mapped);
        self.buffer.unmap();
        Ok(Some(pixels))
    }
}

/// Copies rows `padded` bytes apart in `from` into rows `unpadded` apart in `to`, the two
/// halves on two threads: for a large image most of the time is the kernel giving `to` its
/// pages, and two cores take them twice as fast (12 ms of CPU at 1600×1200 in one thread).
fn copy_rows(from: &[u8], padded: usize, to: &mut [u8], unpadded: usize) {
    let rows = to.len() / unpadded.max(1);
    let copy = |from: &[u8], to: &mut [u8]| {
        for (source, row) in from.chunks(padded).zip(to.chunks_mut(unpadded)) {
            row.copy_from_slice(&source[..unpadded]);
        }
    };
    if rows < 64 {
        return copy(from, to);
    }
    let half = rows / 2;
    let (top, bottom) = to.split_at_mut(half * unpadded);
    let (from_top, from_bottom) = from.split_at(half * padded);
    crate::side_by_side::join(|| copy(from_top, top), || copy(from_bottom, bottom));
}

/// On a transparent background the blended colours are premultiplied by their coverage;
/// PNG wants straight alpha. Divides it out, in linear light.
pub fn unpremultiply_srgb(pixels: &mut [u8]) {
    use crate::scene::palette::{linear_to_srgb, srgb_to_linear};
    let to_linear = |c: u8| srgb_to_linear(c as f32 / 255.0);
    let to_srgb = |c: f32| (linear_to_srgb(c) * 255.0 + 0.5) as u8;
    for px in pixels.chunks_exact_mut(4) {
        let alpha = px[3] as f32 / 255.0;
        if alpha > 0.0 && alpha < 1.0 {
            for c in &mut px[..3] {
                *c = to_srgb(to_linear(*c) / alpha);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unpremultiply_leaves_opaque_and_clear_pixels() {
        let mut px = [10, 20, 30, 255, 0, 0, 0, 0, 128, 128, 128, 128];
        unpremultiply_srgb(&mut px);
        assert_eq!(&px[..8], &[10, 20, 30, 255, 0, 0, 0, 0]);
        assert!(px[8] > 128 && px[11] == 128);
    }

    #[test]
    fn rows_lose_their_padding_in_order_on_one_thread_or_two() {
        for rows in [3usize, 64, 101] {
            let (unpadded, padded) = (12, 16);
            let from: Vec<u8> = (0..rows * padded).map(|i| (i % 251) as u8).collect();
            let mut to = vec![0u8; rows * unpadded];
            copy_rows(&from, padded, &mut to, unpadded);
            for (r, row) in to.chunks(unpadded).enumerate() {
                assert_eq!(
                    row,
                    &from[r * padded..r * padded + unpadded],
                    "{rows} rows, row {r}"
                );
            }
        }
    }
}
