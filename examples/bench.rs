//! The bench: for each quality knob of lueur, what it costs and how far
//! its picture is from a computed ground truth, measured on the same
//! frames; the budget states of the TP against their budgets, headless and
//! in a window; and how the frame cost scales with entities, resolution
//! and lights.
//!
//! Run it (5 to 10 minutes on 2 cores with llvmpipe):
//!     cargo build --release --examples && cargo run --release --example bench -- --out bench/
//! It writes `bench/results.md` (every table), `bench/results.csv` (one
//! line per configuration), `bench/pareto.svg` (cost against error, one
//! panel per knob) and rewrites the README's section between
//! `<!-- bench:start -->` and `<!-- bench:end -->`. `--quick` is a smoke
//! run of a minute (it leaves the README alone), `--frames N` sets the
//! frames timed after warm-up (60), `--no-window` skips the viewer under
//! Xvfb, `--no-profile` the `perf` samples of the budget states, `--only
//! budgets,density` runs some sections and `--shaders DIR` measures another
//! shader folder (both leave the README alone). The window numbers come
//! from `target/release/examples/viewer`,
//! which `cargo build --release --examples` builds. The pure functions
//! are tested by `cargo test --example bench`.
//!
//! Cost is the wall clock of whole frames up to `glFinish` (GPU timer
//! queries are added when the driver is a real GPU; llvmpipe's mean
//! nothing), with the CPU time of the systems, the extraction and the
//! upload timed separately. Error is in linear RGB over the covered
//! pixels: RMSE, 99th percentile and maximum of the channel error.

#[path = "bench/findings.rs"]
mod findings;
#[path = "bench/measure.rs"]
mod measure;
#[path = "bench/plot.rs"]
mod plot;
#[path = "bench/profile.rs"]
mod profile;
#[path = "bench/report.rs"]
mod report;
#[path = "bench/row.rs"]
mod row;
#[path = "bench/terrain.rs"]
mod terrain;

use std::path::PathBuf;
use std::process::{Command, ExitCode};
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context as _, bail};
use clap::Parser;
use glam::{Quat, Vec3, Vec4};
use indicatif::{ProgressBar, ProgressStyle};
use lueur::app::{App, AppOptions};
use lueur::assets::{HEIGHTMAP_FILE, MeshDetail, model_mesh};
use lueur_core::ShaderMode;
use lueur_core::commands::parse_input_sequence;
use lueur_core::settings::TextureFilter;
use lueur_core::settings::{BumpMode, ModelKind, NormalTexture, Settings, Specular};
use lueur_core::{Camera, Light, Material, Mesh, Model, Spot, Terrain, Transform};
use lueur_gl::{Aov, ColorFormat, DevicePreference, Offscreen, OffscreenSpec};
use lueur_gl::{Headless, Target, shader_mode_for_driver};
use lueur_shading::{Lighting, bump_tangent_space};

use measure::{Runs, compare, max_steps, measure, read, render_float, supersampled, target};
use row::{Row, Section, WindowTime};

/// The bench's options.
#[derive(Debug, Parser)]
#[command(
    name = "bench",
    about = "Cost and error of lueur's quality knobs, and its budgets"
)]
struct Cli {
    /// Folder for results.md, results.csv and pareto.svg.
    #[arg(long, default_value = "bench")]
    out: PathBuf,
    /// A fast smoke run: few frames, short sweeps, README untouched.
    #[arg(long)]
    quick: bool,
    /// Frames timed per configuration, after the warm-up.
    #[arg(long, default_value_t = 60)]
    frames: usize,
    /// Skip the window measurements (the viewer under Xvfb).
    #[arg(long)]
    no_window: bool,
    /// Skip sampling the budget states with `perf`.
    #[arg(long)]
    no_profile: bool,
    /// Leave the README alone.
    #[arg(long)]
    no_readme: bool,
    /// Use Mesa's software rasteriser even where a GPU exists.
    #[arg(long)]
    software: bool,
    /// Shader folder to measure instead of the source tree's `shaders/`.
    #[arg(long)]
    shaders: Option<PathBuf>,
    /// Run only these sections (comma-separated: budgets, window, density,
    /// specular, bump, tessellation, filtering, msaa, entities,
    /// resolution, lights); the README is left alone.
    #[arg(long, value_delimiter = ',')]
    only: Vec<String>,
}

/// The sections, in the order they run.
const SECTIONS: [&str; 11] = [
    "budgets",
    "window",
    "density",
    "specular",
    "bump",
    "tessellation",
    "filtering",
    "msaa",
    "entities",
    "resolution",
    "lights",
];

/// Width and height of every budget and knob frame (the TP's window).
const SIZE: (u32, u32) = (900, 600);

/// Sub-samples per pixel side of the ground truth.
const SUPERSAMPLING: u32 = 4;

/// Segments of the "very dense" meshes of the ground truth.
const DENSE: MeshDetail = MeshDetail {
    segments: 1024,
    teapot: 128,
};

/// A TP state with a budget, reached by keys from the viewer's start.
struct BudgetState {
    name: &'static str,
    keys: String,
    budget_ms: f64,
}

fn budget_states() -> Vec<BudgetState> {
    let level = |n: u32| {
        let ups = vec!["u"; (n - 8) as usize].join(" ");
        format!("9 {ups}").trim().to_string()
    };
    let s = |name, keys: &str, budget_ms| BudgetState {
        name,
        keys: keys.to_string(),
        budget_ms,
    };
    vec![
        s("Gouraud cube", "p", 3.0),
        s("Phong cube", "", 6.2),
        s("Phong cube + Earth", "t", 7.1),
        s("Phong checker + bubbles", "t t e e", 6.5),
        s("Phong checker + bubbles + spots", "t t e e y", 6.8),
        s("sphere + spots", "m m y", 9.5),
        s("torus Phong + spots", "m y", 14.4),
        s("torus Gouraud + spots", "m p y", 4.7),
        BudgetState {
            name: "terrain level 8",
            keys: level(8),
            budget_ms: 2.9,
        },
        BudgetState {
            name: "terrain level 16",
            keys: level(16),
            budget_ms: 3.3,
        },
        BudgetState {
            name: "terrain level 32",
            keys: level(32),
            budget_ms: 4.7,
        },
    ]
}

/// Keys that select a model from the cube.
fn model_keys(model: ModelKind) -> String {
    vec!["m"; model.index()].join(" ")
}

