//! The viewer's command line: its flags, how they are checked, and the
//! application options and key table they lead to.

use std::path::PathBuf;

use anyhow::{anyhow, bail};
use clap::builder::PossibleValuesParser;
use clap::{Parser, ValueEnum};
use lueur_core::ShaderMode;
use lueur_core::camera_control::CAMERA_KEYS;
use lueur_core::commands::{KEY_TABLE, MOUSE_TABLE};
use lueur_core::scene_file::MAX_SCENE_FILE_BYTES;
use lueur_core::settings::TerrainMesh;
use lueur_core::systems::is_mode_command;
use lueur_mesh::MAX_OBJ_FILE_BYTES;
use lueur_mesh::file::check_file;

use super::watchdog::DEFAULT_TIME_LIMIT_SECS;
use crate::app::{AppOptions, SceneSource};
use crate::course::COURSE_COLOR_SPACE_NOTE;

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
    /// `mmb:DX,DY`, `rmb:DX,DY` (optionally `@X,Y`), `wheel:N`, the camera's
    /// `shift+lmb:DX,DY`, `shift+rmb:DX,DY`, `ctrl+wheel:N`, camera keys
    /// (`left`, `shift+up`, `plus`…: held one step, or `KEY:SECS` held
    /// SECS seconds while time passes), and `wait:SECS` to let time pass
    /// (in `--dt` steps) between two keys.
    #[arg(long, default_value = "")]
    pub keys: String,
    /// Frames to step: headless, before the picture is written (default
    /// 1); in a window, after which the viewer exits (default: until `q`).
    #[arg(long)]
    pub frames: Option<u32>,
    /// Seconds per frame; in a window, fixes the step instead of the clock.
    #[arg(long)]
    pub dt: Option<f64>,
    /// Picture to write, PNG or JPEG by its extension: headless, the
    /// frame drawn (default `shot.png`); in a window, the 3-D view of the
    /// last frame, when the window closes after --frames or `q`.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Headless: stop the run after SECS seconds, saying what it was
    /// doing (the program being drawn), with exit status 124; 0 for no
    /// limit. Default: 120. In a window, a frame over a second is
    /// reported in the panel and the log instead.
    #[arg(long, value_name = "SECS", requires = "headless")]
    pub time_limit: Option<f64>,
    /// Print the final state as JSON (in a window, when it closes).
    #[arg(long)]
    pub print_state: bool,
    /// Asset folder (default: the source tree's `assets/`).
    #[arg(long)]
    pub assets: Option<PathBuf>,
    /// Shader folder (default: the source tree's `shaders/`, else the
    /// shaders built into the binary).
    #[arg(long)]
    pub shaders: Option<PathBuf>,
    /// A course shader folder (the eight `*.glsl` files of the TP's C++
    /// skeleton) to draw the lit models and the terrain with, unchanged.
    #[arg(long, value_name = "DIR")]
    pub course_shaders: Option<PathBuf>,
    /// Present without waiting for vsync (to measure).
    #[arg(long)]
    pub no_vsync: bool,
    /// Open the window's OpenGL context through EGL rather than the
    /// platform's own interface (GLX on X11).
    #[arg(long, conflicts_with = "headless")]
    pub egl: bool,
    /// A scene file (RON) to show instead of the TP scene.
    #[arg(long)]
    pub scene: Option<PathBuf>,
    /// A Wavefront OBJ model to show, centred and scaled to fit, under the
    /// TP's three lights.
    #[arg(long, conflicts_with = "scene")]
    pub obj: Option<PathBuf>,
    /// Split the view: the right half shows the mode this key toggles,
    /// the left half the current one.
    #[arg(long, value_name = "KEY", value_parser = split_keys())]
    pub split: Option<String>,
    /// How the shaders read their switches. Default: specialised on a
    /// software rasteriser, where branches cost, and for scene files.
    #[arg(long, value_enum)]
    pub shader_mode: Option<ShaderModeArg>,
    /// What the terrain is drawn from at start (F7 switches): the
    /// tessellation shaders, or the grid subdivided on the CPU that a
    /// browser draws.
    #[arg(long, value_enum)]
    pub terrain_mesh: Option<TerrainMeshArg>,
    /// Multisampling: samples per pixel, 1 (off), 2, 4 … up to the
    /// driver's maximum; F8 cycles it. Default: off on a software
    /// rasteriser, where 4× costs two to nine times the frame, 4× on a GPU.
    #[arg(long, value_name = "N")]
    pub msaa: Option<u32>,
    /// With `--msaa N` in a window: draw into a window framebuffer of N
    /// samples that the window system resolves when it shows a frame (as
    /// the course's program does), instead of lueur's own multisampled
    /// buffer resolved into the window. F8's other counts go through
    /// lueur's buffer.
    #[arg(long, conflicts_with = "headless", requires = "msaa")]
    pub msaa_surface: bool,
    /// Draw every lit object with a program that writes only its colour
    /// texel: the cost floor under the lighting, for measuring.
    #[arg(long)]
    pub floor: bool,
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

