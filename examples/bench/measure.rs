//! What one configuration costs and how far its picture is from a ground
//! truth. Cost is the wall clock of whole frames (systems, extraction,
//! upload, draw, MSAA resolve, `glFinish`) after a warm-up, with the CPU
//! parts timed separately; error is measured in linear RGB (lueur lights
//! the stored values directly, so the framebuffer holds linear values)
//! by `lueur::picture`, against a ground truth rendered with 4×4
//! supersampling.

use std::sync::Arc;
use std::time::Instant;

use anyhow::Context as _;
use glam::{Mat4, Vec3};
use lueur::App;
use lueur::picture::{Expected, Picture};
use lueur::stats::FrameStats;
use lueur_gl::{Aov, ColorFormat, Offscreen, OffscreenSpec, Target};

/// Seconds per simulated frame: nothing animates in the measured states,
/// so the pictures of every timed frame are the same.
pub const DT: f64 = 1.0 / 60.0;

/// The background every frame is cleared to (`extract::CLEAR_COLOR`).
pub const BACKGROUND: [f32; 3] = [0.2, 0.2, 0.2];

/// How many frames to run.
#[derive(Clone, Copy, Debug)]
pub struct Runs {
    /// Frames run and thrown away first (programs build on first use).
    pub warmup: usize,
    /// Frames timed.
    pub frames: usize,
}

/// What a configuration cost per frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cost {
    /// Whole frame, wall clock up to `glFinish`.
    pub frame_ms: FrameStats,
    /// `GL_TIME_ELAPSED` of the draw, on a real GPU only.
    pub gpu_ms: Option<f64>,
    /// Median CPU time of the systems (`systems::update`), µs.
    pub systems_us: f64,
    /// Median CPU time of the extraction, µs.
    pub extract_us: f64,
    /// Median CPU time of building and writing the uniform buffers, µs.
    pub upload_us: f64,
    /// Median of the per-frame sum systems + extract + upload, µs.
    pub cpu_us: f64,
    /// Median CPU time of `Renderer::render` less the upload: state
    /// changes and draw calls handed to the driver, µs.
    pub submit_us: f64,
    /// Draw calls of the last frame.
    pub draw_calls: u32,
    /// Uniform-buffer writes of the last frame.
    pub uniform_writes: u32,
    /// Bytes those writes carried.
    pub uniform_bytes: usize,
}

/// An offscreen target of the app's size.
pub fn target(app: &App, width: u32, height: u32, samples: u32) -> anyhow::Result<Offscreen> {
    let spec = OffscreenSpec {
        width,
        height,
        color: ColorFormat::Rgba8,
        aov: false,
        samples,
    };
    Offscreen::new(app.renderer.gl(), spec).map_err(anyhow::Error::msg)
}

/// Runs `runs.warmup + runs.frames` frames of the app's current state
/// into `target` and times the last `runs.frames`.
pub fn measure(app: &mut App, target: &Offscreen, runs: Runs) -> Cost {
    let gl = Arc::clone(app.renderer.gl());
    app.set_viewport(target.spec.width, target.spec.height);
    let timer =
        !app.renderer.limits().driver.is_software() && app.renderer.enable_gpu_timer().is_ok();
    let n = runs.frames.max(1);
    let (mut frame, mut systems, mut extract, mut upload, mut cpu, mut submit, mut gpu) = (
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
        Vec::with_capacity(n),
    );
    for i in 0..runs.warmup + n {
        let t0 = Instant::now();
        app.step(DT);
        let t1 = Instant::now();
        app.extract();
        let t2 = Instant::now();
        app.renderer.render(&app.frame, Target::Offscreen(target));
        let t3 = Instant::now();
        target.resolve(&gl);
        lueur_gl::renderer::finish(&gl);
        let t4 = Instant::now();
        let gpu_ms = if timer {
            app.renderer.gpu_time_ms()
        } else {
            None
        };
        if i < runs.warmup {
            continue;
        }
        let up = app.renderer.stats().upload_secs;
        frame.push((t4 - t0).as_secs_f64());
        systems.push((t1 - t0).as_secs_f64());
        extract.push((t2 - t1).as_secs_f64());
        upload.push(up);
        cpu.push((t2 - t0).as_secs_f64() + up);
        submit.push(((t3 - t2).as_secs_f64() - up).max(0.0));
        gpu.extend(gpu_ms.map(|ms| ms / 1e3));
    }
    let median_us = |secs: &[f64]| FrameStats::of(secs).map_or(0.0, |s| s.median_ms * 1e3);
    Cost {
        frame_ms: FrameStats::of(&frame).unwrap_or_default(),
        gpu_ms: FrameStats::of(&gpu).map(|s| s.median_ms),
        systems_us: median_us(&systems),
        extract_us: median_us(&extract),
        upload_us: median_us(&upload),
        cpu_us: median_us(&cpu),
        submit_us: median_us(&submit),
        draw_calls: app.renderer.stats().draw_calls,
        uniform_writes: app.renderer.stats().uniform_writes,
        uniform_bytes: app.renderer.stats().uniform_bytes,
    }
}

