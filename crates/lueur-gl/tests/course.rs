//! The course host and the probe, asked of the driver: the names under
//! which Mesa reports the members of the course's blocks (an instance-
//! named block's members carry the block's name, arrays carry `[0]`, a
//! block without an instance name has bare names), what a course program
//! lacks, and the triangles and weights the probe reads back.
//!
//! GL contexts are not `Send`: each test makes its own headless context
//! (Mesa's llvmpipe) on its own thread.

use std::path::PathBuf;

use glow::HasContext;
use lueur_gl::{
    CourseProgram, CourseShaders, DevicePreference, Faces, Headless, Probe, Renderer,
    ShaderLibrary, create_headless,
};

fn context() -> Headless {
    create_headless(DevicePreference::Software)
        .expect("a headless OpenGL 4.5 context (Mesa llvmpipe)")
}

fn course_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shaders/course")
}

/// Links `phong.*` of the course set directly and lists its active
/// uniforms with their block index.
fn active_uniforms(gl: &glow::Context) -> Vec<(String, i32, i32)> {
    let dir = course_dir();
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).expect("a course file");
    // SAFETY: plain shader and program calls on the current context; the
    // objects are deleted before returning.
    unsafe {
        let program = gl.create_program().unwrap();
        let mut shaders = Vec::new();
        for (kind, file) in [
            (glow::VERTEX_SHADER, "phong.sommets.glsl"),
            (glow::FRAGMENT_SHADER, "phong.fragments.glsl"),
        ] {
            let s = gl.create_shader(kind).unwrap();
            gl.shader_source(s, &read(file));
            gl.compile_shader(s);
            assert!(
                gl.get_shader_compile_status(s),
                "{file}: {}",
                gl.get_shader_info_log(s)
            );
            gl.attach_shader(program, s);
            shaders.push(s);
        }
        gl.link_program(program);
        assert!(gl.get_program_link_status(program));
        let out = (0..gl.get_active_uniforms(program))
            .filter_map(|i| {
                let u = gl.get_active_uniform(program, i)?;
                let block =
                    gl.get_active_uniforms_parameter(program, &[i], glow::UNIFORM_BLOCK_INDEX)[0];
                Some((u.name, u.size, block))
            })
            .collect();
        for s in shaders {
            gl.delete_shader(s);
        }
        gl.delete_program(program);
        out
    }
}

#[test]
fn mesa_names_members_by_block_name_with_array_subscripts() {
    let ctx = context();
    let uniforms = active_uniforms(&ctx.gl);
    let find = |name: &str| uniforms.iter().find(|(n, _, _)| n == name);
    let position = find("LightSourceParameters.position[0]").expect("block-name prefix and [0]");
    assert_eq!(position.1, 3, "an array of the three lights");
    assert!(position.2 >= 0, "inside a block");
    assert!(
        find("LightSource.position[0]").is_none(),
        "not the instance name"
    );
    assert!(find("MaterialParameters.shininess").is_some());
    assert!(find("LightModelParameters.twoSide").is_some());
    let bare = find("typeIllumination").expect("varsUnif has no instance name");
    assert!(bare.2 >= 0);
    let plain = find("matrVisu").expect("a plain uniform");
    assert_eq!(plain.2, -1, "outside every block");
}

