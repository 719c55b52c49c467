//! The wgpu renderer: one `Renderer` draws a `Scene` into any texture view, for the window,
//! the headless PNG and the test images alike. It knows no command line and no panel.

pub mod blit;
pub mod caption_band;
pub mod draw_data;
pub mod draw_order;
pub mod egui_painter;
pub mod figure;
pub mod fonts;
pub mod gpu;
pub mod gpu_data;
pub mod labels;
pub mod offscreen;
pub mod passes;
pub mod renderer;
pub mod view3d;
pub mod vulkan_drivers;

pub use figure::FigureRenderer;
pub use gpu::{GpuContext, RenderError};
pub use renderer::Renderer;

/// The colour format of every target: 8-bit sRGB, so blending happens in linear light.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The same bytes read as they are, without sRGB decoding: where egui draws over the 3D image
/// (it blends its sRGB colours in sRGB space), and where the window takes the picture's bytes.
pub const PLAIN_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Depth, and a stencil in which each arrowhead's outline marks its pixels for its fill to
/// leave alone.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24PlusStencil8;
/// Multisampling of the 3D pass on a GPU, by default: 4×. Every edge (lines, dashes, the
/// sphere's outline, the arrowheads') is anti-aliased by its own coverage already, so a
/// software rasteriser draws one sample; on a GPU, 4× also smooths where one line crosses
/// into another's depth.
pub const DEFAULT_SAMPLE_COUNT: u32 = 4;
