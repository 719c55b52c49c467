//! Where the time of one headless figure goes: device start, renderer set-up (pipelines,
//! sphere mesh, fonts), the first frame, a steady frame, and PNG encoding, at 1600×1200 (or
//! `FIGURE_SIZE=64x48`). Run with `cargo bench --bench figure_timing`. The program itself
//! also has the Vulkan loader open lavapipe alone on a machine without a GPU
//! (`render::vulkan_drivers`); set `VK_LOADER_DRIVERS_SELECT='*lvp_icd*'` to time that here.

use eulerlab::export::png::encode_png;
use eulerlab::render::{FigureRenderer, GpuContext};
use eulerlab::scene::Params;
use std::time::Instant;

fn ms(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1000.0
}

fn main() {
    let (w, h) = std::env::var("FIGURE_SIZE")
        .ok()
        .and_then(|s| {
            let (w, h) = s.split_once('x')?;
            Some((w.parse().ok()?, h.parse().ok()?))
        })
        .unwrap_or((1600, 1200));
    let t = Instant::now();
    let gpu = GpuContext::headless().expect("an adapter");
    let device_ms = ms(t);
    let adapter = gpu.describe();
    let t = Instant::now();
    let mut renderer = FigureRenderer::new(gpu);
    let setup_ms = ms(t);
    let t = Instant::now();
    let first = renderer
        .render(&Params::default(), w, h, 1.0)
        .expect("renders");
    let first_ms = ms(t);
    let runs = 10;
    let t = Instant::now();
    for i in 0..runs {
        let params = Params::default()
            .with_matrix(eulerlab::math::rotation::rz(i as f64 * 0.1) * Params::default().rotation);
        renderer.render(&params, w, h, 1.0).expect("renders");
    }
    let steady_ms = ms(t) / runs as f64;
    let t = Instant::now();
    let bytes = encode_png(&first.image, &[]).expect("encodes");
    let encode_ms = ms(t);
    println!("adapter: {adapter}");
    println!("device start   {device_ms:8.1} ms");
    println!("renderer setup {setup_ms:8.1} ms");
    println!("first frame    {first_ms:8.1} ms (render + readback)");
    println!("steady frame   {steady_ms:8.1} ms (render + readback, mean of {runs})");
    println!(
        "PNG encode     {encode_ms:8.1} ms ({} KiB)",
        bytes.len() / 1024
    );
}
