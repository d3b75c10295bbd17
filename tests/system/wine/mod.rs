//! The Windows build, run here under Wine: Wine's `opengl32` passes the
//! `.exe`'s WGL calls to the host's GLX, so on a private Xvfb display the
//! Windows viewer draws with the same Mesa llvmpipe as the native one.
//! Its headless path is the Windows one (a WGL context on a hidden
//! window), its paths go through Windows' path rules (Wine maps `/` to
//! its `Z:` drive), and its Rust code is the Windows target's.
//!
//! These tests need Wine (`wine64`), Xvfb, xdotool, MinGW-w64's gcc and
//! the Windows build (`cargo build --profile wine --target
//! x86_64-pc-windows-gnu --example viewer --example check`), so they are
//! ignored; `.ci/run` builds the `.exe` files and
//! runs them. `WINE` names another Wine loader. The Wine prefix is made
//! once, under `target/wine-prefix`, with a stand-in for a DLL Wine 8
//! lacks (`bcryptprimitives.c`), built by MinGW's gcc. A failing comparison writes
//! `NAME-actual.png` (Wine's), `-expected.png` (native) and `-diff.png`
//! under `target/wine-tests/`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Mutex;

use lueur::picture::{Expected, Limits, Picture, write_pngs};

use crate::viewer_cli::viewer_binary;
use crate::xwindow::Xvfb;

/// `target/`, two folders above the test's own binary.
fn target_dir() -> PathBuf {
    viewer_binary()
        .ancestors()
        .nth(3)
        .expect("target/<profile>/examples/viewer")
        .to_path_buf()
}

/// The Windows build's example `name`, or a message saying how to build it.
fn windows_example(name: &str) -> PathBuf {
    let exe = target_dir()
        .join("x86_64-pc-windows-gnu/wine/examples")
        .join(format!("{name}.exe"));
    assert!(
        exe.exists(),
        "{} is missing: cargo build --profile wine --target x86_64-pc-windows-gnu --example viewer --example check",
        exe.display()
    );
    exe
}

/// Wine's 64-bit loader: `WINE`, else Debian's (`/usr/lib/wine/wine64`,
/// which the `wine64` package installs), else `wine64` on the path.
fn wine_loader() -> PathBuf {
    if let Some(w) = std::env::var_os("WINE") {
        return w.into();
    }
    let debian = Path::new("/usr/lib/wine/wine64");
    if debian.exists() {
        debian.to_path_buf()
    } else {
        "wine64".into()
    }
}

/// Wine on a private Xvfb display, with a prefix of its own.
struct Wine {
    xvfb: Xvfb,
    prefix: PathBuf,
}

impl Wine {
    /// Starts Xvfb and makes the prefix if it is not there yet.
    fn start() -> Self {
        // The tests run on threads of one process: one makes the prefix
        // while the others wait for it.
        static MAKING: Mutex<()> = Mutex::new(());
        let xvfb = Xvfb::start("1024x768x24");
        let prefix = target_dir().join("wine-prefix");
        let wine = Self { xvfb, prefix };
        let _making = MAKING.lock().unwrap_or_else(|e| e.into_inner());
        if !wine.prefix.join("system.reg").exists() {
            let out = wine.command("wineboot", &["--init"]).output();
            let out = out.expect("Wine runs (apt-get install wine64)");
            assert!(
                wine.prefix.join("system.reg").exists(),
                "wineboot made no prefix in {}: {}",
                wine.prefix.display(),
                String::from_utf8_lossy(&out.stderr)
            );
        }
        wine.install_process_prng();
        wine
    }

