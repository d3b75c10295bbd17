//! Textures on the GPU. Colour textures and normal maps are stored RGBA8
//! and sampled as they are (no sRGB decode): lueur, like the course,
//! lights the stored values directly, and normal maps must stay linear.
//! For sRGB-correct lighting a colour texture gets a twin stored
//! `SRGB8_ALPHA8`, which the sampler decodes to linear values (its
//! mipmaps averaged in linear space). Heightmaps are single-channel
//! floats (half floats on a WebGL2 that cannot filter full ones). A
//! texture frees itself when dropped.

use std::sync::Arc;

use glow::HasContext;
use lueur_core::settings::TextureFilter;
use lueur_mesh::TextureData;

/// A texture uploaded to the GPU; dropping it frees the GL texture.
#[derive(Debug)]
pub struct GpuTexture {
    gl: Arc<glow::Context>,
    /// The GL texture.
    pub raw: glow::Texture,
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
}

impl GpuTexture {
    /// Uploads RGBA8 data (rows bottom-up) with a full mipmap chain,
    /// repeating in both directions.
    pub fn upload(
        gl: &Arc<glow::Context>,
        data: &TextureData,
        filter: TextureFilter,
    ) -> Result<Self, String> {
        Self::upload_rgba8(gl, data, glow::RGBA8, filter)
    }

    /// The same texels stored `SRGB8_ALPHA8`, so that sampling decodes
    /// them from sRGB to linear values: read back from this texture's
    /// level 0 (exactly the bytes uploaded), with its own mipmap chain.
    pub fn srgb_twin(&self, filter: TextureFilter) -> Result<Self, String> {
        let mut pixels = vec![0u8; self.width as usize * self.height as usize * 4];
        // SAFETY: `pixels` holds the width × height RGBA8 texels of level
        // 0; the pack alignment is set to 1 for any width.
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_2D, Some(self.raw));
            self.gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            self.gl.get_tex_image(
                glow::TEXTURE_2D,
                0,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelPackData::Slice(Some(&mut pixels)),
            );
        }
        let data = TextureData {
            width: self.width,
            height: self.height,
            pixels,
        };
        Self::upload_rgba8(&self.gl, &data, glow::SRGB8_ALPHA8, filter)
    }

    /// Uploads RGBA8 data with `internal` storage (`RGBA8` or `SRGB8_ALPHA8`).
    fn upload_rgba8(
        gl: &Arc<glow::Context>,
        data: &TextureData,
        internal: u32,
        filter: TextureFilter,
    ) -> Result<Self, String> {
        let expected = data.width as usize * data.height as usize * 4;
        if data.width == 0 || data.height == 0 || data.pixels.len() != expected {
            return Err(format!(
                "texture data of {}×{} has {} bytes, expected {expected}",
                data.width,
                data.height,
                data.pixels.len()
            ));
        }
        // SAFETY: the pixel slice holds width × height RGBA8 texels, checked
        // above; the unpack alignment is set to 1 for any width.
        unsafe {
            let raw = gl.create_texture()?;
            gl.bind_texture(glow::TEXTURE_2D, Some(raw));
            gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 1);
            gl.tex_image_2d(
                glow::TEXTURE_2D,
                0,
                internal as i32,
                data.width as i32,
                data.height as i32,
                0,
                glow::RGBA,
                glow::UNSIGNED_BYTE,
                glow::PixelUnpackData::Slice(Some(&data.pixels)),
            );
            gl.generate_mipmap(glow::TEXTURE_2D);
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_S, glow::REPEAT as i32);
            gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_WRAP_T, glow::REPEAT as i32);
            let tex = Self {
                gl: Arc::clone(gl),
                raw,
                width: data.width,
                height: data.height,
            };
            tex.set_filter(filter);
            Ok(tex)
        }
    }

    /// Uploads the red channel of RGBA8 data as a single-channel float
    /// texture (`R32F`), bilinearly filtered, clamped to the edge. A
    /// heightmap wants both: a driver may filter 8-bit textures to 8-bit
    /// results (llvmpipe does), which would round a height between two
    /// texels to one of them; and a border must not blend with the opposite
    /// border.
    pub fn upload_height(gl: &Arc<glow::Context>, data: &TextureData) -> Result<Self, String> {
        let expected = data.width as usize * data.height as usize * 4;
        if data.width == 0 || data.height == 0 || data.pixels.len() != expected {
            return Err(format!(
                "heightmap data of {}×{} has {} bytes, expected {expected}",
                data.width,
                data.height,
                data.pixels.len()
            ));
        }
        let heights: Vec<f32> = data
            .pixels
            .chunks_exact(4)
            .map(|p| p[0] as f32 / 255.0)
            .collect();
        // WebGL2 filters 32-bit floats only with OES_texture_float_linear;
        // without it, half floats (always filterable) hold the 8-bit heights
        // to within 1/2048.
        let internal = if !gl.version().is_embedded
            || gl
                .supported_extensions()
                .contains("OES_texture_float_linear")
        {
            glow::R32F
        } else {
            glow::R16F
        };
        // SAFETY: `heights` holds width × height floats, checked above.
        unsafe {
            let raw = gl.create_texture()?;
            gl.bind_texture(glow::TEXTURE_2D, Some(raw));
            gl.pixel_store_i32(glow::UNPACK_ALIGNMENT, 4);
            gl.tex_image_2d(
                glow::TEXTURE_2D,
                0,
                internal as i32,
                data.width as i32,
                data.height as i32,
                0,
                glow::RED,
                glow::FLOAT,
                glow::PixelUnpackData::Slice(Some(bytemuck::cast_slice(&heights))),
            );
            gl.tex_parameter_i32(
                glow::TEXTURE_2D,
                glow::TEXTURE_WRAP_S,
                glow::CLAMP_TO_EDGE as i32,
            );
            gl.tex_parameter_i32(
                glow::TEXTURE_2D,
                glow::TEXTURE_WRAP_T,
                glow::CLAMP_TO_EDGE as i32,
            );
            gl.tex_parameter_i32(
                glow::TEXTURE_2D,
                glow::TEXTURE_MIN_FILTER,
                glow::LINEAR as i32,
            );
            gl.tex_parameter_i32(
                glow::TEXTURE_2D,
                glow::TEXTURE_MAG_FILTER,
                glow::LINEAR as i32,
            );
            Ok(Self {
                gl: Arc::clone(gl),
                raw,
                width: data.width,
                height: data.height,
            })
        }
    }

    /// Changes the filtering.
    pub fn set_filter(&self, filter: TextureFilter) {
        let (min, mag) = gl_filter(filter);
        // SAFETY: parameters of a texture of this context.
        unsafe {
            self.gl.bind_texture(glow::TEXTURE_2D, Some(self.raw));
            self.gl
                .tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MIN_FILTER, min as i32);
            self.gl
                .tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAG_FILTER, mag as i32);
        }
    }
}

/// The GL minification and magnification filters of a [`TextureFilter`].
fn gl_filter(filter: TextureFilter) -> (u32, u32) {
    match filter {
        TextureFilter::Nearest => (glow::NEAREST, glow::NEAREST),
        TextureFilter::Linear => (glow::LINEAR, glow::LINEAR),
        TextureFilter::Mipmapped => (glow::LINEAR_MIPMAP_LINEAR, glow::LINEAR),
    }
}

impl Drop for GpuTexture {
    fn drop(&mut self) {
        // SAFETY: the texture belongs to this context and nothing uses it
        // after this value is gone.
        unsafe { self.gl.delete_texture(self.raw) }
    }
}
