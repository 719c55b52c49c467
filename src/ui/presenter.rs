//! Presenter mode, for a projector: full screen, the whole interface scaled up (labels in
//! the view with it), the dark background for contrast, and the panel hidden on request.
//! The scale is changed as in a browser (Ctrl+= / Ctrl+− / Ctrl+0) and kept for the session.

use crate::scene::{Background, Params};

/// The interface scale presenter mode starts at: the lesson's text (15 points) then stands
/// 27 pixels high at 1280×800, readable from the back row.
pub const PRESENTER_SCALE: f32 = 1.8;
/// The steps of Ctrl+= and Ctrl+−, and the range they stay in.
pub const SCALE_STEP: f32 = 1.1;
pub const SCALE_RANGE: (f32, f32) = (0.5, 3.0);

#[derive(Clone, Debug, PartialEq)]
pub struct Presenter {
    pub on: bool,
    /// egui's zoom factor: every text and widget, and the 3D labels, are this much larger.
    pub ui_scale: f32,
    /// F9: the 3D view fills the window.
    pub panel_hidden: bool,
    /// F11 (and presenter mode): what the window should be.
    pub fullscreen: bool,
    /// The background before presenter mode set the dark one.
    background_before: Option<Background>,
}

impl Default for Presenter {
    fn default() -> Self {
        Presenter {
            on: false,
            ui_scale: 1.0,
            panel_hidden: false,
            fullscreen: false,
            background_before: None,
        }
    }
}

impl Presenter {
    /// P: presenter mode on (full screen, scaled up, dark) or off (all as before).
    pub fn toggle(&mut self, params: &mut Params) {
        self.on = !self.on;
        if self.on {
            self.ui_scale = self.ui_scale.max(PRESENTER_SCALE);
            self.fullscreen = true;
            self.background_before = Some(params.background);
            params.background = Background::Dark;
        } else {
            self.ui_scale = 1.0;
            self.fullscreen = false;
            self.panel_hidden = false;
            params.background = self.background_before.take().unwrap_or_default();
        }
    }

    pub fn zoom_in(&mut self) {
        self.ui_scale = (self.ui_scale * SCALE_STEP).min(SCALE_RANGE.1);
    }

    pub fn zoom_out(&mut self) {
        self.ui_scale = (self.ui_scale / SCALE_STEP).max(SCALE_RANGE.0);
    }

    /// Ctrl+0: the scale the mode starts at.
    pub fn zoom_reset(&mut self) {
        self.ui_scale = if self.on { PRESENTER_SCALE } else { 1.0 };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presenter_mode_comes_and_goes_whole() {
        let mut params = Params::default();
        let mut p = Presenter::default();
        p.toggle(&mut params);
        assert!(p.on && p.fullscreen && p.ui_scale >= PRESENTER_SCALE);
        assert_eq!(params.background, Background::Dark);
        assert!(15.0 * p.ui_scale >= 24.0, "lesson text at least 24 px");
        p.zoom_in();
        assert!(p.ui_scale > PRESENTER_SCALE);
        p.zoom_reset();
        assert_eq!(p.ui_scale, PRESENTER_SCALE);
        p.toggle(&mut params);
        assert_eq!(p, Presenter::default());
        assert_eq!(params.background, Background::White);
        for _ in 0..50 {
            p.zoom_out();
        }
        assert_eq!(p.ui_scale, SCALE_RANGE.0);
    }
}
