//! The states the grader draws: each a state of the TP viewer, with the
//! requirements it grades. Each knob a requirement names has a state
//! where a mistake in it shows (a test holds it): the terrain with inner
//! and outer levels apart, the spots with a wide cone and a high exponent
//! and with a narrow Direct3D cone whose soft edge crosses the sphere,
//! the lighting on the cube whose large faces show what interpolation
//! does, dull highlights that show a missing N·L test.

use lueur_core::settings::{
    ColorTexture, Illumination, ModelKind, NormalTexture, Specular, SpotStyle,
};

use super::{Requirement, StateSpec, Subject};

/// The slide the E8 states are drawn at: 37/128 of the texture, a whole
/// number of texels on every texture of the TP (512 and 2048 wide, 512
/// and 1024 high), so that a texture shifted on the CPU by that many
/// texels is exactly the texture slid on the GPU; and no period of the
/// textures' patterns.
pub const SLIDE: f64 = 37.0 / 128.0;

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
    spot_angle_deg: None,
    spot_exponent: None,
    short_normals: false,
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
        // Large faces: interpolating per vertex shows.
        name: "phong-cube",
        subject: Subject::Model(ModelKind::Cube),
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
        name: "phong-torus-blinn",
        subject: Subject::Model(ModelKind::Torus),
        specular: Specular::Blinn,
        graded: &[E1, E3],
        ..LIT
    },
    StateSpec {
        // A dull highlight reaches past the terminator, where only the N·L
        // test keeps it off the unlit side.
        name: "phong-sphere-dull",
        shininess: Some(4.0),
        graded: &[E1, E3],
        ..LIT
    },
    StateSpec {
        name: "phong-sphere-blinn-dull",
        specular: Specular::Blinn,
        shininess: Some(4.0),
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
        name: "gouraud-sphere-dull",
        illumination: Illumination::Gouraud,
        shininess: Some(4.0),
        graded: &[E2, E3],
        ..LIT
    },
    StateSpec {
        name: "gouraud-teapot-blinn-dull",
        subject: Subject::Model(ModelKind::Teapot),
        illumination: Illumination::Gouraud,
        specular: Specular::Blinn,
        shininess: Some(4.0),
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
        name: "textured-gouraud-torus-wall",
        subject: Subject::Model(ModelKind::Torus),
        illumination: Illumination::Gouraud,
        color: ColorTexture::Wall,
        graded: &[E7],
        ..LIT
    },
    StateSpec {
        name: "slide-sphere-earth",
        color: ColorTexture::Earth,
        slide: SLIDE,
        graded: &[E8],
        ..LIT
    },
    StateSpec {
        name: "slide-gouraud-torus-wall",
        subject: Subject::Model(ModelKind::Torus),
        illumination: Illumination::Gouraud,
        color: ColorTexture::Wall,
        slide: SLIDE,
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
        name: "discard-gouraud-sphere-earth",
        illumination: Illumination::Gouraud,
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
        subject: Subject::Terrain { inner: 8, outer: 8 },
        graded: &[E10],
        ..LIT
    },
    StateSpec {
        name: "terrain-25",
        subject: Subject::Terrain {
            inner: 25,
            outer: 25,
        },
        graded: &[E10],
        ..LIT
    },
    StateSpec {
        // Inner and outer apart: a shader that swaps them, or uses one
        // for both, draws other triangles.
        name: "terrain-3-12",
        subject: Subject::Terrain {
            inner: 3,
            outer: 12,
        },
        graded: &[E10],
        ..LIT
    },
    StateSpec {
        name: "terrain-16-5",
        subject: Subject::Terrain {
            inner: 16,
            outer: 5,
        },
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
        name: "bump-sphere-short-normals",
        normal: NormalTexture::Stone,
        short_normals: true,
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
        // A wide cone and a high exponent: the exponent's fall-off and
        // the course example's back cut both show.
        name: "spots-opengl-sphere-wide",
        spots: Some(SpotStyle::OpenGl),
        spot_angle_deg: Some(50.0),
        spot_exponent: Some(20.0),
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
        // A narrow cone and a high exponent: Direct3D's soft edge, from
        // 8° to 26°, crosses the sphere, which a 20° cone covers whole.
        name: "spots-direct3d-sphere-soft",
        spots: Some(SpotStyle::Direct3D),
        spot_angle_deg: Some(8.0),
        spot_exponent: Some(20.0),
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
    StateSpec {
        name: "spots-direct3d-gouraud-sphere-soft",
        illumination: Illumination::Gouraud,
        spots: Some(SpotStyle::Direct3D),
        spot_angle_deg: Some(8.0),
        spot_exponent: Some(20.0),
        graded: &[E13],
        ..LIT
    },
];

/// The state named `name`.
pub fn state(name: &str) -> Option<&'static StateSpec> {
    STATES.iter().find(|s| s.name == name)
}
