//! The page's accessibility tree: eframe's web runner draws egui into a canvas and drops
//! egui's AccessKit tree, so a screen reader found nothing but the canvas. Each frame the
//! tree is mirrored into elements inside the canvas (its fallback content, which browsers
//! give to screen readers and do not draw) with ARIA roles, names, values and states; the
//! canvas names the focused one (`aria-activedescendant`), what egui says aloud goes to a
//! polite live region beside the canvas, and a screen reader's click on an element goes
//! back to egui as AccessKit's click on that node.

use egui::accesskit::{self, Live, Node, NodeId, Role, Toggled, TreeUpdate};
use std::cell::RefCell;
use std::collections::HashMap;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

/// The plugin that hands egui's tree to the mirror after each pass, and the screen reader's
/// clicks to egui before the next.
pub struct Mirror;

thread_local! {
    static ELEMENTS: RefCell<Option<Elements>> = const { RefCell::new(None) };
    /// Clicks a screen reader made, for the next frame's input.
    static CLICKED: RefCell<Vec<NodeId>> = const { RefCell::new(Vec::new()) };
}

/// Starts mirroring the tree of `ctx` into `canvas`; `wake` asks for a frame after a click.
pub fn start(
    ctx: &egui::Context,
    canvas: web_sys::HtmlCanvasElement,
    wake: fn(),
) -> Result<(), JsValue> {
    let document = canvas
        .owner_document()
        .ok_or_else(|| JsValue::from_str("the canvas has no document"))?;
    let heard = document.create_element("div")?;
    heard.set_id("heard");
    heard.set_attribute("aria-live", "polite")?;
    heard.set_attribute("class", "screen-reader-only")?;
    canvas
        .parent_node()
        .ok_or_else(|| JsValue::from_str("the canvas is not on the page"))?
        .append_child(&heard)?;
    canvas.set_attribute("role", "application")?;
    ELEMENTS.with(|e| {
        *e.borrow_mut() = Some(Elements {
            document,
            canvas,
            heard,
            by_node: HashMap::new(),
            said: HashMap::new(),
            wake,
        })
    });
    ctx.enable_accesskit();
    ctx.add_plugin(Mirror);
    Ok(())
}

impl egui::Plugin for Mirror {
    fn debug_name(&self) -> &'static str {
        "the page's accessibility mirror"
    }

    fn input_hook(&mut self, _ctx: &egui::Context, input: &mut egui::RawInput) {
        for node in CLICKED.with(|c| std::mem::take(&mut *c.borrow_mut())) {
            for action in [accesskit::Action::Focus, accesskit::Action::Click] {
                input.events.push(egui::Event::AccessKitActionRequest(
                    accesskit::ActionRequest {
                        action,
                        target_tree: accesskit::TreeId::ROOT,
                        target_node: node,
                        data: None,
                    },
                ));
            }
        }
    }

    fn output_hook(&mut self, _ctx: &egui::Context, output: &mut egui::FullOutput) {
        if let Some(update) = &output.platform_output.accesskit_update {
            ELEMENTS.with(|e| {
                if let Some(elements) = e.borrow_mut().as_mut() {
                    elements.mirror(update);
                }
            });
        }
    }
}

