//! Input on the 3D view and the keyboard shortcuts, as changes to the panel's state: orbit
//! with the left button or one finger, zoom with the wheel or a two-finger pinch, and the
//! keys of the help overlay.

use crate::ui::PanelState;

/// The 3D view's name as a control.
pub const VIEW_CONTROLS: &str = "3D view: drag or Shift+arrows to orbit, wheel or pinch to zoom";

/// Degrees of orbit per point of drag.
const ORBIT_DEG_PER_POINT: f64 = 0.4;

/// Degrees the camera turns for each Shift+arrow press.
pub const ORBIT_KEY_DEG: f64 = 5.0;

/// Shift+Left / Right turns the camera about z, Shift+Up / Down raises and lowers it, by
/// `ORBIT_KEY_DEG` a press: the view orbited without a mouse.
fn orbit_keys(state: &mut PanelState, ctx: &egui::Context) {
    use egui::Key;
    let presses = |key| presses(ctx, key, true) as f32;
    let points_per_press = (ORBIT_KEY_DEG / ORBIT_DEG_PER_POINT) as f32;
    let across = presses(Key::ArrowLeft) - presses(Key::ArrowRight);
    let up = presses(Key::ArrowUp) - presses(Key::ArrowDown);
    if across != 0.0 || up != 0.0 {
        orbit(state, egui::vec2(across, up) * points_per_press);
    }
}

/// This frame's presses of `key` with Shift held (`shift`) or not, as each press's own
/// modifiers say: a quick Shift+arrow can be over, Shift let go, before the frame that
/// sees it (a browser hands the page the key and the release in one frame).
fn presses(ctx: &egui::Context, key: egui::Key, shift: bool) -> usize {
    ctx.input(|i| {
        i.events
            .iter()
            .filter(|e| {
                matches!(e, egui::Event::Key { key: k, pressed: true, modifiers, .. }
                    if *k == key && modifiers.shift == shift)
            })
            .count()
    })
}

/// Orbits the camera by a drag of `delta` points. The elevation stops at the poles, so the
/// camera never flips over them.
pub fn orbit(state: &mut PanelState, delta: egui::Vec2) {
    let camera = &mut state.params.camera;
    camera.azimuth_deg = (camera.azimuth_deg - delta.x as f64 * ORBIT_DEG_PER_POINT + 180.0)
        .rem_euclid(360.0)
        - 180.0;
    camera.elevation_deg =
        (camera.elevation_deg + delta.y as f64 * ORBIT_DEG_PER_POINT).clamp(-90.0, 90.0);
}

/// Zooms by a wheel scroll of `scroll` points (positive: closer).
pub fn zoom(state: &mut PanelState, scroll: f32) {
    let camera = &mut state.params.camera;
    camera.distance = (camera.distance * (-(scroll as f64) * 0.002).exp()).clamp(3.0, 20.0);
}

/// Zooms by a pinch: `factor` above 1 when the fingers spread (closer).
pub fn pinch_zoom(state: &mut PanelState, factor: f32) {
    let camera = &mut state.params.camera;
    camera.distance = (camera.distance / factor as f64).clamp(3.0, 20.0);
}

/// The 3D view's area `rect`: a drag with the left button or one finger orbits (egui-winit
/// turns the first finger on a touch screen into the pointer), the wheel zooms, and two
/// fingers pinch to zoom (a whiteboard) without orbiting as the first of them moves. It
/// senses drags and not clicks: egui turns a finger held still on a clickable widget into a
/// press-and-hold (a context menu) and drops its drag, so a student who rests a finger before
/// moving it would never orbit.
pub fn view_area_input(state: &mut PanelState, ui: &mut egui::Ui, rect: egui::Rect) {
    let response = ui.allocate_rect(rect, egui::Sense::drag());
    ui.ctx().data_mut(|d| d.insert_temp(view_area_id(), rect));
    // Its Tab stop is named for what it does, and shows that it has the focus (WCAG 2.4.7,
    // 4.1.2): Shift+arrows orbit from the keyboard.
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, VIEW_CONTROLS));
    if response.has_focus() {
        let stroke = egui::Stroke::new(3.0, ui.visuals().selection.stroke.color);
        ui.painter()
            .rect_stroke(rect.shrink(3.0), 0.0, stroke, egui::StrokeKind::Inside);
    }
    let pinch = ui
        .input(|i| i.multi_touch())
        .filter(|t| rect.contains(t.center_pos))
        .map(|t| t.zoom_delta);
    if response.dragged_by(egui::PointerButton::Primary) && pinch.is_none() {
        orbit(state, response.drag_delta());
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll != 0.0 {
            zoom(state, scroll);
        }
    }
    if let Some(factor) = pinch.filter(|&f| f != 1.0) {
        pinch_zoom(state, factor);
    }
}

fn view_area_id() -> egui::Id {
    egui::Id::unique("3D view area")
}

/// Where the 3D view was last laid out, in points: the web page tells its browser tests,
/// which touch it as a student would.
pub fn view_area(ctx: &egui::Context) -> Option<egui::Rect> {
    ctx.data(|d| d.get_temp(view_area_id()))
}

/// What a frame's keys asked of the window itself.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct KeyActions {
    pub quit: bool,
}

/// Ctrl+= / Ctrl+− / Ctrl+0 change the interface scale, as in a browser (egui's own keyboard
/// zoom is off, so the scale is the presenter's, kept for the session).
fn scale_keys(state: &mut PanelState, ctx: &egui::Context) {
    use egui::{Key, Modifiers};
    let consume = |key| ctx.input_mut(|i| i.consume_key(Modifiers::COMMAND, key));
    if consume(Key::Equals) || consume(Key::Plus) {
        state.presenter.zoom_in();
    }
    if consume(Key::Minus) {
        state.presenter.zoom_out();
    }
    if consume(Key::Num0) {
        state.presenter.zoom_reset();
    }
}

