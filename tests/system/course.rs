//! The course host: a course shader folder run unchanged in place of
//! lueur's lit programs. lueur's own course-format set draws what lueur's
//! verified programs draw (the link that lets the grader trust it); the
//! blocks are filled by member name, so members in another order or
//! extra members change nothing; a reload keeps the last good program;
//! and the viewer and the grader run from the command line.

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
fn a_reload_keeps_the_last_good_course_program_and_takes_a_fixed_one() {
    let ctx = context();
    let dir = course_copy("reload");
    let options = lueur::AppOptions {
        course_shaders: Some(dir.clone()),
        ..lueur::AppOptions::default()
    };
    let mut app = lueur::App::new(Arc::clone(&ctx.gl), &options).expect("starts");
    assert!(
        !app.res.light_model.two_side,
        "the course's twoSide is false"
    );
    set(&mut app, |s| s.model = ModelKind::Sphere);
    let good = picture(&mut app);
    let program = app.renderer.main_program_id();
    assert!(program.is_some());
    let frag = dir.join("phong.fragments.glsl");
    let source = std::fs::read_to_string(&frag).unwrap();
    let broken = source.replacen(
        "coul = clamp(coul, 0.0, 1.0);",
        "coul = clamp(coul, 0.0, 1.0)\n    oops;",
        1,
    );
    std::fs::write(&frag, &broken).unwrap();
    let line = broken.lines().position(|l| l.contains("oops")).unwrap() + 1;
    assert!(!app.reload_shaders());
    let err = app
        .renderer
        .last_error()
        .expect("kept for the panel")
        .to_string();
    assert!(
        err.contains(&format!("phong.fragments.glsl:{line}:")),
        "{err}"
    );
    assert_eq!(
        app.renderer.main_program_id(),
        program,
        "the last good program stays"
    );
    assert_eq!(picture(&mut app), good);
    // A brighter material proves the fixed file is the one drawing.
    std::fs::write(
        &frag,
        source.replace("coul * texelCoul", "vec4(1.0, 0.0, 1.0, 1.0)"),
    )
    .unwrap();
    assert!(app.reload_shaders());
    assert_eq!(app.renderer.last_error(), None);
    let fixed = picture(&mut app);
    assert!(fixed.rgb().iter().any(|p| p == &[1.0, 0.0, 1.0]));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_folder_broken_at_start_runs_and_its_fix_is_picked_up() {
    let ctx = context();
    let dir = course_copy("broken-start");
    let frag = dir.join("phong.fragments.glsl");
    let source = std::fs::read_to_string(&frag).unwrap();
    std::fs::write(&frag, source.replace("FragColor =", "FragColour =")).unwrap();
    let options = lueur::AppOptions {
        course_shaders: Some(dir.clone()),
        ..lueur::AppOptions::default()
    };
    let mut app = lueur::App::new(Arc::clone(&ctx.gl), &options).expect("runs anyway");
    assert!(
        app.messages
            .iter()
            .any(|m| m.contains("phong.fragments.glsl")),
        "{:?}",
        app.messages
    );
    set(&mut app, |s| s.model = ModelKind::Sphere);
    let empty = picture(&mut app);
    assert!(
        empty.rgb().iter().all(|p| p == &[0.2; 3]),
        "nothing builds, nothing is drawn"
    );
    assert!(!app.reload_shaders(), "still broken: the reload says so");
    std::fs::write(&frag, &source).unwrap();
    assert!(app.reload_shaders());
    assert!(picture(&mut app).rgb().iter().any(|p| p != &[0.2; 3]));
    assert_eq!(app.renderer.last_error(), None);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_viewer_runs_a_course_folder_headless_and_says_so() {
    let png = temp_png("course");
    let dir = course_dir();
    let out = run_viewer(&[
        "--headless",
        "--size",
        "96x96",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--keys",
        "m m t p",
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]);
    let state = state_of(&out);
    let shaders = &state["shaders"];
    assert_eq!(shaders["set"], "course");
    let programs = shaders["course"]["programs"].as_array().unwrap();
    let names: Vec<&str> = programs
        .iter()
        .map(|p| p["program"].as_str().unwrap())
        .collect();
    // Phong draws the first frame, Gouraud the last: each is built when
    // first drawn with, and the terrain never was.
    assert_eq!(names, ["gouraud", "phong"]);
    assert_eq!(state["model"]["i_tex_coul"], 1);
    assert!(
        programs
            .iter()
            .all(|p| p["built"] == true && p["missing"].as_array().unwrap().is_empty())
    );
    assert!(png.exists());
    let _ = std::fs::remove_file(png);
}

#[test]
fn the_state_names_the_plain_uniforms_the_host_cannot_set() {
    let dir = course_copy("cli-interface");
    let f = dir.join("phong.sommets.glsl");
    let text = std::fs::read_to_string(&f).unwrap();
    std::fs::write(&f, text.replace("matrProj", "matrProjection")).unwrap();
    let png = temp_png("course-interface");
    let out = run_viewer(&[
        "--headless",
        "--size",
        "64x64",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]);
    let state = state_of(&out);
    let programs = state["shaders"]["course"]["programs"].as_array().unwrap();
    let phong = programs.iter().find(|p| p["program"] == "phong").unwrap();
    let interface: Vec<&str> = phong["interface"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|n| n.as_str())
        .collect();
    assert!(
        interface
            .iter()
            .any(|n| n.contains("uniform matrProjection (mat4) is not one the host sets")),
        "{interface:?}"
    );
    let _ = std::fs::remove_file(png);
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_viewer_fails_on_a_course_folder_that_does_not_build() {
    let dir = course_copy("cli-broken");
    std::fs::write(
        dir.join("phong.sommets.glsl"),
        "#version 410\nvoid main() { nope }\n",
    )
    .unwrap();
    let png = temp_png("course-broken");
    let out = run_viewer(&[
        "--headless",
        "--size",
        "32x32",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("phong.sommets.glsl:2:"), "{err}");
    let none = run_viewer(&["--headless", "--course-shaders", "/no/such/folder"]);
    assert!(!none.status.success());
    assert!(String::from_utf8_lossy(&none.stderr).contains("/no/such/folder"));
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_file(png);
}

#[test]
fn the_viewer_reports_how_the_course_files_were_read() {
    let dir = course_copy("cli-notes");
    let text = std::fs::read(dir.join("phong.sommets.glsl")).unwrap();
    std::fs::write(
        dir.join("phong.sommets.glsl"),
        [b"\xEF\xBB\xBF".as_slice(), &text].concat(),
    )
    .unwrap();
    std::fs::rename(
        dir.join("phong.fragments.glsl"),
        dir.join("Phong.fragments.glsl"),
    )
    .unwrap();
    let png = temp_png("course-notes");
    let state = state_of(&run_viewer(&[
        "--headless",
        "--software",
        "--size",
        "32x32",
        "--course-shaders",
        dir.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
        "--print-state",
    ]));
    let course = &state["shaders"]["course"];
    assert_eq!(course["programs"][0]["program"], "phong");
    assert_eq!(course["programs"][0]["built"], true, "{course}");
    let notes: Vec<&str> = course["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n.as_str().unwrap())
        .collect();
    assert_eq!(notes.len(), 2, "{notes:?}");
    assert!(
        notes[0].starts_with("phong.sommets.glsl: starts with a UTF-8 byte-order mark"),
        "{notes:?}"
    );
    assert!(
        notes[1].starts_with("phong.fragments.glsl: read from Phong.fragments.glsl"),
        "{notes:?}"
    );

    // The folder above the course's: refused, naming the one to give.
    let above = std::env::temp_dir().join(format!("lueur-course-above-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&above);
    std::fs::create_dir_all(&above).unwrap();
    let nested = above.join("nuanceurs");
    std::fs::rename(&dir, &nested).unwrap();
    let out = run_viewer(&["--headless", "--course-shaders", above.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains(&format!(
            "; they are in {}: give that folder",
            nested.display()
        )),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(above);
    let _ = std::fs::remove_file(png);
}

fn check_binary() -> PathBuf {
    let viewer = crate::viewer_cli::viewer_binary();
    let check = viewer.with_file_name(format!("check{}", std::env::consts::EXE_SUFFIX));
    assert!(
        check.exists(),
        "{} is missing: run the tests with `cargo test`, which builds the examples",
        check.display()
    );
    check
}

fn run_check(dir: &Path, out: Option<&Path>) -> std::process::Output {
    let mut c = std::process::Command::new(check_binary());
    c.arg(dir).args(["--size", "96", "--software"]);
    if let Some(out) = out {
        c.arg("--out").arg(out);
    }
    c.output().expect("the grader starts")
}

#[test]
fn the_grader_prints_its_table_writes_its_report_and_exits_by_the_verdicts() {
    let report = std::env::temp_dir().join(format!("lueur-check-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&report);
    let good = run_check(&course_dir(), Some(&report));
    let table = String::from_utf8_lossy(&good.stdout);
    assert!(
        good.status.success(),
        "{table}{}",
        String::from_utf8_lossy(&good.stderr)
    );
    for r in lueur::grade::plan::Requirement::ALL {
        assert!(
            table
                .lines()
                .any(|l| l.starts_with(r.label()) && l.contains(" pass ")),
            "{table}"
        );
    }
    let html = std::fs::read_to_string(report.join("index.html")).unwrap();
    assert_eq!(html.matches("<section id=\"E").count(), 10);
    for s in lueur::grade::plan::STATES {
        for r in s.graded {
            // Every state shows the student's picture; the spots one per
            // light that lights enough of the model.
            let names: Vec<String> = match r {
                lueur::grade::plan::Requirement::E13 => {
                    (1..=3).map(|k| format!("light{k}-student")).collect()
                }
                _ => vec!["student".to_string()],
            };
            let shown = names.iter().any(|name| {
                let png = format!("{}-{}-{name}.png", r.label(), s.name);
                report.join(&png).exists() && html.contains(&png)
            });
            assert!(shown, "{} {}: no student picture", r.label(), s.name);
        }
    }
    for picture in ["expected", "difference"] {
        let png = format!("E1-phong-sphere-{picture}.png");
        assert!(report.join(&png).exists() && html.contains(&png), "{png}");
    }

    let dir = course_copy("cli-check");
    let f = dir.join("phong.fragments.glsl");
    let text = std::fs::read_to_string(&f).unwrap();
    std::fs::write(
        &f,
        text.replace("- vec2(tempsGlissement", "+ vec2(tempsGlissement"),
    )
    .unwrap();
    let bad = run_check(&dir, None);
    assert_eq!(bad.status.code(), Some(1));
    let table = String::from_utf8_lossy(&bad.stdout);
    assert!(
        table
            .lines()
            .any(|l| l.starts_with("E8") && l.contains("slides westwards")),
        "{table}"
    );

    let none = run_check(Path::new("/no/such/folder"), None);
    assert_eq!(none.status.code(), Some(2));
    let _ = std::fs::remove_dir_all(dir);
    let _ = std::fs::remove_dir_all(report);
}

#[test]
fn with_the_course_s_shaders_f6_and_floor_are_unavailable_and_said_so() {
    let dir = course_dir();
    let dir = dir.to_str().unwrap();
    let run = |tag: &str, args: &[&str]| {
        let png = temp_png(tag);
        let mut all = vec![
            "--headless",
            "--size",
            "64x64",
            "--course-shaders",
            dir,
            "--out",
            png.to_str().unwrap(),
            "--print-state",
        ];
        all.extend_from_slice(args);
        let out = run_viewer(&all);
        let picture = std::fs::read(&png).ok();
        let _ = std::fs::remove_file(png);
        (out, picture)
    };
    // F6 is refused with its reason, and the state says the course's look.
    let (out, with_f6) = run("course-f6", &["--keys", "t f6"]);
    let state = state_of(&out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(state["settings"]["color_space"], "Course", "{err}");
    assert!(err.contains("f6: sRGB-correct lighting"), "{err}");
    let unavailable = state["shaders"]["course"]["unavailable"]
        .as_array()
        .expect("the keys unavailable with the course's shaders");
    assert!(
        unavailable
            .iter()
            .any(|l| l.as_str().is_some_and(|l| l.starts_with("f6: "))),
        "{unavailable:?}"
    );
    let (_, without) = run("course-no-f6", &["--keys", "t"]);
    assert_eq!(with_f6, without, "f6 changed the picture");
    // What the command line asks for and cannot be: refused in one line.
    for (args, needles) in [
        (&["--floor"][..], &["--floor", "--course-shaders"][..]),
        (
            &["--split", "f6"][..],
            &["--split f6", "--course-shaders"][..],
        ),
    ] {
        let (out, picture) = run("course-refused", args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} ran: {err}");
        for n in needles {
            assert!(err.contains(n), "{args:?}: `{n}` missing from {err}");
        }
        assert!(err.trim().lines().count() == 1, "{err}");
        assert!(picture.is_none(), "{args:?}: a picture was written");
    }
    // A scene asking for sRGB-correct lighting and its split is told no.
    let scene = std::env::temp_dir().join(format!("lueur-course-srgb-{}.ron", std::process::id()));
    std::fs::write(
        &scene,
        "(modes: (color_space: Some(\"srgb\")), split: Some(\"f6\"), objects: [(mesh: Cube(), scale: 3)])",
    )
    .unwrap();
    let (out, _) = run("course-scene", &["--scene", scene.to_str().unwrap()]);
    let _ = std::fs::remove_file(&scene);
    let state = state_of(&out);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(state["settings"]["color_space"], "Course", "{err}");
    assert!(
        err.contains("color_space srgb: sRGB-correct lighting"),
        "{err}"
    );
    assert!(err.contains("split f6: sRGB-correct lighting"), "{err}");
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

#[test]
fn a_slow_course_shader_stops_at_the_time_limit_naming_its_program() {
    let dir = course_copy("slow");
    slow_shader(&dir, "phong.fragments.glsl", 65536);
    let png = temp_png("course-slow");
    let start = std::time::Instant::now();
    // Mesa's shader cache would hide the compile on a second run.
    let out = std::process::Command::new(crate::viewer_cli::viewer_binary())
        .args([
            "--headless",
            "--software",
            "--size",
            "64x64",
            "--time-limit",
            "8",
        ])
        .args(["--course-shaders", dir.to_str().unwrap()])
        .args(["--out", png.to_str().unwrap()])
        .env("MESA_SHADER_CACHE_DISABLE", "true")
        .output()
        .expect("the viewer starts");
    let took = start.elapsed();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(lueur::cli::TIME_LIMIT_EXIT_CODE),
        "{err}"
    );
    assert!(err.contains("--time-limit 8 s"), "{err}");
    let program = dir.join("phong.fragments.glsl");
    assert!(
        err.contains("the course's phong program") && err.contains(program.to_str().unwrap()),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(!png.exists(), "a picture was written");
    // Stopped at the limit, not when the compile ended (a minute or more).
    assert!(took < std::time::Duration::from_secs(30), "{took:?}");
    // A limit that is not a number of seconds is refused up front, and
    // the limit is a headless run's.
    for (bad, said) in [
        ("-1", "-1"),
        ("nan", "NaN"),
        ("1e300", "1e300"),
        ("inf", "inf"),
    ] {
        let flag = format!("--time-limit={bad}");
        let out = run_viewer(&["--headless", &flag, "--out", png.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success() && err.contains(&format!("--time-limit {said}: expected")),
            "{bad}: {err}"
        );
        assert_eq!(err.trim().lines().count(), 1, "{err}");
        assert!(!png.exists(), "{bad}: a picture was written");
    }
    let windowed = run_viewer(&["--time-limit", "5"]);
    assert!(!windowed.status.success());
    let _ = std::fs::remove_dir_all(dir);
}
