//! OpenGL 4.5 core contexts, made only here: headless with
//! [`create_headless`] (an EGL device, no surface, no X server), and on a
//! window with [`WindowContext::new`] (any glutin display; lueur-platform
//! opens the window and calls it). Context creation needs `unsafe`, which
//! only this crate may use.

use std::ffi::CStr;
use std::num::NonZeroU32;
use std::sync::Arc;

use glow::HasContext;
use glutin::api::egl::device::Device;
use glutin::api::egl::display::Display as EglDisplay;
use glutin::config::{Api, Config, ConfigSurfaceTypes, ConfigTemplateBuilder};
use glutin::context::{
    ContextApi, ContextAttributesBuilder, GlProfile, NotCurrentGlContext, PossiblyCurrentContext,
    Version,
};
use glutin::display::{Display, GlDisplay};
use glutin::surface::{GlSurface, Surface, SurfaceAttributesBuilder, SwapInterval, WindowSurface};
use raw_window_handle::RawWindowHandle;

/// Why no context could be made.
#[derive(Debug, thiserror::Error)]
pub enum ContextError {
    /// EGL is missing or lists no device.
    #[error(
        "no EGL device found ({0}); install Mesa's EGL (Debian: libegl1 libegl-mesa0 libgl1-mesa-dri)"
    )]
    NoDevice(String),
    /// Every device refused.
    #[error("no EGL device gave an OpenGL 4.5 core context: {0}")]
    AllDevicesFailed(String),
    /// A glutin call failed.
    #[error("{what}: {source}")]
    Glutin {
        /// The step that failed.
        what: &'static str,
        /// glutin's error.
        source: glutin::error::Error,
    },
    /// The driver's OpenGL is too old.
    #[error("OpenGL 4.5 is required, the driver gives {0}")]
    TooOld(String),
}

fn glutin_err(what: &'static str) -> impl FnOnce(glutin::error::Error) -> ContextError {
    move |source| ContextError::Glutin { what, source }
}

/// What the driver is.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DriverInfo {
    /// `GL_VENDOR`.
    pub vendor: String,
    /// `GL_RENDERER`.
    pub renderer: String,
    /// `GL_VERSION`.
    pub version: String,
}

impl DriverInfo {
    /// Reads the driver's strings from a current context.
    pub fn query(gl: &glow::Context) -> Self {
        // SAFETY: GetString with valid enums on a current context.
        unsafe {
            Self {
                vendor: gl.get_parameter_string(glow::VENDOR),
                renderer: gl.get_parameter_string(glow::RENDERER),
                version: gl.get_parameter_string(glow::VERSION),
            }
        }
    }

    /// A software rasteriser (llvmpipe, softpipe, swrast), on which GPU
    /// timer queries are meaningless.
    pub fn is_software(&self) -> bool {
        let r = self.renderer.to_ascii_lowercase();
        ["llvmpipe", "softpipe", "swrast", "software"]
            .iter()
            .any(|s| r.contains(s))
    }
}

fn check_version(gl: &glow::Context) -> Result<(), ContextError> {
    let v = gl.version();
    if (v.major, v.minor) < (4, 5) {
        return Err(ContextError::TooOld(DriverInfo::query(gl).version));
    }
    Ok(())
}

fn core_45(raw_window: Option<RawWindowHandle>) -> glutin::context::ContextAttributes {
    ContextAttributesBuilder::new()
        .with_profile(GlProfile::Core)
        .with_context_api(ContextApi::OpenGl(Some(Version::new(4, 5))))
        .build(raw_window)
}

/// A current OpenGL context with no window, for tests, screenshots and
/// benchmarks. It is current on the thread that made it (GL contexts are
/// not `Send`).
pub struct Headless {
    /// The GL function table.
    pub gl: Arc<glow::Context>,
    /// The driver.
    pub driver: DriverInfo,
    _context: glutin::api::egl::context::PossiblyCurrentContext,
    _display: EglDisplay,
}

/// Which EGL device a headless context prefers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DevicePreference {
    /// A hardware device when there is one, else software.
    #[default]
    Hardware,
    /// Mesa's software device (llvmpipe), for reproducible pictures.
    Software,
}

fn is_software_device(device: &Device) -> bool {
    device.extensions().contains("EGL_MESA_device_software")
}

/// Makes a headless OpenGL 4.5 core context on an EGL device.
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
    // SAFETY: config comes from this display; no window handle is used.
    let not_current = unsafe { display.create_context(&config, &core_45(None)) }
        .map_err(glutin_err("OpenGL 4.5 core context"))?;
    let context = not_current
        .make_current_surfaceless()
        .map_err(glutin_err("make current"))?;
    let gl = load_gl(|name| display.get_proc_address(name));
    check_version(&gl)?;
    let driver = DriverInfo::query(&gl);
    Ok(Headless {
        gl: Arc::new(gl),
        driver,
        _context: context,
        _display: display,
    })
}

fn load_gl(mut loader: impl FnMut(&CStr) -> *const std::ffi::c_void) -> glow::Context {
    // SAFETY: the loader returns entry points of the context that is
    // current on this thread, which outlives the returned function table.
    unsafe { glow::Context::from_loader_function_cstr(|name| loader(name)) }
}

/// A context drawing into a window.
pub struct WindowContext {
    /// The GL function table.
    pub gl: Arc<glow::Context>,
    /// The driver.
    pub driver: DriverInfo,
    /// The context, current on the thread that made it.
    pub context: PossiblyCurrentContext,
    /// The window's surface.
    pub surface: Surface<WindowSurface>,
}

impl WindowContext {
    /// Makes an OpenGL 4.5 core context on `raw_window`, whose config
    /// came from `display`, with vsync on or off.
    pub fn new(
        display: &Display,
        config: &Config,
        raw_window: RawWindowHandle,
        size: (u32, u32),
        vsync: bool,
    ) -> Result<Self, ContextError> {
        // SAFETY: config comes from display and raw_window is the live window it was chosen for.
        let not_current = unsafe { display.create_context(config, &core_45(Some(raw_window))) }
            .map_err(glutin_err("OpenGL 4.5 core context"))?;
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
        check_version(&gl)?;
        let driver = DriverInfo::query(&gl);
        Ok(Self {
            gl: Arc::new(gl),
            driver,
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
