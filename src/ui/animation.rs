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
    /// Stories to play after this one, in turn (`eulerlab view --play all`).
    pub next: Vec<AnimationKind>,
    /// Start over, for ever, when the last story ends (`--repeat`).
    pub repeat: bool,
    /// The user asked for reduced motion (`--reduced-motion`, or the panel's setting): no
    /// animation starts by itself; each can be played (Space) or stepped (`,` and `.`).
    pub reduced_motion: bool,
    /// The story playing was started by the program (a lesson step), not asked for.
    pub autoplayed: bool,
}

impl Default for AnimationState {
    fn default() -> Self {
        AnimationState {
            kind: AnimationKind::Construction,
            playing: false,
            t: 0.0,
            speed: 1.0,
            active: false,
            next: Vec::new(),
            repeat: false,
            reduced_motion: false,
            autoplayed: false,
        }
    }
}

/// How far one step by hand (`,` or `.`) moves a story: a twelfth of its run.
pub const STEP: f64 = 1.0 / 12.0;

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

    /// Plays `stories` in turn from now, once or (`repeat`) for ever.
    pub fn play(&mut self, stories: &[AnimationKind], repeat: bool) {
        let Some((&first, rest)) = stories.split_first() else {
            return;
        };
        self.kind = first;
        self.next = rest.to_vec();
        self.repeat = repeat;
        self.t = 0.0;
        self.playing = true;
        self.active = true;
        self.autoplayed = false;
    }

    /// A story the program starts by itself (on entering a lesson step): played, unless the
    /// user asked for reduced motion, when it waits, ready, for Space or a step.
    pub fn autoplay(&mut self, kind: AnimationKind) {
        if self.reduced_motion {
            *self = AnimationState {
                kind,
                speed: self.speed,
                reduced_motion: true,
                ..AnimationState::default()
            };
            return;
        }
        self.play(&[kind], false);
        self.autoplayed = true;
    }

    /// Asks for reduced motion, or not: a story the program started is held at its start.
    pub fn set_reduced_motion(&mut self, reduced: bool) {
        self.reduced_motion = reduced;
        if reduced && self.autoplayed {
            let kind = self.kind;
            self.autoplay(kind);
        }
    }

    /// One step of the story by hand (`,` back and `.` on): paused, shown, `by` of its run.
    pub fn step(&mut self, by: f64) {
        self.playing = false;
        self.active = true;
        self.t = (self.t + by).clamp(0.0, 1.0);
    }

    /// Moves time on by `dt` seconds; at the end of a story, the next one starts (again
    /// from the first if repeating), or it stops.
    pub fn advance(&mut self, dt: f64) {
        if !self.playing {
            return;
        }
        self.t = (self.t + dt * self.speed / RUN_SECONDS).min(1.0);
        if self.t < 1.0 {
            return;
        }
        if !self.next.is_empty() {
            let next = self.next.remove(0);
            if self.repeat {
                self.next.push(self.kind);
            }
            self.kind = next;
            self.t = 0.0;
        } else if self.repeat {
            self.t = 0.0;
        } else {
            // Finished: back to the normal view (its caption and hidden elements go).
            self.playing = false;
            self.active = false;
        }
    }

    /// The story's controls; the titles name the points of `construction`. "Order matters"
    /// is among the stories only while the view draws a comparison (`comparing`).
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        construction: crate::scene::Construction,
        comparing: bool,
    ) {
        let mut kind = self.kind;
        // Its name above it: beside a box as wide as its longest story, the panel squeezed
        // "story" into "stor y". The box is named by it for a screen reader.
        let name = ui.label("story");
        let combo = egui::ComboBox::from_id_salt("story")
            .selected_text(kind.title(construction))
            .show_ui(ui, |ui| {
                for k in AnimationKind::ALL {
                    if k == AnimationKind::Compose && !comparing {
                        continue;
                    }
                    ui.selectable_value(&mut kind, k, k.title(construction));
                }
            })
            .response
            .labelled_by(name.id);
        super::structure::say_choice(ui, &combo, kind.title(construction));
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
        let (time, moved) = super::touch::slider(ui, &mut self.t, |t| {
            egui::Slider::new(t, 0.0..=1.0).text("time")
        });
        let run = RUN_SECONDS / self.speed;
        super::view_words::say_value(ui, &time, format!("{:.2} s of {run:.2} s", self.t * run));
        if moved {
            self.active = true;
        }
        let (speed, _) = super::touch::slider(ui, &mut self.speed, |s| {
            egui::Slider::new(s, 0.1..=4.0)
                .logarithmic(true)
                .text("speed")
        });
        let said = format!("{:.2} times, a run in {run:.2} s", self.speed);
        super::view_words::say_value(ui, &speed, said);
        let mut reduced = self.reduced_motion;
        let check = ui.checkbox(&mut reduced, "Reduced motion: nothing plays by itself");
        let keys = "Space plays the story; , and . step it by a twelfth";
        if super::structure::explained(ui, check, keys).changed() {
            self.set_reduced_motion(reduced);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn with_reduced_motion_nothing_starts_by_itself_and_keys_step_it() {
        let mut a = AnimationState::default();
        a.autoplay(AnimationKind::Intrinsic);
        assert!(a.playing && a.autoplayed, "a lesson step's story plays");
        a.set_reduced_motion(true);
        assert!(
            !a.playing && !a.active,
            "held once reduced motion is asked for"
        );
        assert_eq!(a.kind, AnimationKind::Intrinsic, "ready to play");
        a.autoplay(AnimationKind::GimbalLock);
        assert!(!a.playing && !a.active && a.kind == AnimationKind::GimbalLock);
        a.step(STEP);
        assert!(a.active && !a.playing && (a.t - STEP).abs() < 1e-12);
        a.step(-2.0 * STEP);
        assert_eq!(a.t, 0.0, "not before the start");
        a.toggle();
        assert!(a.playing, "Space still plays it");
        // What the user asks for plays whatever the setting.
        let mut b = AnimationState {
            reduced_motion: true,
            ..AnimationState::default()
        };
        b.play(&[AnimationKind::Construction], false);
        assert!(b.playing);
    }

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
        assert!(a.frame().is_none(), "finished: the normal view again");
        a.toggle();
        assert_eq!(a.t, 0.0, "playing again starts over");
    }

    #[test]
    fn a_playlist_plays_in_turn_and_repeats() {
        let mut a = AnimationState::default();
        a.play(&AnimationKind::ALL, false);
        for &kind in &AnimationKind::ALL {
            assert_eq!(a.kind, kind);
            assert!(a.playing && a.t == 0.0);
            a.advance(RUN_SECONDS);
        }
        assert!(!a.playing, "once through, then still");
        a.play(&AnimationKind::ALL[..2], true);
        let seen: Vec<AnimationKind> = (0..5)
            .map(|_| {
                let kind = a.kind;
                a.advance(RUN_SECONDS);
                kind
            })
            .collect();
        let [first, second] = [AnimationKind::ALL[0], AnimationKind::ALL[1]];
        assert_eq!(seen, [first, second, first, second, first]);
        assert!(a.playing);
        let mut one = AnimationState::default();
        one.play(&[second], true);
        one.advance(RUN_SECONDS * 2.5);
        assert!(one.playing && one.kind == second && one.t == 0.0);
    }
}
