//! The course's four uniform blocks as a linked program declares them,
//! read from the driver's reflection: each block found by its name and
//! bound to its binding point, each member found by its name with its
//! offset, array stride, length and type. A block is filled member by
//! member from these answers, never by an assumed order, so any order,
//! any padding and a missing member all work; what cannot be found is
//! listed once, when the program is linked.

use std::collections::HashMap;

use glow::HasContext;

/// A block of the course's interface: its name, its instance name, its
/// binding point and the members the host fills.
pub(crate) struct BlockSpec {
    /// The block's name (what `glGetUniformBlockIndex` takes).
    pub name: &'static str,
    /// The instance name, if the course declares one.
    pub instance: Option<&'static str>,
    /// The binding point the host binds it to.
    pub binding: u32,
    /// The members the host writes.
    pub members: &'static [MemberSpec],
}

/// A member the host writes: its name, and whether it takes a vector
/// (`vec3`/`vec4`) or a scalar (`float`, `int`, `bool`).
pub(crate) struct MemberSpec {
    /// Its name in the course's declaration.
    pub name: &'static str,
    /// A vector rather than a scalar.
    pub vector: bool,
}

const fn v(name: &'static str) -> MemberSpec {
    MemberSpec { name, vector: true }
}

const fn s(name: &'static str) -> MemberSpec {
    MemberSpec {
        name,
        vector: false,
    }
}

/// `LightSourceParameters`, `MaterialParameters`, `LightModelParameters`
/// and `varsUnif`, bound 0 to 3.
pub(crate) const BLOCKS: [BlockSpec; 4] = [
    BlockSpec {
        name: "LightSourceParameters",
        instance: Some("LightSource"),
        binding: 0,
        members: &[
            v("ambient"),
            v("diffuse"),
            v("specular"),
            v("position"),
            v("spotDirection"),
            s("spotExponent"),
            s("spotAngleOuverture"),
            s("constantAttenuation"),
            s("linearAttenuation"),
            s("quadraticAttenuation"),
        ],
    },
    BlockSpec {
        name: "MaterialParameters",
        instance: Some("FrontMaterial"),
        binding: 1,
        members: &[
            v("emission"),
            v("ambient"),
            v("diffuse"),
            v("specular"),
            s("shininess"),
        ],
    },
    BlockSpec {
        name: "LightModelParameters",
        instance: Some("LightModel"),
        binding: 2,
        members: &[v("ambient"), s("twoSide")],
    },
    BlockSpec {
        name: "varsUnif",
        instance: None,
        binding: 3,
        members: &[
            s("typeIllumination"),
            s("utiliseSpot"),
            s("utiliseBlinn"),
            s("utiliseDirect"),
            s("afficheNormales"),
            s("tempsGlissement"),
            s("iTexCoul"),
            s("iTexNorm"),
        ],
    },
];

/// Where one member lies in its block, as the driver says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Member {
    /// `GL_UNIFORM_OFFSET`, bytes.
    pub offset: usize,
    /// `GL_UNIFORM_ARRAY_STRIDE`, bytes (0 for a single value).
    pub stride: usize,
    /// `GL_UNIFORM_SIZE`: the array's length, 1 for a single value.
    pub count: usize,
    /// `GL_UNIFORM_TYPE`.
    pub ty: u32,
}

/// A block of a linked program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Block {
    /// `GL_UNIFORM_BLOCK_DATA_SIZE`, bytes.
    pub size: usize,
    /// The members found, by the course's name.
    pub members: HashMap<&'static str, Member>,
}

/// What a program declares of the four blocks, in [`BLOCKS`]' order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct Reflection {
    /// Each block, when the program has it.
    pub blocks: [Option<Block>; 4],
    /// `Block.member` (or `Block`) for each one the program lacks.
    pub missing: Vec<String>,
}

