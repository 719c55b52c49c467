//! The GPU: instance, adapter, device and queue, found without a window (any backend,
//! Mesa's software rasterisers included), and the errors of rendering.

/// Why a figure could not be rendered.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no GPU adapter found ({}); on a machine without a GPU install Mesa's software drivers: apt-get install mesa-vulkan-drivers libegl-mesa0 libgl1-mesa-dri",
        tried_backends(.0)
    )]
    NoAdapter(Vec<(wgpu::Backends, wgpu::RequestAdapterError)>),
    #[error("the GPU adapter refused a device: {0}")]
    NoDevice(#[from] wgpu::RequestDeviceError),
    #[error("image size {width}x{height} is over this GPU's limit of {limit} pixels per side")]
    TooLarge { width: u32, height: u32, limit: u32 },
    #[error("image size {width}x{height} has a zero side")]
    ZeroSize { width: u32, height: u32 },
    #[error("reading the image back from the GPU failed: {0}")]
    Poll(#[from] wgpu::PollError),
    #[error("reading the image back from the GPU failed: {0}")]
    Map(#[from] wgpu::BufferAsyncError),
    #[error("reading the image back from the GPU failed: {0}")]
    MapRange(#[from] wgpu::MapRangeError),
    #[error("the image is still on its way back from the GPU")]
    NotYetRead,
    #[error("reading the image back from the GPU failed: {got} bytes for a {width}x{height} image")]
    ShortImage { got: usize, width: u32, height: u32 },
}

/// Each backend tried and why it gave no adapter, for the message.
fn tried_backends(tried: &[(wgpu::Backends, wgpu::RequestAdapterError)]) -> String {
    tried
        .iter()
        .map(|(backends, e)| format!("{backends:?}: {e}"))
        .collect::<Vec<_>>()
        .join("; ")
}

/// The backends to try, in order: `WGPU_BACKEND` when set, else the platform's own API
/// (Vulkan, Metal, DX12), then GL. On Mesa's software rasterisers lavapipe (Vulkan) beats
/// llvmpipe (GL) for one figure as for many: a cold 1600×1200 figure took 309 ms against
/// 431 ms with Mesa's shader cache warm, and 996 ms against 1120 ms with it empty (hyperfine,
/// `WGPU_BACKEND=vulkan|gl eulerlab render --size 1600x1200`), and GL's copy of the 3D
/// image for the label pass alone costs 15 ms, Vulkan's 3.
fn headless_backend_order() -> Vec<wgpu::Backends> {
    if let Some(backends) = wgpu::Backends::from_env() {
        return vec![backends];
    }
    vec![wgpu::Backends::PRIMARY, wgpu::Backends::GL]
}

/// The device this program asks an adapter for, natively and in the web page: no features,
/// WebGL2's limits (what every adapter has), with the adapter's own texture sizes.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    wgpu::DeviceDescriptor {
        label: Some("eulerlab"),
        required_features: wgpu::Features::empty(),
        required_limits: wgpu::Limits::downlevel_webgl2_defaults()
            .using_resolution(adapter.limits()),
        experimental_features: wgpu::ExperimentalFeatures::disabled(),
        memory_hints: wgpu::MemoryHints::Performance,
        trace: wgpu::Trace::Off,
    }
}

/// An adapter, its device and queue.
pub struct GpuContext {
    /// The instance it came from, where this program made one (the web page's device is
    /// eframe's, made from its own).
    pub instance: Option<wgpu::Instance>,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

impl GpuContext {
    /// A device for offscreen rendering on whatever adapter the machine has; on a machine
    /// without a GPU that is Mesa's lavapipe (Vulkan) or llvmpipe (GL).
    pub fn headless() -> Result<GpuContext, RenderError> {
        GpuContext::headless_on(&headless_backend_order())
    }

    /// A device on the first of these backends that has an adapter.
    pub fn headless_on(order: &[wgpu::Backends]) -> Result<GpuContext, RenderError> {
        let mut failures = Vec::new();
        for &backends in order {
            let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
            descriptor.backends = backends;
            let instance = wgpu::Instance::new(descriptor);
            let options = wgpu::RequestAdapterOptions {
                power_preference: wgpu::PowerPreference::HighPerformance,
                force_fallback_adapter: false,
                compatible_surface: None,
                apply_limit_buckets: false,
            };
            match pollster::block_on(instance.request_adapter(&options)) {
                Ok(adapter) => return GpuContext::with_adapter(instance, adapter),
                Err(e) => failures.push((backends, e)),
            }
        }
        Err(RenderError::NoAdapter(failures))
    }

    /// A device on a chosen adapter (the window picks one that can present to its surface).
    pub fn with_adapter(
        instance: wgpu::Instance,
        adapter: wgpu::Adapter,
    ) -> Result<GpuContext, RenderError> {
        let (device, queue) =
            pollster::block_on(adapter.request_device(&device_descriptor(&adapter)))?;
        Ok(GpuContext {
            instance: Some(instance),
            adapter,
            device,
            queue,
        })
    }

    /// A context on a device made elsewhere (the web page's, by eframe), with limits at least
    /// WebGL2's, as `with_adapter` asks for.
    pub fn from_device(
        adapter: wgpu::Adapter,
        device: wgpu::Device,
        queue: wgpu::Queue,
    ) -> GpuContext {
        GpuContext {
            instance: None,
            adapter,
            device,
            queue,
        }
    }

    /// The largest side of a texture this device takes.
    pub fn max_side(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }

    /// Checks an image size against the device.
    pub fn check_size(&self, width: u32, height: u32) -> Result<(), RenderError> {
        if width == 0 || height == 0 {
            return Err(RenderError::ZeroSize { width, height });
        }
        let limit = self.max_side();
        if width > limit || height > limit {
            return Err(RenderError::TooLarge {
                width,
                height,
                limit,
            });
        }
        Ok(())
    }

    /// Whether a texture can be viewed in a format that differs from its own in sRGB-ness
    /// only (Vulkan, Metal, DX12 can; wgpu's GL cannot).
    pub fn can_reinterpret_srgb(&self) -> bool {
        self.adapter
            .get_downlevel_capabilities()
            .flags
            .contains(wgpu::DownlevelFlags::VIEW_FORMATS)
    }

    /// Samples per pixel where none are asked for, by adapter: 1 on a software rasteriser
    /// (llvmpipe, lavapipe, WARP), where 4× would double a figure's time, and 4 on a real
    /// GPU. Every edge is anti-aliased by its own coverage (the lines, the markers, the
    /// sphere's outline, the arrowheads' outlines), so one sample looks as 4× does.
    pub fn default_sample_count(&self) -> u32 {
        if self.is_software() {
            1
        } else {
            super::DEFAULT_SAMPLE_COUNT
        }
    }

    /// Whether the adapter rasterises on the CPU: one that says so, or a browser's WebGL
    /// on one (which reports no device type, only the renderer's name: SwiftShader in
    /// Chromium without a GPU, llvmpipe in Firefox).
    pub fn is_software(&self) -> bool {
        let info = self.adapter.get_info();
        let name = info.name.to_lowercase();
        info.device_type == wgpu::DeviceType::Cpu
            || ["swiftshader", "llvmpipe", "softpipe", "lavapipe"]
                .iter()
                .any(|software| name.contains(software))
    }

    /// "llvmpipe (LLVM 15.0.6, 256 bits) on Gl", for logs and provenance.
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} on {:?}", info.name, info.backend)
    }
}
