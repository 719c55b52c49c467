//! The 3D pass: `prepare(&Scene)` uploads what changed, `draw` records the draw calls into a
//! render pass on any target. The same calls serve the window, the PNG and the tests.
//!
//! Draw order: the opaque arrowheads, then the lines and markers (blended, depth-tested,
//! depth-writing), then the translucent sphere (depth-tested, not writing), so everything
//! behind the sphere is seen through it, dimmed. Markers and arrowheads lie on one side of
//! the sphere as a whole (`gpu_data::SIDE_*`, `depth_on_its_side` in the shaders), as the
//! vector path paints them.

use super::DEPTH_FORMAT;
use super::draw_data::{self, ViewRect};
use super::draw_order::DrawStep;
use super::gpu_data::{Globals, MeshVertex, SegmentInstance, SphereCorner};
use crate::scene::Scene;

/// A vertex buffer that grows as needed and is rewritten only when its contents change.
struct DynamicBuffer<T: bytemuck::Pod + PartialEq> {
    buffer: wgpu::Buffer,
    capacity: usize,
    contents: Vec<T>,
    label: &'static str,
}

impl<T: bytemuck::Pod + PartialEq> DynamicBuffer<T> {
    fn new(device: &wgpu::Device, label: &'static str) -> Self {
        let capacity = 1024;
        DynamicBuffer {
            buffer: Self::allocate(device, label, capacity),
            capacity,
            contents: Vec::new(),
            label,
        }
    }

    fn allocate(device: &wgpu::Device, label: &'static str, capacity: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: (capacity * std::mem::size_of::<T>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// Uploads `data` unless it is what the buffer already holds.
    fn update(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, data: Vec<T>) {
        if data == self.contents {
            return;
        }
        if data.len() > self.capacity {
            self.capacity = data.len().next_power_of_two();
            self.buffer = Self::allocate(device, self.label, self.capacity);
        }
        if !data.is_empty() {
            queue.write_buffer(&self.buffer, 0, bytemuck::cast_slice(&data));
        }
        self.contents = data;
    }

    fn len(&self) -> u32 {
        self.contents.len() as u32
    }

    fn slice(&self) -> wgpu::BufferSlice<'_> {
        self.buffer
            .slice(..(self.contents.len() * std::mem::size_of::<T>()).max(1) as u64)
    }
}

pub struct Renderer {
    lines: wgpu::RenderPipeline,
    cones: wgpu::RenderPipeline,
    sphere: wgpu::RenderPipeline,
    globals_buffer: wgpu::Buffer,
    globals_bind_group: wgpu::BindGroup,
    segments: DynamicBuffer<SegmentInstance>,
    cone_vertices: DynamicBuffer<MeshVertex>,
    /// The draws of segments and arrowheads, farthest first.
    steps: Vec<DrawStep>,
    /// The octagon the sphere is drawn on (empty when the sphere is hidden).
    sphere_fan: DynamicBuffer<SphereCorner>,
    /// Where in the view the prepared scene draws: x, y, width, height in pixels.
    painted: [u32; 4],
    pub sample_count: u32,
}

/// The shaders, each with the shared uniforms in front.
pub const LINES_WGSL: &str = concat!(
    include_str!("../../shaders/include/globals.wgsl"),
    include_str!("../../shaders/lines.wgsl")
);
pub const MESH_WGSL: &str = concat!(
    include_str!("../../shaders/include/globals.wgsl"),
    include_str!("../../shaders/mesh.wgsl")
);
pub const SPHERE_WGSL: &str = concat!(
    include_str!("../../shaders/include/globals.wgsl"),
    include_str!("../../shaders/sphere.wgsl")
);

fn blend() -> wgpu::BlendState {
    wgpu::BlendState {
        color: wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::SrcAlpha,
            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
            operation: wgpu::BlendOperation::Add,
        },
        alpha: wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::One,
            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
            operation: wgpu::BlendOperation::Add,
        },
    }
}

