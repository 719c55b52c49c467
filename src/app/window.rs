//! The winit window: a wgpu surface, egui-winit input, and the `Studio` painted onto the
//! surface each frame. Handles resizing, minimising, high-DPI scale factors and a lost or
//! outdated surface; without a display it says so and points to `eulerlab render`.
//!
//! The window gives egui's AccessKit tree to the platform (AT-SPI on Linux, UI Automation on
//! Windows, NSAccessibility on macOS) through egui-winit's AccessKit adapter: it is created
//! before the window is first shown (the window opens invisible and is shown after), its
//! events come back through the event loop as `UserEvent::AccessKit`, egui builds the tree
//! only once an assistive technology asks for it, and a screen reader's actions (press a
//! button, set a slider's value, focus a field) reach egui as input events.

use super::studio::{Studio, UiFrame};
use crate::export::figure::{Content, FinishedFigure};
use crate::export::provenance::{Provenance, software};
use crate::figure_format::OutputFormat;
use crate::render::GpuContext;
use crate::render::offscreen::read_texture;
use crate::ui::PanelState;
use std::path::PathBuf;
use std::sync::Arc;
use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, EventLoopProxy};
use winit::window::{Window, WindowId};

/// How the window is opened.
#[derive(Clone, Debug)]
pub struct ViewOptions {
    pub state: PanelState,
    /// Write the whole window (panel included) to this PNG after `exit_after_frames` frames.
    pub screenshot: Option<PathBuf>,
    /// Close after this many frames.
    pub exit_after_frames: Option<u64>,
    /// The window's inner size in logical pixels.
    pub size: (u32, u32),
}

