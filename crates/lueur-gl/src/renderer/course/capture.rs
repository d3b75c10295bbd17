//! What the course's terrain program emits, read back with transform
//! feedback: the clip-space position of every vertex its evaluation
//! shader writes, in primitive order, and which primitives they make.
//! The grader judges the terrain's geometry (its heights, its levels)
//! from these, apart from its colour, which the fragment shader gives.
//!
//! The program is linked again from the same files with `gl_Position`
//! captured: the folder's own program is left as it is.

use glow::HasContext;
use lueur_core::extract::FrameData;

use super::{CourseProgram, Renderer, sources, wrap};
use crate::renderer::capture::{CaptureTarget, f32_at, restore_bindings};
use crate::renderer::feedback::Feedback;
use crate::shader::ShaderError;

/// The primitives an evaluation shader makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TessPrimitives {
    /// `quads` or `triangles`: a surface.
    Triangles,
    /// `isolines`: lines, no surface.
    Lines,
    /// `point_mode`: points, no surface.
    Points,
}

impl TessPrimitives {
    /// Vertices per primitive.
    pub fn vertices(self) -> usize {
        match self {
            Self::Triangles => 3,
            Self::Lines => 2,
            Self::Points => 1,
        }
    }
}

/// The course terrain program's output for one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct CourseTerrainCapture {
    /// What its evaluation shader makes.
    pub primitives: TessPrimitives,
    /// `gl_Position` of each vertex, `primitives.vertices()` per primitive.
    pub clip: Vec<[f32; 4]>,
}

impl Renderer {
    /// Captures what the course's terrain program emits for `frame`'s
    /// terrain, with transform feedback and rasterisation off.
    pub fn capture_course_terrain(
        &mut self,
        frame: &FrameData,
    ) -> Result<CourseTerrainCapture, ShaderError> {
        if frame.terrain.is_none() {
            return Err(ShaderError::Gl("the frame has no terrain".into()));
        }
        let max_level = self.limits.max_tess_gen_level.max(1) as usize;
        let gl = std::sync::Arc::clone(&self.gl);
        let host = self
            .course
            .as_mut()
            .ok_or_else(|| ShaderError::Gl("no course shaders in use".into()))?;
        let raw = sources::link_with_feedback(
            &gl,
            &host.shaders,
            CourseProgram::Terrain,
            &["gl_Position"],
        )?;
        let linked = wrap(&gl, raw, CourseProgram::Terrain);
        // SAFETY: queries of the program just linked.
        let primitives = unsafe {
            let point = gl.get_program_parameter_i32(raw, glow::TESS_GEN_POINT_MODE) != 0;
            let mode = gl.get_program_parameter_i32(raw, glow::TESS_GEN_MODE) as u32;
            match (point, mode) {
                (true, _) => TessPrimitives::Points,
                (false, glow::ISOLINES) => TessPrimitives::Lines,
                _ => TessPrimitives::Triangles,
            }
        };
        // A patch at the driver's largest level makes fewer than
        // 2 (L + 2)² triangles, whatever the shader asks.
        let capacity = 6 * (max_level + 2) * (max_level + 2);
        let feedback = Feedback::new(&gl, capacity * 16)?;
        let target = CaptureTarget::bind(&gl)?;
        let bound = host.bind_terrain(&linked, frame, &self.store);
        let kind = match primitives {
            TessPrimitives::Triangles => glow::TRIANGLES,
            TessPrimitives::Lines => glow::LINES,
            TessPrimitives::Points => glow::POINTS,
        };
        // SAFETY: the buffer holds `capacity` vertices, more than one patch
        // can make; rasterisation is off while capturing.
        unsafe {
            gl.enable(glow::RASTERIZER_DISCARD);
            if bound {
                feedback.capture(&gl, kind, || gl.draw_arrays(glow::PATCHES, 0, 4));
            }
            gl.disable(glow::RASTERIZER_DISCARD);
        }
        let emitted = if bound {
            feedback.primitives() as usize * primitives.vertices()
        } else {
            0
        };
        let count = emitted.min(capacity / primitives.vertices() * primitives.vertices());
        // SAFETY: `count` vertices of 16 bytes lie within the buffer.
        let bytes = unsafe { feedback.read(count * 16) };
        drop(target);
        restore_bindings(&gl);
        drop(linked);
        let clip = (0..count)
            .map(|v| std::array::from_fn(|c| f32_at(&bytes, 4 * v + c)))
            .collect();
        Ok(CourseTerrainCapture { primitives, clip })
    }
}
