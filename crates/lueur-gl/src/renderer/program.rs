//! The renderer's programs: the keys they are cached under (which shader
//! files, which switches compiled in, which pass), the cache, the
//! all-or-nothing rebuild after a shader edit, and what the driver says of
//! a linked program (its blocks' sizes, its uniforms' offsets). Where
//! their blocks and samplers are bound is `interface`'s.
//!
//! Programs are built lazily per key; a reload builds a complete new cache
//! and swaps it in only if every program built, so a shader error never
//! leaves the renderer without a program. Each program's uniform block
//! sizes are read from the driver once, when it is linked.

use std::collections::HashMap;
use std::collections::hash_map::Entry;
use std::sync::Arc;

use glow::HasContext;
use lueur_core::extract::FrameData;
use lueur_core::gpu::declared_lights;
use lueur_core::render_config::ShaderMode;
use lueur_core::settings::{ColorSpace, TerrainMesh};
use lueur_core::switches::Switches;

use super::Renderer;
use super::features::{DISCARD_DARK, switch_defines};
use super::interface::{BINDINGS, BlockSizes, GOURAUD_FEEDBACK, TERRAIN_FEEDBACK};
use crate::shader::{
    Bindings, Program, ProgramSpec, ShaderError, ShaderLibrary, Stage, build_program,
};

/// How a lit mesh is drawn.
///
/// A fragment shader that may `discard` (the TP's dark texels) makes the
/// driver shade every fragment before testing its depth, hidden ones
/// included. Such meshes are drawn in two passes instead: a depth pass
/// (`depth.frag`) that only samples the colour texture and discards, then
/// the full shading, without `discard`, of the fragments whose depth
/// equals the stored one — each visible pixel is shaded once, and the
/// picture is the same (`gl_Position` is `invariant`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum MeshPass {
    /// One pass, `discard` where the shader says.
    Single,
    /// Depth only: the colour texture's dark texels discarded.
    Depth,
    /// Full shading of the depth pass's fragments, no `discard`.
    Shade,
}

impl MeshPass {
    /// The passes a draw takes: two when its shader may discard, which
    /// the floor's never does.
    pub(crate) fn of(frame: &FrameData, switches: &Switches) -> &'static [MeshPass] {
        if switches.discards_dark_texels() && !frame.config.floor {
            &[MeshPass::Depth, MeshPass::Shade]
        } else {
            &[MeshPass::Single]
        }
    }
}

/// What a cached program is built from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum ProgramKey {
    /// A lit mesh.
    Main {
        lights: usize,
        aov: bool,
        /// Compiled in as constants, or `None`: read from `varsUnif`.
        switches: Option<Switches>,
        feedback: bool,
        pass: MeshPass,
        srgb: Option<SrgbEncoding>,
        /// The fragment shader reads the blocks' lighting values from
        /// flat inputs (`LUEUR_FLAT_INPUTS`, [`Output::flat`]).
        flat: bool,
    },
    /// The terrain: tessellated, or a grid built on the CPU (`grid`).
    Terrain {
        lights: usize,
        switches: Option<Switches>,
        feedback: bool,
        grid: bool,
        // Mesa 22's llvmpipe keeps a tessellation program's polygon mode
        // from its first draws: after filled frames, a wireframe draw with
        // the same program emits garbage lines. A program per mode avoids it.
        wireframe: bool,
        // Lit or coloured by height (F3) is compiled in, in both modes: it
        // is lueur's switch, not the spec's, and a software rasteriser runs
        // both sides of a branch on a uniform, so the unused lighting would
        // cost every fragment of the height-coloured terrain.
        lit: bool,
        srgb: Option<SrgbEncoding>,
    },
    /// A lit mesh in the cost floor ([`lueur_core::RenderConfig::floor`]):
    /// main.vert as `Main` builds it, then the colour texel, nothing else.
    Floor {
        lights: usize,
        switches: Option<Switches>,
        srgb: Option<SrgbEncoding>,
    },
    /// Axes, spot directions and light markers.
    Unlit,
}

