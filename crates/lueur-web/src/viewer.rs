//! The viewer in the page: winit's web event loop on the page's canvas,
//! with a WebGL2 context from lueur-gl, the same app, panel and key
//! scripts as the native window, and what a page does instead of what it
//! cannot: `v` fetches `shaders/` again, F12 downloads the PNG, `q` says
//! a page cannot close its tab (the app's key notes).
//!
//! Loads, fetches and picked files arrive asynchronously; they land in an
//! inbox that each frame empties, so the app is only touched by the frame
//! loop.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

use lueur::app::App;
use lueur::hud::Hud;
use lueur::script::{
    DEFAULT_DT_SECS, MAX_STEPS, ScriptStep, Terms, parse_script, play_script, script_steps, secs,
};
use lueur_core::Command;
use lueur_gl::Target;
use lueur_platform::InputTranslator;
use wasm_bindgen::JsValue;
use web_time::Instant;
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow};
use winit::platform::web::WindowAttributesExtWebSys;
use winit::window::{Window, WindowAttributes, WindowId};

use crate::fetch;
use crate::load::{self, FileCache, Source};
use crate::page::{self, Inbox};
use crate::query::PageOptions;

/// Frames drawn after the key script's first before the page says it is
/// ready: the panel lays itself out over its first frames.
const SETTLING_FRAMES: u32 = 3;

/// What arrives from the asynchronous parts of the page.
enum Incoming {
    /// A built app, and what the page's error box shows about its load.
    Loaded(Result<(Box<App>, Option<String>), String>),
    /// The shader files fetched for `v`, or why not.
    Shaders(Result<Vec<(String, String)>, String>),
    /// Files the user picked.
    Picked(page::Picked),
}

/// Where the page is in showing its first state.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    /// The app is being built.
    Loading,
    /// The app is built; the key script runs once the canvas has its size.
    Script,
    /// Frames since the first after the script.
    Settling(u32),
    /// The page said it is ready; this many frames are drawn since the
    /// script.
    Ready(u32),
}

/// Everything the page's viewer holds.
pub struct Viewer {
    options: PageOptions,
    script: Vec<ScriptStep>,
    window: Option<Window>,
    canvas: Option<web_sys::HtmlCanvasElement>,
    gl: Option<Arc<glow::Context>>,
    hud: Option<Hud>,
    app: Option<App>,
    translator: InputTranslator,
    inbox: Inbox<Incoming>,
    cache: Rc<RefCell<FileCache>>,
    phase: Phase,
    last_frame: Option<Instant>,
    published_messages: usize,
}

impl Viewer {
    /// A viewer for the page's options; the key script is checked now.
    pub fn new(options: PageOptions) -> Result<Self, String> {
        let dt = options.dt.unwrap_or(DEFAULT_DT_SECS);
        let script = parse_script(&options.keys, dt, &Terms::PAGE).map_err(|e| format!("{e:#}"))?;
        let steps = script_steps(&script, dt);
        if steps > MAX_STEPS {
            return Err(format!(
                "keys=: {steps} steps of dt={} in all; at most {MAX_STEPS} are run: pass a larger dt= or shorter waits",
                secs(dt)
            ));
        }
        Ok(Self {
            options,
            script,
            window: None,
            canvas: None,
            gl: None,
            hud: None,
            app: None,
            translator: InputTranslator::default(),
            inbox: Rc::default(),
            cache: Rc::default(),
            phase: Phase::Loading,
            last_frame: None,
            published_messages: 0,
        })
    }

    fn start(&mut self, event_loop: &ActiveEventLoop) -> Result<(), String> {
        let canvas = page::canvas()?;
        let mut attributes = WindowAttributes::default()
            .with_title("lueur")
            .with_canvas(Some(canvas.clone()))
            .with_prevent_default(true)
            .with_focusable(true);
        if let Some((w, h)) = self.options.size {
            attributes = attributes.with_inner_size(PhysicalSize::new(w, h));
        }
        let window = event_loop
            .create_window(attributes)
            .map_err(|e| format!("cannot open the canvas: {e}"))?;
        let context = lueur_gl::webgl::create_webgl2(&canvas)?;
        log::info!(
            "{} ({}), GLSL ES {}",
            context.driver.renderer,
            context.driver.version,
            context.driver.glsl
        );
        if self.options.hud {
            self.hud = Some(Hud::new(&window, Arc::clone(&context.gl))?);
        }
        let _ = canvas.focus();
        let inbox = Rc::clone(&self.inbox);
        page::on_pick(move |files| inbox.borrow_mut().push(Incoming::Picked(files)));
        self.gl = Some(context.gl);
        self.window = Some(window);
        self.canvas = Some(canvas);
        let source = match &self.options.scene {
            Some(url) => Source::Url(url.clone()),
            None => Source::Tp,
        };
        self.load(source);
        Ok(())
    }