/// What each section sweeps.
struct Plan {
    runs: Runs,
    densities: Vec<u32>,
    exponents: Vec<f32>,
    search_steps: usize,
    bump_models: Vec<ModelKind>,
    maps: Vec<NormalTexture>,
    levels: Vec<u32>,
    lod_levels: Vec<u32>,
    terrain_grid: usize,
    filter_scenes: Vec<(&'static str, &'static str, f32)>,
    msaa_scenes: Vec<(&'static str, &'static str)>,
    samples: Vec<u32>,
    entities: Vec<usize>,
    resolutions: Vec<(u32, u32)>,
    lights: Vec<usize>,
    window: bool,
    profile: bool,
    only: Vec<String>,
}

impl Plan {
    fn runs_section(&self, name: &str) -> bool {
        (name != "window" || self.window)
            && (self.only.is_empty() || self.only.iter().any(|o| o == name))
    }

    fn new(cli: &Cli) -> Self {
        let quick = cli.quick;
        let pick = |full: Vec<u32>, short: Vec<u32>| if quick { short } else { full };
        Self {
            runs: Runs {
                warmup: if quick { 2 } else { 10 },
                frames: if quick { 10 } else { cli.frames.max(1) },
            },
            densities: pick(vec![8, 16, 32, 64, 128, 256], vec![8, 64]),
            exponents: if quick {
                vec![90.0]
            } else {
                vec![10.0, 30.0, 90.0, 300.0, 1000.0]
            },
            search_steps: if quick { 6 } else { 14 },
            bump_models: if quick {
                vec![ModelKind::Sphere]
            } else {
                vec![ModelKind::Cube, ModelKind::Sphere]
            },
            maps: if quick {
                vec![NormalTexture::Bubbles]
            } else {
                NormalTexture::ALL[1..].to_vec()
            },
            levels: pick(vec![1, 2, 4, 8, 16, 32, 64], vec![1, 8, 64]),
            lod_levels: pick(vec![4, 8, 16, 32], vec![16]),
            terrain_grid: if quick { 256 } else { 1024 },
            filter_scenes: if quick {
                vec![("cube + checkerboard", "t t x", 5.0)]
            } else {
                vec![
                    ("cube + checkerboard", "t t x", 5.0),
                    ("sphere + Earth", "m m t x", 5.0),
                    ("far sphere + Earth (scale 1.25)", "m m t x", 1.25),
                    ("far cube + metal (scale 1.25)", "t t t t x", 1.25),
                ]
            },
            msaa_scenes: if quick {
                vec![("Phong cube", "x")]
            } else {
                vec![
                    ("Phong cube", "x"),
                    ("Phong teapot", "m m m x"),
                    ("torus Gouraud + spots", "m p y x"),
                ]
            },
            samples: vec![0, 2, 4, 8],
            entities: if quick {
                vec![1, 100, 10_000]
            } else {
                vec![1, 10, 100, 1_000, 10_000]
            },
            resolutions: if quick {
                vec![(256, 256), (900, 600)]
            } else {
                vec![
                    (256, 256),
                    (512, 512),
                    (900, 600),
                    (1280, 720),
                    (1920, 1080),
                ]
            },
            lights: if quick {
                vec![1, 8]
            } else {
                vec![1, 2, 3, 4, 6, 8]
            },
            window: !cli.no_window && !quick,
            profile: !cli.no_profile && !quick,
            only: cli.only.clone(),
        }
    }

    /// Progress steps, in the order the sections take them.
    fn total(&self) -> u64 {
        let states = budget_states().len();
        let textured = budget_states()
            .iter()
            .filter(|s| s.keys.split_whitespace().any(|k| k == "t"))
            .count();
        let density = 3 * (1 + 2 * self.densities.len());
        let specular = self.exponents.len() * 5;
        let bump = self.bump_models.len() * self.maps.len() * 3;
        let tess = self.levels.len() + self.lod_levels.len();
        let filter = self.filter_scenes.len() * (1 + TextureFilter::ALL.len());
        let msaa = self.msaa_scenes.len() * (1 + self.samples.len());
        let steps = [
            ("budgets", 2 * states + 1 + 2 * textured),
            ("window", states),
            ("density", density),
            ("specular", specular),
            ("bump", bump),
            ("tessellation", tess),
            ("filtering", filter),
            ("msaa", msaa),
            ("entities", self.entities.len()),
            ("resolution", 2 * self.resolutions.len()),
            ("lights", self.lights.len()),
        ];
        steps
            .iter()
            .filter(|(name, _)| self.runs_section(name))
            .map(|(_, n)| *n as u64)
            .sum()
    }
}

/// The context, the app every knob section shares, and the rows so far.
struct Bench {
    ctx: Headless,
    app: App,
    options: AppOptions,
    plan: Plan,
    progress: ProgressBar,
    rows: Vec<Row>,
    dense: Vec<(ModelKind, Mesh)>,
    notes: Vec<String>,
}

impl Bench {
    fn tick(&self, what: &str) {
        self.progress.set_message(what.to_string());
        self.progress.inc(1);
    }

    fn say(&self, line: String) {
        if self.progress.is_hidden() {
            eprintln!("{line}");
        } else {
            self.progress.println(line);
        }
    }

    fn gl(&self) -> Arc<glow::Context> {
        Arc::clone(&self.ctx.gl)
    }

    /// The dense mesh of a model, uploaded once.
    fn dense_mesh(&mut self, model: ModelKind) -> anyhow::Result<Mesh> {
        if let Some((_, m)) = self.dense.iter().find(|(k, _)| *k == model) {
            return Ok(*m);
        }
        let m = self
            .app
            .renderer
            .add_mesh(&model_mesh(model, DENSE))
            .map_err(anyhow::Error::msg)?;
        self.dense.push((model, m));
        Ok(m)
    }
}

/// Seconds of `perf` sampling per profiled state.
const PROFILE_SECS: f64 = 1.5;

/// Samples the state's frames with perf (`None` if perf is unavailable).
fn profiled(app: &mut App, target: &Offscreen) -> Option<profile::Profile> {
    let mut rec = profile::start(&std::env::temp_dir(), PROFILE_SECS)?;
    std::thread::sleep(std::time::Duration::from_millis(50));
    let mut frames = 0;
    while rec.running() || frames == 0 {
        measure::frame(app, target);
        frames += 1;
    }
    rec.finish()
}

