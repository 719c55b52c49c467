//! The window's caption band: the top of its view kept for the captions, as a still figure
//! keeps it (`Captions::OwnBand`) and an animation (`Captions::Band`), but steady as the
//! window's view changes under the hand. It is as large as the captions of what is shown
//! need (a playing animation's: the most any of its moments needs, as `render` gives it),
//! and it does not shrink while only the angles, the camera or the animation's moment
//! change, so the view does not jump each time a caption comes and goes (gimbal lock
//! passed while θ is dragged); it is worked out afresh when what is shown changes.

use super::view3d::{animation_notes, most_caption_room};
use crate::figure_format::{AnimationSpec, DEFAULT_FPS, DEFAULT_FRAMES};
use crate::projected::layout::{LABEL_ROOM, caption_room};
use crate::scene::{
    AnimationKind, BodyModel, Construction, ElementSet, FIGURE_REACH, MOST_ROOM_LEFT, Params, Scene,
};

/// Leaves the top `band` of the height of `scene` (a view of `size` pixels at `scale`)
/// free: the figure, everything within `FIGURE_REACH` of the origin and its labels, moves
/// down where there is room below it (a tall view, the presenter's narrow one) and shrinks
/// only by what there is not. It depends on the camera and the band alone, so the view
/// holds still while the angles move.
fn clear_band(params: &Params, scene: &mut Scene, band: f64, size: [u32; 2], scale: f32) {
    if band <= 0.0 {
        return;
    }
    let label = LABEL_ROOM * f64::from(scale) / f64::from(size[1]);
    let aspect = f64::from(size[0]) / f64::from(size[1]);
    // The origin's place (the camera looks a little above it) and the figure's top and
    // bottom, as fractions of the height from the top.
    let origin = scene.clip_from_world * glam::DVec4::W;
    let centre = (1.0 - origin.y / origin.w) / 2.0;
    let reach = params.camera.ball_radius_on_screen(FIGURE_REACH, aspect) / 2.0 + label;
    let (top, bottom) = ((centre - reach).max(0.0), (centre + reach).min(1.0));
    if top >= band {
        return;
    }
    let s = ((1.0 - band) / (bottom - top)).min(1.0);
    // The figure's top goes to the band's edge: 0.5 + s (top − 0.5) + shift = band.
    let shift = band - 0.5 - s * (top - 0.5);
    scene.scale_and_shift(s, -2.0 * shift);
}

/// What the band is worked out for: what is shown and the view's size.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Shown {
    construction: Construction,
    show: ElementSet,
    body: BodyModel,
    compared: bool,
    size: [u32; 2],
    scale: f32,
}

impl Shown {
    fn of(params: &Params, size: [u32; 2], scale: f32) -> Shown {
        Shown {
            construction: params.construction,
            show: params.show,
            body: params.body,
            compared: params.compose.is_some() || params.interpolation_to.is_some(),
            size,
            scale,
        }
    }
}

/// The band, kept between the window's frames.
#[derive(Clone, Debug, Default)]
pub struct CaptionBand {
    /// What it was worked out for, and its fraction of the view's height.
    held: Option<(Shown, f64)>,
    /// The last animation (its rotation and kind) and the captions of each of its frames.
    animation: Option<(Params, AnimationKind, Vec<Vec<String>>)>,
}

impl CaptionBand {
    /// Leaves the band at the top of `scene`, the scene of `params` in a view of `size`
    /// pixels at `scale` pixels per point.
    pub fn fit(&mut self, params: &Params, scene: &mut Scene, size: [u32; 2], scale: f32) {
        let shown = Shown::of(params, size, scale);
        let points = size.map(|s| f64::from(s) / f64::from(scale));
        let mut need = caption_room(&scene.notes, points);
        if let Some(moment) = params.animation {
            let run = self.animation_notes(params, moment.kind, size);
            need = need.max(most_caption_room(run, size, scale));
        }
        let band = match self.held {
            Some((held, band)) if held == shown => band.max(need),
            _ => need,
        };
        self.held = Some((shown, band));
        clear_band(params, scene, band.min(MOST_ROOM_LEFT), size, scale);
    }

    /// The fraction of the height the captions take now (0 without any).
    pub fn fraction(&self) -> f64 {
        self.held.map_or(0.0, |(_, band)| band.min(MOST_ROOM_LEFT))
    }

