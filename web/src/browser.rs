//! The page around the canvas: its address and query (and the address bar kept on the view),
//! the note line above the canvas, the browser's full screen, downloads, and its clock.

use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

fn document() -> Option<web_sys::Document> {
    web_sys::window()?.document()
}

/// The canvas with this id.
pub fn canvas(id: &str) -> Result<web_sys::HtmlCanvasElement, JsValue> {
    document()
        .and_then(|d| d.get_element_by_id(id))
        .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .ok_or_else(|| JsValue::from_str(&format!("the page has no canvas with id '{id}'")))
}

/// The page's query, without its `?`.
pub fn query() -> String {
    web_sys::window()
        .and_then(|w| w.location().search().ok())
        .unwrap_or_default()
        .trim_start_matches('?')
        .to_string()
}

/// The page's address without its query or fragment.
pub fn address() -> String {
    web_sys::window()
        .and_then(|w| {
            let location = w.location();
            Some(format!(
                "{}{}",
                location.origin().ok()?,
                location.pathname().ok()?
            ))
        })
        .unwrap_or_default()
}

/// The page's whole address as the address bar shows it.
pub fn href() -> String {
    web_sys::window()
        .and_then(|w| w.location().href().ok())
        .unwrap_or_default()
}

/// Sets the canvas's drawing buffer to its size on screen in device pixels where the two
/// differ by more than rounding, and says whether it had to. eframe sizes the buffer from
/// the resize observer's `devicePixelContentBoxSize`, which Chrome's device emulation (a
/// teacher checking the phone view) reports in CSS pixels: the page then drew three times
/// too large. A real screen keeps eframe's exact size.
pub fn fit_canvas_to_device_pixels(canvas: &web_sys::HtmlCanvasElement) -> bool {
    let Some(window) = web_sys::window() else {
        return false;
    };
    let ratio = window.device_pixel_ratio();
    let on_screen = canvas.get_bounding_client_rect();
    let wanted = |css: f64| (css * ratio).round().max(1.0) as u32;
    let (width, height) = (wanted(on_screen.width()), wanted(on_screen.height()));
    let off = |has: u32, wants: u32| f64::from(has.abs_diff(wants)) > ratio + 1.0;
    let fitted = off(canvas.width(), width) || off(canvas.height(), height);
    if fitted {
        canvas.set_width(width);
        canvas.set_height(height);
    }
    fitted
}

/// Puts `url` in the address bar, without a reload: as a new history entry
/// (`history.pushState`, Back returns to the address before), or in place of the page's
/// address (`history.replaceState`).
pub fn write_address(url: &str, new_entry: bool) {
    if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
        let _ = if new_entry {
            history.push_state_with_url(&JsValue::NULL, "", Some(url))
        } else {
            history.replace_state_with_url(&JsValue::NULL, "", Some(url))
        };
    }
}

/// Calls `returned` when Back or Forward brings the page to another of its own addresses
/// (`popstate`): the page then opens what that address says.
pub fn on_back_or_forward(returned: impl Fn() + 'static) -> Result<(), JsValue> {
    listen_on_window("popstate", false, Closure::<dyn Fn()>::new(returned))
}

/// Calls `pressed(by_finger)` at each press on the page, before the program hears of it
/// (`pointerdown`, in the capture phase on the window): whether a finger made it.
pub fn on_press(pressed: impl Fn(bool) + 'static) -> Result<(), JsValue> {
    let listener =
        Closure::<dyn Fn(web_sys::PointerEvent)>::new(move |e: web_sys::PointerEvent| {
            pressed(e.pointer_type() == "touch")
        });
    listen_on_window("pointerdown", true, listener)
}

/// Adds `listener` for the window's `event` (in the capture phase where `capture`), for as
/// long as the page lives.
fn listen_on_window<F: ?Sized + wasm_bindgen::closure::WasmClosure>(
    event: &str,
    capture: bool,
    listener: Closure<F>,
) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or_else(|| JsValue::from_str("no window"))?;
    window.add_event_listener_with_callback_and_bool(
        event,
        listener.as_ref().unchecked_ref(),
        capture,
    )?;
    listener.forget();
    Ok(())
}

/// Whether the browser says its screen takes touches (`navigator.maxTouchPoints`).
pub fn touch_screen() -> bool {
    web_sys::window().is_some_and(|w| w.navigator().max_touch_points() > 0)
}

/// Milliseconds since the page began (`performance.now()`).
pub fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

/// Marks a moment of the page's start on the browser's timeline (`performance.mark`), for
/// the benchmark to read where the first frame's time goes.
pub fn mark(name: &str) {
    if let Some(performance) = web_sys::window().and_then(|w| w.performance()) {
        let _ = performance.mark(name);
    }
}

/// A seed for practice where the link gives none: the clock, as the program takes it.
pub fn clock_seed() -> u64 {
    (js_sys::Date::now() / 1000.0) as u64 % 100_000
}

/// Shows `text` in the note line above the canvas (`#note`), or clears it.
pub fn show_note(text: &str) {
    if let Some(note) = document().and_then(|d| d.get_element_by_id("note")) {
        note.set_text_content(Some(text));
        let _ = note.set_attribute("class", if text.is_empty() { "" } else { "shown" });
    }
}

/// Says in the note line that the page's link has a value it cannot use (`error` names it).
pub fn note_bad_link(error: &str) {
    show_note(&format!(
        "The link has a value the page cannot use: {error}"
    ));
}

/// After a panic the page says so in its note line (eframe's own handler logs it too).
pub fn note_panics() {
    let before = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        before(info);
        show_note(&format!(
            "The page stopped on an error; reload it to start again ({info})"
        ));
    }));
}

/// Asks the browser for full screen, or leaves it (presenter mode, F11).
pub fn set_fullscreen(on: bool) {
    let Some(document) = document() else {
        return;
    };
    if on {
        if let Some(root) = document.document_element() {
            ask_for_fullscreen(&root);
        }
    } else if document.fullscreen_element().is_some() {
        document.exit_fullscreen();
    }
}

/// Offers `bytes` as a download named `name`.
pub fn download(bytes: &[u8], name: &str, mime: &str) -> Result<(), JsValue> {
    let document = document().ok_or_else(|| JsValue::from_str("no document"))?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let anchor: web_sys::HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    web_sys::Url::revoke_object_url(&url)
}

/// `requestFullscreen()`, its refusal (no key press or click came first, as when a link
/// opens presenter mode) said in the note line rather than left as an uncaught error.
fn ask_for_fullscreen(root: &web_sys::Element) {
    let asked = js_sys::Reflect::get(root, &"requestFullscreen".into())
        .and_then(|f| f.dyn_into::<js_sys::Function>().map_err(JsValue::from))
        .and_then(|f| f.call0(root))
        .and_then(|p| p.dyn_into::<js_sys::Promise>().map_err(JsValue::from));
    let refused = Closure::<dyn FnMut(JsValue)>::new(|_| {
        show_note(
            "Presenter mode is on; for full screen press F11 (a browser lets a page go full screen only after a key press or a click in it).",
        );
    });
    if let Ok(promise) = asked {
        let _ = promise.catch(&refused);
    }
    refused.forget();
}