/// Puts the app back to the viewer's start and types `keys`.
fn set_state(app: &mut App, keys: &str) -> anyhow::Result<()> {
    let max_tess_level = app.res.settings.max_tess_level;
    app.res.settings = Settings {
        max_tess_level,
        ..Settings::default()
    };
    app.res.camera = Camera::default();
    for e in parse_input_sequence(keys).with_context(|| format!("keys `{keys}`"))? {
        app.push_input(e);
    }
    app.step(0.0);
    Ok(())
}

/// Points the catalog's entry for `model` at `mesh`, returning the old one.
fn swap_mesh(app: &mut App, model: ModelKind, mesh: Mesh) -> anyhow::Result<Mesh> {
    let catalog = app.res.catalog.as_mut().context("the TP catalog")?;
    Ok(std::mem::replace(&mut catalog.meshes[model.index()], mesh))
}

/// The TP model's entity.
fn model_entity(app: &App) -> anyhow::Result<hecs::Entity> {
    app.scene.model.context("the scene has no model")
}

fn set_model_scale(app: &mut App, scale: f32) -> anyhow::Result<()> {
    let e = model_entity(app)?;
    let model = app
        .world
        .query_one_mut::<&mut Model>(e)
        .map_err(|e| anyhow::anyhow!("the TP model: {e}"))?;
    model.scale = Vec3::splat(scale);
    Ok(())
}

fn set_shininess(app: &mut App, shininess: f32) -> anyhow::Result<()> {
    let e = model_entity(app)?;
    let m = app
        .world
        .query_one_mut::<&mut Material>(e)
        .map_err(|e| anyhow::anyhow!("the TP model's material: {e}"))?;
    m.shininess = shininess;
    Ok(())
}

/// Triangles the frame's meshes hold.
fn frame_triangles(app: &App) -> u64 {
    app.frame
        .draws
        .iter()
        .filter_map(|d| app.renderer.mesh_counts(d.mesh))
        .map(|(_, indices)| u64::from(indices / 3))
        .sum()
}

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    match run(Cli::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("bench: error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> anyhow::Result<()> {
    let started = Instant::now();
    std::fs::create_dir_all(&cli.out)
        .with_context(|| format!("cannot create {}", cli.out.display()))?;
    let pref = if cli.software {
        DevicePreference::Software
    } else {
        DevicePreference::Hardware
    };
    if let Some(bad) = cli.only.iter().find(|o| !SECTIONS.contains(&o.as_str())) {
        bail!("--only {bad}: expected some of {}", SECTIONS.join(", "));
    }
    let load_before = report::load_average();
    let cpu_at_start = report::CpuTicks::now();
    let ctx = lueur_gl::create_headless(pref).context("headless OpenGL 4.5 context")?;
    let mut options = AppOptions::default();
    if let Some(dir) = &cli.shaders {
        if !dir.is_dir() {
            bail!("--shaders {}: no such folder", dir.display());
        }
        options.shader_dir = Some(dir.clone());
    }
    let app = App::new(Arc::clone(&ctx.gl), &options)?;
    let plan = Plan::new(&cli);
    let progress = ProgressBar::new(plan.total());
    progress.set_style(
        ProgressStyle::with_template(
            "{elapsed_precise} [{bar:32}] {pos}/{len} (eta {eta}) {wide_msg}",
        )
        .map_err(|e| anyhow::anyhow!("progress template: {e}"))?
        .progress_chars("=> "),
    );
    let mut b = Bench {
        ctx,
        app,
        options,
        plan,
        progress,
        rows: Vec::new(),
        dense: Vec::new(),
        notes: Vec::new(),
    };
    b.say(format!(
        "bench: {} ({}), {} frames after {} of warm-up per configuration",
        b.ctx.driver.renderer, b.ctx.driver.version, b.plan.runs.frames, b.plan.runs.warmup
    ));
    for section in SECTIONS {
        if !b.plan.runs_section(section) {
            continue;
        }
        match section {
            "budgets" => budgets(&mut b)?,
            "window" => window(&mut b)?,
            "density" => density(&mut b)?,
            "specular" => specular(&mut b)?,
            "bump" => bump(&mut b)?,
            "tessellation" => tessellation(&mut b)?,
            "filtering" => filtering(&mut b)?,
            "msaa" => msaa(&mut b)?,
            "entities" => entities(&mut b)?,
            "resolution" => resolution(&mut b)?,
            _ => lights(&mut b)?,
        }
    }
    b.progress.finish_and_clear();

    let machine = report::Machine::probe(
        &b.ctx.driver,
        b.plan.runs,
        started.elapsed(),
        load_before,
        cpu_at_start,
    );
    let summary = report::Report {
        machine: &machine,
        rows: &b.rows,
        notes: &b.notes,
        quick: cli.quick,
        specialised_default: shader_mode_for_driver(&b.ctx.driver) == ShaderMode::Specialized,
    };
    let md = summary.markdown();
    let written = [
        ("results.md", md.clone()),
        ("results.csv", report::csv(&b.rows)),
    ];
    for (name, text) in written {
        let path = cli.out.join(name);
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    }
    let svg = cli.out.join("pareto.svg");
    plot::pareto(&svg, &b.rows)?;
    if !cli.quick && !cli.no_readme && cli.only.is_empty() && cli.shaders.is_none() {
        let readme = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("README.md");
        report::update_readme(&readme, &summary.readme_section(&cli.out))?;
        println!("bench: README section rewritten ({})", readme.display());
    }
    println!("{}", summary.budget_lines());
    println!(
        "bench: wrote {}/results.md, results.csv, pareto.svg in {:.0} s",
        cli.out.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The budget states: uniform-branching shaders (what the viewer runs),
/// then the same state with specialised shaders, whose picture must be
/// the same to an 8-bit step.
fn budgets(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    let runs = b.plan.runs;
    for state in budget_states() {
        b.app.shader_mode = ShaderMode::Uniform;
        set_state(&mut b.app, &state.keys)?;
        let cost = measure(&mut b.app, &t, runs);
        let uniform = read(&b.app, &t);
        let profile = if b.plan.profile {
            let p = profiled(&mut b.app, &t);
            if p.is_none() && b.notes.iter().all(|n| !n.contains("perf")) {
                b.notes
                    .push("No perf profile: `perf record` is missing or not allowed here.".into());
            }
            p
        } else {
            None
        };
        let triangles = if b.app.frame.terrain.is_some() {
            let (n, _) = b.app.renderer.capture_terrain(&b.app.frame)?;
            u64::from(n)
        } else {
            frame_triangles(&b.app)
        };
        let verdict = if cost.frame_ms.median <= state.budget_ms {
            "ok"
        } else {
            "over"
        };
        b.say(format!(
            "{:<34} budget {:>5.1} ms   headless {:>6.2} ms  {verdict}",
            state.name, state.budget_ms, cost.frame_ms.median
        ));
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            cost: Some(cost),
            budget_ms: Some(state.budget_ms),
            triangles: Some(triangles),
            profile,
            ..Row::new(Section::Budget, state.name, "uniform")
        });
        b.tick(state.name);

        b.app.shader_mode = ShaderMode::Specialized;
        set_state(&mut b.app, &state.keys)?;
        let cost = measure(&mut b.app, &t, runs);
        let steps = max_steps(&uniform, &read(&b.app, &t));
        let profile = if b.plan.profile {
            profiled(&mut b.app, &t)
        } else {
            None
        };
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            cost: Some(cost),
            budget_ms: Some(state.budget_ms),
            triangles: Some(triangles),
            value: Some(steps),
            profile,
            note: "largest channel difference from the uniform picture, 8-bit steps".into(),
            ..Row::new(Section::ShaderMode, state.name, "specialised")
        });
        b.tick(state.name);
        if state.keys.split_whitespace().any(|k| k == "t") {
            attribute_textures(b, &state, &t)?;
        }
    }
    // Everything after this runs in the renderer's default mode for this
    // driver, as the viewer does.
    b.app.shader_mode = shader_mode_for_driver(&b.ctx.driver);

    // The floor under every state: clear, axes, light markers, no model.
    set_state(&mut b.app, "")?;
    set_model_scale(&mut b.app, 0.0)?;
    let cost = measure(&mut b.app, &t, runs);
    set_model_scale(&mut b.app, lueur_core::scene::MODEL_SCALE)?;
    b.rows.push(Row {
        size: SIZE,
        cost: Some(cost),
        note: "clear + axes + light markers, model scaled to 0".into(),
        ..Row::new(Section::Budget, report::FLOOR, "uniform")
    });
    b.tick("floor");
    t.delete(&b.gl());
    Ok(())
}

