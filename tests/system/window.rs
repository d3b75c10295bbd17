//! The viewer in a real window, on a private Xvfb display: keys typed
//! with xdotool change the picture as they say, F12 writes screenshots,
//! a resize changes the framebuffer, and `q` quits. It needs Xvfb and
//! xdotool, so it is ignored by a plain `cargo test` (reported as
//! ignored, not passed) and run by `cargo test --test system -- --ignored`,
//! which `.ci/run` does after installing them; there a missing Xvfb fails
//! the test.

use std::path::Path;
use std::time::Duration;

use crate::xwindow::{Xvfb, pngs, wait_exit, wait_until};

/// Types `keys` into the focused viewer, lets a few frames go by, and
/// returns the screenshot F12 then writes into `dir`.
pub fn press_and_capture(x: &Xvfb, dir: &Path, keys: &[&str]) -> image::RgbaImage {
    let before = pngs(dir).len();
    for k in keys {
        x.xdotool(&["key", k]);
        std::thread::sleep(Duration::from_millis(150));
    }
    // Let a few frames go by, then capture.
    std::thread::sleep(Duration::from_millis(400));
    x.xdotool(&["key", "F12"]);
    let shot = wait_until(Duration::from_secs(60), || pngs(dir).len() > before);
    assert!(shot, "F12 wrote no screenshot");
    let path = pngs(dir)
        .into_iter()
        .max_by_key(|p| std::fs::metadata(p).and_then(|m| m.modified()).ok())
        .unwrap();
    std::thread::sleep(Duration::from_millis(200));
    image::open(&path)
        .expect("the screenshot is a PNG")
        .to_rgba8()
}

