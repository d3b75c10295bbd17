//! A transform-feedback buffer and the query that counts what a capture
//! generated: what `capture` and the course's capture read the shaders'
//! outputs back through.

use std::sync::Arc;

use glow::HasContext;

use super::gl_err;
use crate::shader::ShaderError;

/// A transform-feedback buffer and its primitive counter. Dropping it
/// frees both.
pub(crate) struct Feedback {
    gl: Arc<glow::Context>,
    buffer: glow::Buffer,
    query: glow::Query,
}

impl Feedback {
    pub(crate) fn new(gl: &Arc<glow::Context>, bytes: usize) -> Result<Self, ShaderError> {
        // SAFETY: allocates an uninitialised buffer of `bytes` bytes.
        unsafe {
            let buffer = gl.create_buffer().map_err(gl_err)?;
            gl.bind_buffer(glow::TRANSFORM_FEEDBACK_BUFFER, Some(buffer));
            gl.buffer_data_size(
                glow::TRANSFORM_FEEDBACK_BUFFER,
                bytes.max(16) as i32,
                glow::STREAM_READ,
            );
            let feedback = Self {
                gl: Arc::clone(gl),
                buffer,
                query: gl.create_query().map_err(gl_err)?,
            };
            Ok(feedback)
        }
    }

    /// Runs `draw` with its primitives (of `kind`) captured into the
    /// buffer and counted.
    ///
    /// # Safety
    /// `draw` must emit no more vertices than the buffer holds.
    pub(crate) unsafe fn capture(&self, gl: &glow::Context, kind: u32, draw: impl FnOnce()) {
        // SAFETY: the caller bounds what `draw` emits.
        unsafe {
            gl.bind_buffer_base(glow::TRANSFORM_FEEDBACK_BUFFER, 0, Some(self.buffer));
            gl.begin_query(glow::PRIMITIVES_GENERATED, self.query);
            gl.begin_transform_feedback(kind);
            draw();
            gl.end_transform_feedback();
            gl.end_query(glow::PRIMITIVES_GENERATED);
        }
    }

    /// The primitives the last capture generated (waits for them).
    pub(crate) fn primitives(&self) -> u32 {
        // SAFETY: the query has ended; reading its result waits for it.
        unsafe {
            self.gl
                .get_query_parameter_u32(self.query, glow::QUERY_RESULT)
        }
    }

    /// # Safety
    /// `bytes` must not exceed the buffer's size.
    pub(crate) unsafe fn read(&self, bytes: usize) -> Vec<u8> {
        let mut out = vec![0u8; bytes];
        // SAFETY: the caller keeps `bytes` within the buffer.
        unsafe {
            self.gl
                .bind_buffer(glow::TRANSFORM_FEEDBACK_BUFFER, Some(self.buffer));
            self.gl
                .get_buffer_sub_data(glow::TRANSFORM_FEEDBACK_BUFFER, 0, &mut out);
            self.gl.bind_buffer(glow::TRANSFORM_FEEDBACK_BUFFER, None);
        }
        out
    }
}

impl Drop for Feedback {
    fn drop(&mut self) {
        // SAFETY: the objects belong to this context and are not used afterwards.
        unsafe {
            self.gl.delete_buffer(self.buffer);
            self.gl.delete_query(self.query);
        }
    }
}