/// What a textured state's frame owes to its textures, in the
/// renderer's default mode: the same state without the TP's discard of
/// dark texels (a different picture: the holes close), and with linear
/// instead of trilinear filtering. Measurements to explain a miss, not
/// candidate fixes.
fn attribute_textures(b: &mut Bench, state: &BudgetState, t: &Offscreen) -> anyhow::Result<()> {
    b.app.shader_mode = shader_mode_for_driver(&b.ctx.driver);
    let model = model_entity(&b.app)?;
    let cases = [
        (
            "without the discard of dark texels",
            false,
            TextureFilter::default(),
        ),
        (
            "trilinear instead of linear filtering",
            true,
            TextureFilter::Mipmapped,
        ),
    ];
    for (variant, discard, filter) in cases {
        set_state(&mut b.app, &state.keys)?;
        b.app.res.settings.texture_filter = filter;
        let set = b
            .app
            .world
            .query_one_mut::<&mut lueur_core::TextureSet>(model)
            .map_err(|e| anyhow::anyhow!("the TP model's textures: {e}"))?;
        set.discard_dark = discard;
        let cost = measure(&mut b.app, t, b.plan.runs);
        b.rows.push(Row {
            keys: state.keys.clone(),
            size: SIZE,
            cost: Some(cost),
            ..Row::new(Section::Cause, state.name, variant)
        });
        b.tick(&format!("{} {variant}", state.name));
    }
    let set = b
        .app
        .world
        .query_one_mut::<&mut lueur_core::TextureSet>(model)
        .map_err(|e| anyhow::anyhow!("the TP model's textures: {e}"))?;
    set.discard_dark = true;
    b.app.res.settings.texture_filter = TextureFilter::default();
    Ok(())
}

/// The viewer in a 900×600 window under Xvfb, vsync off: the median
/// interval between frames, which includes the swap.
fn window(b: &mut Bench) -> anyhow::Result<()> {
    let states = budget_states();
    let viewer = std::env::current_exe()
        .ok()
        .and_then(|p| p.parent().map(|d| d.join("viewer")))
        .filter(|p| p.is_file());
    let Some(viewer) = viewer else {
        b.notes.push(
            "Window numbers skipped: no viewer binary next to the bench \
             (build it with `cargo build --release --examples`)."
                .into(),
        );
        b.progress.inc(states.len() as u64);
        return Ok(());
    };
    if Command::new("xvfb-run").arg("--help").output().is_err() {
        b.notes.push(
            "Window numbers skipped: `xvfb-run` is not installed (apt-get install xvfb).".into(),
        );
        b.progress.inc(states.len() as u64);
        return Ok(());
    }
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let sources = newest_source(&root.join("src"))
        .max(newest_source(&root.join("crates")))
        .max(newest_source(&root.join("examples").join("viewer.rs")));
    let built = viewer.metadata().and_then(|m| m.modified()).ok();
    if let (Some(src), Some(built)) = (sources, built) {
        if src > built {
            b.notes.push(
                "The viewer binary is older than the sources: rebuild it with \
                 `cargo build --release --examples` before trusting the window column."
                    .into(),
            );
        }
    }
    let frames = b.plan.runs.warmup + b.plan.runs.frames + 1;
    let (w, h) = SIZE;
    let run_viewer = |keys: &str, hud: bool| -> anyhow::Result<Result<WindowTime, String>> {
        let mut cmd = Command::new("xvfb-run");
        cmd.args(["-a", "-s", "-screen 0 1280x1024x24"])
            .arg(&viewer)
            .args(["--keys", keys, "--no-vsync", "--stats"])
            .args([
                "--frames",
                &frames.to_string(),
                "--size",
                &format!("{w}x{h}"),
            ]);
        if !hud {
            cmd.arg("--no-hud");
        }
        let out = cmd
            .output()
            .with_context(|| format!("cannot run {}", viewer.display()))?;
        let stderr = String::from_utf8_lossy(&out.stderr);
        Ok(parse_viewer_stats(&stderr)
            .ok_or_else(|| stderr.lines().last().unwrap_or("no output").to_string()))
    };
    for state in &states {
        // The TP's picture alone (the panel is lueur's, not the TP's),
        // then with the panel, as the viewer starts.
        let bare = run_viewer(&state.keys, false)?;
        let hud = run_viewer(&state.keys, true)?;
        match &bare {
            Ok(t) => {
                let verdict = if t.median <= state.budget_ms {
                    "ok"
                } else {
                    "over"
                };
                b.say(format!(
                    "{:<34} budget {:>5.1} ms   window   {:>6.2} ms  {verdict}",
                    state.name, state.budget_ms, t.median
                ));
            }
            Err(e) => b.notes.push(format!(
                "Window run of `{}` gave no statistics: {e}",
                state.name
            )),
        }
        if let Some(r) = b
            .rows
            .iter_mut()
            .find(|r| r.section == Some(Section::Budget) && r.scene == state.name)
        {
            r.window = bare.ok();
            r.window_hud = hud.ok();
        }
        b.tick(state.name);
    }
    Ok(())
}

