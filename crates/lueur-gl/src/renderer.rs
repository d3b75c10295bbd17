//! The renderer: owns every GL object the frame needs and turns a
//! [`FrameData`] into pixels. Per frame it writes each uniform buffer
//! once (`LightSource`, `LightModel`, and one buffer holding every draw's
//! `FrontMaterial` and `varsUnif`, bound by range), then draws.
//!
//! Programs are built lazily per variant and kept in a cache; a reload
//! builds a complete new cache and swaps it in only if every program
//! built, so a shader error never leaves the viewer without a program.

use std::collections::HashMap;
use std::sync::Arc;

use glam::{Mat4, Vec3};
use glow::HasContext;
use lueur_core::extract::{FrameData, LineVertex};
use lueur_core::gpu::{GpuLightModel, GpuMaterial, GpuVarsUnif};
use lueur_core::{Mesh, TextureId};
use lueur_mesh::{MeshData, TextureData};

use crate::context::DriverInfo;
use crate::mesh::{GpuMesh, location};
use crate::shader::{Program, ProgramSpec, ShaderError, ShaderLibrary, Stage, build_program};
use crate::target::Offscreen;
use crate::texture::{GpuTexture, TextureFilter};

/// What the driver allows.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limits {
    /// `GL_MAX_TESS_GEN_LEVEL`.
    pub max_tess_gen_level: u32,
    /// `GL_MAX_SAMPLES`.
    pub max_samples: u32,
    /// `GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT`.
    pub ubo_offset_alignment: u32,
    /// The driver's strings.
    pub driver: DriverInfo,
}

impl Limits {
    /// Reads the limits from the current context.
    pub fn query(gl: &glow::Context) -> Self {
        // SAFETY: GetIntegerv with valid enums on a current context.
        unsafe {
            Self {
                max_tess_gen_level: gl.get_parameter_i32(glow::MAX_TESS_GEN_LEVEL).max(1) as u32,
                max_samples: gl.get_parameter_i32(glow::MAX_SAMPLES).max(0) as u32,
                ubo_offset_alignment: gl
                    .get_parameter_i32(glow::UNIFORM_BUFFER_OFFSET_ALIGNMENT)
                    .max(1) as u32,
                driver: DriverInfo::query(gl),
            }
        }
    }
}

/// The shader switches fixed at compile time in a specialised program
/// (the values of `varsUnif` it was built for).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Features {
    /// `typeIllumination`.
    pub illumination: i32,
    /// `utiliseBlinn`.
    pub blinn: bool,
    /// `utiliseSpot`.
    pub spot: bool,
    /// `utiliseDirect`.
    pub direct: bool,
    /// `afficheNormales`.
    pub normals: bool,
    /// A colour texture is used.
    pub color_texture: bool,
    /// A normal texture is used.
    pub normal_texture: bool,
    /// `utiliseTangentes`.
    pub tangents: bool,
    /// A night texture is used.
    pub night_texture: bool,
    /// `jeterFonces`.
    pub discard_dark: bool,
}

impl Features {
    /// The features a draw's `varsUnif` switches on.
    pub fn of(vars: &GpuVarsUnif) -> Self {
        Self {
            illumination: vars.type_illumination,
            blinn: vars.utilise_blinn != 0,
            spot: vars.utilise_spot != 0,
            direct: vars.utilise_direct != 0,
            normals: vars.affiche_normales != 0,
            color_texture: vars.i_tex_coul != 0,
            normal_texture: vars.i_tex_norm != 0,
            tangents: vars.utilise_tangentes != 0,
            night_texture: vars.i_tex_nuit != 0,
            discard_dark: vars.jeter_fonces != 0,
        }
    }

    fn defines(&self) -> Vec<(String, String)> {
        let b = |v: bool| if v { "true" } else { "false" }.to_string();
        vec![
            ("SPEC_ILLUMINATION".into(), self.illumination.to_string()),
            ("SPEC_BLINN".into(), b(self.blinn)),
            ("SPEC_SPOT".into(), b(self.spot)),
            ("SPEC_DIRECT".into(), b(self.direct)),
            ("SPEC_NORMALES".into(), b(self.normals)),
            (
                "SPEC_TEXCOUL".into(),
                (self.color_texture as i32).to_string(),
            ),
            (
                "SPEC_TEXNORM".into(),
                (self.normal_texture as i32).to_string(),
            ),
            ("SPEC_TANGENTES".into(), b(self.tangents)),
            (
                "SPEC_TEXNUIT".into(),
                (self.night_texture as i32).to_string(),
            ),
            ("SPEC_JETER".into(), b(self.discard_dark)),
        ]
    }
}

/// How the lit programs read the switches.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ShaderMode {
    /// One program branching on the `varsUnif` uniforms (the spec's way).
    #[default]
    Uniform,
    /// One program per combination of switches, with the others compiled out.
    Specialized,
}

