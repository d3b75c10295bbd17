//! Scene files: a RON description of what a scene contains — camera,
//! lights, materials, objects (procedural meshes with parameters, or OBJ
//! files), texture sets, spots, a terrain — and nothing else. Parsing is
//! pure and strict: unknown fields are errors, every error names the file
//! and the line and column (or the entry) at fault, and no input makes it
//! panic (it is fuzzed).
//!
//! The description (`desc/`, what serde reads) and its checks
//! (`check.rs`, what the values must respect) are apart; this file parses
//! one and runs the other. Turning a description into entities, meshes
//! and textures is the application's job; this module only reads and
//! checks.

use std::fmt;

mod check;
mod desc;

pub use check::{MAX_COORDINATE, MAX_ENTITIES, MAX_SEGMENTS, MAX_TERRAIN_SIZE};
pub use desc::{
    CameraDesc, CubeUvDesc, GridDesc, LightDesc, LightModelDesc, MaterialDesc, MeshDesc, ModesDesc,
    ObjectDesc, ScaleDesc, SceneDesc, SpotDesc, TargetDesc, TerrainDesc, TexturesDesc,
};

/// Largest scene file read, in bytes: a hundred thousand objects written
/// out one by one fit in it.
pub const MAX_SCENE_FILE_BYTES: u64 = 64 << 20;

/// Why a scene file was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SceneError {
    /// The file's name, as given.
    pub file: String,
    /// Line and column (1-based), when the syntax is at fault.
    pub position: Option<(usize, usize)>,
    /// What was wrong, and where in the scene when it is a value.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.position {
            Some((line, col)) => write!(f, "{}:{line}:{col}: {}", self.file, self.message),
            None => write!(f, "{}: {}", self.file, self.message),
        }
    }
}

impl std::error::Error for SceneError {}