/// The newest modification time of the Rust files under `path`, tests
/// and benches left out (the viewer is not built from them).
fn newest_source(path: &std::path::Path) -> Option<std::time::SystemTime> {
    let meta = std::fs::metadata(path).ok()?;
    if meta.is_file() {
        let rust = path.extension().is_some_and(|e| e == "rs");
        return rust.then(|| meta.modified().ok()).flatten();
    }
    std::fs::read_dir(path)
        .ok()?
        .filter_map(|e| e.ok())
        .filter(|e| {
            !["target", "tests", "benches", "fuzz"].contains(&&*e.file_name().to_string_lossy())
        })
        .filter_map(|e| newest_source(&e.path()))
        .max()
}

/// Reads `frames: N  median: X ms  p95: Y ms …` from the viewer's stderr.
fn parse_viewer_stats(text: &str) -> Option<WindowTime> {
    let line = text.lines().rev().find(|l| l.contains("median:"))?;
    let field = |name: &str| -> Option<f64> {
        let rest = &line[line.find(name)? + name.len()..];
        rest.split_whitespace().next()?.parse().ok()
    };
    Some(WindowTime {
        frames: field("frames:")? as usize,
        median: field("median:")?,
        p95: field("p95:")?,
    })
}

/// Gouraud vs Phong on the sphere, the torus and the teapot from 8 to
/// 256 segments (teapot: 2 to 64 subdivisions per patch), against Phong
/// on a 1024-segment mesh (teapot 128) with 4×4 supersampling.
fn density(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    for model in [ModelKind::Sphere, ModelKind::Torus, ModelKind::Teapot] {
        let keys = format!("{} x", model_keys(model));
        let dense = b.dense_mesh(model)?;
        let original = swap_mesh(&mut b.app, model, dense)?;
        set_state(&mut b.app, &keys)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let mask = truth.interior();
        b.tick(&format!("{} ground truth", model.label()));
        for &segments in &b.plan.densities.clone() {
            let detail = MeshDetail {
                segments,
                teapot: (segments / 4).max(1),
            };
            let mesh = b
                .app
                .renderer
                .add_mesh(&model_mesh(model, detail))
                .map_err(anyhow::Error::msg)?;
            swap_mesh(&mut b.app, model, mesh)?;
            for (variant, extra) in [("gouraud", " p"), ("phong", "")] {
                set_state(&mut b.app, &format!("{keys}{extra}"))?;
                let cost = measure(&mut b.app, &t, b.plan.runs);
                let error = compare(&read(&b.app, &t), &truth.picture.rgb, &mask);
                let param = if model == ModelKind::Teapot {
                    detail.teapot
                } else {
                    segments
                };
                b.rows.push(Row {
                    param: f64::from(param),
                    keys: format!("{keys}{extra}"),
                    size: SIZE,
                    cost: Some(cost),
                    error: Some(error),
                    truth: "Phong, 1024 segments (teapot 128), 4×4 supersampled; interior pixels off occlusion edges"
                        .into(),
                    triangles: Some(frame_triangles(&b.app)),
                    note: if model == ModelKind::Teapot {
                        "subdivisions per patch".into()
                    } else {
                        "segments".into()
                    },
                    ..Row::new(Section::Density, model.label(), variant)
                });
                b.tick(&format!("{} {variant} {param}", model.label()));
            }
        }
        swap_mesh(&mut b.app, model, original)?;
    }
    t.delete(&b.gl());
    Ok(())
}

/// Phong vs Blinn on the TP sphere for a sweep of exponents: the cost of
/// each, their error against Phong specular on the dense sphere with 4×4
/// supersampling, and the Blinn exponent whose picture is nearest the
/// Phong picture (golden-section search on its logarithm).
fn specular(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    let ft = measure::float_target(&b.app, w, h)?;
    let model = ModelKind::Sphere;
    let keys = format!("{} x", model_keys(model));
    let dense = b.dense_mesh(model)?;
    for &s in &b.plan.exponents.clone() {
        let original = swap_mesh(&mut b.app, model, dense)?;
        set_state(&mut b.app, &keys)?;
        set_shininess(&mut b.app, s)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let mask = truth.interior();
        swap_mesh(&mut b.app, model, original)?;
        b.tick(&format!("specular {s} ground truth"));

        set_state(&mut b.app, &keys)?;
        let phong = render_float(&mut b.app, &ft);
        b.app.res.settings.specular = Specular::Blinn;
        let mut distance = |e: f32| -> anyhow::Result<f64> {
            set_shininess(&mut b.app, e)?;
            Ok(compare(&render_float(&mut b.app, &ft), &phong.rgb, &mask).rmse)
        };
        let (best, best_rmse) =
            golden_section((s * 0.5).ln(), (s * 16.0).ln(), b.plan.search_steps, |x| {
                distance(x.exp())
            })?;
        let best = best.exp();
        let same_rmse = distance(s)?;
        b.rows.push(Row {
            param: f64::from(s),
            size: SIZE,
            value: Some(f64::from(best)),
            error: Some(measure::ErrorStats {
                rmse: best_rmse,
                ..Default::default()
            }),
            truth: "RMSE between the Blinn and the Phong picture (same mesh, float)".into(),
            note: format!(
                "best Blinn exponent {:.0} = {:.2} × Phong's; RMSE to Phong {:.4} there, {:.4} at the same exponent",
                best,
                best / s,
                best_rmse,
                same_rmse
            ),
            ..Row::new(Section::BlinnMatch, model.label(), "blinn")
        });
        b.tick(&format!("specular {s} search"));

        for (variant, extra, exponent) in [
            ("phong", "", s),
            ("blinn, same exponent", " r", s),
            ("blinn, matched exponent", " r", best),
        ] {
            set_state(&mut b.app, &format!("{keys}{extra}"))?;
            set_shininess(&mut b.app, exponent)?;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let error = compare(&read(&b.app, &t), &truth.picture.rgb, &mask);
            b.rows.push(Row {
                param: f64::from(s),
                keys: format!("{keys}{extra}"),
                size: SIZE,
                cost: Some(cost),
                error: Some(error),
                value: Some(f64::from(exponent)),
                note: "exponent used".into(),
                truth: "Phong specular, 1024-segment sphere, 4×4 supersampled; interior pixels off occlusion edges"
                    .into(),
                ..Row::new(Section::Specular, model.label(), variant)
            });
            b.tick(&format!("specular {s} {variant}"));
        }
    }
    set_shininess(&mut b.app, Material::default().shininess)?;
    t.delete(&b.gl());
    ft.delete(&b.gl());
    Ok(())
}

