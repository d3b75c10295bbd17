//! Where a frame is drawn: the window's framebuffer, or an offscreen one
//! with an 8-bit or float colour buffer, optional multisampling, and
//! optional float attachments (AOVs) holding the rasterised camera-space
//! position, normal and texels that the tests feed to the CPU reference.
//! The 8-bit colour buffer is `SRGB8_ALPHA8`: it stores what is written
//! as it is unless `GL_FRAMEBUFFER_SRGB` is on, which the renderer turns
//! on for sRGB-correct lighting only, so one target holds either look
//! (and a split view both).
//! An offscreen target is freed explicitly with [`Offscreen::delete`]: it
//! does not hold the context.

use glow::HasContext;

/// Where to draw.
#[derive(Clone, Copy, Debug)]
pub enum Target<'a> {
    /// The window's framebuffer, of this size.
    Default {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
        /// The samples of the window's own framebuffer (0 or 1: none),
        /// fixed when its context was made: a frame asking for as many is
        /// drawn into it and resolved by the window system when shown.
        samples: u32,
    },
    /// An offscreen framebuffer.
    Offscreen(&'a Offscreen),
}

impl Target<'_> {
    /// Width and height in pixels.
    pub fn size(&self) -> (u32, u32) {
        match self {
            Target::Default { width, height, .. } => (*width, *height),
            Target::Offscreen(o) => (o.spec.width, o.spec.height),
        }
    }

    /// Whether the target has the AOV attachments.
    pub fn has_aov(&self) -> bool {
        matches!(self, Target::Offscreen(o) if o.spec.aov)
    }
}

/// Number of AOV attachments after the colour buffer.
pub const AOV_COUNT: usize = 5;

/// AOV attachments, in `main.frag`'s output order (locations 1 to 5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Aov {
    /// Camera-space position, w = 1 where covered.
    Position = 0,
    /// Unit normal before bump mapping, w = ±1 (front or back face).
    Normal = 1,
    /// Normal-map texel, w = 1 if sampled.
    TexelNormal = 2,
    /// Colour texel, w = 1 if sampled.
    TexelColor = 3,
    /// Camera-space tangent, w = handedness.
    Tangent = 4,
}

/// The colour buffer's format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorFormat {
    /// 8 bits per channel, like a window (stored `SRGB8_ALPHA8`, written
    /// as it is unless the renderer encodes).
    Rgba8,
    /// RGBA32F, to see values before any 8-bit rounding (NaN included).
    Rgba32F,
}

/// Size and contents of an offscreen target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OffscreenSpec {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Colour format.
    pub color: ColorFormat,
    /// Add the AOV attachments (single-sampled only).
    pub aov: bool,
    /// MSAA samples (0 or 1: none).
    pub samples: u32,
}

impl OffscreenSpec {
    /// An RGBA8 target of this size.
    pub fn rgba8(width: u32, height: u32) -> Self {
        Self {
            width,
            height,
            color: ColorFormat::Rgba8,
            aov: false,
            samples: 0,
        }
    }
}

/// An offscreen framebuffer.
#[derive(Debug)]
pub struct Offscreen {
    /// What it holds.
    pub spec: OffscreenSpec,
    /// The framebuffer drawn into.
    pub fbo: glow::Framebuffer,
    renderbuffers: Vec<glow::Renderbuffer>,
    textures: Vec<glow::Texture>,
    /// Single-sampled copy that multisampled colour is resolved into.
    resolve: Option<(glow::Framebuffer, glow::Renderbuffer)>,
    /// The colour buffer as a texture a later pass samples (plain RGBA8,
    /// never encoded), instead of a renderbuffer.
    color_texture: Option<glow::Texture>,
}

fn internal_format(c: ColorFormat) -> u32 {
    match c {
        ColorFormat::Rgba8 => glow::SRGB8_ALPHA8,
        ColorFormat::Rgba32F => glow::RGBA32F,
    }
}

impl Offscreen {
    /// Creates the target. Sizes of 0 are raised to 1.
    pub fn new(gl: &glow::Context, spec: OffscreenSpec) -> Result<Self, String> {
        Self::build(gl, spec, true, false)
    }

