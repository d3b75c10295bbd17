//! The uniform buffers of the lit programs: where each draw's `FrontMaterial` and `varsUnif` lie in
//! the frame's buffer, and the upload — at most one write per buffer per
//! frame (`LightSource`, `LightModel`, and one buffer holding every draw's
//! `FrontMaterial` and `varsUnif`, bound by range), none for a buffer whose
//! bytes did not change.

use std::sync::Arc;

use glow::HasContext;
use lueur_core::extract::FrameData;
use lueur_core::gpu::{GpuLightModel, GpuMaterial, GpuVarsUnif};

use super::Renderer;
use super::interface::{BlockSizes, binding};

fn round_up(n: usize, align: usize) -> usize {
    n.div_ceil(align.max(1)) * align.max(1)
}

/// Where each slot's `FrontMaterial` and `varsUnif` lie in the draw
/// buffer: every material first, then every `varsUnif`, each entry on the
/// driver's offset alignment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(crate) struct BlockLayout {
    /// Bytes bound for one `FrontMaterial`.
    material_size: usize,
    /// Bytes from one slot's material to the next.
    material_stride: usize,
    /// Offset of slot 0's `varsUnif`.
    vars_base: usize,
    /// Bytes bound for one `varsUnif`.
    vars_size: usize,
    /// Bytes from one slot's `varsUnif` to the next.
    vars_stride: usize,
}

impl BlockLayout {
    /// The layout of `slots` slots for blocks of `sizes` (never smaller
    /// than the Rust mirrors) at offsets aligned to `align` bytes.
    fn new(sizes: BlockSizes, slots: usize, align: usize) -> Self {
        let material_size = sizes.material.max(std::mem::size_of::<GpuMaterial>());
        let vars_size = sizes.vars.max(std::mem::size_of::<GpuVarsUnif>());
        let material_stride = round_up(material_size, align);
        Self {
            material_size,
            material_stride,
            vars_base: round_up(slots * material_stride, align),
            vars_size,
            vars_stride: round_up(vars_size, align),
        }
    }

    fn material_at(&self, slot: usize) -> usize {
        slot * self.material_stride
    }

    fn vars_at(&self, slot: usize) -> usize {
        self.vars_base + slot * self.vars_stride
    }
}

/// What one upload wrote.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Upload {
    /// Where the draws' blocks are.
    pub layout: BlockLayout,
    /// Bytes written.
    pub bytes: usize,
    /// Buffer writes made.
    pub writes: u32,
}

/// A uniform buffer and the bytes it holds: a frame whose blocks are the
/// bytes already there leaves it alone, which is every frame of a still
/// scene, so the driver's copy and reallocation are paid only on change.
struct HeldBuffer {
    buffer: glow::Buffer,
    held: Vec<u8>,
}

impl HeldBuffer {
    fn new(gl: &glow::Context) -> Result<Self, String> {
        // SAFETY: buffer creation on the current context.
        let buffer = unsafe { gl.create_buffer()? };
        Ok(Self {
            buffer,
            held: Vec::new(),
        })
    }

    /// Gives the buffer `bytes` unless it holds them already; returns the
    /// bytes written. `bytes` is left holding the buffer's former bytes.
    fn put(&mut self, gl: &glow::Context, bytes: &mut Vec<u8>) -> usize {
        if *bytes == self.held {
            return 0;
        }
        // SAFETY: copies from a slice of the size passed.
        unsafe {
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(self.buffer));
            gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, bytes, glow::STREAM_DRAW);
        }
        std::mem::swap(bytes, &mut self.held);
        self.held.len()
    }
}

/// The three uniform buffers a frame writes. Dropping them frees them.
pub(crate) struct UniformBuffers {
    gl: Arc<glow::Context>,
    light: HeldBuffer,
    model: HeldBuffer,
    draws: HeldBuffer,
    scratch: Vec<u8>,
}

impl UniformBuffers {
    pub(crate) fn new(gl: &Arc<glow::Context>) -> Result<Self, String> {
        Ok(Self {
            gl: Arc::clone(gl),
            light: HeldBuffer::new(gl)?,
            model: HeldBuffer::new(gl)?,
            draws: HeldBuffer::new(gl)?,
            scratch: Vec::new(),
        })
    }

