//! eulerlab: 3D rotations as taught in ME/SE 740, lecture 9 (Euler angles, Tait–Bryan
//! angles, Euler's theorem), as a library behind the `eulerlab` program.

pub mod app;
pub mod cli;
pub mod convert;
pub mod export;
pub mod figure_format;
pub mod formula;
#[cfg(not(target_arch = "wasm32"))]
pub mod huge_pages;
pub mod input;
pub mod interpolate;
pub mod lesson;
pub mod link;
pub mod math;
pub mod practice;
pub mod probe;
pub mod projected;
pub mod render;
pub mod scene;
pub mod shown;
pub mod side_by_side;
pub mod ui;