#[test]
#[ignore = "needs Xvfb and xdotool: cargo test --test system -- --ignored"]
fn keys_typed_in_a_real_window_change_the_picture() {
    let x = Xvfb::start("800x600x24");
    let dir = std::env::temp_dir().join(format!("lueur-window-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let args = ["--size", "400x300", "--keys", "x", "--dt", "0.016"];
    let (mut viewer, window) = x.open_viewer(&dir, &args, (390, 290));

    let phong = press_and_capture(&x, &dir, &[]);
    assert_eq!(phong.dimensions(), (400, 300));
    let gouraud = press_and_capture(&x, &dir, &["p"]);
    let background = |p: &image::Rgba<u8>| p.0[..3].iter().all(|&c| c.abs_diff(51) <= 2);
    let covered = phong.pixels().filter(|p| !background(p)).count();
    assert!(covered > 10_000, "the model covers {covered} pixels");
    let changed = phong
        .pixels()
        .zip(gouraud.pixels())
        .filter(|(a, b)| (0..3).any(|i| a.0[i].abs_diff(b.0[i]) > 12))
        .count();
    assert!(
        changed > covered / 50,
        "Gouraud → Phong changed only {changed} of {covered} pixels"
    );
    // Phong's highlight on the cube is brighter than anything Gouraud draws there.
    let brightest = |img: &image::RgbaImage| img.pixels().map(|p| p.0[1]).max().unwrap_or(0);
    assert!(
        brightest(&phong) > brightest(&gouraud),
        "{} vs {}",
        brightest(&phong),
        brightest(&gouraud)
    );

    // F6: sRGB-correct lighting through the window's sRGB framebuffer
    // (or the shaders): the partly lit model comes out lighter.
    let srgb = press_and_capture(&x, &dir, &["F6"]);
    let lightness = |img: &image::RgbaImage| -> u64 {
        img.pixels()
            .filter(|p| !background(p))
            .map(|p| p.0[..3].iter().map(|&c| u64::from(c)).sum::<u64>())
            .sum()
    };
    assert!(
        lightness(&srgb) > lightness(&gouraud) * 11 / 10,
        "sRGB-correct lighting did not lighten the model: {} vs {}",
        lightness(&srgb),
        lightness(&gouraud)
    );
    // A held arrow orbits the camera; `0` brings it back.
    x.xdotool(&["keydown", "Right"]);
    std::thread::sleep(Duration::from_millis(500));
    x.xdotool(&["keyup", "Right"]);
    let orbited = press_and_capture(&x, &dir, &[]);
    let differ = |a: &image::RgbaImage, b: &image::RgbaImage| {
        a.pixels()
            .zip(b.pixels())
            .filter(|(x, y)| (0..3).any(|i| x.0[i].abs_diff(y.0[i]) > 12))
            .count()
    };
    assert!(
        differ(&orbited, &srgb) > covered / 10,
        "holding → changed only {} pixels",
        differ(&orbited, &srgb)
    );
    let back = press_and_capture(&x, &dir, &["0", "F6"]);
    assert_eq!(differ(&back, &gouraud), 0, "`0` did not restore the camera");

    // A resize reaches the framebuffer.
    x.xdotool(&["windowsize", &window, "320", "320"]);
    std::thread::sleep(Duration::from_millis(300));
    let resized = press_and_capture(&x, &dir, &[]);
    assert_eq!(resized.dimensions(), (320, 320));

    // `q` quits cleanly.
    x.xdotool(&["key", "q"]);
    let status = wait_exit(&mut viewer, Duration::from_secs(60)).expect("`q` quits");
    assert!(status.success(), "exit status {status}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
#[ignore = "needs Xvfb and xdotool: cargo test --test system -- --ignored"]
fn msaa_in_a_real_window_smooths_the_outline_and_f8_turns_it_off() {
    let x = Xvfb::start("800x600x24");
    let dir = std::env::temp_dir().join(format!("lueur-window-msaa-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let args = [
        "--size", "400x300", "--keys", "x", "--no-hud", "--msaa", "4",
    ];
    let (mut viewer, _window) = x.open_viewer(&dir, &args, (390, 290));

    let smooth = press_and_capture(&x, &dir, &[]);
    // 4× → off.
    let plain = press_and_capture(&x, &dir, &["F8"]);
    let background = |p: &image::Rgba<u8>| p.0[..3].iter().all(|&c| c.abs_diff(51) <= 2);
    let covered = plain.pixels().filter(|p| !background(p)).count();
    assert!(covered > 10_000, "the cube covers {covered} pixels");
    // Only pixels the outline or a face's edge crosses change, and they
    // do: a thin band, not the faces.
    let changed = smooth
        .pixels()
        .zip(plain.pixels())
        .filter(|(a, b)| (0..3).any(|i| a.0[i].abs_diff(b.0[i]) > 8))
        .count();
    assert!(
        changed > 200 && changed < covered / 10,
        "MSAA changed {changed} of {covered} covered pixels"
    );
    // Every pixel that changed lies on an edge of the single-sampled
    // picture: a neighbour differs from it by more than the change.
    let (w, h) = plain.dimensions();
    let on_edge = |x: u32, y: u32| {
        let p = plain.get_pixel(x, y);
        (y.saturating_sub(1)..=(y + 1).min(h - 1)).any(|j| {
            (x.saturating_sub(1)..=(x + 1).min(w - 1)).any(|i| {
                let q = plain.get_pixel(i, j);
                (0..3).any(|c| p.0[c].abs_diff(q.0[c]) > 8)
            })
        })
    };
    let off_edge = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let (a, b) = (smooth.get_pixel(x, y), plain.get_pixel(x, y));
            (0..3).any(|i| a.0[i].abs_diff(b.0[i]) > 8) && !on_edge(x, y)
        })
        .count();
    assert_eq!(off_edge, 0, "MSAA changed pixels away from every edge");
    // And it is the 4× shot that is smooth: an aliased outline jumps from
    // the background to the face in one pixel, a resolved one in steps,
    // so the squared differences between neighbours add up to less.
    let roughness = |img: &image::RgbaImage| -> u64 {
        (0..h)
            .flat_map(|y| (1..w).map(move |x| (x, y)))
            .map(|(x, y)| {
                let (a, b) = (img.get_pixel(x - 1, y), img.get_pixel(x, y));
                (0..3)
                    .map(|c| u64::from(a.0[c].abs_diff(b.0[c])).pow(2))
                    .sum::<u64>()
            })
            .sum()
    };
    assert!(
        10 * roughness(&smooth) < 9 * roughness(&plain),
        "4×: {}, off: {}",
        roughness(&smooth),
        roughness(&plain)
    );

    x.xdotool(&["key", "q"]);
    let status = wait_exit(&mut viewer, Duration::from_secs(60)).expect("`q` quits");
    assert!(status.success(), "exit status {status}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
#[ignore = "needs Xvfb and xdotool: cargo test --test system -- --ignored"]
fn a_frame_over_a_second_says_so_naming_its_program() {
    let x = Xvfb::start("800x600x24");
    let dir = std::env::temp_dir().join(format!("lueur-window-slow-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in lueur_gl::renderer::course::COURSE_FILES {
        let from = lueur::assets::default_shader_dir().join("course").join(f);
        std::fs::copy(from, dir.join(f)).unwrap();
    }
    // The first frame is Phong's; `p` makes the next one build Gouraud's,
    // slow to compile.
    crate::course::slow_shader(&dir, "gouraud.fragments.glsl", 2048);
    let out = std::process::Command::new(crate::viewer_cli::viewer_binary())
        .args(["--size", "200x150", "--keys", "p", "--frames", "3"])
        .args(["--course-shaders", dir.to_str().unwrap()])
        .env("DISPLAY", &x.display)
        .env("MESA_SHADER_CACHE_DISABLE", "true")
        .output()
        .expect("the viewer runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let program = dir.join("gouraud.fragments.glsl");
    assert!(
        err.contains("a frame took")
            && err.contains("the course's gouraud program")
            && err.contains(program.to_str().unwrap()),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
#[ignore = "needs Xvfb and xdotool: cargo test --test system -- --ignored"]
fn a_saved_course_file_changes_the_panel_s_verdict_and_back() {
    let x = Xvfb::start("800x600x24");
    let dir = std::env::temp_dir().join(format!("lueur-window-live-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let course = dir.join("tp3");
    std::fs::create_dir_all(&course).unwrap();
    for f in lueur_gl::renderer::course::COURSE_FILES {
        let from = lueur::assets::default_shader_dir().join("course").join(f);
        std::fs::copy(from, course.join(f)).unwrap();
    }
    let log = dir.join("stderr.txt");
    let (mut viewer, _window) = x.open_viewer_logged(
        &dir,
        &[
            "--size",
            "640x480",
            "--keys",
            "r",
            "--course-shaders",
            course.to_str().unwrap(),
        ],
        (320, 240),
        std::process::Stdio::from(std::fs::File::create(&log).unwrap()),
    );
    let said = || std::fs::read_to_string(&log).unwrap_or_default();
    let pass = "check: E3 Phong and Blinn specular — pass: matches the reference";
    let slip = "check: E3 Phong and Blinn specular — partial: Blinn's highlight in the phong program: Blinn's half vector is normalize(L − O), not normalize(L + O)";
    let within = Duration::from_secs(300);
    assert!(wait_until(within, || said().contains(pass)), "{}", said());
    // The student slips on the half vector's sign and saves.
    let p = course.join("phong.fragments.glsl");
    let good = std::fs::read_to_string(&p).unwrap();
    std::fs::write(&p, good.replace("unitaire(L + O, N)", "unitaire(L - O, N)")).unwrap();
    assert!(wait_until(within, || said().contains(slip)), "{}", said());
    // Put back, the sentence is the pass again, after the mistake's.
    std::fs::write(&p, &good).unwrap();
    let back = || {
        let s = said();
        s.find(slip).is_some_and(|i| s[i..].contains(pass))
    };
    assert!(wait_until(within, back), "{}", said());
    x.xdotool(&["key", "q"]);
    assert!(wait_exit(&mut viewer, Duration::from_secs(60)).is_some());
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
#[ignore = "needs Xvfb and xdotool: cargo test --test system -- --ignored"]
fn out_in_a_window_writes_the_last_frame_s_view_as_headless_draws_it() {
    use lueur::picture::{Expected, Limits, Picture, STEP};

    let x = Xvfb::start("800x600x24");
    let dir = std::env::temp_dir().join(format!("lueur-window-out-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = |headless: bool, keys: &str, png: &str| {
        let mut c = std::process::Command::new(crate::viewer_cli::viewer_binary());
        if headless {
            c.arg("--headless");
        }
        let out = c
            .args(["--size", "320x240", "--dt", "0.016", "--frames", "5"])
            .args(["--keys", keys, "--out"])
            .arg(dir.join(png))
            .env("DISPLAY", &x.display)
            .output()
            .expect("the viewer starts");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        Picture::load(&dir.join(png)).expect("--out wrote a picture")
    };
    let window = run(false, "p", "window.png");
    let headless = run(true, "p", "headless.png");
    let start = run(true, "", "start.png");
    // The window's framebuffer and the offscreen target round a few
    // pixels a step apart; nothing more.
    let limits = Limits {
        tolerance: STEP,
        max_beyond_fraction: 0.0,
        min_pixels: 320 * 240 - 1,
        ..Limits::default()
    };
    let c = limits
        .compare(&window, &Expected::all(&headless))
        .expect("same size");
    assert!(
        limits.violations(&c).is_empty(),
        "window against headless: {c}"
    );
    // And it is the state the keys reached, not the start.
    let from_start = limits
        .compare(&window, &Expected::all(&start))
        .expect("same size");
    assert!(
        from_start.beyond_fraction() > 0.05,
        "the window's picture is the start's: {from_start}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
#[ignore = "needs Xvfb and xdotool: cargo test --test system -- --ignored"]
fn msaa_surface_draws_into_a_multisampled_window_and_other_samples_through_the_buffer() {
    use lueur::picture::{Expected, Limits, Picture};

    let x = Xvfb::start("800x600x24");
    let dir = std::env::temp_dir().join(format!("lueur-window-surface-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let run = |args: &[&str], keys: &str, png: &str| {
        let out = std::process::Command::new(crate::viewer_cli::viewer_binary())
            .args([
                "--size",
                "320x240",
                "--frames",
                "5",
                "--no-hud",
                "--print-state",
            ])
            .args(args)
            .args(["--keys", keys, "--out"])
            .arg(dir.join(png))
            .env("DISPLAY", &x.display)
            .output()
            .expect("the viewer starts");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let state: serde_json::Value =
            serde_json::from_slice(&out.stdout).expect("--print-state's JSON");
        let picture = Picture::load(&dir.join(png)).expect("--out wrote a picture");
        (state, picture)
    };
    let samples = |s: &serde_json::Value| {
        (
            s["window_samples"].as_u64(),
            s["settings"]["msaa_samples"].as_u64(),
        )
    };
    let (surface, surface_4) = run(&["--msaa", "4", "--msaa-surface"], "", "surface.png");
    let (buffer, buffer_4) = run(&["--msaa", "4"], "", "buffer.png");
    // F8 from 4× turns multisampling off: drawn single-sampled into the
    // buffer, copied into every sample of the window's.
    let (f8, surface_1) = run(&["--msaa", "4", "--msaa-surface"], "f8", "f8.png");
    let headless_1 = {
        let out = std::process::Command::new(crate::viewer_cli::viewer_binary())
            .args(["--headless", "--size", "320x240", "--out"])
            .arg(dir.join("headless.png"))
            .output()
            .expect("the viewer starts");
        assert!(out.status.success());
        Picture::load(&dir.join("headless.png")).unwrap()
    };
    assert_eq!(samples(&surface), (Some(4), Some(4)), "{surface}");
    assert_eq!(samples(&buffer), (Some(0), Some(4)), "{buffer}");
    assert_eq!(samples(&f8), (Some(4), Some(1)), "{f8}");
    let exact = Limits::exact();
    let same = |a: &Picture, b: &Picture| {
        let c = exact.compare(a, &Expected::all(b)).expect("same size");
        (exact.violations(&c).is_empty(), c)
    };
    // Without samples the picture is the headless one, pixel for pixel.
    let (equal, c) = same(&surface_1, &headless_1);
    assert!(equal, "1× in a 4× window against headless 1×: {c}");
    // With them the outline is smoothed: the picture is not the 1× one,
    // and differs from it over a few edge pixels only.
    let (equal, c) = same(&surface_4, &headless_1);
    assert!(!equal, "4× into the window's samples drew the 1× picture");
    assert!(c.beyond_fraction() < 0.05, "4× surface against 1×: {c}");
    let (_, c) = same(&buffer_4, &headless_1);
    assert!(c.beyond_fraction() < 0.05, "4× buffer against 1×: {c}");
    let _ = std::fs::remove_dir_all(&dir);
}