/// Minimises `f` on `[lo, hi]`; returns the best point and its value.
fn golden_section(
    mut lo: f32,
    mut hi: f32,
    steps: usize,
    mut f: impl FnMut(f32) -> anyhow::Result<f64>,
) -> anyhow::Result<(f32, f64)> {
    let ratio = (5f32.sqrt() - 1.0) / 2.0;
    let mut a = hi - ratio * (hi - lo);
    let mut c = lo + ratio * (hi - lo);
    let (mut fa, mut fc) = (f(a)?, f(c)?);
    for _ in 0..steps {
        if fa < fc {
            hi = c;
            c = a;
            fc = fa;
            a = hi - ratio * (hi - lo);
            fa = f(a)?;
        } else {
            lo = a;
            a = c;
            fa = fc;
            c = lo + ratio * (hi - lo);
            fc = f(c)?;
        }
    }
    Ok(if fa < fc { (a, fa) } else { (c, fc) })
}

/// The spec's simplified bump against tangent-space mapping, for every
/// normal map on the cube and the sphere. The ground truth is the CPU
/// tangent-space reference (lueur-shading) at each pixel, from the
/// rasterised position, normal, tangent and normal texel.
fn bump(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let gl = b.gl();
    let t = target(&b.app, w, h, 0)?;
    let aov = Offscreen::new(
        &gl,
        OffscreenSpec {
            width: w,
            height: h,
            color: ColorFormat::Rgba8,
            aov: true,
            samples: 0,
        },
    )
    .map_err(anyhow::Error::msg)?;
    for &model in &b.plan.bump_models.clone() {
        for &map in &b.plan.maps.clone() {
            let keys = format!(
                "{} {} x",
                model_keys(model),
                vec!["e"; map.index()].join(" ")
            );
            set_state(&mut b.app, &format!("{keys} f2"))?;
            b.app.set_viewport(w, h);
            b.app.render(Target::Offscreen(&aov));
            let (pos, nor, tan, tex) = (
                aov.read_aov(&gl, Aov::Position),
                aov.read_aov(&gl, Aov::Normal),
                aov.read_aov(&gl, Aov::Tangent),
                aov.read_aov(&gl, Aov::TexelNormal),
            );
            let f = &b.app.frame;
            let draw = f.draws.first().context("the bump scene draws nothing")?;
            let lighting = Lighting::from_frame(f, draw.slot as usize);
            let v3 = |p: [f32; 4]| Vec3::new(p[0], p[1], p[2]);
            let mask: Vec<bool> = pos.iter().map(|p| p[3] > 0.5).collect();
            let reference: Vec<[f32; 3]> = (0..pos.len())
                .map(|i| {
                    if !mask[i] {
                        return [0.0; 3];
                    }
                    let n = if tex[i][3] > 0.5 {
                        bump_tangent_space(v3(nor[i]), v3(tan[i]), tan[i][3], v3(tex[i]))
                    } else {
                        v3(nor[i])
                    };
                    let c = lighting.shade(v3(pos[i]), n);
                    [c.x, c.y, c.z]
                })
                .collect();
            let scene = format!("{} + {}", model.label(), map.label());
            b.tick(&format!("{scene} reference"));
            for (variant, mode) in [
                ("simplified", BumpMode::Simplified),
                ("tangent-space", BumpMode::TangentSpace),
            ] {
                let k = match mode {
                    BumpMode::Simplified => keys.clone(),
                    BumpMode::TangentSpace => format!("{keys} f2"),
                };
                set_state(&mut b.app, &k)?;
                let cost = measure(&mut b.app, &t, b.plan.runs);
                let error = compare(&read(&b.app, &t), &reference, &mask);
                b.rows.push(Row {
                    keys: k,
                    size: SIZE,
                    cost: Some(cost),
                    error: Some(error),
                    truth: "CPU tangent-space reference per pixel; covered pixels".into(),
                    ..Row::new(Section::Bump, scene.clone(), variant)
                });
                b.tick(&format!("{scene} {variant}"));
            }
        }
    }
    t.delete(&gl);
    aov.delete(&gl);
    Ok(())
}

/// The height error of captured terrain vertices against the heightmap,
/// seen from the app's camera in a viewport `viewport_height` pixels high.
fn captured_height_error(
    app: &App,
    vertices: &[lueur_gl::TerrainVertex],
    map: &lueur_mesh::TextureData,
    terrain: Terrain,
    viewport_height: u32,
    grid: usize,
) -> terrain::HeightError {
    let view = terrain::TerrainView {
        half_size: terrain.half_size,
        height_scale: terrain.height_scale,
        eye: app.frame.eye,
        fovy_deg: app.res.camera.fovy_deg,
        viewport_height,
    };
    terrain::height_error(vertices, map, view, grid)
}

fn set_terrain(app: &mut App, distance_lod: bool, patches: u32) -> anyhow::Result<Terrain> {
    let e = app.scene.terrain.context("the TP scene has no terrain")?;
    let t = app
        .world
        .query_one_mut::<&mut Terrain>(e)
        .map_err(|e| anyhow::anyhow!("the terrain: {e}"))?;
    t.distance_lod = distance_lod;
    t.patches = patches;
    Ok(*t)
}