    /// The captions of every frame of the animation of `kind` on `params`, worked out once
    /// for each animation (they do not change with the view's size).
    fn animation_notes(
        &mut self,
        params: &Params,
        kind: AnimationKind,
        size: [u32; 2],
    ) -> &[Vec<String>] {
        let run = Params {
            animation: None,
            camera: Default::default(),
            ..*params
        };
        let cached = self
            .animation
            .as_ref()
            .is_some_and(|(p, k, _)| (*p, *k) == (run, kind));
        if !cached {
            let spec = AnimationSpec {
                kind,
                frames: DEFAULT_FRAMES,
                fps: DEFAULT_FPS,
                hold: 2.0,
                loops: 0,
            };
            let aspect = f64::from(size[0]) / f64::from(size[1]);
            self.animation = Some((run, kind, animation_notes(&run, &spec, aspect)));
        }
        &self.animation.as_ref().expect("just made").2
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::{AnimationFrame, build_raster_scene};

    const SIZE: [u32; 2] = [800, 600];

    /// The band the window keeps for `params`, after what `band` saw before.
    fn fitted(band: &mut CaptionBand, params: &Params) -> (f64, Scene) {
        let mut scene = build_raster_scene(params, 800.0, 600.0);
        band.fit(params, &mut scene, SIZE, 1.0);
        (band.fraction(), scene)
    }

    fn zyz(deg: [f64; 3]) -> Params {
        Params::from_angles(Construction::Zyz, deg.map(f64::to_radians))
    }

    #[test]
    fn no_captions_leave_the_view_as_it_was() {
        let params = Params::default();
        let (fraction, scene) = fitted(&mut CaptionBand::default(), &params);
        assert_eq!(fraction, 0.0);
        assert_eq!(scene, build_raster_scene(&params, 800.0, 600.0));
    }

    /// θ dragged through gimbal lock: the band comes with the caption and stays as θ moves
    /// on, so the view does not jump back; another sequence starts afresh.
    #[test]
    fn the_band_holds_while_the_angles_move() {
        let mut band = CaptionBand::default();
        assert_eq!(fitted(&mut band, &zyz([30.0, 10.0, 60.0])).0, 0.0);
        let (locked, scene) = fitted(&mut band, &zyz([30.0, 0.0, 60.0]));
        assert!(!scene.notes.is_empty());
        let points = SIZE.map(f64::from);
        assert_eq!(locked, caption_room(&scene.notes, points));
        assert!(locked > 0.02, "{locked}");
        let (after, scene) = fitted(&mut band, &zyz([30.0, -10.0, 60.0]));
        assert!(scene.notes.is_empty());
        assert_eq!(after, locked);
        let mut zyx = zyz([30.0, -10.0, 60.0]);
        zyx.construction = Construction::Zyx;
        assert_eq!(fitted(&mut band, &zyx).0, 0.0);
    }

    /// A view too small for its captions keeps them at most `MOST_ROOM_LEFT` of its height, and
    /// its figure the right way up, below them.
    #[test]
    fn a_small_view_keeps_most_of_itself_for_the_figure() {
        let params = zyz([30.0, 0.0, 60.0]);
        let mut scene = build_raster_scene(&params, 120.0, 90.0);
        let mut band = CaptionBand::default();
        band.fit(&params, &mut scene, [120, 90], 1.0);
        assert!(caption_room(&scene.notes, [120.0, 90.0]) > MOST_ROOM_LEFT);
        assert_eq!(band.fraction(), MOST_ROOM_LEFT);
        let pixel = |p: glam::DVec3| {
            crate::scene::camera::pixel_of(&scene.clip_from_world, p, 120.0, 90.0).unwrap()
        };
        let (top, bottom) = (pixel(glam::DVec3::Z), pixel(-glam::DVec3::Z));
        assert!(top[1] < bottom[1], "upright: {top:?} above {bottom:?}");
        assert!(top[1] >= MOST_ROOM_LEFT * 90.0, "below the band: {top:?}");
        assert!(bottom[1] <= 90.0, "inside the view: {bottom:?}");
    }

    /// A playing animation keeps the band its whole run needs, as `render` gives it, from
    /// its first moment to its end and after.
    #[test]
    fn an_animation_keeps_its_whole_runs_band() {
        for kind in [AnimationKind::GimbalLock, AnimationKind::Readings] {
            let params = zyz([30.0, 45.0, 60.0]);
            let spec = AnimationSpec {
                kind,
                frames: DEFAULT_FRAMES,
                fps: DEFAULT_FPS,
                hold: 2.0,
                loops: 0,
            };
            let whole = crate::render::view3d::animation_band(&params, &spec, SIZE, 1.0);
            assert!(whole > 0.02, "{kind:?}: {whole}");
            let mut band = CaptionBand::default();
            for t in [0.0, 0.2, 0.5, 0.9] {
                let moment = Params {
                    animation: Some(AnimationFrame { kind, t }),
                    ..params
                };
                assert_eq!(fitted(&mut band, &moment).0, whole, "{kind:?} at {t}");
            }
            assert_eq!(fitted(&mut band, &params).0, whole, "{kind:?} ended");
        }
    }
}
