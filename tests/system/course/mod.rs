//! The course host: a course shader folder run unchanged in place of
//! lueur's lit programs. lueur's own course-format set draws what lueur's
//! verified programs draw (the link that lets the grader trust it); the
//! blocks are filled by member name, so members in another order or
//! extra members change nothing; a reload keeps the last good program;
//! and the viewer and the grader run from the command line.
//!
//! This file holds the helpers, the drawing, the blocks and the panel;
//! the reloads and the command lines are modules below.

mod check;
mod reload;
mod viewer;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use lueur::picture::{Expected, Limits, Picture, STEP, compare};
use lueur_core::settings::{
    ColorTexture, Illumination, ModelKind, NormalTexture, Settings, Specular, SpotStyle,
};
use lueur_gl::CourseShaders;

use crate::support::*;
use crate::viewer_cli::{run_viewer, state_of, temp_png};

const SIZE: u32 = 160;

fn course_dir() -> PathBuf {
    lueur::assets::default_shader_dir().join("course")
}

fn own_set() -> CourseShaders {
    CourseShaders::from_dir(&course_dir()).expect("shaders/course")
}

/// A state of the viewer, everything else at its default.
fn set(app: &mut lueur::App, f: impl Fn(&mut Settings)) {
    let mut s = Settings {
        show_axes: false,
        max_tess_level: app.res.settings.max_tess_level,
        ..Settings::default()
    };
    f(&mut s);
    app.res.settings = s;
    app.step(0.0);
}

fn picture(app: &mut lueur::App) -> Picture {
    Picture::from_rgba8(SIZE, SIZE, &render_rgba8(app, SIZE, SIZE)).unwrap()
}

type State = (&'static str, fn(&mut Settings));

const STATES: &[State] = &[
    ("phong sphere", |s| s.model = ModelKind::Sphere),
    ("blinn torus", |s| {
        s.model = ModelKind::Torus;
        s.specular = Specular::Blinn;
    }),
    ("gouraud cube", |s| s.illumination = Illumination::Gouraud),
    ("earth sphere", |s| {
        s.model = ModelKind::Sphere;
        s.color_texture = ColorTexture::Earth;
    }),
    ("wall and bubbles cube", |s| {
        s.color_texture = ColorTexture::Wall;
        s.normal_texture = NormalTexture::Bubbles;
    }),
    ("direct3d spots torus", |s| {
        s.model = ModelKind::Torus;
        s.spots = true;
        s.spot_style = SpotStyle::Direct3D;
    }),
    ("opengl spots gouraud teapot", |s| {
        s.model = ModelKind::Teapot;
        s.spots = true;
        s.illumination = Illumination::Gouraud;
    }),
    ("terrain 8", |s| s.show_terrain = true),
    ("terrain 25", |s| {
        s.show_terrain = true;
        s.tess_inner = 25;
        s.tess_outer = 25;
    }),
];

#[test]
fn the_course_set_draws_what_lueur_s_own_programs_draw() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    // Both ways of drawing share one light model: lueur's own programs
    // honour twoSide as the course set does.
    let limits = Limits {
        // One step of float order, one of 8-bit rounding.
        tolerance: 2.0 * STEP,
        // Silhouette pixels of a mesh drawn with a depth pre-pass (lueur's
        // discarding meshes) against a single pass.
        max_beyond_fraction: 0.002,
        max_mean: 0.05 * f64::from(STEP),
        min_pixels: 1000,
        ..Limits::default()
    };
    for (name, f) in STATES {
        set(&mut app, f);
        app.renderer.set_course_shaders(None).unwrap();
        let lueur = picture(&mut app);
        app.renderer.set_course_shaders(Some(own_set())).unwrap();
        let course = picture(&mut app);
        assert_eq!(app.renderer.last_error(), None, "{name}");
        let covered: Vec<bool> = lueur
            .rgb()
            .iter()
            .zip(course.rgb())
            .map(|(a, b)| a != &[0.2; 3] || b != &[0.2; 3])
            .collect();
        let c = limits
            .compare(&course, &Expected::masked(&lueur, &covered).unwrap())
            .unwrap();
        assert!(limits.violations(&c).is_empty(), "{name}: {c}");
    }
    let report = app.renderer.course_report().expect("course shaders in use");
    assert!(
        report.programs.iter().all(|p| p.missing.is_empty()),
        "{report:?}"
    );
}

/// `text` with the lines of `block`'s body reordered (the last first)
/// and `extra` declared at the top.
fn reorder(text: &str, block: &str, extra: &str) -> String {
    let start = text.find(block).expect("the block") + block.len();
    let open = start + text[start..].find('{').unwrap() + 1;
    let close = open + text[open..].find('}').unwrap();
    let mut members: Vec<&str> = text[open..close]
        .lines()
        .filter(|l| !l.trim().is_empty())
        .collect();
    members.rotate_right(1);
    format!(
        "{}\n    {extra}\n{}\n{}",
        &text[..open],
        members.join("\n"),
        &text[close..]
    )
}

