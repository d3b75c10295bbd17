//! The page around the canvas: what it tells the world (`window.lueur`,
//! read by people and by the browser tests), where errors are shown, the
//! file picker, downloads, and the browser console as the log.
//!
//! `window.lueur` holds `status` (`"loading"`, `"ready"` once the key
//! script has run and frames are drawn, or `"error"`), `error` (why the
//! page could not start), `messages` (what the panel lists: missing files,
//! shader errors), `picture` (the 3-D view of the first frame after the
//! key script, as a PNG data URL) and `state` (the state report of
//! `--print-state` at that frame, as JSON). Each text among them is also
//! an attribute of `<body>` (`data-lueur-status`, `data-lueur-picture`,
//! …), so that a browser that only prints the page's DOM (headless
//! Chromium's `--dump-dom`) tells it too.

use std::cell::RefCell;
use std::rc::Rc;

use js_sys::{Array, Object, Reflect, Uint8Array};
use wasm_bindgen::prelude::*;
use wasm_bindgen_futures::JsFuture;
use web_sys::{Blob, BlobPropertyBag, HtmlAnchorElement, HtmlElement, HtmlInputElement, Url};

use crate::fetch::js_message;

fn window() -> Option<web_sys::Window> {
    web_sys::window()
}

/// `window.lueur`, made on first use.
fn api() -> Option<Object> {
    let w = window()?;
    let key = JsValue::from_str("lueur");
    match Reflect::get(&w, &key).ok().filter(|v| v.is_object()) {
        Some(v) => v.dyn_into().ok(),
        None => {
            let o = Object::new();
            Reflect::set(&w, &key, &o).ok()?;
            Some(o)
        }
    }
}

/// Sets `window.lueur[name]`, and `data-lueur-NAME` on `<body>` when
/// the value is text.
pub fn publish(name: &str, value: &JsValue) {
    if let Some(o) = api() {
        let _ = Reflect::set(&o, &JsValue::from_str(name), value);
    }
    let body = window().and_then(|w| w.document()).and_then(|d| d.body());
    if let (Some(body), Some(text)) = (body, value.as_string()) {
        let _ = body.set_attribute(&format!("data-lueur-{name}"), &text);
    }
}

/// Sets `window.lueur.status`.
pub fn set_status(status: &str) {
    publish("status", &JsValue::from_str(status));
}

/// Sets `window.lueur.messages` (and `data-lueur-messages`, one a line).
pub fn publish_messages(messages: &[String]) {
    let a: Array = messages.iter().map(|m| JsValue::from_str(m)).collect();
    publish("messages", &a);
    if let Some(body) = window().and_then(|w| w.document()).and_then(|d| d.body()) {
        let _ = body.set_attribute("data-lueur-messages", &messages.join("\n"));
    }
}

/// Shows `text` in the page's error box (or hides the box for `None`).
pub fn show_error(text: Option<&str>) {
    let Some(el) = window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("error"))
        .and_then(|e| e.dyn_into::<HtmlElement>().ok())
    else {
        return;
    };
    el.set_text_content(text);
    el.set_hidden(text.is_none());
}

/// The page cannot go on: says why in the page, in `window.lueur` and
/// in the console.
pub fn fail(message: &str) {
    web_sys::console::error_1(&JsValue::from_str(message));
    show_error(Some(message));
    publish("error", &JsValue::from_str(message));
    set_status("error");
}

/// The page's canvas, `<canvas id="lueur">`.
pub fn canvas() -> Result<web_sys::HtmlCanvasElement, String> {
    window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("lueur"))
        .ok_or("the page has no <canvas id=\"lueur\">")?
        .dyn_into()
        .map_err(|_| "#lueur is not a canvas".to_string())
}

/// The decoded pairs of the page's query string.
pub fn query_pairs() -> Result<Vec<(String, String)>, String> {
    let search = window()
        .ok_or("no window")?
        .location()
        .search()
        .map_err(|e| js_message(&e))?;
    let params = web_sys::UrlSearchParams::new_with_str(&search).map_err(|e| js_message(&e))?;
    let mut pairs = Vec::new();
    let entries = js_sys::try_iter(&params)
        .map_err(|e| js_message(&e))?
        .ok_or("the query string cannot be read")?;
    for entry in entries {
        let entry: Array = entry.map_err(|e| js_message(&e))?.into();
        let name = entry.get(0).as_string().unwrap_or_default();
        let value = entry.get(1).as_string().unwrap_or_default();
        pairs.push((name, value));
    }
    Ok(pairs)
}

