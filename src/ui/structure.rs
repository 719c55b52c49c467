//! The panel's structure as a screen reader reads it (WCAG 1.3.1): headings with their level,
//! a matrix as a table whose columns are headed by the frame's axes, a formula as one text.

use egui::accesskit::Role;
use egui::{Response, RichText, UiBuilder};

/// A heading of `level` (1 the panel's mode, 2 a step or an exercise), shown as egui's heading.
pub fn heading(ui: &mut egui::Ui, text: impl Into<String>, level: usize) -> Response {
    let text = text.into();
    let response = ui.heading(&text);
    ui.ctx().accesskit_node_builder(response.id, |node| {
        node.set_role(Role::Heading);
        node.set_level(level);
        // A label's text is its value; a heading's is its name.
        node.clear_value();
        node.set_label(text);
    });
    response
}

/// A table named `name`: `add_rows` adds its rows with [`row`].
pub fn table(ui: &mut egui::Ui, name: &str, add_rows: impl FnOnce(&mut egui::Ui)) {
    let builder = UiBuilder::new()
        .accessibility_role(Role::Table)
        .accessibility_label(name);
    let scope = ui.scope_builder(builder, |ui| {
        ui.spacing_mut().item_spacing.y = 2.0;
        add_rows(ui);
    });
    give_bounds(ui, &scope.response);
}

/// Bounds for the node of a `Ui` made for its structure: egui gives them only to widgets
/// and to what takes the focus, and a screen reader's review cursor needs them.
fn give_bounds(ui: &egui::Ui, response: &Response) {
    ui.ctx()
        .accesskit_node_builder(response.id, |node| node.set_bounds(bounds(response.rect)));
}

/// A rectangle of the panel (in points) as AccessKit's bounds.
pub fn bounds(rect: egui::Rect) -> egui::accesskit::Rect {
    egui::accesskit::Rect {
        x0: rect.min.x.into(),
        y0: rect.min.y.into(),
        x1: rect.max.x.into(),
        y1: rect.max.y.into(),
    }
}

/// One row of a [`table`], its cells (`role` each: `Cell` or `ColumnHeader`) side by side.
pub fn row(ui: &mut egui::Ui, role: Role, cells: impl IntoIterator<Item = RichText>) {
    let builder = UiBuilder::new()
        .layout(egui::Layout::left_to_right(egui::Align::Min))
        .accessibility_role(Role::Row);
    let scope = ui.scope_builder(builder, |ui| {
        ui.spacing_mut().item_spacing.x = 10.0;
        for cell in cells {
            let response = ui.label(cell);
            ui.ctx().accesskit_node_builder(response.id, |node| {
                let text = node.value().map(str::to_string);
                node.set_role(role);
                node.clear_value();
                if let Some(text) = text {
                    node.set_label(text.trim().to_string());
                }
            });
        }
    });
    give_bounds(ui, &scope.response);
}

/// A formula laid out in `add_parts` (painted, with no nodes of its own), read as one text:
/// the parts joined with spaces, as the lesson file writes them.
pub fn formula(ui: &mut egui::Ui, text: &str, add_parts: impl FnOnce(&mut egui::Ui)) {
    let builder = UiBuilder::new()
        .layout(egui::Layout::left_to_right(egui::Align::Min).with_main_wrap(true))
        .accessibility_role(Role::Label);
    let scope = ui.scope_builder(builder, |ui| {
        ui.ctx()
            .accesskit_node_builder(ui.unique_id(), |node| node.set_value(text));
        add_parts(ui);
    });
    give_bounds(ui, &scope.response);
}

/// A collapsing section, shown as egui shows it, that also says whether it is open where
/// AT-SPI reads it: AccessKit's Linux adapter maps a disclosure triangle to a toggle button
/// and drops its expanded state, so the state is given as the button's pressed state too.
pub fn section<R>(
    ui: &mut egui::Ui,
    header: egui::CollapsingHeader,
    add_body: impl FnOnce(&mut egui::Ui) -> R,
) -> egui::CollapsingResponse<R> {
    let shown = header.show(ui, add_body);
    let open = !shown.fully_closed();
    ui.ctx()
        .accesskit_node_builder(shown.header_response.id, |node| {
            node.set_toggled(if open {
                egui::accesskit::Toggled::True
            } else {
                egui::accesskit::Toggled::False
            });
        });
    shown
}

/// Says a combo box's choice where AT-SPI reads it: AccessKit's Linux adapter drops a combo
/// box's value, so the choice is its description too.
pub fn say_choice(ui: &egui::Ui, combo: &Response, choice: &str) {
    ui.ctx()
        .accesskit_node_builder(combo.id, |node| node.set_description(choice));
}

/// A control's explanation, which egui shows only to a hovering pointer: shown also while
/// the control has the keyboard's focus, and given to a screen reader as its description
/// where it has none (a combo box's is its choice).
pub fn explained(ui: &egui::Ui, response: Response, text: &str) -> Response {
    if response.has_focus() {
        response.show_tooltip_text(text);
    }
    ui.ctx().accesskit_node_builder(response.id, |node| {
        if node.description().is_none() {
            node.set_description(text);
        }
    });
    response.on_hover_text(text)
}

/// Where the button `off` is drawn disabled though it had the focus (`focused`, read before
/// it was drawn: egui drops the focus as it draws a disabled widget) — the lesson's Next at
/// its last step, Hint once the last hint is shown — the focus goes to `instead` beside it:
/// egui lets it fall to the window, and the next Tab would start again from the top.
pub fn keep_focus_near(
    focused: Option<egui::Id>,
    off: &Response,
    enabled: bool,
    instead: &Response,
) {
    if !enabled && focused == Some(off.id) {
        instead.request_focus();
    }
}
