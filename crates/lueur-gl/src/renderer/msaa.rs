//! Multisampling for any target: a frame whose config asks for samples is
//! drawn into a multisampled colour and depth buffer of the target's size,
//! kept from frame to frame, and its rectangle is then resolved into the
//! target with `glBlitFramebuffer` — the window's framebuffer or a plain
//! offscreen one alike, so a key can change the samples while the viewer
//! runs (a window's own framebuffer is multisampled or not for good when
//! its context is made). A window opened with a multisampled framebuffer
//! (`--msaa-surface`) is drawn into directly while the frame asks for its
//! samples, and the window system resolves it when it is shown, as the
//! course's program does; other sample counts go through the buffer, a
//! single-sampled one for none, whose pixels the blit copies into every
//! sample, so the picture is the one without samples.

use std::sync::Arc;

use glow::HasContext;
use lueur_core::extract::FrameData;

use crate::target::{ColorFormat, Offscreen, Target};

/// The samples of the buffer a frame is drawn into before `target`, or
/// `None` to draw into the target itself: without a request, on an
/// offscreen target that is multisampled already or has AOVs (the tests'
/// per-pixel inputs, which samples would blur), on a driver without
/// multisampling, or into a window whose framebuffer has the samples
/// asked. A multisampled window asked for other samples gets a buffer of
/// those, 1 for none.
pub(crate) fn samples_for(asked: u32, target: Target<'_>, max_samples: u32) -> Option<u32> {
    let asked = asked.min(max_samples).max(1);
    match target {
        Target::Default { samples, .. } if samples > 1 => (asked != samples).then_some(asked),
        Target::Default { .. } => (asked > 1).then_some(asked),
        Target::Offscreen(o) => (asked > 1 && o.spec.samples <= 1 && !o.spec.aov).then_some(asked),
    }
}

/// The colour format a target's frames are resolved into.
fn color_of(target: Target<'_>) -> ColorFormat {
    match target {
        Target::Default { .. } => ColorFormat::Rgba8,
        Target::Offscreen(o) => o.spec.color,
    }
}

/// The multisampled buffer, made when a frame first needs it, remade
/// when the target's size or format or the samples change, and freed
/// with the renderer.
pub(crate) struct MsaaBuffer {
    gl: Arc<glow::Context>,
    buffer: Option<Offscreen>,
    /// The last failure logged, so a frame that keeps failing logs once.
    failed: Option<String>,
}

impl MsaaBuffer {
    pub(crate) fn new(gl: &Arc<glow::Context>) -> Self {
        Self {
            gl: Arc::clone(gl),
            buffer: None,
            failed: None,
        }
    }

    /// Logs why a buffer could not be made, once per distinct reason.
    pub(crate) fn report(&mut self, error: String) {
        if self.failed.as_ref() != Some(&error) {
            log::error!("{error}");
            self.failed = Some(error);
        }
    }

    /// Takes out a buffer for `samples` samples that fits `target`,
    /// making it if the one held does not; give it back with [`Self::put`].
    pub(crate) fn take(&mut self, target: Target<'_>, samples: u32) -> Result<Offscreen, String> {
        let (w, h) = target.size();
        let color = color_of(target);
        if let Some(b) = self.buffer.take() {
            let s = b.spec;
            if (s.width, s.height, s.color, s.samples) == (w, h, color, samples) {
                return Ok(b);
            }
            b.delete(&self.gl);
        }
        Offscreen::multisampled(&self.gl, w, h, color, samples)
    }

    /// Keeps `buffer` for the next frame.
    pub(crate) fn put(&mut self, buffer: Offscreen) {
        self.buffer = Some(buffer);
    }
}

impl Drop for MsaaBuffer {
    fn drop(&mut self) {
        if let Some(b) = self.buffer.take() {
            b.delete(&self.gl);
        }
    }
}

/// Resolves the frame's `w`×`h` rectangle of `buffer` into the same
/// rectangle of `target` (the scissor test, which a blit obeys, is off
/// after a frame). With `linear`, `GL_FRAMEBUFFER_SRGB` is on for the
/// blit: the sRGB samples are decoded, averaged and encoded again into
/// the target, so an edge blends light, not encoded values; without it
/// the stored values are averaged as they are.
pub(crate) fn resolve(
    gl: &glow::Context,
    buffer: &Offscreen,
    target: Target<'_>,
    frame: &FrameData,
    (w, h): (u32, u32),
    linear: bool,
) {
    let (x0, y0) = (frame.origin.x as i32, frame.origin.y as i32);
    let (x1, y1) = (x0 + w as i32, y0 + h as i32);
    // SAFETY: both framebuffers are complete and of the same size, with
    // 8-bit or float colour alike (sRGB or not); the rectangle lies inside both; the sRGB
    // switch is plain state, left off as every frame leaves it.
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(buffer.fbo));
        match target {
            Target::Default { .. } => gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, None),
            Target::Offscreen(o) => {
                gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(o.fbo));
                gl.draw_buffers(&o.draw_buffers());
            }
        }
        if linear {
            gl.enable(glow::FRAMEBUFFER_SRGB);
        }
        gl.blit_framebuffer(
            x0,
            y0,
            x1,
            y1,
            x0,
            y0,
            x1,
            y1,
            glow::COLOR_BUFFER_BIT,
            glow::NEAREST,
        );
        gl.disable(glow::FRAMEBUFFER_SRGB);
        gl.bind_framebuffer(glow::FRAMEBUFFER, None);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn window(samples: u32) -> Target<'static> {
        Target::Default {
            width: 64,
            height: 32,
            samples,
        }
    }

    #[test]
    fn a_plain_window_draws_through_the_buffer_only_when_samples_are_asked() {
        assert_eq!(samples_for(1, window(0), 4), None);
        assert_eq!(samples_for(0, window(1), 4), None);
        assert_eq!(samples_for(4, window(0), 4), Some(4));
        // More than the driver has is its most; a driver without any, none.
        assert_eq!(samples_for(8, window(0), 4), Some(4));
        assert_eq!(samples_for(4, window(0), 0), None);
    }

    #[test]
    fn a_multisampled_window_is_drawn_into_at_its_samples_and_through_the_buffer_otherwise() {
        assert_eq!(samples_for(4, window(4), 4), None);
        assert_eq!(samples_for(8, window(4), 4), None);
        assert_eq!(samples_for(2, window(4), 4), Some(2));
        // None asked: a single-sampled buffer, whose pixels the blit
        // copies into every sample of the window's.
        assert_eq!(samples_for(1, window(4), 4), Some(1));
        assert_eq!(samples_for(0, window(4), 4), Some(1));
    }
}
