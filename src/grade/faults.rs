//! The mistakes the grader can recognise, as knobs of the CPU reference:
//! each knob is one decision a student's shaders make (how the highlight
//! is computed, which way the texture slides, whether the spot's edge is
//! soft…), its first choice is the spec's, and the others are either
//! variants the spec leaves open (accepted) or mistakes, some of which
//! mean the feature is missing. A [`Variant`] sets every knob; the
//! reference is the variant with every knob at its first choice.
//!
//! Each knob belongs to one requirement, so a mistake in one part of the
//! shaders is blamed on that part only, whichever states it shows in.

use lueur_core::settings::{Specular, SpotStyle};

use super::plan::{Requirement, StateSpec, Subject};

/// A decision the shaders make.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Knob {
    /// Lit per vertex or per fragment, against the selected model.
    Interpolation,
    /// The normal normalised after interpolation (or after `matrNormale`).
    NormalUnit,
    /// The lights' positions taken in camera space.
    LightSpace,
    /// The direction to the eye: `−pos`, or a constant `(0, 0, 1)`.
    ViewVector,
    /// The direction to the light normalised.
    LightUnit,
    /// The global ambient term present.
    GlobalAmbient,
    /// Back faces lit with the flipped normal or not.
    BackFaces,
    /// Gouraud colours clamped at the vertices or not.
    VertexClamp,
    /// The specular model used, against the selected one.
    SpecularModel,
    /// Blinn's half vector normalised.
    HalfVector,
    /// `reflect(−L, N)` or `reflect(L, N)`.
    ReflectSign,
    /// The specular term only where `N·L > 0`.
    SpecularGate,
    /// How the colour texel and the lighting combine.
    TextureLight,
    /// Which way `tempsGlissement` moves the texture.
    Slide,
    /// Which texels are discarded.
    Discard,
    /// How the normal texel perturbs the normal.
    Bump,
    /// How the two textures combine.
    Combine,
    /// The spot formula used, against the selected style.
    SpotStyle,
    /// The order of Direct3D's `smoothstep` edges.
    SpotEdges,
    /// `spotAngleOuverture` in degrees or read as radians.
    SpotAngle,
    /// The spot's axis: `mat3(matrVisu) · −spotDirection` or not.
    SpotAxis,
    /// The spot factor on the ambient term or not.
    SpotAmbient,
    /// The OpenGL spot's exponent applied.
    SpotExponent,
    /// The terrain's colour: the vertices' height interpolated, or read
    /// per fragment.
    TerrainColour,
    /// How the height lifts the terrain.
    TerrainHeight,
    /// Where the heightmap is read.
    TerrainLookup,
    /// The tessellation levels follow the uniforms.
    TerrainLevels,
}

/// How a choice counts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// The spec's choice.
    Reference,
    /// A choice the spec leaves open: it passes, and the report says so.
    Accepted,
    /// A mistake.
    Mistake,
    /// The feature is not there at all.
    Missing,
}

use Kind::{Accepted, Missing, Mistake, Reference};

impl Knob {
    /// Every knob.
    pub const ALL: [Knob; 27] = [
        Knob::Interpolation,
        Knob::NormalUnit,
        Knob::LightSpace,
        Knob::ViewVector,
        Knob::LightUnit,
        Knob::GlobalAmbient,
        Knob::BackFaces,
        Knob::VertexClamp,
        Knob::SpecularModel,
        Knob::HalfVector,
        Knob::ReflectSign,
        Knob::SpecularGate,
        Knob::TextureLight,
        Knob::Slide,
        Knob::Discard,
        Knob::Bump,
        Knob::Combine,
        Knob::SpotStyle,
        Knob::SpotEdges,
        Knob::SpotAngle,
        Knob::SpotAxis,
        Knob::SpotAmbient,
        Knob::SpotExponent,
        Knob::TerrainColour,
        Knob::TerrainHeight,
        Knob::TerrainLookup,
        Knob::TerrainLevels,
    ];