/// One untimed frame of the app's current state into `target`.
pub fn frame(app: &mut App, target: &Offscreen) {
    app.step(DT);
    app.extract();
    app.renderer.render(&app.frame, Target::Offscreen(target));
    target.resolve(app.renderer.gl());
    lueur_gl::renderer::finish(app.renderer.gl());
}

/// The last frame drawn into `target`, in linear RGB.
pub fn read(app: &App, target: &Offscreen) -> anyhow::Result<Picture> {
    let px = target.read_rgba8(app.renderer.gl());
    Ok(Picture::from_rgba8(
        target.spec.width,
        target.spec.height,
        &px,
    )?)
}

/// Renders the app's current state once into a float target and reads it
/// back (no 8-bit rounding), for searches that compare pictures.
pub fn render_float(app: &mut App, target: &Offscreen) -> anyhow::Result<Picture> {
    app.set_viewport(target.spec.width, target.spec.height);
    app.step(0.0);
    app.render(Target::Offscreen(target));
    let px = target.read_color_f32(app.renderer.gl());
    Ok(Picture::from_rgba_f32(
        target.spec.width,
        target.spec.height,
        &px,
    )?)
}

/// A float target of this size, for [`render_float`] and the ground truth.
pub fn float_target(app: &App, width: u32, height: u32) -> anyhow::Result<Offscreen> {
    let spec = OffscreenSpec {
        width,
        height,
        color: ColorFormat::Rgba32F,
        aov: false,
        samples: 0,
    };
    Offscreen::new(app.renderer.gl(), spec).map_err(anyhow::Error::msg)
}

/// A supersampled picture: each pixel the box-filtered mean of
/// `factor × factor` sub-samples, and how many of them the scene covered.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundTruth {
    /// The picture, background included where not covered.
    pub picture: Picture,
    /// Covered sub-samples per pixel, `0..=factor²`.
    pub coverage: Vec<u16>,
    /// Sub-samples per pixel.
    pub samples: u16,
    /// Pixels on an occlusion edge: their sub-samples' depths spread over
    /// more than [`EDGE_SLOPE`] pixel widths, as where the spout passes in
    /// front of the teapot's body.
    pub edge: Vec<bool>,
}

/// Depth spread, in pixel widths at the pixel's depth, above which a
/// pixel's sub-samples are taken to straddle an occlusion edge (a smooth
/// surface only spreads that much when seen within 7° of edge-on).
pub const EDGE_SLOPE: f32 = 8.0;

impl GroundTruth {
    /// Pixels entirely inside the scene's objects and off their occlusion
    /// edges: shading knobs are compared there, so edge aliasing (the same
    /// for every variant) does not swamp the shading error.
    pub fn interior_mask(&self) -> Vec<bool> {
        self.coverage
            .iter()
            .zip(&self.edge)
            .map(|(&c, &e)| c == self.samples && !e)
            .collect()
    }

    /// The picture at the [`GroundTruth::interior_mask`] pixels.
    pub fn interior(&self) -> anyhow::Result<Expected> {
        Ok(Expected::masked(&self.picture, &self.interior_mask())?)
    }

    /// The picture at the pixels the objects touch at all: edge
    /// antialiasing and texture holes are compared there.
    pub fn footprint(&self) -> anyhow::Result<Expected> {
        let mask: Vec<bool> = self.coverage.iter().map(|&c| c > 0).collect();
        Ok(Expected::masked(&self.picture, &mask)?)
    }
}

