//! The viewer's modes and quality knobs: what the keys of Appendix A toggle
//! and cycle. Plain data with no behaviour beyond cycling and clamping, so
//! the systems, the extraction, the state report and the scene files all
//! read one source.

use std::fmt;

use serde::Serialize;
use serde::de::{self, Deserialize, Deserializer, Visitor};

/// Cycles through the variants of a small enum, in declaration order. The
/// state report writes a variant by its Rust name; a scene file gives it
/// by its label, as a string.
macro_rules! cycling_enum {
    ($(#[$meta:meta])* $name:ident { $($(#[$vmeta:meta])* $variant:ident => $label:literal),+ $(,)? }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
        pub enum $name {
            $($(#[$vmeta])* $variant),+
        }

        impl $name {
            /// Every variant, in the order the key cycles through them.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The next variant, wrapping around after the last.
            pub fn next(self) -> Self {
                let i = Self::ALL.iter().position(|v| *v == self).unwrap_or(0);
                Self::ALL[(i + 1) % Self::ALL.len()]
            }

            /// Position in [`Self::ALL`], as sent to the shaders.
            pub fn index(self) -> usize {
                Self::ALL.iter().position(|v| *v == self).unwrap_or(0)
            }

            /// Short lowercase name used in the state report and the HUD.
            pub fn label(self) -> &'static str {
                match self {
                    $($name::$variant => $label),+
                }
            }

            /// Parses a [`Self::label`] back into the variant.
            pub fn from_label(label: &str) -> Option<Self> {
                Self::ALL.iter().copied().find(|v| v.label() == label)
            }
        }

        impl<'de> Deserialize<'de> for $name {
            fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
                deserializer.deserialize_str(LabelVisitor {
                    kind: stringify!($name),
                    parse: $name::from_label,
                    labels: &[$($label),+],
                })
            }
        }
    };
}

/// Reads a cycling enum from its label, and names every label when the
/// string is none of them.
struct LabelVisitor<T> {
    kind: &'static str,
    parse: fn(&str) -> Option<T>,
    labels: &'static [&'static str],
}

impl<T> Visitor<'_> for LabelVisitor<T> {
    type Value = T;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a {} name: one of {}", self.kind, self.labels.join(", "))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<T, E> {
        (self.parse)(v).ok_or_else(|| {
            E::custom(format!(
                "`{v}` is not a {}: expected one of {}",
                self.kind,
                self.labels.join(", ")
            ))
        })
    }
}

cycling_enum! {
    /// Where the lighting is evaluated (`typeIllumination`).
    Illumination {
        /// Per vertex, colours interpolated across the triangle.
        Gouraud => "gouraud",
        /// Per fragment, normals interpolated across the triangle.
        Phong => "phong",
    }
}

cycling_enum! {
    /// Which vectors the specular term uses (`utiliseBlinn`).
    Specular {
        /// `reflect(-L, N) · O`.
        Phong => "phong",
        /// `normalize(L + O) · N`.
        Blinn => "blinn",
    }
}

cycling_enum! {
    /// How a spot's cone fades (`utiliseDirect`).
    SpotStyle {
        /// `(cos γ)^c` inside the cone, a hard edge.
        OpenGl => "opengl",
        /// `smoothstep(cos θouter, cos θinner, cos γ)`, a soft edge.
        Direct3D => "direct3d",
    }
}

cycling_enum! {
    /// The camera's projection.
    Projection {
        /// 35° vertical field of view.
        Perspective => "perspective",
        /// A box of half-height 8.
        Orthographic => "orthographic",
    }
}

cycling_enum! {
    /// The model shown by the TP viewer, cycled by `m`.
    ModelKind {
        /// Per-face normals and texture coordinates.
        Cube => "cube",
        /// A ring around the vertical axis.
        Torus => "torus",
        /// Latitude/longitude sphere, Earth-ready coordinates.
        Sphere => "sphere",
        /// Newell's Bézier teapot.
        Teapot => "teapot",
        /// Capped cylinder.
        Cylinder => "cylinder",
        /// Capped cone.
        Cone => "cone",
    }
}

