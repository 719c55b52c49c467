//! The panel's Practice mode: the exercise, what the student types or moves, the live
//! feedback, hints one at a time, Reveal, Next and the score; and the scene each exercise
//! shows (the ghost target, Q hidden until it is found).

use super::readouts::{Columns, matrix_grid};
use super::rotation_editor::{InputMode, RotationEditor};
use super::structure::section;
use crate::input::InputError;
use crate::input::rotation::{AngleUnit, parse_numbers};
use crate::practice::{Answer, Exercise, Kind, Session};
use crate::scene::{Construction, Element, Params};
use glam::DVec3;

/// The session and the fields being typed.
#[derive(Clone, Debug, PartialEq)]
pub struct PracticeState {
    pub session: Session,
    /// Read the matrix: θₖ as typed (in the panel's unit).
    pub angle_text: String,
    /// Read the matrix: k as typed.
    pub axis_text: String,
    /// Predict Q: Q as typed.
    pub point_text: String,
    /// What is wrong with what was typed.
    pub input_error: Option<String>,
}

impl PracticeState {
    pub fn new(kinds: &[Kind], seed: u64) -> PracticeState {
        PracticeState {
            session: Session::new(kinds, seed),
            angle_text: String::new(),
            axis_text: String::new(),
            point_text: String::new(),
            input_error: None,
        }
    }

    /// Sets the figure and the sliders up for the current exercise.
    pub fn start(&self, params: &mut Params, editor: &mut RotationEditor) {
        let keep = *params;
        *params = match &self.session.current {
            // The student starts from no turn, in the exercise's convention.
            Exercise::FindAngles { construction, .. } => {
                Params::from_angles(*construction, [0.0; 3])
            }
            e => Params::from_matrix(e.rotation()),
        }
        .keeping_view_of(&keep);
        let mode = match params.construction {
            Construction::Zyz => InputMode::Zyz,
            Construction::Zyx => InputMode::Zyx,
        };
        editor.set_mode(mode, params);
    }

    /// Whether what states the answer is kept back now: read the matrix and predict Q until
    /// solved or revealed (an animation, the interpolation from I to R, C and a body carried
    /// by the frame all state θₖ, k or Q). Find the angles shows the student's own rotation.
    pub fn answer_kept_back(&self) -> bool {
        let done = self.session.solved || self.session.revealed;
        !done && !matches!(self.session.current, Exercise::FindAngles { .. })
    }

    /// Whether the student answers with the rotation's sliders (find the angles); in the
    /// other kinds the rotation is the exercise's, given.
    pub fn sliders_answer(&self) -> bool {
        matches!(self.session.current, Exercise::FindAngles { .. })
    }

    /// The figure as the exercise shows it: the ghost target, and what would give the
    /// answer away hidden until it is solved or revealed.
    pub fn shown(&self, params: &Params) -> Params {
        let mut shown = *params;
        let done = self.session.solved || self.session.revealed;
        if self.answer_kept_back() {
            shown.animation = None;
            for e in [Element::Interpolation, Element::FrameC, Element::Body] {
                shown.show.set(e, false);
            }
        }
        // The frames (and the ghost) tell the story; the construction's arcs would crowd it.
        shown.show.set(Element::Path, false);
        shown.show.set(Element::Spin, false);
        match &self.session.current {
            Exercise::FindAngles { target, .. } => {
                shown.ghost = Some(*target);
                shown.show.set(Element::EulerAxis, false);
            }
            Exercise::ReadMatrix { .. } => shown.show.set(Element::EulerAxis, done),
            Exercise::PredictQ { .. } => {
                for e in [Element::Q, Element::Frame] {
                    shown.show.set(e, done);
                }
                shown.show.set(Element::EulerAxis, false);
                shown.show.set(Element::Pole, true);
            }
        }
        shown
    }

    /// Checks what was typed (read the matrix, predict Q) in the panel's unit.
    pub fn check_typed(&mut self, unit: AngleUnit) {
        match self.typed_answer(unit) {
            Ok(answer) => {
                self.input_error = None;
                self.session.check(&answer);
            }
            Err(e) => self.input_error = Some(e.to_string()),
        }
    }