impl ShaderMode {
    /// The mode a renderer starts in: specialised on a software rasteriser,
    /// which runs both sides of every branch on a uniform (the bench
    /// measures the same picture at a third to a sixth of the frame time
    /// on llvmpipe), the spec's uniform branching on a GPU.
    pub fn for_driver(driver: &DriverInfo) -> Self {
        if driver.is_software() {
            Self::Specialized
        } else {
            Self::Uniform
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum ProgramKey {
    Main {
        lights: usize,
        aov: bool,
        features: Option<Features>,
        feedback: bool,
        pass: MeshPass,
    },
    Terrain {
        lights: usize,
        features: Option<Features>,
        feedback: bool,
        // Mesa 22's llvmpipe keeps a tessellation program's polygon mode
        // from its first draws: after filled frames, a wireframe draw with
        // the same program emits garbage lines. A program per mode avoids it.
        wireframe: bool,
        // Lit or coloured by height (F3) is compiled in, in both modes: it
        // is lueur's switch, not the spec's, and a software rasteriser runs
        // both sides of a branch on a uniform, so the unused lighting would
        // cost every fragment of the height-coloured terrain.
        lit: bool,
    },
    Unlit,
}

/// How a lit mesh is drawn.
///
/// A fragment shader that may `discard` (the TP's dark texels) makes the
/// driver shade every fragment before testing its depth, hidden ones
/// included. Such meshes are drawn in two passes instead: a depth pass
/// that only samples the colour texture and discards, then the full
/// shading, without `discard`, of the fragments whose depth equals the
/// stored one — each visible pixel is shaded once, and the picture is the
/// same (`gl_Position` is `invariant`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum MeshPass {
    /// One pass, `discard` where the shader says.
    Single,
    /// Depth only: the colour texture's dark texels discarded.
    Depth,
    /// Full shading of the depth pass's fragments, no `discard`.
    Shade,
}

/// Varyings captured from the main vertex shader (Gouraud colours).
pub const GOURAUD_FEEDBACK: &[&str] = &["Attribs.couleur"];

/// Varyings captured from the terrain evaluation shader.
pub const TERRAIN_FEEDBACK: &[&str] = &["Attribs.pos", "Attribs.texCoord", "Attribs.hauteur"];

impl ProgramKey {
    fn spec(&self) -> ProgramSpec {
        let stage = |kind, file| Stage { kind, file };
        let mut defines = Vec::new();
        let add_common =
            |lights: usize, features: &Option<Features>, defines: &mut Vec<(String, String)>| {
                defines.push(("NB_LUMIERES".to_string(), lights.max(1).to_string()));
                if let Some(f) = features {
                    defines.extend(f.defines());
                }
            };
        match self {
            ProgramKey::Main {
                lights,
                aov,
                features,
                feedback,
                pass,
            } => {
                add_common(*lights, features, &mut defines);
                if *aov {
                    defines.push(("LUEUR_AOV".into(), "1".into()));
                }
                match pass {
                    MeshPass::Single => {}
                    MeshPass::Depth => defines.push(("LUEUR_PASSE_PROFONDEUR".into(), "1".into())),
                    MeshPass::Shade => defines.push(("LUEUR_APRES_PROFONDEUR".into(), "1".into())),
                }
                ProgramSpec {
                    name: "main",
                    stages: vec![
                        stage(glow::VERTEX_SHADER, "main.vert"),
                        stage(glow::FRAGMENT_SHADER, "main.frag"),
                    ],
                    defines,
                    feedback: if *feedback {
                        GOURAUD_FEEDBACK.iter().map(|s| s.to_string()).collect()
                    } else {
                        Vec::new()
                    },
                }
            }
            ProgramKey::Terrain {
                lights,
                features,
                feedback,
                wireframe: _,
                lit,
            } => {
                add_common(*lights, features, &mut defines);
                defines.push(("ECLAIRE_TERRAIN".into(), lit.to_string()));
                ProgramSpec {
                    name: "terrain",
                    stages: vec![
                        stage(glow::VERTEX_SHADER, "terrain.vert"),
                        stage(glow::TESS_CONTROL_SHADER, "terrain.tesc"),
                        stage(glow::TESS_EVALUATION_SHADER, "terrain.tese"),
                        stage(glow::FRAGMENT_SHADER, "terrain.frag"),
                    ],
                    defines,
                    feedback: if *feedback {
                        TERRAIN_FEEDBACK.iter().map(|s| s.to_string()).collect()
                    } else {
                        Vec::new()
                    },
                }
            }
            ProgramKey::Unlit => ProgramSpec {
                name: "unlit",
                stages: vec![
                    stage(glow::VERTEX_SHADER, "unlit.vert"),
                    stage(glow::FRAGMENT_SHADER, "unlit.frag"),
                ],
                defines,
                feedback: Vec::new(),
            },
        }
    }
}

/// Where to draw.
#[derive(Clone, Copy, Debug)]
pub enum Target<'a> {
    /// The window's framebuffer, of this size.
    Default {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// An offscreen framebuffer.
    Offscreen(&'a Offscreen),
}

impl Target<'_> {
    fn size(&self) -> (u32, u32) {
        match self {
            Target::Default { width, height } => (*width, *height),
            Target::Offscreen(o) => (o.spec.width, o.spec.height),
        }
    }
}

/// Sizes of the uniform blocks, as the driver reports them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BlockSizes {
    /// `LightSourceParameters`.
    pub light_source: usize,
    /// `MaterialParameters`.
    pub material: usize,
    /// `LightModelParameters`.
    pub light_model: usize,
    /// `varsUnif`.
    pub vars: usize,
}

/// One vertex produced by the terrain's evaluation shader.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TerrainVertex {
    /// Camera-space position.
    pub pos_camera: Vec3,
    /// Texture coordinates.
    pub st: [f32; 2],
    /// The heightmap's value.
    pub height: f32,
}

/// What the last frame cost on the CPU side and wrote.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RenderStats {
    /// Seconds spent building and writing the uniform buffers.
    pub upload_secs: f64,
    /// Bytes written to uniform buffers.
    pub uniform_bytes: usize,
    /// Uniform-buffer writes (one per buffer per frame).
    pub uniform_writes: u32,
    /// Draw calls issued.
    pub draw_calls: u32,
    /// Texture binds made for the meshes.
    pub texture_binds: u32,
}

/// Draws frames.
pub struct Renderer {
    gl: Arc<glow::Context>,
    shaders: ShaderLibrary,
    programs: HashMap<ProgramKey, Program>,
    last_error: Option<String>,
    meshes: Vec<GpuMesh>,
    textures: Vec<GpuTexture>,
    heightmaps: Vec<usize>,
    white: GpuTexture,
    flat_normal: GpuTexture,
    light_buffer: glow::Buffer,
    model_buffer: glow::Buffer,
    draw_buffer: glow::Buffer,
    lines_vao: glow::VertexArray,
    lines_vbo: glow::Buffer,
    marker: GpuMesh,
    patch_vao: glow::VertexArray,
    patch_vbo: glow::Buffer,
    patch_grid: u32,
    limits: Limits,
    scratch: Vec<u8>,
    /// How lit programs read the switches ([`ShaderMode::for_driver`] at
    /// creation).
    pub mode: ShaderMode,
    /// Texture filtering.
    filter: TextureFilter,
    stats: RenderStats,
    last_mesh_program: Option<u32>,
    timer: Option<glow::Query>,
    timer_pending: bool,
}

fn round_up(n: usize, align: usize) -> usize {
    n.div_ceil(align.max(1)) * align.max(1)
}

fn gl_err(e: String) -> ShaderError {
    ShaderError::Gl(e)
}

