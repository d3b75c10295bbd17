//! OpenGL core contexts, made only here: headless with `create_headless`
//! (an EGL device, no surface, no X server; on Windows, which has no EGL
//! device, a WGL context made on a hidden window of its own), and on a
//! window with `WindowContext::new` (any glutin display; lueur-platform
//! opens the window and calls it); in a browser, a WebGL2 context on a
//! canvas (`webgl`), and there the glutin half of this file is left out.
//! Both ask for the newest core profile the driver gives, down to OpenGL
//! 4.1 (the newest macOS offers), and refuse an older one with an error
//! that says so. macOS has no EGL, so no headless context there:
//! [`create_headless`] says so. Context creation needs `unsafe`, which
//! only this crate may use.

#[cfg(not(target_arch = "wasm32"))]
use std::ffi::CStr;
use std::fmt;
#[cfg(not(target_arch = "wasm32"))]
use std::num::NonZeroU32;
#[cfg(not(target_arch = "wasm32"))]
use std::sync::Arc;

use glow::HasContext;
#[cfg(not(any(target_os = "macos", windows, target_arch = "wasm32")))]
use glutin::api::egl::{device::Device, display::Display as EglDisplay};
#[cfg(not(target_arch = "wasm32"))]
use glutin::config::Config;
#[cfg(not(any(target_os = "macos", target_arch = "wasm32")))]
use glutin::config::ConfigTemplateBuilder;
#[cfg(not(any(target_os = "macos", windows, target_arch = "wasm32")))]
use glutin::config::{Api, ConfigSurfaceTypes};
#[cfg(not(target_arch = "wasm32"))]
use glutin::context::{
    ContextApi, ContextAttributes, ContextAttributesBuilder, GlProfile, NotCurrentGlContext,
    PossiblyCurrentContext, Version,
};
#[cfg(not(target_arch = "wasm32"))]
use glutin::display::{Display, GlDisplay};
#[cfg(not(target_arch = "wasm32"))]
use glutin::surface::{GlSurface, Surface, SurfaceAttributesBuilder, SwapInterval, WindowSurface};
#[cfg(not(target_arch = "wasm32"))]
use raw_window_handle::RawWindowHandle;

/// An OpenGL version, `major.minor`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct GlVersion {
    /// `GL_MAJOR_VERSION`.
    pub major: u32,
    /// `GL_MINOR_VERSION`.
    pub minor: u32,
}

impl GlVersion {
    /// The version `major.minor`.
    pub const fn new(major: u32, minor: u32) -> Self {
        Self { major, minor }
    }
}

impl fmt::Display for GlVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}", self.major, self.minor)
    }
}

/// The oldest OpenGL lueur runs on, core profile: the newest macOS offers.
pub const MIN_GL: GlVersion = GlVersion::new(4, 1);

/// The core versions asked for, newest first; the first the driver
/// accepts is used. A driver gives at least the version asked for, often
/// its newest.
#[cfg(not(any(target_os = "macos", target_arch = "wasm32")))]
const CORE_VERSIONS: &[GlVersion] = &[
    GlVersion::new(4, 6),
    GlVersion::new(4, 5),
    GlVersion::new(4, 4),
    GlVersion::new(4, 3),
    GlVersion::new(4, 2),
    MIN_GL,
];

/// On macOS glutin's CGL takes the profile from the config, where it
/// picks the 4.1 core profile, forward compatible as macOS requires of
/// every core context; the version asked for is not used.
#[cfg(target_os = "macos")]
const CORE_VERSIONS: &[GlVersion] = &[MIN_GL];

/// The profile of a context.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ContextProfile {
    /// The core profile: no fixed-function pipeline.
    Core,
    /// The compatibility profile.
    Compatibility,
    /// WebGL, whose version is WebGL's own: WebGL 2.0 is OpenGL ES 3.0.
    WebGl,
}

