//! What a screen reader hears without moving the focus (WCAG 2.1, 4.1.3 status messages):
//! each frame's news, found by comparing what the panel says before and after it, said once
//! in the polite live region. Practice feedback and the score, a hint or the answer asked
//! for, an exercise's prompt, a lesson step, an input error, the status line, Help opening,
//! an animation starting and ending, and what a change of the rotation did; never what a
//! sighted student cannot see (in practice, the rotation that is the answer).

use super::PanelState;
use super::view_words::change_words;
use crate::scene::Params;

/// What is said as Help opens.
pub const HELP_OPENED: &str =
    "Help is open: the keys and the mouse, in a window over the view; Esc closes it";

/// The part of the panel's state whose changes are news, taken before and after a frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Heard {
    params: Params,
    /// The lesson's step: its position and title ("step 4 of 12: ZYZ Euler angles").
    step: Option<String>,
    practice: Option<PracticeHeard>,
    /// What is wrong with what was typed in the rotation's own fields.
    typed_error: Option<String>,
    /// The animation on screen and whether it plays: (its name, playing, finished).
    animation: Option<(&'static str, bool, bool)>,
    /// Its caption now: it changes a few times a run (each turn of the story), which is the
    /// rate a screen reader can follow.
    caption: Option<String>,
    /// The status line ("wrote ./eulerlab-screenshot-001.png") and whether Help is open.
    status: Option<String>,
    help: bool,
}

#[derive(Clone, Debug, PartialEq)]
struct PracticeHeard {
    index: u64,
    /// The exercise's title and prompt, as the panel shows them.
    prompt: String,
    feedback: Option<String>,
    solved: bool,
    score: String,
    input_error: Option<String>,
    /// Whether the rotation is the answer (read the matrix, predict Q, until solved).
    kept_back: bool,
    /// Whether the student's own sliders make the rotation (find the angles).
    sliders: bool,
    /// The hints shown ("Hint 2: …", as the panel shows them) and the answer, once Reveal
    /// has shown it: asked for, so no secret.
    hints: Vec<String>,
    answer: Option<String>,
}

impl Heard {
    pub fn of(state: &PanelState) -> Heard {
        let practice = state.practice.as_ref().map(|p| {
            let exercise = &p.session.current;
            PracticeHeard {
                index: p.session.index,
                prompt: format!(
                    "Exercise {}: {}. {}",
                    p.session.index + 1,
                    exercise.kind().title(),
                    exercise.prompt()
                ),
                feedback: p.session.feedback.as_ref().map(|f| f.message.clone()),
                solved: p.session.solved,
                score: p.session.score_text(),
                input_error: p.input_error.clone(),
                kept_back: p.answer_kept_back(),
                sliders: p.sliders_answer(),
                hints: exercise
                    .hints_as_printed(crate::practice::exercise::WINDOW_DECIMALS)
                    .iter()
                    .take(p.session.hints_shown)
                    .enumerate()
                    .map(|(i, hint)| super::practice::hint_line(i, hint))
                    .collect(),
                answer: p
                    .session
                    .revealed
                    .then(|| format!("Answer: {}", exercise.solution())),
            }
        });
        let step = state.lesson.as_ref().map(|l| {
            format!(
                "step {} of {}: {}",
                l.index + 1,
                l.lesson.len(),
                l.step().title
            )
        });
        let animation = state.animation.frame().map(|frame| {
            (
                crate::figure_format::animation_name(frame.kind),
                state.animation.playing,
                state.animation.t >= 1.0,
            )
        });
        // The turn under way ("1. about y by θ"), not how far it has come, which changes
        // every frame.
        let caption = state.animation.frame().map(|frame| {
            let caption = frame.evaluate(&state.params).caption;
            caption.split(": ").next().unwrap_or_default().to_string()
        });
        Heard {
            params: state.params,
            step,
            practice,
            typed_error: state.editor.message.clone(),
            animation,
            caption,
            status: state.status.clone(),
            help: state.show_help,
        }
    }
}

