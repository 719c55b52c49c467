//! What leaves the program as files: PNG images with their provenance, the annotations of
//! named points, and batches of figures from scene files. Every file is written atomically.

pub mod annotations;
pub mod atomic;
pub mod batch;
pub mod figure;
pub mod png;
