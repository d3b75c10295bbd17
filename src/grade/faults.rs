//! The decisions of a student's lighting the CPU reference can turn, as
//! knobs: how the vectors are taken and normalised, which terms are
//! there, how the highlight, the bump and the spot are computed. Each
//! knob's first choice is the spec's; the others are either choices the
//! spec leaves open (accepted) or mistakes, some of which mean the
//! feature is missing. A [`Variant`] sets every knob; the reference is
//! the variant with every knob at its first choice.
//!
//! Each knob belongs to one requirement, so a mistake is blamed on the
//! part of the shaders it is in. The textures' part (E7–E9, E12) and the
//! terrain's (E10) are judged from the student's own pictures, not by
//! knobs of the reference.

use lueur_core::settings::{Specular, SpotStyle};

use super::plan::{Requirement, StateSpec, Subject};

/// A decision the lighting makes.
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
    /// The direction to the light normalised per fragment, or per vertex
    /// and then interpolated.
    LightVertexUnit,
    /// The direction to the eye normalised per fragment, or per vertex
    /// and then interpolated.
    ViewVertexUnit,
    /// The global ambient term present.
    GlobalAmbient,
    /// Each light's ambient term present.
    LightAmbient,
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
    /// How the normal texel perturbs the normal.
    Bump,
    /// The spot formula used, against the selected style.
    SpotStyle,
    /// The order of Direct3D's `smoothstep` edges.
    SpotEdges,
    /// `spotAngleOuverture` in degrees or read as radians.
    SpotAngle,
    /// The spot's axis: `mat3(matrVisu) · −spotDirection` or not.
    SpotAxis,
    /// The spot's axis normalised.
    SpotAxisUnit,
    /// The OpenGL spot's exponent applied (to OpenGL's factor only).
    SpotExponent,
    /// Direct3D's outer cone: `cos(δ)^(1.01 + c/2)`.
    SpotOuter,
    /// The spot factor on the ambient term or not.
    SpotAmbient,
    /// No spot light where the surface faces away from the spot's axis
    /// (the course's spot example), or the cone alone.
    SpotBackCut,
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

/// What a shot of a state keeps of the lighting (see `scene::Terms`):
/// the knobs that can show depend on it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Terms {
    /// Everything.
    All,
    /// No specular term: emission, ambient and diffuse.
    NoSpecular,
    /// The specular term alone.
    SpecularOnly,
    /// Diffuse and specular, no ambient term of any kind.
    Direct,
}

impl Knob {
    /// Every knob.
    pub const ALL: [Knob; 25] = [
        Knob::Interpolation,
        Knob::NormalUnit,
        Knob::LightSpace,
        Knob::ViewVector,
        Knob::LightUnit,
        Knob::LightVertexUnit,
        Knob::ViewVertexUnit,
        Knob::GlobalAmbient,
        Knob::LightAmbient,
        Knob::BackFaces,
        Knob::VertexClamp,
        Knob::SpecularModel,
        Knob::HalfVector,
        Knob::ReflectSign,
        Knob::SpecularGate,
        Knob::Bump,
        Knob::SpotStyle,
        Knob::SpotEdges,
        Knob::SpotAngle,
        Knob::SpotAxis,
        Knob::SpotAxisUnit,
        Knob::SpotExponent,
        Knob::SpotOuter,
        Knob::SpotAmbient,
        Knob::SpotBackCut,
    ];

    /// The lighting's knobs: E1's or E2's, by program.
    pub const LIGHTING: [Knob; 11] = [
        Knob::Interpolation,
        Knob::NormalUnit,
        Knob::LightSpace,
        Knob::ViewVector,
        Knob::LightUnit,
        Knob::LightVertexUnit,
        Knob::ViewVertexUnit,
        Knob::GlobalAmbient,
        Knob::LightAmbient,
        Knob::BackFaces,
        Knob::VertexClamp,
    ];

    /// The highlight's knobs (E3).
    pub const SPECULAR: [Knob; 4] = [
        Knob::SpecularModel,
        Knob::HalfVector,
        Knob::ReflectSign,
        Knob::SpecularGate,
    ];

    /// The spot's knobs (E13).
    pub const SPOT: [Knob; 9] = [
        Knob::SpotStyle,
        Knob::SpotEdges,
        Knob::SpotAngle,
        Knob::SpotAxis,
        Knob::SpotAxisUnit,
        Knob::SpotExponent,
        Knob::SpotOuter,
        Knob::SpotAmbient,
        Knob::SpotBackCut,
    ];

