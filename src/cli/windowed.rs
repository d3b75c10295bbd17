//! The windowed front door: a winit window with the panel, the shader
//! watcher, F12 screenshots and `--stats` frame intervals.

use std::sync::Arc;
use std::time::Instant;

use glow::HasContext;
use lueur_core::InputEvent;
use lueur_gl::Target;
use lueur_platform::{Flow, GlInterface, WindowApp, WindowOptions, run_window};

use super::args::Cli;
use super::print_messages;
use super::screenshot::{save_screenshot, write_image};
use crate::app::{App, AppOptions};
use crate::hud::Hud;
use crate::live::LiveCheck;
use crate::script::{DEFAULT_DT_SECS, ScriptStep, play_script};
use crate::stats::FrameStats;
use crate::watch::ShaderWatcher;

struct Windowed {
    app: App,
    hud: Option<Hud>,
    watcher: Option<ShaderWatcher>,
    fixed_dt: Option<f64>,
    stats: bool,
    print_state: bool,
    times: Vec<f64>,
    frames_seen: u64,
    frames_left: Option<u32>,
    /// `--out`: where the last frame's 3-D view is written.
    out: Option<std::path::PathBuf>,
    /// The last frame's 3-D view (before the panel), kept for `--out`.
    last_view: Option<(u32, u32, Vec<u8>)>,
    /// Samples of the window's own framebuffer (`GL_SAMPLES`).
    surface_samples: u32,
    /// The grader's check of the course folder, if one draws.
    live: Option<LiveCheck>,
    /// What the check last said in the terminal.
    said: String,
}

impl WindowApp for Windowed {
    fn raw_event(
        &mut self,
        window: &winit::window::Window,
        event: &winit::event::WindowEvent,
    ) -> bool {
        self.hud.as_mut().is_some_and(|h| h.on_event(window, event))
    }

    fn input(&mut self, event: InputEvent) {
        self.app.push_input(event);
    }

    fn frame(
        &mut self,
        window: &winit::window::Window,
        width: u32,
        height: u32,
        delta_secs: f64,
    ) -> Flow {
        // A window's frame time is the interval between frames: it includes
        // the swap, where a software rasteriser does most of its work.
        if self.stats && self.frames_seen > 0 {
            self.times.push(delta_secs);
        }
        self.frames_seen += 1;
        if self.watcher.as_mut().is_some_and(ShaderWatcher::poll) {
            self.app
                .push_input(InputEvent::Command(lueur_core::Command::ReloadShaders));
            if let Some(live) = &mut self.live {
                live.saved();
            }
        }
        let check = self
            .live
            .as_mut()
            .map(|l| l.view(&self.app.res.settings, crate::live::slid(&self.app)));
        // The panel's lines go to the terminal too, each time they change.
        if let Some(said) = check.as_ref().and_then(|c| c.said()) {
            if said != self.said {
                for l in said.lines() {
                    eprintln!("check: {l}");
                }
                self.said = said;
            }
        }
        if let Some(hud) = &mut self.hud {
            hud.set_check(check);
            for e in hud.run(window, &self.app, delta_secs) {
                self.app.push_input(e);
            }
        }
        let target = Target::Default {
            width,
            height,
            samples: self.surface_samples,
        };
        let requests = self
            .app
            .frame(self.fixed_dt.unwrap_or(delta_secs), Some(target));
        let closing = requests.quit || matches!(self.frames_left, Some(n) if n <= 1);
        if closing && self.out.is_some() {
            let gl = Arc::clone(self.app.renderer.gl());
            let rgba = lueur_gl::read_default_rgba8(&gl, width, height);
            self.last_view = Some((width, height, rgba));
        }
        if requests.screenshot {
            let gl = Arc::clone(self.app.renderer.gl());
            let rgba = lueur_gl::read_default_rgba8(&gl, width, height);
            match save_screenshot(width, height, &rgba) {
                Ok(path) => self
                    .app
                    .messages
                    .push(format!("screenshot written to {}", path.display())),
                Err(e) => eprintln!("viewer: {e:#}"),
            }
        }
        if let Some(hud) = &mut self.hud {
            hud.paint(width, height);
        }
        if let Some(n) = &mut self.frames_left {
            *n = n.saturating_sub(1);
            if *n == 0 {
                return Flow::Exit;
            }
        }
        if requests.quit {
            Flow::Exit
        } else {
            Flow::Continue
        }
    }

