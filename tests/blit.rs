//! The window's blit puts its picture into the frame unchanged: every sRGB byte, read as
//! linear light and encoded again by the shader for a plain frame (GL's path), comes back as
//! itself, on every backend the machine has.

use eulerlab::render::GpuContext;
use eulerlab::render::blit::Blit;
use eulerlab::render::offscreen::{read_texture, texture};
use eulerlab::render::passes::clearing_pass;

/// The 256 values in red, the same reversed in green, a gap-free ramp of thirds in blue,
/// alpha opaque: one texel for each of a row of 256.
fn every_byte() -> Vec<u8> {
    (0..=255u8)
        .flat_map(|v| [v, 255 - v, v.wrapping_mul(3), 255])
        .collect()
}

fn blitted_through_the_encoding_shader(gpu: &GpuContext) -> Vec<u8> {
    let (device, queue) = (&gpu.device, &gpu.queue);
    let size = [256, 1];
    let row = |label, format, usage| texture(device, label, size, 1, format, usage, &[]);
    let picture = row(
        "picture",
        wgpu::TextureFormat::Rgba8UnormSrgb,
        wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
    );
    queue.write_texture(
        picture.as_image_copy(),
        &every_byte(),
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(256 * 4),
            rows_per_image: None,
        },
        picture.size(),
    );
    let frame = row(
        "frame",
        wgpu::TextureFormat::Rgba8Unorm,
        wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
    );
    let blit = Blit::new(device, wgpu::TextureFormat::Rgba8Unorm, false);
    let source = blit.source(device, &picture.create_view(&Default::default()));
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let frame_view = frame.create_view(&Default::default());
        let mut pass = clearing_pass(&mut encoder, &frame_view, None, None, [0.0; 4]);
        blit.draw(&mut pass, &source, [0, 0], size, [0, 0, size[0], size[1]]);
    }
    queue.submit([encoder.finish()]);
    read_texture(device, queue, &frame, size[0], size[1], &mut None).expect("read back")
}

#[test]
fn every_srgb_byte_is_blitted_into_a_plain_frame_unchanged() {
    let mut tried = 0;
    for (name, backends) in [
        ("gl", wgpu::Backends::GL),
        ("vulkan", wgpu::Backends::VULKAN),
    ] {
        let Ok(gpu) = GpuContext::headless_on(&[backends]) else {
            println!("{name}: no adapter here");
            continue;
        };
        tried += 1;
        let got = blitted_through_the_encoding_shader(&gpu);
        let wrong: Vec<(usize, u8, u8)> = every_byte()
            .into_iter()
            .zip(got)
            .enumerate()
            .filter(|(_, (want, got))| want != got)
            .map(|(i, (want, got))| (i, want, got))
            .collect();
        assert!(
            wrong.is_empty(),
            "{name}: {} bytes changed (index, sent, got): {:?}",
            wrong.len(),
            &wrong[..wrong.len().min(12)]
        );
    }
    assert!(tried > 0, "no adapter on GL or Vulkan");
}
