//! The GPU the page draws with: WebGPU where the browser gives an adapter (a browser may
//! offer `navigator.gpu` and then none, as headless Chromium does), else WebGL2, and where a
//! start on WebGL2 fails for want of it, a sentence saying that the page cannot draw here.

use eframe::egui_wgpu;
use wasm_bindgen::JsCast;
use wasm_bindgen::prelude::*;

/// Said where the browser draws neither WebGPU nor WebGL2.
pub const NO_GRAPHICS: &str = "This page draws with WebGPU or WebGL2, and this browser offers neither (or has them turned off): try a current Firefox, Chrome, Edge or Safari with hardware acceleration on, or install eulerlab itself (see the README).";

/// Whether `navigator.gpu` gives an adapter: the answer to the page's own request, made
/// while the program loaded (`window.eulerlabAdapter`), else a request made now.
async fn webgpu_adapter() -> bool {
    let Some(window) = web_sys::window() else {
        return false;
    };
    let asked = js_sys::Reflect::get(&window, &"eulerlabAdapter".into())
        .ok()
        .and_then(|p| p.dyn_into::<js_sys::Promise>().ok());
    let Some(promise) = asked.or_else(|| request_adapter(&window)) else {
        return false;
    };
    wasm_bindgen_futures::JsFuture::from(promise)
        .await
        .is_ok_and(|adapter| !adapter.is_null() && !adapter.is_undefined())
}

/// `navigator.gpu.requestAdapter()`, where the browser has it.
fn request_adapter(window: &web_sys::Window) -> Option<js_sys::Promise> {
    let gpu =
        js_sys::Reflect::get(&window.navigator(), &"gpu".into()).unwrap_or(JsValue::UNDEFINED);
    if gpu.is_undefined() || gpu.is_null() {
        return None;
    }
    let request = js_sys::Reflect::get(&gpu, &"requestAdapter".into())
        .ok()?
        .dyn_into::<js_sys::Function>()
        .ok()?;
    request.call0(&gpu).ok()?.dyn_into::<js_sys::Promise>().ok()
}

/// Whether a canvas gives a WebGL2 context: asked only once a start on WebGL2 has failed (a
/// context made only to ask took a tenth of a second of the first frame), to say why.
fn webgl2() -> bool {
    web_sys::window()
        .and_then(|w| w.document())
        .and_then(|d| d.create_element("canvas").ok())
        .and_then(|c| c.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        .is_some_and(|c| matches!(c.get_context("webgl2"), Ok(Some(_))))
}

/// The backend to draw with: WebGPU where it gives an adapter, else WebGL2 (whether the
/// browser has it is found by starting on it: `start_failure`).
pub async fn backends() -> wgpu::Backends {
    if webgpu_adapter().await {
        wgpu::Backends::BROWSER_WEBGPU
    } else {
        wgpu::Backends::GL
    }
}

/// eframe's options: the chosen backend, the device as the native program asks for it.
pub fn web_options(backends: wgpu::Backends) -> eframe::WebOptions {
    let mut create = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    create.instance_descriptor.backends = backends;
    create.device_descriptor = std::sync::Arc::new(eulerlab::render::gpu::device_descriptor);
    eframe::WebOptions {
        wgpu_options: egui_wgpu::WgpuConfiguration {
            wgpu_setup: egui_wgpu::WgpuSetup::CreateNew(create),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// One sentence for a start on `backends` that failed (eframe's error is a JavaScript
/// value): `NO_GRAPHICS` where WebGL2 was the choice and the browser has none.
pub fn start_failure(error: &JsValue, backends: wgpu::Backends) -> String {
    if backends == wgpu::Backends::GL && !webgl2() {
        return NO_GRAPHICS.to_string();
    }
    let said = error
        .as_string()
        .or_else(|| {
            error
                .dyn_ref::<js_sys::Error>()
                .map(|e| String::from(e.message()))
        })
        .unwrap_or_else(|| format!("{error:?}"));
    format!("The page could not start its drawing: {said}")
}
