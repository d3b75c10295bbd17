//! The browser's context: WebGL2 on a page's canvas, through web-sys, as
//! glow's WebGL2 backend wants it. The same renderer draws into it; what
//! WebGL2 lacks (tessellation shaders, `glPolygonMode`) the renderer's
//! [`DriverLimits`](crate::DriverLimits) say, and the renderer does without.
//!
//! The canvas is opaque, single-sampled and has a depth buffer, like the
//! window of the native viewer, so that the same state draws the same
//! pixels.

use std::sync::Arc;

use wasm_bindgen::JsCast;
use web_sys::{HtmlCanvasElement, WebGl2RenderingContext, WebGlContextAttributes};

use crate::context::DriverInfo;

/// A WebGL2 context and what the browser says it is.
pub struct WebContext {
    /// The GL function table.
    pub gl: Arc<glow::Context>,
    /// The driver, as the browser reports it.
    pub driver: DriverInfo,
}

/// Makes a WebGL2 context on `canvas`; the error says why the browser
/// refused.
pub fn create_webgl2(canvas: &HtmlCanvasElement) -> Result<WebContext, String> {
    let attributes = WebGlContextAttributes::new();
    attributes.set_alpha(false);
    attributes.set_antialias(false);
    attributes.set_depth(true);
    attributes.set_stencil(false);
    attributes.set_preserve_drawing_buffer(false);
    let context = canvas
        .get_context_with_context_options("webgl2", &attributes)
        .map_err(|e| format!("the browser refused a WebGL2 context: {e:?}"))?
        .ok_or("this browser has no WebGL2 (or it is turned off)")?
        .dyn_into::<WebGl2RenderingContext>()
        .map_err(|_| "the canvas gave something other than a WebGL2 context".to_string())?;
    let gl = glow::Context::from_webgl2_context(context);
    let driver = DriverInfo::query(&gl);
    // The renderer and egui_glow share the context as an `Arc` on every
    // platform; a page has one thread, so nothing crosses to another.
    #[allow(clippy::arc_with_non_send_sync)]
    let gl = Arc::new(gl);
    Ok(WebContext { gl, driver })
}