/// What the live region says, kept from frame to frame: the state as last heard, and the
/// last news. It compares whole frames, so that what happens between them (an animation
/// reaching its end as time moves on, before the panel is drawn) is heard too.
#[derive(Clone, Debug, Default)]
pub struct Announcer {
    heard: Option<Heard>,
    /// The live region's text: the last news.
    pub said: Option<String>,
}

impl Announcer {
    /// Hears `state` at the end of a frame; the live region's text, if there is any yet.
    pub fn hear(&mut self, state: &PanelState) -> Option<&str> {
        let now = Heard::of(state);
        if let Some(words) = self.heard.as_ref().and_then(|before| news(before, &now)) {
            self.said = Some(words);
        }
        self.heard = Some(now);
        self.said.as_deref()
    }
}

/// The news between `before` and `after`, most pressing first: an input error, practice's
/// feedback or a new exercise, a lesson step, the animation, then what the rotation did.
pub fn news(before: &Heard, after: &Heard) -> Option<String> {
    let new =
        |b: &Option<String>, a: &Option<String>| a.clone().filter(|text| b.as_ref() != Some(text));
    if let Some(error) = new(&before.typed_error, &after.typed_error) {
        return Some(error);
    }
    if let Some(practice) = &after.practice {
        let was = before.practice.as_ref();
        if let Some(error) = new(
            &was.and_then(|p| p.input_error.clone()),
            &practice.input_error,
        ) {
            return Some(error);
        }
        if was.is_none_or(|p| p.index != practice.index) {
            return Some(format!("{} {}", practice.prompt, practice.score));
        }
        let was = was.expect("the same exercise");
        // A hint or the answer asked for, with the score that now counts it.
        if practice.hints.len() > was.hints.len()
            && let Some(hint) = practice.hints.last()
        {
            return Some(format!("{hint} {}", practice.score));
        }
        if let Some(answer) = new(&was.answer, &practice.answer) {
            return Some(format!("{answer} {}", practice.score));
        }
        // Find the angles checks on every slider move: its feedback is news when it turns
        // to solved; a checked answer's feedback always is.
        let checked = !practice.sliders && new(&was.feedback, &practice.feedback).is_some();
        if checked || (practice.solved && !was.solved) {
            let feedback = practice.feedback.clone().unwrap_or_default();
            return Some(format!("{feedback} {}", practice.score));
        }
    }
    if let Some(step) = new(&before.step, &after.step) {
        return Some(step);
    }
    if let Some(status) = new(&before.status, &after.status) {
        return Some(status);
    }
    if after.help && !before.help {
        return Some(format!("{HELP_OPENED}."));
    }
    match (before.animation, after.animation) {
        (Some((_, false, _)) | None, Some((name, true, _))) => {
            return Some(format!("playing: {name}"));
        }
        // The next story of a run.
        (Some((was, true, _)), Some((name, true, _))) if was != name => {
            return Some(format!("playing: {name}"));
        }
        // At its end a story either holds its last moment or gives the view back.
        (Some((name, true, false)), Some((_, false, true)) | None) => {
            return Some(format!("finished: {name}"));
        }
        _ => {}
    }
    // While a story plays, each new caption (never in practice, where the story is hidden).
    let playing = after.animation.is_some_and(|(_, playing, _)| playing);
    let said = new(&before.caption, &after.caption)
        .filter(|caption| playing && !caption.is_empty() && after.practice.is_none());
    if said.is_some() {
        return said;
    }
    let hidden = after.practice.as_ref().is_some_and(|p| p.kept_back);
    if hidden {
        return None;
    }
    let change = change_words(&before.params, &after.params)?;
    // Find the angles: what a slider did, and how far the frames now are, which the panel
    // shows live (where Q went says nothing of the target).
    if let Some(practice) = after.practice.as_ref().filter(|p| p.sliders)
        && let Some(feedback) = &practice.feedback
    {
        let moved = change.split("; ").next().unwrap_or_default();
        let apart = feedback.split(" (").next().unwrap_or(feedback);
        return Some(format!("{moved}; {}", lower_first(apart)));
    }
    Some(change)
}