cycling_enum! {
    /// The colour texture, cycled by `t` (`iTexCoul` is its index).
    ColorTexture {
        /// No colour texture.
        None => "none",
        /// NASA's day map.
        Earth => "earth",
        /// 8×8 black and white squares.
        Checkerboard => "checkerboard",
        /// Irregular stone blocks.
        Wall => "wall",
        /// Brushed metal.
        Metal => "metal",
        /// Voronoi tiles.
        Mosaic => "mosaic",
    }
}

cycling_enum! {
    /// The normal texture, cycled by `e` (`iTexNorm` is its index).
    NormalTexture {
        /// No normal texture.
        None => "none",
        /// Bevelled cells.
        Stone => "stone",
        /// Tiled hemispheres.
        Bubbles => "bubbles",
        /// Rough blocks.
        Wall => "wall",
        /// Running-bond bricks.
        Brick => "brick",
        /// Traces and pads.
        Circuit => "circuit",
    }
}

cycling_enum! {
    /// How textures are filtered (F5, and a knob of the bench).
    TextureFilter {
        /// `GL_NEAREST`.
        Nearest => "nearest",
        /// `GL_LINEAR` without mipmaps, the course's choice and the default.
        Linear => "linear",
        /// `GL_LINEAR_MIPMAP_LINEAR` (trilinear).
        Mipmapped => "mipmapped",
    }
}

cycling_enum! {
    /// What the terrain is drawn from (F7): the tessellation shaders, or,
    /// where there are none (WebGL2), the same patches subdivided on the
    /// CPU at the same levels and lifted in the vertex shader.
    TerrainMesh {
        /// The tessellation control and evaluation shaders (the spec).
        Tessellation => "tessellation",
        /// A grid built on the CPU, rebuilt when the levels change.
        Grid => "grid",
    }
}

// The cycling enums share one derive list, so the default is written out.
#[allow(clippy::derivable_impls)]
impl Default for TextureFilter {
    fn default() -> Self {
        Self::Linear
    }
}

cycling_enum! {
    /// How a normal texture perturbs the normal.
    BumpMode {
        /// The spec's `N = normalize(N + dN)` (Appendix D.2), the default.
        Simplified => "simplified",
        /// Proper tangent-space mapping with per-vertex tangents.
        TangentSpace => "tangent-space",
    }
}

cycling_enum! {
    /// What the 3-D view shows of a course shader folder (F9): the
    /// student's picture, lueur's reference of the same state beside it,
    /// or their difference.
    CompareView {
        /// The student's picture alone, the default.
        Yours => "yours",
        /// The student's picture left of a line, lueur's reference right
        /// of it ([`Settings::compare_split`]).
        Split => "split",
        /// The difference of the two, amplified through a colour scale.
        Difference => "difference",
    }
}

// The cycling enums share one derive list, so the default is written out.
#[allow(clippy::derivable_impls)]
impl Default for CompareView {
    fn default() -> Self {
        Self::Yours
    }
}

cycling_enum! {
    /// What the stored 8-bit colours mean to the lighting (F6).
    ColorSpace {
        /// The course's look, the default: textures lit as stored, the
        /// result written as computed.
        Course => "course",
        /// sRGB-correct: colour textures decoded from sRGB, lighting in
        /// linear space (the light and material numbers taken as linear
        /// values), the result encoded back to sRGB.
        Srgb => "srgb",
    }
}

// The cycling enums share one derive list, so the default is written out.
#[allow(clippy::derivable_impls)]
impl Default for ColorSpace {
    fn default() -> Self {
        Self::Course
    }
}

/// Bounds of the values the keys change; the scene or the HUD may set
/// others within the same bounds.
pub mod limits {
    /// Shininess reached by `h`/`b`.
    pub const SHININESS: (f32, f32) = (0.1, 10_000.0);
    /// Spot opening angle in degrees.
    pub const SPOT_ANGLE_DEG: (f32, f32) = (0.0, 90.0);
    /// Spot exponent.
    pub const SPOT_EXPONENT: (f32, f32) = (0.0, 100.0);
    /// Step of `c`/`f` and of one wheel notch, in degrees.
    pub const SPOT_ANGLE_STEP_DEG: f32 = 1.0;
    /// Step of `w`/`s`.
    pub const SPOT_EXPONENT_STEP: f32 = 1.0;
    /// Factor of `h`/`b`.
    pub const SHININESS_FACTOR: f32 = 1.1;
}