/// `bytes` as a base64 data URL of type `mime`.
pub fn data_url(mime: &str, bytes: &[u8]) -> Result<String, String> {
    let binary: String = bytes.iter().map(|&b| char::from(b)).collect();
    let encoded = window()
        .ok_or("no window")?
        .btoa(&binary)
        .map_err(|e| js_message(&e))?;
    Ok(format!("data:{mime};base64,{encoded}"))
}

/// Offers `bytes` to the user as a download named `name`.
pub fn download(name: &str, mime: &str, bytes: &[u8]) -> Result<(), String> {
    let document = window().and_then(|w| w.document()).ok_or("no document")?;
    let parts = Array::of1(&Uint8Array::from(bytes));
    let options = BlobPropertyBag::new();
    options.set_type(mime);
    let blob = Blob::new_with_u8_array_sequence_and_options(&parts, &options)
        .map_err(|e| js_message(&e))?;
    let url = Url::create_object_url_with_blob(&blob).map_err(|e| js_message(&e))?;
    let a: HtmlAnchorElement = document
        .create_element("a")
        .map_err(|e| js_message(&e))?
        .dyn_into()
        .map_err(|_| "not an anchor".to_string())?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    Url::revoke_object_url(&url).map_err(|e| js_message(&e))
}

/// `lueur-YYYYMMDD-HHMMSS.png` at the current UTC time, as the native
/// viewer names its screenshots.
pub fn screenshot_name() -> String {
    let d = js_sys::Date::new_0();
    format!(
        "lueur-{:04}{:02}{:02}-{:02}{:02}{:02}.png",
        d.get_utc_full_year(),
        d.get_utc_month() + 1,
        d.get_utc_date(),
        d.get_utc_hours(),
        d.get_utc_minutes(),
        d.get_utc_seconds()
    )
}

/// Files the user picked: their names (with their folders when a folder
/// was picked) and bytes.
pub type Picked = Vec<(String, Vec<u8>)>;

/// Calls `on_pick` with the files each time the user picks some with the
/// page's `<input type="file" id="pick">`, if it has one.
pub fn on_pick(on_pick: impl Fn(Picked) + 'static) {
    let Some(input) = window()
        .and_then(|w| w.document())
        .and_then(|d| d.get_element_by_id("pick"))
        .and_then(|e| e.dyn_into::<HtmlInputElement>().ok())
    else {
        return;
    };
    let on_pick = Rc::new(on_pick);
    let target = input.clone();
    let closure = Closure::<dyn FnMut()>::new(move || {
        let Some(list) = target.files() else { return };
        let files: Vec<web_sys::File> = (0..list.length()).filter_map(|i| list.get(i)).collect();
        // Picking the same files again must fire the event again.
        target.set_value("");
        let on_pick = Rc::clone(&on_pick);
        wasm_bindgen_futures::spawn_local(async move {
            let mut picked = Vec::new();
            for f in files {
                let relative = Reflect::get(&f, &JsValue::from_str("webkitRelativePath"))
                    .ok()
                    .and_then(|v| v.as_string())
                    .filter(|p| !p.is_empty());
                let name = relative.unwrap_or_else(|| f.name());
                match JsFuture::from(f.array_buffer()).await {
                    Ok(buffer) => picked.push((name, Uint8Array::new(&buffer).to_vec())),
                    Err(e) => fail(&format!("{name}: {}", js_message(&e))),
                }
            }
            on_pick(picked);
        });
    });
    input.set_onchange(Some(closure.as_ref().unchecked_ref()));
    // The page keeps its input for as long as it lives.
    closure.forget();
}

/// Messages of the log, to the browser's console.
struct ConsoleLog;

impl log::Log for ConsoleLog {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Info
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let text = JsValue::from_str(&format!("{}: {}", record.target(), record.args()));
        match record.level() {
            log::Level::Error => web_sys::console::error_1(&text),
            log::Level::Warn => web_sys::console::warn_1(&text),
            _ => web_sys::console::log_1(&text),
        }
    }

    fn flush(&self) {}
}

static CONSOLE: ConsoleLog = ConsoleLog;

/// Sends the log to the console, and a panic to the page.
pub fn install_reporting() {
    if log::set_logger(&CONSOLE).is_ok() {
        log::set_max_level(log::LevelFilter::Info);
    }
    std::panic::set_hook(Box::new(|info| fail(&format!("lueur stopped: {info}"))));
}

/// A slot the asynchronous parts of the page (loads, fetches, picks) fill
/// and the frame loop empties.
pub type Inbox<T> = Rc<RefCell<Vec<T>>>;