/// How one pipeline differs from the others.
struct PipelineSpec<'a> {
    label: &'static str,
    module: &'a wgpu::ShaderModule,
    buffer: wgpu::VertexBufferLayout<'a>,
    /// A list of triangles, or for the lines a strip (each instance's quad its own).
    topology: wgpu::PrimitiveTopology,
    cull_mode: Option<wgpu::Face>,
    depth_write: bool,
    blend: Option<wgpu::BlendState>,
    stencil: wgpu::StencilState,
    sample_count: u32,
    format: wgpu::TextureFormat,
}

/// The stencil test of every face of a pipeline, with `write_mask` 0xff where it writes.
fn stencil(face: wgpu::StencilFaceState, write_mask: u32) -> wgpu::StencilState {
    wgpu::StencilState {
        front: face,
        back: face,
        read_mask: 0xff,
        write_mask,
    }
}

/// Lines write the stencil reference where they draw: 0 for a line, the arrowhead's mark for
/// its outline.
fn marking_stencil() -> wgpu::StencilState {
    stencil(
        wgpu::StencilFaceState {
            compare: wgpu::CompareFunction::Always,
            pass_op: wgpu::StencilOperation::Replace,
            ..wgpu::StencilFaceState::IGNORE
        },
        0xff,
    )
}

/// An arrowhead's fill draws where its outline did not: where the stencil is not its mark.
fn unmarked_stencil() -> wgpu::StencilState {
    stencil(
        wgpu::StencilFaceState {
            compare: wgpu::CompareFunction::NotEqual,
            ..wgpu::StencilFaceState::IGNORE
        },
        0,
    )
}

