//! The interactive window: winit and a wgpu surface around the `Studio`, which draws the panel
//! and the 3D view with the same renderer as `render`.

#[cfg(not(target_arch = "wasm32"))]
pub mod settings;
pub mod studio;
pub mod view_input;
pub mod view_pane;
#[cfg(not(target_arch = "wasm32"))]
pub mod window;

pub use studio::Studio;
#[cfg(not(target_arch = "wasm32"))]
pub use window::{ViewOptions, run};