/// Clip-space transform that blows tile (`tx`, `ty`) of an `n × n` grid
/// (ty = 0 at the top) up to the whole viewport.
fn tile_matrix(tx: u32, ty: u32, n: u32) -> Mat4 {
    let n_f = n as f32;
    let cx = -1.0 + (2.0 * tx as f32 + 1.0) / n_f;
    let cy = 1.0 - (2.0 * ty as f32 + 1.0) / n_f;
    Mat4::from_translation(Vec3::new(-n_f * cx, -n_f * cy, 0.0))
        * Mat4::from_scale(Vec3::new(n_f, n_f, 1.0))
}

/// Renders the app's current state at `factor`× the resolution in each
/// direction, as `factor²` tiles of `width × height` (the projection is
/// narrowed to each tile, so memory stays that of one frame), and box
/// filters it down. Uncovered sub-samples are found by clearing to −1
/// (the lit shaders clamp to [0, 1]) and count as the background; the
/// camera-space position of each sub-sample (an AOV) finds the edges.
pub fn supersampled(
    app: &mut App,
    width: u32,
    height: u32,
    factor: u32,
) -> anyhow::Result<GroundTruth> {
    let gl = Arc::clone(app.renderer.gl());
    let spec = OffscreenSpec {
        width,
        height,
        color: ColorFormat::Rgba32F,
        aov: true,
        samples: 0,
    };
    let t = Offscreen::new(&gl, spec)
        .map_err(anyhow::Error::msg)
        .context("ground-truth target")?;
    let tan = (app.res.camera.fovy_deg.to_radians() * 0.5).tan();
    app.set_viewport(width, height);
    app.step(0.0);
    app.extract();
    let projection = app.frame.projection;
    let clear = app.frame.clear_color;
    let (w, h) = (width as usize, height as usize);
    let f = factor as usize;
    let mut sum = vec![[0.0f64; 3]; w * h];
    let mut coverage = vec![0u16; w * h];
    let mut depth = vec![(f32::INFINITY, f32::NEG_INFINITY); w * h];
    for ty in 0..factor {
        for tx in 0..factor {
            app.frame.projection = tile_matrix(tx, ty, factor) * projection;
            app.frame.clear_color = [-1.0; 4];
            app.renderer.render(&app.frame, Target::Offscreen(&t));
            let px = t.read_color_f32(&gl);
            let pos = t.read_aov(&gl, Aov::Position);
            for (j, row) in px.chunks_exact(w).enumerate() {
                let y = (ty as usize * h + j) / f;
                for (i, p) in row.iter().enumerate() {
                    let x = (tx as usize * w + i) / f;
                    let k = y * w + x;
                    let covered = p[3] >= 0.0;
                    let q = pos[j * w + i];
                    if q[3] > 0.5 {
                        let (lo, hi) = &mut depth[k];
                        *lo = lo.min(-q[2]);
                        *hi = hi.max(-q[2]);
                    }
                    let c = if covered {
                        [p[0], p[1], p[2]]
                    } else {
                        BACKGROUND
                    };
                    for (s, v) in sum[k].iter_mut().zip(c) {
                        *s += f64::from(v);
                    }
                    coverage[k] += u16::from(covered);
                }
            }
        }
    }
    app.frame.projection = projection;
    app.frame.clear_color = clear;
    t.delete(&gl);
    let n = (f * f) as f64;
    let edge = depth
        .iter()
        .map(|&(lo, hi)| {
            let pixel = 2.0 * 0.5 * (lo + hi) * tan / height as f32;
            hi > lo && hi - lo > EDGE_SLOPE * pixel
        })
        .collect();
    let rgb = sum.iter().map(|s| s.map(|v| (v / n) as f32)).collect();
    Ok(GroundTruth {
        picture: Picture::new(width, height, rgb)?,
        coverage,
        samples: (f * f) as u16,
        edge,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tiles_cover_clip_space_exactly_once() {
        let n = 4;
        let m = tile_matrix(1, 0, n);
        // The top-left corner of tile (1, 0) goes to the viewport's top left.
        let corner = m * glam::Vec4::new(-0.5, 1.0, 0.0, 1.0);
        assert!((corner.x + 1.0).abs() < 1e-6 && (corner.y - 1.0).abs() < 1e-6);
        let far = m * glam::Vec4::new(0.0, 0.5, 0.0, 1.0);
        assert!((far.x - 1.0).abs() < 1e-6 && (far.y + 1.0).abs() < 1e-6);
    }
}
