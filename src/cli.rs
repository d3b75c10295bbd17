//! The viewer's command line and its two front doors: a window, or
//! headless (an EGL context with no window) that applies `--keys`, steps
//! `--frames` frames of `--dt` seconds, writes `--out` and prints
//! `--print-state`. Every user mistake is a one-line error, not a panic.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context as _, bail};
use clap::Parser;
use lueur_core::InputEvent;
use lueur_core::commands::{KEY_TABLE, MOUSE_TABLE, parse_input_word};
use lueur_core::render_config::ShaderMode;
use lueur_gl::{DevicePreference, Offscreen, OffscreenSpec, Target};
use lueur_platform::{Flow, WindowApp, WindowOptions, run_window};

use crate::app::{App, AppOptions, SceneSource};
use crate::hud::Hud;
use crate::watch::ShaderWatcher;

/// The viewer's options.
#[derive(Debug, Parser)]
#[command(
    name = "viewer",
    about = "lueur: Gouraud, Phong, Blinn, textures, bump mapping, spots and a tessellated terrain",
    after_help = "Keys: run with --help-keys. Example: viewer --headless --keys \"m m p r\" --out shot.png"
)]
pub struct Cli {
    /// Render without a window (EGL, no display needed).
    #[arg(long)]
    pub headless: bool,
    /// Viewport size, WIDTHxHEIGHT.
    #[arg(long, default_value = "900x600", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Keys and mouse actions applied at start, as if typed: Appendix A
    /// names separated by spaces (`space`, `slash`), `lmb:DX,DY`,
    /// `mmb:DX,DY`, `rmb:DX,DY` (optionally `@X,Y`), `wheel:N`, and
    /// `wait:SECS` to let time pass (in `--dt` steps) between two keys.
    #[arg(long, default_value = "")]
    pub keys: String,
    /// Frames to step: headless, before the picture is written (default
    /// 1); in a window, after which the viewer exits (default: until `q`).
    #[arg(long)]
    pub frames: Option<u32>,
    /// Seconds per frame; in a window, fixes the step instead of the clock.
    #[arg(long)]
    pub dt: Option<f64>,
    /// PNG to write (headless; default `shot.png`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the final state as JSON.
    #[arg(long)]
    pub print_state: bool,
    /// Asset folder (default: the source tree's `assets/`).
    #[arg(long)]
    pub assets: Option<PathBuf>,
    /// Shader folder (default: the source tree's `shaders/`, else the
    /// shaders built into the binary).
    #[arg(long)]
    pub shaders: Option<PathBuf>,
    /// Present without waiting for vsync (to measure).
    #[arg(long)]
    pub no_vsync: bool,
    /// A scene file (RON) to show instead of the TP scene.
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// A Wavefront OBJ model to show, centred and scaled to fit, under the
    /// TP's three lights.
    #[arg(long, conflicts_with = "scene")]
    pub obj: Option<PathBuf>,
    /// Split the view: the right half shows the mode this key toggles
    /// (one of p r y d n g f2 slash f3), the left half the current one.
    #[arg(long)]
    pub split: Option<String>,
    /// How the shaders read their switches: `uniform` (the spec's
    /// branches on uniforms) or `specialized` (one program per combination,
    /// the others compiled out). Default: specialised on a software
    /// rasteriser, where branches cost, and for scene files.
    #[arg(long, value_parser = parse_shader_mode)]
    pub shader_mode: Option<ShaderMode>,
    /// Hide the panel (for measuring, or for clean screenshots).
    #[arg(long)]
    pub no_hud: bool,
    /// Print frame-time statistics on exit.
    #[arg(long)]
    pub stats: bool,
    /// Prefer Mesa's software rasteriser for headless rendering.
    #[arg(long)]
    pub software: bool,
    /// Print the key table (Markdown) and exit.
    #[arg(long)]
    pub help_keys: bool,
}

/// Parses `uniform` or `specialized`.
pub fn parse_shader_mode(text: &str) -> Result<ShaderMode, String> {
    match text {
        "uniform" => Ok(ShaderMode::Uniform),
        "specialized" | "specialised" => Ok(ShaderMode::Specialized),
        _ => Err(format!("`{text}`: expected `uniform` or `specialized`")),
    }
}