    fn exit(&mut self) {
        if let Some(hud) = &mut self.hud {
            hud.destroy();
        }
        // `--out`: the 3-D view of the last frame drawn, as F12 writes it.
        // A window closed by its button ends before a frame reads it: then
        // nothing is written, and that is said.
        if let Some(out) = &self.out {
            match &self.last_view {
                Some((w, h, rgba)) => match write_image(out, *w, *h, rgba) {
                    Ok(()) => eprintln!("viewer: wrote {}", out.display()),
                    Err(e) => eprintln!("viewer: {e:#}"),
                },
                None => eprintln!(
                    "viewer: --out {}: not written, the window closed before its last frame was drawn (end with --frames N or q)",
                    out.display()
                ),
            }
        }
        let times = FrameStats::of(&self.times);
        if let Some(s) = times {
            eprintln!("{s}");
        }
        if self.print_state {
            let mut state = self.app.state();
            state.frame_times = times;
            state.window_samples = Some(self.surface_samples);
            match serde_json::to_string_pretty(&state) {
                Ok(json) => println!("{json}"),
                Err(e) => eprintln!("viewer: {e}"),
            }
        }
    }
}

pub(crate) fn run_windowed(
    cli: &Cli,
    options: &AppOptions,
    script: Vec<ScriptStep>,
) -> anyhow::Result<()> {
    let window = WindowOptions {
        title: "lueur".into(),
        width: cli.size.0,
        height: cli.size.1,
        vsync: !cli.no_vsync,
        interface: if cli.egl {
            GlInterface::Egl
        } else {
            GlInterface::Native
        },
        samples: if cli.msaa_surface {
            cli.msaa.unwrap_or(0)
        } else {
            0
        },
    };
    let surface_asked = window.samples;
    let options = options.clone();
    let fixed_dt = cli.dt;
    let stats = cli.stats;
    let print_state = cli.print_state;
    let frames_left = cli.frames;
    let out = cli.out.clone();
    let no_hud = cli.no_hud;
    run_window(
        window,
        Box::new(move |gl, driver, window| {
            log::info!("OpenGL: {} ({})", driver.renderer, driver.version);
            let start = Instant::now();
            let mut app = App::new(Arc::clone(&gl), &options).map_err(|e| e.to_string())?;
            // The first frame's programs are built here, before a window
            // shows: a slow one is said as a slow frame is.
            app.note_frame_time(start.elapsed().as_secs_f64());
            let hud = if no_hud {
                None
            } else {
                Some(Hud::new(window, Arc::clone(&gl))?)
            };
            // The folder whose files draw the models: the course's, if any.
            let watched = options
                .course_shaders
                .as_ref()
                .or(options.shader_dir.as_ref());
            let watcher = match watched {
                Some(dir) => match ShaderWatcher::new(dir) {
                    Ok(w) => Some(w),
                    Err(e) => {
                        app.messages.push(e);
                        None
                    }
                },
                None => None,
            };
            // SAFETY: a query of the window's framebuffer, bound at start.
            let surface_samples = unsafe { gl.get_parameter_i32(glow::SAMPLES) }.max(0) as u32;
            if surface_asked > 1 {
                log::info!("the window's framebuffer has {surface_samples} samples");
                if surface_samples != surface_asked {
                    app.messages.push(format!(
                        "--msaa-surface: the window system has no {surface_asked}-sample framebuffer ({surface_samples} given); {surface_asked}× goes through lueur's buffer"
                    ));
                }
            }
            print_messages(&app);
            let size = window.inner_size();
            app.set_viewport(size.width, size.height);
            play_script(&mut app, script, fixed_dt.unwrap_or(DEFAULT_DT_SECS));
            Ok(Box::new(Windowed {
                app,
                hud,
                watcher,
                fixed_dt,
                stats,
                print_state,
                times: Vec::new(),
                frames_seen: 0,
                frames_left,
                out,
                last_view: None,
                surface_samples,
                live: options
                    .course_shaders
                    .clone()
                    .map(|dir| LiveCheck::start(dir, options.assets_dir.clone())),
                said: String::new(),
            }))
        }),
    )?;
    Ok(())
}