/// The switches compiled into the frame's programs: those of the draw
/// when specialised, none (the uniforms) otherwise.
fn compiled_in(frame: &FrameData, switches: &Switches) -> Option<Switches> {
    (frame.config.shader_mode == ShaderMode::Specialized).then_some(*switches)
}

/// Where sRGB-correct lighting's linear results become sRGB.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SrgbEncoding {
    /// `GL_FRAMEBUFFER_SRGB` on an sRGB-capable colour buffer (the
    /// offscreen 8-bit targets, a window that has one).
    Framebuffer,
    /// The fragment shaders encode (`LUEUR_ENCODE_SRGB`): a float target,
    /// or a window whose framebuffer cannot be sRGB.
    Shader,
}

/// What the lit programs of a frame write into: the AOV attachments or
/// not, and, with sRGB-correct lighting, where the encoding happens.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) struct Output {
    /// The target has the AOV attachments.
    pub aov: bool,
    /// `None` in the course's look. With sRGB-correct lighting the colour
    /// texel arrives decoded and the TP's dark-texel rule re-encodes it
    /// (`LUEUR_SRGB`).
    pub srgb: Option<SrgbEncoding>,
    /// The lit fragment shaders take the blocks' lighting values from
    /// flat inputs ([`lueur_core::RenderConfig::flat_inputs`]).
    pub flat: bool,
}

impl Output {
    /// `frame` into a target with AOVs or not, whose colour buffer
    /// encodes sRGB itself or not, with flat inputs or not.
    pub(crate) fn of(frame: &FrameData, aov: bool, target_encodes: bool, flat: bool) -> Self {
        let srgb = (frame.config.color_space == ColorSpace::Srgb).then_some(if target_encodes {
            SrgbEncoding::Framebuffer
        } else {
            SrgbEncoding::Shader
        });
        Self { aov, srgb, flat }
    }
}

impl ProgramKey {
    /// The program of one pass of a lit mesh drawn with `switches`.
    pub(crate) fn mesh(
        frame: &FrameData,
        switches: &Switches,
        out: Output,
        pass: MeshPass,
    ) -> Self {
        if frame.config.floor {
            return ProgramKey::Floor {
                lights: declared_lights(frame.light_count),
                switches: compiled_in(frame, switches),
                srgb: out.srgb,
            };
        }
        ProgramKey::Main {
            lights: declared_lights(frame.light_count),
            // The depth pass writes no colour, so no AOV either, and
            // lights nothing.
            aov: out.aov && pass != MeshPass::Depth,
            switches: compiled_in(frame, switches),
            feedback: false,
            pass,
            srgb: out.srgb,
            flat: out.flat && pass != MeshPass::Depth,
        }
    }

    /// The single-pass program of a lit mesh drawn with `switches`.
    pub(crate) fn main(frame: &FrameData, switches: &Switches, out: Output) -> Self {
        Self::mesh(frame, switches, out, MeshPass::Single)
    }

    /// The spec's uniform-driven lit program for `lights` lights.
    pub(crate) fn uniform_main(lights: usize, feedback: bool) -> Self {
        ProgramKey::Main {
            lights: declared_lights(lights),
            aov: false,
            switches: None,
            feedback,
            pass: MeshPass::Single,
            srgb: None,
            flat: false,
        }
    }

    /// The terrain's program for this frame (`srgb` as [`Output::srgb`]):
    /// the grid's where the frame asks for it or the context has no
    /// tessellation shaders.
    pub(crate) fn terrain(
        frame: &FrameData,
        switches: &Switches,
        feedback: bool,
        srgb: Option<SrgbEncoding>,
        tessellation: bool,
    ) -> Self {
        ProgramKey::Terrain {
            lights: declared_lights(frame.light_count),
            switches: compiled_in(frame, switches),
            feedback,
            grid: !tessellation || frame.terrain.is_some_and(|t| t.mesh == TerrainMesh::Grid),
            wireframe: frame.config.wireframe,
            lit: frame.terrain.is_some_and(|t| t.lit),
            srgb,
        }
    }