    /// Writes the frame's blocks that changed, padded to the `sizes` the
    /// driver expects, with offsets aligned to `align`; binds the two
    /// blocks every draw shares. Each draw's
    /// `varsUnif` is made here from its typed switches and values, the
    /// only place the std140 block is built.
    pub(crate) fn upload(&mut self, frame: &FrameData, sizes: BlockSizes, align: usize) -> Upload {
        let slots = frame.materials.len().min(frame.vars.len());
        let layout = BlockLayout::new(sizes, slots, align);
        let gl = &*self.gl;
        let mut written = [0; 3];

        self.scratch.clear();
        frame
            .light_source
            .write_to(frame.light_count, &mut self.scratch);
        if self.scratch.len() < sizes.light_source {
            self.scratch.resize(sizes.light_source, 0);
        }
        written[0] = self.light.put(gl, &mut self.scratch);

        self.scratch.clear();
        self.scratch
            .extend_from_slice(bytemuck::bytes_of(&frame.light_model));
        let lm = sizes.light_model.max(std::mem::size_of::<GpuLightModel>());
        self.scratch.resize(lm, 0);
        written[1] = self.model.put(gl, &mut self.scratch);

        self.scratch.clear();
        self.scratch.resize(layout.vars_at(slots.max(1)), 0);
        for (i, m) in frame.materials.iter().take(slots).enumerate() {
            let at = layout.material_at(i);
            self.scratch[at..at + std::mem::size_of::<GpuMaterial>()]
                .copy_from_slice(bytemuck::bytes_of(m));
        }
        for (i, v) in frame.vars.iter().take(slots).enumerate() {
            let at = layout.vars_at(i);
            let block = GpuVarsUnif::from(v);
            self.scratch[at..at + std::mem::size_of::<GpuVarsUnif>()]
                .copy_from_slice(bytemuck::bytes_of(&block));
        }
        written[2] = self.draws.put(gl, &mut self.scratch);
        // Bound every frame: another renderer on this context, or the
        // course's blocks, may hold these binding points now.
        // SAFETY: binds whole buffers of this context.
        unsafe {
            gl.bind_buffer_base(
                glow::UNIFORM_BUFFER,
                binding::LIGHT_SOURCE,
                Some(self.light.buffer),
            );
            gl.bind_buffer_base(
                glow::UNIFORM_BUFFER,
                binding::LIGHT_MODEL,
                Some(self.model.buffer),
            );
        }
        Upload {
            layout,
            bytes: written.iter().sum(),
            writes: written.iter().filter(|&&n| n > 0).count() as u32,
        }
    }

    /// Binds slot `slot`'s `FrontMaterial` and `varsUnif`.
    pub(crate) fn bind_slot(&self, slot: u32, layout: &BlockLayout) {
        let slot = slot as usize;
        // SAFETY: the ranges lie inside the buffer written by `upload`.
        unsafe {
            self.gl.bind_buffer_range(
                glow::UNIFORM_BUFFER,
                binding::MATERIAL,
                Some(self.draws.buffer),
                layout.material_at(slot) as i32,
                layout.material_size as i32,
            );
            self.gl.bind_buffer_range(
                glow::UNIFORM_BUFFER,
                binding::VARS,
                Some(self.draws.buffer),
                layout.vars_at(slot) as i32,
                layout.vars_size as i32,
            );
        }
    }
}

impl Drop for UniformBuffers {
    fn drop(&mut self) {
        // SAFETY: the buffers belong to this context and nothing uses them
        // after the renderer is gone.
        unsafe {
            self.gl.delete_buffer(self.light.buffer);
            self.gl.delete_buffer(self.model.buffer);
            self.gl.delete_buffer(self.draws.buffer);
        }
    }
}

impl Renderer {
    /// Writes the frame's uniform buffers and records what it cost.
    pub(crate) fn upload_blocks(&mut self, frame: &FrameData, sizes: BlockSizes) -> BlockLayout {
        let start = web_time::Instant::now();
        let align = self.limits.ubo_offset_alignment as usize;
        let upload = self.blocks.upload(frame, sizes, align);
        self.stats.upload_secs = start.elapsed().as_secs_f64();
        self.stats.uniform_bytes = upload.bytes;
        self.stats.uniform_writes = upload.writes;
        upload.layout
    }
}
