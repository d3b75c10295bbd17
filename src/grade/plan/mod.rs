//! What the grader checks: the requirements of the spec that the shaders
//! carry (E1–E3, E7–E13; E4–E6 are the host's texture coordinates and
//! normal matrix), with their points, the states of the TP viewer that
//! show each of them, and the parts of a requirement that can be right
//! while another is wrong (Phong's highlight and Blinn's, the OpenGL spot
//! and the Direct3D one, the Gouraud program and the Phong program).
//!
//! Each knob a requirement names has a state where a mistake in it
//! shows: the terrain is drawn with inner and outer levels apart, the
//! spots with a cone wide and an exponent high enough for the exponent
//! and the course example's back cut to show, the lighting on the cube
//! whose large faces show what interpolation does.

use lueur_core::settings::{
    ColorTexture, Illumination, ModelKind, NormalTexture, Specular, SpotStyle,
};
use lueur_gl::CourseProgram;

mod states;

pub use states::{SLIDE, STATES, state};

/// A requirement of section 3.1 that the shaders carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Requirement {
    /// The Phong illumination model.
    E1,
    /// The Gouraud illumination model.
    E2,
    /// Phong and Blinn specular reflection.
    E3,
    /// Textured objects correctly lit.
    E7,
    /// Textures sliding with time.
    E8,
    /// Dark texels transparent.
    E9,
    /// The terrain from the tessellation shaders.
    E10,
    /// A normal texture (bump mapping).
    E11,
    /// Colour and normal textures together.
    E12,
    /// OpenGL- and Direct3D-style spots.
    E13,
}

impl Requirement {
    /// Every graded requirement, in the spec's order.
    pub const ALL: [Requirement; 10] = [
        Self::E1,
        Self::E2,
        Self::E3,
        Self::E7,
        Self::E8,
        Self::E9,
        Self::E10,
        Self::E11,
        Self::E12,
        Self::E13,
    ];

    /// `E1`, `E2`, …
    pub fn label(self) -> &'static str {
        match self {
            Self::E1 => "E1",
            Self::E2 => "E2",
            Self::E3 => "E3",
            Self::E7 => "E7",
            Self::E8 => "E8",
            Self::E9 => "E9",
            Self::E10 => "E10",
            Self::E11 => "E11",
            Self::E12 => "E12",
            Self::E13 => "E13",
        }
    }

    /// Parses [`Self::label`].
    pub fn from_label(label: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|r| r.label() == label)
    }

    /// The points section 3.1 gives it.
    pub fn points(self) -> u32 {
        match self {
            Self::E1 | Self::E2 | Self::E13 => 5,
            Self::E3 | Self::E8 | Self::E9 => 2,
            Self::E7 | Self::E11 | Self::E12 => 3,
            Self::E10 => 7,
        }
    }

    /// What it asks, in a few words.
    pub fn title(self) -> &'static str {
        match self {
            Self::E1 => "Phong illumination",
            Self::E2 => "Gouraud illumination",
            Self::E3 => "Phong and Blinn specular",
            Self::E7 => "textured objects lit",
            Self::E8 => "textures slide with time",
            Self::E9 => "dark texels transparent",
            Self::E10 => "terrain by tessellation",
            Self::E11 => "normal texture (bump)",
            Self::E12 => "colour and normal textures",
            Self::E13 => "OpenGL and Direct3D spots",
        }
    }
}

/// What a state shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Subject {
    /// The TP's model.
    Model(ModelKind),
    /// The terrain at tessellation levels `inner` and `outer`.
    Terrain {
        /// `TessLevelInner`.
        inner: u32,
        /// `TessLevelOuter`.
        outer: u32,
    },
}