    /// The kind of each choice; the first is the reference.
    pub fn kinds(self) -> &'static [Kind] {
        match self {
            Knob::BackFaces | Knob::VertexClamp | Knob::SpotAmbient | Knob::TerrainColour => {
                &[Reference, Accepted]
            }
            Knob::TextureLight => &[Reference, Accepted, Accepted, Mistake, Missing],
            Knob::Slide => &[Reference, Mistake, Mistake, Mistake, Missing],
            Knob::Discard => &[Reference, Missing, Mistake],
            Knob::Bump => &[Reference, Mistake, Mistake, Mistake, Missing],
            Knob::Combine => &[Reference, Mistake, Mistake, Mistake],
            Knob::SpotAxis => &[Reference, Mistake, Mistake],
            Knob::SpotStyle => &[Reference, Mistake, Missing],
            Knob::TerrainHeight => &[Reference, Mistake, Mistake, Missing, Mistake],
            Knob::TerrainLookup => &[
                Reference, Mistake, Mistake, Mistake, Mistake, Mistake, Mistake, Mistake,
            ],
            _ => &[Reference, Mistake],
        }
    }

    /// The requirement this decision belongs to, in a state.
    pub fn owner(self, state: &StateSpec) -> Requirement {
        use Requirement::*;
        match self {
            Knob::Interpolation
            | Knob::NormalUnit
            | Knob::LightSpace
            | Knob::ViewVector
            | Knob::LightUnit
            | Knob::GlobalAmbient
            | Knob::BackFaces
            | Knob::VertexClamp => {
                if state.gouraud() {
                    E2
                } else {
                    E1
                }
            }
            Knob::SpecularModel | Knob::HalfVector | Knob::ReflectSign | Knob::SpecularGate => E3,
            Knob::TextureLight => E7,
            Knob::Slide => E8,
            Knob::Discard => E9,
            Knob::Bump => E11,
            Knob::Combine => E12,
            Knob::SpotStyle
            | Knob::SpotEdges
            | Knob::SpotAngle
            | Knob::SpotAxis
            | Knob::SpotAmbient
            | Knob::SpotExponent => E13,
            Knob::TerrainColour
            | Knob::TerrainHeight
            | Knob::TerrainLookup
            | Knob::TerrainLevels => E10,
        }
    }

    /// Whether this decision can change the picture of `state`.
    pub fn relevant(self, state: &StateSpec) -> bool {
        use lueur_core::settings::{ColorTexture, ModelKind, NormalTexture};
        let color = state.color != ColorTexture::None;
        let normal = state.normal != NormalTexture::None;
        let direct3d = state.spots == Some(SpotStyle::Direct3D);
        match (self, state.subject) {
            (
                Knob::TerrainColour | Knob::TerrainHeight | Knob::TerrainLookup,
                Subject::Terrain { .. },
            ) => true,
            (Knob::TerrainLevels, Subject::Terrain { level }) => level != 8,
            (_, Subject::Terrain { .. }) => false,
            (Knob::TerrainColour | Knob::TerrainHeight | Knob::TerrainLookup, _) => false,
            (Knob::TerrainLevels, _) => false,
            (Knob::BackFaces, Subject::Model(m)) => color || m == ModelKind::Teapot,
            (Knob::VertexClamp, _) => state.gouraud(),
            (Knob::HalfVector, _) => state.specular == Specular::Blinn,
            (Knob::ReflectSign, _) => state.specular == Specular::Phong,
            (Knob::TextureLight | Knob::Discard, _) => color,
            (Knob::Slide, _) => color && state.slide != 0.0,
            (Knob::Bump, _) => normal && !state.gouraud(),
            (Knob::Combine, _) => color && normal,
            (Knob::SpotStyle | Knob::SpotAngle | Knob::SpotAxis | Knob::SpotAmbient, _) => {
                state.spots.is_some()
            }
            (Knob::SpotEdges, _) => direct3d,
            (Knob::SpotExponent, _) => state.spots == Some(SpotStyle::OpenGl),
            _ => true,
        }
    }

    /// What choice `value` means, said of the student's picture.
    pub fn sentence(self, value: u8, state: &StateSpec) -> String {
        let blinn = state.specular == Specular::Blinn;
        let text = match (self, value) {
            (_, 0) => "as the spec asks",
            (Knob::Interpolation, _) if state.gouraud() => {
                "the lighting is computed per fragment (Phong) when Gouraud is selected"
            }
            (Knob::Interpolation, _) => {
                "the lighting is computed per vertex (Gouraud) when Phong is selected"
            }
            (Knob::NormalUnit, _) if state.gouraud() => {
                "the normal is not normalised after matrNormale"
            }
            (Knob::NormalUnit, _) => "the normal is not normalised after interpolation",
            (Knob::LightSpace, _) => {
                "the lights are placed in world space (matrVisu not applied to LightSource.position)"
            }
            (Knob::ViewVector, _) => "the direction to the eye is the constant (0, 0, 1), not −pos",
            (Knob::LightUnit, _) => "the direction to the light is not normalised",
            (Knob::GlobalAmbient, _) => {
                "the global ambient term (FrontMaterial.ambient × LightModel.ambient) is missing"
            }
            (Knob::BackFaces, _) => "back faces are lit with the flipped normal (accepted)",
            (Knob::VertexClamp, _) => {
                "the vertex colours are interpolated before clamping (accepted)"
            }
            (Knob::SpecularModel, _) if blinn => "the highlight is Phong's when Blinn is selected",
            (Knob::SpecularModel, _) => "the highlight is Blinn's when Phong is selected",
            (Knob::HalfVector, _) => "Blinn's half vector L + O is not normalised",
            (Knob::ReflectSign, _) => {
                "reflect() is given L instead of −L: the highlight is on the wrong side"
            }
            (Knob::SpecularGate, _) => "the specular term is added where N·L ≤ 0 (no N·L test)",
            (Knob::TextureLight, 1) => "the texel multiplies the colour before clamping (accepted)",
            (Knob::TextureLight, 2) => {
                "the texel multiplies ambient and diffuse, the specular is added after (accepted)"
            }
            (Knob::TextureLight, 3) => {
                "the texel replaces the lit colour: textured objects are unlit"
            }
            (Knob::TextureLight, _) => "the colour texture is not applied",
            (Knob::Slide, 1) => "the texture slides westwards (tempsGlissement added to s)",
            (Knob::Slide, 2 | 3) => "the texture slides along t (north–south) instead of s",
            (Knob::Slide, _) => "the texture does not slide",
            (Knob::Discard, 1) => "dark texels are not discarded",
            (Knob::Discard, _) => "bright texels are discarded instead of dark ones",
            (Knob::Bump, 1) => "dN = (texel − 0.5) × 2 is not normalised",
            (Knob::Bump, 2) => "the bumped normal N + dN is not normalised",
            (Knob::Bump, 3) => "the normal texel is not decoded from [0, 1] to [−1, 1]",
            (Knob::Bump, _) => "the normal texture has no effect",
            (Knob::Combine, 1) => "the normal-map texel is multiplied into the colour",
            (Knob::Combine, 3) => {
                "the normal-map texel is multiplied into the colour texel, before the dark-texel test"
            }
            (Knob::Combine, _) => {
                "the normal texture has no effect when a colour texture is applied"
            }
            (Knob::SpotStyle, 1) if state.spots == Some(SpotStyle::OpenGl) => {
                "the spot's edge is soft in OpenGL style (Direct3D's formula)"
            }
            (Knob::SpotStyle, 1) => "the spot's edge is hard in Direct3D style (OpenGL's formula)",
            (Knob::SpotStyle, _) => "the lights are not spots",
            (Knob::SpotEdges, _) => {
                "Direct3D's smoothstep edges are swapped: dark inside the cone, lit outside"
            }
            (Knob::SpotAngle, _) => "spotAngleOuverture (degrees) is used as radians",
            (Knob::SpotAxis, 1) => "the spot's direction is not negated (−spotDirection)",
            (Knob::SpotAxis, _) => {
                "the spot's direction is not turned into camera space (matrVisu)"
            }
            (Knob::SpotAmbient, _) => "the spot factor leaves the ambient term alone (accepted)",
            (Knob::SpotExponent, _) => "the OpenGL spot's exponent c is not applied",
            (Knob::TerrainColour, _) => "the height colour is read per fragment (accepted)",
            (Knob::TerrainHeight, 1) => "heights scaled ×10 instead of ×5",
            (Knob::TerrainHeight, 2) => "heights not scaled ×5",
            (Knob::TerrainHeight, 3) => "the heightmap does not lift the terrain",
            (Knob::TerrainHeight, _) => "the height is added in clip space, after the projection",
            (Knob::TerrainLookup, v) => {
                return format!(
                    "the heightmap is read {} (gl_TessCoord instead of the interpolated texture \
                     coordinate?)",
                    LOOKUP_NAMES[usize::from(v).min(LOOKUP_NAMES.len() - 1)]
                );
            }
            (Knob::TerrainLevels, _) => {
                "the tessellation levels do not follow TessLevelInner and TessLevelOuter"
            }
        };
        text.to_string()
    }
}

