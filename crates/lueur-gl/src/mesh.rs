//! Meshes on the GPU: one interleaved vertex buffer, one index buffer and
//! a VAO whose attribute locations follow the course (0 position,
//! 2 normal, 8 texture coordinates, 9 tangent), and, where the context has
//! no `glPolygonMode` (WebGL2), the triangles' edges as lines for the
//! wireframe; and unindexed float vertices for the overlay's lines and the
//! terrain's patches. Both free their GL objects when dropped.

use std::sync::Arc;

use bytemuck::{Pod, Zeroable};
use glow::HasContext;
use lueur_mesh::{BoundingSphere, MeshData};

/// Attribute locations shared with the shaders.
pub mod location {
    /// `Vertex`.
    pub const POSITION: u32 = 0;
    /// `Normal`.
    pub const NORMAL: u32 = 2;
    /// `Color` (unlit overlay).
    pub const COLOR: u32 = 3;
    /// `TexCoord`.
    pub const TEXCOORD: u32 = 8;
    /// `Tangent`.
    pub const TANGENT: u32 = 9;
}

/// One interleaved vertex.
// NOTE: must match the attribute layout set in `GpuMesh::upload`.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub struct Vertex {
    /// Position.
    pub position: [f32; 3],
    /// Unit normal.
    pub normal: [f32; 3],
    /// Texture coordinates.
    pub uv: [f32; 2],
    /// Tangent and handedness.
    pub tangent: [f32; 4],
}

/// A mesh uploaded to the GPU; dropping it frees its buffers and VAO.
#[derive(Debug)]
pub struct GpuMesh {
    gl: Arc<glow::Context>,
    /// Its vertex array.
    pub vao: glow::VertexArray,
    vbo: glow::Buffer,
    ebo: glow::Buffer,
    /// Indices drawn.
    pub index_count: u32,
    /// Vertices stored.
    pub vertex_count: u32,
    /// The bounding sphere of a mesh that is the closed surface of a solid
    /// ([`lueur_mesh::encloses_volume`]), whose back faces an eye outside
    /// cannot see; `None` for any other mesh.
    pub solid: Option<BoundingSphere>,
    edges: Option<Edges>,
}

/// The edges of a mesh's triangles as `GL_LINES`, read through a second
/// VAO over the same vertices.
#[derive(Debug)]
struct Edges {
    vao: glow::VertexArray,
    ebo: glow::Buffer,
    index_count: u32,
}

/// A vertex array reading `Vertex`es from `vbo` and the `indices`, which
/// it uploads into a new element buffer; returns both.
///
/// # Safety
/// `vbo` holds `Vertex`es, a buffer of this context.
unsafe fn vertex_array(
    gl: &glow::Context,
    vbo: glow::Buffer,
    indices: &[u32],
) -> Result<(glow::VertexArray, glow::Buffer), String> {
    let stride = std::mem::size_of::<Vertex>() as i32;
    // SAFETY: the element buffer is filled from the slice passed while its
    // VAO is bound; the attribute offsets lie inside `Vertex` (the caller's
    // buffer); the VAO is unbound before returning.
    unsafe {
        let vao = gl.create_vertex_array()?;
        let ebo = gl.create_buffer()?;
        gl.bind_vertex_array(Some(vao));
        gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
        gl.bind_buffer(glow::ELEMENT_ARRAY_BUFFER, Some(ebo));
        gl.buffer_data_u8_slice(
            glow::ELEMENT_ARRAY_BUFFER,
            bytemuck::cast_slice(indices),
            glow::STATIC_DRAW,
        );
        let attribs = [
            (location::POSITION, 3, 0),
            (location::NORMAL, 3, 12),
            (location::TEXCOORD, 2, 24),
            (location::TANGENT, 4, 32),
        ];
        for (loc, size, offset) in attribs {
            gl.enable_vertex_attrib_array(loc);
            gl.vertex_attrib_pointer_f32(loc, size, glow::FLOAT, false, stride, offset);
        }
        gl.bind_vertex_array(None);
        gl.bind_buffer(glow::ARRAY_BUFFER, None);
        Ok((vao, ebo))
    }
}

/// Interleaves a mesh's attributes; missing tangents become (1,0,0,1).
pub fn interleave(mesh: &MeshData) -> Vec<Vertex> {
    (0..mesh.positions.len())
        .map(|i| Vertex {
            position: mesh.positions[i],
            normal: mesh.normals.get(i).copied().unwrap_or([0.0, 0.0, 1.0]),
            uv: mesh.uvs.get(i).copied().unwrap_or([0.0, 0.0]),
            tangent: mesh
                .tangents
                .get(i)
                .copied()
                .unwrap_or([1.0, 0.0, 0.0, 1.0]),
        })
        .collect()
}

impl GpuMesh {
    /// Uploads a mesh.
    pub fn upload(gl: &Arc<glow::Context>, mesh: &MeshData) -> Result<Self, String> {
        Self::upload_with_edges(gl, mesh, false)
    }