/// One state of the viewer the grader renders, and the requirements it
/// shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateSpec {
    /// A short name, used for the pictures' files.
    pub name: &'static str,
    /// The model or the terrain.
    pub subject: Subject,
    /// `typeIllumination`.
    pub illumination: Illumination,
    /// `utiliseBlinn`.
    pub specular: Specular,
    /// The spots and their style, or point lights.
    pub spots: Option<SpotStyle>,
    /// `iTexCoul`.
    pub color: ColorTexture,
    /// `iTexNorm`.
    pub normal: NormalTexture,
    /// `tempsGlissement`.
    pub slide: f64,
    /// `FrontMaterial.shininess`, when not the TP's 90 (keys `h`, `b`).
    pub shininess: Option<f32>,
    /// `spotAngleOuverture` in degrees, when not the TP's (keys `c`, `f`).
    pub spot_angle_deg: Option<f32>,
    /// `spotExponent`, when not the TP's (keys `w`, `s`).
    pub spot_exponent: Option<f32>,
    /// The normal texture replaced by the grader's own, whose normals are
    /// short (see `scene::short_normals`): the TP's maps hold unit
    /// normals, on which an unnormalised dN does not show.
    pub short_normals: bool,
    /// The requirements graded on this state.
    pub graded: &'static [Requirement],
}

/// A part of a requirement that can be right while another part is wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Part {
    /// The requirement is one thing.
    Whole,
    /// What one program does (the textures, in Gouraud and in Phong).
    Program(Illumination),
    /// One specular model in one program.
    Highlight(Illumination, Specular),
    /// One spot style in one program.
    Spot(Illumination, SpotStyle),
}

impl Part {
    /// As a sentence names it.
    pub fn describe(self) -> String {
        let program = |i: Illumination| match i {
            Illumination::Gouraud => "the gouraud program",
            Illumination::Phong => "the phong program",
        };
        match self {
            Part::Whole => String::new(),
            Part::Program(i) => program(i).to_string(),
            Part::Highlight(i, s) => {
                let model = match s {
                    Specular::Phong => "Phong's highlight",
                    Specular::Blinn => "Blinn's highlight",
                };
                format!("{model} in {}", program(i))
            }
            Part::Spot(i, s) => {
                let style = match s {
                    SpotStyle::OpenGl => "OpenGL spots",
                    SpotStyle::Direct3D => "Direct3D spots",
                };
                format!("{style} in {}", program(i))
            }
        }
    }
}

impl Part {
    /// Several parts, as a sentence names them: one kind in both programs
    /// is said so.
    pub fn describe_all(parts: &[Part]) -> String {
        let both = |a: Part, b: Part| parts.len() == 2 && parts.contains(&a) && parts.contains(&b);
        use Illumination::{Gouraud, Phong};
        for s in [Specular::Phong, Specular::Blinn] {
            if both(Part::Highlight(Gouraud, s), Part::Highlight(Phong, s)) {
                let model = if s == Specular::Phong {
                    "Phong's"
                } else {
                    "Blinn's"
                };
                return format!("{model} highlight in both programs");
            }
        }
        for s in [SpotStyle::OpenGl, SpotStyle::Direct3D] {
            if both(Part::Spot(Gouraud, s), Part::Spot(Phong, s)) {
                let style = if s == SpotStyle::OpenGl {
                    "OpenGL"
                } else {
                    "Direct3D"
                };
                return format!("{style} spots in both programs");
            }
        }
        if both(Part::Program(Gouraud), Part::Program(Phong)) {
            return "both programs".into();
        }
        parts
            .iter()
            .map(|p| p.describe())
            .collect::<Vec<_>>()
            .join(" and ")
    }
}

impl StateSpec {
    /// Whether it is lit per vertex.
    pub fn gouraud(&self) -> bool {
        self.illumination == Illumination::Gouraud
    }

    /// Whether it is the terrain.
    pub fn terrain(&self) -> bool {
        matches!(self.subject, Subject::Terrain { .. })
    }

    /// The program that draws it.
    pub fn program(&self) -> CourseProgram {
        match self.subject {
            Subject::Terrain { .. } => CourseProgram::Terrain,
            Subject::Model(_) if self.gouraud() => CourseProgram::Gouraud,
            Subject::Model(_) => CourseProgram::Phong,
        }
    }

    /// The part of `requirement` this state shows.
    pub fn part(&self, requirement: Requirement) -> Part {
        use Requirement::*;
        match requirement {
            E3 => Part::Highlight(self.illumination, self.specular),
            E7 | E8 | E9 => Part::Program(self.illumination),
            E13 => Part::Spot(self.illumination, self.spots.unwrap_or(SpotStyle::OpenGl)),
            _ => Part::Whole,
        }
    }

