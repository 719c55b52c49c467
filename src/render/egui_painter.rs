//! Paints egui's tessellated output (its meshes, clip rectangles and textures) into a plain,
//! gamma-encoded target with one small shader, for the window's panel and for the labels of
//! every figure. It paints what egui-wgpu's renderer paints (a test holds it to that), at a
//! third to a quarter of the cost on a software rasteriser: see `shaders/egui.wgsl`.

use egui::epaint::textures::{TextureFilter, TextureOptions, TextureWrapMode, TexturesDelta};
use egui::epaint::{ClippedPrimitive, ImageData, ImageDelta, Primitive, TextureId, Vertex};
use std::collections::HashMap;
use std::ops::Range;

/// The egui shader, with the shared uniforms in front as every shader is loaded.
pub const EGUI_WGSL: &str = concat!(
    include_str!("../../shaders/include/globals.wgsl"),
    include_str!("../../shaders/egui.wgsl")
);

/// The frame egui paints: its size in pixels and egui's pixels per point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Screen {
    pub size_in_pixels: [u32; 2],
    pub pixels_per_point: f32,
}

/// One texture egui asked for (the font atlas, or an image), bound for drawing.
struct Image {
    texture: wgpu::Texture,
    bind_group: wgpu::BindGroup,
}

/// One mesh of the frame: its indices in the shared index buffer, under its clip rectangle.
struct Draw {
    image: TextureId,
    indices: Range<u32>,
    /// x, y, width, height in pixels, never empty.
    scissor: [u32; 4],
}

/// A buffer of one usage that grows (to the next power of two) when a frame needs more.
struct GrowingBuffer {
    usage: wgpu::BufferUsages,
    buffer: Option<wgpu::Buffer>,
}

impl GrowingBuffer {
    fn new(usage: wgpu::BufferUsages) -> GrowingBuffer {
        GrowingBuffer {
            usage: usage | wgpu::BufferUsages::COPY_DST,
            buffer: None,
        }
    }

    /// Writes `bytes` (a multiple of 4 long) at its start, making it larger first if need be.
    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let needed = (bytes.len() as u64).max(4).next_power_of_two();
        if self.buffer.as_ref().is_none_or(|b| b.size() < needed) {
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("egui meshes"),
                size: needed,
                usage: self.usage,
                mapped_at_creation: false,
            }));
        }
        if !bytes.is_empty() {
            queue.write_buffer(self.buffer.as_ref().expect("just made"), 0, bytes);
        }
    }
}

pub struct EguiPainter {
    pipeline: wgpu::RenderPipeline,
    screen_buffer: wgpu::Buffer,
    screen_bind_group: wgpu::BindGroup,
    image_layout: wgpu::BindGroupLayout,
    images: HashMap<TextureId, Image>,
    samplers: HashMap<TextureOptions, wgpu::Sampler>,
    vertices: GrowingBuffer,
    indices: GrowingBuffer,
    draws: Vec<Draw>,
}

/// The clip rectangle in pixels, rounded and clamped to the target as egui-wgpu does;
/// `None` where nothing of it is left.
fn scissor(clip: egui::Rect, screen: Screen) -> Option<[u32; 4]> {
    let [width, height] = screen.size_in_pixels;
    let px = |v: f32| (v * screen.pixels_per_point).round().max(0.0) as u32;
    let (x0, y0) = (px(clip.min.x).min(width), px(clip.min.y).min(height));
    let (x1, y1) = (
        px(clip.max.x).clamp(x0, width),
        px(clip.max.y).clamp(y0, height),
    );
    (x1 > x0 && y1 > y0).then_some([x0, y0, x1 - x0, y1 - y0])
}

fn sampler(device: &wgpu::Device, options: TextureOptions) -> wgpu::Sampler {
    let filter = |f: TextureFilter| match f {
        TextureFilter::Nearest => wgpu::FilterMode::Nearest,
        TextureFilter::Linear => wgpu::FilterMode::Linear,
    };
    let address_mode = match options.wrap_mode {
        TextureWrapMode::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        TextureWrapMode::Repeat => wgpu::AddressMode::Repeat,
        TextureWrapMode::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("egui image"),
        mag_filter: filter(options.magnification),
        min_filter: filter(options.minification),
        address_mode_u: address_mode,
        address_mode_v: address_mode,
        ..Default::default()
    })
}