impl ContextProfile {
    /// `core` or `compatibility`, as the state report writes it.
    pub fn label(self) -> &'static str {
        match self {
            Self::Core => "core",
            Self::Compatibility => "compatibility",
            Self::WebGl => "webgl",
        }
    }
}

#[cfg(not(target_arch = "wasm32"))]
/// Why no context could be made.
#[derive(Debug, thiserror::Error)]
pub enum ContextError {
    /// EGL is missing or lists no device.
    #[error(
        "no EGL device found ({0}); install Mesa's EGL (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri)"
    )]
    NoDevice(String),
    /// Every device refused.
    #[error("no EGL device gave an OpenGL 4.1 (or newer) core context: {0}")]
    AllDevicesFailed(String),
    /// The driver refused every core version from the newest down to 4.1.
    #[error(
        "the driver gives no OpenGL core context of version 4.1 or newer, which lueur needs ({0})"
    )]
    NoCoreContext(String),
    /// A glutin call failed.
    #[error("{what}: {source}")]
    Glutin {
        /// The step that failed.
        what: &'static str,
        /// glutin's error.
        source: glutin::error::Error,
    },
    /// The context made is older than 4.1.
    #[error("OpenGL 4.1 core is required, the driver gives {0}")]
    TooOld(String),
    /// Windows: the hidden window of the headless context could not be made.
    #[cfg(windows)]
    #[error("could not make the hidden window of a headless context on Windows: {0}")]
    NoWindow(String),
    /// macOS has no EGL, so no context without a window.
    #[cfg(target_os = "macos")]
    #[error(
        "macOS has no EGL: headless rendering needs Linux (or another system with EGL); the viewer runs in a window"
    )]
    NoEgl,
}

#[cfg(not(target_arch = "wasm32"))]
fn glutin_err(what: &'static str) -> impl FnOnce(glutin::error::Error) -> ContextError {
    move |source| ContextError::Glutin { what, source }
}

/// What the driver is, and what context it gave.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DriverInfo {
    /// `GL_VENDOR`.
    pub vendor: String,
    /// `GL_RENDERER`.
    pub renderer: String,
    /// `GL_VERSION`.
    pub version: String,
    /// The context's version (`GL_MAJOR_VERSION`, `GL_MINOR_VERSION`).
    pub gl: GlVersion,
    /// The context's profile (`GL_CONTEXT_PROFILE_MASK`).
    pub profile: ContextProfile,
    /// The GLSL version the driver accepts, the number that starts
    /// `GL_SHADING_LANGUAGE_VERSION` (e.g. `4.10`).
    pub glsl: String,
}

impl DriverInfo {
    /// Reads the driver's strings and the context's version from a
    /// current context.
    pub fn query(gl: &glow::Context) -> Self {
        if gl.version().is_embedded {
            return Self::query_webgl(gl);
        }
        // SAFETY: GetString and GetIntegerv with enums of OpenGL 3.2 on a
        // current context.
        unsafe {
            let int = |e| gl.get_parameter_i32(e).max(0) as u32;
            let profile = if int(glow::CONTEXT_PROFILE_MASK) & glow::CONTEXT_CORE_PROFILE_BIT != 0 {
                ContextProfile::Core
            } else {
                ContextProfile::Compatibility
            };
            let glsl = gl.get_parameter_string(glow::SHADING_LANGUAGE_VERSION);
            Self {
                vendor: gl.get_parameter_string(glow::VENDOR),
                renderer: gl.get_parameter_string(glow::RENDERER),
                version: gl.get_parameter_string(glow::VERSION),
                gl: GlVersion::new(int(glow::MAJOR_VERSION), int(glow::MINOR_VERSION)),
                profile,
                glsl: glsl
                    .split_whitespace()
                    .next()
                    .unwrap_or_default()
                    .to_string(),
            }
        }
    }

