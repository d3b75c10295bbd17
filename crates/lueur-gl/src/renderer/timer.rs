//! GPU time per frame, from a `GL_TIME_ELAPSED` query around the draws
//! (meaningful on a real GPU only: llvmpipe's answers mean nothing).

use std::sync::Arc;

use glow::HasContext;

use super::Renderer;

/// The query, once enabled, and whether a result is waiting in it.
/// Dropping it frees the query.
pub(crate) struct GpuTimer {
    gl: Arc<glow::Context>,
    query: Option<glow::Query>,
    pending: bool,
}

impl GpuTimer {
    pub(crate) fn new(gl: &Arc<glow::Context>) -> Self {
        Self {
            gl: Arc::clone(gl),
            query: None,
            pending: false,
        }
    }

    /// Starts timing the commands that follow, unless timing is off or
    /// the last result has not been read; returns whether it started.
    pub(crate) fn begin(&self) -> bool {
        match self.query {
            Some(q) if !self.pending => {
                // SAFETY: the query belongs to this context; one query is active at a time.
                unsafe { self.gl.begin_query(glow::TIME_ELAPSED, q) };
                true
            }
            _ => false,
        }
    }

    /// Ends the timing begun by [`Self::begin`].
    pub(crate) fn end(&mut self) {
        // SAFETY: ends the query begun by `begin`.
        unsafe { self.gl.end_query(glow::TIME_ELAPSED) };
        self.pending = true;
    }
}

impl Drop for GpuTimer {
    fn drop(&mut self) {
        if let Some(q) = self.query {
            // SAFETY: the query belongs to this context and is not used afterwards.
            unsafe { self.gl.delete_query(q) };
        }
    }
}

impl Renderer {
    /// Times each frame on the GPU with a `GL_TIME_ELAPSED` query (only
    /// meaningful on a real GPU; llvmpipe's answers mean nothing).
    pub fn enable_gpu_timer(&mut self) -> Result<(), String> {
        if self.timer.query.is_none() {
            // SAFETY: query creation on the current context.
            self.timer.query = Some(unsafe { self.gl.create_query()? });
        }
        Ok(())
    }

    /// The GPU time of the last frame drawn since the previous call, in
    /// milliseconds; waits for the result.
    pub fn gpu_time_ms(&mut self) -> Option<f64> {
        let q = self.timer.query?;
        if !std::mem::take(&mut self.timer.pending) {
            return None;
        }
        // SAFETY: the query has ended; reading its result waits for it.
        let ns = unsafe { self.gl.get_query_parameter_u64(q, glow::QUERY_RESULT) };
        Some(ns as f64 * 1e-6)
    }
}
