//! The headless front door: an EGL context with no window that applies
//! the key script, draws `--frames` frames of `--dt` seconds, writes the
//! last to `--out` and prints `--print-state`, all within `--time-limit`.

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
    play_script(&mut app, script, dt);
    let target = Offscreen::new(&ctx.gl, OffscreenSpec::rgba8(w, h)).map_err(anyhow::Error::msg)?;
    let mut times = Vec::new();
    // Every frame is timed with --stats; otherwise time passes and only
    // the last is drawn (at least one, the picture written).
    let frames = cli.frames.unwrap_or(1).max(1);
    for i in 0..frames {
        let drawn = cli.stats || i + 1 == frames;
        let t0 = Instant::now();
        let requests = app.frame(dt, drawn.then_some(Target::Offscreen(&target)));
        if cli.stats {
            lueur_gl::renderer::finish(&ctx.gl);
            times.push(t0.elapsed().as_secs_f64());
        }
        if requests.screenshot {
            if !drawn {
                app.render(Target::Offscreen(&target));
            }
            save_screenshot(w, h, &target.read_rgba8(&ctx.gl))?;
        }
        if requests.quit {
            if !drawn {
                app.render(Target::Offscreen(&target));
            }
            break;
        }
    }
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