/// Why the window could not run.
#[derive(Debug, thiserror::Error)]
pub enum WindowError {
    #[error(
        "no display to open a window on ({0}); to make figures without a screen, use 'eulerlab render -o OUT.png'"
    )]
    NoDisplay(Box<dyn std::error::Error + Send + Sync>),
    #[error("the window's event loop failed: {0}")]
    EventLoop(#[from] winit::error::EventLoopError),
    #[error("the window has no surface to draw on: {0}")]
    Surface(#[from] wgpu::CreateSurfaceError),
    #[error("the surface offers no format to draw in")]
    NoFormat,
    #[error("the window's surface failed: {0}")]
    SurfaceLost(String),
    #[error(transparent)]
    Render(#[from] crate::render::RenderError),
    #[error(transparent)]
    Screenshot(#[from] crate::export::ExportError),
}

/// Without a display (or one that cannot be opened).
fn display_error(e: impl std::error::Error + Send + Sync + 'static) -> WindowError {
    WindowError::NoDisplay(Box::new(e))
}

struct Running {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    studio: Studio,
    input: egui_winit::State,
}

/// What comes to the event loop from outside winit: AccessKit's requests (an assistive
/// technology asked for the tree, asked for an action, or went away).
#[derive(Debug)]
pub enum UserEvent {
    AccessKit(egui_winit::accesskit_winit::Event),
}

impl From<egui_winit::accesskit_winit::Event> for UserEvent {
    fn from(event: egui_winit::accesskit_winit::Event) -> Self {
        UserEvent::AccessKit(event)
    }
}

struct WindowApp {
    options: ViewOptions,
    /// For the AccessKit adapter, which sends its requests through it.
    proxy: EventLoopProxy<UserEvent>,
    running: Option<Running>,
    error: Option<WindowError>,
    frames: u64,
    /// The settings as last kept on disk: a change in the panel is written at once.
    settings: super::settings::Settings,
}

/// Opens the window and runs until it is closed.
pub fn run(options: ViewOptions) -> Result<(), WindowError> {
    let no_display =
        std::env::var_os("DISPLAY").is_none() && std::env::var_os("WAYLAND_DISPLAY").is_none();
    if cfg!(target_os = "linux") && no_display {
        return Err(WindowError::NoDisplay(
            "neither DISPLAY nor WAYLAND_DISPLAY is set".into(),
        ));
    }
    let event_loop = EventLoop::<UserEvent>::with_user_event()
        .build()
        .map_err(display_error)?;
    let settings = super::settings::Settings {
        single_key_shortcuts: options.state.single_keys,
    };
    let mut app = WindowApp {
        settings,
        proxy: event_loop.create_proxy(),
        options,
        running: None,
        error: None,
        frames: 0,
    };
    event_loop.run_app(&mut app)?;
    match app.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}

impl Running {
    fn new(
        event_loop: &ActiveEventLoop,
        options: &ViewOptions,
        proxy: EventLoopProxy<UserEvent>,
    ) -> Result<Running, WindowError> {
        // Invisible until the AccessKit adapter is made: it must exist before the window is
        // first shown.
        let attributes = Window::default_attributes()
            .with_visible(false)
            .with_title(super::studio::WINDOW_TITLE)
            .with_inner_size(winit::dpi::LogicalSize::new(options.size.0, options.size.1))
            .with_min_inner_size(winit::dpi::LogicalSize::new(640, 400));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(display_error)?,
        );
        let mut descriptor = wgpu::InstanceDescriptor::new_with_display_handle(Box::new(
            event_loop.owned_display_handle(),
        ));
        descriptor.backends =
            wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY | wgpu::Backends::GL);
        let backends = descriptor.backends;
        let instance = wgpu::Instance::new(descriptor);
        let surface = instance.create_surface(window.clone())?;
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: Some(&surface),
            apply_limit_buckets: false,
        }))
        .map_err(|e| crate::render::RenderError::NoAdapter(vec![(backends, e)]))?;
        let gpu = GpuContext::with_adapter(instance, adapter)?;
        let caps = surface.get_capabilities(&gpu.adapter);
        // egui blends in sRGB space, as it is designed to (and as the PNG's label pass
        // does): a plain surface where one is offered. The 3D view blends in linear light in
        // its own picture, and the blit encodes it for whichever surface this is.
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| !f.is_srgb())
            .or(caps.formats.first().copied())
            .ok_or(WindowError::NoFormat)?;
        let size = window.inner_size();
        let config = wgpu::SurfaceConfiguration {
            // Everything is drawn into the frame, nothing copied: GL surfaces allow no copies.
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            format,
            color_space: wgpu::SurfaceColorSpace::Auto,
            width: size.width.max(1),
            height: size.height.max(1),
            desired_maximum_frame_latency: 2,
            present_mode: wgpu::PresentMode::AutoVsync,
            alpha_mode: wgpu::CompositeAlphaMode::Auto,
            view_formats: vec![],
        };
        surface.configure(&gpu.device, &config);
        let max_side = gpu.max_side() as usize;
        let studio = Studio::new(gpu, format, options.state.clone());
        let mut input = egui_winit::State::new(
            studio.ctx.clone(),
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(max_side),
        );
        input.init_accesskit(event_loop, &window, proxy);
        window.set_visible(true);
        Ok(Running {
            window,
            surface,
            config,
            studio,
            input,
        })
    }

    fn resize(&mut self, width: u32, height: u32) {
        // Minimised: a zero-sized surface cannot be configured; wait for a real size.
        if width == 0 || height == 0 {
            return;
        }
        self.config.width = width;
        self.config.height = height;
        self.surface
            .configure(&self.studio.figures.gpu.device, &self.config);
    }

    /// Runs and paints one frame; returns it for the screenshot.
    fn redraw(&mut self) -> Result<Option<UiFrame>, WindowError> {
        if self.config.width == 0 || self.config.height == 0 {
            return Ok(None);
        }
        let raw_input = self.input.take_egui_input(&self.window);
        let mut frame = self
            .studio
            .run_ui(raw_input, [self.config.width, self.config.height]);
        self.input
            .handle_platform_output(&self.window, std::mem::take(&mut frame.platform_output));
        let texture = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                // Reconfigure and draw again on the next frame.
                self.surface
                    .configure(&self.studio.figures.gpu.device, &self.config);
                self.window.request_redraw();
                return Ok(None);
            }
            wgpu::CurrentSurfaceTexture::Timeout | wgpu::CurrentSurfaceTexture::Occluded => {
                return Ok(None);
            }
            other => return Err(WindowError::SurfaceLost(format!("{other:?}"))),
        };
        self.studio.paint(&frame, &texture.texture);
        self.window.pre_present_notify();
        self.studio.figures.gpu.queue.present(texture);
        Ok(Some(frame))
    }

    /// Paints `frame` once more, offscreen, and writes it as a PNG: the whole window.
    fn save_window(
        &mut self,
        frame: &mut UiFrame,
        path: &std::path::Path,
    ) -> Result<(), WindowError> {
        let (width, height) = (self.config.width, self.config.height);
        let device = &self.studio.figures.gpu.device;
        let texture = super::studio::frame_texture(device, self.config.format, [width, height]);
        self.studio.paint(frame, &texture);
        let gpu = &self.studio.figures.gpu;
        let mut pixels = read_texture(&gpu.device, &gpu.queue, &texture, width, height, &mut None)?;
        if matches!(
            self.config.format,
            wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
        ) {
            pixels.chunks_exact_mut(4).for_each(|p| p.swap(0, 2));
        }
        let got = pixels.len();
        let image = image::RgbaImage::from_raw(width, height, pixels)
            .ok_or(crate::render::RenderError::ShortImage { got, width, height })?;
        let params = serde_json::json!({
            "version": env!("CARGO_PKG_VERSION"),
            "window": [width, height],
            "adapter": gpu.describe(),
            // The surface's format: plain where the device offers one (egui blends in it).
            "format": format!("{:?}", self.config.format),
            "rotation": crate::math::rows_of(&self.studio.state.params.rotation),
        });
        FinishedFigure {
            content: Content::Still(image, Vec::new()),
            format: OutputFormat::Png,
            provenance: Provenance {
                software: software(),
                params: params.to_string(),
                description: None,
            },
            path: path.to_path_buf(),
            annotations: None,
        }
        .write()
        .map_err(WindowError::from)
    }
}

