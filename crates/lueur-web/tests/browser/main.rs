//! The web viewer in a real browser: headless Chromium loads the page
//! built by `web/build.sh` from a loopback server, with a key script in
//! its address, and the 3-D view it draws after the script is compared
//! with the native headless render of the same keys (llvmpipe through
//! EGL). The page's picture is read back from its canvas before the panel
//! is drawn, so the two pictures hold the same pixels of the same state.
//!
//! These tests need the built folder and Chromium, so they are ignored by
//! `cargo test`; `.ci/run` builds the folder and runs them:
//! `cargo test -p lueur-web --test browser -- --ignored`. `LUEUR_WEB_DIR`
//! names another built folder, `CHROMIUM` another browser. A failing
//! comparison writes `NAME-actual.png` (the browser's), `-expected.png`
//! (the native render's) and `-diff.png` under `target/browser-tests/`.

mod chromium;
mod serve;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use lueur::app::{App, AppOptions, SceneSource};
use lueur::picture::{Expected, Limits, Picture, STEP, write_pngs};
use lueur::script::{Terms, parse_script, play_script};
use lueur_gl::{DevicePreference, Offscreen, OffscreenSpec, Target};

use crate::chromium::Report;
use crate::serve::Server;

/// The canvas and the native target, in pixels.
const SIZE: (u32, u32) = (320, 240);

/// Seconds per frame on both sides, as `--dt` and `dt=`.
const DT: f64 = 0.016;

