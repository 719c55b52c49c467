//! The animation controls: which story, play/pause, the scrubber and the speed.

use crate::scene::{AnimationFrame, AnimationKind};

#[derive(Clone, Debug, PartialEq)]
pub struct AnimationState {
    pub kind: AnimationKind,
    pub playing: bool,
    /// Where the scrubber is, 0 to 1.
    pub t: f64,
    /// Runs per 6 seconds (1 = one run in 6 s).
    pub speed: f64,
    /// Whether the view shows the animation (once started) or the plain rotation.
    pub active: bool,
}

impl Default for AnimationState {
    fn default() -> Self {
        AnimationState {
            kind: AnimationKind::Construction,
            playing: false,
            t: 0.0,
            speed: 1.0,
            active: false,
        }
    }
}

/// Seconds one run takes at speed 1.
pub const RUN_SECONDS: f64 = 6.0;

impl AnimationState {
    /// The moment to draw, if the animation is on.
    pub fn frame(&self) -> Option<AnimationFrame> {
        self.active.then_some(AnimationFrame {
            kind: self.kind,
            t: self.t,
        })
    }

    pub fn toggle(&mut self) {
        if !self.playing && self.t >= 1.0 {
            self.t = 0.0;
        }
        self.playing = !self.playing;
        self.active = true;
    }

    /// Moves time on by `dt` seconds; stops at the end.
    pub fn advance(&mut self, dt: f64) {
        if !self.playing {
            return;
        }
        self.t = (self.t + dt * self.speed / RUN_SECONDS).min(1.0);
        if self.t >= 1.0 {
            self.playing = false;
        }
    }

    pub fn ui(&mut self, ui: &mut egui::Ui) {
        let mut kind = self.kind;
        egui::ComboBox::from_label("story")
            .selected_text(kind.title())
            .show_ui(ui, |ui| {
                for k in AnimationKind::ALL {
                    ui.selectable_value(&mut kind, k, k.title());
                }
            });
        if kind != self.kind {
            self.kind = kind;
            self.t = 0.0;
        }
        ui.horizontal(|ui| {
            if ui
                .button(if self.playing { "Pause" } else { "Play" })
                .clicked()
            {
                self.toggle();
            }
            if ui.button("Stop").clicked() {
                self.playing = false;
                self.active = false;
                self.t = 0.0;
            }
        });
        if ui
            .add(egui::Slider::new(&mut self.t, 0.0..=1.0).text("time"))
            .changed()
        {
            self.active = true;
        }
        ui.add(
            egui::Slider::new(&mut self.speed, 0.1..=4.0)
                .logarithmic(true)
                .text("speed"),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plays_to_the_end_and_stops() {
        let mut a = AnimationState::default();
        assert!(a.frame().is_none());
        a.toggle();
        a.advance(RUN_SECONDS / 2.0);
        assert!((a.t - 0.5).abs() < 1e-12 && a.playing);
        a.advance(RUN_SECONDS);
        assert_eq!(a.t, 1.0);
        assert!(!a.playing);
        a.toggle();
        assert_eq!(a.t, 0.0, "playing again starts over");
    }
}
