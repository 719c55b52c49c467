//! eulerlab in the browser: the window's studio (the panel, the 3D view, the lesson,
//! practice) in a canvas, through eframe's web runner, with wgpu on WebGPU where the browser
//! gives an adapter and on WebGL2 otherwise. `start` is what `index.html` calls.

mod app;
mod browser;
mod graphics;
mod mirror;

use wasm_bindgen::prelude::*;

/// Starts the page on the canvas with id `canvas_id`, opening what the page's link asks for
/// (`eulerlab::link`). Fails with one sentence for the page to show where the browser can
/// draw neither WebGPU nor WebGL2, or the GPU refuses.
#[wasm_bindgen]
pub async fn start(canvas_id: String) -> Result<(), JsValue> {
    let canvas = browser::canvas(&canvas_id)?;
    let backends = graphics::backends().await;
    browser::mark("eulerlab: backend chosen");
    let opened = eulerlab::link::state_of_query(&browser::query(), browser::clock_seed());
    let (mut state, note) = match opened {
        Ok(state) => (state, None),
        Err(error) => (eulerlab::ui::PanelState::default(), Some(error)),
    };
    if let Some(error) = &note {
        browser::note_bad_link(error);
    }
    state.page = Some(eulerlab::ui::page::Page {
        address: browser::address(),
        download: None,
    });
    let runner = eframe::WebRunner::new();
    browser::note_panics();
    let (mirrored, drawn_on) = (canvas.clone(), canvas.clone());
    runner
        .start(
            canvas,
            graphics::web_options(backends),
            Box::new(move |cc| {
                mirror::start(&cc.egui_ctx, mirrored, app::wake)
                    .map_err(|e| format!("the page's accessibility tree: {e:?}"))?;
                Ok(Box::new(app::WebApp::new(cc, state, drawn_on)?))
            }),
        )
        .await
        .map_err(|e| JsValue::from_str(&graphics::start_failure(&e, backends)))?;
    browser::on_back_or_forward(app::returned)?;
    browser::on_press(app::pressed)?;
    std::mem::forget(runner);
    Ok(())
}

/// What the page shows now, as JSON, for the browser tests: the rotation's angles, Q, the
/// lesson's step, presenter mode, the view's description, how many frames were drawn and
/// when the first one was (milliseconds since the page began).
#[wasm_bindgen]
pub fn page_state() -> String {
    app::snapshot()
}

/// Asks for the figure in view as a download, as the panel's buttons do: `png`, `svg`,
/// `pdf` or `tikz` (for a course page's own link, and the browser tests). Taken at the next
/// frame; an unknown name is said in the panel's status line.
#[wasm_bindgen]
pub fn download(format: String) {
    app::ask_download(format);
}
