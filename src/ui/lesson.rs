//! The panel's Lesson mode: where the student is in the lesson ("3 / 11"), the step's title,
//! text, formula and live numbers, Previous and Next; and each step's scene set up on
//! entering it (elements, camera, its rotation, its animation).

use super::AnimationState;
use super::readouts::Columns;
use super::rotation_editor::{InputMode, RotationEditor};
use super::structure::section;
use crate::lesson::numbers::{NumberLine, OnScreen, live_lines};
use crate::lesson::{Lesson, Step};
use crate::scene::{Construction, Params};
use egui::RichText;

/// The size of the lesson's text, in points (presenter mode scales it up).
pub const LESSON_TEXT_SIZE: f32 = 15.0;

/// The lesson and where the student is in it.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonState {
    pub lesson: Lesson,
    pub index: usize,
    /// The student's own rotation, kept while a step shows one of its own.
    pub own: Params,
}

impl LessonState {
    pub fn new(lesson: Lesson, index: usize, own: Params) -> LessonState {
        LessonState {
            index: index.min(lesson.len().saturating_sub(1)),
            lesson,
            own,
        }
    }

    pub fn step(&self) -> &Step {
        &self.lesson.steps[self.index]
    }

    /// "3 / 11".
    pub fn position(&self) -> String {
        format!("{} / {}", self.index + 1, self.lesson.len())
    }

    /// Goes to step `index` (clamped to the lesson), setting its scene up.
    pub fn go_to(
        &mut self,
        index: usize,
        params: &mut Params,
        editor: &mut RotationEditor,
        animation: &mut AnimationState,
    ) {
        if self.step().rotation.is_none() {
            // The student's own rotation, as left in a step without one of its own.
            self.own = *params;
        }
        self.index = index.min(self.lesson.len() - 1);
        self.enter(params, editor, animation);
    }

    /// Sets the current step's scene up: its elements and camera, its rotation (or the
    /// student's own), and its animation from the start.
    pub fn enter(
        &self,
        params: &mut Params,
        editor: &mut RotationEditor,
        animation: &mut AnimationState,
    ) {
        let step = self.step();
        *params = step.params(self.own, params);
        let mode = match params.construction {
            Construction::Zyz => InputMode::Zyz,
            Construction::Zyx => InputMode::Zyx,
        };
        editor.set_mode(mode, params);
        match step.animate {
            Some(kind) => animation.autoplay(kind),
            None => {
                *animation = AnimationState {
                    reduced_motion: animation.reduced_motion,
                    ..AnimationState::default()
                }
            }
        }
    }

    pub fn next(
        &mut self,
        params: &mut Params,
        editor: &mut RotationEditor,
        animation: &mut AnimationState,
    ) {
        self.go_to(self.index + 1, params, editor, animation);
    }

    pub fn previous(
        &mut self,
        params: &mut Params,
        editor: &mut RotationEditor,
        animation: &mut AnimationState,
    ) {
        self.go_to(self.index.saturating_sub(1), params, editor, animation);
    }
}

/// The size of a step's formula, in points.
pub const FORMULA_SIZE: f32 = 19.0;

/// The smallest a formula part is set to fit the panel, in points; below it, it wraps.
const SMALLEST_FORMULA_SIZE: f32 = 13.0;

/// A step's formula, broken only between its parts (written three spaces apart in the
/// lesson file: "Q = …,   R₃₁ = …"), never inside an expression: a part wider than the panel
/// is set smaller to fit.
fn formula_ui(ui: &mut egui::Ui, formula: &str) {
    let width = ui.available_width().max(1.0);
    let color = ui.visuals().strong_text_color();
    let parts = formula_parts(formula);
    super::structure::formula(ui, &parts.join(" "), |ui| {
        ui.spacing_mut().item_spacing.x = FORMULA_SIZE;
        for part in parts {
            let layout = |size: f32, wrap: f32| {
                ui.ctx().fonts_mut(|fonts| {
                    fonts.layout(
                        part.to_string(),
                        egui::FontId::proportional(size),
                        color,
                        wrap,
                    )
                })
            };
            let natural = layout(FORMULA_SIZE, f32::INFINITY).size().x;
            let size = (FORMULA_SIZE * (width / natural).min(1.0)).max(SMALLEST_FORMULA_SIZE);
            // Wrapped inside the part only at the smallest size; painted, since the whole
            // formula is one text to a screen reader.
            let galley = layout(
                size,
                if size > SMALLEST_FORMULA_SIZE {
                    f32::INFINITY
                } else {
                    width
                },
            );
            let (rect, _) = ui.allocate_exact_size(galley.size(), egui::Sense::hover());
            ui.painter().galley(rect.min, galley, color);
        }
    });
}