/// The names a member may be reported under: the block's name is the
/// prefix GL specifies for an instance-named block; the instance name is
/// tried too, and the bare name for a block without one. An array is
/// reported with `[0]`.
fn candidates(block: &BlockSpec, member: &str) -> Vec<String> {
    let mut bases = vec![format!("{}.{member}", block.name)];
    if let Some(i) = block.instance {
        bases.push(format!("{i}.{member}"));
    }
    bases.push(member.to_string());
    bases
        .into_iter()
        .flat_map(|b| [format!("{b}[0]"), b])
        .collect()
}

/// Asks the driver for `program`'s blocks and binds each one found to its
/// binding point. `expect_blocks` says whether a missing block is worth
/// reporting (the terrain program uses none).
pub(crate) fn reflect(
    gl: &glow::Context,
    program: glow::Program,
    expect_blocks: bool,
) -> Reflection {
    let mut out = Reflection::default();
    for (slot, spec) in BLOCKS.iter().enumerate() {
        // SAFETY: introspection and block binding of a linked program of
        // this context.
        let index = unsafe { gl.get_uniform_block_index(program, spec.name) };
        let Some(index) = index else {
            if expect_blocks {
                out.missing.push(spec.name.to_string());
            }
            continue;
        };
        // SAFETY: as above; `index` is an active block of the program.
        let size = unsafe {
            gl.uniform_block_binding(program, index, spec.binding);
            gl.get_active_uniform_block_parameter_i32(program, index, glow::UNIFORM_BLOCK_DATA_SIZE)
        };
        let size = size.max(0) as usize;
        let mut members = HashMap::new();
        let mut trial = vec![0u8; size];
        for m in spec.members {
            let Some(found) = find_member(gl, program, index, spec, m.name) else {
                out.missing.push(format!("{}.{}", spec.name, m.name));
                continue;
            };
            // A member the host could not fill counts as missing, with why.
            let sample = if m.vector {
                Value::Vectors(vec![[0.0; 4]])
            } else {
                Value::Float(0.0)
            };
            match write(&mut trial, &found, &sample) {
                Ok(()) => {
                    members.insert(m.name, found);
                }
                Err(why) => out
                    .missing
                    .push(format!("{}.{} ({why})", spec.name, m.name)),
            }
        }
        out.blocks[slot] = Some(Block { size, members });
    }
    out
}

fn find_member(
    gl: &glow::Context,
    program: glow::Program,
    block_index: u32,
    spec: &BlockSpec,
    name: &str,
) -> Option<Member> {
    let names = candidates(spec, name);
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    // SAFETY: introspection of a linked program of this context, with
    // indices the driver returned.
    unsafe {
        gl.get_uniform_indices(program, &refs)
            .into_iter()
            .flatten()
            .find(|&i| {
                gl.get_active_uniforms_parameter(program, &[i], glow::UNIFORM_BLOCK_INDEX)[0]
                    == block_index as i32
            })
            .map(|i| {
                let q = |pname| {
                    gl.get_active_uniforms_parameter(program, &[i], pname)[0].max(0) as usize
                };
                Member {
                    offset: q(glow::UNIFORM_OFFSET),
                    stride: q(glow::UNIFORM_ARRAY_STRIDE),
                    count: q(glow::UNIFORM_SIZE).max(1),
                    ty: q(glow::UNIFORM_TYPE) as u32,
                }
            })
    }
}

/// A value the host writes into a member.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Value {
    /// One vector per array element (a `vec3` member takes the first three).
    Vectors(Vec<[f32; 4]>),
    /// A `float`.
    Float(f32),
    /// An `int`.
    Int(i32),
    /// A `bool`.
    Bool(bool),
}

fn put(out: &mut [u8], at: usize, bytes: [u8; 4]) -> bool {
    match out.get_mut(at..at + 4) {
        Some(slot) => {
            slot.copy_from_slice(&bytes);
            true
        }
        None => false,
    }
}

