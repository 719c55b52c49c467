//! The egui side panel: a plain state struct and `fn panel(&mut PanelState, &mut Ui)`, with no
//! wgpu in it, so it is tested with egui_kittest without a GPU.

pub mod animation;
pub mod announcements;
pub mod interpolation;
pub mod lesson;
pub mod order;
pub mod page;
pub mod practice;
pub mod presenter;
pub mod readouts;
pub mod reproduce;
pub mod rotation_editor;
pub mod structure;
pub mod touch;
pub mod view_words;

pub use animation::AnimationState;
pub use rotation_editor::{InputMode, RotationEditor};

use crate::input::rotation::AngleUnit;
use crate::scene::camera::{Camera, TEXTBOOK_AZIMUTH_DEG, TEXTBOOK_ELEVATION_DEG};
use crate::scene::{Element, Params};
use structure::section;

/// What turning the single-key shortcuts off leaves.
const SINGLE_KEYS_OFF: &str =
    "Off: only keys with Ctrl, the arrows, Page and F keys act; the buttons do the rest";

/// The preset views: name, azimuth, elevation (degrees).
pub const PRESET_VIEWS: [(&str, f64, f64); 4] = [
    ("Textbook", TEXTBOOK_AZIMUTH_DEG, TEXTBOOK_ELEVATION_DEG),
    ("Top", 0.0, 90.0),
    ("Front", 0.0, 0.0),
    ("Side", 90.0, 0.0),
];

/// The panel's section with Euler's theorem's numbers; while it is open the view draws C.
pub const EULER_THEOREM_SECTION: &str = "Euler's theorem, with numbers (draws C)";

/// Everything the panel controls.
#[derive(Clone, Debug, PartialEq)]
pub struct PanelState {
    pub params: Params,
    pub editor: RotationEditor,
    pub animation: AnimationState,
    /// The size a screenshot is written at, as typed ("1600x1200").
    pub screenshot_size: String,
    /// Set by the button or key; the window takes it.
    pub screenshot_requested: bool,
    /// The last thing worth telling (a screenshot written, its error).
    pub status: Option<String>,
    pub show_help: bool,
    /// Warnings about the flags the window was opened with (printed by the command line).
    pub warnings: Vec<String>,
    /// Practice mode's session, when the window was opened for practice.
    pub practice: Option<practice::PracticeState>,
    /// Lesson mode: the lesson and the step, when the window was opened for the lesson.
    pub lesson: Option<lesson::LessonState>,
    /// Presenter mode, the interface scale, the panel hidden, full screen.
    pub presenter: presenter::Presenter,
    /// Whether the Euler's theorem section was open (the view draws C while it is).
    pub euler_theorem_open: bool,
    /// The "Order matters" section's two rotations, as typed.
    pub order: order::OrderState,
    /// In a web page: its address and the download asked for (`None` in the window).
    pub page: Option<page::Page>,
    /// Whether keys without a modifier (R, S, P, H, 1–4, Space, Comma, Period) act as
    /// shortcuts: a speech-input user or a stray key may turn them off (WCAG 2.1.4), and the
    /// window remembers the choice.
    pub single_keys: bool,
    /// What Reset replaced, for Ctrl+Z (one step back).
    pub undo: Option<Box<PanelState>>,
}

impl Default for PanelState {
    fn default() -> Self {
        PanelState::new(Params::default())
    }
}

impl PanelState {
    pub fn new(params: Params) -> PanelState {
        PanelState {
            editor: RotationEditor::new(&params, AngleUnit::Degrees),
            params,
            animation: AnimationState::default(),
            screenshot_size: "1600x1200".into(),
            screenshot_requested: false,
            status: None,
            show_help: false,
            warnings: Vec::new(),
            practice: None,
            lesson: None,
            presenter: presenter::Presenter::default(),
            euler_theorem_open: false,
            order: order::OrderState::default(),
            page: None,
            single_keys: true,
            undo: None,
        }
    }

    /// The panel in Lesson mode at step `index` (from 0), the student's own rotation `own`.
    pub fn in_lesson(lesson: crate::lesson::Lesson, index: usize, own: Params) -> PanelState {
        let mut state = PanelState::new(own);
        let lesson = lesson::LessonState::new(lesson, index, own);
        lesson.enter(&mut state.params, &mut state.editor, &mut state.animation);
        state.lesson = Some(lesson);
        state
    }

    /// Lesson mode: moves to step `index` (clamped), as the buttons and keys do.
    pub fn go_to_step(&mut self, index: usize) {
        if let Some(lesson) = &mut self.lesson {
            lesson.go_to(
                index,
                &mut self.params,
                &mut self.editor,
                &mut self.animation,
            );
        }
    }