    fn typed_answer(&self, unit: AngleUnit) -> Result<Answer, InputError> {
        match self.session.current {
            Exercise::PredictQ { .. } => {
                let q = parse_numbers::<3>("Q", &self.point_text, "X,Y,Z")?;
                Ok(Answer::Point(DVec3::from_array(q)))
            }
            _ => {
                let [angle] = parse_numbers::<1>("θₖ", &self.angle_text, "THETA")?;
                // At θ = 0 any axis is right, so an empty k is allowed there and checked.
                let axis = if self.axis_text.trim().is_empty() {
                    DVec3::ZERO
                } else {
                    DVec3::from_array(parse_numbers::<3>("k", &self.axis_text, "KX,KY,KZ")?)
                };
                Ok(Answer::AxisAngle {
                    angle: unit.to_radians(angle),
                    axis,
                })
            }
        }
    }

    /// On to the next exercise, its fields empty and its scene set up.
    pub fn next(&mut self, params: &mut Params, editor: &mut RotationEditor) {
        self.session.next();
        self.angle_text.clear();
        self.axis_text.clear();
        self.point_text.clear();
        self.input_error = None;
        self.start(params, editor);
    }
}

/// The Practice section of the panel.
pub fn practice_ui(
    ui: &mut egui::Ui,
    practice: &mut PracticeState,
    params: &mut Params,
    editor: &mut RotationEditor,
) {
    let exercise = practice.session.current.clone();
    // The set and number on a line of their own, so that a narrow panel does not leave
    // "1)" alone under the heading.
    super::structure::heading(ui, format!("Practice: {}", exercise.kind().title()), 1);
    ui.label(format!(
        "set {}, no. {}",
        practice.session.seed,
        practice.session.index + 1
    ));
    ui.label(exercise.prompt());
    match &exercise {
        Exercise::FindAngles { target, .. } => {
            // The same task without sight: the target frame's axes as numbers, the columns
            // of its matrix, as a worksheet gives them.
            section(
                ui,
                egui::CollapsingHeader::new("The target in numbers: its matrix [nₜ oₜ aₜ]")
                    .default_open(false),
                |ui| {
                    ui.label("R_target =");
                    matrix_grid(ui, "R_target", target, Columns::Frame(["nₜ", "oₜ", "aₜ"]));
                },
            );
            editor.ui(ui, params);
            // Feedback follows the sliders, live.
            practice.session.check(&Answer::Rotation(params.rotation));
        }
        Exercise::ReadMatrix { matrix, .. } => {
            ui.label("R =");
            matrix_grid(ui, "R", matrix, Columns::NOA);
            // The example follows the panel's unit: 120° is 2.094 rad.
            let wrong = practice.input_error.clone();
            let example = angle_example(editor.unit);
            let wrong = wrong.as_deref();
            let entered = [
                typed_field(ui, "θₖ", &mut practice.angle_text, example, wrong),
                typed_field(ui, "k", &mut practice.axis_text, "e.g. 1, 1, 0", wrong),
            ];
            if check_button(ui) || entered.contains(&true) {
                practice.check_typed(editor.unit);
            }
        }
        Exercise::PredictQ { .. } => {
            let wrong = practice.input_error.clone();
            let entered = typed_field(
                ui,
                "Q",
                &mut practice.point_text,
                "x, y, z",
                wrong.as_deref(),
            );
            if check_button(ui) || entered {
                practice.check_typed(editor.unit);
            }
        }
    }
    if let Some(error) = &practice.input_error {
        ui.colored_label(ui.visuals().error_fg_color, error);
    }
    if let Some(feedback) = &practice.session.feedback {
        // A green that keeps 4.5:1 on either theme's panel.
        let color = if feedback.solved && ui.visuals().dark_mode {
            egui::Color32::from_rgb(110, 220, 160)
        } else if feedback.solved {
            egui::Color32::from_rgb(0, 120, 80)
        } else {
            ui.visuals().warn_fg_color
        };
        ui.colored_label(color, &feedback.message);
    }
    let hints = exercise.hints_as_printed(crate::practice::exercise::WINDOW_DECIMALS);
    for (i, hint) in hints.iter().take(practice.session.hints_shown).enumerate() {
        ui.label(hint_line(i, hint));
    }
    if practice.session.revealed {
        ui.strong(format!("Answer: {}", exercise.solution()));
    }
    // A fixed id for the row, so that the button pressed keeps the focus while the texts
    // above it come and go (a hint, the feedback, the next exercise's prompt).
    let focused = ui.memory(|m| m.focused());
    stable(ui, "practice buttons", |ui| {
        ui.horizontal(|ui| {
            let more = practice.session.hints_shown < hints.len();
            let label = format!("Hint ({} of {})", practice.session.hints_shown, hints.len());
            let hint = ui.add_enabled(more, egui::Button::new(label));
            if hint.clicked() {
                practice.session.hint();
            }
            let reveal = ui.button("Reveal");
            if reveal.clicked() {
                practice.session.reveal();
            }
            // The last hint shown, its button is off: the focus goes on to Reveal.
            super::structure::keep_focus_near(focused, &hint, more, &reveal);
            if ui.button("Next").clicked() {
                practice.next(params, editor);
            }
        })
    });
    ui.label(practice.session.score_text());
}