impl Renderer {
    /// Creates the renderer and builds the default programs. Fails when
    /// the shaders do not compile: there is nothing to fall back on yet.
    pub fn new(gl: Arc<glow::Context>, shaders: ShaderLibrary) -> Result<Self, ShaderError> {
        let limits = Limits::query(&gl);
        let mode = ShaderMode::for_driver(&limits.driver);
        let white = GpuTexture::upload(
            &gl,
            &solid_texture([255, 255, 255, 255]),
            TextureFilter::Linear,
        )
        .map_err(gl_err)?;
        let flat_normal = GpuTexture::upload(
            &gl,
            &solid_texture([128, 128, 255, 255]),
            TextureFilter::Linear,
        )
        .map_err(gl_err)?;
        let marker =
            GpuMesh::upload(&gl, &lueur_mesh::shapes::sphere(1.0, 12, 8)).map_err(gl_err)?;
        // SAFETY: buffer and vertex array creation on the current context;
        // the line VAO's attributes point inside `LineVertex`.
        let (light_buffer, model_buffer, draw_buffer, lines_vao, lines_vbo, patch_vao, patch_vbo) = unsafe {
            let light_buffer = gl.create_buffer().map_err(gl_err)?;
            let model_buffer = gl.create_buffer().map_err(gl_err)?;
            let draw_buffer = gl.create_buffer().map_err(gl_err)?;
            let lines_vao = gl.create_vertex_array().map_err(gl_err)?;
            let lines_vbo = gl.create_buffer().map_err(gl_err)?;
            gl.bind_vertex_array(Some(lines_vao));
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(lines_vbo));
            let stride = std::mem::size_of::<LineVertex>() as i32;
            gl.enable_vertex_attrib_array(location::POSITION);
            gl.vertex_attrib_pointer_f32(location::POSITION, 3, glow::FLOAT, false, stride, 0);
            gl.enable_vertex_attrib_array(location::COLOR);
            gl.vertex_attrib_pointer_f32(location::COLOR, 4, glow::FLOAT, false, stride, 12);
            let patch_vao = gl.create_vertex_array().map_err(gl_err)?;
            let patch_vbo = gl.create_buffer().map_err(gl_err)?;
            gl.bind_vertex_array(Some(patch_vao));
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(patch_vbo));
            gl.enable_vertex_attrib_array(location::POSITION);
            gl.vertex_attrib_pointer_f32(location::POSITION, 3, glow::FLOAT, false, 20, 0);
            gl.enable_vertex_attrib_array(location::TEXCOORD);
            gl.vertex_attrib_pointer_f32(location::TEXCOORD, 2, glow::FLOAT, false, 20, 12);
            gl.bind_vertex_array(None);
            (
                light_buffer,
                model_buffer,
                draw_buffer,
                lines_vao,
                lines_vbo,
                patch_vao,
                patch_vbo,
            )
        };
        let mut r = Self {
            gl,
            shaders,
            programs: HashMap::new(),
            last_error: None,
            meshes: Vec::new(),
            textures: Vec::new(),
            heightmaps: Vec::new(),
            white,
            flat_normal,
            light_buffer,
            model_buffer,
            draw_buffer,
            lines_vao,
            lines_vbo,
            marker,
            patch_vao,
            patch_vbo,
            patch_grid: 0,
            limits,
            scratch: Vec::new(),
            mode,
            filter: TextureFilter::default(),
            stats: RenderStats::default(),
            last_mesh_program: None,
            timer: None,
            timer_pending: false,
        };
        r.ensure_program(ProgramKey::Unlit)?;
        Ok(r)
    }

    /// The GL context.
    pub fn gl(&self) -> &Arc<glow::Context> {
        &self.gl
    }

    /// What the driver allows.
    pub fn limits(&self) -> &Limits {
        &self.limits
    }

    /// The shader sources.
    pub fn shaders(&self) -> &ShaderLibrary {
        &self.shaders
    }

    /// The shader sources, for editing before a [`Self::rebuild_programs`].
    pub fn shaders_mut(&mut self) -> &mut ShaderLibrary {
        &mut self.shaders
    }

    /// The error of the last failed reload, cleared by a good one.
    pub fn last_error(&self) -> Option<&str> {
        self.last_error.as_deref()
    }

    /// Uploads a mesh and returns its handle.
    pub fn add_mesh(&mut self, data: &MeshData) -> Result<Mesh, String> {
        let m = GpuMesh::upload(&self.gl, data)?;
        self.meshes.push(m);
        Ok(Mesh(self.meshes.len() as u32 - 1))
    }

    /// Vertex and index counts of an uploaded mesh.
    pub fn mesh_counts(&self, mesh: Mesh) -> Option<(u32, u32)> {
        self.meshes
            .get(mesh.0 as usize)
            .map(|m| (m.vertex_count, m.index_count))
    }

    /// Uploads a texture and returns its handle.
    pub fn add_texture(&mut self, data: &TextureData) -> Result<TextureId, String> {
        let t = GpuTexture::upload(&self.gl, data, self.filter)?;
        self.textures.push(t);
        Ok(TextureId(self.textures.len() as u32 - 1))
    }

    /// Uploads a heightmap (its red channel, as floats; see
    /// [`GpuTexture::upload_height`]). Texture filtering settings leave it alone.
    pub fn add_heightmap(&mut self, data: &TextureData) -> Result<TextureId, String> {
        let t = GpuTexture::upload_height(&self.gl, data)?;
        self.textures.push(t);
        self.heightmaps.push(self.textures.len() - 1);
        Ok(TextureId(self.textures.len() as u32 - 1))
    }

    /// Changes the filtering of every texture.
    pub fn set_texture_filter(&mut self, filter: TextureFilter) {
        self.filter = filter;
        for (i, t) in self.textures.iter().enumerate() {
            if !self.heightmaps.contains(&i) {
                t.set_filter(&self.gl, filter);
            }
        }
    }

    /// The current texture filtering.
    pub fn texture_filter(&self) -> TextureFilter {
        self.filter
    }

    fn ensure_program(&mut self, key: ProgramKey) -> Result<(), ShaderError> {
        if !self.programs.contains_key(&key) {
            let p = build_program(&self.gl, &self.shaders, &key.spec())?;
            self.programs.insert(key, p);
        }
        Ok(())
    }

    /// Re-reads the shader files and rebuilds every program in use. On
    /// any error the previous programs stay and the error is returned
    /// (and kept in [`Self::last_error`]).
    pub fn reload_shaders(&mut self) -> Result<(), ShaderError> {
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
        let mut fresh = HashMap::new();
        for key in self.programs.keys() {
            match build_program(&self.gl, &self.shaders, &key.spec()) {
                Ok(p) => {
                    fresh.insert(*key, p);
                }
                Err(e) => {
                    for (_, p) in fresh {
                        p.delete(&self.gl);
                    }
                    self.last_error = Some(e.to_string());
                    return Err(e);
                }
            }
        }
        for (_, p) in std::mem::replace(&mut self.programs, fresh) {
            p.delete(&self.gl);
        }
        self.last_error = None;
        Ok(())
    }

    /// The switches compiled into each lit-mesh program built so far:
    /// `None` for the spec's uniform-driven program.
    pub fn mesh_program_features(&self) -> Vec<Option<Features>> {
        self.programs
            .keys()
            .filter_map(|k| match k {
                ProgramKey::Main {
                    features,
                    feedback: false,
                    pass: MeshPass::Single | MeshPass::Shade,
                    ..
                } => Some(*features),
                _ => None,
            })
            .collect()
    }

    /// Whether the terrain program has been built (a scene without a
    /// terrain never builds it).
    pub fn has_terrain_program(&self) -> bool {
        self.programs
            .keys()
            .any(|k| matches!(k, ProgramKey::Terrain { .. }))
    }

    /// What the last frame cost and wrote.
    pub fn stats(&self) -> RenderStats {
        self.stats
    }

    /// Times each frame on the GPU with a `GL_TIME_ELAPSED` query (only
    /// meaningful on a real GPU; llvmpipe's answers mean nothing).
    pub fn enable_gpu_timer(&mut self) -> Result<(), String> {
        if self.timer.is_none() {
            // SAFETY: query creation on the current context.
            self.timer = Some(unsafe { self.gl.create_query()? });
        }
        Ok(())
    }

    /// The GPU time of the last frame drawn since the previous call, in
    /// milliseconds; waits for the result.
    pub fn gpu_time_ms(&mut self) -> Option<f64> {
        let q = self.timer?;
        if !std::mem::take(&mut self.timer_pending) {
            return None;
        }
        // SAFETY: the query has ended; reading its result waits for it.
        let ns = unsafe { self.gl.get_query_parameter_u64(q, glow::QUERY_RESULT) };
        Some(ns as f64 * 1e-6)
    }

    /// The GL name of the program that drew the last frame's first mesh
    /// (tests use it to see whether a reload replaced it).
    pub fn main_program_id(&self) -> Option<u32> {
        self.last_mesh_program
    }
    /// The uniform block sizes of the main program, from the driver.
    pub fn block_sizes(&mut self, lights: usize) -> Result<BlockSizes, ShaderError> {
        let key = ProgramKey::Main {
            lights,
            aov: false,
            features: None,
            feedback: false,
            pass: MeshPass::Single,
        };
        self.ensure_program(key)?;
        Ok(block_sizes(&self.gl, &self.programs[&key]))
    }

    /// Offsets of named uniforms of the main program for `lights`
    /// lights, from the driver's `UNIFORM_OFFSET` (None when inactive).
    pub fn uniform_offsets(
        &mut self,
        lights: usize,
        names: &[&str],
    ) -> Result<Vec<Option<i32>>, ShaderError> {
        let key = ProgramKey::Main {
            lights,
            aov: false,
            features: None,
            feedback: false,
            pass: MeshPass::Single,
        };
        self.ensure_program(key)?;
        let p = &self.programs[&key];
        // SAFETY: introspection of a linked program of this context.
        unsafe {
            let indices = self.gl.get_uniform_indices(p.raw, names);
            Ok(indices
                .into_iter()
                .map(|i| {
                    i.map(|i| {
                        self.gl
                            .get_active_uniforms_parameter(p.raw, &[i], glow::UNIFORM_OFFSET)[0]
                    })
                })
                .collect())
        }
    }

    fn main_key(&self, frame: &FrameData, vars: &GpuVarsUnif, aov: bool) -> ProgramKey {
        self.mesh_key(frame, vars, aov, MeshPass::Single)
    }

    fn mesh_key(
        &self,
        frame: &FrameData,
        vars: &GpuVarsUnif,
        aov: bool,
        pass: MeshPass,
    ) -> ProgramKey {
        ProgramKey::Main {
            lights: frame.light_count.max(1),
            aov,
            features: (self.mode == ShaderMode::Specialized).then(|| Features::of(vars)),
            feedback: false,
            pass,
        }
    }

    /// The passes a draw takes: two when its shader may discard.
    fn mesh_passes(vars: &GpuVarsUnif) -> &'static [MeshPass] {
        if vars.i_tex_coul != 0 && vars.jeter_fonces != 0 {
            &[MeshPass::Depth, MeshPass::Shade]
        } else {
            &[MeshPass::Single]
        }
    }

    fn terrain_key(&self, frame: &FrameData, vars: &GpuVarsUnif, feedback: bool) -> ProgramKey {
        ProgramKey::Terrain {
            lights: frame.light_count.max(1),
            features: (self.mode == ShaderMode::Specialized).then(|| Features::of(vars)),
            feedback,
            wireframe: frame.wireframe,
            lit: frame.terrain.is_some_and(|t| t.lit),
        }
    }

    /// Writes the frame's uniform buffers: one write per buffer.
    fn upload_blocks(&mut self, frame: &FrameData, sizes: BlockSizes) -> (usize, usize, usize) {
        let start = std::time::Instant::now();
        let mut bytes = 0;
        let gl = &self.gl;
        let align = self.limits.ubo_offset_alignment as usize;
        let mat_stride = round_up(
            sizes.material.max(std::mem::size_of::<GpuMaterial>()),
            align,
        );
        let vars_stride = round_up(sizes.vars.max(std::mem::size_of::<GpuVarsUnif>()), align);
        let slots = frame.materials.len().min(frame.vars.len());
        let vars_base = round_up(slots * mat_stride, align);

        self.scratch.clear();
        frame
            .light_source
            .write_to(frame.light_count, &mut self.scratch);
        if self.scratch.len() < sizes.light_source {
            self.scratch.resize(sizes.light_source, 0);
        }
        bytes += self.scratch.len();
        // SAFETY: each upload copies from a slice of the size passed.
        unsafe {
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(self.light_buffer));
            gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, &self.scratch, glow::STREAM_DRAW);
        }

        self.scratch.clear();
        self.scratch
            .extend_from_slice(bytemuck::bytes_of(&frame.light_model));
        let lm = sizes.light_model.max(std::mem::size_of::<GpuLightModel>());
        self.scratch.resize(lm, 0);
        bytes += self.scratch.len();
        // SAFETY: as above.
        unsafe {
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(self.model_buffer));
            gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, &self.scratch, glow::STREAM_DRAW);
        }

        self.scratch.clear();
        self.scratch
            .resize(vars_base + slots.max(1) * vars_stride, 0);
        for (i, m) in frame.materials.iter().take(slots).enumerate() {
            let at = i * mat_stride;
            self.scratch[at..at + std::mem::size_of::<GpuMaterial>()]
                .copy_from_slice(bytemuck::bytes_of(m));
        }
        for (i, v) in frame.vars.iter().take(slots).enumerate() {
            let at = vars_base + i * vars_stride;
            self.scratch[at..at + std::mem::size_of::<GpuVarsUnif>()]
                .copy_from_slice(bytemuck::bytes_of(v));
        }
        bytes += self.scratch.len();
        // SAFETY: as above; the bindings below address ranges inside this buffer.
        unsafe {
            gl.bind_buffer(glow::UNIFORM_BUFFER, Some(self.draw_buffer));
            gl.buffer_data_u8_slice(glow::UNIFORM_BUFFER, &self.scratch, glow::STREAM_DRAW);
            gl.bind_buffer_base(glow::UNIFORM_BUFFER, 0, Some(self.light_buffer));
            gl.bind_buffer_base(glow::UNIFORM_BUFFER, 2, Some(self.model_buffer));
        }
        self.stats.upload_secs = start.elapsed().as_secs_f64();
        self.stats.uniform_bytes = bytes;
        self.stats.uniform_writes = 3;
        (mat_stride, vars_base, vars_stride)
    }

    fn bind_slot(&self, slot: u32, sizes: BlockSizes, layout: (usize, usize, usize)) {
        let (mat_stride, vars_base, vars_stride) = layout;
        let m = sizes.material.max(std::mem::size_of::<GpuMaterial>());
        let v = sizes.vars.max(std::mem::size_of::<GpuVarsUnif>());
        // SAFETY: the ranges lie inside the buffer written by upload_blocks.
        unsafe {
            self.gl.bind_buffer_range(
                glow::UNIFORM_BUFFER,
                1,
                Some(self.draw_buffer),
                (slot as usize * mat_stride) as i32,
                m as i32,
            );
            self.gl.bind_buffer_range(
                glow::UNIFORM_BUFFER,
                3,
                Some(self.draw_buffer),
                (vars_base + slot as usize * vars_stride) as i32,
                v as i32,
            );
        }
    }

    fn texture_or(&self, id: Option<TextureId>, fallback: &GpuTexture) -> glow::Texture {
        id.and_then(|t| self.textures.get(t.0 as usize))
            .unwrap_or(fallback)
            .raw
    }

    /// The program whose block sizes the frame's uploads follow: the
    /// first mesh's (every lit program declares the same blocks), or the
    /// terrain's, or the uniform-driven one for an empty frame.
    fn sizes_key(&self, frame: &FrameData, aov: bool) -> ProgramKey {
        match (frame.draws.first(), &frame.terrain) {
            (Some(d), _) => self.main_key(frame, &frame.vars[d.slot as usize], aov),
            (None, Some(t)) => self.terrain_key(frame, &frame.vars[t.slot as usize], false),
            (None, None) => self.main_key(frame, &GpuVarsUnif::default(), aov),
        }
    }

    /// Builds every program `frame` needs (into a target with AOVs or
    /// not); the first error is returned, the programs that built are kept.
    pub fn prepare(&mut self, frame: &FrameData, aov: bool) -> Result<(), ShaderError> {
        // A handful of distinct programs, however many draws.
        let mut keys: Vec<ProgramKey> = Vec::new();
        let mut add = |k: ProgramKey| {
            if !keys.contains(&k) {
                keys.push(k);
            }
        };
        for d in &frame.draws {
            let vars = &frame.vars[d.slot as usize];
            for &pass in Self::mesh_passes(vars) {
                add(self.mesh_key(frame, vars, aov, pass));
            }
        }
        if let Some(t) = &frame.terrain {
            add(self.terrain_key(frame, &frame.vars[t.slot as usize], false));
        }
        add(self.sizes_key(frame, aov));
        let mut first_error = None;
        for key in keys {
            if let Err(e) = self.ensure_program(key) {
                first_error.get_or_insert(e);
            }
        }
        first_error.map_or(Ok(()), Err)
    }

    /// Draws a frame. A zero-sized target draws nothing.
    pub fn render(&mut self, frame: &FrameData, target: Target<'_>) {
        let (tw, th) = target.size();
        let w = frame.viewport.x.min(tw.saturating_sub(frame.origin.x));
        let h = frame.viewport.y.min(th.saturating_sub(frame.origin.y));
        if w == 0 || h == 0 {
            return;
        }
        let aov = matches!(target, Target::Offscreen(o) if o.spec.aov);
        // Build what this frame needs before touching the pipeline state.
        if let Err(e) = self.prepare(frame, aov) {
            log::error!("{e}");
            self.last_error = Some(e.to_string());
        }
        let sizes = self
            .programs
            .get(&self.sizes_key(frame, aov))
            .map(|p| block_sizes(&self.gl, p))
            .unwrap_or_default();
        let gl = Arc::clone(&self.gl);
        // SAFETY: state setting and clears on the current context; the
        // framebuffer bound is the target's.
        unsafe {
            match target {
                Target::Default { .. } => gl.bind_framebuffer(glow::FRAMEBUFFER, None),
                Target::Offscreen(o) => {
                    gl.bind_framebuffer(glow::FRAMEBUFFER, Some(o.fbo));
                    gl.draw_buffers(&o.draw_buffers());
                }
            }
            gl.enable(glow::DEPTH_TEST);
            gl.depth_func(glow::LESS);
            gl.disable(glow::CULL_FACE);
            gl.disable(glow::BLEND);
            // A panel drawn over the last frame may have left this changed.
            gl.depth_mask(true);
            gl.color_mask(true, true, true, true);
            let (x, y) = (frame.origin.x as i32, frame.origin.y as i32);
            gl.viewport(x, y, w as i32, h as i32);
            // Clear only this frame's rectangle: a split view draws two.
            gl.enable(glow::SCISSOR_TEST);
            gl.scissor(x, y, w as i32, h as i32);
            let c = frame.clear_color;
            gl.clear_color(c[0], c[1], c[2], c[3]);
            gl.clear(glow::COLOR_BUFFER_BIT | glow::DEPTH_BUFFER_BIT);
            if aov {
                for i in 1..=crate::target::AOV_COUNT as u32 {
                    gl.clear_buffer_f32_slice(glow::COLOR, i, &[0.0; 4]);
                }
            }
            gl.disable(glow::SCISSOR_TEST);
        }
        let layout = self.upload_blocks(frame, sizes);
        // SAFETY: polygon mode is plain state.
        unsafe {
            gl.polygon_mode(
                glow::FRONT_AND_BACK,
                if frame.wireframe {
                    glow::LINE
                } else {
                    glow::FILL
                },
            );
        }
        let timing = self.timer.filter(|_| !self.timer_pending);
        if let Some(q) = timing {
            // SAFETY: the query object belongs to this context; one query is active at a time.
            unsafe { gl.begin_query(glow::TIME_ELAPSED, q) };
        }
        if let Some(t) = &frame.terrain {
            self.draw_terrain(frame, t, sizes, layout, None);
        }
        self.last_mesh_program = frame
            .draws
            .first()
            .and_then(|d| {
                self.programs
                    .get(&self.main_key(frame, &frame.vars[d.slot as usize], aov))
            })
            .map(|p| p.raw.0.get());
        let (draws, texture_binds) = self.draw_meshes(frame, sizes, layout, aov);
        self.stats.draw_calls = draws + u32::from(frame.terrain.is_some());
        self.stats.texture_binds = texture_binds;
        // SAFETY: plain state.
        unsafe {
            gl.polygon_mode(glow::FRONT_AND_BACK, glow::FILL);
            if let Target::Offscreen(o) = target {
                if o.spec.aov {
                    gl.draw_buffers(&[glow::COLOR_ATTACHMENT0]);
                }
            }
        }
        self.draw_overlay(frame);
        if timing.is_some() {
            // SAFETY: ends the query begun above.
            unsafe { gl.end_query(glow::TIME_ELAPSED) };
            self.timer_pending = true;
        }
        // SAFETY: restores the default bindings.
        unsafe {
            gl.bind_vertex_array(None);
            gl.use_program(None);
            if let Target::Offscreen(o) = target {
                gl.draw_buffers(&o.draw_buffers());
                gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            }
        }
    }

    fn set_camera(&self, p: &Program, frame: &FrameData) {
        let gl = &self.gl;
        // SAFETY: uniforms of the program in use.
        unsafe {
            gl.use_program(Some(p.raw));
            gl.uniform_matrix_4_f32_slice(p.matr_visu.as_ref(), false, &frame.view.to_cols_array());
            gl.uniform_matrix_4_f32_slice(
                p.matr_proj.as_ref(),
                false,
                &frame.projection.to_cols_array(),
            );
        }
    }

    fn draw_meshes(
        &self,
        frame: &FrameData,
        sizes: BlockSizes,
        layout: (usize, usize, usize),
        aov: bool,
    ) -> (u32, u32) {
        let mut draws = 0;
        let mut texture_binds = 0;
        let mut bound: [Option<glow::Texture>; 4] = [None; 4];
        let gl = &self.gl;
        let mut current: Option<ProgramKey> = None;
        for d in &frame.draws {
            let Some(mesh) = self.meshes.get(d.mesh.0 as usize) else {
                continue;
            };
            let vars = &frame.vars[d.slot as usize];
            // Only the units this draw samples, and only when they change:
            // a scene without textures binds none.
            let wanted = [
                (vars.i_tex_coul != 0).then(|| self.texture_or(d.color_texture, &self.white)),
                (vars.i_tex_norm != 0)
                    .then(|| self.texture_or(d.normal_texture, &self.flat_normal)),
                None,
                (vars.i_tex_nuit != 0).then(|| self.texture_or(d.night_texture, &self.white)),
            ];
            for (unit, texture) in wanted.into_iter().enumerate() {
                if texture.is_some() && texture != bound[unit] {
                    // SAFETY: binds a texture of this context to a unit below GL_MAX_TEXTURE_IMAGE_UNITS.
                    unsafe {
                        gl.active_texture(glow::TEXTURE0 + unit as u32);
                        gl.bind_texture(glow::TEXTURE_2D, texture);
                    }
                    bound[unit] = texture;
                    texture_binds += 1;
                }
            }
            for &pass in Self::mesh_passes(vars) {
                let key = self.mesh_key(frame, vars, aov, pass);
                let Some(p) = self.programs.get(&key) else {
                    continue;
                };
                if current != Some(key) {
                    self.set_camera(p, frame);
                    current = Some(key);
                }
                self.bind_slot(d.slot, sizes, layout);
                // SAFETY: uniforms of the program in use and plain state.
                unsafe {
                    gl.uniform_matrix_4_f32_slice(
                        p.matr_model.as_ref(),
                        false,
                        &d.model.to_cols_array(),
                    );
                    gl.uniform_matrix_3_f32_slice(
                        p.matr_normale.as_ref(),
                        false,
                        &d.normal_matrix.to_cols_array(),
                    );
                    match pass {
                        MeshPass::Single => {}
                        MeshPass::Depth => gl.color_mask(false, false, false, false),
                        MeshPass::Shade => {
                            gl.color_mask(true, true, true, true);
                            gl.depth_func(glow::EQUAL);
                            gl.depth_mask(false);
                        }
                    }
                }
                mesh.draw(gl);
                draws += 1;
                if pass == MeshPass::Shade {
                    // SAFETY: plain state, back to the single pass's.
                    unsafe {
                        gl.depth_func(glow::LESS);
                        gl.depth_mask(true);
                    }
                }
            }
        }
        (draws, texture_binds)
    }

    fn ensure_patches(&mut self, half_size: f32, patches: u32) {
        let patches = patches.clamp(1, 64);
        if self.patch_grid == patches {
            return;
        }
        let mut data: Vec<f32> = Vec::with_capacity((patches * patches * 4 * 5) as usize);
        let n = patches as f32;
        for j in 0..patches {
            for i in 0..patches {
                // Corners (s, t): (0,0) (1,0) (1,1) (0,1); s along +x, t along −z.
                for (ds, dt) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                    let s = (i + ds) as f32 / n;
                    let t = (j + dt) as f32 / n;
                    data.extend_from_slice(&[
                        -half_size + 2.0 * half_size * s,
                        0.0,
                        half_size - 2.0 * half_size * t,
                        s,
                        t,
                    ]);
                }
            }
        }
        // SAFETY: uploads a slice of the size passed.
        unsafe {
            self.gl
                .bind_buffer(glow::ARRAY_BUFFER, Some(self.patch_vbo));
            self.gl.buffer_data_u8_slice(
                glow::ARRAY_BUFFER,
                bytemuck::cast_slice(&data),
                glow::STATIC_DRAW,
            );
        }
        self.patch_grid = patches;
    }

    fn draw_terrain(
        &mut self,
        frame: &FrameData,
        t: &lueur_core::TerrainDraw,
        sizes: BlockSizes,
        layout: (usize, usize, usize),
        feedback: Option<&Feedback>,
    ) {
        self.ensure_patches(t.terrain.half_size, t.terrain.patches);
        let key = self.terrain_key(frame, &frame.vars[t.slot as usize], feedback.is_some());
        let Some(p) = self.programs.get(&key) else {
            return;
        };
        self.set_camera(p, frame);
        self.bind_slot(t.slot, sizes, layout);
        let gl = &self.gl;
        let view_model = frame.view * t.model;
        let nm = lueur_core::extract::normal_matrix(view_model);
        let uniform = |n: &str| p.extra.get(n);
        // SAFETY: uniforms of the program in use; the patch VAO holds
        // patch_grid² × 4 vertices.
        unsafe {
            gl.uniform_matrix_4_f32_slice(p.matr_model.as_ref(), false, &t.model.to_cols_array());
            gl.uniform_matrix_3_f32_slice(p.matr_normale.as_ref(), false, &nm.to_cols_array());
            gl.uniform_1_f32(uniform("hauteurEchelle"), t.terrain.height_scale);
            gl.uniform_1_i32(uniform("lodDistance"), t.terrain.distance_lod as i32);
            gl.uniform_3_f32(
                uniform("positionOeil"),
                frame.eye.x,
                frame.eye.y,
                frame.eye.z,
            );
            gl.uniform_1_i32(uniform("eclaireTerrain"), t.lit as i32);
            gl.active_texture(glow::TEXTURE2);
            gl.bind_texture(
                glow::TEXTURE_2D,
                Some(self.texture_or(Some(t.terrain.heightmap), &self.white)),
            );
            gl.active_texture(glow::TEXTURE0);
            gl.bind_texture(
                glow::TEXTURE_2D,
                Some(self.texture_or(t.color_texture, &self.white)),
            );
            gl.bind_vertex_array(Some(self.patch_vao));
            gl.patch_parameter_i32(glow::PATCH_VERTICES, 4);
            let count = (self.patch_grid * self.patch_grid * 4) as i32;
            if let Some(f) = feedback {
                gl.bind_buffer_base(glow::TRANSFORM_FEEDBACK_BUFFER, 0, Some(f.buffer));
                gl.begin_query(glow::PRIMITIVES_GENERATED, f.query);
                gl.begin_transform_feedback(glow::TRIANGLES);
                gl.draw_arrays(glow::PATCHES, 0, count);
                gl.end_transform_feedback();
                gl.end_query(glow::PRIMITIVES_GENERATED);
            } else {
                gl.draw_arrays(glow::PATCHES, 0, count);
            }
        }
    }

    fn draw_overlay(&mut self, frame: &FrameData) {
        if frame.lines.is_empty() && frame.light_markers.is_empty() {
            return;
        }
        let Some(p) = self.programs.get(&ProgramKey::Unlit) else {
            return;
        };
        self.set_camera(p, frame);
        let gl = &self.gl;
        // SAFETY: the line buffer is filled from the slice drawn; the
        // marker VAO has no colour array, so the constant attribute applies.
        unsafe {
            gl.uniform_matrix_4_f32_slice(
                p.matr_model.as_ref(),
                false,
                &Mat4::IDENTITY.to_cols_array(),
            );
            if !frame.lines.is_empty() {
                gl.bind_vertex_array(Some(self.lines_vao));
                gl.bind_buffer(glow::ARRAY_BUFFER, Some(self.lines_vbo));
                gl.buffer_data_u8_slice(
                    glow::ARRAY_BUFFER,
                    bytemuck::cast_slice(&frame.lines),
                    glow::STREAM_DRAW,
                );
                gl.draw_arrays(glow::LINES, 0, frame.lines.len() as i32);
            }
            for m in &frame.light_markers {
                let model = Mat4::from_translation(m.position) * Mat4::from_scale(Vec3::splat(0.3));
                gl.uniform_matrix_4_f32_slice(p.matr_model.as_ref(), false, &model.to_cols_array());
                gl.vertex_attrib_4_f32(
                    location::COLOR,
                    m.color[0],
                    m.color[1],
                    m.color[2],
                    m.color[3],
                );
                self.marker.draw(gl);
            }
        }
    }

    /// Captures each vertex's Gouraud colour (`AttribsOut.couleur`) for
    /// draw `index` of the frame, with transform feedback.
    pub fn capture_gouraud(
        &mut self,
        frame: &FrameData,
        index: usize,
    ) -> Result<Vec<[f32; 4]>, ShaderError> {
        let d = *frame
            .draws
            .get(index)
            .ok_or_else(|| ShaderError::Gl(format!("no draw {index}")))?;
        let key = ProgramKey::Main {
            lights: frame.light_count.max(1),
            aov: false,
            features: None,
            feedback: true,
            pass: MeshPass::Single,
        };
        self.ensure_program(key)?;
        let sizes = block_sizes(&self.gl, &self.programs[&key]);
        let layout = self.upload_blocks(frame, sizes);
        let mesh = self
            .meshes
            .get(d.mesh.0 as usize)
            .ok_or_else(|| ShaderError::Gl("unknown mesh".into()))?;
        let count = mesh.vertex_count as usize;
        let p = &self.programs[&key];
        self.set_camera(p, frame);
        self.bind_slot(d.slot, sizes, layout);
        let f = Feedback::new(&self.gl, count * 16)?;
        let gl = &self.gl;
        let fbo = CaptureTarget::bind(gl)?;
        // SAFETY: the feedback buffer holds one vec4 per vertex drawn;
        // rasterisation is off while capturing.
        let bytes = unsafe {
            gl.uniform_matrix_4_f32_slice(p.matr_model.as_ref(), false, &d.model.to_cols_array());
            gl.uniform_matrix_3_f32_slice(
                p.matr_normale.as_ref(),
                false,
                &d.normal_matrix.to_cols_array(),
            );
            gl.enable(glow::RASTERIZER_DISCARD);
            gl.bind_vertex_array(Some(mesh.vao));
            gl.bind_buffer_base(glow::TRANSFORM_FEEDBACK_BUFFER, 0, Some(f.buffer));
            gl.begin_transform_feedback(glow::POINTS);
            gl.draw_arrays(glow::POINTS, 0, count as i32);
            gl.end_transform_feedback();
            gl.disable(glow::RASTERIZER_DISCARD);
            f.read(gl, count * 16)
        };
        f.delete(gl);
        fbo.delete(gl);
        Ok(bytes
            .chunks_exact(16)
            .map(|c| {
                std::array::from_fn(|i| {
                    f32::from_ne_bytes(c[i * 4..i * 4 + 4].try_into().unwrap_or([0; 4]))
                })
            })
            .collect())
    }

    /// Runs the terrain pass with transform feedback and returns the
    /// number of triangles generated and every vertex the evaluation
    /// shader produced (three per triangle).
    pub fn capture_terrain(
        &mut self,
        frame: &FrameData,
    ) -> Result<(u32, Vec<TerrainVertex>), ShaderError> {
        let t = frame
            .terrain
            .ok_or_else(|| ShaderError::Gl("the frame has no terrain".into()))?;
        let key = self.terrain_key(frame, &frame.vars[t.slot as usize], true);
        self.ensure_program(key)?;
        let sizes = block_sizes(&self.gl, &self.programs[&key]);
        let layout = self.upload_blocks(frame, sizes);
        let level = self.limits.max_tess_gen_level as usize + 2;
        let patches = t.terrain.patches.clamp(1, 64) as usize;
        let max_vertices = 3 * 2 * level * level * patches * patches;
        const STRIDE: usize = 24;
        let f = Feedback::new(&self.gl, max_vertices * STRIDE)?;
        let fbo = CaptureTarget::bind(&self.gl)?;
        // SAFETY: plain state.
        unsafe { self.gl.enable(glow::RASTERIZER_DISCARD) };
        self.draw_terrain(frame, &t, sizes, layout, Some(&f));
        let gl = Arc::clone(&self.gl);
        // SAFETY: the query result is read after the draw that wrote it;
        // the buffer holds at least `primitives × 3` vertices.
        let (primitives, bytes) = unsafe {
            gl.disable(glow::RASTERIZER_DISCARD);
            let primitives = gl.get_query_parameter_u32(f.query, glow::QUERY_RESULT);
            let n = (primitives as usize * 3).min(max_vertices);
            (primitives, f.read(&gl, n * STRIDE))
        };
        f.delete(&gl);
        fbo.delete(&gl);
        let vertices = bytes
            .chunks_exact(STRIDE)
            .map(|c| {
                let v =
                    |i: usize| f32::from_ne_bytes(c[i * 4..i * 4 + 4].try_into().unwrap_or([0; 4]));
                TerrainVertex {
                    pos_camera: Vec3::new(v(0), v(1), v(2)),
                    st: [v(3), v(4)],
                    height: v(5),
                }
            })
            .collect();
        Ok((primitives, vertices))
    }
}