#[test]
fn blocks_are_filled_by_member_name_whatever_their_order() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let mut shuffled = own_set();
    // Every stage of a program must declare a block alike.
    for f in &lueur_gl::renderer::course::COURSE_FILES[..4] {
        let mut text = shuffled.source(f).unwrap().to_string();
        if text.contains("uniform varsUnif") {
            text = reorder(&text, "uniform varsUnif", "float inutilise;");
        }
        if text.contains("uniform LightSourceParameters") {
            text = reorder(
                &text,
                "uniform LightSourceParameters",
                "vec3 aussiInutilise;",
            );
        }
        if text.contains("uniform MaterialParameters") {
            text = reorder(&text, "uniform MaterialParameters", "int pasUtilise;");
        }
        shuffled.set_source(f, &text);
    }
    let states: &[State] = &[
        ("blinn, direct3d spots, textures", |s| {
            s.model = ModelKind::Torus;
            s.specular = Specular::Blinn;
            s.spots = true;
            s.spot_style = SpotStyle::Direct3D;
            s.color_texture = ColorTexture::Mosaic;
            s.normal_texture = NormalTexture::Stone;
        }),
        ("gouraud, opengl spots, earth", |s| {
            s.model = ModelKind::Sphere;
            s.illumination = Illumination::Gouraud;
            s.spots = true;
            s.color_texture = ColorTexture::Earth;
        }),
    ];
    for (name, f) in states {
        set(&mut app, f);
        app.renderer.set_course_shaders(Some(own_set())).unwrap();
        let ordered = picture(&mut app);
        app.renderer
            .set_course_shaders(Some(shuffled.clone()))
            .unwrap();
        let reordered = picture(&mut app);
        assert_eq!(app.renderer.last_error(), None, "{name}");
        let c = compare(&reordered, &Expected::all(&ordered), 0.0).unwrap();
        assert_eq!(c.beyond, 0, "{name}: {c}");
        assert!(
            ordered.rgb().iter().any(|p| p != &[0.2; 3]),
            "{name}: drawn"
        );
    }
}

#[test]
fn members_the_host_cannot_find_or_fill_are_reported_by_name() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let mut set = own_set();
    let f = "phong.fragments.glsl";
    let text = set
        .source(f)
        .unwrap()
        .replace("float tempsGlissement;", "float tempsGlisse;")
        .replace("tempsGlissement, 0.0", "tempsGlisse, 0.0")
        .replace("    float shininess;\n", "    mat4 shininess;\n")
        .replace("FrontMaterial.shininess", "FrontMaterial.shininess[0][0]");
    set.set_source(f, &text);
    app.renderer.set_course_shaders(Some(set)).unwrap();
    app.renderer
        .build_course_program(lueur_gl::CourseProgram::Phong)
        .expect("it still builds");
    let report = app.renderer.course_report().unwrap();
    let missing = &report.programs[0].missing;
    assert_eq!(missing.len(), 2, "{missing:?}");
    assert!(
        missing[0].starts_with("MaterialParameters.shininess (has GL type"),
        "{missing:?}"
    );
    assert_eq!(missing[1], "varsUnif.tempsGlissement");
}

fn course_copy(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lueur-course-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in lueur_gl::renderer::course::COURSE_FILES {
        std::fs::copy(course_dir().join(f), dir.join(f)).unwrap();
    }
    dir
}

#[test]
fn the_panel_says_which_shaders_draw() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let lueur = app.shader_set_line();
    assert!(lueur.starts_with("shaders: lueur's"), "{lueur}");
    app.set_course_shaders(Some(own_set())).unwrap();
    let course = app.shader_set_line();
    assert!(course.starts_with("shaders: the course's"), "{course}");
    assert!(course.contains(course_dir().to_str().unwrap()), "{course}");
    assert!(
        app.key_notes
            .get(lueur_core::Command::ToggleColorSpace)
            .is_some_and(|n| n.unavailable)
    );
    app.set_course_shaders(None).unwrap();
    assert_eq!(app.shader_set_line(), lueur);
    assert!(
        app.key_notes
            .get(lueur_core::Command::ToggleColorSpace)
            .is_none()
    );
}

/// Makes `file`'s `main` fill and read a local array of `size` floats
/// indexed by the fragment's position: a shader that is right, and that
/// llvmpipe takes seconds (`size` 1024) to minutes (65536) to compile.
pub fn slow_shader(dir: &Path, file: &str, size: u32) {
    let path = dir.join(file);
    let text = std::fs::read_to_string(&path).unwrap();
    let end = text.rfind('}').expect("main's closing brace");
    let slow = format!(
        "    float big[{size}];\n    for (int i = 0; i < {size}; i++) big[i] = float(i) * 1e-9;\n    \
         FragColor.r += big[(int(gl_FragCoord.x) * 97 + int(gl_FragCoord.y)) % {size}];\n"
    );
    std::fs::write(&path, format!("{}{slow}{}", &text[..end], &text[end..])).unwrap();
}