/// The mirror's elements, one for each node of the last tree.
struct Elements {
    document: web_sys::Document,
    canvas: web_sys::HtmlCanvasElement,
    /// The live region beside the canvas where what egui says aloud is put.
    heard: web_sys::Element,
    /// Each node's element, and the attributes it was last given.
    by_node: HashMap<NodeId, (web_sys::Element, Vec<(&'static str, String)>)>,
    /// What each live node last said.
    said: HashMap<NodeId, String>,
    wake: fn(),
}

impl Elements {
    /// Brings the elements in step with `update` (egui sends the whole tree each frame).
    fn mirror(&mut self, update: &TreeUpdate) {
        let nodes: HashMap<NodeId, &Node> = update.nodes.iter().map(|(id, n)| (*id, n)).collect();
        self.by_node.retain(|id, (element, _)| {
            let kept = nodes.contains_key(id);
            if !kept {
                element.remove();
            }
            kept
        });
        for (&id, node) in &nodes {
            let wake = self.wake;
            let (element, given) = self.by_node.entry(id).or_insert_with(|| {
                let element = self
                    .document
                    .create_element("div")
                    .expect("a div can be made");
                element.set_id(&element_id(id));
                let clicked = Closure::<dyn Fn()>::new(move || {
                    CLICKED.with(|c| c.borrow_mut().push(id));
                    wake();
                });
                let _ = element
                    .add_event_listener_with_callback("click", clicked.as_ref().unchecked_ref());
                // As long as the element: it goes with the page.
                clicked.forget();
                (element, Vec::new())
            });
            let wanted = attributes(node);
            if *given != wanted {
                for (name, _) in given.iter() {
                    let _ = element.remove_attribute(name);
                }
                for (name, value) in &wanted {
                    if *name == "text" {
                        element.set_text_content(Some(value));
                    } else {
                        let _ = element.set_attribute(name, value);
                    }
                }
                if !wanted.iter().any(|(n, _)| *n == "text") {
                    element.set_text_content(None);
                }
                *given = wanted;
            }
            if node.live().is_some_and(|l| l != Live::Off)
                && let Some(text) = node.label()
                && self.said.get(&id).map(String::as_str) != Some(text)
            {
                self.said.insert(id, text.to_string());
                self.heard.set_text_content(Some(text));
            }
        }
        // The tree's shape: each element under its parent's, in the node's order.
        let root = update.tree.as_ref().map(|t| t.root);
        for (&id, node) in &nodes {
            let Some((parent, _)) = self.by_node.get(&id) else {
                continue;
            };
            for (place, child) in node.children().iter().enumerate() {
                if let Some((element, _)) = self.by_node.get(child) {
                    let there = parent.children().item(place as u32);
                    if there.as_ref() != Some(element) {
                        let _ = parent.insert_before(element, there.as_ref().map(|e| e.as_ref()));
                    }
                }
            }
        }
        if let Some((root, _)) = root.and_then(|r| self.by_node.get(&r)) {
            let canvas: &web_sys::Element = self.canvas.as_ref();
            if root.parent_element().as_ref() != Some(canvas) {
                let _ = canvas.append_child(root);
            }
        }
        match update.focus {
            focus if Some(focus) != root && self.by_node.contains_key(&focus) => {
                let _ = self
                    .canvas
                    .set_attribute("aria-activedescendant", &element_id(focus));
            }
            _ => {
                let _ = self.canvas.remove_attribute("aria-activedescendant");
            }
        }
    }
}

fn element_id(node: NodeId) -> String {
    format!("node-{}", node.0)
}

/// The ARIA role of an AccessKit role, where ARIA has one (else a plain element).
fn aria_role(role: Role) -> Option<&'static str> {
    Some(match role {
        // A section's header, which opens and closes it, is a button that says so.
        Role::Button | Role::DefaultButton | Role::DisclosureTriangle => "button",
        Role::Splitter => "separator",
        Role::CheckBox => "checkbox",
        Role::RadioButton => "radio",
        Role::Switch => "switch",
        Role::Slider => "slider",
        Role::SpinButton => "spinbutton",
        Role::TextInput | Role::MultilineTextInput | Role::SearchInput => "textbox",
        Role::ComboBox | Role::EditableComboBox => "combobox",
        Role::Heading => "heading",
        Role::Window | Role::Dialog => "dialog",
        Role::Group => "group",
        Role::Canvas | Role::Image => "img",
        Role::Status => "status",
        Role::Link => "link",
        Role::List => "list",
        Role::ListItem => "listitem",
        Role::ListBox => "listbox",
        Role::ListBoxOption => "option",
        Role::Menu => "menu",
        Role::MenuItem => "menuitem",
        Role::ProgressIndicator => "progressbar",
        Role::ScrollBar => "scrollbar",
        Role::Tab => "tab",
        Role::TabList => "tablist",
        Role::TabPanel => "tabpanel",
        Role::Table | Role::Grid => "table",
        Role::Row => "row",
        Role::Cell | Role::GridCell => "cell",
        Role::ColumnHeader => "columnheader",
        Role::RowHeader => "rowheader",
        Role::Math => "math",
        Role::Tooltip => "tooltip",
        Role::Paragraph => "paragraph",
        _ => return None,
    })
}

/// What a node's element says: its role, its name, value and states as ARIA attributes,
/// and a text's words as its content ("text").
fn attributes(node: &Node) -> Vec<(&'static str, String)> {
    let mut said = Vec::new();
    let role = aria_role(node.role());
    if let Some(role) = role {
        said.push(("role", role.to_string()));
    }
    let labelled_by: Vec<String> = node.labelled_by().iter().map(|&n| element_id(n)).collect();
    if !labelled_by.is_empty() {
        said.push(("aria-labelledby", labelled_by.join(" ")));
    }
    let leaf = node.children().is_empty();
    if let Some(label) = node.label() {
        match role {
            // A text's words are its content, as a paragraph's are (where it holds no other
            // element: the content would take their place).
            None | Some("paragraph" | "heading" | "cell" | "columnheader" | "rowheader")
                if leaf =>
            {
                said.push(("text", label.to_string()))
            }
            _ => said.push(("aria-label", label.to_string())),
        }
    }
    if let Some(value) = node.value() {
        match role {
            // A text's words (AccessKit keeps a label's text as its value), and a field's;
            // where the node holds text runs, they say it.
            None | Some("textbox" | "combobox") if leaf => said.push(("text", value.to_string())),
            None => {}
            _ => said.push(("aria-valuetext", value.to_string())),
        }
    }
    for (name, number) in [
        ("aria-valuenow", node.numeric_value()),
        ("aria-valuemin", node.min_numeric_value()),
        ("aria-valuemax", node.max_numeric_value()),
    ] {
        if let Some(number) = number {
            said.push((name, number.to_string()));
        }
    }
    if let Some(description) = node.description() {
        said.push(("aria-description", description.to_string()));
    }
    if let Some(level) = node.level() {
        said.push(("aria-level", level.to_string()));
    }
    if let Some(toggled) = node.toggled() {
        let state = match toggled {
            Toggled::True => "true",
            Toggled::False => "false",
            Toggled::Mixed => "mixed",
        };
        let name = if role == Some("button") {
            "aria-pressed"
        } else {
            "aria-checked"
        };
        said.push((name, state.to_string()));
    }
    if let Some(expanded) = node.is_expanded() {
        said.push(("aria-expanded", expanded.to_string()));
    }
    if node.is_selected() == Some(true) {
        said.push(("aria-selected", "true".into()));
    }
    if node.is_disabled() {
        said.push(("aria-disabled", "true".into()));
    }
    if node.invalid().is_some() {
        said.push(("aria-invalid", "true".into()));
    }
    if node.is_hidden() {
        said.push(("aria-hidden", "true".into()));
    }
    said
}