    /// Builds the app for `source` in the background.
    fn load(&mut self, source: Source) {
        let Some(gl) = self.gl.clone() else { return };
        let (inbox, cache) = (Rc::clone(&self.inbox), Rc::clone(&self.cache));
        let mode = self.options.shader_mode;
        wasm_bindgen_futures::spawn_local(async move {
            let built = load::load(gl, cache, source, mode).await;
            let built = built.map(|(app, error)| (Box::new(app), error));
            inbox.borrow_mut().push(Incoming::Loaded(built));
        });
    }

    /// Fetches every shader file again, for `v`.
    fn fetch_shaders(&self) {
        let inbox = Rc::clone(&self.inbox);
        wasm_bindgen_futures::spawn_local(async move {
            let names = lueur_gl::shader::SHADER_FILES;
            let urls: Vec<String> = names.iter().map(|n| format!("shaders/{n}")).collect();
            let fetched = fetch::all(&urls, true).await;
            let sources = names
                .iter()
                .zip(fetched)
                .map(|(name, bytes)| {
                    let text = String::from_utf8(bytes?)
                        .map_err(|_| format!("shaders/{name}: not UTF-8 text"))?;
                    Ok((name.to_string(), text))
                })
                .collect::<Result<Vec<_>, String>>();
            inbox.borrow_mut().push(Incoming::Shaders(sources));
        });
    }

    /// The notes of what a page does instead.
    fn note_the_page(app: &mut App) {
        let notes = &mut app.key_notes;
        notes.unavailable(
            Command::Quit,
            "a page cannot close its tab: close the tab, or go back",
        );
        notes.unavailable(
            Command::CycleCompare,
            "the course's GLSL 4.10 files cannot run in a page (WebGL2 takes GLSL ES 3.00): compare them in the native viewer, with --course-shaders DIR",
        );
        notes.substitute(
            Command::ReloadShaders,
            "fetches shaders/ from the server again; the last good programs stay on error",
        );
        notes.substitute(
            Command::Screenshot,
            "downloads the 3-D view as a PNG (F12 may open the browser's tools: the panel's button does the same)",
        );
    }

    fn take_incoming(&mut self) {
        let incoming: Vec<Incoming> = std::mem::take(&mut *self.inbox.borrow_mut());
        for item in incoming {
            match item {
                Incoming::Loaded(Ok((mut app, notice))) => {
                    Self::note_the_page(&mut app);
                    page::show_error(notice.as_deref());
                    self.app = Some(*app);
                    self.published_messages = usize::MAX;
                    if self.phase == Phase::Loading {
                        self.phase = Phase::Script;
                    }
                }
                Incoming::Loaded(Err(e)) => page::fail(&e),
                Incoming::Shaders(sources) => {
                    if let Some(app) = &mut self.app {
                        app.reload_shaders_from(sources);
                    }
                }
                Incoming::Picked(files) if !files.is_empty() => {
                    let paths = self.cache.borrow_mut().add_picked(files);
                    let is = |p: &std::path::Path, ext: &str| {
                        p.extension().is_some_and(|e| e.eq_ignore_ascii_case(ext))
                    };
                    let main = paths
                        .iter()
                        .find(|p| is(p, "ron"))
                        .or_else(|| paths.iter().find(|p| is(p, "obj")));
                    match main {
                        Some(p) => self.load(Source::Picked(p.clone())),
                        None => {
                            if let Some(app) = &mut self.app {
                                app.messages
                                    .push("pick a scene (.ron) or a model (.obj), with the files it names".into());
                            }
                        }
                    }
                }
                Incoming::Picked(_) => {}
            }
        }
    }