    /// A short description of the state, as the report prints it.
    pub fn describe(&self) -> String {
        let what = match self.subject {
            Subject::Model(m) => m.label().to_string(),
            Subject::Terrain { inner, outer } => {
                return format!("terrain, levels inner {inner} outer {outer}");
            }
        };
        let mut parts = vec![
            what,
            self.illumination.label().to_string(),
            format!("{} specular", self.specular.label()),
        ];
        if let Some(style) = self.spots {
            parts.push(format!("{} spots", style.label()));
        }
        if self.color != ColorTexture::None {
            parts.push(format!("{} texture", self.color.label()));
        }
        if self.normal != NormalTexture::None {
            parts.push(format!("{} normals", self.normal.label()));
        }
        if self.slide != 0.0 {
            parts.push(format!("tempsGlissement {}", self.slide));
        }
        if let Some(s) = self.shininess {
            parts.push(format!("shininess {s}"));
        }
        if let Some(a) = self.spot_angle_deg {
            parts.push(format!("cone {a}°"));
        }
        if let Some(c) = self.spot_exponent {
            parts.push(format!("exponent {c}"));
        }
        parts.join(", ")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use Requirement::*;

    #[test]
    fn every_requirement_has_states_and_the_points_add_up() {
        for r in Requirement::ALL {
            assert!(
                STATES.iter().filter(|s| s.graded.contains(&r)).count() >= 2,
                "{}",
                r.label()
            );
            assert_eq!(Requirement::from_label(r.label()), Some(r));
        }
        let total: u32 = Requirement::ALL.iter().map(|r| r.points()).sum();
        assert_eq!(total, 37, "section 3.1's 43 minus E4–E6's 6");
        let mut names: Vec<_> = STATES.iter().map(|s| s.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), STATES.len(), "names are unique");
    }

    #[test]
    fn the_terrain_has_levels_apart_and_the_spots_a_wide_cone() {
        let apart = STATES
            .iter()
            .any(|s| matches!(s.subject, Subject::Terrain { inner, outer } if inner > outer))
            && STATES
                .iter()
                .any(|s| matches!(s.subject, Subject::Terrain { inner, outer } if inner < outer));
        assert!(apart);
        assert!(STATES.iter().any(|s| s.spots == Some(SpotStyle::OpenGl)
            && s.spot_angle_deg.is_some_and(|a| a > 40.0)
            && s.spot_exponent.is_some_and(|c| c > 10.0)));
        assert!(
            STATES.iter().any(|s| s.spots == Some(SpotStyle::Direct3D)
                && s.spot_exponent.is_some_and(|c| c > 10.0))
        );
    }

    #[test]
    fn the_slide_is_a_whole_number_of_texels_on_every_texture() {
        for side in [512.0, 1024.0, 2048.0] {
            let texels = SLIDE * side;
            assert_eq!(texels, texels.round(), "{side}");
        }
    }

    #[test]
    fn each_part_of_a_split_requirement_has_a_state() {
        for (r, parts) in [
            (
                E3,
                vec![
                    Part::Highlight(Illumination::Phong, Specular::Phong),
                    Part::Highlight(Illumination::Phong, Specular::Blinn),
                    Part::Highlight(Illumination::Gouraud, Specular::Phong),
                    Part::Highlight(Illumination::Gouraud, Specular::Blinn),
                ],
            ),
            (
                E7,
                vec![
                    Part::Program(Illumination::Phong),
                    Part::Program(Illumination::Gouraud),
                ],
            ),
            (
                E13,
                vec![
                    Part::Spot(Illumination::Phong, SpotStyle::OpenGl),
                    Part::Spot(Illumination::Phong, SpotStyle::Direct3D),
                    Part::Spot(Illumination::Gouraud, SpotStyle::OpenGl),
                    Part::Spot(Illumination::Gouraud, SpotStyle::Direct3D),
                ],
            ),
        ] {
            for p in parts {
                assert!(
                    STATES
                        .iter()
                        .any(|s| s.graded.contains(&r) && s.part(r) == p),
                    "{} {p:?}",
                    r.label()
                );
            }
        }
    }
}
