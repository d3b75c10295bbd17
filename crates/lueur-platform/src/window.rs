//! The windowed front door: a winit event loop with a glutin OpenGL core
//! context, the newest the driver gives down to 4.1, through the
//! platform's own interface (GLX, CGL, WGL) or EGL. It measures frame
//! time, forwards events, presents, and stops drawing (and spinning)
//! while the window is minimised.

use std::sync::Arc;
use std::time::Instant;

use glutin::config::{ConfigTemplateBuilder, GlConfig};
use glutin::display::{GetGlDisplay, GlDisplay};
use glutin_winit::{ApiPreference, DisplayBuilder};
use lueur_core::InputEvent;
use lueur_gl::context::{DriverInfo, WindowContext};
use raw_window_handle::HasWindowHandle;
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::window::{Window, WindowAttributes, WindowId};

use crate::input::InputTranslator;

/// How to open the window.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WindowOptions {
    /// Title bar text.
    pub title: String,
    /// Inner width in pixels.
    pub width: u32,
    /// Inner height in pixels.
    pub height: u32,
    /// Wait for the display's refresh when presenting.
    pub vsync: bool,
    /// Which interface opens the OpenGL context.
    pub interface: GlInterface,
    /// Samples of the window's own framebuffer (0 or 1: none); the
    /// window system resolves them when a frame is shown. Where no
    /// configuration has that many, the one with the most below it.
    pub samples: u32,
}

/// The interface between OpenGL and the window system.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum GlInterface {
    /// The platform's own (GLX on X11, CGL on macOS, WGL on Windows),
    /// else EGL.
    #[default]
    Native,
    /// EGL, and nothing else.
    Egl,
}

/// What the application wants after a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Flow {
    /// Keep going.
    Continue,
    /// Close the window and return.
    Exit,
}

/// An application driven by the window's event loop.
pub trait WindowApp {
    /// Sees every window event first; returns `true` when it used the
    /// event (a panel under the cursor), so it is not also turned into
    /// an [`InputEvent`].
    fn raw_event(&mut self, _window: &Window, _event: &WindowEvent) -> bool {
        false
    }
    /// A key command or a mouse action.
    fn input(&mut self, event: InputEvent);
    /// Steps `delta_secs` and draws into the window's framebuffer of
    /// `width`×`height` pixels (never zero).
    fn frame(&mut self, window: &Window, width: u32, height: u32, delta_secs: f64) -> Flow;
    /// The loop is ending.
    fn exit(&mut self) {}
}

/// Why the window could not run.
#[derive(Debug, thiserror::Error)]
pub enum PlatformError {
    /// No event loop (no display server).
    #[error("cannot open a window: {0} (is DISPLAY set? without a display, use --headless)")]
    EventLoop(String),
    /// Window or context creation failed.
    #[error("cannot create the window's OpenGL context: {0}")]
    Context(String),
    /// The application refused to start.
    #[error("{0}")]
    App(String),
}

/// Builds the application once the context is current.
pub type MakeApp<'a> = Box<
    dyn FnOnce(Arc<glow::Context>, DriverInfo, &Window) -> Result<Box<dyn WindowApp>, String> + 'a,
>;

struct Running {
    // Field order is drop order: the GL context and surface go before the window.
    app: Box<dyn WindowApp>,
    context: WindowContext,
    window: Window,
    translator: InputTranslator,
    last_frame: Instant,
    size: PhysicalSize<u32>,
}

struct Runner<'a> {
    options: WindowOptions,
    make: Option<MakeApp<'a>>,
    running: Option<Running>,
    error: Option<PlatformError>,
}