/// Tessellation levels 1 to 64 on the course's single patch, then distance
/// LOD on 8×8 patches: frame cost, triangles generated (transform
/// feedback) and the height error against the heightmap.
fn tessellation(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    let path = b.options.assets_dir.join(HEIGHTMAP_FILE);
    let map = lueur_mesh::load_texture(&path)
        .with_context(|| format!("cannot read {}", path.display()))?;
    let lod_patches = lueur_core::systems::LOD_PATCHES;
    let sweeps = [
        (false, 1, b.plan.levels.clone()),
        (true, lod_patches, b.plan.lod_levels.clone()),
    ];
    for (lod, patches, levels) in sweeps {
        let terrain = set_terrain(&mut b.app, lod, patches)?;
        let variant = if lod {
            format!("distance LOD, {patches}×{patches} patches")
        } else {
            "uniform level, 1 patch".to_string()
        };
        for level in levels {
            set_state(&mut b.app, "9 x")?;
            b.app.res.settings.tess_inner = level;
            b.app.res.settings.tess_outer = level;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let (triangles, vertices) = b.app.renderer.capture_terrain(&b.app.frame)?;
            let e = captured_height_error(&b.app, &vertices, &map, terrain, h, b.plan.terrain_grid);
            if e.uncovered > 0 {
                b.notes.push(format!(
                    "Terrain {variant} level {level}: {} of {} height samples fell between the captured triangles.",
                    e.uncovered,
                    b.plan.terrain_grid * b.plan.terrain_grid
                ));
            }
            b.rows.push(Row {
                param: f64::from(level),
                keys: "9 x".into(),
                size: SIZE,
                cost: Some(cost),
                error: Some(e.world),
                truth: format!(
                    "heightmap, bilinear, {g}×{g} samples; world units (height range {})",
                    terrain.height_scale,
                    g = b.plan.terrain_grid
                ),
                triangles: Some(u64::from(triangles)),
                value: Some(e.p99_px),
                note: "p99 of the height error projected to pixels".into(),
                ..Row::new(Section::Tessellation, "terrain", variant.clone())
            });
            b.tick(&format!("terrain {variant} {level}"));
        }
    }
    // Distance LOD at level 64 is probed, not swept: on llvmpipe one frame
    // takes over a second, and 70 of them would be a tenth of the bench.
    if !b.plan.lod_levels.contains(&64) && !b.plan.lod_levels.is_empty() {
        let terrain = set_terrain(&mut b.app, true, lod_patches)?;
        set_state(&mut b.app, "9 x")?;
        b.app.res.settings.tess_inner = 64;
        b.app.res.settings.tess_outer = 64;
        let one = measure(
            &mut b.app,
            &t,
            Runs {
                warmup: 1,
                frames: 1,
            },
        );
        let (triangles, vertices) = b.app.renderer.capture_terrain(&b.app.frame)?;
        let e = captured_height_error(&b.app, &vertices, &map, terrain, h, b.plan.terrain_grid);
        let grid = b.plan.terrain_grid * b.plan.terrain_grid;
        b.notes.push(format!(
            "Distance LOD at level 64 is left out of the sweep: it generates {triangles} triangles, \
             one frame took {:.0} ms, and the transform-feedback capture covered {:.0} % of the \
             terrain's height samples.",
            one.frame_ms.median,
            100.0 * (grid - e.uncovered) as f64 / grid as f64
        ));
    }
    set_terrain(&mut b.app, false, 1)?;
    t.delete(&b.gl());
    Ok(())
}

/// Nearest, linear and trilinear filtering of the colour textures,
/// against the same scene 4×4 supersampled with trilinear filtering at
/// the sub-sample rate; footprint pixels (dark texels are discarded, so
/// holes count).
fn filtering(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let t = target(&b.app, w, h, 0)?;
    for (scene, keys, scale) in b.plan.filter_scenes.clone() {
        set_state(&mut b.app, keys)?;
        set_model_scale(&mut b.app, scale)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let mask = truth.footprint();
        b.tick(&format!("{scene} ground truth"));
        for &filter in TextureFilter::ALL {
            set_state(&mut b.app, keys)?;
            b.app.res.settings.texture_filter = filter;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let error = compare(&read(&b.app, &t), &truth.picture.rgb, &mask);
            b.rows.push(Row {
                param: f64::from(scale),
                keys: keys.into(),
                size: SIZE,
                cost: Some(cost),
                error: Some(error),
                truth: "same scene, trilinear, 4×4 supersampled; footprint pixels".into(),
                ..Row::new(Section::Filtering, scene, filter.label())
            });
            b.tick(&format!("{scene} {}", filter.label()));
        }
    }
    b.app.res.settings.texture_filter = TextureFilter::default();
    set_model_scale(&mut b.app, lueur_core::scene::MODEL_SCALE)?;
    t.delete(&b.gl());
    Ok(())
}

/// No MSAA, 2×, 4× and 8× (as far as the driver goes), against the same
/// scene 4×4 supersampled; footprint pixels, where the edges are.
fn msaa(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let max = b.app.renderer.limits().max_samples;
    for (scene, keys) in b.plan.msaa_scenes.clone() {
        set_state(&mut b.app, keys)?;
        let truth = supersampled(&mut b.app, w, h, SUPERSAMPLING)?;
        let mask = truth.footprint();
        b.tick(&format!("{scene} ground truth"));
        let mut previous: Option<(u32, measure::Picture)> = None;
        for &samples in &b.plan.samples.clone() {
            if samples > max {
                b.notes
                    .push(format!("MSAA {samples}× skipped: the driver allows {max}."));
                b.tick(scene);
                continue;
            }
            let t = target(&b.app, w, h, samples)?;
            set_state(&mut b.app, keys)?;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            let picture = read(&b.app, &t);
            let error = compare(&picture, &truth.picture.rgb, &mask);
            if let Some((p, prev)) = &previous {
                if *p > 0 && max_steps(prev, &picture) == 0.0 {
                    b.notes.push(format!(
                        "{scene}: MSAA {p}× and {samples}× draw exactly the same picture (the driver rounds {p}× up)."
                    ));
                }
            }
            previous = Some((samples, picture));
            let variant = if samples == 0 {
                "off".to_string()
            } else {
                format!("{samples}×")
            };
            b.rows.push(Row {
                param: f64::from(samples),
                keys: keys.into(),
                size: SIZE,
                cost: Some(cost),
                error: Some(error),
                truth: "same scene, 4×4 supersampled; footprint pixels".into(),
                ..Row::new(Section::Msaa, scene, variant)
            });
            t.delete(&b.gl());
            b.tick(&format!("{scene} MSAA {samples}"));
        }
    }
    Ok(())
}