    /// The same for a WebGL context, whose version is parsed from
    /// `GL_VERSION` (WebGL has no `GL_MAJOR_VERSION`) and whose renderer is
    /// the unmasked one (`WEBGL_debug_renderer_info`) where the browser
    /// gives it, `GL_RENDERER` (often just `WebKit WebGL`) otherwise.
    fn query_webgl(gl: &glow::Context) -> Self {
        const UNMASKED_VENDOR: u32 = 0x9245;
        const UNMASKED_RENDERER: u32 = 0x9246;
        let unmasked = gl
            .supported_extensions()
            .contains("WEBGL_debug_renderer_info");
        let v = gl.version();
        // SAFETY: GetString with enums this context accepts (the unmasked
        // ones only with their extension, which glow enables).
        unsafe {
            let string = |plain, unmasked_enum| {
                let s = if unmasked {
                    gl.get_parameter_string(unmasked_enum)
                } else {
                    String::new()
                };
                if s.is_empty() {
                    gl.get_parameter_string(plain)
                } else {
                    s
                }
            };
            let glsl = gl.get_parameter_string(glow::SHADING_LANGUAGE_VERSION);
            Self {
                vendor: string(glow::VENDOR, UNMASKED_VENDOR),
                renderer: string(glow::RENDERER, UNMASKED_RENDERER),
                version: gl.get_parameter_string(glow::VERSION),
                gl: GlVersion::new(v.major, v.minor),
                profile: ContextProfile::WebGl,
                glsl: first_number(&glsl).to_string(),
            }
        }
    }

    /// A software rasteriser (llvmpipe, softpipe, swrast, SwiftShader),
    /// on which GPU timer queries are meaningless.
    pub fn is_software(&self) -> bool {
        let r = self.renderer.to_ascii_lowercase();
        ["llvmpipe", "softpipe", "swrast", "swiftshader", "software"]
            .iter()
            .any(|s| r.contains(s))
    }
}

/// The first word that starts with a digit: `3.00` in `WebGL GLSL ES 3.00 (…)`.
fn first_number(text: &str) -> &str {
    text.split_whitespace()
        .find(|w| w.starts_with(|c: char| c.is_ascii_digit()))
        .unwrap_or_default()
}

#[cfg(not(target_arch = "wasm32"))]
fn check_version(gl: &glow::Context) -> Result<DriverInfo, ContextError> {
    let driver = DriverInfo::query(gl);
    if driver.gl < MIN_GL {
        return Err(ContextError::TooOld(driver.version));
    }
    Ok(driver)
}

#[cfg(not(target_arch = "wasm32"))]
fn core_attributes(version: GlVersion, raw_window: Option<RawWindowHandle>) -> ContextAttributes {
    // Both fit a u8: they come from CORE_VERSIONS.
    let (major, minor) = (version.major as u8, version.minor as u8);
    ContextAttributesBuilder::new()
        .with_profile(GlProfile::Core)
        .with_context_api(ContextApi::OpenGl(Some(Version::new(major, minor))))
        .build(raw_window)
}

#[cfg(not(target_arch = "wasm32"))]
/// Asks for each of [`CORE_VERSIONS`] in turn with `create`; returns the
/// first context made and the version it was asked for, or every refusal.
fn first_core_context<C>(
    raw_window: Option<RawWindowHandle>,
    mut create: impl FnMut(&ContextAttributes) -> glutin::error::Result<C>,
) -> Result<(C, GlVersion), ContextError> {
    let mut refused = Vec::new();
    for &version in CORE_VERSIONS {
        match create(&core_attributes(version, raw_window)) {
            Ok(context) => return Ok((context, version)),
            Err(e) => refused.push(format!("{version} core: {e}")),
        }
    }
    Err(ContextError::NoCoreContext(refused.join("; ")))
}