/// Hint number `index + 1` as the panel shows it and the live region says it.
pub fn hint_line(index: usize, hint: impl std::fmt::Display) -> String {
    format!("Hint {}: {hint}", index + 1)
}

/// `add` in a child whose widgets' ids stay the same whatever was drawn before it (egui's
/// push_id salts its child with the parent's running count of widgets), so that the focus
/// stays on a button or field while the texts around it come and go.
fn stable<R>(
    ui: &mut egui::Ui,
    salt: impl std::hash::Hash + std::fmt::Debug,
    add: impl FnOnce(&mut egui::Ui) -> R,
) -> R {
    let id = egui::Id::unique("eulerlab: practice").with(salt);
    ui.scope_builder(egui::UiBuilder::new().scope_id(id), add)
        .inner
}

/// Check, with an id that stays while the feedback above and below it changes.
fn check_button(ui: &mut egui::Ui) -> bool {
    stable(ui, "practice check", |ui| ui.button("Check").clicked())
}

/// How wide a typed field is: its example fits whole (a test measures it).
pub const FIELD_WIDTH: f32 = 220.0;

/// θₖ's example, in the panel's unit: 120° is 2.094 rad.
pub fn angle_example(unit: AngleUnit) -> &'static str {
    match unit {
        AngleUnit::Degrees => "0 to 180, e.g. 120",
        AngleUnit::Radians => "0 to π rad, e.g. 2.094",
    }
}

/// A labelled field; where `error` names it ("k: …"), it is marked invalid for a screen
/// reader, its error its description (WCAG 3.3.1).
/// Returns whether Return was pressed in it: the answer is checked and the focus stays in
/// the field (egui would let it go).
fn typed_field(
    ui: &mut egui::Ui,
    name: &str,
    text: &mut String,
    hint: &str,
    error: Option<&str>,
) -> bool {
    stable(ui, ("practice field", name), |ui| {
        ui.horizontal(|ui| {
            let label = ui.label(name);
            let field = ui
                .add(
                    egui::TextEdit::singleline(text)
                        .hint_text(hint)
                        .desired_width(FIELD_WIDTH),
                )
                .labelled_by(label.id);
            if let Some(error) = error.filter(|e| e.starts_with(&format!("{name}:"))) {
                ui.ctx().accesskit_node_builder(field.id, |node| {
                    node.set_invalid(egui::accesskit::Invalid::True);
                    node.set_description(error.to_string());
                });
            }
            let entered = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if entered {
                field.request_focus();
            }
            entered
        })
        .inner
    })
}
