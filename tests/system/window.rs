//! The viewer in a real window, on a private Xvfb display: keys typed
//! with xdotool change the picture as they say, F12 writes screenshots,
//! a resize changes the framebuffer, and `q` quits. It needs Xvfb and
//! xdotool, so it is ignored by a plain `cargo test` (reported as
//! ignored, not passed) and run by `cargo test --test system -- --ignored`,
//! which `.ci/run` does after installing them; there a missing Xvfb fails
//! the test.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::viewer_cli::viewer_binary;

struct Killed(Child);

impl Drop for Killed {
    fn drop(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

fn wait_for(what: &str, timeout: Duration, mut ready: impl FnMut() -> bool) {
    let start = Instant::now();
    while !ready() {
        assert!(start.elapsed() < timeout, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(50));
    }
}

fn xdotool(display: &str, args: &[&str]) -> String {
    let out = Command::new("xdotool")
        .args(args)
        .env("DISPLAY", display)
        .output()
        .expect("xdotool runs");
    String::from_utf8_lossy(&out.stdout).trim().to_string()
}

fn screenshots(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|r| {
            r.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "png"))
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn press_and_capture(display: &str, dir: &Path, keys: &[&str]) -> image::RgbaImage {
    let before = screenshots(dir).len();
    for k in keys {
        xdotool(display, &["key", k]);
        std::thread::sleep(Duration::from_millis(150));
    }
    // Let a few frames go by, then capture.
    std::thread::sleep(Duration::from_millis(400));
    xdotool(display, &["key", "F12"]);
    wait_for("a screenshot", Duration::from_secs(60), || {
        screenshots(dir).len() > before
    });
    let path = screenshots(dir)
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
    // Xvfb picks a free display itself and writes its number once it is ready.
    let mut xvfb = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "800x600x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb is installed (apt-get install xvfb)");
    let mut line = String::new();
    let stdout = xvfb.stdout.take().expect("Xvfb's stdout");
    std::io::BufRead::read_line(&mut std::io::BufReader::new(stdout), &mut line)
        .expect("Xvfb reports its display");
    let _xvfb = Killed(xvfb);
    let display = format!(":{}", line.trim());
    assert!(display.len() > 1, "Xvfb did not start");

    let dir = std::env::temp_dir().join(format!("lueur-window-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let viewer = Command::new(viewer_binary())
        .args(["--size", "400x300", "--keys", "x", "--dt", "0.016"])
        .current_dir(&dir)
        .env("DISPLAY", &display)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the viewer starts");
    let mut viewer = Killed(viewer);
    let mut window = String::new();
    wait_for("the viewer's window", Duration::from_secs(120), || {
        if let Ok(Some(status)) = viewer.0.try_wait() {
            panic!("the viewer exited before opening its window: {status}");
        }
        window = xdotool(&display, &["search", "--name", "^lueur$"])
            .lines()
            .next()
            .unwrap_or("")
            .to_string();
        !window.is_empty()
    });
    xdotool(&display, &["windowfocus", &window]);
    xdotool(&display, &["mousemove", "--window", &window, "390", "290"]);

    let phong = press_and_capture(&display, &dir, &[]);
    assert_eq!(phong.dimensions(), (400, 300));
    let gouraud = press_and_capture(&display, &dir, &["p"]);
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
    let srgb = press_and_capture(&display, &dir, &["F6"]);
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
    xdotool(&display, &["keydown", "Right"]);
    std::thread::sleep(Duration::from_millis(500));
    xdotool(&display, &["keyup", "Right"]);
    let orbited = press_and_capture(&display, &dir, &[]);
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
    let back = press_and_capture(&display, &dir, &["0", "F6"]);
    assert_eq!(differ(&back, &gouraud), 0, "`0` did not restore the camera");

    // A resize reaches the framebuffer.
    xdotool(&display, &["windowsize", &window, "320", "320"]);
    std::thread::sleep(Duration::from_millis(300));
    let resized = press_and_capture(&display, &dir, &[]);
    assert_eq!(resized.dimensions(), (320, 320));

    // `q` quits cleanly.
    xdotool(&display, &["key", "q"]);
    let start = Instant::now();
    let status = loop {
        if let Some(s) = viewer.0.try_wait().expect("wait") {
            break s;
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "`q` did not quit"
        );
        std::thread::sleep(Duration::from_millis(50));
    };
    assert!(status.success(), "exit status {status}");
    let _ = std::fs::remove_dir_all(&dir);
}