#[cfg(not(target_arch = "wasm32"))]
/// A current OpenGL context with no window, for tests, screenshots and
/// benchmarks. It is current on the thread that made it (GL contexts are
/// not `Send`).
pub struct Headless {
    /// The GL function table.
    pub gl: Arc<glow::Context>,
    /// The driver.
    pub driver: DriverInfo,
    /// The version the context was asked for: the newest the driver
    /// accepted (it refused every newer one).
    pub requested: GlVersion,
    _egl: HeadlessEgl,
}

/// What keeps a headless context alive; the context goes before its
/// display.
#[cfg(not(any(target_os = "macos", windows, target_arch = "wasm32")))]
struct HeadlessEgl {
    _context: glutin::api::egl::context::PossiblyCurrentContext,
    _display: EglDisplay,
}

/// What keeps a headless context alive on Windows: the context, its
/// surface, then its display, then the hidden window they were made on.
#[cfg(windows)]
struct HeadlessEgl {
    _context: glutin::api::wgl::context::PossiblyCurrentContext,
    _surface: glutin::api::wgl::surface::Surface<WindowSurface>,
    _display: glutin::api::wgl::display::Display,
    _window: hidden_window::HiddenWindow,
}

/// No headless context is ever made on macOS.
#[cfg(target_os = "macos")]
enum HeadlessEgl {}

/// Which EGL device a headless context prefers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DevicePreference {
    /// A hardware device when there is one, else software.
    #[default]
    Hardware,
    /// Mesa's software device (llvmpipe), for reproducible pictures.
    Software,
}

#[cfg(not(any(target_os = "macos", windows, target_arch = "wasm32")))]
fn is_software_device(device: &Device) -> bool {
    device.extensions().contains("EGL_MESA_device_software")
}

/// Makes a headless OpenGL core context, 4.1 or newer, on an EGL device.
#[cfg(target_os = "macos")]
pub fn create_headless(_preference: DevicePreference) -> Result<Headless, ContextError> {
    Err(ContextError::NoEgl)
}

/// Makes a headless OpenGL core context, 4.1 or newer, on an EGL device.
#[cfg(not(any(target_os = "macos", windows, target_arch = "wasm32")))]
pub fn create_headless(preference: DevicePreference) -> Result<Headless, ContextError> {
    let mut devices: Vec<Device> = Device::query_devices()
        .map_err(|e| ContextError::NoDevice(e.to_string()))?
        .collect();
    if devices.is_empty() {
        return Err(ContextError::NoDevice("the list is empty".into()));
    }
    let want_software = preference == DevicePreference::Software;
    devices.sort_by_key(|d| is_software_device(d) != want_software);
    let mut failures = Vec::new();
    for device in &devices {
        match headless_on(device) {
            Ok(h) => return Ok(h),
            Err(e) => failures.push(format!(
                "{}: {e}",
                device.name().unwrap_or("unnamed device")
            )),
        }
    }
    Err(ContextError::AllDevicesFailed(failures.join("; ")))
}

#[cfg(not(any(target_os = "macos", windows, target_arch = "wasm32")))]
fn headless_on(device: &Device) -> Result<Headless, ContextError> {
    // SAFETY: no native display is passed; the display is kept alive in
    // the returned value for as long as the context that uses it.
    let display =
        unsafe { EglDisplay::with_device(device, None) }.map_err(glutin_err("EGL display"))?;
    let template = ConfigTemplateBuilder::new()
        .with_surface_type(ConfigSurfaceTypes::empty())
        .with_api(Api::OPENGL)
        .build();
    // SAFETY: the template names no native window.
    let config = unsafe { display.find_configs(template) }
        .map_err(glutin_err("EGL configs"))?
        .next()
        .ok_or_else(|| ContextError::AllDevicesFailed("no surfaceless OpenGL config".into()))?;
    let (not_current, requested) = first_core_context(None, |attrs| {
        // SAFETY: config comes from this display; no window handle is used.
        unsafe { display.create_context(&config, attrs) }
    })?;
    let context = not_current
        .make_current_surfaceless()
        .map_err(glutin_err("make current"))?;
    let gl = load_gl(|name| display.get_proc_address(name));
    let driver = check_version(&gl)?;
    Ok(Headless {
        gl: Arc::new(gl),
        driver,
        requested,
        _egl: HeadlessEgl {
            _context: context,
            _display: display,
        },
    })
}