/// Writes `value` into `member` of a block's bytes, converting between
/// the scalar types (a student may declare a switch `int` or `bool`).
/// Returns why it could not, for a type it cannot hold.
pub(crate) fn write(out: &mut [u8], member: &Member, value: &Value) -> Result<(), String> {
    let scalar = |v: &Value| -> Option<(f32, i32)> {
        match *v {
            Value::Float(f) => Some((f, f as i32)),
            Value::Int(i) => Some((i as f32, i)),
            Value::Bool(b) => Some((f32::from(u8::from(b)), i32::from(b))),
            Value::Vectors(_) => None,
        }
    };
    let components = match member.ty {
        glow::FLOAT_VEC2 => 2,
        glow::FLOAT_VEC3 => 3,
        glow::FLOAT_VEC4 => 4,
        _ => 0,
    };
    let fits = match (value, member.ty) {
        (Value::Vectors(vs), _) if components > 0 => {
            for (k, v) in vs.iter().take(member.count).enumerate() {
                let base = member.offset + k * member.stride;
                for (c, x) in v.iter().take(components).enumerate() {
                    if !put(out, base + 4 * c, x.to_ne_bytes()) {
                        return Err("lies outside its block".into());
                    }
                }
            }
            true
        }
        (v, glow::FLOAT) => {
            scalar(v).is_some_and(|(f, _)| put(out, member.offset, f.to_ne_bytes()))
        }
        (v, glow::INT | glow::BOOL | glow::UNSIGNED_INT) => {
            scalar(v).is_some_and(|(_, i)| put(out, member.offset, i.to_ne_bytes()))
        }
        _ => false,
    };
    if fits {
        Ok(())
    } else {
        Err(format!(
            "has GL type 0x{:04x}, which the host cannot fill",
            member.ty
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn member_names_are_tried_as_gl_reports_them() {
        let c = candidates(&BLOCKS[0], "position");
        assert_eq!(c[0], "LightSourceParameters.position[0]");
        assert!(c.contains(&"LightSource.position".to_string()));
        let v = candidates(&BLOCKS[3], "iTexCoul");
        assert_eq!(
            v,
            [
                "varsUnif.iTexCoul[0]",
                "varsUnif.iTexCoul",
                "iTexCoul[0]",
                "iTexCoul"
            ]
        );
    }

    #[test]
    fn values_follow_the_member_s_declared_type_and_stride() {
        let mut bytes = vec![0u8; 64];
        let f32_at = |b: &[u8], at: usize| f32::from_ne_bytes(b[at..at + 4].try_into().unwrap());
        let i32_at = |b: &[u8], at: usize| i32::from_ne_bytes(b[at..at + 4].try_into().unwrap());
        let vec3s = Member {
            offset: 16,
            stride: 16,
            count: 2,
            ty: glow::FLOAT_VEC3,
        };
        let v = Value::Vectors(vec![[1.0, 2.0, 3.0, 9.0], [4.0, 5.0, 6.0, 9.0], [7.0; 4]]);
        write(&mut bytes, &vec3s, &v).unwrap();
        assert_eq!(f32_at(&bytes, 16 + 8), 3.0);
        assert_eq!(
            f32_at(&bytes, 16 + 12),
            0.0,
            "a vec3 leaves its padding alone"
        );
        assert_eq!(f32_at(&bytes, 32 + 4), 5.0);
        assert_eq!(f32_at(&bytes, 48), 0.0, "no third element is declared");
        let as_int = Member {
            offset: 0,
            stride: 0,
            count: 1,
            ty: glow::INT,
        };
        write(&mut bytes, &as_int, &Value::Bool(true)).unwrap();
        assert_eq!(i32_at(&bytes, 0), 1);
        let as_float = Member {
            ty: glow::FLOAT,
            offset: 4,
            ..as_int
        };
        write(&mut bytes, &as_float, &Value::Int(3)).unwrap();
        assert_eq!(f32_at(&bytes, 4), 3.0);
        let outside = Member {
            offset: 62,
            ..as_float
        };
        assert!(write(&mut bytes, &outside, &Value::Float(1.0)).is_err());
        let matrix = Member {
            ty: glow::FLOAT_MAT4,
            ..as_float
        };
        assert!(
            write(&mut bytes, &matrix, &Value::Float(1.0))
                .unwrap_err()
                .contains("0x")
        );
    }
}