impl Cli {
    /// How long a headless run may take (`None`: no limit), or why
    /// `--time-limit` cannot be one.
    pub fn time_limit(&self) -> anyhow::Result<Option<std::time::Duration>> {
        let secs = self.time_limit.unwrap_or(DEFAULT_TIME_LIMIT_SECS);
        if secs == 0.0 {
            return Ok(None);
        }
        match std::time::Duration::try_from_secs_f64(secs) {
            Ok(d) => Ok(Some(d)),
            Err(_) => bail!(
                "--time-limit {}: expected a number of seconds ≥ 0 (0: no limit)",
                crate::script::secs(secs)
            ),
        }
    }

    /// The picture a headless run writes.
    pub fn out_path(&self) -> PathBuf {
        self.out
            .clone()
            .unwrap_or_else(|| PathBuf::from("shot.png"))
    }
}

/// The values of `--shader-mode`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum ShaderModeArg {
    /// The spec's branches on uniforms.
    Uniform,
    /// One program per combination of switches, the others compiled out.
    #[value(alias = "specialised")]
    Specialized,
}

impl From<ShaderModeArg> for ShaderMode {
    fn from(mode: ShaderModeArg) -> Self {
        match mode {
            ShaderModeArg::Uniform => Self::Uniform,
            ShaderModeArg::Specialized => Self::Specialized,
        }
    }
}

/// The values of `--terrain-mesh`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum TerrainMeshArg {
    /// The tessellation control and evaluation shaders.
    Tessellation,
    /// A grid subdivided on the CPU at the same levels.
    Grid,
}

impl From<TerrainMeshArg> for TerrainMesh {
    fn from(mesh: TerrainMeshArg) -> Self {
        match mesh {
            TerrainMeshArg::Tessellation => Self::Tessellation,
            TerrainMeshArg::Grid => Self::Grid,
        }
    }
}

/// The keys `--split` takes: those whose modes a split view can compare.
fn split_keys() -> PossibleValuesParser {
    PossibleValuesParser::new(
        KEY_TABLE
            .iter()
            .filter(|b| is_mode_command(b.command))
            .map(|b| b.key),
    )
}

/// Parses `WIDTHxHEIGHT`.
fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad = || format!("`{text}`: expected WIDTHxHEIGHT, e.g. 900x600, each from 1 to 16384");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(1..=16384).contains(&w) || !(1..=16384).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

/// The key table as Markdown: the viewer guide's table (`docs/viewer.md`)
/// and `--help-keys`.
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
    for k in CAMERA_KEYS {
        s.push_str(&format!("| `{}` | {} | (lueur) |\n", k.key, k.description));
    }
    for m in MOUSE_TABLE {
        s.push_str(&format!(
            "| `{}` | {} | {} |\n",
            m.syntax,
            m.description,
            m.spec.unwrap_or("(lueur)")
        ));
    }
    s
}

pub(crate) fn app_options(cli: &Cli) -> anyhow::Result<AppOptions> {
    let mut o = AppOptions::default();
    if let Some(a) = &cli.assets {
        if !a.is_dir() {
            bail!("--assets {}: no such folder", a.display());
        }
        o.assets_dir = a.clone();
    } else if !o.assets_dir.is_dir() {
        bail!(
            "asset folder not found: {} (pass --assets DIR)",
            o.assets_dir.display()
        );
    }
    if let Some(s) = &cli.shaders {
        if !s.is_dir() {
            bail!("--shaders {}: no such folder", s.display());
        }
        o.shader_dir = Some(s.clone());
    }
    // Checked before any window or context is made: a folder, a device or
    // a file too large to read is refused here, in one line.
    if let Some(dir) = &cli.course_shaders {
        if let Some(problem) = lueur_gl::renderer::course::course_folder_problem(dir) {
            bail!("--course-shaders {problem}");
        }
        if cli.floor {
            bail!(
                "--floor draws every lit object with lueur's texel-only program, so nothing of --course-shaders {} would show: pass one or the other",
                dir.display()
            );
        }
        if cli.split.as_deref() == Some("f6") {
            bail!("--split f6 with --course-shaders: {COURSE_COLOR_SPACE_NOTE}");
        }
        o.course_shaders = Some(dir.clone());
    }
    if let Some(scene) = &cli.scene {
        check_file(scene, MAX_SCENE_FILE_BYTES).map_err(|e| anyhow!("--scene {e}"))?;
        o.scene = Some(SceneSource::File(scene.clone()));
    }
    if let Some(obj) = &cli.obj {
        check_file(obj, MAX_OBJ_FILE_BYTES).map_err(|e| anyhow!("--obj {e}"))?;
        o.scene = Some(SceneSource::Obj(obj.clone()));
    }
    o.split = cli.split.clone();
    o.shader_mode = cli.shader_mode.map(ShaderMode::from);
    o.terrain_mesh = cli.terrain_mesh.map(TerrainMesh::from);
    o.msaa = cli.msaa;
    o.floor = cli.floor;
    Ok(o)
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
    fn key_table_lists_every_binding() {
        let t = key_table_markdown();
        for b in KEY_TABLE {
            assert!(t.contains(b.description), "{}", b.key);
        }
        for k in CAMERA_KEYS {
            assert!(t.contains(&format!("| `{}` | {} |", k.key, k.description)));
        }
        for m in MOUSE_TABLE {
            assert!(t.contains(m.syntax) && t.contains(m.description));
        }
        assert!(t.contains("`/`") && t.contains("SPACE"));
    }
}