/// The shortcuts that are one character key with no modifier, which a speech-input user or
/// a stray key can set off: only while `PanelState::single_keys` is on (WCAG 2.1.4).
fn single_key_shortcuts(state: &mut PanelState, ctx: &egui::Context, focused: bool) {
    use egui::Key;
    let pressed = |key| ctx.input(|i| i.modifiers.is_none() && i.key_pressed(key));
    if pressed(Key::P) {
        state.presenter.toggle(&mut state.params);
    }
    if !focused && pressed(Key::Space) {
        state.animation.toggle();
    }
    // The story stepped by hand, for reduced motion or a close look.
    if pressed(Key::Period) {
        state.animation.step(crate::ui::animation::STEP);
    }
    if pressed(Key::Comma) {
        state.animation.step(-crate::ui::animation::STEP);
    }
    if pressed(Key::R) {
        state.reset();
    }
    if pressed(Key::H) {
        state.show_help = !state.show_help;
    }
    if pressed(Key::S) {
        state.screenshot_requested = true;
    }
    for (i, key) in [Key::Num1, Key::Num2, Key::Num3, Key::Num4]
        .into_iter()
        .enumerate()
    {
        if pressed(key) {
            state.preset_view(i);
        }
    }
}

/// Applies the keyboard shortcuts (none but F11 and the scale keys while a text field has
/// the keyboard).
pub fn shortcuts(state: &mut PanelState, ctx: &egui::Context) -> KeyActions {
    use egui::Key;
    scale_keys(state, ctx);
    let quit = ctx.input_mut(|i| i.consume_key(egui::Modifiers::COMMAND, Key::Q));
    let pressed = |key| ctx.input(|i| i.key_pressed(key));
    if pressed(Key::F11) {
        state.presenter.fullscreen = !state.presenter.fullscreen;
    }
    // Only a text field keeps the keys to itself. Tab and Shift+Tab move the focus through
    // the panel's controls (egui's own); a control with the focus keeps the keys that
    // operate it (Space and Enter press it, the arrows move a slider) and Esc lets it go.
    if ctx.text_edit_focused() {
        return KeyActions { quit };
    }
    let focused = ctx.memory(|m| m.focused());
    let actions = KeyActions { quit };
    if ctx.input_mut(|i| i.consume_key(egui::Modifiers::COMMAND, Key::Z)) {
        state.undo_reset();
    }
    if pressed(Key::F9) {
        state.presenter.panel_hidden = !state.presenter.panel_hidden;
    }
    // Esc backs out of things, one at a time (egui itself lets a focused control go on
    // Esc); it never closes the window, which would throw away the student's work. The
    // window manager and Ctrl+Q close it.
    if pressed(Key::Escape) {
        if state.show_help {
            state.show_help = false;
        } else if state.presenter.fullscreen {
            state.presenter.fullscreen = false;
        }
    }
    orbit_keys(state, ctx);
    if state.single_keys {
        single_key_shortcuts(state, ctx, focused.is_some());
    }
    // The arrows belong to a focused control (a slider), and with Shift to the camera.
    let arrows = focused.is_none();
    let plain = |key| presses(ctx, key, false) > 0;
    if let Some(step) = state.step_index() {
        // A presentation clicker sends PageDown / PageUp.
        let last = state.lesson.as_ref().map_or(0, |l| l.lesson.len() - 1);
        let target = if pressed(Key::PageDown) || (arrows && plain(Key::ArrowRight)) {
            Some((step + 1).min(last))
        } else if pressed(Key::PageUp) || (arrows && plain(Key::ArrowLeft)) {
            Some(step.saturating_sub(1))
        } else if pressed(Key::Home) {
            Some(0)
        } else if pressed(Key::End) {
            Some(last)
        } else {
            None
        };
        if let Some(target) = target.filter(|t| *t != step) {
            state.go_to_step(target);
        }
        return actions;
    }
    // In read the matrix and predict Q the rotation drawn is the exercise's own: a stray
    // arrow would move it away from the numbers printed beside it.
    let given = state.practice.as_ref().is_some_and(|p| !p.sliders_answer());
    if !arrows || given {
        return actions;
    }
    // Every press counts, however close together (two in one frame are two degrees).
    let count = |key| presses(ctx, key, false) as f64;
    let nudge = count(Key::ArrowRight) - count(Key::ArrowLeft);
    if nudge != 0.0 {
        state
            .editor
            .nudge(nudge * 1f64.to_radians(), &mut state.params);
    }
    if plain(Key::ArrowUp) {
        state.editor.selected = (state.editor.selected + 2) % 3;
    }
    if plain(Key::ArrowDown) {
        state.editor.selected = (state.editor.selected + 1) % 3;
    }
    actions
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orbit_stops_at_the_poles() {
        let mut state = PanelState::default();
        orbit(&mut state, egui::vec2(0.0, 10_000.0));
        assert_eq!(state.params.camera.elevation_deg, 90.0);
        orbit(&mut state, egui::vec2(0.0, -100_000.0));
        assert_eq!(state.params.camera.elevation_deg, -90.0);
        orbit(&mut state, egui::vec2(450.0, 0.0));
        assert!((-180.0..180.0).contains(&state.params.camera.azimuth_deg));
    }

    #[test]
    fn zoom_stays_in_range() {
        let mut state = PanelState::default();
        zoom(&mut state, 1e6);
        assert_eq!(state.params.camera.distance, 3.0);
        zoom(&mut state, -1e6);
        assert_eq!(state.params.camera.distance, 20.0);
    }
}