impl Runner<'_> {
    fn start(&mut self, event_loop: &ActiveEventLoop) -> Result<Running, PlatformError> {
        let attrs = WindowAttributes::default()
            .with_title(self.options.title.clone())
            .with_inner_size(PhysicalSize::new(
                self.options.width.max(1),
                self.options.height.max(1),
            ));
        let template = ConfigTemplateBuilder::new().with_depth_size(24);
        let samples = self.options.samples;
        let preference = match self.options.interface {
            GlInterface::Native => ApiPreference::FallbackEgl,
            GlInterface::Egl => ApiPreference::PreferEgl,
        };
        let (window, config) = DisplayBuilder::new()
            .with_preference(preference)
            .with_window_attributes(Some(attrs))
            .build(event_loop, template, |configs| {
                // A 24-bit depth buffer, then the samples asked for (the
                // most up to them), then an sRGB-capable colour buffer
                // (for sRGB-correct lighting), then the fewest samples.
                let wanted = samples.clamp(1, u32::from(u8::MAX)) as u8;
                let rank = |c: &glutin::config::Config| {
                    let n = c.num_samples().max(1);
                    (
                        c.depth_size() >= 24,
                        (n <= wanted).then_some(n),
                        c.srgb_capable(),
                        std::cmp::Reverse(n),
                    )
                };
                configs
                    .reduce(|best, c| if rank(&c) > rank(&best) { c } else { best })
                    .expect("glutin lists at least one config")
            })
            .map_err(|e| PlatformError::Context(e.to_string()))?;
        let window =
            window.ok_or_else(|| PlatformError::Context("no window was created".into()))?;
        // glutin falls back to the native interface when EGL fails.
        let interface = config.display().version_string();
        if self.options.interface == GlInterface::Egl && !interface.starts_with("EGL") {
            return Err(PlatformError::Context(format!(
                "EGL was asked for, but only {interface} opened"
            )));
        }
        let raw = window
            .window_handle()
            .map_err(|e| PlatformError::Context(e.to_string()))?
            .as_raw();
        let size = window.inner_size();
        let context = WindowContext::new(
            &config.display(),
            &config,
            raw,
            (size.width, size.height),
            self.options.vsync,
        )
        .map_err(|e| PlatformError::Context(e.to_string()))?;
        log::info!(
            "OpenGL {} {} through {interface} (asked for {})",
            context.driver.gl,
            context.driver.profile.label(),
            context.requested
        );
        let make = self
            .make
            .take()
            .ok_or_else(|| PlatformError::App("the application was already started".into()))?;
        let app = make(Arc::clone(&context.gl), context.driver.clone(), &window)
            .map_err(PlatformError::App)?;
        Ok(Running {
            app,
            context,
            window,
            translator: InputTranslator::default(),
            last_frame: Instant::now(),
            size,
        })
    }
}

impl ApplicationHandler for Runner<'_> {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.running.is_some() || self.error.is_some() {
            return;
        }
        match self.start(event_loop) {
            Ok(r) => {
                r.window.request_redraw();
                self.running = Some(r);
            }
            Err(e) => {
                self.error = Some(e);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(r) = &mut self.running else { return };
        if r.app.raw_event(&r.window, &event) {
            r.window.request_redraw();
            return;
        }
        match &event {
            WindowEvent::CloseRequested => {
                event_loop.exit();
                return;
            }
            WindowEvent::Resized(size) => {
                r.size = *size;
                r.context.resize(size.width, size.height);
                r.window.request_redraw();
            }
            WindowEvent::RedrawRequested => {
                if r.size.width == 0 || r.size.height == 0 {
                    return;
                }
                let now = Instant::now();
                let dt = now.duration_since(r.last_frame).as_secs_f64();
                r.last_frame = now;
                if r.app.frame(&r.window, r.size.width, r.size.height, dt) == Flow::Exit {
                    event_loop.exit();
                    return;
                }
                if let Err(e) = r.context.swap() {
                    log::warn!("{e}");
                }
                return;
            }
            _ => {}
        }
        if let Some(input) = r.translator.translate(&event) {
            r.app.input(input);
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        let Some(r) = &self.running else { return };
        // A minimised window waits for events instead of spinning.
        if r.size.width == 0 || r.size.height == 0 || r.window.is_minimized() == Some(true) {
            event_loop.set_control_flow(ControlFlow::Wait);
        } else {
            event_loop.set_control_flow(ControlFlow::Poll);
            r.window.request_redraw();
        }
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        if let Some(r) = &mut self.running {
            r.app.exit();
        }
    }
}

/// Opens the window and runs until the application or the user closes it.
pub fn run_window(options: WindowOptions, make: MakeApp<'_>) -> Result<(), PlatformError> {
    let event_loop = EventLoop::new().map_err(|e| PlatformError::EventLoop(e.to_string()))?;
    let mut runner = Runner {
        options,
        make: Some(make),
        running: None,
        error: None,
    };
    event_loop
        .run_app(&mut runner)
        .map_err(|e| PlatformError::EventLoop(e.to_string()))?;
    // Drop the GL objects while the context still exists.
    runner.running = None;
    match runner.error {
        Some(e) => Err(e),
        None => Ok(()),
    }
}