/// Waits until the GPU has finished every command (`glFinish`), for
/// wall-clock timing where timer queries mean nothing (llvmpipe).
pub fn finish(gl: &glow::Context) {
    // SAFETY: glFinish has no preconditions beyond a current context.
    unsafe { gl.finish() }
}

fn block_sizes(gl: &glow::Context, p: &Program) -> BlockSizes {
    let size = |name: &str| -> usize {
        // SAFETY: introspection of a linked program of this context.
        unsafe {
            gl.get_uniform_block_index(p.raw, name)
                .map(|i| {
                    gl.get_active_uniform_block_parameter_i32(
                        p.raw,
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

/// A transform-feedback buffer and its primitive counter.
struct Feedback {
    buffer: glow::Buffer,
    query: glow::Query,
}

impl Feedback {
    fn new(gl: &glow::Context, bytes: usize) -> Result<Self, ShaderError> {
        // SAFETY: allocates an uninitialised buffer of `bytes` bytes.
        unsafe {
            let buffer = gl.create_buffer().map_err(gl_err)?;
            gl.bind_buffer(glow::TRANSFORM_FEEDBACK_BUFFER, Some(buffer));
            gl.buffer_data_size(
                glow::TRANSFORM_FEEDBACK_BUFFER,
                bytes.max(16) as i32,
                glow::STREAM_READ,
            );
            let query = gl.create_query().map_err(gl_err)?;
            Ok(Self { buffer, query })
        }
    }

    /// # Safety
    /// `bytes` must not exceed the buffer's size.
    unsafe fn read(&self, gl: &glow::Context, bytes: usize) -> Vec<u8> {
        let mut out = vec![0u8; bytes];
        // SAFETY: the caller keeps `bytes` within the buffer.
        unsafe {
            gl.bind_buffer(glow::TRANSFORM_FEEDBACK_BUFFER, Some(self.buffer));
            gl.get_buffer_sub_data(glow::TRANSFORM_FEEDBACK_BUFFER, 0, &mut out);
            gl.bind_buffer(glow::TRANSFORM_FEEDBACK_BUFFER, None);
        }
        out
    }

    fn delete(self, gl: &glow::Context) {
        // SAFETY: the objects belong to this context and are not used afterwards.
        unsafe {
            gl.delete_buffer(self.buffer);
            gl.delete_query(self.query);
        }
    }
}

/// A 1×1 framebuffer bound while capturing: a surfaceless context has no
/// default framebuffer, and drawing with none bound is an error even with
/// rasterisation off.
struct CaptureTarget(Offscreen);

impl CaptureTarget {
    fn bind(gl: &glow::Context) -> Result<Self, ShaderError> {
        let t = Offscreen::new(gl, crate::target::OffscreenSpec::rgba8(1, 1)).map_err(gl_err)?;
        // SAFETY: binds a complete framebuffer of this context.
        unsafe { gl.bind_framebuffer(glow::FRAMEBUFFER, Some(t.fbo)) };
        Ok(Self(t))
    }

    fn delete(self, gl: &glow::Context) {
        // SAFETY: unbinds before deleting.
        unsafe { gl.bind_framebuffer(glow::FRAMEBUFFER, None) };
        self.0.delete(gl);
    }
}

fn solid_texture(rgba: [u8; 4]) -> TextureData {
    TextureData {
        width: 1,
        height: 1,
        pixels: rgba.to_vec(),
    }
}