/// Parses `WIDTHxHEIGHT`.
pub fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{text}`: expected WIDTHxHEIGHT, e.g. 900x600, each from 1 to 16384");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(1..=16384).contains(&w) || !(1..=16384).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

/// The key table as Markdown: the README's table and `--help-keys`.
pub fn key_table_markdown() -> String {
    let mut s = String::from("| Key | Action | Appendix A |\n|---|---|---|\n");
    for b in KEY_TABLE {
        let key = match b.key {
            "slash" => "`/`".to_string(),
            "space" => "SPACE".to_string(),
            k => format!("`{k}`"),
        };
        s.push_str(&format!(
            "| {key} | {} | {} |\n",
            b.description,
            b.spec.unwrap_or("(lueur)")
        ));
    }
    for m in MOUSE_TABLE {
        s.push_str(&format!(
            "| `{}` | {} | {} |\n",
            m.syntax, m.description, m.spec
        ));
    }
    s
}

/// Frame-time statistics in milliseconds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameStats {
    /// Frames measured.
    pub frames: usize,
    /// Median.
    pub median_ms: f64,
    /// 95th percentile.
    pub p95_ms: f64,
    /// Maximum.
    pub max_ms: f64,
}

impl FrameStats {
    /// Statistics of a list of durations in seconds (`None` if empty).
    pub fn of(samples_secs: &[f64]) -> Option<Self> {
        if samples_secs.is_empty() {
            return None;
        }
        let mut v: Vec<f64> = samples_secs.iter().map(|s| s * 1e3).collect();
        v.sort_by(f64::total_cmp);
        let pick = |q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
        Some(Self {
            frames: v.len(),
            median_ms: pick(0.5),
            p95_ms: pick(0.95),
            max_ms: v[v.len() - 1],
        })
    }
}

impl std::fmt::Display for FrameStats {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "frames: {}  median: {:.3} ms  p95: {:.3} ms  max: {:.3} ms",
            self.frames, self.median_ms, self.p95_ms, self.max_ms
        )
    }
}

fn app_options(cli: &Cli) -> anyhow::Result<AppOptions> {
    let mut o = AppOptions::default();
    if let Some(a) = &cli.assets {
        if !a.is_dir() {
            bail!("--assets {}: no such folder", a.display());
        }
        o.assets_dir = a.clone();
    }
    if let Some(s) = &cli.shaders {
        if !s.is_dir() {
            bail!("--shaders {}: no such folder", s.display());
        }
        o.shader_dir = Some(s.clone());
    }
    if let Some(scene) = &cli.scene {
        if !scene.is_file() {
            bail!("--scene {}: no such file", scene.display());
        }
        o.scene = Some(SceneSource::File(scene.clone()));
    }
    if let Some(obj) = &cli.obj {
        if !obj.is_file() {
            bail!("--obj {}: no such file", obj.display());
        }
        o.scene = Some(SceneSource::Obj(obj.clone()));
    }
    o.split = cli.split.clone();
    o.shader_mode = cli.shader_mode;
    Ok(o)
}

/// Writes RGBA8 pixels (top row first) as a PNG.
pub fn write_png(path: &Path, width: u32, height: u32, rgba: &[u8]) -> anyhow::Result<()> {
    image::save_buffer(path, rgba, width, height, image::ColorType::Rgba8)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// The civil date (year, month, day; proleptic Gregorian, UTC) of a
/// Unix time.
pub fn civil_date(unix_secs: u64) -> (i64, i64, i64) {
    let z = (unix_secs / 86_400) as i64 + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

/// `lueur-YYYYMMDD-HHMMSS.png` in UTC, for screenshots.
pub fn screenshot_name(unix_secs: u64) -> String {
    let (y, m, d) = civil_date(unix_secs);
    let secs = unix_secs % 86_400;
    format!(
        "lueur-{y:04}{m:02}{d:02}-{:02}{:02}{:02}.png",
        secs / 3600,
        secs / 60 % 60,
        secs % 60
    )
}

/// A screenshot path in the working directory that does not exist yet.
fn new_screenshot_path() -> PathBuf {
    let name = screenshot_name(now_secs());
    let first = PathBuf::from(&name);
    if !first.exists() {
        return first;
    }
    let stem = name.trim_end_matches(".png");
    (2..)
        .map(|n| PathBuf::from(format!("{stem}-{n}.png")))
        .find(|p| !p.exists())
        .unwrap_or(first)
}

fn now_secs() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs())
}

/// The viewer's `main`: parses the command line, runs, and turns an error
/// into a one-line message and a failure status. The example scenes pass
/// their scene file (in `assets/scenes/`), used unless the command line
/// names a scene or a model.
pub fn main(default_scene: Option<&str>) -> std::process::ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let mut cli = Cli::parse();
    if let Some(file) = default_scene {
        if cli.scene.is_none() && cli.obj.is_none() {
            cli.scene = Some(
                crate::assets::default_assets_dir()
                    .join("scenes")
                    .join(file),
            );
        }
    }
    match run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("viewer: error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

/// Runs the viewer with these arguments.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    if cli.help_keys {
        print!("{}", key_table_markdown());
        return Ok(());
    }
    let script = parse_script(&cli.keys)?;
    if let Some(dt) = cli.dt {
        if !dt.is_finite() || dt < 0.0 {
            bail!("--dt {dt}: expected a number of seconds ≥ 0");
        }
    }
    let options = app_options(&cli)?;
    if cli.headless {
        run_headless(&cli, &options, script)
    } else {
        run_windowed(&cli, &options, script)
    }
}

/// One step of a `--keys` script.
#[derive(Clone, Debug, PartialEq)]
pub enum ScriptStep {
    /// Input, as if typed.
    Input(InputEvent),
    /// Let this many seconds pass.
    Wait(f64),
}

/// Parses `--keys`: input words and `wait:SECS`.
pub fn parse_script(text: &str) -> anyhow::Result<Vec<ScriptStep>> {
    text.split_whitespace()
        .map(|word| match word.strip_prefix("wait:") {
            Some(secs) => match secs.parse::<f64>() {
                Ok(s) if s.is_finite() && s >= 0.0 => Ok(ScriptStep::Wait(s)),
                _ => anyhow::bail!("--keys: `{word}`: expected `wait:SECS` with SECS ≥ 0"),
            },
            None => Ok(ScriptStep::Input(parse_input_word(word)?)),
        })
        .collect()
}

/// Applies a script: input is queued, waits step the app by `dt`.
fn play_script(app: &mut App, script: Vec<ScriptStep>, dt: f64) {
    for step in script {
        match step {
            ScriptStep::Input(e) => app.push_input(e),
            ScriptStep::Wait(secs) => {
                let dt = if dt > 0.0 { dt } else { secs };
                let mut left = secs;
                while left > 1e-9 {
                    let d = dt.min(left);
                    app.step(d);
                    left -= d;
                }
            }
        }
    }
}

fn print_messages(app: &App) {
    for m in &app.messages {
        eprintln!("viewer: warning: {m}");
    }
}

fn run_headless(cli: &Cli, options: &AppOptions, script: Vec<ScriptStep>) -> anyhow::Result<()> {
    let pref = if cli.software {
        DevicePreference::Software
    } else {
        DevicePreference::Hardware
    };
    let ctx = lueur_gl::create_headless(pref)?;
    let mut app = App::new(Arc::clone(&ctx.gl), options)?;
    let (w, h) = cli.size;
    app.set_viewport(w, h);
    let dt = cli.dt.unwrap_or(0.016);
    play_script(&mut app, script, dt);
    let target = Offscreen::new(&ctx.gl, OffscreenSpec::rgba8(w, h)).map_err(anyhow::Error::msg)?;
    let mut times = Vec::new();
    for _ in 0..cli.frames.unwrap_or(1) {
        app.step(dt);
        if cli.stats {
            let t0 = Instant::now();
            app.render(Target::Offscreen(&target));
            lueur_gl::renderer::finish(&ctx.gl);
            times.push(t0.elapsed().as_secs_f64());
        }
        take_screenshot_if_asked(&mut app, &target)?;
        if app.res.settings.quit_requested {
            break;
        }
    }
    app.render(Target::Offscreen(&target));
    let pixels = target.read_rgba8(&ctx.gl);
    let out = cli.out.clone().unwrap_or_else(|| PathBuf::from("shot.png"));
    write_png(&out, w, h, &pixels)?;
    print_messages(&app);
    if cli.print_state {
        println!("{}", serde_json::to_string_pretty(&app.state())?);
    }
    if let Some(s) = FrameStats::of(&times) {
        eprintln!("{s}");
    }
    Ok(())
}

fn take_screenshot_if_asked(app: &mut App, target: &Offscreen) -> anyhow::Result<()> {
    if std::mem::take(&mut app.res.settings.screenshot_requested) {
        app.render(Target::Offscreen(target));
        let name = new_screenshot_path();
        let gl = Arc::clone(app.renderer.gl());
        write_png(
            &name,
            target.spec.width,
            target.spec.height,
            &target.read_rgba8(&gl),
        )?;
        eprintln!("viewer: screenshot written to {}", name.display());
    }
    Ok(())
}

struct Windowed {
    app: App,
    hud: Option<Hud>,
    watcher: Option<ShaderWatcher>,
    fixed_dt: Option<f64>,
    stats: bool,
    times: Vec<f64>,
    frames_seen: u64,
    frames_left: Option<u32>,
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
        }
        if let Some(hud) = &mut self.hud {
            for e in hud.run(window, &self.app, delta_secs) {
                self.app.push_input(e);
            }
        }
        self.app.set_viewport(width, height);
        self.app.step(self.fixed_dt.unwrap_or(delta_secs));
        self.app.render(Target::Default { width, height });
        if std::mem::take(&mut self.app.res.settings.screenshot_requested) {
            let gl = Arc::clone(self.app.renderer.gl());
            let name = new_screenshot_path();
            match write_png(
                &name,
                width,
                height,
                &lueur_gl::read_default_rgba8(&gl, width, height),
            ) {
                Ok(()) => {
                    let m = format!("screenshot written to {}", name.display());
                    eprintln!("viewer: {m}");
                    self.app.messages.push(m);
                }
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
        if self.app.res.settings.quit_requested {
            Flow::Exit
        } else {
            Flow::Continue
        }
    }

    fn exit(&mut self) {
        if let Some(hud) = &mut self.hud {
            hud.destroy();
        }
        if let Some(s) = FrameStats::of(&self.times) {
            eprintln!("{s}");
        }
    }
}

fn run_windowed(cli: &Cli, options: &AppOptions, script: Vec<ScriptStep>) -> anyhow::Result<()> {
    let window = WindowOptions {
        title: "lueur".into(),
        width: cli.size.0,
        height: cli.size.1,
        vsync: !cli.no_vsync,
    };
    let options = options.clone();
    let fixed_dt = cli.dt;
    let stats = cli.stats;
    let frames_left = cli.frames;
    let no_hud = cli.no_hud;
    run_window(
        window,
        Box::new(move |gl, driver, window| {
            log::info!("OpenGL: {} ({})", driver.renderer, driver.version);
            let mut app = App::new(Arc::clone(&gl), &options).map_err(|e| e.to_string())?;
            let hud = if no_hud {
                None
            } else {
                Some(Hud::new(window, gl)?)
            };
            let watcher = match &options.shader_dir {
                Some(dir) => match ShaderWatcher::new(dir) {
                    Ok(w) => Some(w),
                    Err(e) => {
                        app.messages.push(e);
                        None
                    }
                },
                None => None,
            };
            print_messages(&app);
            let size = window.inner_size();
            app.set_viewport(size.width, size.height);
            play_script(&mut app, script, fixed_dt.unwrap_or(0.016));
            Ok(Box::new(Windowed {
                app,
                hud,
                watcher,
                fixed_dt,
                stats,
                times: Vec::new(),
                frames_seen: 0,
                frames_left,
            }))
        }),
    )?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_parse_or_explain() {
        assert_eq!(parse_size("512x256"), Ok((512, 256)));
        for bad in ["512", "0x5", "ax5", "5x", "99999x5", "-1x5"] {
            let e = parse_size(bad).unwrap_err();
            assert!(e.contains(bad), "{e}");
        }
    }

    #[test]
    fn screenshot_names_are_utc_timestamps() {
        assert_eq!(screenshot_name(0), "lueur-19700101-000000.png");
        assert_eq!(screenshot_name(1_781_273_045), "lueur-20260612-140405.png");
    }

    #[test]
    fn stats_pick_percentiles() {
        let s = FrameStats::of(&[0.001, 0.002, 0.003, 0.004, 0.010]).unwrap();
        assert_eq!(s.frames, 5);
        assert!((s.median_ms - 3.0).abs() < 1e-9);
        assert!((s.max_ms - 10.0).abs() < 1e-9);
        assert!(FrameStats::of(&[]).is_none());
    }

    #[test]
    fn key_table_lists_every_binding() {
        let t = key_table_markdown();
        for b in KEY_TABLE {
            assert!(t.contains(b.description), "{}", b.key);
        }
        assert!(t.contains("`/`") && t.contains("SPACE"));
    }
}