    /// Uploads a mesh, and its triangles' edges as lines when `edges`
    /// (for the wireframe of a context without `glPolygonMode`).
    pub fn upload_with_edges(
        gl: &Arc<glow::Context>,
        mesh: &MeshData,
        edges: bool,
    ) -> Result<Self, String> {
        let vertices = interleave(mesh);
        // SAFETY: the vertex buffer is sized from the slice passed and
        // holds `Vertex`es.
        unsafe {
            let vbo = gl.create_buffer()?;
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
            gl.buffer_data_u8_slice(
                glow::ARRAY_BUFFER,
                bytemuck::cast_slice(&vertices),
                glow::STATIC_DRAW,
            );
            gl.bind_buffer(glow::ARRAY_BUFFER, None);
            let (vao, ebo) = vertex_array(gl, vbo, &mesh.indices)?;
            let edges = if edges {
                let lines = lueur_mesh::edge_lines(&mesh.indices);
                let (vao, ebo) = vertex_array(gl, vbo, &lines)?;
                Some(Edges {
                    vao,
                    ebo,
                    index_count: lines.len() as u32,
                })
            } else {
                None
            };
            Ok(Self {
                gl: Arc::clone(gl),
                vao,
                vbo,
                ebo,
                index_count: mesh.indices.len() as u32,
                vertex_count: vertices.len() as u32,
                solid: lueur_mesh::encloses_volume(mesh)
                    .then(|| lueur_mesh::bounding_sphere(mesh))
                    .flatten(),
                edges,
            })
        }
    }

    /// Draws the indexed triangles (the VAO and program must be ready).
    pub fn draw(&self, gl: &glow::Context) {
        // SAFETY: the VAO's element buffer holds `index_count` u32 indices.
        unsafe {
            gl.bind_vertex_array(Some(self.vao));
            gl.draw_elements(
                glow::TRIANGLES,
                self.index_count as i32,
                glow::UNSIGNED_INT,
                0,
            );
        }
    }

    /// Draws the triangles' edges as lines, if they were uploaded; the
    /// triangles otherwise.
    pub fn draw_edges(&self, gl: &glow::Context) {
        let Some(e) = &self.edges else {
            return self.draw(gl);
        };
        // SAFETY: the edge VAO's element buffer holds `index_count` u32 indices.
        unsafe {
            gl.bind_vertex_array(Some(e.vao));
            gl.draw_elements(glow::LINES, e.index_count as i32, glow::UNSIGNED_INT, 0);
        }
    }
}

impl Drop for GpuMesh {
    fn drop(&mut self) {
        // SAFETY: the objects belong to this context and nothing uses them
        // after the mesh is gone.
        unsafe {
            self.gl.delete_vertex_array(self.vao);
            self.gl.delete_buffer(self.vbo);
            self.gl.delete_buffer(self.ebo);
            if let Some(e) = &self.edges {
                self.gl.delete_vertex_array(e.vao);
                self.gl.delete_buffer(e.ebo);
            }
        }
    }
}

/// Unindexed vertices of interleaved floats in one buffer, and the vertex
/// array that reads them. Dropping them frees both.
#[derive(Debug)]
pub(crate) struct FloatVertices {
    gl: Arc<glow::Context>,
    /// The vertex array.
    pub vao: glow::VertexArray,
    vbo: glow::Buffer,
}

impl FloatVertices {
    /// An empty buffer whose vertices are `stride` bytes apart, each
    /// attribute `(location, floats, byte offset)` of `attribs`.
    pub(crate) fn new(
        gl: &Arc<glow::Context>,
        stride: usize,
        attribs: &[(u32, i32, i32)],
    ) -> Result<Self, String> {
        // SAFETY: vertex array and buffer creation on the current context;
        // the caller's attributes lie inside one vertex.
        unsafe {
            let vao = gl.create_vertex_array()?;
            let vbo = gl.create_buffer()?;
            gl.bind_vertex_array(Some(vao));
            gl.bind_buffer(glow::ARRAY_BUFFER, Some(vbo));
            for &(loc, size, offset) in attribs {
                gl.enable_vertex_attrib_array(loc);
                gl.vertex_attrib_pointer_f32(loc, size, glow::FLOAT, false, stride as i32, offset);
            }
            gl.bind_vertex_array(None);
            Ok(Self {
                gl: Arc::clone(gl),
                vao,
                vbo,
            })
        }
    }

    /// Replaces the buffer's contents with `data` (`glow::STATIC_DRAW`,
    /// `glow::STREAM_DRAW`: how often it changes).
    pub(crate) fn fill(&self, data: &[u8], usage: u32) {
        // SAFETY: uploads a slice of the size passed.
        unsafe {
            self.gl.bind_buffer(glow::ARRAY_BUFFER, Some(self.vbo));
            self.gl
                .buffer_data_u8_slice(glow::ARRAY_BUFFER, data, usage);
        }
    }
}

impl Drop for FloatVertices {
    fn drop(&mut self) {
        // SAFETY: the objects belong to this context and nothing uses them
        // after this value is gone.
        unsafe {
            self.gl.delete_vertex_array(self.vao);
            self.gl.delete_buffer(self.vbo);
        }
    }
}
