//! A course folder's picture against lueur's reference of the same state
//! (F9): both are drawn into textures of the view's size, then one
//! full-view pass shows them split by a line, or their difference through
//! a colour scale. The scale is written once here for the CPU
//! ([`difference_colour`]) and, knot for knot, in the pass's GLSL; a test
//! holds the two together.

use std::sync::Arc;

use glow::HasContext;

use crate::target::{Offscreen, Target};

/// 8-bit steps of difference (the largest over R, G and B) the colour
/// scale spans: black at 0, red from here on.
pub const DIFFERENCE_RANGE_STEPS: f32 = 32.0;

/// The colour scale's knots, evenly spaced over
/// `[0, DIFFERENCE_RANGE_STEPS]`: black, blue, green, yellow, red.
pub const DIFFERENCE_KNOTS: [[f32; 3]; 5] = [
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.0, 1.0, 0.0],
    [1.0, 1.0, 0.0],
    [1.0, 0.0, 0.0],
];

/// Half the width of the split view's line, in pixels.
pub const SPLIT_LINE_HALF_WIDTH: f32 = 1.0;

/// The colour the difference view gives a difference of `steps` 8-bit
/// steps: piecewise linear through [`DIFFERENCE_KNOTS`], so equal pixels
/// are black and no step of rounding jumps a colour.
pub fn difference_colour(steps: f32) -> [f32; 3] {
    let t = if steps.is_finite() {
        (steps / DIFFERENCE_RANGE_STEPS).clamp(0.0, 1.0)
    } else {
        1.0
    };
    let x = t * (DIFFERENCE_KNOTS.len() - 1) as f32;
    let i = (x.floor() as usize).min(DIFFERENCE_KNOTS.len() - 2);
    let f = x - i as f32;
    let (a, b) = (DIFFERENCE_KNOTS[i], DIFFERENCE_KNOTS[i + 1]);
    [0, 1, 2].map(|c| a[c] + (b[c] - a[c]) * f)
}

/// What the pass shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Composite {
    /// The student's picture left of `x` pixels, the reference right of
    /// it, a light line between.
    Split {
        /// The line's position, in pixels from the view's left edge.
        x: f32,
    },
    /// The difference through [`difference_colour`].
    Difference,
}

