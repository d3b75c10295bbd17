//! The meshes and textures a renderer holds, behind the handles lueur-core
//! speaks of ([`Mesh`], [`TextureId`]), and the texture filter they are
//! sampled with. A texture drawn as a colour (or night) texture in a
//! frame with sRGB-correct lighting gets its `SRGB8_ALPHA8` twin then,
//! once; normal maps and heightmaps never do. Dropping the store frees
//! them all.

use std::sync::Arc;

use lueur_core::settings::TextureFilter;
use lueur_core::{Mesh, TextureId};
use lueur_mesh::{MeshData, TextureData};

use super::Renderer;
use crate::mesh::GpuMesh;
use crate::texture::GpuTexture;

struct StoredTexture {
    texture: GpuTexture,
    /// Heightmaps keep their bilinear filtering whatever the frame asks.
    follows_filter: bool,
    /// The same texels decoded from sRGB when sampled, made on first use.
    srgb: Option<GpuTexture>,
}

/// The uploaded meshes and textures.
pub(crate) struct Store {
    gl: Arc<glow::Context>,
    /// By handle; a removed mesh leaves `None`, so no handle is reused.
    meshes: Vec<Option<GpuMesh>>,
    textures: Vec<StoredTexture>,
    /// Bound where a draw samples a colour or night texture it lacks.
    pub white: GpuTexture,
    /// Bound where a draw samples a normal texture it lacks.
    pub flat_normal: GpuTexture,
    filter: TextureFilter,
}

fn solid_texture(rgba: [u8; 4]) -> TextureData {
    TextureData {
        width: 1,
        height: 1,
        pixels: rgba.to_vec(),
    }
}

impl Store {
    pub(crate) fn new(gl: &Arc<glow::Context>) -> Result<Self, String> {
        let solid = |rgba| GpuTexture::upload(gl, &solid_texture(rgba), TextureFilter::Linear);
        Ok(Self {
            gl: Arc::clone(gl),
            meshes: Vec::new(),
            textures: Vec::new(),
            white: solid([255, 255, 255, 255])?,
            flat_normal: solid([128, 128, 255, 255])?,
            filter: TextureFilter::default(),
        })
    }

    /// The mesh behind a handle, unless removed.
    pub(crate) fn mesh(&self, mesh: Mesh) -> Option<&GpuMesh> {
        self.meshes.get(mesh.0 as usize).and_then(Option::as_ref)
    }

    /// The GL texture behind `id`, or `fallback` without one.
    pub(crate) fn texture_or(&self, id: Option<TextureId>, fallback: &GpuTexture) -> glow::Texture {
        id.and_then(|t| self.textures.get(t.0 as usize))
            .map_or(fallback, |t| &t.texture)
            .raw
    }

    /// The colour texture behind `id`, or `fallback` (white, the same in
    /// both colour spaces) without one: its sRGB twin when `srgb` asks
    /// and [`Self::ensure_srgb`] made it, else the texture as stored.
    pub(crate) fn color_texture_or(
        &self,
        id: Option<TextureId>,
        fallback: &GpuTexture,
        srgb: bool,
    ) -> glow::Texture {
        id.and_then(|t| self.textures.get(t.0 as usize))
            .map_or(fallback, |t| match (&t.srgb, srgb) {
                (Some(twin), true) => twin,
                _ => &t.texture,
            })
            .raw
    }

    /// Makes the sRGB twins of the textures `ids` that lack one.
    pub(crate) fn ensure_srgb(
        &mut self,
        ids: impl IntoIterator<Item = TextureId>,
    ) -> Result<(), String> {
        let filter = self.filter;
        for id in ids {
            if let Some(t) = self.textures.get_mut(id.0 as usize) {
                if t.srgb.is_none() {
                    t.srgb = Some(t.texture.srgb_twin(filter)?);
                }
            }
        }
        Ok(())
    }

    /// Filters every colour, normal and night texture with `filter`, if
    /// they are not already.
    pub(crate) fn set_filter(&mut self, filter: TextureFilter) {
        if filter == self.filter {
            return;
        }
        self.filter = filter;
        for t in self.textures.iter().filter(|t| t.follows_filter) {
            t.texture.set_filter(filter);
            if let Some(twin) = &t.srgb {
                twin.set_filter(filter);
            }
        }
    }

    fn push_texture(&mut self, texture: GpuTexture, follows_filter: bool) -> TextureId {
        self.textures.push(StoredTexture {
            texture,
            follows_filter,
            srgb: None,
        });
        TextureId(self.textures.len() as u32 - 1)
    }
}

impl Renderer {
    /// Uploads a mesh (with its edges as lines, for the wireframe, on a
    /// context without `glPolygonMode`) and returns its handle.
    pub fn add_mesh(&mut self, data: &MeshData) -> Result<Mesh, String> {
        let edges = !self.limits.polygon_mode;
        let m = GpuMesh::upload_with_edges(&self.store.gl, data, edges)?;
        self.store.meshes.push(Some(m));
        Ok(Mesh(self.store.meshes.len() as u32 - 1))
    }

    /// Frees an uploaded mesh. Its handle is not given out again: a draw
    /// that still names it draws nothing. Returns whether it was there.
    pub fn remove_mesh(&mut self, mesh: Mesh) -> bool {
        self.store
            .meshes
            .get_mut(mesh.0 as usize)
            .and_then(Option::take)
            .is_some()
    }

    /// Vertex and index counts of an uploaded mesh.
    pub fn mesh_counts(&self, mesh: Mesh) -> Option<(u32, u32)> {
        self.store
            .mesh(mesh)
            .map(|m| (m.vertex_count, m.index_count))
    }

    /// Uploads a texture, filtered as the last frame asked, and returns
    /// its handle.
    pub fn add_texture(&mut self, data: &TextureData) -> Result<TextureId, String> {
        let t = GpuTexture::upload(&self.store.gl, data, self.store.filter)?;
        Ok(self.store.push_texture(t, true))
    }

    /// Uploads a heightmap (its red channel, as floats; see
    /// [`GpuTexture::upload_height`]). The frame's texture filter leaves it alone.
    pub fn add_heightmap(&mut self, data: &TextureData) -> Result<TextureId, String> {
        let t = GpuTexture::upload_height(&self.store.gl, data)?;
        Ok(self.store.push_texture(t, false))
    }

    /// The filter the textures have now: the last frame's
    /// [`lueur_core::RenderConfig::texture_filter`].
    pub fn texture_filter(&self) -> TextureFilter {
        self.store.filter
    }
}