    /// A single-sampled 8-bit target whose colour is a plain RGBA8
    /// texture ([`Self::color_texture`]), for a pass that samples what
    /// was drawn. Its values are stored as written: it does not encode
    /// sRGB.
    pub(crate) fn sampled(gl: &glow::Context, width: u32, height: u32) -> Result<Self, String> {
        Self::build(gl, OffscreenSpec::rgba8(width, height), false, true)
    }

    /// The colour texture of a [`Self::sampled`] target.
    pub(crate) fn color_texture(&self) -> Option<glow::Texture> {
        self.color_texture
    }

    /// Whether its colour buffer encodes sRGB when `GL_FRAMEBUFFER_SRGB`
    /// is on: the 8-bit renderbuffers do; float ones and sampled
    /// textures do not.
    pub fn encodes_srgb(&self) -> bool {
        self.spec.color == ColorFormat::Rgba8 && self.color_texture.is_none()
    }

    /// A multisampled target without the single-sampled copy that
    /// [`Self::resolve`] fills: the renderer resolves its own
    /// multisampled frames straight into the frame's target.
    pub(crate) fn multisampled(
        gl: &glow::Context,
        width: u32,
        height: u32,
        color: ColorFormat,
        samples: u32,
    ) -> Result<Self, String> {
        let spec = OffscreenSpec {
            width,
            height,
            color,
            aov: false,
            samples,
        };
        Self::build(gl, spec, false, false)
    }