/// `text` with its first letter small, to follow a semicolon.
fn lower_first(text: &str) -> String {
    let mut chars = text.chars();
    chars.next().map_or_else(String::new, |first| {
        first.to_lowercase().chain(chars).collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::practice::{Exercise, Kind};
    use crate::shown::AngleUnit;
    use crate::ui::practice::PracticeState;

    fn practising(kind: Kind, seed: u64) -> PanelState {
        PanelState::practising(PracticeState::new(&[kind], seed))
    }

    fn next(state: &mut PanelState) {
        let practice = state.practice.as_mut().unwrap();
        practice.next(&mut state.params, &mut state.editor);
    }

    #[test]
    fn the_announcer_hears_what_happens_between_frames() {
        // The window moves the animation on before it draws the panel: a story's end comes
        // between two frames, and is heard.
        let mut state = PanelState::default();
        let mut announcer = Announcer::default();
        assert_eq!(announcer.hear(&state), None, "nothing to say at first");
        state
            .animation
            .play(&[crate::scene::AnimationKind::Construction], false);
        assert_eq!(announcer.hear(&state), Some("playing: construction"));
        state.animation.advance(100.0);
        assert_eq!(announcer.hear(&state), Some("finished: construction"));
        assert_eq!(
            announcer.hear(&state),
            Some("finished: construction"),
            "kept"
        );
    }

    #[test]
    fn a_new_exercise_is_announced_and_never_its_answer() {
        for kind in [Kind::PredictQ, Kind::ReadMatrix] {
            let mut state = practising(kind, 3);
            for _ in 0..4 {
                let before = Heard::of(&state);
                next(&mut state);
                let said = news(&before, &Heard::of(&state)).expect("news");
                let e = state.practice.as_ref().unwrap().session.current.clone();
                assert!(said.starts_with("Exercise "), "{said}");
                assert!(said.contains("Score:"), "{said}");
                assert!(!said.contains("Q moves"), "{kind:?}: {said}");
                if kind == Kind::ReadMatrix {
                    assert!(!said.contains("φ ="), "not the target's angles: {said}");
                }
                let q = e.rotation().z_axis;
                let q_text = crate::shown::true_minus(&format!("{:.2}, {:.2}", q.x, q.y));
                assert!(!said.contains(&q_text), "{said}");
                // A change of the view the answer is (none a student makes) says nothing.
                let before = Heard::of(&state);
                state.params.camera.azimuth_deg += 10.0;
                assert_eq!(news(&before, &Heard::of(&state)), None);
            }
        }
    }

    #[test]
    fn a_slider_moved_in_find_the_angles_says_how_far_the_frames_are() {
        let mut state = practising(Kind::FindAngles, 3);
        let before = Heard::of(&state);
        let practice = state.practice.as_mut().unwrap();
        let mut angles = state.params.angles;
        angles[0] += 2f64.to_radians();
        state.params =
            Params::from_angles(state.params.construction, angles).keeping_view_of(&state.params);
        let practice_check = crate::practice::Answer::Rotation(state.params.rotation);
        practice.session.check(&practice_check);
        let said = news(&before, &Heard::of(&state)).expect("the move heard");
        assert!(said.starts_with("φ = 2°; the frames are "), "{said}");
        assert!(said.ends_with("° apart"), "{said}");
    }

    #[test]
    fn the_status_line_and_help_are_announced() {
        let mut state = PanelState::default();
        let before = Heard::of(&state);
        state.status = Some("wrote ./eulerlab-screenshot-001.png".into());
        assert_eq!(
            news(&before, &Heard::of(&state)).as_deref(),
            Some("wrote ./eulerlab-screenshot-001.png")
        );
        let before = Heard::of(&state);
        state.show_help = true;
        let said = news(&before, &Heard::of(&state)).unwrap();
        assert!(said.starts_with("Help is open"), "{said}");
    }

    #[test]
    fn a_hint_and_the_answer_asked_for_are_announced_with_the_score() {
        for kind in Kind::ALL.iter().copied() {
            let mut state = practising(kind, 5);
            let before = Heard::of(&state);
            state.practice.as_mut().unwrap().session.hint();
            let said = news(&before, &Heard::of(&state)).expect("the hint heard");
            let first = state
                .practice
                .as_ref()
                .unwrap()
                .session
                .current
                .hints_as_printed(crate::practice::exercise::WINDOW_DECIMALS)[0]
                .clone();
            assert_eq!(
                said,
                format!("Hint 1: {first} Score: 0 solved of 1 (1 hints)")
            );
            let before = Heard::of(&state);
            state.practice.as_mut().unwrap().session.reveal();
            let said = news(&before, &Heard::of(&state)).expect("the answer heard");
            let solution = state.practice.as_ref().unwrap().session.current.solution();
            assert!(
                said.starts_with(&format!("Answer: {solution}")),
                "{kind:?}: {said}"
            );
        }
    }

    #[test]
    fn feedback_the_score_a_step_an_error_and_the_animation_are_announced() {
        // Predict Q: a typed answer's feedback with the score; a bad one's error.
        let mut state = practising(Kind::PredictQ, 1);
        let q = state
            .practice
            .as_ref()
            .unwrap()
            .session
            .current
            .rotation()
            .z_axis;
        // What is said when `typed` is checked.
        let checked = |state: &mut PanelState, typed: String| {
            let before = Heard::of(state);
            let practice = state.practice.as_mut().unwrap();
            practice.point_text = typed;
            practice.check_typed(AngleUnit::Degrees);
            news(&before, &Heard::of(state)).unwrap()
        };
        let said = checked(&mut state, format!("{}, {}, {}", q.x, q.y, q.z));
        assert!(
            said.starts_with("Solved") && said.contains("Score: 1 solved of 1"),
            "{said}"
        );
        let said = checked(&mut state, "1, two, 3".into());
        assert!(said.contains("two"), "the input error: {said}");
        // Find the angles: solved is news, each slider step's distance is not.
        let mut state = practising(Kind::FindAngles, 2);
        let Exercise::FindAngles { target, .. } = state.practice.as_ref().unwrap().session.current
        else {
            panic!()
        };
        let before = Heard::of(&state);
        state
            .practice
            .as_mut()
            .unwrap()
            .session
            .check(&crate::practice::Answer::Rotation(target));
        let said = news(&before, &Heard::of(&state)).unwrap();
        assert!(said.starts_with("Solved"), "{said}");
        // The lesson's step, and an animation starting and ending.
        let mut state =
            PanelState::in_lesson(crate::lesson::Lesson::built_in(), 0, Params::default());
        let before = Heard::of(&state);
        state.go_to_step(3);
        assert_eq!(
            news(&before, &Heard::of(&state)).as_deref(),
            Some("step 4 of 12: ZYZ Euler angles")
        );
        let mut state = PanelState::default();
        let before = Heard::of(&state);
        state
            .animation
            .play(&[crate::scene::AnimationKind::Construction], false);
        assert_eq!(
            news(&before, &Heard::of(&state)).as_deref(),
            Some("playing: construction")
        );
        // Its captions as they change, a few times a run.
        let mut said = Vec::new();
        for _ in 0..120 {
            let before = Heard::of(&state);
            state.animation.advance(0.05);
            if state.animation.t < 1.0 {
                said.extend(news(&before, &Heard::of(&state)));
            }
        }
        assert!((2..=8).contains(&said.len()), "{said:?}");
        state
            .animation
            .play(&[crate::scene::AnimationKind::Construction], false);
        let before = Heard::of(&state);
        state.animation.advance(100.0);
        assert_eq!(
            news(&before, &Heard::of(&state)).as_deref(),
            Some("finished: construction")
        );
    }
}
