//! Files from the page's server, with the browser's `fetch`: a failure is
//! a message naming the URL fetched (the whole address, as the browser
//! resolved it: `../../etc/passwd` climbs no higher than the server's
//! root) and the HTTP status or the browser's reason, as a missing file on
//! disk names its path.

use js_sys::{Promise, Uint8Array};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_futures::JsFuture;
use web_sys::{RequestCache, RequestInit, Response};

/// What a JavaScript error says.
pub fn js_message(e: &JsValue) -> String {
    if let Some(s) = e.as_string() {
        return s;
    }
    js_sys::Reflect::get(e, &JsValue::from_str("message"))
        .ok()
        .and_then(|m| m.as_string())
        .unwrap_or_else(|| format!("{e:?}"))
}

/// `url` resolved against the page's address, as `fetch` resolves it;
/// `url` itself where it does not resolve.
fn absolute(url: &str) -> String {
    web_sys::window()
        .and_then(|w| w.location().href().ok())
        .and_then(|base| web_sys::Url::new_with_base(url, &base).ok())
        .map_or_else(|| url.to_string(), |u| u.href())
}

/// Starts fetching `url` (relative to the page); `fresh` bypasses the
/// browser's cache (a shader reload wants the file as it is now).
pub fn start(url: &str, fresh: bool) -> Result<Promise, String> {
    let window = web_sys::window().ok_or("no window")?;
    let init = RequestInit::new();
    if fresh {
        init.set_cache(RequestCache::NoStore);
    }
    Ok(window.fetch_with_str_and_init(url, &init))
}

/// The bytes of a fetch started by [`start`].
pub async fn bytes(url: &str, request: Promise) -> Result<Vec<u8>, String> {
    let response = JsFuture::from(request)
        .await
        .map_err(|e| format!("{}: {}", absolute(url), js_message(&e)))?;
    let response: Response = response
        .dyn_into()
        .map_err(|_| format!("{}: the server's answer is not a response", absolute(url)))?;
    let fetched = match response.url() {
        u if u.is_empty() => absolute(url),
        u => u,
    };
    if !response.ok() {
        return Err(format!(
            "{fetched}: HTTP {} {}",
            response.status(),
            response.status_text()
        ));
    }
    let buffer = response
        .array_buffer()
        .map_err(|e| format!("{fetched}: {}", js_message(&e)))?;
    let buffer = JsFuture::from(buffer)
        .await
        .map_err(|e| format!("{fetched}: {}", js_message(&e)))?;
    Ok(Uint8Array::new(&buffer).to_vec())
}

/// Fetches every URL at once and returns each one's bytes or error, in
/// order.
pub async fn all(urls: &[String], fresh: bool) -> Vec<Result<Vec<u8>, String>> {
    let started: Vec<Result<Promise, String>> = urls.iter().map(|u| start(u, fresh)).collect();
    let mut out = Vec::with_capacity(urls.len());
    for (url, request) in urls.iter().zip(started) {
        out.push(match request {
            Ok(r) => bytes(url, r).await,
            Err(e) => Err(e),
        });
    }
    out
}