/// Every mode of the viewer.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Settings {
    /// Gouraud or Phong (`p`).
    pub illumination: Illumination,
    /// Phong or Blinn specular (`r`).
    pub specular: Specular,
    /// Spots instead of point lights (`y`).
    pub spots: bool,
    /// OpenGL or Direct3D spot (`d`).
    pub spot_style: SpotStyle,
    /// Normals shown as colours (`n`).
    pub show_normals: bool,
    /// Axes and light markers (`x`).
    pub show_axes: bool,
    /// Wireframe (`g`).
    pub wireframe: bool,
    /// Perspective or orthographic (`/`).
    pub projection: Projection,
    /// The displayed model (`m`).
    pub model: ModelKind,
    /// The colour texture (`t`).
    pub color_texture: ColorTexture,
    /// The normal texture (`e`).
    pub normal_texture: NormalTexture,
    /// How the normal texture is applied (F2).
    pub bump_mode: BumpMode,
    /// Texture filtering (F5).
    pub texture_filter: TextureFilter,
    /// The course's look or sRGB-correct lighting (F6).
    pub color_space: ColorSpace,
    /// The terrain is drawn (`9`); the TP scene hides its model meanwhile.
    pub show_terrain: bool,
    /// Terrain lit and textured like the model, instead of coloured by
    /// its height as the spec asks (F3).
    pub terrain_lit: bool,
    /// What the terrain is drawn from (F7).
    pub terrain_mesh: TerrainMesh,
    /// Inner tessellation level (`i`/`k`, `u`/`j`).
    pub tess_inner: u32,
    /// Outer tessellation level (`o`/`l`, `u`/`j`).
    pub tess_outer: u32,
    /// The driver's `GL_MAX_TESS_GEN_LEVEL` (without tessellation shaders,
    /// the grid's limit); levels are clamped to it.
    pub max_tess_level: u32,
    /// What has a `Spin` turns and the lights orbit (SPACE).
    pub auto_rotate: bool,
    /// Texture sliding time advances (`a`).
    pub time_running: bool,
    /// Key help overlay (F1).
    pub show_help: bool,
    /// Samples per pixel, 1 for none (F8, `--msaa`).
    pub msaa_samples: u32,
    /// The driver's `GL_MAX_SAMPLES`; F8 cycles up to it.
    pub max_samples: u32,
    /// A course folder's picture against lueur's reference (F9).
    pub compare: CompareView,
    /// Where the split view's line is, as a fraction of the view's width
    /// from its left edge, in `[0, 1]`.
    pub compare_split: f32,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            illumination: Illumination::Phong,
            specular: Specular::Phong,
            spots: false,
            spot_style: SpotStyle::OpenGl,
            show_normals: false,
            show_axes: true,
            wireframe: false,
            projection: Projection::Perspective,
            model: ModelKind::Cube,
            color_texture: ColorTexture::None,
            normal_texture: NormalTexture::None,
            bump_mode: BumpMode::Simplified,
            texture_filter: TextureFilter::Linear,
            color_space: ColorSpace::Course,
            show_terrain: false,
            terrain_lit: false,
            terrain_mesh: TerrainMesh::Tessellation,
            tess_inner: 8,
            tess_outer: 8,
            max_tess_level: 64,
            auto_rotate: false,
            time_running: false,
            show_help: false,
            msaa_samples: 1,
            max_samples: 4,
            compare: CompareView::Yours,
            compare_split: 0.5,
        }
    }
}

impl Settings {
    /// Adds `delta` to a tessellation level, keeping it in
    /// `[1, max_tess_level]`: a level of 0 would discard the patch.
    pub fn step_tess_level(&self, level: u32, delta: i32) -> u32 {
        let max = self.max_tess_level.max(1) as i64;
        (level as i64 + delta as i64).clamp(1, max) as u32
    }

    /// The sample counts F8 cycles through: 1 (none), then the powers of
    /// two up to the driver's maximum.
    pub fn msaa_choices(&self) -> Vec<u32> {
        std::iter::successors(Some(1u32), |n| n.checked_mul(2))
            .take_while(|&n| n == 1 || n <= self.max_samples)
            .collect()
    }