    /// Lesson mode: the step now (from 0).
    pub fn step_index(&self) -> Option<usize> {
        self.lesson.as_ref().map(|l| l.index)
    }

    /// The panel in Practice mode, its first exercise set up.
    pub fn practising(practice: practice::PracticeState) -> PanelState {
        let mut state = PanelState::default();
        practice.start(&mut state.params, &mut state.editor);
        state.practice = Some(practice);
        state
    }

    /// Back to the lecture's example, keeping the window's size and the unit; Ctrl+Z
    /// (`undo_reset`) brings back what was there.
    pub fn reset(&mut self) {
        let mut before = self.clone();
        before.undo = None;
        self.reset_keeping_settings();
        self.undo = Some(Box::new(before));
        self.status = Some("reset to the lecture's example: Ctrl+Z undoes it".into());
    }

    /// Back to what the last Reset replaced, if anything.
    pub fn undo_reset(&mut self) {
        if let Some(before) = self.undo.take() {
            let page = self.page.take();
            *self = *before;
            // The page's address and pending download are the page's, not the state's.
            self.page = page;
            self.status = Some("reset undone".into());
        }
    }

    fn reset_keeping_settings(&mut self) {
        let single_keys = self.single_keys;
        let page = self.page.take();
        let unit = self.editor.unit;
        let practice = self.practice.take();
        let lesson = self.lesson.take();
        let presenter = self.presenter.clone();
        let background = self.params.background;
        let reduced_motion = self.animation.reduced_motion;
        *self = PanelState::default();
        self.single_keys = single_keys;
        self.page = page;
        self.presenter = presenter;
        // A setting the user chose, as presenter mode is.
        self.animation.reduced_motion = reduced_motion;
        self.params.background = background;
        self.editor = RotationEditor::new(&self.params, unit);
        if let Some(practice) = practice {
            // In practice, back to the start of the same exercise.
            practice.start(&mut self.params, &mut self.editor);
            self.practice = Some(practice);
        }
        if let Some(mut lesson) = lesson {
            // In the lesson, back to the step's own start, the student's rotation the example.
            lesson.own = self.params;
            lesson.enter(&mut self.params, &mut self.editor, &mut self.animation);
            self.lesson = Some(lesson);
        }
    }

    /// Looks from a preset direction.
    pub fn preset_view(&mut self, index: usize) {
        if let Some((_, az, el)) = PRESET_VIEWS.get(index) {
            self.params.camera = Camera {
                azimuth_deg: *az,
                elevation_deg: *el,
                ..self.params.camera
            };
        }
    }

    /// The parameters the view draws now (the animation's moment included).
    pub fn shown(&self) -> Params {
        let params = Params {
            animation: self.animation.frame(),
            ..self.params
        };
        match &self.practice {
            Some(practice) => practice.shown(&params),
            None => params,
        }
    }
}

/// The `body` element's model, or none: a solid carried by the frame.
fn body_choice(ui: &mut egui::Ui, params: &mut Params) {
    use crate::scene::BodyModel;
    let mut chosen = params.show.contains(Element::Body).then_some(params.body);
    let name = |m: Option<BodyModel>| m.map_or("none", BodyModel::name);
    let combo = egui::ComboBox::from_label("body")
        .selected_text(name(chosen))
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut chosen, None, "none");
            for &model in BodyModel::ALL {
                ui.selectable_value(&mut chosen, Some(model), model.name());
            }
        })
        .response;
    let combo = structure::explained(ui, combo, Element::Body.description());
    structure::say_choice(ui, &combo, name(chosen));
    params.show.set(Element::Body, chosen.is_some());
    if let Some(model) = chosen {
        params.body = model;
    }
}