/// Makes a headless OpenGL core context, 4.1 or newer, on Windows: WGL
/// needs a window to choose a pixel format and load its extensions, so
/// the context is made on a hidden window of its own (it could be made
/// current without a surface, WGL_ARB_create_context allows that for 3.0
/// and newer, but Wine refuses it, so the context is current on the hidden
/// window's surface). Windows has no EGL device; the preference is not
/// used, WGL gives the system's driver.
#[cfg(windows)]
pub fn create_headless(_preference: DevicePreference) -> Result<Headless, ContextError> {
    use glutin::api::wgl::display::Display as WglDisplay;
    use raw_window_handle::{RawDisplayHandle, WindowsDisplayHandle};

    let window = hidden_window::HiddenWindow::new().map_err(ContextError::NoWindow)?;
    let raw_window = window.raw();
    // SAFETY: the hidden window is valid, made on this thread with its
    // instance, and outlives the display (both are kept in the value
    // returned, the window dropped last).
    let display = unsafe {
        WglDisplay::new(
            RawDisplayHandle::Windows(WindowsDisplayHandle::new()),
            Some(raw_window),
        )
    }
    .map_err(glutin_err("WGL display"))?;
    let template = ConfigTemplateBuilder::new()
        .compatible_with_native_window(raw_window)
        .build();
    // SAFETY: the template names the hidden window, which is alive.
    let config = unsafe { display.find_configs(template) }
        .map_err(glutin_err("WGL pixel formats"))?
        .next()
        .ok_or_else(|| ContextError::NoCoreContext("no WGL pixel format".into()))?;
    let (not_current, requested) = first_core_context(Some(raw_window), |attrs| {
        // SAFETY: config comes from this display and the window is alive.
        unsafe { display.create_context(&config, attrs) }
    })?;
    // Current on the hidden window's surface, not surfaceless: Wine's WGL
    // refuses a context made current without a device context, and
    // nothing is ever drawn to that surface (headless frames go to
    // offscreen targets).
    let side = NonZeroU32::new(hidden_window::SIDE).unwrap_or(NonZeroU32::MIN);
    let attrs = SurfaceAttributesBuilder::<WindowSurface>::new().build(raw_window, side, side);
    // SAFETY: config comes from this display and the window is alive; the
    // surface is dropped before the window (field order).
    let surface = unsafe { display.create_window_surface(&config, &attrs) }
        .map_err(glutin_err("hidden window surface"))?;
    let context = not_current
        .make_current(&surface)
        .map_err(glutin_err("make current"))?;
    let gl = load_gl(|name| display.get_proc_address(name));
    let driver = check_version(&gl)?;
    Ok(Headless {
        gl: Arc::new(gl),
        driver,
        requested,
        _egl: HeadlessEgl {
            _context: context,
            _surface: surface,
            _display: display,
            _window: window,
        },
    })
}

/// A window that is never shown, for the headless context on Windows.
#[cfg(windows)]
mod hidden_window;

#[cfg(not(target_arch = "wasm32"))]
fn load_gl(mut loader: impl FnMut(&CStr) -> *const std::ffi::c_void) -> glow::Context {
    // SAFETY: the loader returns entry points of the context that is
    // current on this thread, which outlives the returned function table.
    unsafe { glow::Context::from_loader_function_cstr(|name| loader(name)) }
}

#[cfg(not(target_arch = "wasm32"))]
/// A context drawing into a window.
pub struct WindowContext {
    /// The GL function table.
    pub gl: Arc<glow::Context>,
    /// The driver.
    pub driver: DriverInfo,
    /// The version the context was asked for: the newest the driver
    /// accepted (it refused every newer one).
    pub requested: GlVersion,
    /// The context, current on the thread that made it.
    pub context: PossiblyCurrentContext,
    /// The window's surface.
    pub surface: Surface<WindowSurface>,
}

