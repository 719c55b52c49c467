//! Puts a still picture into part of a frame by drawing it (a full-viewport triangle that
//! loads each texel), so the window works on surfaces that cannot be copied into, as wgpu's
//! GL surfaces cannot.

/// The blit shader, with the shared uniforms in front as every shader is loaded.
pub const BLIT_WGSL: &str = concat!(
    include_str!("../../shaders/include/globals.wgsl"),
    include_str!("../../shaders/blit.wgsl")
);

/// A pipeline that draws pictures into targets of one colour format.
pub struct Blit {
    layout: wgpu::BindGroupLayout,
    pipeline: wgpu::RenderPipeline,
}

/// One picture, bound for drawing.
pub struct BlitSource {
    bind_group: wgpu::BindGroup,
}

impl Blit {
    /// For targets of `format`, sRGB or not. The pictures drawn are sRGB textures, read as
    /// linear light and encoded again where the target does not do it itself; or, with
    /// `reads_encoded`, plain views of them (their sRGB bytes as they are) for a plain
    /// target, which then takes them unchanged.
    pub fn new(device: &wgpu::Device, format: wgpu::TextureFormat, reads_encoded: bool) -> Blit {
        debug_assert!(!(reads_encoded && format.is_srgb()), "would encode twice");
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("blit.wgsl"),
            source: wgpu::ShaderSource::Wgsl(BLIT_WGSL.into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("blit"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: false },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("blit"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("blit"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some(if format.is_srgb() || reads_encoded {
                    "fs_main"
                } else {
                    "fs_encode_srgb"
                }),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        Blit { layout, pipeline }
    }

    /// Binds `picture` (a view of a texture made with `TEXTURE_BINDING`).
    pub fn source(&self, device: &wgpu::Device, picture: &wgpu::TextureView) -> BlitSource {
        BlitSource {
            bind_group: device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("blit picture"),
                layout: &self.layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(picture),
                }],
            }),
        }
    }

    /// Draws `source` into `pass` at `origin`, `size` pixels (the picture's own size); only
    /// its part `only` (x, y, width, height within the picture).
    pub fn draw(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        source: &BlitSource,
        origin: [u32; 2],
        size: [u32; 2],
        only: [u32; 4],
    ) {
        let [x, y] = origin;
        let [w, h] = size;
        let [left, top] = [only[0].min(w), only[1].min(h)];
        let [width, height] = [only[2].min(w - left), only[3].min(h - top)];
        if width == 0 || height == 0 {
            return;
        }
        pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
        pass.set_scissor_rect(x + left, y + top, width, height);
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &source.bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}