#[test]
fn the_host_builds_the_course_programs_and_finds_every_member() {
    let ctx = context();
    let mut r = Renderer::new(ctx.gl.clone(), ShaderLibrary::embedded()).unwrap();
    r.set_course_shaders(Some(CourseShaders::from_dir(&course_dir()).unwrap()))
        .unwrap();
    for p in CourseProgram::ALL {
        r.build_course_program(p)
            .unwrap_or_else(|e| panic!("{}: {e}", p.label()));
    }
    let report = r.course_report().unwrap();
    assert_eq!(report.programs.len(), 3);
    assert!(
        report.programs.iter().all(|p| p.missing.is_empty()),
        "{report:?}"
    );
    assert!(report.failed.is_empty());

    // An empty fragment shader: the program does not build, and says why.
    let mut broken = CourseShaders::from_dir(&course_dir()).unwrap();
    broken.set_source("gouraud.fragments.glsl", "  \n");
    broken.set_source("tess.ctrl.glsl", "");
    r.set_course_shaders(Some(broken)).unwrap();
    let e = r.build_course_program(CourseProgram::Gouraud).unwrap_err();
    assert!(e.to_string().contains("gouraud.fragments.glsl"), "{e}");
    assert!(r.last_error().is_some());
    // Without its control shader the terrain still links: it is optional.
    r.build_course_program(CourseProgram::Terrain).unwrap();
    let report = r.course_report().unwrap();
    assert_eq!(report.failed.len(), 1);
    assert_eq!(report.failed[0].0, CourseProgram::Gouraud);
    // The same failure is not compiled again until a reload.
    assert_eq!(
        r.build_course_program(CourseProgram::Gouraud).unwrap_err(),
        e
    );
}

#[test]
fn the_probe_reads_back_triangles_and_perspective_correct_weights() {
    let ctx = context();
    let probe = Probe::new(&ctx.gl).unwrap();
    // Two triangles: a near one over the left half, a far one over all,
    // with w = 2 at one corner so the weights are not the screen's.
    let near = [
        [-1.0, -1.0, 0.0, 1.0],
        [0.0, -1.0, 0.0, 1.0],
        [-1.0, 2.0, 0.0, 2.0],
    ];
    let far = [
        [-3.0, -3.0, 0.5, 1.0],
        [3.0, -3.0, 0.5, 1.0],
        [0.0, 3.0, 0.5, 1.0],
    ];
    let clip: Vec<[f32; 4]> = far.iter().chain(&near).copied().collect();
    let px = probe.rasterise(&clip, 8, 8, Faces::Both).unwrap();
    let at = |x: usize, y: usize| px[y * 8 + x].expect("covered");
    assert_eq!(at(6, 4).triangle, 0, "the far one alone on the right");
    let p = at(1, 6);
    assert_eq!(p.triangle, 1, "the near one in front");
    assert!((p.weights.iter().sum::<f32>() - 1.0).abs() < 1e-5);
    // Pixel (1, 6), top row first, has its centre at NDC (-0.625, -0.625).
    // The weights interpolate clip positions to a point that projects there.
    let mix: Vec<f32> = (0..4)
        .map(|c| (0..3).map(|k| near[k][c] * p.weights[k]).sum())
        .collect();
    assert!((mix[0] / mix[3] + 0.625).abs() < 1e-4, "{mix:?}");
    assert!((mix[1] / mix[3] + 0.625).abs() < 1e-4, "{mix:?}");
    let back = probe.rasterise(&clip, 8, 8, Faces::Back).unwrap();
    assert!(
        back.iter().all(Option::is_none),
        "both are counter-clockwise"
    );
    // SAFETY: a plain query of the current context.
    let errors = unsafe { ctx.gl.get_error() };
    assert_eq!(errors, glow::NO_ERROR);
}

#[test]
fn dropping_the_renderer_frees_the_course_host_s_objects() {
    let ctx = context();
    let gl = &ctx.gl;
    // SAFETY: queries of object names on the current context.
    let live = || unsafe {
        (1..2048u32)
            .filter_map(std::num::NonZeroU32::new)
            .filter(|&n| {
                gl.is_program(glow::NativeProgram(n)) || gl.is_buffer(glow::NativeBuffer(n))
            })
            .count()
    };
    let before = live();
    let mut r = Renderer::new(gl.clone(), ShaderLibrary::embedded()).unwrap();
    let without_course = live();
    r.set_course_shaders(Some(CourseShaders::from_dir(&course_dir()).unwrap()))
        .unwrap();
    for p in CourseProgram::ALL {
        r.build_course_program(p).unwrap();
    }
    // A buffer is an object once bound; the programs are at once.
    assert!(live() >= without_course + 3, "the three programs");
    r.set_course_shaders(None).unwrap();
    assert_eq!(
        live(),
        without_course,
        "leaving the course shaders frees them"
    );
    r.set_course_shaders(Some(CourseShaders::from_dir(&course_dir()).unwrap()))
        .unwrap();
    r.build_course_program(CourseProgram::Phong).unwrap();
    drop(r);
    assert_eq!(live(), before);
}