/// Parses and checks a scene. `file` names the source in messages.
pub fn parse_scene(text: &str, file: &str) -> Result<SceneDesc, SceneError> {
    let desc: SceneDesc = ron::Options::default()
        .from_str(text)
        .map_err(|e| SceneError {
            file: file.to_string(),
            position: Some((e.position.line, e.position.col)),
            message: e.code.to_string(),
        })?;
    check::check_scene(&desc).map_err(|message| SceneError {
        file: file.to_string(),
        position: None,
        message,
    })?;
    Ok(desc)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::settings::{BumpMode, ColorSpace, Illumination, Settings};

    const SMALL: &str = r#"
(
    lights: [(position: (0, 5, 10), diffuse: (1, 1, 1))],
    materials: { "gold": (diffuse: (0.8, 0.6, 0.2), shininess: 40) },
    objects: [
        (mesh: Sphere(radius: 1, slices: 32, stacks: 16), material: Some("gold"), scale: 5),
        (mesh: Cube(), position: (6, 0, 0), scale: (1, 2, 3), textures: Some((color: Some("textures/wall.png")))),
    ],
)
"#;

    #[test]
    fn a_small_scene_parses_with_defaults() {
        let s = parse_scene(SMALL, "small.ron").unwrap();
        assert_eq!(s.lights.len(), 1);
        assert_eq!(s.lights[0].attenuation, [1.0, 0.0, 0.0]);
        assert_eq!(s.objects[0].scale.axes(), [5.0; 3]);
        assert_eq!(s.objects[1].scale.axes(), [1.0, 2.0, 3.0]);
        assert_eq!(s.materials["gold"].ambient, [0.3; 3]);
        assert!(s.objects[1].textures.as_ref().unwrap().discard_dark);
        assert_eq!(s.camera, CameraDesc::default());
    }

    #[test]
    fn syntax_errors_give_line_and_column() {
        let bad = "(\n    lights: [(position: (0, 5, 10)],\n)";
        let e = parse_scene(bad, "bad.ron").unwrap_err();
        assert_eq!(e.position.map(|p| p.0), Some(2));
        assert!(e.to_string().starts_with("bad.ron:2:"), "{e}");
    }

    #[test]
    fn unknown_fields_are_errors() {
        let e =
            parse_scene("(lights: [(position: (0,0,0), colour: (1,1,1))])", "f.ron").unwrap_err();
        assert!(e.message.contains("colour"), "{e}");
        let e = parse_scene("(objectz: [])", "f.ron").unwrap_err();
        assert!(e.message.contains("objectz"), "{e}");
    }

    #[test]
    fn meaning_errors_name_the_entry() {
        let cases = [
            (
                "(objects: [(mesh: Cube(), material: Some(\"gld\"))])",
                "objects[0]: unknown material `gld`",
            ),
            (
                "(objects: [(mesh: Sphere(radius: 1, slices: 5000, stacks: 3))])",
                "objects[0].mesh",
            ),
            (
                "(lights: [(position: (0,0,0), spot: Some((direction: (0,0,-1)))), (position: (1,1,1))])",
                "some lights have a spot",
            ),
            (
                "(grids: [(meshes: [Cube()], count: (1000, 1000, 1), spacing: 1)])",
                "at most 100000",
            ),
            ("(split: Some(\"zz\"))", "split"),
            ("(camera: (near: 0))", "camera"),
            (
                "(camera: (target: \"pot\"), objects: [(name: Some(\"cup\"), mesh: Cube())])",
                "camera.target: no object is named `pot` (named objects: cup)",
            ),
            (
                "(objects: [(name: Some(\"a\"), mesh: Cube()), (name: Some(\"a\"), mesh: Cube())])",
                "objects[1]: the name `a` is already objects[0]'s",
            ),
            (
                "(objects: [(name: Some(\"\"), mesh: Cube())])",
                "objects[0]: the name is empty",
            ),
            (
                "(camera: (target: (1, 2)))",
                "a point (x, y, z) or an object's name",
            ),
        ];
        for (text, want) in cases {
            let e = parse_scene(text, "s.ron").unwrap_err().to_string();
            assert!(e.contains(want), "{text}: {e}");
        }
        let nine = format!("(lights: [{}])", "(position: (0,0,0)),".repeat(9));
        assert!(
            parse_scene(&nine, "s.ron")
                .unwrap_err()
                .message
                .contains("at most 8")
        );
    }

    #[test]
    fn a_wrong_scale_says_which_forms_a_scale_takes() {
        for (scale, want) in [
            ("\"big\"", "one number for every axis (`scale: 2`) or three"),
            ("(1, 2)", "three"),
            ("(1, 2, 3, 4)", "three"),
            ("Some(2)", "one number"),
        ] {
            let text = format!("(objects: [(mesh: Cube(), scale: {scale})])");
            let e = parse_scene(&text, "s.ron").unwrap_err().to_string();
            assert!(e.contains("scale") && e.contains(want), "{scale}: {e}");
            assert!(!e.contains("ScaleDesc") && !e.contains("untagged"), "{e}");
        }
        for (scale, axes) in [
            ("2", [2.0; 3]),
            ("0.5", [0.5; 3]),
            ("(1, -2, 3)", [1.0, -2.0, 3.0]),
        ] {
            let text = format!("(objects: [(mesh: Cube(), scale: {scale})])");
            let s = parse_scene(&text, "s.ron").unwrap();
            assert_eq!(s.objects[0].scale.axes(), axes, "{scale}");
        }
    }

    #[test]
    fn coordinates_a_float_cannot_transform_are_refused_with_the_limit() {
        for (text, want) in [
            (
                "(lights: [(position: (0, 1e31, 0))])",
                "lights[0].position: 1e31 is beyond ±1e30",
            ),
            (
                "(objects: [(mesh: Cube(), position: (-2e30, 0, 0))])",
                "objects[0].position: -2e30",
            ),
            (
                "(objects: [(mesh: Cube(), scale: 5e30)])",
                "objects[0].scale: 5e30",
            ),
            (
                "(grids: [(meshes: [Cube()], count: (10, 1, 1), spacing: 1e30)])",
                "grids[0].spacing × count",
            ),
            (
                "(terrain: Some((heightmap: \"h.png\", half_size: 1e16)))",
                "terrain: 1e16 is beyond ±1e15",
            ),
            ("(camera: (distance: 1e31, far: 2e31))", "camera: 1e31"),
        ] {
            let e = parse_scene(text, "s.ron").unwrap_err().to_string();
            assert!(e.contains(want), "{text}: {e}");
        }
        parse_scene("(lights: [(position: (0, 1e30, 0))])", "s.ron").unwrap();
    }

    #[test]
    fn left_out_lights_are_the_tp_s_and_an_empty_list_is_none() {
        let s = parse_scene("(objects: [(mesh: Cube())])", "s.ron").unwrap();
        assert_eq!(s.lights, LightDesc::tp_lights());
        assert_eq!(s.lights.len(), crate::gpu::TP_LIGHTS);
        let s = parse_scene("(lights: [], objects: [(mesh: Cube())])", "s.ron").unwrap();
        assert!(s.lights.is_empty());
    }

    #[test]
    fn modes_read_into_the_settings_and_unknown_names_are_listed() {
        let text = "(modes: (illumination: Some(\"gouraud\"), bump_mode: Some(\"tangent-space\"), color_space: Some(\"srgb\"), tess_levels: Some((3, 500))))";
        let s = parse_scene(text, "m.ron").unwrap();
        let mut settings = Settings::default();
        s.modes.apply(&mut settings);
        assert_eq!(settings.illumination, Illumination::Gouraud);
        assert_eq!(settings.bump_mode, BumpMode::TangentSpace);
        assert_eq!(settings.color_space, ColorSpace::Srgb);
        assert_eq!(settings.specular, Settings::default().specular);
        assert_eq!((settings.tess_inner, settings.tess_outer), (3, 64));
        let e = parse_scene("(\n  modes: (spot_style: Some(\"direct\")),\n)", "m.ron").unwrap_err();
        assert_eq!(e.position.map(|p| p.0), Some(2), "{e}");
        assert!(e.message.contains("`direct`"), "{e}");
        assert!(e.message.contains("opengl, direct3d"), "{e}");
    }

    #[test]
    fn the_camera_looks_at_a_point_or_at_a_named_object() {
        let point = parse_scene("(camera: (target: (1, 2, 3)))", "t.ron").unwrap();
        assert_eq!(point.camera.target, TargetDesc::Point([1.0, 2.0, 3.0]));
        assert_eq!(point.camera_target(), [1.0, 2.0, 3.0]);
        let text = "(camera: (target: \"pot\"), objects: [(mesh: Cube()), (name: Some(\"pot\"), mesh: Teapot(subdivisions: 4), position: (4, 0, -2))])";
        let named = parse_scene(text, "t.ron").unwrap();
        assert_eq!(named.camera.target, TargetDesc::Object("pot".into()));
        assert_eq!(named.camera_target(), [4.0, 0.0, -2.0]);
        assert_eq!(
            parse_scene("()", "t.ron").unwrap().camera_target(),
            [0.0; 3]
        );
    }

    #[test]
    fn left_out_values_take_the_course_defaults() {
        let text = "(lights: [(position: (0, 0, 0), spot: Some((direction: (0, 0, -1))))], terrain: Some((heightmap: \"h.png\")))";
        let s = parse_scene(text, "d.ron").unwrap();
        let spot = s.lights[0].spot.as_ref().unwrap();
        assert_eq!((spot.exponent, spot.angle_deg), (1.0, 20.0));
        assert_eq!(s.lights[0].diffuse, [1.0; 3]);
        let t = s.terrain.unwrap();
        assert_eq!((t.half_size, t.patches, t.height_scale), (10.0, 1, 5.0));
    }

    #[test]
    fn garbage_is_refused_with_the_file_and_a_position_inside_it() {
        let mut seed = 12345u64;
        let alphabet = b"()[]{}:,\"0123456789.-eE abcdefghijklmnopqrstuvwxyzSCTO_\n";
        let mut refused = 0;
        for _ in 0..2000 {
            let len = (seed % 200) as usize;
            let text: String = (0..len)
                .map(|_| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    alphabet[(seed >> 33) as usize % alphabet.len()] as char
                })
                .collect();
            if let Err(e) = parse_scene(&text, "fuzz.ron") {
                assert!(e.to_string().starts_with("fuzz.ron"), "{e}");
                if let Some((line, col)) = e.position {
                    let lines = text.split('\n').count();
                    assert!(
                        line >= 1 && line <= lines && col >= 1,
                        "{e} in {lines} lines"
                    );
                }
                refused += 1;
            }
        }
        assert!(
            refused > 1_000,
            "only {refused} of 2000 garbage texts refused"
        );
    }
}
