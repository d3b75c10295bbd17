//! The plain uniforms and the attributes of a linked course program,
//! against what the host sets: the skeleton's names, GLSL types and
//! attribute locations. A uniform the host does not set keeps its default
//! (zero), a uniform of another type than the host's call is not set at
//! all, and an attribute at a location the host does not feed reads a
//! constant; each is said once, in one line, when the program is linked,
//! as the blocks' missing members are. Only what the driver reports as
//! active is checked: a uniform the shaders do not use is not a mistake.

use glow::HasContext;

use super::CourseProgram;
use crate::mesh::location;

/// The GLSL name of a GL type, for messages.
pub(crate) fn glsl_type(ty: u32) -> String {
    let name = match ty {
        glow::FLOAT => "float",
        glow::FLOAT_VEC2 => "vec2",
        glow::FLOAT_VEC3 => "vec3",
        glow::FLOAT_VEC4 => "vec4",
        glow::INT => "int",
        glow::INT_VEC2 => "ivec2",
        glow::INT_VEC3 => "ivec3",
        glow::INT_VEC4 => "ivec4",
        glow::UNSIGNED_INT => "uint",
        glow::BOOL => "bool",
        glow::FLOAT_MAT2 => "mat2",
        glow::FLOAT_MAT3 => "mat3",
        glow::FLOAT_MAT4 => "mat4",
        glow::SAMPLER_2D => "sampler2D",
        glow::SAMPLER_3D => "sampler3D",
        glow::SAMPLER_CUBE => "samplerCube",
        _ => return format!("GL type 0x{ty:04x}"),
    };
    name.to_string()
}

fn is_sampler(ty: u32) -> bool {
    matches!(
        ty,
        glow::SAMPLER_1D
            | glow::SAMPLER_2D
            | glow::SAMPLER_3D
            | glow::SAMPLER_CUBE
            | glow::SAMPLER_2D_RECT
            | glow::SAMPLER_2D_ARRAY
    )
}

/// A plain uniform the host sets: its name and the types it accepts.
struct Expected {
    name: &'static str,
    types: &'static [u32],
    /// What the host calls it, for the message.
    host: &'static str,
}

const fn expected(name: &'static str, types: &'static [u32], host: &'static str) -> Expected {
    Expected { name, types, host }
}

const MAT4: &[u32] = &[glow::FLOAT_MAT4];

/// The plain uniforms of the lit programs.
const LIT: &[Expected] = &[
    expected("matrModel", MAT4, "a mat4"),
    expected("matrVisu", MAT4, "a mat4"),
    expected("matrProj", MAT4, "a mat4"),
    expected(
        "matrNormale",
        &[glow::FLOAT_MAT3, glow::FLOAT_MAT4],
        "a mat3 (or mat4)",
    ),
    expected("laTextureCoul", &[glow::SAMPLER_2D], "texture unit 0"),
    expected("laTextureNorm", &[glow::SAMPLER_2D], "texture unit 1"),
];

/// The plain uniforms of the terrain program (its heightmap sampler may
/// have any name: every sampler reads unit 0, where the host binds it).
const TERRAIN: &[Expected] = &[
    expected("matrModel", MAT4, "a mat4"),
    expected("matrVisu", MAT4, "a mat4"),
    expected("matrProj", MAT4, "a mat4"),
    expected(
        "TessLevelInner",
        &[glow::FLOAT, glow::INT, glow::UNSIGNED_INT],
        "a float",
    ),
    expected(
        "TessLevelOuter",
        &[glow::FLOAT, glow::INT, glow::UNSIGNED_INT],
        "a float",
    ),
];

