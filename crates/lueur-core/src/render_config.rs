//! The render options of a frame: how the renderer draws what the frame
//! holds, as opposed to what it draws. They travel in the frame data, so
//! the renderer has no setting of its own that a caller must keep in step.
//! A frame's options are built in one place, [`RenderConfig::new`], from
//! the settings and the [`RenderChoices`] its application made.
//!
//! Plain data, no GL: lueur-gl maps each option to programs and GL state.

use crate::settings::{ColorSpace, Settings, TextureFilter};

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
    /// The lit fragment shaders take what they read from the blocks from
    /// flat inputs the vertex shader fills (`LUEUR_FLAT_INPUTS`), where
    /// they fit the driver's limit; the pictures are the same.
    pub flat_inputs: bool,
    /// Polygons drawn as their edges.
    pub wireframe: bool,
}

impl Default for RenderConfig {
    fn default() -> Self {
        Self::new(&Settings::default(), RenderChoices::default())
    }
}

/// The render options that are not settings: made by the application for
/// its driver and its scene, or forced by a front door (`--shader-mode`,
/// `--floor`), and kept by it from frame to frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderChoices {
    /// How the lit programs read their switches.
    pub shader_mode: ShaderMode,
    /// See [`RenderConfig::flat_inputs`].
    pub flat_inputs: bool,
    /// See [`RenderConfig::floor`].
    pub floor: bool,
}

impl RenderConfig {
    /// The options of a frame drawn with `settings` and `choices`: the
    /// settings' texture filter, colour space, samples and wireframe, and
    /// the rest as chosen.
    pub fn new(settings: &Settings, choices: RenderChoices) -> Self {
        Self {
            shader_mode: choices.shader_mode,
            texture_filter: settings.texture_filter,
            color_space: settings.color_space,
            msaa_samples: settings.msaa_samples,
            floor: choices.floor,
            flat_inputs: choices.flat_inputs,
            wireframe: settings.wireframe,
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
        assert!(!c.flat_inputs);
        assert!(!c.wireframe);
        assert_eq!(ShaderMode::Specialized.label(), "specialized");
    }

    #[test]
    fn a_config_takes_the_settings_options_and_the_choices_as_made() {
        let settings = Settings {
            texture_filter: TextureFilter::Nearest,
            color_space: ColorSpace::Srgb,
            msaa_samples: 4,
            wireframe: true,
            ..Settings::default()
        };
        let choices = RenderChoices {
            shader_mode: ShaderMode::Specialized,
            flat_inputs: true,
            floor: true,
        };
        assert_eq!(
            RenderConfig::new(&settings, choices),
            RenderConfig {
                shader_mode: ShaderMode::Specialized,
                texture_filter: TextureFilter::Nearest,
                color_space: ColorSpace::Srgb,
                msaa_samples: 4,
                floor: true,
                flat_inputs: true,
                wireframe: true,
            }
        );
    }
}