/// Virtual time the page gets to start, fetch the TP's files, run the key
/// script and say it is ready. With `frames=` the page then stops
/// drawing, and an idle page's virtual time runs out at once: a generous
/// budget costs nothing once the page is done.
const BUDGET_MS: u32 = 30_000;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn web_dir() -> PathBuf {
    std::env::var_os("LUEUR_WEB_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace().join("target/web"))
}

fn output_dir() -> PathBuf {
    workspace().join("target/browser-tests")
}

/// The page's folder served, or why there is none.
fn serve() -> Server {
    let dir = web_dir();
    assert!(
        dir.join("index.html").is_file() && dir.join("lueur_web_bg.wasm").is_file(),
        "{} holds no web build: run web/build.sh first",
        dir.display()
    );
    Server::start(dir).expect("a loopback port to serve the page on")
}

/// The page at `size`, without the panel, stepping `DT` per frame, with
/// `keys` (in the query string, spaces as `+`) on `scene` (a path relative
/// to the page, the TP scene without), drawing the frames it needs to say
/// it is ready and no more.
fn page_query(keys: &str, scene: Option<&str>) -> String {
    let (w, h) = SIZE;
    let scene = scene.map(|s| format!("&scene={s}")).unwrap_or_default();
    format!(
        "index.html?size={w}x{h}&hud=0&dt={DT}&frames=3{scene}&keys={}",
        keys.replace(' ', "+")
    )
}

/// Loads the page; a page that does not get ready fails the test with
/// what it and the browser said.
fn load_ready(server: &Server, name: &str, query: &str) -> Picture {
    let (w, h) = SIZE;
    let url = server.url(query);
    let report = chromium::load(&url, w + 40, h + 40, BUDGET_MS).unwrap_or_else(|e| panic!("{e}"));
    let Report {
        status,
        error,
        messages,
        picture,
        console,
        ..
    } = report;
    let Some(png) = picture.filter(|_| status == "ready") else {
        panic!(
            "{name}: {url} is not ready (status `{status}`)\nerror: {error}\nmessages: {messages}\nconsole:\n{console}"
        );
    };
    let picture = image::load_from_memory(&png)
        .unwrap_or_else(|e| panic!("{name}: the page's picture is no PNG: {e}"))
        .to_rgba8();
    Picture::from_rgba8(picture.width(), picture.height(), picture.as_raw())
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

/// What the native headless viewer draws after `keys` on `scene` (a path
/// under the source tree, as the page has it under its folder), as
/// `lueur --headless --size 320x240 --dt 0.016 [--scene SCENE] --keys KEYS`
/// does.
fn native(gl: &Arc<glow::Context>, keys: &str, scene: Option<&str>) -> Picture {
    let options = AppOptions {
        scene: scene.map(|s| SceneSource::File(workspace().join(s))),
        ..AppOptions::default()
    };
    let mut app = App::new(Arc::clone(gl), &options).expect("the app starts");
    let (w, h) = SIZE;
    app.set_viewport(w, h);
    let script = parse_script(keys, DT, &Terms::CLI).expect("the key script");
    play_script(&mut app, script, DT);
    let target = Offscreen::new(gl, OffscreenSpec::rgba8(w, h)).expect("an offscreen target");
    // The frame the page draws after its script.
    app.frame(DT, Some(Target::Offscreen(&target)));
    let pixels = target.read_rgba8(gl);
    target.delete(gl);
    Picture::from_rgba8(w, h, &pixels).expect("a whole frame")
}

/// The bounds of a page against the native render. Both run the same
/// shaders on the same state; what differs is the rasteriser (SwiftShader
/// against llvmpipe): the float rounding of the lighting (a step here and
/// there), texture filtering's weights (a step or two inside textured and
/// bumped areas) and which pixels an edge's or a line's sub-pixel
/// rounding covers (a few dozen pixels along silhouettes and the axes,
/// where the error is up to the whole contrast). Measured: at most 0.7 %
/// of the pixels beyond 4 steps (bump), a mean of 0.14 steps and a p99 of
/// 2 steps (Earth, bump).
const LIMITS: Limits = Limits {
    tolerance: 4.0 * STEP,
    // The pixels an edge gives to the other side: a 320×240 frame's
    // silhouettes and lines cover about 1.5 % of it.
    max_beyond_fraction: 0.015,
    // Rounding and filtering over every pixel, plus the swapped edge
    // pixels: a third of a step on average.
    max_mean: 0.33 / 255.0,
    // Rounding and filtering alone, as the edge pixels are under 1 %.
    max_p99: 3.0 / 255.0,
    max_error: f64::INFINITY,
    // Every pixel of the frame is compared.
    min_pixels: (SIZE.0 * SIZE.1 - 1) as usize,
};

/// The states of the issue, by the keys that reach them from the TP's
/// start: the default cube, Gouraud, Blinn, the Earth slid (time runs
/// half a second, then stops so that the frames after the script do
/// not slide it further), bump mapping, both spot styles, the terrain at
/// levels 8 (its start) and 32 (the browser's from the grid, the native
/// one from the tessellation shaders), sRGB-correct lighting, and the
/// camera moved by held keys.
fn cases() -> Vec<(&'static str, String)> {
    let up_to_32 = vec!["u"; 24].join(" ");
    vec![
        ("cube", String::new()),
        ("gouraud", "p".into()),
        ("blinn", "r".into()),
        ("earth-slid", "t a wait:0.5 a".into()),
        ("bump", "e".into()),
        ("spots-opengl", "y".into()),
        ("spots-direct3d", "y d".into()),
        ("terrain-8", "9".into()),
        ("terrain-32", format!("9 {up_to_32}")),
        ("srgb-bump", "f6 e".into()),
        ("camera", "left:0.25 up:0.1 plus:0.2".into()),
    ]
}

/// A comparison's failure line, with the PNGs written for it.
fn failure(name: &str, broken: &[String], actual: &Picture, expected: &Expected) -> String {
    let written = write_pngs(&output_dir(), name, actual, expected)
        .map(|w| format!("{}", w.diff.display()))
        .unwrap_or_else(|e| format!("cannot write the PNGs: {e}"));
    format!("{name}: {} ({written})", broken.join("; "))
}

#[test]
#[ignore = "needs the web build (web/build.sh) and Chromium; .ci/run runs it"]
fn the_page_draws_what_the_native_viewer_draws() {
    let server = serve();
    let limits = LIMITS;
    let ctx = lueur_gl::create_headless(DevicePreference::Software)
        .expect("a headless OpenGL context (Mesa llvmpipe)");
    let start = Expected::all(&native(&ctx.gl, "", None));
    let mut failures = Vec::new();
    for (name, keys) in cases() {
        let native = native(&ctx.gl, &keys, None);
        let expected = Expected::all(&native);
        let actual = load_ready(&server, name, &page_query(&keys, None));
        let c = limits
            .compare(&actual, &expected)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        // A page that ignored its keys would draw the start: it must be
        // several times nearer the state its keys reach than the start.
        let from_start = limits.compare(&actual, &start).expect("same size");
        println!(
            "{name} (`{keys}`): {c}; from the start: mean {:.2} steps",
            from_start.error.mean * 255.0
        );
        if !keys.is_empty() && from_start.error.mean < 4.0 * c.error.mean {
            failures.push(format!(
                "{name}: the page is about as near the start as the state of `{keys}`: {from_start}"
            ));
        }
        let broken = limits.violations(&c);
        if !broken.is_empty() {
            failures.push(failure(name, &broken, &actual, &expected));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "needs the web build (web/build.sh) and Chromium; .ci/run runs it"]
fn scene_files_from_the_server_draw_what_they_draw_natively() {
    let server = serve();
    let ctx = lueur_gl::create_headless(DevicePreference::Software)
        .expect("a headless OpenGL context (Mesa llvmpipe)");
    let mut failures = Vec::new();
    // The Earth's two textures blended by the sun; the gallery's OBJ, its
    // MTL and their textures, which the page fetches round after round.
    for (name, scene) in [
        ("scene-earth", "assets/scenes/earth.ron"),
        ("scene-gallery", "assets/scenes/gallery.ron"),
    ] {
        let expected = Expected::all(&native(&ctx.gl, "", Some(scene)));
        let actual = load_ready(&server, name, &page_query("", Some(scene)));
        let c = LIMITS
            .compare(&actual, &expected)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        println!("{name} ({scene}): {c}");
        let broken = LIMITS.violations(&c);
        if !broken.is_empty() {
            failures.push(failure(name, &broken, &actual, &expected));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "needs the web build (web/build.sh) and Chromium; .ci/run runs it"]
fn a_page_that_cannot_start_says_why() {
    let server = serve();
    let (w, h) = SIZE;
    let url = server.url(&page_query("m zz", None));
    let report = chromium::load(&url, w + 40, h + 40, BUDGET_MS).unwrap_or_else(|e| panic!("{e}"));
    println!("{url}: {report:?}");
    assert_eq!(report.status, "error", "{report:?}");
    assert!(report.error.contains("zz"), "{report:?}");
    assert!(report.picture.is_none());
}

#[test]
#[ignore = "needs the web build (web/build.sh) and Chromium; .ci/run runs it"]
fn a_missing_scene_is_named_and_the_tp_scene_shown() {
    let server = serve();
    let query = "index.html?size=160x120&hud=0&frames=3&scene=assets/scenes/no-such-scene.ron";
    let url = server.url(query);
    let report = chromium::load(&url, 200, 160, BUDGET_MS).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(report.status, "ready", "{report:?}");
    assert!(
        report.messages.contains("no-such-scene.ron"),
        "{:?}",
        report.messages
    );
    assert!(report.picture.is_some());
}

#[test]
#[ignore = "needs the web build (web/build.sh) and Chromium; .ci/run runs it"]
fn v_fetches_the_shaders_from_the_server_again() {
    let server = serve();
    // The fetch lands a few frames after the script: the page draws 30.
    let url = server.url("index.html?size=160x120&hud=0&frames=30&keys=v");
    let report = chromium::load(&url, 200, 160, BUDGET_MS).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(report.status, "ready", "{report:?}");
    assert!(
        report.messages.contains("shaders reloaded"),
        "{:?}\n{}",
        report.messages,
        report.console
    );
}

/// A hostile value for each query parameter the page takes (the other
/// hostile values, read without the browser, are the native tests' of
/// `lueur_web::query` and of the key scripts in the page's terms; here
/// each way a value reaches the page once, to show the page says it): the
/// parameter, its value as written in the address, the value the page
/// reads (percent-decoded; bytes that are not UTF-8 become U+FFFD), a
/// word of the reason, and whether the TP scene is still drawn (a scene
/// that fails leaves it; a wrong option stops the page). Path climbing,
/// absolute paths and other schemes, a JPEG where text is read, missing
/// files, empty values, huge and non-finite numbers, garbage for the words
/// of a choice, Latin-1 bytes (`%E9`, é) and percent-encoded junk.
#[rustfmt::skip]
const HOSTILE: &[(&str, &str, &str, &str, bool)] = &[
    ("scene", "../../../../etc/passwd", "../../../../etc/passwd", "HTTP 404", true),
    ("scene", "file:///etc/passwd", "file:///etc/passwd", "Failed to fetch", true),
    ("scene", "assets/textures/earth-day.jpg", "assets/textures/earth-day.jpg", "not UTF-8 text", true),
    ("scene", "%E9t%E9.ron", "\u{fffd}t\u{fffd}.ron", "HTTP 404", true),
    ("obj", "assets/textures/earth-day.jpg", "assets/textures/earth-day.jpg", "not valid UTF-8 text", true),
    ("obj", "../../../models/x.obj", "../../../models/x.obj", "HTTP 404", true),
    ("keys", "zz", "zz", "unknown key", false),
    ("size", "99999x99999", "99999x99999", "from 1 to 16384", false),
    ("hud", "maybe", "maybe", "expected 0 or 1", false),
    ("dt", "1e300", "1e300", "from 0 to 1e9", false),
    ("frames", "0", "0", "count of frames", false),
    ("shader-mode", "fast", "fast", "uniform or specialized", false),
    ("assets", "..", "", "unknown parameter", false),
];

#[test]
#[ignore = "needs the web build (web/build.sh) and Chromium; .ci/run runs it"]
fn every_bad_parameter_is_named_in_the_page_with_its_reason() {
    let server = serve();
    let names: Vec<&str> = HOSTILE.iter().map(|h| h.0).collect();
    for p in lueur_web::query::PARAMETERS {
        assert!(names.contains(p), "no hostile value for `{p}`");
    }
    let mut failures = Vec::new();
    for &(parameter, written, read, reason, draws) in HOSTILE {
        let query = format!("index.html?size=64x48&hud=0&frames=3&{parameter}={written}");
        let url = server.url(&query);
        let report = chromium::load(&url, 200, 160, BUDGET_MS).unwrap_or_else(|e| panic!("{e}"));
        let shown = &report.shown;
        println!("{query}\n    {} | {shown}", report.status);
        let named = format!("{parameter}=");
        let mut wrong = Vec::new();
        if !shown.contains(&named) || !shown.contains(read) {
            wrong.push(format!(
                "does not name `{named}` and `{}`",
                read.escape_debug()
            ));
        }
        if !shown.contains(reason) {
            wrong.push(format!("does not say `{reason}`"));
        }
        // The page's own terms: a command-line option is no help here (the
        // value itself is the user's, and may hold anything).
        if shown.replace(read, "").contains("--") {
            wrong.push("names a command-line option".into());
        }
        let status = if draws { "ready" } else { "error" };
        if report.status != status {
            wrong.push(format!("status `{}`, not `{status}`", report.status));
        }
        if !wrong.is_empty() {
            failures.push(format!(
                "{query}: the page shows `{shown}`: {}\n    messages: {}\n    console: {}",
                wrong.join("; "),
                report.messages,
                report
                    .console
                    .lines()
                    .take(5)
                    .collect::<Vec<_>>()
                    .join(" / ")
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
