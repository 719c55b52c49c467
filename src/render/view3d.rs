//! A 3D view: the renderer and its offscreen target, kept between frames. `draw` builds the
//! scene for the target's size and records the 3D pass; it re-records only when the scene,
//! the size or the sampling changed, so an idle window costs nothing.

use super::draw_data::ViewRect;
use super::offscreen::OffscreenTarget;
use super::{GpuContext, RenderError, Renderer};
use crate::figure_format::AnimationSpec;
use crate::projected::layout::{caption_room, make_room_for_captions};
use crate::scene::{Params, Scene, build_scene};

/// Where a picture's captions go.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Captions {
    /// Over the picture, which keeps its framing (the window, which frames its own view).
    Over,
    /// In a band of their own at the top, the picture shrunk to leave it (a still figure).
    OwnBand,
    /// In a band of this fraction of the height, the same for every frame of an animation
    /// (`animation_band`), so the picture neither jumps nor runs under a long caption.
    Band(f64),
}

impl Captions {
    /// A still figure's captions (`OwnBand`), or an animation's band over all its frames.
    pub fn for_figure(
        params: &Params,
        animation: Option<&AnimationSpec>,
        size: [u32; 2],
        scale: f32,
    ) -> Captions {
        match animation {
            None => Captions::OwnBand,
            Some(animation) => Captions::Band(animation_band(params, animation, size, scale)),
        }
    }
}

/// The band an animation's captions need: the most any of its frames' captions (the last,
/// still frame's included) take from the top of a picture `size` pixels at `scale`.
pub fn animation_band(
    params: &Params,
    animation: &AnimationSpec,
    size: [u32; 2],
    scale: f32,
) -> f64 {
    let aspect = f64::from(size[0]) / f64::from(size[1]);
    most_caption_room(&animation_notes(params, animation, aspect), size, scale)
}

/// The captions of each of an animation's frames (the last, still frame's included), as
/// drawn at `aspect`.
pub fn animation_notes(
    params: &Params,
    animation: &AnimationSpec,
    aspect: f64,
) -> Vec<Vec<String>> {
    (0..animation.frames)
        .map(|index| {
            let mut frame = *params;
            frame.animation = animation.moment(index);
            build_scene(&frame, aspect).notes
        })
        .collect()
}

/// The most room any of these frames' captions take from the top of a picture `size`
/// pixels at `scale`, as a fraction of its height.
pub fn most_caption_room(frames: &[Vec<String>], size: [u32; 2], scale: f32) -> f64 {
    let points = size.map(|side| f64::from(side) / f64::from(scale));
    frames
        .iter()
        .map(|notes| caption_room(notes, points))
        .fold(0.0, f64::max)
}

/// What `View3d::draw` did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Drawn {
    /// The target was made anew (its texture view changed).
    pub new_target: bool,
    /// The 3D pass was recorded (something changed).
    pub rendered: bool,
}

pub struct View3d {
    renderer: Renderer,
    target: Option<OffscreenTarget>,
    last: Option<(Scene, f32)>,
    /// Where the captions go.
    pub captions: Captions,
}

/// The scene a figure of `size` pixels at `scale` pixels per point draws, raster or vector
/// alike (so that both set their texts in the same places), its grid as fine as the largest
/// raster's, its captions placed as `captions` says.
pub fn scene_for(params: &Params, size: [u32; 2], scale: f32, captions: Captions) -> Scene {
    let mut scene = build_scene(params, f64::from(size[0]) / f64::from(size[1]));
    match captions {
        Captions::Over => {}
        Captions::OwnBand => make_room_for_captions(&mut scene, size, scale),
        Captions::Band(fraction) => scene.leave_room(fraction, 0.0),
    }
    scene
}

impl View3d {
    pub fn new(device: &wgpu::Device, sample_count: u32) -> View3d {
        View3d {
            renderer: Renderer::new(device, sample_count, super::COLOR_FORMAT),
            target: None,
            last: None,
            captions: Captions::Over,
        }
    }

    /// Records the 3D pass of `params` at `width × height` into `encoder`, unless the same
    /// picture is already in the target.
    #[allow(clippy::too_many_arguments)]
    pub fn draw(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        params: &Params,
        width: u32,
        height: u32,
        scale: f32,
        sample_count: u32,
    ) -> Result<Drawn, RenderError> {
        gpu.check_size(width, height)?;
        let scene = scene_for(params, [width, height], scale, self.captions);
        self.draw_scene(gpu, encoder, scene, [width, height], scale, sample_count)
    }

    /// Records the 3D pass of `scene` at `size` pixels into `encoder`, unless the same
    /// picture is already in the target.
    pub fn draw_scene(
        &mut self,
        gpu: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        scene: Scene,
        [width, height]: [u32; 2],
        scale: f32,
        sample_count: u32,
    ) -> Result<Drawn, RenderError> {
        gpu.check_size(width, height)?;
        let GpuContext { device, queue, .. } = gpu;
        if self.renderer.sample_count != sample_count {
            self.renderer = Renderer::new(device, sample_count, super::COLOR_FORMAT);
            self.last = None;
        }
        let new_target = self
            .target
            .as_ref()
            .is_none_or(|t| (t.width, t.height, t.sample_count) != (width, height, sample_count));
        if new_target {
            self.target = Some(OffscreenTarget::new(
                device,
                width,
                height,
                sample_count,
                gpu.can_reinterpret_srgb(),
            ));
            self.last = None;
        }
        if self
            .last
            .as_ref()
            .is_some_and(|(s, k)| *s == scene && *k == scale)
        {
            return Ok(Drawn {
                new_target,
                rendered: false,
            });
        }
        let target = self.target.as_ref().expect("target just made");
        self.renderer
            .prepare(device, queue, &scene, ViewRect::whole(width, height, scale));
        {
            let mut pass = target.begin_pass(encoder, scene.background);
            self.renderer.draw(&mut pass);
        }
        self.last = Some((scene, scale));
        Ok(Drawn {
            new_target,
            rendered: true,
        })
    }

    /// The scene last drawn.
    pub fn scene(&self) -> Option<&Scene> {
        self.last.as_ref().map(|(s, _)| s)
    }

    pub fn target_mut(&mut self) -> Option<&mut OffscreenTarget> {
        self.target.as_mut()
    }
}