    /// Builds `bcryptprimitives.dll` (see `bcryptprimitives.c`) into the
    /// prefix's `system32` with MinGW, the compiler that links the `.exe`
    /// files, unless the prefix has one (a newer Wine ships its own).
    fn install_process_prng(&self) {
        let dll = self
            .prefix
            .join("drive_c/windows/system32/bcryptprimitives.dll");
        if dll.exists() {
            return;
        }
        let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/system/wine");
        let out = Command::new("x86_64-w64-mingw32-gcc")
            .args(["-shared", "-O2", "-o"])
            .arg(&dll)
            .arg(here.join("bcryptprimitives.c"))
            .arg(here.join("bcryptprimitives.def"))
            .arg("-ladvapi32")
            .output()
            .expect("MinGW's gcc runs (apt-get install gcc-mingw-w64-x86-64)");
        assert!(
            out.status.success(),
            "bcryptprimitives.dll does not build: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }

    /// `program` (a `.exe` or one of Wine's own) under Wine, in the
    /// source tree, quiet: no debug channels, and neither Mono nor Gecko,
    /// which Wine would offer to download.
    fn command(&self, program: impl AsRef<std::ffi::OsStr>, args: &[&str]) -> Command {
        let mut c = Command::new(wine_loader());
        c.arg(program)
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .env("DISPLAY", &self.xvfb.display)
            .env("WINEPREFIX", &self.prefix)
            .env("WINEDEBUG", "-all")
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
        c
    }

    /// Runs the Windows build's example `name` with `args`; its output.
    fn run(&self, name: &str, args: &[&str]) -> Output {
        self.command(windows_example(name), args)
            .output()
            .expect("Wine runs")
    }
}

/// A folder of its own for the pictures, emptied first.
fn out_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("lueur-wine-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The headless viewer's arguments for `keys`, its picture to `png`.
fn viewer_args<'a>(keys: &'a str, png: &'a str) -> Vec<&'a str> {
    vec![
        "--headless",
        "--software",
        "--size",
        "320x240",
        "--dt",
        "0.016",
        "--keys",
        keys,
        "--out",
        png,
        "--print-state",
    ]
}

fn succeeded(what: &str, out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "{what} failed ({}): {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{what}: --print-state printed no JSON ({e})"))
}

/// The TP's start and one state of each part: Gouraud (part 1), the
/// Earth slid (part 2), the terrain (3a), bump mapping (3b) and
/// Direct3D-style spots (3c), by the keys that reach them.
const CASES: &[(&str, &str)] = &[
    ("cube", ""),
    ("gouraud", "p"),
    ("earth-slid", "t a wait:0.5 a"),
    ("terrain-8", "9"),
    ("bump", "e"),
    ("spots-direct3d", "y d"),
];

/// Both sides draw with the same llvmpipe, and the CPU side's float code
/// (SSE2 on both targets) rounds alike: every pixel must be the same. The
/// browser tests' bounds, for another rasteriser, would hide a real
/// difference here.
fn limits() -> Limits {
    Limits {
        min_pixels: 320 * 240 - 1,
        ..Limits::exact()
    }
}

#[test]
#[ignore = "needs Wine, Xvfb and the Windows build; .ci/run builds and runs it"]
fn the_windows_viewer_under_wine_draws_and_reports_what_the_native_one_does() {
    let wine = Wine::start();
    let limits = limits();
    let dir = out_dir("viewer");
    let failures_dir = target_dir().join("wine-tests");
    let mut failures = Vec::new();
    for &(name, keys) in CASES {
        let native_png = dir.join(format!("{name}-native.png"));
        let wine_png = dir.join(format!("{name}-wine.png"));
        let native_state = succeeded(
            "the native viewer",
            &Command::new(viewer_binary())
                .args(viewer_args(keys, native_png.to_str().unwrap()))
                .output()
                .expect("the viewer starts"),
        );
        let mut wine_state = succeeded(
            &format!("the Windows viewer under Wine ({name})"),
            &wine.run("viewer", &viewer_args(keys, wine_png.to_str().unwrap())),
        );
        // The shader folder is the same one, written with Windows'
        // separator after the build's own (Unix) source path.
        let dir_of = |state: &serde_json::Value| {
            state["shaders"]["dir"]
                .as_str()
                .expect("shaders.dir")
                .replace('\\', "/")
        };
        assert_eq!(dir_of(&wine_state), dir_of(&native_state), "{name}");
        wine_state["shaders"]["dir"] = native_state["shaders"]["dir"].clone();
        if wine_state != native_state {
            failures.push(format!(
                "{name} (`{keys}`): the state differs:\nWine:   {wine_state}\nnative: {native_state}"
            ));
        }
        let actual = Picture::load(&wine_png).expect("Wine's picture");
        let expected = Expected::all(&Picture::load(&native_png).expect("the native picture"));
        let c = limits.compare(&actual, &expected).expect("same size");
        println!("{name} (`{keys}`): {c}");
        let broken = limits.violations(&c);
        if !broken.is_empty() {
            let written = write_pngs(&failures_dir, name, &actual, &expected)
                .map(|w| w.diff.display().to_string())
                .unwrap_or_else(|e| format!("cannot write the PNGs: {e}"));
            failures.push(format!("{name}: {} ({written})", broken.join("; ")));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
#[ignore = "needs Wine, Xvfb and the Windows build; .ci/run builds and runs it"]
fn check_under_wine_grades_the_course_set_as_the_native_check_does() {
    let wine = Wine::start();
    // The folder as a student types it on Windows, with `\`.
    let args = ["--size", "64", "--software"];
    let native = Command::new(crate::check_cli::check_binary())
        .arg("shaders/course")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("check starts");
    let windows = wine.run("check", &[&["shaders\\course"], &args[..]].concat());
    let report = |out: &Output| String::from_utf8_lossy(&out.stdout).replace('\\', "/");
    assert!(
        native.status.success(),
        "the native check fails the course set: {}",
        report(&native)
    );
    assert!(
        windows.status.success(),
        "check under Wine fails the course set ({}): {}{}",
        windows.status,
        report(&windows),
        String::from_utf8_lossy(&windows.stderr)
    );
    assert_eq!(report(&windows), report(&native));
}

/// The pixels of a window's screenshot that are not the background.
fn covered(img: &image::RgbaImage) -> usize {
    img.pixels()
        .filter(|p| p.0[..3].iter().any(|&c| c.abs_diff(51) > 2))
        .count()
}

#[test]
#[ignore = "needs Wine, Xvfb and the Windows build; .ci/run builds and runs it"]
fn keys_typed_in_the_windows_viewer_s_window_under_wine_draw_what_the_native_window_draws() {
    let wine = Wine::start();
    let x = &wine.xvfb;
    let args = ["--size", "400x300", "--keys", "x", "--dt", "0.016"];
    // The same window, native then Windows, one after the other on the
    // same display: the start, then Gouraud (`p`), then Phong again with
    // bump mapping (`p e`), each captured by F12 into the viewer's folder.
    let mut shots = Vec::new();
    for side in ["native", "wine"] {
        let dir = out_dir(&format!("window-{side}"));
        let command = if side == "native" {
            let mut c = Command::new(viewer_binary());
            c.args(args);
            c
        } else {
            wine.command(windows_example("viewer"), &args)
        };
        let mut command = command;
        command.current_dir(&dir);
        let (mut viewer, _window) = x.open_window(command, (390, 290));
        // Under Wine the first frame compiles the shaders for seconds (the
        // window shows the background meanwhile): wait for the model.
        let drawn = crate::xwindow::wait_until(std::time::Duration::from_secs(120), || {
            covered(&crate::window::press_and_capture(x, &dir, &[])) > 10_000
        });
        assert!(drawn, "the {side} window never drew the model");
        let pictures: Vec<image::RgbaImage> = [&[][..], &["p"], &["p", "e"]]
            .iter()
            .map(|keys| crate::window::press_and_capture(x, &dir, keys))
            .collect();
        x.xdotool(&["key", "q"]);
        let status = crate::xwindow::wait_exit(&mut viewer, std::time::Duration::from_secs(60));
        assert!(
            status.is_some_and(|s| s.success()),
            "the {side} viewer did not quit at `q`: {status:?}"
        );
        shots.push(pictures);
    }
    let mut failures = Vec::new();
    for (i, name) in ["start", "gouraud", "bump"].iter().enumerate() {
        let (native, windows) = (&shots[0][i], &shots[1][i]);
        assert_eq!(windows.dimensions(), (400, 300), "{name}: Wine's window");
        let picture = |img: &image::RgbaImage| {
            Picture::from_rgba8(img.width(), img.height(), img.as_raw()).expect("a whole frame")
        };
        let limits = Limits {
            min_pixels: 400 * 300 - 1,
            ..Limits::exact()
        };
        let c = limits
            .compare(&picture(windows), &Expected::all(&picture(native)))
            .expect("same size");
        println!("window, {name}: {c}");
        let broken = limits.violations(&c);
        if !broken.is_empty() {
            failures.push(format!("window, {name}: {}", broken.join("; ")));
        }
    }
    // And the keys did something: each picture differs from the one before
    // in many pixels.
    for (i, key) in [(1, "p"), (2, "p e")] {
        let (before, after) = (&shots[1][i - 1], &shots[1][i]);
        let changed = before
            .pixels()
            .zip(after.pixels())
            .filter(|(a, b)| a != b)
            .count();
        assert!(
            changed > 1_000,
            "`{key}` changed {changed} pixels of Wine's window"
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
