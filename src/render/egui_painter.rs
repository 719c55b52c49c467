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

/// How a run of a mesh's triangles is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Fill {
    /// Colour times texel, blended over what is there: anything egui paints.
    Blended,
    /// Colour alone, not blended: triangles that egui paints in one opaque colour (on the
    /// atlas's white texel), where the blended result is that colour exactly.
    Opaque,
}

/// A run of one mesh: its indices in the shared index buffer, under its clip rectangle.
struct Draw {
    image: TextureId,
    indices: Range<u32>,
    /// x, y, width, height in pixels, never empty.
    scissor: [u32; 4],
    fill: Fill,
}

/// The least area (pixels) for which a run of opaque triangles gets a draw of its own: the
/// panel's background and its large boxes. Smaller runs (a slider's rail, a checkbox) are
/// drawn blended with their neighbours, which paints the same pixels in fewer draws.
const LEAST_OPAQUE_RUN_PIXELS: f32 = 4096.0;

/// Whether egui paints this vertex in one opaque colour: on the font atlas's white texel
/// (`WHITE_UV`), with alpha 255.
fn is_opaque_colour(vertex: &Vertex) -> bool {
    vertex.uv == egui::epaint::WHITE_UV && vertex.color.a() == 255
}

/// A mesh's triangles (in `mesh.indices`, three at a time) as runs in egui's order, each to
/// be drawn one way: blended, or (in runs of at least `LEAST_OPAQUE_RUN_PIXELS`) opaque.
/// Painting the runs in this order paints what painting the whole mesh blended does: an
/// opaque triangle on the white texel blends to its own colour.
fn fill_runs(mesh: &egui::Mesh, pixels_per_point: f32) -> Vec<(Fill, Range<usize>)> {
    let (triangles, _) = mesh.indices.as_chunks::<3>();
    let is_font_atlas = mesh.texture_id == TextureId::default();
    let mut runs: Vec<(Fill, Range<usize>, f32)> = Vec::new();
    for (n, triangle) in triangles.iter().enumerate() {
        let corners = (*triangle).map(|i| &mesh.vertices[i as usize]);
        let fill = if is_font_atlas && corners.iter().all(|v| is_opaque_colour(v)) {
            Fill::Opaque
        } else {
            Fill::Blended
        };
        let [a, b, c] = corners.map(|v| v.pos);
        let (u, v) = (b - a, c - a);
        let area = 0.5 * (u.x * v.y - u.y * v.x).abs() * pixels_per_point * pixels_per_point;
        let range = 3 * n..3 * n + 3;
        match runs.last_mut() {
            Some((last, indices, total)) if *last == fill => {
                indices.end = range.end;
                *total += area;
            }
            _ => runs.push((fill, range, area)),
        }
    }
    let mut merged: Vec<(Fill, Range<usize>)> = Vec::new();
    for (fill, indices, area) in runs {
        let fill = if fill == Fill::Opaque && area < LEAST_OPAQUE_RUN_PIXELS {
            Fill::Blended
        } else {
            fill
        };
        match merged.last_mut() {
            Some((last, run)) if *last == fill => run.end = indices.end,
            _ => merged.push((fill, indices)),
        }
    }
    merged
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
    opaque_pipeline: wgpu::RenderPipeline,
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
        let pipeline_for = |entry_point: &str, blend: Option<wgpu::BlendState>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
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
                    entry_point: Some(entry_point),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        // egui's colours are premultiplied.
        let pipeline = pipeline_for(
            "fs_main",
            Some(wgpu::BlendState {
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
        );
        let opaque_pipeline = pipeline_for("fs_opaque", None);
        EguiPainter {
            pipeline,
            opaque_pipeline,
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
            for (fill, run) in fill_runs(mesh, screen.pixels_per_point) {
                self.draws.push(Draw {
                    image: mesh.texture_id,
                    indices: start + run.start as u32..start + run.end as u32,
                    scissor,
                    fill,
                });
            }
        }
        self.vertices
            .write(device, queue, bytemuck::cast_slice(&vertices));
        self.indices
            .write(device, queue, bytemuck::cast_slice(&indices));
    }

    /// How many of the prepared frame's draws are opaque runs (see `fill_runs`).
    pub fn opaque_runs(&self) -> usize {
        self.draws.iter().filter(|d| d.fill == Fill::Opaque).count()
    }

    /// Draws the prepared meshes into `pass` (over the whole target).
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'_>) {
        let (Some(vertices), Some(indices)) = (&self.vertices.buffer, &self.indices.buffer) else {
            return;
        };
        if self.draws.is_empty() {
            return;
        }
        pass.set_bind_group(0, &self.screen_bind_group, &[]);
        pass.set_vertex_buffer(0, vertices.slice(..));
        pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
        let mut bound = None;
        for draw in &self.draws {
            if bound != Some(draw.fill) {
                pass.set_pipeline(match draw.fill {
                    Fill::Blended => &self.pipeline,
                    Fill::Opaque => &self.opaque_pipeline,
                });
                bound = Some(draw.fill);
            }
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
    use egui::{Color32, Pos2, Rect, pos2};

    /// A mesh on the font atlas: rectangles in order, each in its colour, on the white texel
    /// or (for `textured`) on another texel, as a glyph is.
    fn mesh_of(rects: &[(Rect, Color32, bool)]) -> egui::Mesh {
        let mut mesh = egui::Mesh::default();
        for &(rect, color, textured) in rects {
            let uv = if textured {
                Rect::from_min_max(pos2(0.1, 0.1), pos2(0.2, 0.2))
            } else {
                Rect::from_min_max(egui::epaint::WHITE_UV, egui::epaint::WHITE_UV)
            };
            mesh.add_rect_with_uv(rect, uv, color);
        }
        mesh
    }

    fn square(side: f32) -> Rect {
        Rect::from_min_size(Pos2::ZERO, egui::vec2(side, side))
    }

    #[test]
    fn large_opaque_runs_are_drawn_opaque_and_everything_else_blended_in_order() {
        let opaque = Color32::from_rgb(240, 240, 240);
        let translucent = Color32::from_rgba_premultiplied(20, 20, 20, 128);
        let mesh = mesh_of(&[
            (square(100.0), opaque, false),      // the panel: 10 000 px
            (square(100.0), opaque, false),      // a box on it, the same run
            (square(10.0), opaque, true),        // a glyph
            (square(10.0), opaque, false),       // a small fill: 100 px
            (square(100.0), translucent, false), // translucent: blended
            (square(70.0), opaque, false),       // 4 900 px
        ]);
        assert_eq!(
            fill_runs(&mesh, 1.0),
            vec![
                (Fill::Opaque, 0..12),
                (Fill::Blended, 12..30),
                (Fill::Opaque, 30..36),
            ]
        );
        // At 2 pixels a point, the small fill's 400 px are still blended, and the glyph's.
        assert_eq!(fill_runs(&mesh, 2.0)[1], (Fill::Blended, 12..30));
        // At half a pixel a point the last square is 1 225 px: blended with the rest.
        assert_eq!(
            fill_runs(&mesh, 0.5),
            vec![(Fill::Opaque, 0..12), (Fill::Blended, 12..36)]
        );
    }

    #[test]
    fn only_the_font_atlas_white_texel_is_known_to_be_white() {
        let mut mesh = mesh_of(&[(square(100.0), Color32::WHITE, false)]);
        assert_eq!(fill_runs(&mesh, 1.0), vec![(Fill::Opaque, 0..6)]);
        mesh.texture_id = TextureId::User(7);
        assert_eq!(fill_runs(&mesh, 1.0), vec![(Fill::Blended, 0..6)]);
    }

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