    /// The program whose block sizes the frame's uploads follow: the
    /// first mesh's (every lit program declares the same blocks), or the
    /// terrain's, or the uniform-driven one for an empty frame.
    pub(crate) fn for_block_sizes(frame: &FrameData, out: Output, tessellation: bool) -> Self {
        match (frame.draws.first(), &frame.terrain) {
            (Some(d), _) => Self::main(frame, &frame.vars[d.slot as usize].switches, out),
            (None, Some(t)) => Self::terrain(
                frame,
                &frame.vars[t.slot as usize].switches,
                false,
                out.srgb,
                tessellation,
            ),
            (None, None) => Self::main(frame, &Switches::default(), out),
        }
    }

    fn spec(&self) -> ProgramSpec {
        let stage = |kind, file| Stage { kind, file };
        let common = |lights: usize, switches: Option<Switches>, srgb: Option<SrgbEncoding>| {
            let mut defines = vec![(
                "NB_LUMIERES".to_string(),
                declared_lights(lights).to_string(),
            )];
            defines.extend(switch_defines(switches.as_ref()));
            if srgb.is_some() {
                defines.push(("LUEUR_SRGB".into(), "1".into()));
            }
            if srgb == Some(SrgbEncoding::Shader) {
                defines.push(("LUEUR_ENCODE_SRGB".into(), "1".into()));
            }
            defines
        };
        let varyings = |on: bool, names: &[&str]| {
            if on {
                names.iter().map(|s| s.to_string()).collect()
            } else {
                Vec::new()
            }
        };
        match *self {
            ProgramKey::Main {
                lights,
                aov,
                switches,
                feedback,
                pass,
                srgb,
                flat,
            } => {
                let mut defines = common(lights, switches, srgb);
                if pass == MeshPass::Shade {
                    // The depth pass has discarded already: this one must
                    // not, whichever way its other switches are read.
                    for (name, value) in &mut defines {
                        if name == DISCARD_DARK {
                            *value = false.to_string();
                        }
                    }
                }
                if aov {
                    defines.push(("LUEUR_AOV".into(), "1".into()));
                }
                if flat {
                    defines.push(("LUEUR_FLAT_INPUTS".into(), "1".into()));
                }
                let fragment = match pass {
                    MeshPass::Depth => "depth.frag",
                    MeshPass::Single | MeshPass::Shade => "main.frag",
                };
                ProgramSpec {
                    name: "main",
                    stages: vec![
                        stage(glow::VERTEX_SHADER, "main.vert"),
                        stage(glow::FRAGMENT_SHADER, fragment),
                    ],
                    defines,
                    feedback: varyings(feedback, GOURAUD_FEEDBACK),
                    bindings: BINDINGS,
                }
            }
            ProgramKey::Terrain {
                lights,
                switches,
                feedback,
                grid,
                wireframe: _,
                lit,
                srgb,
            } => {
                let mut defines = common(lights, switches, srgb);
                defines.push(("LUEUR_TERRAIN_LIT".into(), lit.to_string()));
                defines.push((
                    "LUEUR_LOD_DISTANCE".into(),
                    lueur_core::terrain_layout::lod_distance_glsl(),
                ));
                let stages = if grid {
                    vec![
                        stage(glow::VERTEX_SHADER, "terrain_grid.vert"),
                        stage(glow::FRAGMENT_SHADER, "terrain.frag"),
                    ]
                } else {
                    vec![
                        stage(glow::VERTEX_SHADER, "terrain.vert"),
                        stage(glow::TESS_CONTROL_SHADER, "terrain.tesc"),
                        stage(glow::TESS_EVALUATION_SHADER, "terrain.tese"),
                        stage(glow::FRAGMENT_SHADER, "terrain.frag"),
                    ]
                };
                ProgramSpec {
                    name: "terrain",
                    stages,
                    defines,
                    feedback: varyings(feedback, TERRAIN_FEEDBACK),
                    bindings: BINDINGS,
                }
            }
            ProgramKey::Floor {
                lights,
                switches,
                srgb,
            } => ProgramSpec {
                name: "floor",
                stages: vec![
                    stage(glow::VERTEX_SHADER, "main.vert"),
                    stage(glow::FRAGMENT_SHADER, "floor.frag"),
                ],
                defines: common(lights, switches, srgb),
                feedback: Vec::new(),
                bindings: BINDINGS,
            },
            ProgramKey::Unlit => ProgramSpec {
                name: "unlit",
                stages: vec![
                    stage(glow::VERTEX_SHADER, "unlit.vert"),
                    stage(glow::FRAGMENT_SHADER, "unlit.frag"),
                ],
                defines: Vec::new(),
                feedback: Vec::new(),
                bindings: Bindings::NONE,
            },
        }
    }
}