    fn build(
        gl: &glow::Context,
        spec: OffscreenSpec,
        with_copy: bool,
        sampled: bool,
    ) -> Result<Self, String> {
        if spec.aov && spec.samples > 1 {
            return Err("AOV attachments need a single-sampled target".into());
        }
        let w = spec.width.max(1) as i32;
        let h = spec.height.max(1) as i32;
        let samples = spec.samples as i32;
        // SAFETY: every object is created and attached on this context;
        // completeness is checked before returning.
        unsafe {
            let fbo = gl.create_framebuffer()?;
            gl.bind_framebuffer(glow::FRAMEBUFFER, Some(fbo));
            let mut renderbuffers = Vec::new();
            let mut textures = Vec::new();
            let storage = |format: u32| -> Result<glow::Renderbuffer, String> {
                let rb = gl.create_renderbuffer()?;
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(rb));
                if samples > 1 {
                    gl.renderbuffer_storage_multisample(glow::RENDERBUFFER, samples, format, w, h);
                } else {
                    gl.renderbuffer_storage(glow::RENDERBUFFER, format, w, h);
                }
                Ok(rb)
            };
            let mut color_texture = None;
            if sampled {
                let t = gl.create_texture()?;
                gl.bind_texture(glow::TEXTURE_2D, Some(t));
                gl.tex_image_2d(
                    glow::TEXTURE_2D,
                    0,
                    glow::RGBA8 as i32,
                    w,
                    h,
                    0,
                    glow::RGBA,
                    glow::UNSIGNED_BYTE,
                    glow::PixelUnpackData::Slice(None),
                );
                gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAX_LEVEL, 0);
                for p in [glow::TEXTURE_MIN_FILTER, glow::TEXTURE_MAG_FILTER] {
                    gl.tex_parameter_i32(glow::TEXTURE_2D, p, glow::NEAREST as i32);
                }
                gl.framebuffer_texture_2d(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::TEXTURE_2D,
                    Some(t),
                    0,
                );
                gl.bind_texture(glow::TEXTURE_2D, None);
                textures.push(t);
                color_texture = Some(t);
            } else {
                let color = storage(internal_format(spec.color))?;
                gl.framebuffer_renderbuffer(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::RENDERBUFFER,
                    Some(color),
                );
                renderbuffers.push(color);
            }
            let depth = storage(glow::DEPTH_COMPONENT24)?;
            gl.framebuffer_renderbuffer(
                glow::FRAMEBUFFER,
                glow::DEPTH_ATTACHMENT,
                glow::RENDERBUFFER,
                Some(depth),
            );
            renderbuffers.push(depth);
            if spec.aov {
                for i in 0..AOV_COUNT {
                    let t = gl.create_texture()?;
                    gl.bind_texture(glow::TEXTURE_2D, Some(t));
                    // One level, no data (glTexStorage2D is OpenGL 4.2).
                    gl.tex_image_2d(
                        glow::TEXTURE_2D,
                        0,
                        glow::RGBA32F as i32,
                        w,
                        h,
                        0,
                        glow::RGBA,
                        glow::FLOAT,
                        glow::PixelUnpackData::Slice(None),
                    );
                    gl.tex_parameter_i32(glow::TEXTURE_2D, glow::TEXTURE_MAX_LEVEL, 0);
                    gl.framebuffer_texture_2d(
                        glow::FRAMEBUFFER,
                        glow::COLOR_ATTACHMENT1 + i as u32,
                        glow::TEXTURE_2D,
                        Some(t),
                        0,
                    );
                    textures.push(t);
                }
            }
            let status = gl.check_framebuffer_status(glow::FRAMEBUFFER);
            let resolve = if samples > 1 && with_copy {
                let rfbo = gl.create_framebuffer()?;
                gl.bind_framebuffer(glow::FRAMEBUFFER, Some(rfbo));
                let rb = gl.create_renderbuffer()?;
                gl.bind_renderbuffer(glow::RENDERBUFFER, Some(rb));
                gl.renderbuffer_storage(glow::RENDERBUFFER, internal_format(spec.color), w, h);
                gl.framebuffer_renderbuffer(
                    glow::FRAMEBUFFER,
                    glow::COLOR_ATTACHMENT0,
                    glow::RENDERBUFFER,
                    Some(rb),
                );
                Some((rfbo, rb))
            } else {
                None
            };
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
            let target = Self {
                spec,
                fbo,
                renderbuffers,
                textures,
                resolve,
                color_texture,
            };
            if status != glow::FRAMEBUFFER_COMPLETE {
                target.delete(gl);
                return Err(format!(
                    "offscreen framebuffer incomplete (status 0x{status:x})"
                ));
            }
            Ok(target)
        }
    }

    /// The draw buffers a lit pass writes.
    pub fn draw_buffers(&self) -> Vec<u32> {
        let n = if self.spec.aov { 1 + AOV_COUNT } else { 1 };
        (0..n as u32).map(|i| glow::COLOR_ATTACHMENT0 + i).collect()
    }

    /// Copies multisampled colour into the single-sampled buffer that the
    /// read functions use; nothing to do without MSAA.
    pub fn resolve(&self, gl: &glow::Context) {
        let Some((rfbo, _)) = self.resolve else {
            return;
        };
        let (w, h) = (
            self.spec.width.max(1) as i32,
            self.spec.height.max(1) as i32,
        );
        // SAFETY: both framebuffers are complete and of the same size.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.fbo));
            gl.bind_framebuffer(glow::DRAW_FRAMEBUFFER, Some(rfbo));
            gl.blit_framebuffer(
                0,
                0,
                w,
                h,
                0,
                0,
                w,
                h,
                glow::COLOR_BUFFER_BIT,
                glow::NEAREST,
            );
            gl.bind_framebuffer(glow::FRAMEBUFFER, None);
        }
    }

    fn read(
        &self,
        gl: &glow::Context,
        attachment: u32,
        ty: u32,
        bytes_per_texel: usize,
    ) -> Vec<u8> {
        let (w, h) = (
            self.spec.width.max(1) as usize,
            self.spec.height.max(1) as usize,
        );
        let mut out = vec![0u8; w * h * bytes_per_texel];
        let fbo = match (self.resolve, attachment) {
            (Some((rfbo, _)), glow::COLOR_ATTACHMENT0) => rfbo,
            _ => self.fbo,
        };
        // SAFETY: `out` holds exactly w × h texels of the requested type;
        // pack alignment 1 accepts any width.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(fbo));
            gl.read_buffer(attachment);
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            gl.read_pixels(
                0,
                0,
                w as i32,
                h as i32,
                glow::RGBA,
                ty,
                glow::PixelPackData::Slice(Some(&mut out)),
            );
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        }
        flip_rows(&out, w * bytes_per_texel)
    }

    /// The colour buffer as RGBA8, top row first.
    pub fn read_rgba8(&self, gl: &glow::Context) -> Vec<u8> {
        self.resolve(gl);
        self.read(gl, glow::COLOR_ATTACHMENT0, glow::UNSIGNED_BYTE, 4)
    }

    /// The colour buffer as floats, top row first.
    pub fn read_color_f32(&self, gl: &glow::Context) -> Vec<[f32; 4]> {
        self.resolve(gl);
        to_f32(self.read(gl, glow::COLOR_ATTACHMENT0, glow::FLOAT, 16))
    }

    /// The depth buffer in window coordinates ([0, 1], 1 where nothing
    /// was drawn), top row first; empty for a multisampled target, whose
    /// depth samples cannot be read back as one value per pixel.
    pub fn read_depth(&self, gl: &glow::Context) -> Vec<f32> {
        if self.spec.samples > 1 {
            return Vec::new();
        }
        let (w, h) = (
            self.spec.width.max(1) as usize,
            self.spec.height.max(1) as usize,
        );
        let mut out = vec![0u8; w * h * 4];
        // SAFETY: `out` holds exactly w × h floats; pack alignment 1.
        unsafe {
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, Some(self.fbo));
            gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
            gl.read_pixels(
                0,
                0,
                w as i32,
                h as i32,
                glow::DEPTH_COMPONENT,
                glow::FLOAT,
                glow::PixelPackData::Slice(Some(&mut out)),
            );
            gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        }
        flip_rows(&out, w * 4)
            .chunks_exact(4)
            .map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]]))
            .collect()
    }

    /// An AOV attachment, top row first.
    pub fn read_aov(&self, gl: &glow::Context, aov: Aov) -> Vec<[f32; 4]> {
        if !self.spec.aov {
            return Vec::new();
        }
        to_f32(self.read(gl, glow::COLOR_ATTACHMENT1 + aov as u32, glow::FLOAT, 16))
    }

    /// Frees the GPU objects.
    pub fn delete(self, gl: &glow::Context) {
        // SAFETY: the objects belong to this context and are not used afterwards.
        unsafe {
            gl.delete_framebuffer(self.fbo);
            for rb in self.renderbuffers {
                gl.delete_renderbuffer(rb);
            }
            for t in self.textures {
                gl.delete_texture(t);
            }
            if let Some((f, rb)) = self.resolve {
                gl.delete_framebuffer(f);
                gl.delete_renderbuffer(rb);
            }
        }
    }
}