/// The attributes the host feeds, by program.
fn attributes(which: CourseProgram) -> &'static [(&'static str, u32)] {
    const LIT: &[(&str, u32)] = &[
        ("Vertex", location::POSITION),
        ("Normal", location::NORMAL),
        ("TexCoord", location::TEXCOORD),
    ];
    const PATCH: &[(&str, u32)] = &[
        ("Vertex", location::POSITION),
        ("TexCoord", location::TEXCOORD),
    ];
    match which {
        CourseProgram::Terrain => PATCH,
        _ => LIT,
    }
}

fn fed(which: CourseProgram) -> String {
    attributes(which)
        .iter()
        .map(|(n, l)| format!("{n} at {l}"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Why nothing `program` writes can show, if so: its `FragColor` is not
/// output 0, the one the host draws into.
pub(crate) fn silent(gl: &glow::Context, program: glow::Program) -> Option<String> {
    // SAFETY: introspection of a linked program of this context.
    let location = unsafe { gl.get_frag_data_location(program, "FragColor") };
    (location > 0).then(|| {
        format!("FragColor is at location {location}: the host reads output 0, so nothing it writes shows")
    })
}

/// What the host cannot set or feed in `program`, one line each.
pub(crate) fn check(
    gl: &glow::Context,
    program: glow::Program,
    which: CourseProgram,
) -> Vec<String> {
    let mut out = Vec::new();
    let expected = match which {
        CourseProgram::Terrain => TERRAIN,
        _ => LIT,
    };
    // SAFETY: introspection of a linked program of this context, with
    // indices below the counts the driver returned.
    unsafe {
        for i in 0..gl.get_active_uniforms(program) {
            let Some(u) = gl.get_active_uniform(program, i) else {
                continue;
            };
            let in_block =
                gl.get_active_uniforms_parameter(program, &[i], glow::UNIFORM_BLOCK_INDEX)[0] >= 0;
            if in_block || u.name.starts_with("gl_") {
                continue;
            }
            let name = u.name.trim_end_matches("[0]");
            match expected.iter().find(|e| e.name == name) {
                Some(e) if e.types.contains(&u.utype) => {}
                Some(e) => out.push(format!(
                    "{name} is a {}: the host sets {}, so it is never set",
                    glsl_type(u.utype),
                    e.host
                )),
                None if is_sampler(u.utype) && which == CourseProgram::Terrain => {}
                None if is_sampler(u.utype) => out.push(format!(
                    "sampler {name} is not one the host sets (laTextureCoul, laTextureNorm): it \
                     reads texture unit 0, the colour texture"
                )),
                None => out.push(format!(
                    "uniform {name} ({}) is not one the host sets: it stays zero",
                    glsl_type(u.utype)
                )),
            }
        }
        // The host draws output 0; a FragColor placed elsewhere draws
        // nothing the host reads.
        if let Some(why) = silent(gl, program) {
            out.push(why);
        }
        let fed_here = attributes(which);
        for i in 0..gl.get_active_attributes(program) {
            let Some(a) = gl.get_active_attribute(program, i) else {
                continue;
            };
            if a.name.starts_with("gl_") {
                continue;
            }
            let at = gl.get_attrib_location(program, &a.name);
            match fed_here.iter().find(|(n, _)| *n == a.name) {
                Some((_, l)) if at == Some(*l) => {}
                Some((_, l)) => out.push(format!(
                    "attribute {} is at location {}: the host feeds it at {l}, so it reads a \
                     constant",
                    a.name,
                    at.map_or("unknown".to_string(), |x| x.to_string())
                )),
                None => out.push(format!(
                    "attribute {} is not one the host feeds ({}): it reads a constant",
                    a.name,
                    fed(which)
                )),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_are_named_as_glsl_writes_them() {
        assert_eq!(glsl_type(glow::FLOAT_MAT3), "mat3");
        assert_eq!(glsl_type(glow::SAMPLER_2D), "sampler2D");
        assert!(glsl_type(0x1234).contains("0x1234"));
        assert_eq!(
            fed(CourseProgram::Terrain),
            "Vertex at 0, TexCoord at 8",
            "the patch has no normals"
        );
    }
}