/// How each transformed heightmap lookup looks, by its index (see
/// [`lookup`]).
const LOOKUP_NAMES: [&str; 8] = [
    "where it should be",
    "transposed",
    "mirrored left to right",
    "mirrored top to bottom",
    "turned half a turn",
    "turned a quarter turn",
    "turned a quarter turn the other way",
    "transposed across the other diagonal",
];

/// The texture coordinates a terrain lookup variant reads instead of
/// `(s, t)`: the eight symmetries of the square, the identity first.
pub fn lookup(value: u8, s: f32, t: f32) -> (f32, f32) {
    match value {
        1 => (t, s),
        2 => (1.0 - s, t),
        3 => (s, 1.0 - t),
        4 => (1.0 - s, 1.0 - t),
        5 => (1.0 - t, s),
        6 => (t, 1.0 - s),
        7 => (1.0 - t, 1.0 - s),
        _ => (s, t),
    }
}

/// One choice per knob. The default is the reference.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Variant([u8; Knob::ALL.len()]);

impl Variant {
    fn index(knob: Knob) -> usize {
        Knob::ALL.iter().position(|k| *k == knob).unwrap_or(0)
    }

    /// The choice made for `knob`.
    pub fn get(&self, knob: Knob) -> u8 {
        self.0[Self::index(knob)]
    }