impl ApplicationHandler<UserEvent> for WindowApp {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.running.is_some() {
            return;
        }
        match Running::new(event_loop, &self.options, self.proxy.clone()) {
            Ok(running) => {
                running.window.request_redraw();
                self.running = Some(running);
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(running) = self.running.as_mut() else {
            return;
        };
        let response = running.input.on_window_event(&running.window, &event);
        // egui asks for a repaint after every redraw; whether another frame follows is decided
        // by the frame itself (its repaint delay), so an idle window draws nothing.
        let wants_redraw = response.repaint && !matches!(event, WindowEvent::RedrawRequested);
        match event {
            WindowEvent::CloseRequested => event_loop.exit(),
            WindowEvent::Resized(size) => running.resize(size.width, size.height),
            WindowEvent::RedrawRequested => match running.redraw() {
                Ok(Some(mut frame)) => {
                    self.frames += 1;
                    let now = super::settings::Settings {
                        single_key_shortcuts: running.studio.state.single_keys,
                    };
                    if now != self.settings {
                        self.settings = now;
                        if let Err(e) = now.save() {
                            running.studio.state.status = Some(format!("settings not kept: {e}"));
                        }
                    }
                    let done = self
                        .options
                        .exit_after_frames
                        .is_some_and(|n| self.frames >= n);
                    if let (true, Some(path)) = (done, self.options.screenshot.clone())
                        && let Err(e) = running.save_window(&mut frame, &path)
                    {
                        self.error = Some(e);
                    }
                    if frame.fullscreen != running.window.fullscreen().is_some() {
                        running.window.set_fullscreen(
                            frame
                                .fullscreen
                                .then_some(winit::window::Fullscreen::Borderless(None)),
                        );
                    }
                    if frame.quit || done {
                        event_loop.exit();
                    } else if frame.repaint_delay.is_zero()
                        || self.options.exit_after_frames.is_some()
                    {
                        running.window.request_redraw();
                    } else if frame.repaint_delay < std::time::Duration::from_secs(3600) {
                        event_loop.set_control_flow(ControlFlow::WaitUntil(
                            std::time::Instant::now() + frame.repaint_delay,
                        ));
                    }
                }
                Ok(None) => {}
                Err(e) => {
                    self.error = Some(e);
                    event_loop.exit();
                }
            },
            _ => {}
        }
        if wants_redraw {
            running.window.request_redraw();
        }
    }

    fn user_event(&mut self, _event_loop: &ActiveEventLoop, event: UserEvent) {
        let Some(running) = self.running.as_mut() else {
            return;
        };
        let UserEvent::AccessKit(event) = event;
        use egui_winit::accesskit_winit::WindowEvent as AccessKitEvent;
        match event.window_event {
            // An assistive technology is listening: egui builds the tree from the next frame
            // on (a whole tree each frame, as the adapter wants after a proxied request).
            AccessKitEvent::InitialTreeRequested => running.studio.ctx.enable_accesskit(),
            // Pressing a button, setting a slider's value, focusing: egui takes them as input.
            AccessKitEvent::ActionRequested(request) => {
                running.input.on_accesskit_action_request(request)
            }
            AccessKitEvent::AccessibilityDeactivated => running.studio.ctx.disable_accesskit(),
        }
        running.window.request_redraw();
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if let (Some(running), ControlFlow::WaitUntil(when)) =
            (&self.running, event_loop.control_flow())
            && std::time::Instant::now() >= when
        {
            running.window.request_redraw();
            event_loop.set_control_flow(ControlFlow::Wait);
        }
    }
}
