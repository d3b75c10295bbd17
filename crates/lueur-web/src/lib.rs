//! lueur in a browser: the TP viewer as a web page, drawn with WebGL2 by
//! the same engine, scene, shaders and panel as the native viewer. The
//! page's address carries the command line's options (`?keys=m+m+p`,
//! [`query`]); the files come from the page's server or from files the
//! user picks; what WebGL2 lacks is done otherwise and said so (the
//! terrain from a CPU grid, the wireframe from lines), or refused with a
//! message.
//!
//! Everything but [`query`] builds for `wasm32` only: `fetch` (files from
//! the server), `load` (the app, built again until it has every file it
//! names), `page` (what the page shows and tells: `window.lueur`, errors,
//! downloads, the file picker) and `viewer` (winit's web event loop
//! driving the app). `web/build.sh` builds the page into a folder of
//! static files; `tests/browser` tests it in headless Chromium.

pub mod query;

#[cfg(target_arch = "wasm32")]
mod fetch;
#[cfg(target_arch = "wasm32")]
mod load;
#[cfg(target_arch = "wasm32")]
mod page;
#[cfg(target_arch = "wasm32")]
mod viewer;

/// The page's entry point, run when the module loads: reads the address,
/// then hands the canvas to winit's event loop.
#[cfg(target_arch = "wasm32")]
#[wasm_bindgen::prelude::wasm_bindgen(start)]
pub fn start() {
    use winit::platform::web::EventLoopExtWebSys;
    page::install_reporting();
    page::set_status("loading");
    let viewer = page::query_pairs()
        .and_then(query::parse_query)
        .and_then(viewer::Viewer::new);
    let event_loop = winit::event_loop::EventLoop::new().map_err(|e| e.to_string());
    match (viewer, event_loop) {
        (Ok(viewer), Ok(event_loop)) => event_loop.spawn_app(viewer),
        (Err(e), _) | (_, Err(e)) => page::fail(&e),
    }
}