/// A linked program and the sizes of its uniform blocks.
#[derive(Debug)]
pub(crate) struct Linked {
    /// The program.
    pub program: Program,
    /// Its blocks' sizes, as the driver reported them at link time.
    pub blocks: BlockSizes,
}

fn link(
    gl: &Arc<glow::Context>,
    lib: &ShaderLibrary,
    key: &ProgramKey,
) -> Result<Linked, ShaderError> {
    let program = build_program(gl, lib, &key.spec())?;
    let blocks = query_block_sizes(gl, program.raw);
    Ok(Linked { program, blocks })
}

/// Asks the driver for the blocks of a linked program.
fn query_block_sizes(gl: &glow::Context, program: glow::Program) -> BlockSizes {
    let size = |name: &str| -> usize {
        // SAFETY: introspection of a linked program of this context.
        unsafe {
            gl.get_uniform_block_index(program, name)
                .map(|i| {
                    gl.get_active_uniform_block_parameter_i32(
                        program,
                        i,
                        glow::UNIFORM_BLOCK_DATA_SIZE,
                    )
                    .max(0) as usize
                })
                .unwrap_or(0)
        }
    };
    BlockSizes {
        light_source: size("LightSourceParameters"),
        material: size("MaterialParameters"),
        light_model: size("LightModelParameters"),
        vars: size("varsUnif"),
    }
}

/// The programs built so far, by key. Dropping a program deletes it.
#[derive(Debug, Default)]
pub(crate) struct ProgramCache {
    programs: HashMap<ProgramKey, Linked>,
}

impl ProgramCache {
    /// The program of `key`, built now if it was not yet.
    pub(crate) fn ensure(
        &mut self,
        gl: &Arc<glow::Context>,
        lib: &ShaderLibrary,
        key: ProgramKey,
    ) -> Result<&Linked, ShaderError> {
        match self.programs.entry(key) {
            Entry::Occupied(e) => Ok(e.into_mut()),
            Entry::Vacant(e) => Ok(e.insert(link(gl, lib, &key)?)),
        }
    }

    /// The program of `key`, if built.
    pub(crate) fn get(&self, key: &ProgramKey) -> Option<&Linked> {
        self.programs.get(key)
    }

    /// Rebuilds every program from `lib`; on the first error the old
    /// programs all stay.
    fn rebuild(&mut self, gl: &Arc<glow::Context>, lib: &ShaderLibrary) -> Result<(), ShaderError> {
        let fresh = self
            .programs
            .keys()
            .map(|key| link(gl, lib, key).map(|linked| (*key, linked)))
            .collect::<Result<HashMap<_, _>, _>>()?;
        self.programs = fresh;
        Ok(())
    }
}

impl Renderer {
    pub(crate) fn ensure_program(&mut self, key: ProgramKey) -> Result<&Linked, ShaderError> {
        self.programs.ensure(&self.gl, &self.shaders, key)
    }

    /// The uniform block sizes of the main program, from the driver.
    pub fn block_sizes(&mut self, lights: usize) -> Result<BlockSizes, ShaderError> {
        Ok(self
            .ensure_program(ProgramKey::uniform_main(lights, false))?
            .blocks)
    }