/// A folder holding the course set's `phong.*` as `encode` saves them.
fn phong_saved_as(tag: &str, encode: impl Fn(&str) -> Vec<u8>) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lueur-course-saved-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in ["phong.sommets.glsl", "phong.fragments.glsl"] {
        let text = std::fs::read_to_string(course_dir().join(f)).expect("a course file");
        std::fs::write(dir.join(f), encode(&text)).unwrap();
    }
    dir
}

/// `text` with French comments after its `#version` line, CRLF line ends
/// and Latin-1 bytes, as a Windows editor of the 2000s saves it.
fn latin1_crlf(text: &str) -> Vec<u8> {
    let accented = text.replacen(
        '\n',
        "\n// Éclairage de Phong : « à la française », 20 °, ç, è, ù\n",
        1,
    );
    accented
        .replace('\n', "\r\n")
        .chars()
        .map(|c| u8::try_from(u32::from(c)).expect("a Latin-1 character"))
        .collect()
}

#[test]
fn the_phong_program_builds_from_files_as_windows_editors_save_them() {
    let ctx = context();
    let mut r = Renderer::new(ctx.gl.clone(), ShaderLibrary::embedded()).unwrap();

    let latin1 = phong_saved_as("latin1", latin1_crlf);
    let shaders = CourseShaders::from_dir(&latin1).unwrap();
    assert!(
        shaders
            .source("phong.sommets.glsl")
            .unwrap()
            .contains("« à la française »"),
        "decoded as Windows-1252"
    );
    assert!(
        shaders
            .notes()
            .iter()
            .any(|n| n.file == "phong.fragments.glsl" && n.text.contains("Windows-1252")),
        "{:?}",
        shaders.notes()
    );
    r.set_course_shaders(Some(shaders)).unwrap();
    r.build_course_program(CourseProgram::Phong)
        .unwrap_or_else(|e| panic!("Latin-1 with CRLF: {e}"));

    let bom = phong_saved_as("bom", |t| [b"\xEF\xBB\xBF", t.as_bytes()].concat());
    r.set_course_shaders(Some(CourseShaders::from_dir(&bom).unwrap()))
        .unwrap();
    r.build_course_program(CourseProgram::Phong)
        .unwrap_or_else(|e| panic!("a byte-order mark: {e}"));

    // A driver's line numbers are the editor's: a mistake on line 6 of a
    // Latin-1 CRLF file (its comment made line 2) is reported on line 6.
    let broken = phong_saved_as("broken", |t| {
        let mut lines: Vec<&str> = t.lines().collect();
        lines.insert(4, "oops;");
        latin1_crlf(&(lines.join("\n") + "\n"))
    });
    r.set_course_shaders(Some(CourseShaders::from_dir(&broken).unwrap()))
        .unwrap();
    let e = r
        .build_course_program(CourseProgram::Phong)
        .unwrap_err()
        .to_string();
    assert!(e.contains("phong.sommets.glsl:6:"), "{e}");

    // A NUL inside a file: refused before the driver, which would stop
    // reading there, naming its line.
    let nul = phong_saved_as("nul", |t| t.replacen("\n\n", "\n\0\n", 1).into_bytes());
    r.set_course_shaders(Some(CourseShaders::from_dir(&nul).unwrap()))
        .unwrap();
    let e = r
        .build_course_program(CourseProgram::Phong)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        format!(
            "{}:2: a NUL byte (character 0) in the text; a driver reads no further",
            nul.join("phong.sommets.glsl").display()
        )
    );
    for dir in [latin1, bom, broken, nul] {
        let _ = std::fs::remove_dir_all(dir);
    }
}