    /// The kind of each choice; the first is the reference.
    pub fn kinds(self) -> &'static [Kind] {
        match self {
            Knob::BackFaces | Knob::VertexClamp | Knob::SpotAmbient | Knob::SpotBackCut => {
                &[Reference, Accepted]
            }
            Knob::Bump => &[Reference, Mistake, Mistake, Mistake, Missing, Mistake],
            Knob::SpotAxis => &[Reference, Mistake, Mistake],
            Knob::SpecularModel => &[Reference, Mistake, Missing, Missing],
            Knob::NormalUnit | Knob::LightVertexUnit | Knob::ViewVertexUnit | Knob::HalfVector => {
                &[Reference, Mistake, Mistake]
            }
            Knob::SpotStyle => &[Reference, Mistake, Missing, Missing, Missing, Missing],
            Knob::SpotExponent => &[Reference, Mistake, Mistake],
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
            | Knob::LightVertexUnit
            | Knob::ViewVertexUnit
            | Knob::GlobalAmbient
            | Knob::LightAmbient
            | Knob::BackFaces
            | Knob::VertexClamp => {
                if state.gouraud() {
                    E2
                } else {
                    E1
                }
            }
            Knob::SpecularModel | Knob::HalfVector | Knob::ReflectSign | Knob::SpecularGate => E3,
            Knob::Bump => E11,
            Knob::SpotStyle
            | Knob::SpotEdges
            | Knob::SpotAngle
            | Knob::SpotAxis
            | Knob::SpotAxisUnit
            | Knob::SpotExponent
            | Knob::SpotOuter
            | Knob::SpotAmbient
            | Knob::SpotBackCut => E13,
        }
    }

    /// Whether a mistake in this decision can pass unseen: its effect is
    /// below the match limits in every state (the direction to the eye
    /// changes little across a triangle), so it is only named where it
    /// helps explain a picture.
    pub fn faint(self) -> bool {
        self == Knob::ViewVertexUnit
    }

    /// Whether this decision can change the picture of `state` drawn
    /// with `terms`.
    pub fn relevant(self, state: &StateSpec, terms: Terms) -> bool {
        use lueur_core::settings::{ModelKind, NormalTexture};
        if state.terrain() {
            return false;
        }
        let specular = terms != Terms::NoSpecular;
        let ambient = matches!(terms, Terms::All | Terms::NoSpecular);
        let diffuse = terms != Terms::SpecularOnly;
        let spots = state.spots.is_some();
        let direct3d = state.spots == Some(SpotStyle::Direct3D);
        match self {
            Knob::Interpolation | Knob::NormalUnit | Knob::LightSpace => true,
            Knob::ViewVector => specular,
            Knob::LightUnit => diffuse || specular,
            Knob::LightVertexUnit => !state.gouraud(),
            Knob::ViewVertexUnit => !state.gouraud() && specular,
            Knob::GlobalAmbient | Knob::LightAmbient => ambient,
            Knob::BackFaces => matches!(state.subject, Subject::Model(ModelKind::Teapot)),
            Knob::VertexClamp => state.gouraud(),
            Knob::SpecularModel | Knob::SpecularGate => specular,
            Knob::HalfVector => specular && state.specular == Specular::Blinn,
            Knob::ReflectSign => specular && state.specular == Specular::Phong,
            Knob::Bump => state.normal != NormalTexture::None && !state.gouraud(),
            Knob::SpotStyle | Knob::SpotAngle | Knob::SpotAxis | Knob::SpotAxisUnit => spots,
            Knob::SpotBackCut => spots,
            Knob::SpotAmbient => spots && ambient,
            Knob::SpotEdges | Knob::SpotOuter => direct3d,
            Knob::SpotExponent => spots,
        }
    }

    /// A short stable name of choice `value`, for tests and class tables.
    pub fn code(self, value: u8) -> &'static str {
        match (self, value) {
            (_, 0) => "reference",
            (Knob::Interpolation, _) => "interpolation",
            (Knob::NormalUnit, 1) => "normal-not-normalised",
            (Knob::NormalUnit, _) => "normal-normalised-per-vertex",
            (Knob::LightSpace, _) => "lights-in-world-space",
            (Knob::ViewVector, _) => "constant-view-vector",
            (Knob::LightUnit, _) => "light-not-normalised",
            (Knob::LightVertexUnit, 1) => "light-normalised-per-vertex",
            (Knob::LightVertexUnit, _) => "light-normalised-per-vertex-only",
            (Knob::ViewVertexUnit, 1) => "eye-normalised-per-vertex",
            (Knob::ViewVertexUnit, _) => "eye-normalised-per-vertex-only",
            (Knob::GlobalAmbient, _) => "no-global-ambient",
            (Knob::LightAmbient, _) => "no-light-ambient",
            (Knob::BackFaces, _) => "back-faces-flipped",
            (Knob::VertexClamp, _) => "vertex-colours-unclamped",
            (Knob::SpecularModel, 1) => "specular-models-swapped",
            (Knob::SpecularModel, 2) => "no-blinn",
            (Knob::SpecularModel, _) => "no-phong-specular",
            (Knob::HalfVector, 1) => "half-vector-not-normalised",
            (Knob::HalfVector, _) => "half-vector-l-minus-o",
            (Knob::ReflectSign, _) => "reflect-sign",
            (Knob::SpecularGate, _) => "no-specular-gate",
            (Knob::Bump, 1) => "dn-not-normalised",
            (Knob::Bump, 2) => "bumped-normal-not-normalised",
            (Knob::Bump, 3) => "normal-texel-not-decoded",
            (Knob::Bump, 4) => "no-bump",
            (Knob::Bump, _) => "bump-before-normalising",
            (Knob::SpotStyle, 1) => "spot-styles-swapped",
            (Knob::SpotStyle, 2) => "no-spot",
            (Knob::SpotStyle, 3) => "spot-stub",
            (Knob::SpotStyle, 4) => "no-direct3d-spot",
            (Knob::SpotStyle, _) => "no-opengl-spot",
            (Knob::SpotEdges, _) => "direct3d-edges-swapped",
            (Knob::SpotAngle, _) => "angle-as-radians",
            (Knob::SpotAxis, 1) => "spot-axis-not-negated",
            (Knob::SpotAxis, _) => "spot-axis-in-world-space",
            (Knob::SpotAxisUnit, _) => "spot-axis-not-normalised",
            (Knob::SpotExponent, 1) => "no-spot-exponent",
            (Knob::SpotExponent, _) => "spot-exponent-in-direct3d",
            (Knob::SpotOuter, _) => "direct3d-outer-exponent",
            (Knob::SpotAmbient, _) => "spot-leaves-ambient",
            (Knob::SpotBackCut, _) => "spot-back-cut",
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
            (Knob::NormalUnit, 1) => "the normal is not normalised after interpolation",
            (Knob::NormalUnit, _) => {
                "the normal is normalised in the vertex shader only, not again after \
                 interpolation"
            }
            (Knob::LightSpace, _) => {
                "the lights are placed in world space (matrVisu not applied to LightSource.position)"
            }
            (Knob::ViewVector, _) => "the direction to the eye is the constant (0, 0, 1), not −pos",
            (Knob::LightUnit, _) => "the direction to the light is not normalised",
            (Knob::LightVertexUnit, 1) => {
                "the direction to the light is normalised in the vertex shader, then interpolated: \
                 wrong across large triangles"
            }
            (Knob::LightVertexUnit, _) => {
                "the direction to the light is normalised in the vertex shader only, not again \
                 after interpolation"
            }
            (Knob::ViewVertexUnit, 1) => {
                "the direction to the eye is normalised in the vertex shader, then interpolated"
            }
            (Knob::ViewVertexUnit, _) => {
                "the direction to the eye is normalised in the vertex shader only, not again after \
                 interpolation"
            }
            (Knob::GlobalAmbient, _) => {
                "the global ambient term (FrontMaterial.ambient × LightModel.ambient) is missing"
            }
            (Knob::LightAmbient, _) => {
                "each light's ambient term (FrontMaterial.ambient × LightSource.ambient) is missing"
            }
            (Knob::BackFaces, _) => "back faces are lit with the flipped normal (accepted)",
            (Knob::VertexClamp, _) => {
                "the vertex colours are interpolated before clamping (accepted)"
            }
            (Knob::SpecularModel, 1) if blinn => "the highlight is Phong's when Blinn is selected",
            (Knob::SpecularModel, 1) => "the highlight is Blinn's when Phong is selected",
            (Knob::SpecularModel, 2) => {
                "Blinn's highlight is not implemented: utiliseBlinn changes nothing (Phong's is \
                 drawn)"
            }
            (Knob::SpecularModel, _) => {
                "Phong's highlight is not implemented: Blinn's is drawn whatever utiliseBlinn says"
            }
            (Knob::HalfVector, 1) => "Blinn's half vector L + O is not normalised",
            (Knob::HalfVector, _) => {
                "Blinn's half vector is normalize(L − O), not normalize(L + O)"
            }
            (Knob::ReflectSign, _) => {
                "reflect() is given L instead of −L: the highlight is on the wrong side"
            }
            (Knob::SpecularGate, _) => "the specular term is added where N·L ≤ 0 (no N·L test)",
            (Knob::Bump, 1) => "dN = (texel − 0.5) × 2 is not normalised",
            (Knob::Bump, 2) => "the bumped normal N + dN is not normalised",
            (Knob::Bump, 3) => "the normal texel is not decoded from [0, 1] to [−1, 1]",
            (Knob::Bump, 4) => "the normal texture has no effect",
            (Knob::Bump, _) => {
                "the bump is added to the interpolated normal before it is normalised: the relief \
                 is exaggerated"
            }
            (Knob::SpotStyle, 1) if state.spots == Some(SpotStyle::OpenGl) => {
                "the spot's edge is soft in OpenGL style (Direct3D's formula)"
            }
            (Knob::SpotStyle, 1) => "the spot's edge is hard in Direct3D style (OpenGL's formula)",
            (Knob::SpotStyle, 2) => "the lights are not spots: utiliseSpot changes nothing",
            (Knob::SpotStyle, 3) => {
                "with spots on, no light reaches the model (the spot factor is 0: calculerSpot \
                 still a stub?)"
            }
            (Knob::SpotStyle, 4) => {
                "the Direct3D spot is not implemented: utiliseDirect changes nothing (OpenGL's is \
                 drawn)"
            }
            (Knob::SpotStyle, _) => {
                "the OpenGL spot is not implemented: Direct3D's is drawn whatever utiliseDirect says"
            }
            (Knob::SpotEdges, _) => {
                "Direct3D's smoothstep edges are swapped: dark inside the cone, lit outside"
            }
            (Knob::SpotAngle, _) => "spotAngleOuverture (degrees) is used as radians",
            (Knob::SpotAxis, 1) => "the spot's direction is not negated (−spotDirection)",
            (Knob::SpotAxis, _) => {
                "the spot's direction is not turned into camera space (matrVisu)"
            }
            (Knob::SpotAxisUnit, _) => {
                "the spot's direction is not normalised (spotDirection is not a unit vector)"
            }
            (Knob::SpotExponent, 1) => "the OpenGL spot's exponent c is not applied",
            (Knob::SpotExponent, _) => {
                "the OpenGL exponent (cos γ)^c also multiplies Direct3D's smoothstep"
            }
            (Knob::SpotOuter, _) => {
                "Direct3D's outer cone is cos(δ)^((1.01 + c)/2), not cos(δ)^(1.01 + c/2)"
            }
            (Knob::SpotAmbient, _) => "the spot factor leaves the ambient term alone (accepted)",
            (Knob::SpotBackCut, _) => {
                "no spot light where N faces away from the spot's axis, as the course's spot \
                 example does (accepted)"
            }
        };
        text.to_string()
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

    /// The same variant with only the knobs `keep` says yes to.
    pub fn only(&self, keep: impl Fn(Knob) -> bool) -> Self {
        let mut out = Self::default();
        for k in Knob::ALL {
            if keep(k) {
                out = out.with(k, self.get(k));
            }
        }
        out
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
    fn every_choice_has_a_kind_a_code_and_a_sentence() {
        let mut codes = Vec::new();
        for k in Knob::ALL {
            assert_eq!(k.kinds()[0], Kind::Reference, "{k:?}");
            for v in 1..k.kinds().len() as u8 {
                codes.push(k.code(v));
                for state in STATES {
                    let s = k.sentence(v, state);
                    assert!(!s.is_empty() && s != "as the spec asks", "{k:?} {v}");
                }
            }
        }
        let n = codes.len();
        codes.sort_unstable();
        codes.dedup();
        assert_eq!(codes.len(), n, "codes are unique");
        let grouped: Vec<Knob> = Knob::LIGHTING
            .iter()
            .chain(&Knob::SPECULAR)
            .chain(&Knob::SPOT)
            .copied()
            .chain([Knob::Bump])
            .collect();
        assert_eq!(grouped.len(), Knob::ALL.len(), "every knob in one group");
    }

    #[test]
    fn a_variant_lists_what_departs_from_the_reference() {
        let v = Variant::default()
            .with(Knob::HalfVector, 1)
            .with(Knob::SpotAmbient, 1);
        assert!(v.is(Knob::HalfVector, 1) && v.is(Knob::Bump, 0));
        assert_eq!(
            v.departures(),
            [
                (Knob::HalfVector, 1, Kind::Mistake),
                (Knob::SpotAmbient, 1, Kind::Accepted)
            ]
        );
        assert!(Variant::default().departures().is_empty());
        let spots = v.only(|k| Knob::SPOT.contains(&k));
        assert_eq!(spots.departures().len(), 1);
        assert!(spots.is(Knob::SpotAmbient, 1));
    }
}
