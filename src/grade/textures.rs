//! The textures the grader samples on the CPU and the ones it makes: the
//! TP's textures as the catalog reads them, a texture shifted by whole
//! texels (what sliding it is), and the grader's own normal map of short
//! normals.

use std::path::Path;

use glam::Vec3;
use lueur_core::settings::{ColorTexture, NormalTexture};
use lueur_mesh::TextureData;

use crate::assets::{HEIGHTMAP_FILE, color_texture_file, load_or_fallback, normal_texture_file};
use crate::files::Files;

/// The textures as the CPU samples them.
pub(crate) struct Assets {
    colors: Vec<Option<TextureData>>,
    normals: Vec<Option<TextureData>>,
    /// The terrain's heightmap.
    pub heightmap: TextureData,
}

impl Assets {
    /// Reads what the TP catalog reads, with the same fallbacks.
    pub(crate) fn load(dir: &Path) -> Self {
        // The app loading the same files has reported any that is missing.
        let mut ignored = Vec::new();
        let disk = Files::disk();
        let mut read =
            |file: Option<&str>| file.map(|f| load_or_fallback(&disk, dir, f, &mut ignored));
        Self {
            colors: ColorTexture::ALL
                .iter()
                .map(|t| read(color_texture_file(*t)))
                .collect(),
            normals: NormalTexture::ALL
                .iter()
                .map(|t| read(normal_texture_file(*t)))
                .collect(),
            heightmap: load_or_fallback(&disk, dir, HEIGHTMAP_FILE, &mut ignored),
        }
    }

    /// The colour texture of a state.
    pub(crate) fn color(&self, t: ColorTexture) -> Option<&TextureData> {
        self.colors.get(t.index()).and_then(Option::as_ref)
    }

    /// The normal texture of a state.
    pub(crate) fn normal(&self, t: NormalTexture) -> Option<&TextureData> {
        self.normals.get(t.index()).and_then(Option::as_ref)
    }
}

/// `texture` with its texels moved by `(dx, dy)`: what it samples at
/// `(u, v)` is what `texture` samples at `(u + dx / width, v + dy / height)`,
/// exactly, with the TP's repeating wrap.
pub(crate) fn rolled(texture: &TextureData, dx: i32, dy: i32) -> TextureData {
    let (w, h) = (texture.width as i64, texture.height as i64);
    let mut pixels = vec![0u8; texture.pixels.len()];
    for y in 0..h {
        for x in 0..w {
            let (sx, sy) = (
                (x + i64::from(dx)).rem_euclid(w),
                (y + i64::from(dy)).rem_euclid(h),
            );
            let from = ((sy * w + sx) * 4) as usize;
            let to = ((y * w + x) * 4) as usize;
            if let (Some(src), true) = (texture.pixels.get(from..from + 4), to + 4 <= pixels.len())
            {
                pixels[to..to + 4].copy_from_slice(src);
            }
        }
    }
    TextureData {
        width: texture.width,
        height: texture.height,
        pixels,
    }
}

/// `texture` with every texel's alpha 0: a shader that tests the length
/// of the whole texel, alpha included, discards its dark texels as the
/// TP's opaque textures never let it.
pub(crate) fn transparent(texture: &TextureData) -> TextureData {
    let mut pixels = texture.pixels.clone();
    for texel in pixels.chunks_exact_mut(4) {
        texel[3] = 0;
    }
    TextureData {
        width: texture.width,
        height: texture.height,
        pixels,
    }
}

/// The grader's own normal map, for states whose mistakes unit normals
/// hide: the encoded normals lean every way and are 0.4 to 0.8 long, as a
/// map a student paints may be, so a shader that does not normalise dN
/// (or decodes the texel wrongly) draws a visibly other relief.
pub(crate) fn short_normals() -> TextureData {
    const SIDE: u32 = 256;
    let tau = std::f32::consts::TAU;
    let mut pixels = Vec::with_capacity((SIDE * SIDE * 4) as usize);
    for y in 0..SIDE {
        for x in 0..SIDE {
            let (u, v) = (x as f32 / SIDE as f32, y as f32 / SIDE as f32);
            let lean = Vec3::new(
                0.7 * (tau * 3.0 * u).sin(),
                0.7 * (tau * 2.0 * v).cos(),
                1.0,
            );
            let length = 0.4 + 0.4 * (0.5 + 0.5 * (tau * 4.0 * (u + v)).sin());
            let n = lean.normalize() * length;
            for c in [n.x, n.y, n.z] {
                pixels.push(((0.5 + 0.5 * c) * 255.0).round().clamp(0.0, 255.0) as u8);
            }
            pixels.push(255);
        }
    }
    TextureData {
        width: SIDE,
        height: SIDE,
        pixels,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rolled_texture_samples_as_the_original_slid() {
        let t = TextureData {
            width: 4,
            height: 2,
            pixels: (0..32).map(|i| (i * 7 % 251) as u8).collect(),
        };
        let r = rolled(&t, 1, -1);
        for (u, v) in [(0.1f32, 0.2f32), (0.6, 0.9), (0.95, 0.05)] {
            let a = r.sample_bilinear(u, v);
            let b = t.sample_bilinear(u + 1.0 / 4.0, v - 1.0 / 2.0);
            for c in 0..4 {
                assert!((a[c] - b[c]).abs() < 1e-5, "{u} {v}: {a:?} {b:?}");
            }
        }
        assert_eq!(rolled(&t, 4, 2).pixels, t.pixels, "a whole turn");
    }
}
