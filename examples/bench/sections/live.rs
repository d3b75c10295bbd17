//! The viewer's live check (`lueur::live`): how long after a save the
//! verdicts of the view on screen are back, for a view of each part of
//! the TP, on lueur's own course set. The worker has its own context, as
//! in the viewer; here no frame is drawn meanwhile, so a window that
//! draws while it grades shares the cores with it and waits longer.

use std::time::{Duration, Instant};

use lueur::live::{LiveCheck, shown_requirements};
use lueur_core::settings::{
    ColorTexture, Illumination, ModelKind, NormalTexture, Settings, Specular,
};

use crate::context::Bench;

/// The views timed, with the rounds each.
pub const VIEWS: usize = 6;
const ROUNDS: usize = 3;

fn views() -> [(&'static str, Settings); VIEWS] {
    let with = |f: fn(&mut Settings)| {
        let mut s = Settings::default();
        f(&mut s);
        s
    };
    [
        ("Phong cube", Settings::default()),
        (
            "Gouraud Blinn sphere",
            with(|s| {
                s.illumination = Illumination::Gouraud;
                s.specular = Specular::Blinn;
                s.model = ModelKind::Sphere;
            }),
        ),
        (
            "checkerboard cube",
            with(|s| s.color_texture = ColorTexture::Checkerboard),
        ),
        (
            "Earth + bubbles",
            with(|s| {
                s.color_texture = ColorTexture::Earth;
                s.normal_texture = NormalTexture::Bubbles;
            }),
        ),
        (
            "spots torus",
            with(|s| {
                s.spots = true;
                s.model = ModelKind::Torus;
            }),
        ),
        ("terrain", with(|s| s.show_terrain = true)),
    ]
}

/// Times each view's verdicts after a save: the median of the rounds.
pub fn live(b: &mut Bench) -> anyhow::Result<()> {
    let dir = lueur::assets::default_shader_dir().join("course");
    let mut check = LiveCheck::start(dir, b.options.assets_dir.clone());
    let mut cells = Vec::new();
    for (name, settings) in views() {
        let mut secs = Vec::new();
        for _ in 0..ROUNDS {
            check.saved();
            let start = Instant::now();
            while check.view(&settings, false).checking {
                anyhow::ensure!(
                    start.elapsed() < Duration::from_secs(600),
                    "live check: no verdict for {name} in 10 minutes"
                );
                std::thread::sleep(Duration::from_millis(2));
            }
            secs.push(start.elapsed().as_secs_f64());
        }
        secs.sort_by(f64::total_cmp);
        let labels: Vec<&str> = shown_requirements(&settings, false)
            .iter()
            .map(|r| r.label())
            .collect();
        cells.push(format!(
            "{name} ({}) {:.2} s",
            labels.join(", "),
            secs[secs.len() / 2]
        ));
        b.tick(name);
    }
    b.notes.push(format!(
        "Live check (F9's panel, `--course-shaders`): a view's verdicts after a save, median of {ROUNDS}, on lueur's course set at the grader's 160-pixel pictures: {}. The worker grades off the frame; the rest of the requirements follow one by one.",
        cells.join("; ")
    ));
    Ok(())
}
