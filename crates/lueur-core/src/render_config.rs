//! The render options of a frame: how the renderer draws what the frame
//! holds, as opposed to what it draws. They travel in the frame data, so
//! the renderer has no setting of its own that a caller must keep in step.
//!
//! Plain data, no GL: lueur-gl maps each option to programs and GL state.

use crate::settings::{ColorSpace, TextureFilter};

/// How the lit programs read the shader switches of `varsUnif`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ShaderMode {
    /// One program branching on the `varsUnif` uniforms (the spec's way).
    #[default]
    Uniform,
    /// One program per combination of switches, with the others compiled out.
    Specialized,
}

impl ShaderMode {
    /// The name `--shader-mode` takes and the state report prints.
    pub fn label(self) -> &'static str {
        match self {
            Self::Uniform => "uniform",
            Self::Specialized => "specialized",
        }
    }
}

/// The options one frame is drawn with. A new option is a new field with
/// a default that draws what lueur drew before it existed, so code that
/// fills the fields it knows, from `RenderConfig::default()`, keeps
/// working.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RenderConfig {
    /// How the lit programs read their switches.
    pub shader_mode: ShaderMode,
    /// How colour, normal and night textures are filtered (heightmaps are
    /// always bilinear).
    pub texture_filter: TextureFilter,
    /// The course's look, or colour textures decoded from sRGB, lighting
    /// in linear space and the framebuffer encoded back to sRGB (normal
    /// maps and heightmaps are linear data in both).
    pub color_space: ColorSpace,
    /// Samples per pixel (1: no multisampling). The renderer draws such a
    /// frame multisampled and resolves it into the target, up to the
    /// driver's maximum; a target that is multisampled already or holds
    /// the tests' AOVs is drawn into as it is.
    pub msaa_samples: u32,
    /// The cost floor: every lit mesh drawn with the same vertices and
    /// colour texture by a program that writes only the texel (no
    /// lighting, no discard), to measure what the lighting costs above it.
    pub floor: bool,
}

impl Default for RenderConfig {
    fn default() -> Self {
        Self {
            shader_mode: ShaderMode::default(),
            texture_filter: TextureFilter::default(),
            color_space: ColorSpace::default(),
            msaa_samples: 1,
            floor: false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_config_is_the_spec_s_uniform_programs_with_linear_filtering_the_course_s_look_and_no_msaa()
     {
        let c = RenderConfig::default();
        assert_eq!(c.shader_mode, ShaderMode::Uniform);
        assert_eq!(c.texture_filter, TextureFilter::Linear);
        assert_eq!(c.color_space, ColorSpace::Course);
        assert_eq!(c.msaa_samples, 1);
        assert!(!c.floor);
        assert_eq!(ShaderMode::Specialized.label(), "specialized");
    }
}