/// The whole panel.
pub fn panel(state: &mut PanelState, ui: &mut egui::Ui) {
    // The slider's row also holds its number box and its name (about 135 points): a slider
    // any wider would widen the panel a little more every frame.
    ui.spacing_mut().slider_width = (ui.available_width() - 150.0).clamp(100.0, 260.0);
    // A solid scroll bar that always shows, so that a long step says it goes on below
    // (egui's floating bars are invisible until the pointer comes near).
    ui.spacing_mut().scroll = egui::style::ScrollStyle::solid();
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
        .show(ui, |ui| {
            match (&mut state.practice, &mut state.lesson) {
                // The readouts would give the answers away: the exercise takes their place.
                (Some(practice), _) => {
                    practice::practice_ui(ui, practice, &mut state.params, &mut state.editor)
                }
                (None, Some(lesson)) => lesson::lesson_ui(
                    ui,
                    lesson,
                    &mut state.params,
                    &mut state.editor,
                    &mut state.animation,
                    state.presenter.on,
                ),
                (None, None) => {
                    structure::heading(ui, "Rotation", 1);
                    state.editor.ui(ui, &mut state.params);
                    ui.separator();
                    let readout = crate::math::Readout::of(&state.params.rotation);
                    readouts::readouts(ui, &readout, state.editor.unit);
                    ui.separator();
                    section(
                        ui,
                        egui::CollapsingHeader::new("The isotropy step, with numbers")
                            .default_open(true),
                        |ui| readouts::isotropy_step(ui, &readout, state.editor.unit),
                    );
                    // Euler's theorem's numbers come with its frame C drawn in the view.
                    let theorem = section(
                        ui,
                        egui::CollapsingHeader::new(EULER_THEOREM_SECTION).default_open(false),
                        |ui| readouts::euler_theorem_steps(ui, &readout, state.editor.unit),
                    );
                    let open = theorem.openness > 0.0;
                    if open != state.euler_theorem_open {
                        state.euler_theorem_open = open;
                        state.params.show.set(Element::FrameC, open);
                    }
                    order::order_section(
                        ui,
                        &mut state.order,
                        &mut state.params,
                        &mut state.editor,
                    );
                }
            }
            ui.separator();
            if state
                .practice
                .as_ref()
                .is_some_and(|p| p.answer_kept_back())
            {
                // Each of these states θₖ, k or Q: they come back once it is solved or revealed.
                ui.label(
                    "Animation and From A to B come back once this exercise is solved or revealed.",
                );
            } else {
                section(
                    ui,
                    egui::CollapsingHeader::new("Animation").default_open(true),
                    |ui| {
                        let comparing = state.params.compose.is_some();
                        state.animation.ui(ui, state.params.construction, comparing);
                    },
                );
                section(
                    ui,
                    egui::CollapsingHeader::new("From A to B: slerp and Euler angles")
                        .default_open(false),
                    |ui| {
                        interpolation::interpolation_ui(
                            ui,
                            &mut state.params,
                            &mut state.animation,
                        );
                    },
                );
            }
            section(
                ui,
                egui::CollapsingHeader::new("Show").default_open(false),
                |ui| {
                    for &element in Element::ALL {
                        let mut shown = state.params.show.contains(element);
                        let check = ui.checkbox(&mut shown, element.name());
                        let what = element.description_in(state.params.construction);
                        if structure::explained(ui, check, &what).changed() {
                            state.params.show.set(element, shown);
                        }
                    }
                    body_choice(ui, &mut state.params);
                },
            );
            section(
                ui,
                egui::CollapsingHeader::new("View").default_open(false),
                |ui| {
                    ui.horizontal_wrapped(|ui| {
                        for (i, (name, _, _)) in PRESET_VIEWS.iter().enumerate() {
                            if ui.button(format!("{} {name}", i + 1)).clicked() {
                                state.preset_view(i);
                            }
                        }
                    });
                    let camera = &mut state.params.camera;
                    touch::slider(ui, &mut camera.azimuth_deg, |v| {
                        egui::Slider::new(v, -180.0..=180.0).text("azimuth °")
                    });
                    touch::slider(ui, &mut camera.elevation_deg, |v| {
                        egui::Slider::new(v, -90.0..=90.0).text("elevation °")
                    });
                    touch::slider(ui, &mut camera.distance, |v| {
                        egui::Slider::new(v, 3.0..=20.0).text("distance")
                    });
                },
            );
            section(
                ui,
                egui::CollapsingHeader::new("For the notes: the render command")
                    .default_open(false),
                |ui| {
                    let command = reproduce::render_command_as_typed(
                        &state.params,
                        &state.screenshot_size,
                        (&state.order.a, &state.order.b),
                        state.editor.unit,
                    );
                    ui.label(egui::RichText::new(&command).monospace());
                    if ui.button("Copy").clicked() {
                        ui.ctx().copy_text(command);
                        state.status = Some("render command copied".into());
                    }
                    if let Some(page) = state.page.clone() {
                        page::link_row(state, &page, ui);
                    }
                },
            );
            ui.separator();
            ui.horizontal(|ui| {
                if ui.button("Reset (R)").clicked() {
                    state.reset();
                }
                if state.undo.is_some() && ui.button("Undo reset (Ctrl+Z)").clicked() {
                    state.undo_reset();
                }
                if ui.button("Help (H)").clicked() {
                    state.show_help = !state.show_help;
                }
            });
            let single_keys = ui.checkbox(
                &mut state.single_keys,
                "Single-key shortcuts (R, S, P, H, 1–4, Space, Comma, Period)",
            );
            structure::explained(ui, single_keys, SINGLE_KEYS_OFF);
            if state.page.is_some() {
                page::download_row(state, ui);
            } else {
                ui.horizontal(|ui| {
                    if ui.button("Screenshot (S)").clicked() {
                        state.screenshot_requested = true;
                    }
                    let label = ui.label("size");
                    ui.add(
                        egui::TextEdit::singleline(&mut state.screenshot_size).desired_width(110.0),
                    )
                    .labelled_by(label.id);
                });
            }
            if let Some(status) = &state.status {
                ui.label(status);
            }
            scroll_to_new_focus(ui);
        });
}