fn pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    spec: PipelineSpec<'_>,
) -> wgpu::RenderPipeline {
    let options = wgpu::PipelineCompilationOptions::default();
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(spec.label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: spec.module,
            entry_point: Some("vs_main"),
            compilation_options: options.clone(),
            buffers: &[Some(spec.buffer)],
        },
        primitive: wgpu::PrimitiveState {
            topology: spec.topology,
            cull_mode: spec.cull_mode,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(spec.depth_write),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: spec.stencil,
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: spec.sample_count,
            mask: !0,
            alpha_to_coverage_enabled: false,
        },
        fragment: Some(wgpu::FragmentState {
            module: spec.module,
            entry_point: Some("fs_main"),
            compilation_options: options,
            targets: &[Some(wgpu::ColorTargetState {
                format: spec.format,
                blend: spec.blend,
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl Renderer {
    /// Pipelines for targets of this sample count and colour format (an sRGB one, so that
    /// blending happens in linear light).
    pub fn new(device: &wgpu::Device, sample_count: u32, format: wgpu::TextureFormat) -> Renderer {
        let mesh_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mesh.wgsl"),
            source: wgpu::ShaderSource::Wgsl(MESH_WGSL.into()),
        });
        let sphere_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("sphere.wgsl"),
            source: wgpu::ShaderSource::Wgsl(SPHERE_WGSL.into()),
        });
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let globals_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let globals_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("globals"),
            layout: &globals_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals_buffer.as_entire_binding(),
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("eulerlab"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });
        let segment_layout = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<SegmentInstance>() as u64,
            step_mode: wgpu::VertexStepMode::Instance,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4, 3 => Float32x4, 4 => Float32x2, 5 => Float32x3, 6 => Float32x3, 7 => Float32x3, 8 => Float32],
        };
        let mesh_attributes =
            wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4, 3 => Float32];
        let mesh_layout = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<MeshVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &mesh_attributes,
        };
        // The line pipeline, the largest, is compiled on a second thread beside the other
        // two (a software rasteriser compiles each with LLVM).
        let (lines, (cones, sphere)) = crate::side_by_side::join(
            || {
                let lines_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some("lines.wgsl"),
                    source: wgpu::ShaderSource::Wgsl(LINES_WGSL.into()),
                });
                pipeline(
                    device,
                    &layout,
                    PipelineSpec {
                        label: "lines",
                        module: &lines_module,
                        buffer: segment_layout,
                        topology: wgpu::PrimitiveTopology::TriangleStrip,
                        cull_mode: None,
                        depth_write: true,
                        blend: Some(blend()),
                        stencil: marking_stencil(),
                        sample_count,
                        format,
                    },
                )
            },
            || {
                let cones = pipeline(
                    device,
                    &layout,
                    PipelineSpec {
                        label: "cones",
                        module: &mesh_module,
                        buffer: mesh_layout,
                        topology: wgpu::PrimitiveTopology::TriangleList,
                        cull_mode: None,
                        depth_write: true,
                        blend: None,
                        stencil: unmarked_stencil(),
                        sample_count,
                        format,
                    },
                );
                let sphere = pipeline(
                    device,
                    &layout,
                    PipelineSpec {
                        label: "sphere",
                        module: &sphere_module,
                        topology: wgpu::PrimitiveTopology::TriangleList,
                        buffer: wgpu::VertexBufferLayout {
                            array_stride: std::mem::size_of::<SphereCorner>() as u64,
                            step_mode: wgpu::VertexStepMode::Vertex,
                            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
                        },
                        cull_mode: None,
                        depth_write: false,
                        blend: Some(blend()),
                        stencil: wgpu::StencilState::default(),
                        sample_count,
                        format,
                    },
                );
                (cones, sphere)
            },
        );
        Renderer {
            lines,
            cones,
            sphere,
            globals_buffer,
            globals_bind_group,
            segments: DynamicBuffer::new(device, "segments"),
            cone_vertices: DynamicBuffer::new(device, "cones"),
            steps: Vec::new(),
            sphere_fan: DynamicBuffer::new(device, "sphere"),
            painted: [0; 4],
            sample_count,
        }
    }

    /// Uploads the scene for `view` (set the pass's viewport to the same rectangle); only
    /// buffers whose contents changed are written.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        view: ViewRect,
    ) {
        let globals = draw_data::globals(scene, view);
        queue.write_buffer(&self.globals_buffer, 0, bytemuck::bytes_of(&globals));
        let sphere = match scene.sphere {
            Some(_) => draw_data::sphere_fan(scene),
            None => Vec::new(),
        };
        self.sphere_fan.update(device, queue, sphere);
        let draws = draw_data::scene_draws(scene, view);
        self.segments.update(device, queue, draws.segments);
        self.cone_vertices
            .update(device, queue, draws.cone_vertices);
        self.steps = draws.steps;
        self.painted = draws.painted.pixels_within(view.size);
    }

    /// The rectangle of the view (x, y, width, height in pixels) that holds every pixel the
    /// prepared scene draws: outside it the view shows only its background.
    pub fn painted(&self) -> [u32; 4] {
        self.painted
    }

    /// Records the draw calls of the prepared scene.
    pub fn draw(&self, pass: &mut wgpu::RenderPass<'_>) {
        pass.set_bind_group(0, &self.globals_bind_group, &[]);
        for step in &self.steps {
            match step {
                DrawStep::Segments { instances, mark } => {
                    pass.set_pipeline(&self.lines);
                    pass.set_stencil_reference(u32::from(*mark));
                    pass.set_vertex_buffer(0, self.segments.slice());
                    pass.draw(0..4, instances.clone());
                }
                DrawStep::Cone { vertices, mark } => {
                    pass.set_pipeline(&self.cones);
                    pass.set_stencil_reference(u32::from(*mark));
                    pass.set_vertex_buffer(0, self.cone_vertices.slice());
                    pass.draw(vertices.clone(), 0..1);
                }
            }
        }
        if self.sphere_fan.len() > 0 {
            pass.set_pipeline(&self.sphere);
            pass.set_vertex_buffer(0, self.sphere_fan.slice());
            pass.draw(0..self.sphere_fan.len(), 0..1);
        }
    }
}
