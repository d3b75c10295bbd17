//! The CPU reference of the terrain under a [`Variant`]: the triangles the
//! driver's tessellator makes (captured from lueur's own terrain at the
//! same levels), each corner lifted by the heightmap as the variant says,
//! put through the probe, and coloured by the height interpolated with
//! the probe's weights (or read per fragment). The tessellator's pattern
//! is symmetric, so the triangles do not depend on how a shader maps
//! `gl_TessCoord` onto the patch's corners.

use std::collections::HashMap;

use glam::{Vec2, Vec4};
use lueur_gl::{Faces, Probe, ProbePixel};
use lueur_mesh::TextureData;

use super::faults::{Knob, Variant, lookup};
use super::scene::{TerrainScene, background};

/// The course's height for a texel of 1.
const HEIGHT_SCALE: f32 = 5.0;

/// The heightmap's value at `(s, t)`, filtered bilinearly and clamped at
/// the edges as the renderer's heightmap texture is (its red channel).
pub(crate) fn height_at(map: &TextureData, s: f32, t: f32) -> f32 {
    let (w, h) = (map.width.max(1) as f32, map.height.max(1) as f32);
    let x = (s * w - 0.5).clamp(0.0, w - 1.0);
    let y = (t * h - 0.5).clamp(0.0, h - 1.0);
    let (x0, y0) = (x.floor(), y.floor());
    let (a, b) = (x - x0, y - y0);
    let texel = |i: f32, j: f32| {
        let i = (i as u32).min(map.width.saturating_sub(1));
        let j = (j as u32).min(map.height.saturating_sub(1));
        f32::from(map.texel(i, j)[0]) / 255.0
    };
    let (x1, y1) = ((x0 + 1.0).min(w - 1.0), (y0 + 1.0).min(h - 1.0));
    (1.0 - a) * (1.0 - b) * texel(x0, y0)
        + a * (1.0 - b) * texel(x1, y0)
        + (1.0 - a) * b * texel(x0, y1)
        + a * b * texel(x1, y1)
}

/// One geometry of the terrain: what covers each pixel, and each
/// corner's texture coordinates (where the heightmap was read) and height.
struct Layer {
    pixels: Vec<Option<ProbePixel>>,
    st: Vec<Vec2>,
    heights: Vec<f32>,
}

/// The terrain's reference, drawing each geometry once.
pub(crate) struct TerrainReference<'a> {
    probe: &'a Probe,
    scene: &'a TerrainScene,
    heightmap: &'a TextureData,
    size: u32,
    layers: HashMap<(u8, u8, u8), Layer>,
}

impl<'a> TerrainReference<'a> {
    /// The reference of `scene` at `size`² pixels.
    pub(crate) fn new(
        probe: &'a Probe,
        scene: &'a TerrainScene,
        heightmap: &'a TextureData,
        size: u32,
    ) -> Self {
        Self {
            probe,
            scene,
            heightmap,
            size,
            layers: HashMap::new(),
        }
    }

    fn layer(&self, v: &Variant) -> Result<Layer, String> {
        let triangles = if v.is(Knob::TerrainLevels, 1) {
            &self.scene.at_eight
        } else {
            &self.scene.triangles
        };
        let half = self.scene.half_size;
        let mut st = Vec::with_capacity(triangles.len());
        let mut heights = Vec::with_capacity(triangles.len());
        let mut clip = Vec::with_capacity(triangles.len());
        for &[s, t] in triangles {
            let (ls, lt) = lookup(v.get(Knob::TerrainLookup), s, t);
            let h = height_at(self.heightmap, ls, lt);
            // The host's corners: s along +x, t along −z.
            let (x, z) = (-half + 2.0 * half * s, half - 2.0 * half * t);
            let lift = match v.get(Knob::TerrainHeight) {
                1 => 2.0 * HEIGHT_SCALE,
                2 => 1.0,
                3 | 4 => 0.0,
                _ => HEIGHT_SCALE,
            } * h;
            let mut c = self.scene.clip * Vec4::new(x, lift, z, 1.0);
            if v.is(Knob::TerrainHeight, 4) {
                c.y += HEIGHT_SCALE * h;
            }
            st.push(Vec2::new(ls, lt));
            heights.push(h);
            clip.push(c.to_array());
        }
        let pixels = self
            .probe
            .rasterise(&clip, self.size, self.size, Faces::Both)?;
        Ok(Layer {
            pixels,
            st,
            heights,
        })
    }

    /// The picture under `v` and the pixels the terrain covers.
    pub(crate) fn picture(&mut self, v: &Variant) -> Result<(Vec<[f32; 3]>, Vec<bool>), String> {
        let key = (
            v.get(Knob::TerrainHeight),
            v.get(Knob::TerrainLookup),
            v.get(Knob::TerrainLevels),
        );
        if !self.layers.contains_key(&key) {
            let layer = self.layer(v)?;
            self.layers.insert(key, layer);
        }
        let layer = &self.layers[&key];
        let back = background();
        let per_fragment = v.is(Knob::TerrainColour, 1);
        let (colours, covered) = layer
            .pixels
            .iter()
            .map(|p| match p {
                None => ([back.x, back.y, back.z], false),
                Some(p) => {
                    let corner = |k: usize| 3 * p.triangle as usize + k;
                    let h = if per_fragment {
                        let st = (0..3).fold(Vec2::ZERO, |acc, k| {
                            acc + layer.st[corner(k)] * p.weights[k]
                        });
                        height_at(self.heightmap, st.x, st.y)
                    } else {
                        (0..3)
                            .map(|k| layer.heights[corner(k)] * p.weights[k])
                            .sum()
                    };
                    ([h; 3], true)
                }
            })
            .unzip();
        Ok((colours, covered))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heights_are_bilinear_and_clamped_at_the_edges() {
        let map = TextureData {
            width: 2,
            height: 1,
            pixels: vec![0, 0, 0, 255, 255, 255, 255, 255],
        };
        assert_eq!(height_at(&map, 0.0, 0.5), 0.0, "clamped, not wrapped");
        assert_eq!(height_at(&map, 1.0, 0.5), 1.0);
        assert!((height_at(&map, 0.5, 0.5) - 0.5).abs() < 1e-6);
        assert!((height_at(&map, 0.375, 0.0) - 0.25).abs() < 1e-6);
    }
}