/// The parts of a formula: what stands between runs of three or more spaces.
pub fn formula_parts(formula: &str) -> Vec<&str> {
    formula
        .split("   ")
        .map(str::trim)
        .filter(|part| !part.is_empty())
        .collect()
}

/// The heading of a step's argument in full.
pub const DETAILS_HEADING: &str = "The argument in full";

/// The errata a step cites ("ERRATA 3"), in full, folded: the student has the program, not
/// the lecture's ERRATA.md.
fn errata_ui(ui: &mut egui::Ui, step: &crate::lesson::Step) {
    let words = format!("{} {}", step.text, step.details.as_deref().unwrap_or(""));
    let cited: Vec<_> = crate::lesson::errata::ERRATA
        .iter()
        .filter(|e| words.contains(&format!("ERRATA {}", e.number)))
        .collect();
    if cited.is_empty() {
        return;
    }
    section(
        ui,
        egui::CollapsingHeader::new("The lecture's errata cited here").default_open(false),
        |ui| {
            for erratum in cited {
                let text = format!("ERRATA {}: {}", erratum.number, erratum.text);
                ui.add(egui::Label::new(RichText::new(text).size(LESSON_TEXT_SIZE)).wrap());
            }
        },
    );
}

/// The Lesson section of the panel. In presenter mode (`presenting`) a step's argument in
/// full starts folded, so that the slide shows its text, formula and numbers.
pub fn lesson_ui(
    ui: &mut egui::Ui,
    lesson: &mut LessonState,
    params: &mut Params,
    editor: &mut RotationEditor,
    animation: &mut AnimationState,
    presenting: bool,
) {
    let focused = ui.memory(|m| m.focused());
    ui.horizontal(|ui| {
        let earlier = lesson.index > 0;
        let previous = ui.add_enabled(earlier, egui::Button::new("◀ Previous"));
        if previous.clicked() {
            lesson.previous(params, editor, animation);
        }
        // Read out as a screen reader should say it: "step 3 of 11: ZYZ Euler angles".
        let said = format!(
            "step {} of {}: {}",
            lesson.index + 1,
            lesson.lesson.len(),
            lesson.step().title
        );
        ui.strong(lesson.position())
            .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, said.clone()));
        let more = lesson.index + 1 < lesson.lesson.len();
        let next = ui.add_enabled(more, egui::Button::new("Next ▶"));
        if next.clicked() {
            lesson.next(params, editor, animation);
        }
        // At the first or the last step the button that led there is off: the focus goes
        // to the other one.
        super::structure::keep_focus_near(focused, &next, more, &previous);
        super::structure::keep_focus_near(focused, &previous, earlier, &next);
    });
    let step = lesson.step().clone();
    super::structure::heading(ui, &step.title, 2);
    // Every line wraps to the panel, so a narrow panel (presenter mode) stays narrow.
    ui.add(egui::Label::new(RichText::new(&step.text).size(LESSON_TEXT_SIZE)).wrap());
    if let Some(details) = &step.details {
        section(
            ui,
            egui::CollapsingHeader::new(DETAILS_HEADING)
                .id_salt(("lesson details", presenting))
                .default_open(!presenting),
            |ui| {
                ui.add(egui::Label::new(RichText::new(details).size(LESSON_TEXT_SIZE)).wrap());
            },
        );
    }
    errata_ui(ui, &step);
    ui.add_space(4.0);
    formula_ui(ui, &step.formula);
    ui.add_space(4.0);
    // The numbers of the frame on screen: the animation's at this moment while it plays.
    let on_screen = OnScreen::of(params, animation.frame());
    for line in live_lines(&step.numbers, &on_screen, editor.unit) {
        match line {
            NumberLine::Text(text) => {
                // Broken only between its parts, as the free panel's readouts are.
                let text = super::readouts::whole_parts(&text);
                ui.add(egui::Label::new(RichText::new(text).monospace()).wrap());
            }
            // A matrix as the free panel sets it: a 3×3 grid, R's columns in n, o, a's colours.
            NumberLine::Matrix { name, matrix } => {
                ui.label(RichText::new(format!("{name} =")).monospace());
                let columns = if name == "R" {
                    Columns::NOA
                } else {
                    Columns::Plain
                };
                super::readouts::matrix_grid(ui, name, &matrix, columns);
            }
        }
    }
    ui.separator();
    ui.label("Change the rotation here; the numbers follow.");
    editor.ui(ui, params);
}