    /// Offsets of named uniforms of the main program for `lights`
    /// lights, from the driver's `UNIFORM_OFFSET` (None when inactive).
    pub fn uniform_offsets(
        &mut self,
        lights: usize,
        names: &[&str],
    ) -> Result<Vec<Option<i32>>, ShaderError> {
        let gl = Arc::clone(&self.gl);
        let raw = self
            .ensure_program(ProgramKey::uniform_main(lights, false))?
            .program
            .raw;
        // SAFETY: introspection of a linked program of this context.
        unsafe {
            let indices = gl.get_uniform_indices(raw, names);
            Ok(indices
                .into_iter()
                .map(|i| {
                    i.map(|i| gl.get_active_uniforms_parameter(raw, &[i], glow::UNIFORM_OFFSET)[0])
                })
                .collect())
        }
    }

    /// Re-reads the shader files (the course's, when they are in use)
    /// and rebuilds every program in use. On any error the previous
    /// programs stay and the error is returned (and kept in
    /// [`Self::last_error`]).
    pub fn reload_shaders(&mut self) -> Result<(), ShaderError> {
        if self.course.is_some() {
            return self.rebuild_course(true);
        }
        let mut lib = self.shaders.clone();
        let result = lib.reload().and_then(|()| {
            self.shaders = lib;
            self.rebuild_programs()
        });
        if let Err(e) = &result {
            self.last_error = Some(e.to_string());
        }
        result
    }

    /// Rebuilds every cached program from the current sources; all or
    /// nothing.
    pub fn rebuild_programs(&mut self) -> Result<(), ShaderError> {
        if self.course.is_some() {
            return self.rebuild_course(false);
        }
        let result = self.programs.rebuild(&self.gl, &self.shaders);
        self.last_error = result.as_ref().err().map(ToString::to_string);
        result
    }

    /// Builds every program `frame` needs (into an 8-bit target, with AOVs
    /// or not); the first error is returned, the programs that built are kept.
    pub fn prepare(&mut self, frame: &FrameData, aov: bool) -> Result<(), ShaderError> {
        if self.course.is_some() {
            return self.prepare_course(frame);
        }
        let flat = self.uses_flat_inputs(frame);
        self.prepare_for(frame, Output::of(frame, aov, true, flat))
    }

    /// [`Self::prepare`] for the output `out`.
    pub(crate) fn prepare_for(
        &mut self,
        frame: &FrameData,
        out: Output,
    ) -> Result<(), ShaderError> {
        // A handful of distinct programs, however many draws.
        let mut keys: Vec<ProgramKey> = Vec::new();
        let mut add = |k: ProgramKey| {
            if !keys.contains(&k) {
                keys.push(k);
            }
        };
        for d in &frame.draws {
            let switches = &frame.vars[d.slot as usize].switches;
            for &pass in MeshPass::of(frame, switches) {
                add(ProgramKey::mesh(frame, switches, out, pass));
            }
        }
        let tessellation = self.limits.tessellation;
        if let Some(t) = &frame.terrain {
            add(ProgramKey::terrain(
                frame,
                &frame.vars[t.slot as usize].switches,
                false,
                out.srgb,
                tessellation,
            ));
        }
        add(ProgramKey::for_block_sizes(frame, out, tessellation));
        let mut first_error = None;
        for key in keys {
            if let Err(e) = self.ensure_program(key) {
                first_error.get_or_insert(e);
            }
        }
        first_error.map_or(Ok(()), Err)
    }

    /// The switches compiled into each lit-mesh program built so far:
    /// `None` for the spec's uniform-driven program.
    pub fn mesh_program_features(&self) -> Vec<Option<Switches>> {
        self.programs
            .programs
            .keys()
            .filter_map(|k| match k {
                ProgramKey::Main {
                    switches,
                    feedback: false,
                    pass: MeshPass::Single | MeshPass::Shade,
                    ..
                } => Some(*switches),
                _ => None,
            })
            .collect()
    }

    /// Whether the terrain program has been built (a scene without a
    /// terrain never builds it).
    pub fn has_terrain_program(&self) -> bool {
        self.programs
            .programs
            .keys()
            .any(|k| matches!(k, ProgramKey::Terrain { .. }))
    }
}