fn to_f32(bytes: Vec<u8>) -> Vec<[f32; 4]> {
    bytes
        .chunks_exact(16)
        .map(|c| {
            let f = |i: usize| f32::from_ne_bytes([c[i], c[i + 1], c[i + 2], c[i + 3]]);
            [f(0), f(4), f(8), f(12)]
        })
        .collect()
}

/// Reads the window's framebuffer (the back buffer just drawn) as RGBA8,
/// top row first, for screenshots.
pub fn read_default_rgba8(gl: &glow::Context, width: u32, height: u32) -> Vec<u8> {
    let (w, h) = (width.max(1) as usize, height.max(1) as usize);
    let mut out = vec![0u8; w * h * 4];
    // SAFETY: `out` holds exactly w × h RGBA8 texels; pack alignment 1.
    unsafe {
        gl.bind_framebuffer(glow::READ_FRAMEBUFFER, None);
        gl.read_buffer(glow::BACK);
        gl.pixel_store_i32(glow::PACK_ALIGNMENT, 1);
        gl.read_pixels(
            0,
            0,
            w as i32,
            h as i32,
            glow::RGBA,
            glow::UNSIGNED_BYTE,
            glow::PixelPackData::Slice(Some(&mut out)),
        );
    }
    flip_rows(&out, w * 4)
}

/// GL rows run bottom-up; images run top-down.
fn flip_rows(data: &[u8], row_bytes: usize) -> Vec<u8> {
    data.chunks_exact(row_bytes.max(1))
        .rev()
        .flatten()
        .copied()
        .collect()
}