/// A fresh app on the bench's context, for the sections that add or
/// remove entities.
fn fresh_app(b: &Bench) -> anyhow::Result<App> {
    Ok(App::new(b.gl(), &b.options)?)
}

/// 1 to 10,000 cubes on a grid in place of the TP model, each with its
/// own transform and material: frame cost and the CPU per entity.
fn entities(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let mut app = fresh_app(b)?;
    let t = target(&app, w, h, 0)?;
    app.world
        .despawn(model_entity(&app)?)
        .map_err(|e| anyhow::anyhow!("the TP model: {e}"))?;
    let cube = app.res.catalog.as_ref().context("the TP catalog")?.meshes[0];
    for &n in &b.plan.entities.clone() {
        let side = (n as f32).sqrt().ceil().max(1.0);
        let spacing = 16.0 / side;
        let spawned: Vec<hecs::Entity> = (0..n)
            .map(|i| {
                let (x, z) = ((i as f32 % side), (i as f32 / side).floor());
                let hue = i as f32 / n as f32;
                app.world.spawn((
                    cube,
                    Transform {
                        translation: Vec3::new(
                            (x + 0.5 - side / 2.0) * spacing,
                            0.0,
                            (z + 0.5 - side / 2.0) * spacing,
                        ),
                        rotation: Quat::from_rotation_y(hue * 6.0),
                        scale: Vec3::splat(0.35 * spacing),
                    },
                    Material {
                        diffuse: Vec4::new(hue, 1.0 - hue, 0.5 + 0.5 * hue, 1.0),
                        shininess: 10.0 + 100.0 * hue,
                        ..Material::default()
                    },
                ))
            })
            .collect();
        set_state(&mut app, "x")?;
        let cost = measure(&mut app, &t, b.plan.runs);
        b.rows.push(Row {
            param: n as f64,
            keys: "x".into(),
            size: SIZE,
            cost: Some(cost),
            triangles: Some(frame_triangles(&app)),
            ..Row::new(Section::Entities, "cube grid", format!("{n} entities"))
        });
        for e in spawned {
            app.world
                .despawn(e)
                .map_err(|e| anyhow::anyhow!("a grid cube: {e}"))?;
        }
        b.tick(&format!("{n} entities"));
    }
    t.delete(&b.gl());
    Ok(())
}

/// The Phong cube and the torus with spots from 256² to 1920×1080.
fn resolution(b: &mut Bench) -> anyhow::Result<()> {
    for (scene, keys) in [("Phong cube", ""), ("torus Phong + spots", "m y")] {
        for &(w, h) in &b.plan.resolutions.clone() {
            let t = target(&b.app, w, h, 0)?;
            set_state(&mut b.app, keys)?;
            let cost = measure(&mut b.app, &t, b.plan.runs);
            b.rows.push(Row {
                param: f64::from(w * h),
                keys: keys.into(),
                size: (w, h),
                cost: Some(cost),
                ..Row::new(Section::Resolution, scene, format!("{w}×{h}"))
            });
            t.delete(&b.gl());
            b.tick(&format!("{scene} {w}×{h}"));
        }
    }
    Ok(())
}

/// The Phong sphere lit by 1 to 8 point lights (the shader's
/// `NB_LUMIERES`), the TP's three repeated around the vertical axis.
fn lights(b: &mut Bench) -> anyhow::Result<()> {
    let (w, h) = SIZE;
    let mut app = fresh_app(b)?;
    let t = target(&app, w, h, 0)?;
    let base = lueur_core::scene::tp_lights();
    for &n in &b.plan.lights.clone() {
        if n == 0 || n > lueur_core::MAX_LIGHTS {
            bail!(
                "{n} lights: the shaders take 1 to {}",
                lueur_core::MAX_LIGHTS
            );
        }
        let old: Vec<hecs::Entity> = app
            .world
            .query::<(hecs::Entity, &Light)>()
            .iter()
            .map(|(e, _)| e)
            .collect();
        for e in old {
            app.world
                .despawn(e)
                .map_err(|e| anyhow::anyhow!("a light: {e}"))?;
        }
        for i in 0..n {
            let (mut light, spot) = base[i % 3];
            let turn = Quat::from_rotation_y((i / 3) as f32 * 2.1);
            light.position = (turn * light.position.truncate()).extend(1.0);
            app.world.spawn((
                light,
                Spot {
                    direction: turn * spot.direction,
                    ..spot
                },
            ));
        }
        set_state(&mut app, "m m x")?;
        let cost = measure(&mut app, &t, b.plan.runs);
        b.rows.push(Row {
            param: n as f64,
            keys: "m m x".into(),
            size: SIZE,
            cost: Some(cost),
            ..Row::new(Section::Lights, "Phong sphere", format!("{n} lights"))
        });
        b.tick(&format!("{n} lights"));
    }
    t.delete(&b.gl());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viewer_statistics_parse() {
        let t = parse_viewer_stats(
            "warning: x\nframes: 69  median: 12.964 ms  p95: 25.869 ms  max: 43.888 ms\n",
        )
        .unwrap();
        assert_eq!(t.frames, 69);
        assert!((t.median - 12.964).abs() < 1e-9 && (t.p95 - 25.869).abs() < 1e-9);
        assert!(parse_viewer_stats("viewer: error: no display").is_none());
    }

    #[test]
    fn golden_section_finds_a_parabola_minimum() {
        let (x, fx) =
            golden_section(0.0, 4.0, 30, |x| Ok(f64::from((x - 1.3) * (x - 1.3)))).unwrap();
        assert!((x - 1.3).abs() < 1e-3 && fx < 1e-6);
    }

    #[test]
    fn budget_keys_reach_the_levels() {
        let states = budget_states();
        let t32 = states
            .iter()
            .find(|s| s.name == "terrain level 32")
            .unwrap();
        assert_eq!(
            t32.keys.split_whitespace().filter(|k| *k == "u").count(),
            24
        );
        assert_eq!(model_keys(ModelKind::Teapot), "m m m");
    }
}
