//! Where a state's frame time goes, from `perf`: the bench samples itself
//! (`perf record -p PID -- sleep S`) while it draws the state, and sorts
//! the samples by thread and by code: llvmpipe's rasteriser threads
//! running JIT code (fragment shading, depth test, blending), the same
//! threads in the driver (triangle setup, clears), the application thread
//! in JIT code (vertex and tessellation shaders, run by llvmpipe's draw
//! module on the calling thread), the application thread in the driver
//! (state, draw module), and lueur's own code.

use std::path::Path;
use std::process::{Child, Command, Stdio};

/// Shares of the CPU samples, in percent of all samples taken.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Profile {
    /// Rasteriser threads, JIT code: fragment shaders.
    pub fragment: f64,
    /// Rasteriser threads, everything else.
    pub raster_other: f64,
    /// Calling thread, JIT code: vertex and tessellation shaders.
    pub vertex: f64,
    /// Calling thread, the GL driver and its libraries.
    pub driver: f64,
    /// Calling thread, lueur itself.
    pub app: f64,
    /// Everything else (kernel, libc, …).
    pub other: f64,
}

/// A `perf record` attached to this process.
pub struct Recording {
    child: Child,
    file: std::path::PathBuf,
}

/// Starts sampling this process for `secs` seconds; `None` when perf is
/// missing or refuses.
pub fn start(dir: &Path, secs: f64) -> Option<Recording> {
    let file = dir.join(format!("perf-{}.data", std::process::id()));
    let child = Command::new("perf")
        .args(["record", "-q", "-F", "2000", "-o"])
        .arg(&file)
        .args(["-p", &std::process::id().to_string(), "--", "sleep"])
        .arg(format!("{secs}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .ok()?;
    Some(Recording { child, file })
}

impl Recording {
    /// Whether the recording is still running.
    pub fn running(&mut self) -> bool {
        matches!(self.child.try_wait(), Ok(None))
    }

    /// Waits for the recording and sorts its samples.
    pub fn finish(mut self) -> Option<Profile> {
        let ok = self.child.wait().ok()?.success();
        let profile = ok.then(|| report(&self.file)).flatten();
        let _ = std::fs::remove_file(&self.file);
        profile
    }
}

fn report(file: &Path) -> Option<Profile> {
    let out = Command::new("perf")
        .args([
            "report",
            "--stdio",
            "-q",
            "--no-children",
            "--sort",
            "comm,dso",
        ])
        .args(["-g", "none", "-t", ";", "-i"])
        .arg(file)
        .stderr(Stdio::null())
        .output()
        .ok()?;
    let me = std::env::current_exe()
        .ok()?
        .file_name()?
        .to_string_lossy()
        .to_string();
    let mut p = Profile::default();
    for line in String::from_utf8_lossy(&out.stdout).lines() {
        let mut fields = line.split(';').map(str::trim);
        let (Some(pct), Some(comm), Some(dso)) = (fields.next(), fields.next(), fields.next())
        else {
            continue;
        };
        let Ok(pct) = pct.trim_end_matches('%').trim().parse::<f64>() else {
            continue;
        };
        let jit = dso.starts_with("[JIT]");
        let raster = comm.starts_with("llvmpipe");
        let bucket = match (raster, jit) {
            (true, true) => &mut p.fragment,
            (true, false) => &mut p.raster_other,
            (false, true) => &mut p.vertex,
            (false, false) if dso == me => &mut p.app,
            (false, false) if is_driver(dso) => &mut p.driver,
            _ => &mut p.other,
        };
        *bucket += pct;
    }
    (p.fragment + p.raster_other + p.vertex + p.driver + p.app + p.other > 0.0).then_some(p)
}

fn is_driver(dso: &str) -> bool {
    [
        "swrast",
        "LLVM",
        "glapi",
        "GLdispatch",
        "EGL",
        "GLX",
        "gallium",
        "dri",
    ]
    .iter()
    .any(|d| dso.contains(d))
}
