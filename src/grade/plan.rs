//! What the grader checks: the requirements of the spec that the shaders
//! carry (E1–E3, E7–E13; E4–E6 are the host's texture coordinates and
//! normal matrix), with their points, and the states of the TP viewer
//! that show each of them.

use lueur_core::settings::{
    ColorTexture, Illumination, ModelKind, NormalTexture, Specular, SpotStyle,
};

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
    /// The terrain at both tessellation levels `level`.
    Terrain {
        /// `TessLevelInner` and `TessLevelOuter`.
        level: u32,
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
    /// The requirements graded on this state.
    pub graded: &'static [Requirement],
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

    /// A short description of the state, as the report prints it.
    pub fn describe(&self) -> String {
        let what = match self.subject {
            Subject::Model(m) => m.label().to_string(),
            Subject::Terrain { level } => return format!("terrain, levels {level}"),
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
        parts.join(", ")
    }
}

const LIT: StateSpec = StateSpec {
    name: "",
    subject: Subject::Model(ModelKind::Sphere),
    illumination: Illumination::Phong,
    specular: Specular::Phong,
    spots: None,
    color: ColorTexture::None,
    normal: NormalTexture::None,
    slide: 0.0,
    shininess: None,
    graded: &[],
};

use Requirement::*;

/// The states rendered, each with the requirements it grades.
pub const STATES: &[StateSpec] = &[
    StateSpec {
        name: "phong-sphere",
        graded: &[E1, E3],
        ..LIT
    },
    StateSpec {
        name: "phong-torus-blinn",
        subject: Subject::Model(ModelKind::Torus),
        specular: Specular::Blinn,
        graded: &[E1, E3],
        ..LIT
    },
    StateSpec {
        // A dull Blinn highlight reaches past the terminator, where only
        // the N·L test keeps it off the unlit side.
        name: "phong-sphere-blinn-dull",
        specular: Specular::Blinn,
        shininess: Some(4.0),
        graded: &[E1, E3],
        ..LIT
    },
    StateSpec {
        name: "phong-teapot",
        subject: Subject::Model(ModelKind::Teapot),
        graded: &[E1, E3],
        ..LIT
    },
    StateSpec {
        name: "gouraud-cube",
        subject: Subject::Model(ModelKind::Cube),
        illumination: Illumination::Gouraud,
        graded: &[E2, E3],
        ..LIT
    },
    StateSpec {
        name: "gouraud-sphere-blinn",
        illumination: Illumination::Gouraud,
        specular: Specular::Blinn,
        graded: &[E2, E3],
        ..LIT
    },
    StateSpec {
        name: "gouraud-torus",
        subject: Subject::Model(ModelKind::Torus),
        illumination: Illumination::Gouraud,
        graded: &[E2, E3],
        ..LIT
    },
    StateSpec {
        name: "textured-cube-wall",
        subject: Subject::Model(ModelKind::Cube),
        color: ColorTexture::Wall,
        graded: &[E7],
        ..LIT
    },
    StateSpec {
        name: "textured-torus-mosaic-blinn",
        subject: Subject::Model(ModelKind::Torus),
        specular: Specular::Blinn,
        color: ColorTexture::Mosaic,
        graded: &[E7],
        ..LIT
    },
    StateSpec {
        name: "textured-gouraud-sphere-metal",
        illumination: Illumination::Gouraud,
        color: ColorTexture::Metal,
        graded: &[E7],
        ..LIT
    },
    StateSpec {
        name: "slide-sphere-earth",
        color: ColorTexture::Earth,
        slide: 0.3,
        graded: &[E8],
        ..LIT
    },
    StateSpec {
        name: "slide-gouraud-torus-wall",
        subject: Subject::Model(ModelKind::Torus),
        illumination: Illumination::Gouraud,
        color: ColorTexture::Wall,
        slide: 0.7,
        graded: &[E8],
        ..LIT
    },
    StateSpec {
        name: "discard-sphere-earth",
        color: ColorTexture::Earth,
        graded: &[E9],
        ..LIT
    },
    StateSpec {
        name: "discard-gouraud-cube-checkerboard",
        subject: Subject::Model(ModelKind::Cube),
        illumination: Illumination::Gouraud,
        color: ColorTexture::Checkerboard,
        graded: &[E9],
        ..LIT
    },
    StateSpec {
        name: "terrain-8",
        subject: Subject::Terrain { level: 8 },
        graded: &[E10],
        ..LIT
    },
    StateSpec {
        name: "terrain-25",
        subject: Subject::Terrain { level: 25 },
        graded: &[E10],
        ..LIT
    },
    StateSpec {
        name: "bump-sphere-stone",
        normal: NormalTexture::Stone,
        graded: &[E11],
        ..LIT
    },
    StateSpec {
        name: "bump-cube-bubbles",
        subject: Subject::Model(ModelKind::Cube),
        normal: NormalTexture::Bubbles,
        graded: &[E11],
        ..LIT
    },
    StateSpec {
        name: "both-cube-wall-brick",
        subject: Subject::Model(ModelKind::Cube),
        color: ColorTexture::Wall,
        normal: NormalTexture::Brick,
        graded: &[E12],
        ..LIT
    },
    StateSpec {
        name: "both-sphere-mosaic-bubbles",
        color: ColorTexture::Mosaic,
        normal: NormalTexture::Bubbles,
        graded: &[E12],
        ..LIT
    },
    StateSpec {
        name: "spots-opengl-torus",
        subject: Subject::Model(ModelKind::Torus),
        spots: Some(SpotStyle::OpenGl),
        graded: &[E13],
        ..LIT
    },
    StateSpec {
        name: "spots-direct3d-torus",
        subject: Subject::Model(ModelKind::Torus),
        spots: Some(SpotStyle::Direct3D),
        graded: &[E13],
        ..LIT
    },
    StateSpec {
        name: "spots-direct3d-cube",
        subject: Subject::Model(ModelKind::Cube),
        spots: Some(SpotStyle::Direct3D),
        graded: &[E13],
        ..LIT
    },
    StateSpec {
        name: "spots-opengl-gouraud-teapot",
        subject: Subject::Model(ModelKind::Teapot),
        illumination: Illumination::Gouraud,
        spots: Some(SpotStyle::OpenGl),
        graded: &[E13],
        ..LIT
    },
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_requirement_has_states_and_the_points_add_up() {
        for r in Requirement::ALL {
            assert!(
                STATES.iter().filter(|s| s.graded.contains(&r)).count() >= 2,
                "{}",
                r.label()
            );
        }
        let total: u32 = Requirement::ALL.iter().map(|r| r.points()).sum();
        assert_eq!(total, 37, "section 3.1's 43 minus E4–E6's 6");
        let mut names: Vec<_> = STATES.iter().map(|s| s.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), STATES.len(), "names are unique");
    }
}
