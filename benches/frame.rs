//! The window's frame (3D view + panel) at 1280×720, drawn offscreen exactly as the window
//! draws it (the same `Studio`), on whatever adapter the machine has (llvmpipe here).
//! Three cases: an idle frame (nothing changed: the 3D pass is skipped), a slider being
//! dragged (the rotation changes every frame), and an animation playing.
//! Run with `cargo bench --bench frame`.

use eulerlab::app::Studio;
use eulerlab::render::gpu::GpuContext;
use eulerlab::ui::PanelState;
use std::time::Instant;

const SIZE: [u32; 2] = [1280, 720];

/// What a case does to the panel's state before each frame.
type Change = dyn Fn(&mut PanelState);

fn input(time: f64) -> egui::RawInput {
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(SIZE[0] as f32, SIZE[1] as f32),
        )),
        time: Some(time),
        ..Default::default()
    }
}

fn main() {
    let gpu = GpuContext::headless().expect("an adapter");
    println!("adapter: {}", gpu.describe());
    let target =
        eulerlab::app::studio::frame_texture(&gpu.device, wgpu::TextureFormat::Rgba8Unorm, SIZE);
    let mut studio = Studio::new(gpu, wgpu::TextureFormat::Rgba8Unorm, PanelState::default());
    let mut time = 0.0;
    let mut split = [0.0f64; 2];
    let mut frame =
        |studio: &mut Studio, change: &dyn Fn(&mut PanelState), split: &mut [f64; 2]| {
            change(&mut studio.state);
            time += 1.0 / 60.0;
            let t0 = Instant::now();
            let ui = studio.run_ui(input(time), SIZE);
            let t1 = Instant::now();
            studio.paint(&ui, &target);
            let _ = studio
                .figures
                .gpu
                .device
                .poll(wgpu::PollType::wait_indefinitely());
            split[0] += (t1 - t0).as_secs_f64();
            split[1] += t1.elapsed().as_secs_f64();
        };
    for _ in 0..5 {
        frame(&mut studio, &|_| {}, &mut split);
    }
    let cases: [(&str, &Change); 3] = [
        ("idle (nothing changes)", &|_| {}),
        ("dragging θ (rotation changes every frame)", &|s| {
            let mut params = s.params;
            s.editor.selected = 1;
            s.editor.nudge(0.2f64.to_radians(), &mut params);
            s.params = params;
        }),
        ("animation playing", &|s| {
            if !s.animation.playing {
                s.animation.toggle();
            }
        }),
    ];
    let frames = 60;
    for (name, change) in cases {
        let mut split = [0.0f64; 2];
        let start = Instant::now();
        for _ in 0..frames {
            frame(&mut studio, change, &mut split);
        }
        let seconds = start.elapsed().as_secs_f64();
        let per = |s: f64| s * 1000.0 / frames as f64;
        println!(
            "{name:45} {:6.1} ms/frame {:6.1} frames/s  (UI pass and 3D recording {:5.1} ms, painting and GPU {:5.1} ms)",
            per(seconds),
            frames as f64 / seconds,
            per(split[0]),
            per(split[1])
        );
    }
}