const VERTEX: &str = "#version 410 core
void main()
{
    // One triangle that covers the view.
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
";

const FRAGMENT: &str = "#version 410 core
uniform sampler2D votre;
uniform sampler2D reference;
uniform int mode;
uniform float ligne;
uniform float demiLargeur;
uniform float etendue;
uniform vec3 paliers[5];
out vec4 sortie;
void main()
{
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 a = texelFetch(votre, p, 0);
    vec4 b = texelFetch(reference, p, 0);
    if (mode == 0) {
        float d = abs(gl_FragCoord.x - ligne);
        sortie = d <= demiLargeur ? vec4(1.0) : (gl_FragCoord.x < ligne ? a : b);
        return;
    }
    vec3 e = abs(a.rgb - b.rgb) * 255.0;
    float t = clamp(max(max(e.r, e.g), e.b) / etendue, 0.0, 1.0);
    float x = t * 4.0;
    int i = min(int(floor(x)), 3);
    sortie = vec4(mix(paliers[i], paliers[i + 1], x - float(i)), 1.0);
}
";

/// The two pictures' targets and the pass's program; dropping it frees
/// them.
pub struct ComparePass {
    gl: Arc<glow::Context>,
    program: glow::Program,
    vao: glow::VertexArray,
    targets: Option<(Offscreen, Offscreen)>,
}

impl ComparePass {
    /// Builds the pass's program on the current context (OpenGL 4.1 core
    /// or newer: the course's folders need it anyway).
    pub fn new(gl: &Arc<glow::Context>) -> Result<Self, String> {
        let program = crate::probe::tool_program(gl, "the comparison", VERTEX, FRAGMENT)?;
        // SAFETY: vertex array creation on the current context; the
        // program is deleted if it fails.
        unsafe {
            let vao = match gl.create_vertex_array() {
                Ok(v) => v,
                Err(e) => {
                    gl.delete_program(program);
                    return Err(e);
                }
            };
            Ok(Self {
                gl: Arc::clone(gl),
                program,
                vao,
                targets: None,
            })
        }
    }

    /// The targets the student's picture and the reference are drawn
    /// into, `width`×`height` (made again when the size changes).
    pub fn targets(&mut self, width: u32, height: u32) -> Result<(&Offscreen, &Offscreen), String> {
        let (w, h) = (width.max(1), height.max(1));
        let fits = self
            .targets
            .as_ref()
            .is_some_and(|(a, _)| a.spec.width == w && a.spec.height == h);
        if !fits {
            if let Some((a, b)) = self.targets.take() {
                a.delete(&self.gl);
                b.delete(&self.gl);
            }
            let a = Offscreen::sampled(&self.gl, w, h)?;
            let b = match Offscreen::sampled(&self.gl, w, h) {
                Ok(b) => b,
                Err(e) => {
                    a.delete(&self.gl);
                    return Err(e);
                }
            };
            self.targets = Some((a, b));
        }
        let (a, b) = self.targets.as_ref().ok_or("no targets")?;
        Ok((a, b))
    }

    /// Draws `how` of the two pictures last drawn into [`Self::targets`]
    /// over `target`'s rectangle from its corner, their size.
    pub fn compose(&self, how: Composite, target: Target<'_>) {
        let Some((a, b)) = &self.targets else {
            return;
        };
        let (Some(ta), Some(tb)) = (a.color_texture(), b.color_texture()) else {
            return;
        };
        let (w, h) = (a.spec.width as i32, a.spec.height as i32);
        let gl = &self.gl;
        let p = self.program;
        let knots: Vec<f32> = DIFFERENCE_KNOTS.iter().flatten().copied().collect();
        // SAFETY: state setting and one draw of three vertices from an
        // empty vertex array on the current context; the textures are
        // sampled while no framebuffer they are attached to is bound.
        unsafe {
            match target {
                Target::Default { .. } => gl.bind_framebuffer(glow::FRAMEBUFFER, None),
                Target::Offscreen(o) => {
                    gl.bind_framebuffer(glow::FRAMEBUFFER, Some(o.fbo));
                    gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
                }
            }
            gl.viewport(0, 0, w, h);
            gl.disable(glow::DEPTH_TEST);
            gl.disable(glow::BLEND);
            gl.disable(glow::CULL_FACE);
            gl.disable(glow::SCISSOR_TEST);
            gl.disable(glow::FRAMEBUFFER_SRGB);
            gl.use_program(Some(p));
            let loc = |n: &str| gl.get_uniform_location(p, n);
            gl.uniform_1_i32(loc("votre").as_ref(), 0);
            gl.uniform_1_i32(loc("reference").as_ref(), 1);
            let (mode, x) = match how {
                Composite::Split { x } => (0, x),
                Composite::Difference => (1, 0.0),
            };
            gl.uniform_1_i32(loc("mode").as_ref(), mode);
            gl.uniform_1_f32(loc("ligne").as_ref(), x);
            gl.uniform_1_f32(loc("demiLargeur").as_ref(), SPLIT_LINE_HALF_WIDTH);
            gl.uniform_1_f32(loc("etendue").as_ref(), DIFFERENCE_RANGE_STEPS);
            gl.uniform_3_f32_slice(loc("paliers[0]").as_ref(), &knots);
            gl.active_texture(glow::TEXTURE0);
            gl.bind_texture(glow::TEXTURE_2D, Some(ta));
            gl.active_texture(glow::TEXTURE1);
            gl.bind_texture(glow::TEXTURE_2D, Some(tb));
            gl.bind_vertex_array(Some(self.vao));
            gl.draw_arrays(glow::TRIANGLES, 0, 3);
            gl.bind_vertex_array(None);
            gl.bind_texture(glow::TEXTURE_2D, None);
            gl.active_texture(glow::TEXTURE0);
            gl.bind_texture(glow::TEXTURE_2D, None);
            gl.use_program(None);
            gl.enable(glow::DEPTH_TEST);
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    }
}

impl Drop for ComparePass {
    fn drop(&mut self) {
        // SAFETY: the objects belong to this context and are not used
        // afterwards.
        unsafe {
            self.gl.delete_program(self.program);
            self.gl.delete_vertex_array(self.vao);
        }
        if let Some((a, b)) = self.targets.take() {
            a.delete(&self.gl);
            b.delete(&self.gl);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_is_black_for_equal_pixels_and_passes_through_its_knots() {
        assert_eq!(difference_colour(0.0), [0.0; 3]);
        let n = DIFFERENCE_KNOTS.len() - 1;
        for (i, k) in DIFFERENCE_KNOTS.iter().enumerate() {
            let steps = DIFFERENCE_RANGE_STEPS * i as f32 / n as f32;
            assert_eq!(&difference_colour(steps), k, "knot {i}");
        }
        // Beyond the range, and for nonsense, the last knot.
        assert_eq!(difference_colour(1e30), [1.0, 0.0, 0.0]);
        assert_eq!(difference_colour(f32::NAN), [1.0, 0.0, 0.0]);
        assert_eq!(difference_colour(-3.0), [0.0; 3]);
        // One step is visible: a quarter of the way to full blue.
        let one = difference_colour(1.0);
        assert!(one[2] > 0.1 && one[0] == 0.0 && one[1] == 0.0, "{one:?}");
        // Continuous: a tiny change of the difference moves the colour
        // a tiny way, across every knot.
        for i in 0..=320 {
            let s = i as f32 * 0.1;
            let (a, b) = (difference_colour(s), difference_colour(s + 1e-3));
            assert!(a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-2), "{s}");
        }
    }
}