    fn frame(&mut self) {
        self.take_incoming();
        let (Some(window), Some(app)) = (&self.window, &mut self.app) else {
            return;
        };
        let size = window.inner_size();
        let (w, h) = (size.width, size.height);
        // The drawing buffer keeps the canvas's first size (300×150) until
        // its `width` and `height` are set, which winit leaves to a resize
        // observer that a headless page may never run: without this, a
        // frame fills part of the buffer, stretched over the canvas.
        let Some(canvas) = &self.canvas else { return };
        if (canvas.width(), canvas.height()) != (w, h) {
            canvas.set_width(w);
            canvas.set_height(h);
        }
        if w == 0 || h == 0 {
            return;
        }
        let now = Instant::now();
        let clock = self
            .last_frame
            .replace(now)
            .map_or(0.0, |t| now.duration_since(t).as_secs_f64());
        let dt = self.options.dt.unwrap_or(clock);
        if self.phase == Phase::Script {
            let sized = self.options.size.is_none_or(|s| s == (w, h));
            if !sized {
                return;
            }
            app.set_viewport(w, h);
            let script = std::mem::take(&mut self.script);
            play_script(app, script, self.options.dt.unwrap_or(DEFAULT_DT_SECS));
            self.phase = Phase::Settling(0);
        }
        if let Some(hud) = &mut self.hud {
            for e in hud.run(window, app, dt) {
                app.push_input(e);
            }
        }
        let target = Target::Default {
            width: w,
            height: h,
            samples: 0,
        };
        let requests = app.frame(dt, Some(target));
        let gl = Arc::clone(app.renderer.gl());
        match self.phase {
            Phase::Settling(n) => {
                if n == 0 {
                    publish_first_frame(app, &gl, w, h);
                }
                self.phase = if n + 1 >= SETTLING_FRAMES {
                    page::set_status("ready");
                    Phase::Ready(n + 1)
                } else {
                    Phase::Settling(n + 1)
                };
            }
            Phase::Ready(n) => self.phase = Phase::Ready(n.saturating_add(1)),
            Phase::Loading | Phase::Script => {}
        }
        if requests.screenshot {
            let rgba = lueur_gl::read_default_rgba8(&gl, w, h);
            let name = page::screenshot_name();
            match png(w, h, &rgba).and_then(|bytes| page::download(&name, "image/png", &bytes)) {
                Ok(()) => app
                    .messages
                    .push(format!("screenshot downloaded as {name}")),
                Err(e) => app.messages.push(format!("screenshot: {e}")),
            }
        }
        if requests.reload_shaders {
            self.fetch_shaders();
        }
        if let Some(app) = &self.app {
            if app.messages.len() != self.published_messages {
                page::publish_messages(&app.messages);
                self.published_messages = app.messages.len();
            }
        }
        if let Some(hud) = &mut self.hud {
            hud.paint(w, h);
        }
    }
}

/// RGBA8 pixels, top row first, as a PNG file.
fn png(width: u32, height: u32, rgba: &[u8]) -> Result<Vec<u8>, String> {
    let mut bytes = Vec::new();
    image::write_buffer_with_format(
        &mut std::io::Cursor::new(&mut bytes),
        rgba,
        width,
        height,
        image::ColorType::Rgba8,
        image::ImageFormat::Png,
    )
    .map_err(|e| format!("cannot encode the PNG: {e}"))?;
    Ok(bytes)
}

/// Publishes the first frame after the key script: its 3-D view (read
/// before the panel is drawn over it) and the state report.
fn publish_first_frame(app: &App, gl: &glow::Context, w: u32, h: u32) {
    let rgba = lueur_gl::read_default_rgba8(gl, w, h);
    match png(w, h, &rgba).and_then(|bytes| page::data_url("image/png", &bytes)) {
        Ok(url) => page::publish("picture", &JsValue::from_str(&url)),
        Err(e) => log::error!("{e}"),
    }
    match serde_json::to_string(&app.state()) {
        Ok(json) => page::publish("state", &JsValue::from_str(&json)),
        Err(e) => log::error!("state report: {e}"),
    }
}

impl ApplicationHandler for Viewer {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.window.is_some() {
            return;
        }
        if let Err(e) = self.start(event_loop) {
            page::fail(&e);
        }
    }

    fn window_event(&mut self, _: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(window) = &self.window else { return };
        if self
            .hud
            .as_mut()
            .is_some_and(|h| h.on_event(window, &event))
        {
            return;
        }
        match &event {
            WindowEvent::RedrawRequested => return self.frame(),
            WindowEvent::Resized(_) => window.request_redraw(),
            _ => {}
        }
        if let (Some(input), Some(app)) = (self.translator.translate(&event), &mut self.app) {
            app.push_input(input);
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        let done = match (self.phase, self.options.frames) {
            (Phase::Ready(drawn), Some(frames)) => drawn >= frames,
            _ => false,
        };
        if done {
            // `frames=`: the page stops drawing, as `--frames` ends the
            // native window; an idle page lets a headless browser's
            // virtual time run out at once.
            event_loop.set_control_flow(ControlFlow::Wait);
            return;
        }
        event_loop.set_control_flow(ControlFlow::Poll);
        if let Some(w) = &self.window {
            w.request_redraw();
        }
    }
}
