//! The context lueur gets and how its programs find their blocks and
//! textures, asked of the driver.
//!
//! The context is an OpenGL core profile of version 4.1 or newer; when
//! `LUEUR_EXPECT_GL` names a version (`.ci/run` sets `4.1` for its run on
//! Mesa forced down to 4.1), it is exactly that one, every newer version
//! was asked for first and refused, and GLSL is the matching version: the
//! run proves it ran where it says.
//!
//! GL contexts are not `Send`: each test makes its own headless context
//! (Mesa's llvmpipe) on its own thread.

use std::sync::Arc;

use glow::HasContext;
use lueur_gl::shader::{ProgramSpec, Stage, build_program};
use lueur_gl::{
    Bindings, ContextProfile, DevicePreference, GlVersion, Headless, MIN_GL, ShaderError,
    ShaderLibrary, create_headless,
};

fn context() -> Headless {
    create_headless(DevicePreference::Software)
        .expect("a headless OpenGL 4.1 (or newer) core context (Mesa llvmpipe)")
}

/// The version `LUEUR_EXPECT_GL` names, if set.
fn expected() -> Option<GlVersion> {
    let text = std::env::var("LUEUR_EXPECT_GL").ok()?;
    let parsed = text
        .split_once('.')
        .and_then(|(a, b)| Some(GlVersion::new(a.parse().ok()?, b.parse().ok()?)));
    Some(parsed.unwrap_or_else(|| panic!("LUEUR_EXPECT_GL={text}: expected MAJOR.MINOR")))
}

#[test]
fn the_context_is_core_4_1_or_newer_and_the_version_expected() {
    let ctx = context();
    let d = &ctx.driver;
    assert_eq!(d.profile, ContextProfile::Core, "{}", d.version);
    assert!(d.gl >= MIN_GL, "{}", d.version);
    // A driver gives at least the version asked for.
    assert!(
        ctx.requested <= d.gl,
        "asked {}, got {}",
        ctx.requested,
        d.gl
    );
    assert!(
        d.version.starts_with(&d.gl.to_string()),
        "GL_VERSION {} against {}",
        d.version,
        d.gl
    );
    if let Some(want) = expected() {
        assert_eq!(d.gl, want, "{}", d.version);
        assert_eq!(
            ctx.requested, want,
            "the driver accepted a request for {}: the fallback did not run",
            ctx.requested
        );
        // From OpenGL 3.3 on, GLSL's version is the context's, with a 0.
        assert_eq!(d.glsl, format!("{}.{}0", want.major, want.minor));
    }
}

const VERTEX: &str = "\
layout(std140) uniform Alpha { vec4 a; };
layout(std140) uniform Beta { vec4 b; };
layout(location = 0) in vec4 Vertex;
void main() { gl_Position = Vertex + a + b; }
";

const FRAGMENT: &str = "\
uniform sampler2D premier;
uniform sampler2D second;
layout(location = 0) out vec4 FragColor;
void main() { FragColor = texture(premier, vec2(0.5)) + texture(second, vec2(0.5)); }
";

fn spec(bindings: Bindings) -> ProgramSpec {
    ProgramSpec {
        name: "bindings",
        stages: vec![
            Stage {
                kind: glow::VERTEX_SHADER,
                file: "unlit.vert",
            },
            Stage {
                kind: glow::FRAGMENT_SHADER,
                file: "unlit.frag",
            },
        ],
        defines: Vec::new(),
        feedback: Vec::new(),
        bindings,
    }
}

const ALL: Bindings = Bindings {
    blocks: &[("Alpha", 5), ("Beta", 2), ("Unused", 7)],
    samplers: &[("premier", 3), ("second", 1), ("absent", 6)],
};

#[test]
fn blocks_and_samplers_are_bound_by_name_and_a_missing_one_is_a_link_error() {
    let ctx = context();
    let gl = Arc::clone(&ctx.gl);
    let mut lib = ShaderLibrary::embedded();
    lib.set_source("unlit.vert", VERTEX);
    lib.set_source("unlit.frag", FRAGMENT);

    let program = build_program(&gl, &lib, &spec(ALL)).unwrap_or_else(|e| panic!("{e}"));
    // SAFETY: introspection of a linked program of the current context.
    unsafe {
        for (name, point) in [("Alpha", 5), ("Beta", 2)] {
            let index = gl
                .get_uniform_block_index(program.raw, name)
                .unwrap_or_else(|| panic!("block {name} is active"));
            let bound = gl.get_active_uniform_block_parameter_i32(
                program.raw,
                index,
                glow::UNIFORM_BLOCK_BINDING,
            );
            assert_eq!(bound, point, "block {name}");
        }
        for (name, unit) in [("premier", 3), ("second", 1)] {
            let location = gl
                .get_uniform_location(program.raw, name)
                .unwrap_or_else(|| panic!("sampler {name} is active"));
            let mut value = [-1];
            gl.get_uniform_i32(program.raw, &location, &mut value);
            assert_eq!(value[0], unit, "sampler {name}");
        }
        assert_eq!(gl.get_parameter_i32(glow::CURRENT_PROGRAM), 0);
    }

    let no_beta = Bindings {
        blocks: &[("Alpha", 5)],
        ..ALL
    };
    let no_second = Bindings {
        samplers: &[("premier", 3)],
        ..ALL
    };
    for (bindings, missing) in [(no_beta, "`Beta`"), (no_second, "`second`")] {
        match build_program(&gl, &lib, &spec(bindings)) {
            Err(ShaderError::Link { program, log }) => {
                assert_eq!(program, "bindings");
                assert!(log.contains(missing), "{log}");
            }
            other => panic!("expected a link error naming {missing}, got {other:?}"),
        }
    }
}
