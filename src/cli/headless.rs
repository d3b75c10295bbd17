//! The headless front door: an EGL context with no window that applies
//! the key script, steps `--frames` frames of `--dt` seconds, writes
//! `--out` and prints `--print-state`, all within `--time-limit`.

use std::sync::Arc;
use std::time::Instant;

use lueur_gl::DevicePreference;
use lueur_gl::{Offscreen, OffscreenSpec, Target};

use super::args::Cli;
use super::print_messages;
use super::screenshot::{save_screenshot, write_image};
use super::watchdog::{DEFAULT_TIME_LIMIT_SECS, Watchdog};
use crate::app::{App, AppOptions};
use crate::script::{DEFAULT_DT_SECS, ScriptStep, play_script};
use crate::stats::FrameStats;

pub(crate) fn run_headless(
    cli: &Cli,
    options: &AppOptions,
    script: Vec<ScriptStep>,
) -> anyhow::Result<()> {
    let pref = if cli.software {
        DevicePreference::Software
    } else {
        DevicePreference::Hardware
    };
    let activity = options.activity.clone();
    let secs = cli.time_limit.unwrap_or(DEFAULT_TIME_LIMIT_SECS);
    let _watchdog = Watchdog::start(cli.time_limit()?, secs, activity.clone());
    activity.set("creating the OpenGL context".into());
    let ctx = lueur_gl::create_headless(pref)?;
    let mut app = App::new(Arc::clone(&ctx.gl), options)?;
    let (w, h) = cli.size;
    app.set_viewport(w, h);
    let dt = cli.dt.unwrap_or(DEFAULT_DT_SECS);
    let mut requests = play_script(&mut app, script, dt);
    let target = Offscreen::new(&ctx.gl, OffscreenSpec::rgba8(w, h)).map_err(anyhow::Error::msg)?;
    let mut times = Vec::new();
    for _ in 0..cli.frames.unwrap_or(1) {
        requests |= app.step(dt);
        if cli.stats {
            let t0 = Instant::now();
            app.render(Target::Offscreen(&target));
            lueur_gl::renderer::finish(&ctx.gl);
            times.push(t0.elapsed().as_secs_f64());
        }
        if std::mem::take(&mut requests.screenshot) {
            app.render(Target::Offscreen(&target));
            save_screenshot(w, h, &target.read_rgba8(&ctx.gl))?;
        }
        if requests.quit {
            break;
        }
    }
    app.render(Target::Offscreen(&target));
    let pixels = target.read_rgba8(&ctx.gl);
    let out = cli.out_path();
    activity.set(format!("writing {}", out.display()));
    write_image(&out, w, h, &pixels)?;
    print_messages(&app);
    let times = FrameStats::of(&times);
    if cli.print_state {
        let mut state = app.state();
        state.frame_times = times;
        println!("{}", serde_json::to_string_pretty(&state)?);
    }
    if let Some(s) = times {
        eprintln!("{s}");
    }
    // A course folder that does not build fails the run, once the picture
    // and the state are out.
    if let (Some(_), Some(e)) = (app.renderer.course_shaders(), app.renderer.last_error()) {
        anyhow::bail!("the course shaders did not all build:\n{e}");
    }
    Ok(())
}
