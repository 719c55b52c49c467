//! A touch screen: whether this is one (the hints and the help then name the gestures, and
//! controls grow to a finger's size), and a slider under a finger, where a swipe up or down
//! that starts on it scrolls the panel and leaves the value and only a swipe along it moves
//! it (a phone's panel is mostly sliders: a student scrolling it would move an angle).

use egui::emath::Numeric;

/// The least height (points) of a control on a touch screen: WCAG 2.5.8 asks 24 CSS pixels,
/// and rows this tall keep 24 between the centres of neighbours.
pub const FINGER_HEIGHT: f32 = 28.0;

/// What one finger and two do, for the help on a touch screen.
pub const GESTURES: [(&str, &str); 5] = [
    ("One finger on the view", "orbit the view"),
    ("Two fingers on the view", "pinch to zoom"),
    ("A finger along a slider", "move its value"),
    ("A swipe up or down", "scroll the panel (on a slider too)"),
    (
        "▾ Hide the panel",
        "the whole screen for the view (on an upright phone)",
    ),
];

fn finger_press_id() -> egui::Id {
    egui::Id::unique("the press is a finger's")
}

/// Says whether the pointer's latest press was a finger's. A browser hands the press to
/// egui (`pointerdown`) a frame before the touch itself, so on the page egui cannot yet
/// tell a finger from the mouse on the frame that would jump the slider: the page tells it.
pub fn note_press(ctx: &egui::Context, by_finger: bool) {
    ctx.data_mut(|d| d.insert_temp(finger_press_id(), by_finger));
}

/// Whether a finger is on the screen: a touch egui knows of, or a press the page said was
/// a finger's while the pointer is still down.
fn finger_down(input: &egui::InputState, pressed_by_finger: bool) -> bool {
    input.any_touches() || pressed_by_finger && input.pointer.any_down()
}

fn touch_screen_id() -> egui::Id {
    egui::Id::unique("a touch screen")
}

/// Says that this screen is a touch screen: the page asks the browser at its start, and a
/// window learns it from its first finger (`notice_fingers`).
pub fn mark_touch_screen(ctx: &egui::Context) {
    ctx.data_mut(|d| d.insert_temp(touch_screen_id(), true));
    ctx.all_styles_mut(|style| {
        let height = &mut style.spacing.interact_size.y;
        *height = height.max(FINGER_HEIGHT);
    });
}

/// Whether this screen was found to be a touch screen.
pub fn is_touch_screen(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp(touch_screen_id())).unwrap_or(false)
}

/// Marks a touch screen when this frame's input has a finger in it.
pub fn notice_fingers(ctx: &egui::Context) {
    let finger = ctx.input(|i| {
        i.raw
            .events
            .iter()
            .any(|e| matches!(e, egui::Event::Touch { .. }))
    });
    if finger && !is_touch_screen(ctx) {
        mark_touch_screen(ctx);
    }
}

/// Which way a finger on a slider went, once it had moved far enough to say.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Swipe {
    /// Along the slider: it moves the value.
    Along,
    /// Up or down: it scrolls the panel.
    Across,
}

/// How far (points) a finger moves before its swipe is taken as along or across: egui's own
/// distance before a press becomes a drag.
const DECIDED_AFTER: f32 = 6.0;

/// Adds the slider that `make` builds on a copy of `value`, and keeps its change unless a
/// finger made it without going along the slider first. Returns the slider's response and
/// whether `value` changed.
pub fn slider<T: Numeric>(
    ui: &mut egui::Ui,
    value: &mut T,
    make: impl for<'a> FnOnce(&'a mut T) -> egui::Slider<'a>,
) -> (egui::Response, bool) {
    let mut moved = *value;
    let response = ui.add(make(&mut moved));
    // Asked on every frame, not only the slider's changed ones: a swipe across it changes
    // nothing and still scrolls.
    let allowed = takes_the_change(ui, &response);
    let kept = response.changed() && allowed;
    if kept {
        *value = moved;
    }
    (response, kept)
}

/// Whether a change the slider `response` reports may stand: always for the mouse, the keys
/// and a typed number; for a finger only once its swipe went along the slider. A swipe
/// across it scrolls the panel by the finger's move instead.
fn takes_the_change(ui: &egui::Ui, response: &egui::Response) -> bool {
    let id = response.id.with("swipe");
    let pressed_by_finger = ui.data(|d| d.get_temp(finger_press_id())).unwrap_or(false);
    let (touching, origin, at, delta) = ui.input(|i| {
        (
            finger_down(i, pressed_by_finger),
            i.pointer.press_origin(),
            i.pointer.interact_pos(),
            i.pointer.delta(),
        )
    });
    let remembered: Option<Swipe> = ui.data(|d| d.get_temp(id));
    if !touching && remembered.is_none() {
        return true;
    }
    if !response.is_pointer_button_down_on() && !response.dragged() {
        // The finger is lifted: a swipe across it ends here, its last move included.
        ui.data_mut(|d| d.remove::<Swipe>(id));
        return remembered == Some(Swipe::Along);
    }
    let swipe = remembered.or_else(|| {
        let moved = at? - origin?;
        (moved.length() >= DECIDED_AFTER).then_some(if moved.x.abs() > moved.y.abs() {
            Swipe::Along
        } else {
            Swipe::Across
        })
    });
    if let Some(swipe) = swipe {
        ui.data_mut(|d| d.insert_temp(id, swipe));
    }
    if swipe == Some(Swipe::Across) {
        ui.scroll_with_delta_animation(
            egui::vec2(0.0, delta.y),
            egui::style::ScrollAnimation::none(),
        );
    }
    swipe == Some(Swipe::Along)
}