impl EguiPainter {
    /// A painter for targets of `format`: a plain (not sRGB) one, as egui prefers.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat) -> EguiPainter {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("egui.wgsl"),
            source: wgpu::ShaderSource::Wgsl(EGUI_WGSL.into()),
        });
        let screen_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("egui screen"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let image_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("egui image"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let screen_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("egui screen"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let screen_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("egui screen"),
            layout: &screen_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 1,
                resource: screen_buffer.as_entire_binding(),
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("egui"),
            bind_group_layouts: &[Some(&screen_layout), Some(&image_layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("egui"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<Vertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![
                        0 => Float32x2, 1 => Float32x2, 2 => Unorm8x4
                    ],
                })],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    // egui's colours are premultiplied.
                    blend: Some(wgpu::BlendState {
                        color: wgpu::BlendComponent {
                            src_factor: wgpu::BlendFactor::One,
                            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
                            operation: wgpu::BlendOperation::Add,
                        },
                        alpha: wgpu::BlendComponent {
                            src_factor: wgpu::BlendFactor::OneMinusDstAlpha,
                            dst_factor: wgpu::BlendFactor::One,
                            operation: wgpu::BlendOperation::Add,
                        },
                    }),
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        EguiPainter {
            pipeline,
            screen_buffer,
            screen_bind_group,
            image_layout,
            images: HashMap::new(),
            samplers: HashMap::new(),
            vertices: GrowingBuffer::new(wgpu::BufferUsages::VERTEX),
            indices: GrowingBuffer::new(wgpu::BufferUsages::INDEX),
            draws: Vec::new(),
        }
    }

    /// Makes or updates the textures egui set this frame (call before `prepare`), and takes
    /// the ones it freed, for `free_textures` once the frame is recorded: `textures` is left
    /// empty, as egui asks.
    pub fn set_textures(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        textures: &mut TexturesDelta,
    ) -> Vec<TextureId> {
        for (id, deltas) in textures.set.drain() {
            for delta in &deltas {
                self.set_texture(device, queue, id, delta);
            }
        }
        textures.free.drain().collect()
    }

    fn set_texture(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        id: TextureId,
        delta: &ImageDelta,
    ) {
        let ImageData::Color(image) = &delta.image;
        let [width, height] = image.size.map(|s| s as u32);
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let existing = delta.pos.and_then(|pos| {
            let image = self.images.remove(&id)?;
            Some((image, pos))
        });
        let (texture, origin) = match existing {
            Some((image, [x, y])) => (image.texture, [x as u32, y as u32]),
            None => (
                super::offscreen::texture(
                    device,
                    "egui image",
                    [width, height],
                    1,
                    super::PLAIN_FORMAT,
                    wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    &[],
                ),
                [0, 0],
            ),
        };
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: 0,
                origin: wgpu::Origin3d {
                    x: origin[0],
                    y: origin[1],
                    z: 0,
                },
                aspect: wgpu::TextureAspect::All,
            },
            bytemuck::cast_slice(&image.pixels),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * width),
                rows_per_image: Some(height),
            },
            size,
        );
        let sampler = self
            .samplers
            .entry(delta.options)
            .or_insert_with(|| sampler(device, delta.options));
        let view = texture.create_view(&Default::default());
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("egui image"),
            layout: &self.image_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(sampler),
                },
            ],
        });
        self.images.insert(
            id,
            Image {
                texture,
                bind_group,
            },
        );
    }

    /// Drops the textures egui freed (once the frame that last used them is recorded).
    pub fn free_textures(&mut self, freed: &[TextureId]) {
        for id in freed {
            self.images.remove(id);
        }
    }

    /// Uploads this frame's meshes (one vertex and one index buffer for all of them) and
    /// works out their clip rectangles.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        primitives: &[ClippedPrimitive],
        screen: Screen,
    ) {
        let size_in_points = screen
            .size_in_pixels
            .map(|s| s as f32 / screen.pixels_per_point);
        let uniform = [size_in_points[0], size_in_points[1], 0.0, 0.0];
        queue.write_buffer(&self.screen_buffer, 0, bytemuck::cast_slice(&uniform));
        let mut vertices: Vec<Vertex> = Vec::new();
        let mut indices: Vec<u32> = Vec::new();
        self.draws.clear();
        for ClippedPrimitive {
            clip_rect,
            primitive,
        } in primitives
        {
            // Paint callbacks are not used here: the 3D view is drawn before egui's pass.
            let Primitive::Mesh(mesh) = primitive else {
                continue;
            };
            let Some(scissor) = scissor(*clip_rect, screen) else {
                continue;
            };
            if mesh.indices.is_empty() || !self.images.contains_key(&mesh.texture_id) {
                continue;
            }
            let base = vertices.len() as u32;
            let start = indices.len() as u32;
            vertices.extend_from_slice(&mesh.vertices);
            indices.extend(mesh.indices.iter().map(|i| i + base));
            self.draws.push(Draw {
                image: mesh.texture_id,
                indices: start..indices.len() as u32,
                scissor,
            });
        }
        self.vertices
            .write(device, queue, bytemuck::cast_slice(&vertices));
        self.indices
            .write(device, queue, bytemuck::cast_slice(&indices));
    }

    /// Draws the prepared meshes into `pass` (over the whole target).
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        let (Some(vertices), Some(indices)) = (&self.vertices.buffer, &self.indices.buffer) else {
            return;
        };
        if self.draws.is_empty() {
            return;
        }
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.screen_bind_group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        for draw in &self.draws {
            let [x, y, w, h] = draw.scissor;
            pass.set_scissor_rect(x, y, w, h);
            pass.set_bind_group(1, &self.images[&draw.image].bind_group, &[]);
            pass.draw_indexed(draw.indices.clone(), 0, 0..1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clip_rectangles_round_and_clamp_to_the_target() {
        let screen = Screen {
            size_in_pixels: [200, 100],
            pixels_per_point: 2.0,
        };
        let rect =
            |x0, y0, x1, y1| egui::Rect::from_min_max(egui::pos2(x0, y0), egui::pos2(x1, y1));
        assert_eq!(
            scissor(rect(10.2, 5.0, 20.0, 30.0), screen),
            Some([20, 10, 20, 50])
        );
        assert_eq!(
            scissor(rect(-5.0, -5.0, 500.0, 500.0), screen),
            Some([0, 0, 200, 100])
        );
        assert_eq!(scissor(rect(150.0, 10.0, 160.0, 20.0), screen), None);
        assert_eq!(scissor(rect(10.0, 10.0, 10.1, 20.0), screen), None);
    }
}