/// Scrolls the panel so that a control that has just taken the focus (Tab, Shift+Tab) is in
/// view (WCAG 2.4.7): egui moves the focus but not the scroll area.
fn scroll_to_new_focus(ui: &mut egui::Ui) {
    let seen = egui::Id::unique("eulerlab: focus scrolled to");
    let ctx = ui.ctx().clone();
    let focused = ctx.memory(|m| m.focused());
    let before = ctx.data(|d| d.get_temp::<Option<egui::Id>>(seen)).flatten();
    if focused != before {
        ctx.data_mut(|d| d.insert_temp(seen, focused));
        if let Some(rect) = focused.and_then(|id| ctx.read_response(id)).map(|r| r.rect) {
            ui.scroll_to_rect(rect, None);
        }
    }
}

/// A shortcut as the help says it: in the window as `SHORTCUTS` says, in a web page (`in_page`)
/// as it works there (no quitting, a download for the screenshot, the browser's full screen).
fn shortcut_words(
    key: &'static str,
    what: &'static str,
    in_page: bool,
) -> Option<(&'static str, &'static str)> {
    if !in_page {
        return Some((key, what));
    }
    match key {
        "Ctrl+Q" => None,
        "S" => Some((key, "download the view as PNG (the size in the panel)")),
        "F11" => Some((key, "the browser's full screen")),
        _ => Some((key, what)),
    }
}

/// The keyboard shortcuts, for the help overlay.
pub const SHORTCUTS: [(&str, &str); 20] = [
    ("Space", "play / pause the animation"),
    (
        "Comma, Period",
        "step the animation back / on by a twelfth of its run",
    ),
    ("P", "presenter mode: full screen, larger, dark"),
    ("F11", "full screen"),
    ("F9", "hide or show the panel"),
    (
        "Tab, Shift+Tab",
        "move the focus through the panel's controls (Esc lets it go)",
    ),
    ("Shift+Left, Shift+Right", "orbit the view about z by 5°"),
    ("Shift+Up, Shift+Down", "raise or lower the view by 5°"),
    (
        "Ctrl+= / Ctrl+− / Ctrl+0",
        "larger / smaller / the mode's size",
    ),
    (
        "PageDown, PageUp",
        "the lesson's next / previous step (a clicker)",
    ),
    ("Home, End", "the lesson's first / last step"),
    ("R", "reset to the lecture's example"),
    ("Ctrl+Z", "undo the reset"),
    ("1 – 4", "textbook, top, front, side view"),
    (
        "Left, Right",
        "nudge the selected angle by 1° (a focused slider: move it)",
    ),
    ("Up, Down", "select φ, θ or ψ"),
    ("S", "screenshot (PNG, the size in the panel)"),
    ("H", "this help"),
    (
        "Esc",
        "close this help, leave full screen (a focused control: let it go)",
    ),
    ("Ctrl+Q", "quit"),
];

/// The help overlay.
pub fn help_window(ctx: &egui::Context, open: &mut bool, in_page: bool) {
    let touch = touch::is_touch_screen(ctx);
    egui::Window::new(if touch {
        "Touch, keyboard and mouse"
    } else {
        "Keyboard and mouse"
    })
    .open(open)
    .collapsible(false)
    .show(ctx, |ui| {
        egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
            let gestures = touch.then_some(touch::GESTURES).into_iter().flatten();
            for (key, what) in gestures.chain(
                SHORTCUTS
                    .into_iter()
                    .filter_map(|(key, what)| shortcut_words(key, what, in_page)),
            ) {
                ui.strong(key);
                ui.label(what);
                ui.end_row();
            }
            ui.strong("Left drag");
            ui.label("orbit the view");
            ui.end_row();
            ui.strong("Wheel");
            ui.label("zoom");
            ui.end_row();
        });
    });
}