    /// The sample count after `msaa_samples` in [`Self::msaa_choices`],
    /// wrapping to none after the largest.
    pub fn next_msaa_samples(&self) -> u32 {
        let choices = self.msaa_choices();
        choices
            .iter()
            .copied()
            .find(|&n| n > self.msaa_samples)
            .unwrap_or(1)
    }

    /// `samples` if the driver takes it (one of [`Self::msaa_choices`]);
    /// otherwise why not, naming the maximum.
    pub fn check_msaa(&self, samples: u32) -> Result<u32, String> {
        let choices = self.msaa_choices();
        if choices.contains(&samples) {
            return Ok(samples);
        }
        let list: Vec<String> = choices.iter().map(u32::to_string).collect();
        let why = if samples > self.max_samples {
            format!("the driver allows at most {} samples", self.max_samples)
        } else {
            "the sample count is a power of two".to_string()
        };
        Err(format!(
            "{samples} samples: {why} (expected {}; 1 turns multisampling off)",
            list.join(", ")
        ))
    }

    /// Re-applies the tessellation bounds, e.g. after the driver's limit is known.
    pub fn clamp_tess_levels(&mut self) {
        self.tess_inner = self.step_tess_level(self.tess_inner, 0);
        self.tess_outer = self.step_tess_level(self.tess_outer, 0);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycles_wrap_in_spec_order() {
        assert_eq!(ModelKind::Cone.next(), ModelKind::Cube);
        let mut m = ModelKind::Cube;
        let mut seen = vec![m.label()];
        for _ in 0..5 {
            m = m.next();
            seen.push(m.label());
        }
        assert_eq!(
            seen,
            ["cube", "torus", "sphere", "teapot", "cylinder", "cone"]
        );
        assert_eq!(ColorTexture::Mosaic.index(), 5);
        assert_eq!(NormalTexture::Circuit.index(), 5);
        assert_eq!(ColorTexture::from_label("earth"), Some(ColorTexture::Earth));
    }

    #[test]
    fn modes_read_their_labels_and_name_every_label_when_wrong() {
        let b: BumpMode = ron::from_str("\"tangent-space\"").unwrap();
        assert_eq!(b, BumpMode::TangentSpace);
        let e = ron::from_str::<SpotStyle>("\"direct\"").unwrap_err();
        let e = e.code.to_string();
        assert!(e.contains("`direct`") && e.contains("SpotStyle"), "{e}");
        assert!(e.contains("opengl, direct3d"), "{e}");
        assert!(ron::from_str::<SpotStyle>("Direct3D").is_err());
    }

    #[test]
    fn msaa_cycles_to_the_driver_s_maximum_and_refuses_past_it() {
        let mut s = Settings {
            max_samples: 4,
            ..Settings::default()
        };
        assert_eq!(s.msaa_choices(), [1, 2, 4]);
        let mut seen = vec![s.msaa_samples];
        for _ in 0..3 {
            s.msaa_samples = s.next_msaa_samples();
            seen.push(s.msaa_samples);
        }
        assert_eq!(seen, [1, 2, 4, 1]);
        assert_eq!(s.check_msaa(4), Ok(4));
        let e = s.check_msaa(8).unwrap_err();
        assert!(e.contains("at most 4") && e.contains("1, 2, 4"), "{e}");
        assert!(s.check_msaa(3).unwrap_err().contains("power of two"));
        assert!(s.check_msaa(0).is_err());
        let none = Settings {
            max_samples: 0,
            ..Settings::default()
        };
        assert_eq!(none.msaa_choices(), [1]);
        assert_eq!(none.next_msaa_samples(), 1);
    }

    #[test]
    fn tess_levels_never_leave_their_range() {
        let s = Settings {
            max_tess_level: 64,
            ..Settings::default()
        };
        assert_eq!(s.step_tess_level(1, -1), 1);
        assert_eq!(s.step_tess_level(64, 1), 64);
        assert_eq!(s.step_tess_level(8, -1000), 1);
        let broken = Settings {
            max_tess_level: 0,
            ..Settings::default()
        };
        assert_eq!(broken.step_tess_level(5, 3), 1);
    }
}