    /// Whether `knob` is at choice `value`.
    pub fn is(&self, knob: Knob, value: u8) -> bool {
        self.get(knob) == value
    }

    /// The same variant with `knob` at choice `value`.
    pub fn with(mut self, knob: Knob, value: u8) -> Self {
        self.0[Self::index(knob)] = value;
        self
    }

    /// The same variant with `requirement`'s mistakes undone (its
    /// accepted choices kept): what the picture should be if that part
    /// were right and the rest as it is.
    pub fn without(mut self, requirement: Requirement, state: &StateSpec) -> Self {
        for k in Knob::ALL {
            let v = usize::from(self.get(k));
            let accepted = k.kinds().get(v) == Some(&Kind::Accepted);
            if k.owner(state) == requirement && !accepted {
                self = self.with(k, 0);
            }
        }
        self
    }

    /// The knobs not at the reference, with their choice and its kind.
    pub fn departures(&self) -> Vec<(Knob, u8, Kind)> {
        Knob::ALL
            .iter()
            .filter_map(|&k| {
                let v = self.get(k);
                (v != 0).then(|| (k, v, k.kinds()[usize::from(v).min(k.kinds().len() - 1)]))
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grade::plan::STATES;

    #[test]
    fn every_choice_has_a_kind_and_a_sentence() {
        for k in Knob::ALL {
            assert_eq!(k.kinds()[0], Kind::Reference, "{k:?}");
            for state in STATES {
                for v in 1..k.kinds().len() as u8 {
                    let s = k.sentence(v, state);
                    assert!(!s.is_empty() && s != "as the spec asks", "{k:?} {v}");
                }
            }
        }
        assert_eq!(Knob::TerrainLookup.kinds().len(), LOOKUP_NAMES.len());
    }

    #[test]
    fn the_lookups_are_the_eight_symmetries_of_the_square() {
        let corners = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.25, 0.0)];
        let mut images: Vec<Vec<(f32, f32)>> = (0..8)
            .map(|v| corners.iter().map(|&(s, t)| lookup(v, s, t)).collect())
            .collect();
        assert_eq!(images[0], corners);
        images.sort_by(|a, b| a.partial_cmp(b).unwrap());
        images.dedup();
        assert_eq!(images.len(), 8, "all distinct");
    }

    #[test]
    fn a_variant_lists_what_departs_from_the_reference() {
        let v = Variant::default()
            .with(Knob::Slide, 1)
            .with(Knob::SpotAmbient, 1);
        assert!(v.is(Knob::Slide, 1) && v.is(Knob::Bump, 0));
        assert_eq!(
            v.departures(),
            [
                (Knob::Slide, 1, Kind::Mistake),
                (Knob::SpotAmbient, 1, Kind::Accepted)
            ]
        );
        assert!(Variant::default().departures().is_empty());
        let state = &crate::grade::plan::STATES[0];
        let e13 = v.with(Knob::SpotEdges, 1).without(Requirement::E13, state);
        assert!(e13.is(Knob::SpotAmbient, 1) && e13.is(Knob::SpotEdges, 0));
        assert!(
            e13.is(Knob::Slide, 1),
            "another requirement's mistake stays"
        );
    }
}