#[cfg(not(target_arch = "wasm32"))]
impl WindowContext {
    /// Makes an OpenGL core context, 4.1 or newer, on `raw_window`, whose
    /// config came from `display`, with vsync on or off.
    pub fn new(
        display: &Display,
        config: &Config,
        raw_window: RawWindowHandle,
        size: (u32, u32),
        vsync: bool,
    ) -> Result<Self, ContextError> {
        let (not_current, requested) = first_core_context(Some(raw_window), |attrs| {
            // SAFETY: config comes from display and raw_window is the live window it was chosen for.
            unsafe { display.create_context(config, attrs) }
        })?;
        // An sRGB-capable surface, for sRGB-correct lighting (EGL asks for
        // it here; GLX and the others through the config).
        let attrs = SurfaceAttributesBuilder::<WindowSurface>::new()
            .with_srgb(Some(true))
            .build(
                raw_window,
                NonZeroU32::new(size.0.max(1)).unwrap_or(NonZeroU32::MIN),
                NonZeroU32::new(size.1.max(1)).unwrap_or(NonZeroU32::MIN),
            );
        // SAFETY: as above; the window outlives the surface (the platform drops the surface first).
        let surface = unsafe { display.create_window_surface(config, &attrs) }
            .map_err(glutin_err("window surface"))?;
        let context = not_current
            .make_current(&surface)
            .map_err(glutin_err("make current"))?;
        let interval = if vsync {
            SwapInterval::Wait(NonZeroU32::MIN)
        } else {
            SwapInterval::DontWait
        };
        if let Err(e) = surface.set_swap_interval(&context, interval) {
            log::warn!("could not set the swap interval: {e}");
        }
        let gl = load_gl(|name| display.get_proc_address(name));
        let driver = check_version(&gl)?;
        Ok(Self {
            gl: Arc::new(gl),
            driver,
            requested,
            context,
            surface,
        })
    }

    /// Resizes the surface (a zero size is ignored: nothing is drawn then).
    pub fn resize(&self, width: u32, height: u32) {
        if let (Some(w), Some(h)) = (NonZeroU32::new(width), NonZeroU32::new(height)) {
            self.surface.resize(&self.context, w, h);
        }
    }

    /// Presents the frame.
    pub fn swap(&self) -> Result<(), ContextError> {
        self.surface
            .swap_buffers(&self.context)
            .map_err(glutin_err("swap buffers"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(not(target_arch = "wasm32"))]
    #[test]
    fn versions_are_asked_newest_first_and_end_at_the_minimum() {
        assert!(CORE_VERSIONS.windows(2).all(|w| w[0] > w[1]));
        assert_eq!(CORE_VERSIONS.last(), Some(&MIN_GL));
        assert_eq!(MIN_GL.to_string(), "4.1");
        assert!(GlVersion::new(4, 10) > GlVersion::new(4, 9));
    }

    #[test]
    fn webgl_strings_give_their_numbers_and_swiftshader_is_software() {
        assert_eq!(
            first_number("WebGL GLSL ES 3.00 (OpenGL ES GLSL ES 3.0 Chromium)"),
            "3.00"
        );
        assert_eq!(first_number("no number"), "");
        let d = DriverInfo {
            vendor: "Google Inc. (Google)".into(),
            renderer:
                "ANGLE (Google, Vulkan 1.3.0 (SwiftShader Device (Subzero)), SwiftShader driver)"
                    .into(),
            version: "WebGL 2.0 (OpenGL ES 3.0 Chromium)".into(),
            gl: GlVersion::new(2, 0),
            profile: ContextProfile::WebGl,
            glsl: "3.00".into(),
        };
        assert!(d.is_software());
        assert_eq!(d.profile.label(), "webgl");
    }
}
