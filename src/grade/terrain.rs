//! E10: the terrain, judged on its geometry apart from its colour. What
//! the student's evaluation shader emits is captured with transform
//! feedback; each vertex is put back on the patch through the inverse of
//! `matrProj · matrVisu · matrModel`, which gives where on the heightmap
//! it stands and how high the student lifted it. So the heights (×5 of
//! the heightmap's value at the interpolated texture coordinate, with
//! every matrix applied after), the tessellation (the vertices lueur's
//! own tessellation makes at the same inner and outer levels) and the
//! colour (the height, on the student's own triangles) are three checks
//! that cannot fail each other.

use std::collections::HashSet;

use glam::{Mat4, Vec2, Vec4};
use lueur_gl::{Faces, TessPrimitives};
use lueur_mesh::TextureData;

use super::faults::Kind;
use super::plan::{Requirement, STATES, StateSpec, Subject};
use super::scene::{Camera, background, is_background};
use super::verdict::{Figure, Hypothesis, StateFinding, Verdict, describe, for_mistakes, weigh};
use crate::picture::Picture;

/// The course's height for a texel of 1.
const HEIGHT_SCALE: f32 = 5.0;

/// Vertices may be this far, in pixels, from where a hypothesis puts
/// them: float rounding of the transforms.
const VERTEX_PIXELS: f32 = 0.75;

/// Vertices beyond [`VERTEX_PIXELS`] a matching hypothesis may leave.
const VERTEX_SHARE: f64 = 0.02;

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

/// How each transformed heightmap lookup looks, by its index (see
/// [`lookup`]).
const LOOKUP_NAMES: [&str; 8] = [
    "where it should be",
    "transposed",
    "mirrored left to right",
    "mirrored top to bottom",
    "turned half a turn",
    "turned a quarter turn",
    "turned a quarter turn the other way",
    "transposed across the other diagonal",
];

/// The texture coordinates a lookup variant reads instead of `(s, t)`:
/// the eight symmetries of the square, the identity first.
pub fn lookup(value: u8, s: f32, t: f32) -> (f32, f32) {
    match value {
        1 => (t, s),
        2 => (1.0 - s, t),
        3 => (s, 1.0 - t),
        4 => (1.0 - s, 1.0 - t),
        5 => (1.0 - t, s),
        6 => (t, 1.0 - s),
        7 => (1.0 - t, 1.0 - s),
        _ => (s, t),
    }
}

/// How the height lifts the terrain in a hypothesis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Lift {
    /// `y += 5 · height`: the spec's.
    Five,
    /// `y += 10 · height`.
    Ten,
    /// `y += height`.
    One,
    /// No lift at all.
    Flat,
    /// `gl_Position.y += 5 · height`, after the projection.
    Clip,
}

impl Lift {
    const ALL: [Lift; 5] = [Lift::Five, Lift::Ten, Lift::One, Lift::Flat, Lift::Clip];

    /// The scale of a lift in the patch's space (none after the
    /// projection).
    fn scale(self) -> f32 {
        match self {
            Lift::Five => HEIGHT_SCALE,
            Lift::Ten => 2.0 * HEIGHT_SCALE,
            Lift::One => 1.0,
            Lift::Flat | Lift::Clip => 0.0,
        }
    }
}

/// One hypothesis on the geometry.
struct Geometry {
    lookup: u8,
    lift: Lift,
}

impl Geometry {
    fn kind(&self) -> Kind {
        if self.lookup == 0 && self.lift == Lift::Five {
            Kind::Reference
        } else {
            Kind::Mistake
        }
    }

    fn codes(&self) -> Vec<&'static str> {
        let mut out = Vec::new();
        if self.lookup != 0 {
            out.push("heightmap-read-elsewhere");
        }
        match self.lift {
            Lift::Five => {}
            Lift::Ten => out.push("heights-times-ten"),
            Lift::One => out.push("heights-not-scaled"),
            Lift::Flat => out.push("no-height"),
            Lift::Clip => out.push("height-in-clip-space"),
        }
        out
    }

    fn sentence(&self) -> String {
        let mut parts = Vec::new();
        match self.lift {
            Lift::Five => {}
            Lift::Ten => parts.push("heights scaled ×10 instead of ×5".to_string()),
            Lift::One => parts.push("heights not scaled ×5".to_string()),
            Lift::Flat => parts.push("the heightmap does not lift the terrain".to_string()),
            Lift::Clip => {
                parts.push("the height is added in clip space, after the projection".to_string())
            }
        }
        if self.lookup != 0 {
            parts.push(format!(
                "the heightmap is read {} (gl_TessCoord instead of the interpolated texture \
                 coordinate?)",
                LOOKUP_NAMES[usize::from(self.lookup)]
            ));
        }
        parts.join("; ")
    }
}

/// A captured vertex put back on the patch.
#[derive(Clone, Copy, Debug)]
struct Placed {
    /// Texture coordinates of where it stands.
    st: Vec2,
    /// Its clip position as captured.
    clip: Vec4,
}

/// The window position, in pixels, of a clip position.
fn window(c: Vec4, size: f32) -> Vec2 {
    if c.w.abs() < 1e-12 || !c.is_finite() {
        return Vec2::splat(f32::INFINITY);
    }
    Vec2::new(c.x / c.w, c.y / c.w) * 0.5 * size
}

/// Where a vertex stands on the patch, from its clip position under a
/// lift: in the patch's space through the inverse transform, or (height
/// added in clip space) from the components the lift leaves alone.
fn stand(clip_of: &Mat4, inverse: &Mat4, half: f32, c: Vec4, lift: Lift) -> (f32, f32) {
    let (x, z) = match lift {
        Lift::Five | Lift::Ten | Lift::One | Lift::Flat => {
            let p = *inverse * c;
            if p.w.abs() < 1e-12 {
                return (f32::NAN, f32::NAN);
            }
            (p.x / p.w, p.z / p.w)
        }
        Lift::Clip => {
            // c.x, c.z and c.w are rows 0, 2, 3 of clip_of · (x, 0, z, 1):
            // least squares in x and z.
            let (a, b, d) = (clip_of.x_axis, clip_of.z_axis, clip_of.w_axis);
            let rows = [
                (a.x, b.x, c.x - d.x),
                (a.z, b.z, c.z - d.z),
                (a.w, b.w, c.w - d.w),
            ];
            let (mut aa, mut ab, mut bb, mut ar, mut br) = (0.0, 0.0, 0.0, 0.0, 0.0);
            for (p, q, r) in rows {
                aa += p * p;
                ab += p * q;
                bb += q * q;
                ar += p * r;
                br += q * r;
            }
            let det = aa * bb - ab * ab;
            if det.abs() < 1e-12 {
                return (f32::NAN, f32::NAN);
            }
            ((ar * bb - br * ab) / det, (aa * br - ab * ar) / det)
        }
    };
    ((x + half) / (2.0 * half), (half - z) / (2.0 * half))
}

/// Where a hypothesis puts the vertex standing at `(s, t)`.
fn predict(clip_of: &Mat4, half: f32, map: &TextureData, g: &Geometry, s: f32, t: f32) -> Vec4 {
    let (ls, lt) = lookup(g.lookup, s, t);
    let h = height_at(map, ls, lt);
    let (x, z) = (-half + 2.0 * half * s, half - 2.0 * half * t);
    match g.lift {
        Lift::Clip => {
            *clip_of * Vec4::new(x, 0.0, z, 1.0) + Vec4::new(0.0, HEIGHT_SCALE * h, 0.0, 0.0)
        }
        lift => *clip_of * Vec4::new(x, lift.scale() * h, z, 1.0),
    }
}

/// The share of vertices a hypothesis misplaces, and its vertices put
/// back on the patch.
fn misplaced(
    clip: &[[f32; 4]],
    clip_of: &Mat4,
    half: f32,
    map: &TextureData,
    g: &Geometry,
    size: f32,
) -> (f64, Vec<Placed>) {
    let inverse = clip_of.inverse();
    let mut off = 0usize;
    let placed: Vec<Placed> = clip
        .iter()
        .map(|c| {
            let c = Vec4::from(*c);
            let (s, t) = stand(clip_of, &inverse, half, c, g.lift);
            let inside = (-0.01..=1.01).contains(&s) && (-0.01..=1.01).contains(&t);
            let p = predict(clip_of, half, map, g, s.clamp(0.0, 1.0), t.clamp(0.0, 1.0));
            if !inside || window(p, size).distance(window(c, size)) > VERTEX_PIXELS {
                off += 1;
            }
            Placed {
                st: Vec2::new(s, t),
                clip: c,
            }
        })
        .collect();
    let share = if clip.is_empty() {
        1.0
    } else {
        off as f64 / clip.len() as f64
    };
    (share, placed)
}

fn key(st: Vec2) -> (i32, i32) {
    (
        (st.x * 2048.0).round() as i32,
        (st.y * 2048.0).round() as i32,
    )
}

/// The points of a tessellation, as a set.
fn points(st: impl Iterator<Item = Vec2>) -> HashSet<(i32, i32)> {
    st.map(key).collect()
}

/// Whether two point sets are the same, up to rounding at a cell's edge.
fn same_points(a: &HashSet<(i32, i32)>, b: &HashSet<(i32, i32)>) -> bool {
    let near = |p: &(i32, i32), set: &HashSet<(i32, i32)>| {
        (-1..=1).any(|dx| (-1..=1).any(|dy| set.contains(&(p.0 + dx, p.1 + dy))))
    };
    let missing =
        a.iter().filter(|p| !near(p, b)).count() + b.iter().filter(|p| !near(p, a)).count();
    missing as f64 <= 0.01 * (a.len() + b.len()) as f64
}

/// The heights a per-vertex colour interpolates, and what each pixel of
/// the student's triangles is, for the colour check.
fn colour_hypotheses(
    camera: &Camera<'_>,
    placed: &[Placed],
    g: &Geometry,
    map: &TextureData,
    actual: &Picture,
) -> Result<Vec<Hypothesis>, String> {
    let clip: Vec<[f32; 4]> = placed.iter().map(|p| p.clip.to_array()).collect();
    let size = camera.size;
    let pixels = camera.probe.rasterise(&clip, size, size, Faces::Both)?;
    let read = |st: Vec2| {
        let (s, t) = lookup(g.lookup, st.x.clamp(0.0, 1.0), st.y.clamp(0.0, 1.0));
        height_at(map, s, t)
    };
    let heights: Vec<f32> = placed.iter().map(|p| read(p.st)).collect();
    let back = background();
    let mut per_vertex = Vec::with_capacity(pixels.len());
    let mut per_fragment = Vec::with_capacity(pixels.len());
    let mut lifted = Vec::with_capacity(pixels.len());
    for (p, a) in pixels.iter().zip(actual.rgb()) {
        let Some(p) = p else {
            let e = (!is_background(a)).then_some([back.x, back.y, back.z]);
            per_vertex.push(e);
            per_fragment.push(e);
            lifted.push(e);
            continue;
        };
        let corner = |k: usize| 3 * p.triangle as usize + k;
        let h: f32 = (0..3).map(|k| heights[corner(k)] * p.weights[k]).sum();
        let st = (0..3).fold(Vec2::ZERO, |acc, k| {
            acc + placed[corner(k)].st * p.weights[k]
        });
        per_vertex.push(Some([h; 3]));
        per_fragment.push(Some([read(st); 3]));
        lifted.push(Some([(HEIGHT_SCALE * h).min(1.0); 3]));
    }
    Ok(vec![
        Hypothesis {
            code: "reference",
            kind: Kind::Reference,
            sentence: "coloured by the height".into(),
            expected: per_vertex,
        },
        Hypothesis {
            code: "height-per-fragment",
            kind: Kind::Accepted,
            sentence: "the height colour is read per fragment (accepted)".into(),
            expected: per_fragment,
        },
        Hypothesis {
            code: "colour-lifted-height",
            kind: Kind::Mistake,
            sentence: "the colour is the lifted height (×5), not the heightmap's value".into(),
            expected: lifted,
        },
    ])
}

/// The terrain as the spec draws it: lueur's tessellation at the
/// levels, each corner lifted ×5 and coloured by its height.
fn spec_picture(
    camera: &mut Camera<'_>,
    clip_of: &Mat4,
    half: f32,
    map: &TextureData,
    inner: u32,
    outer: u32,
) -> Result<Option<Picture>, String> {
    let st = camera.tessellation(inner, outer)?;
    let g = Geometry {
        lookup: 0,
        lift: Lift::Five,
    };
    let clip: Vec<[f32; 4]> = st
        .iter()
        .map(|&[s, t]| predict(clip_of, half, map, &g, s, t).to_array())
        .collect();
    let heights: Vec<f32> = st.iter().map(|&[s, t]| height_at(map, s, t)).collect();
    let size = camera.size;
    let pixels = camera.probe.rasterise(&clip, size, size, Faces::Both)?;
    let back = background();
    let rgb = pixels
        .iter()
        .map(|p| match p {
            None => [back.x, back.y, back.z],
            Some(p) => {
                let h: f32 = (0..3)
                    .map(|k| heights[3 * p.triangle as usize + k] * p.weights[k])
                    .sum();
                [h; 3]
            }
        })
        .collect();
    Ok(Picture::new(size, size, rgb).ok())
}

/// Judges E10 in its states.
pub(crate) fn judge_terrain(camera: &mut Camera<'_>) -> Result<Vec<StateFinding>, String> {
    let map = camera.assets.heightmap.clone();
    let mut judged = Vec::new();
    for spec in STATES
        .iter()
        .filter(|s| s.graded.contains(&Requirement::E10))
    {
        judged.push(judge_state(camera, spec, &map)?);
    }
    // The levels are judged over every state: one shader makes them one
    // way, and only states with the two levels apart can tell some ways.
    let seen: Vec<&Levels> = judged.iter().filter_map(|j| j.levels.as_ref()).collect();
    let joint = LEVELS
        .iter()
        .find(|(code, _)| !seen.is_empty() && seen.iter().all(|l| l.matches.contains(code)));
    let fixed = seen.len() > 1 && seen.iter().all(|l| l.key == seen[0].key);
    let levels: Option<(&'static str, &'static str)> = match joint {
        Some(&("reference", _)) => None,
        Some(&(code, sentence)) => Some((code, sentence)),
        None if seen.is_empty() => None,
        None if fixed => Some((
            "tess-levels-fixed",
            "the tessellation levels are fixed: they follow neither TessLevelInner nor \
             TessLevelOuter",
        )),
        None => Some((
            "tess-levels-ignored",
            "the tessellation does not follow TessLevelInner and TessLevelOuter",
        )),
    };
    Ok(judged.into_iter().map(|j| j.finish(levels)).collect())
}

/// The levels' ways a shader may take, each with the sentence that says
/// it; the first is the spec's.
const LEVELS: &[(&str, &str)] = &[
    ("reference", ""),
    (
        "tess-levels-swapped",
        "the tessellation levels are swapped: the inner level follows TessLevelOuter and the \
         outer levels TessLevelInner",
    ),
    (
        "tess-inner-only",
        "the outer levels follow TessLevelInner too",
    ),
    (
        "tess-outer-only",
        "the inner level follows TessLevelOuter too",
    ),
];

/// What a state's vertices say of the levels: the ways they match, and
/// what they are (the triangles and the points), to tell fixed levels.
struct Levels {
    matches: Vec<&'static str>,
    key: (usize, Vec<(i32, i32)>),
}

/// A terrain state as judged apart from the levels.
struct Judged {
    f: StateFinding,
    /// Named mistakes' sentences.
    wrong: Vec<String>,
    /// What differs that nothing explains.
    unexplained: Vec<String>,
    /// Whether a known hypothesis places its vertices.
    placed: bool,
    /// What its vertices say of the levels, if it drew a surface.
    levels: Option<Levels>,
}

impl Judged {
    fn done(f: StateFinding) -> Self {
        Self {
            f,
            wrong: Vec::new(),
            unexplained: Vec::new(),
            placed: true,
            levels: None,
        }
    }

    /// The finding, with the levels' mistake where this state shows it.
    fn finish(mut self, levels: Option<(&'static str, &'static str)>) -> StateFinding {
        if let (Some((code, sentence)), Some(l)) = (levels, &self.levels) {
            if !l.matches.contains(&"reference") {
                self.wrong.push(sentence.to_string());
                self.f.mistakes.push(code);
            }
        }
        let mut f = self.f;
        if !self.wrong.is_empty() || !self.unexplained.is_empty() {
            // A terrain drawn from the image with a detail wrong (a scale,
            // a lookup, the levels, the colour) is partly right; one whose
            // vertices no known mistake places is not.
            f.verdict = if self.placed {
                for_mistakes(&f.mistakes)
            } else {
                Verdict::Fail
            };
            f.sentence = self
                .wrong
                .into_iter()
                .chain(self.unexplained)
                .collect::<Vec<_>>()
                .join("; ");
        }
        f
    }
}

fn judge_state(
    camera: &mut Camera<'_>,
    spec: &StateSpec,
    map: &TextureData,
) -> Result<Judged, String> {
    let mut f = StateFinding::new(spec, spec.name, Requirement::E10);
    let Subject::Terrain { inner, outer } = spec.subject else {
        return Ok(Judged::done(
            f.with(Verdict::NotJudged, "not a terrain state"),
        ));
    };
    let shot = camera.shoot(spec, &super::scene::Shot::AS_IS)?;
    f.pictures.push(("student".into(), shot.actual.clone()));
    let captured = match camera.capture_terrain(spec) {
        Ok(c) => c,
        Err(e) => {
            return Ok(Judged::done(f.with(
                Verdict::Fail,
                format!("its output could not be captured: {e}"),
            )));
        }
    };
    let Some(t) = shot.frame.terrain else {
        return Ok(Judged::done(
            f.with(Verdict::NotJudged, "the terrain is not in the frame"),
        ));
    };
    let clip_of = shot.frame.projection * shot.frame.view * t.model;
    let half = t.terrain.half_size;
    let size = camera.size as f32;
    if captured.clip.is_empty() {
        f.mistakes.push("no-triangle");
        return Ok(Judged::done(f.with(
            Verdict::DrewNothing,
            "the terrain program emits no triangle: tessellation levels of 0, negative or not a \
             number discard the patch",
        )));
    }
    match captured.primitives {
        TessPrimitives::Triangles => {}
        TessPrimitives::Lines => {
            f.mistakes.push("isolines");
            return Ok(Judged::done(f.with(
                Verdict::Fail,
                "the evaluation shader makes isolines: lines, not a surface (the terrain is \
                 layout(quads))",
            )));
        }
        TessPrimitives::Points => {
            f.mistakes.push("point-mode");
            return Ok(Judged::done(f.with(
                Verdict::Fail,
                "the evaluation shader makes points (point_mode), not a surface",
            )));
        }
    }
    // The geometry: which lift and lookup put every vertex where it is.
    let mut tried = Vec::new();
    for lift in Lift::ALL {
        for lookup in 0..8u8 {
            let g = Geometry { lookup, lift };
            let (share, placed) = misplaced(&captured.clip, &clip_of, half, map, &g, size);
            tried.push((g, share, placed));
        }
    }
    let explaining = tried
        .iter()
        .enumerate()
        .filter(|(_, t)| t.1 <= VERTEX_SHARE)
        .min_by(|a, b| {
            (a.1.0.kind() != Kind::Reference)
                .cmp(&(b.1.0.kind() != Kind::Reference))
                .then(a.1.1.total_cmp(&b.1.1))
        })
        .map(|(i, _)| i);
    let mut wrong: Vec<String> = Vec::new();
    let mut unexplained: Vec<String> = Vec::new();
    let geometry_figure;
    let placed;
    let g_used;
    match explaining {
        Some(i) => {
            let (g, share, p) = tried.swap_remove(i);
            geometry_figure = Figure::share("of the vertices misplaced", share, VERTEX_SHARE);
            if g.kind() != Kind::Reference {
                wrong.push(g.sentence());
                f.mistakes.extend(g.codes());
            }
            placed = p;
            g_used = g;
        }
        None => {
            let (g, share, p) = tried.swap_remove(0);
            geometry_figure = Figure::share("of the vertices misplaced", share, VERTEX_SHARE);
            unexplained.push(format!(
                "{:.0} % of the vertices are more than {VERTEX_PIXELS} pixels from where the \
                 heightmap puts them",
                100.0 * share
            ));
            placed = p;
            g_used = g;
        }
    }
    // The tessellation: which of the levels' ways make the points the
    // student's vertices stand on (several, where the levels are equal).
    let theirs = points(placed.iter().map(|p| p.st));
    let triangles = placed.len() / 3;
    let mut matches = Vec::new();
    for &(code, _) in LEVELS {
        let (i, o) = match code {
            "reference" => (inner, outer),
            "tess-levels-swapped" => (outer, inner),
            "tess-inner-only" => (inner, inner),
            _ => (outer, outer),
        };
        let ours = camera.tessellation(i, o)?;
        let ours_set = points(ours.iter().map(|st| Vec2::from(*st)));
        if ours.len() / 3 == triangles && same_points(&theirs, &ours_set) {
            matches.push(code);
        }
    }
    let mut key: Vec<(i32, i32)> = theirs.iter().copied().collect();
    key.sort_unstable();
    let levels = explaining.is_some().then_some(Levels {
        matches,
        key: (triangles, key),
    });
    // The terrain the spec gives, beside the student's, for the teacher.
    if let Some(p) = spec_picture(camera, &clip_of, half, map, inner, outer)? {
        f.pictures.push(("spec".into(), p));
    }
    // The colour, on the student's own triangles.
    let hypotheses = colour_hypotheses(camera, &placed, &g_used, map, &shot.actual)?;
    let outcome = weigh(&shot.actual, hypotheses)?;
    let colour_figure = Figure::pixels(
        outcome
            .explained
            .as_ref()
            .map_or(&outcome.reference, |m| &m.comparison),
    );
    let expected_rgb: Vec<[f32; 3]> = outcome.hypotheses
        [outcome.explained.as_ref().map_or(0, |m| m.index)]
    .expected
    .iter()
    .zip(shot.actual.rgb())
    .map(|(e, a)| e.unwrap_or(*a))
    .collect();
    if let Ok(p) = Picture::new(shot.actual.width(), shot.actual.height(), expected_rgb) {
        f.pictures.push(("expected".into(), p));
    }
    match &outcome.explained {
        Some(m) => {
            let h = &outcome.hypotheses[m.index];
            match h.kind {
                Kind::Accepted => f.accepted.push(h.sentence.clone()),
                Kind::Mistake | Kind::Missing => {
                    wrong.push(h.sentence.clone());
                    f.mistakes.push(h.code);
                }
                Kind::Reference => {}
            }
        }
        None => unexplained.push(format!(
            "its colour {}",
            describe(&shot.actual, &outcome.hypotheses[0].expected)
        )),
    }
    f.figure = Some(if geometry_figure.within && !colour_figure.within {
        colour_figure
    } else {
        geometry_figure
    });
    Ok(Judged {
        f,
        wrong,
        unexplained,
        placed: explaining.is_some(),
        levels,
    })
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

    #[test]
    fn the_lookups_are_the_eight_symmetries_of_the_square() {
        let corners = [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.25, 0.0)];
        let mut images: Vec<Vec<(f32, f32)>> = (0..8)
            .map(|v| corners.iter().map(|&(s, t)| lookup(v, s, t)).collect())
            .collect();
        assert_eq!(images[0], corners);
        images.sort_by(|a, b| a.partial_cmp(b).unwrap());
        images.dedup();
        assert_eq!(images.len(), 8, "all distinct");
    }

    #[test]
    fn a_vertex_is_put_back_where_it_stands_under_either_lift() {
        let camera = lueur_core::Camera::default();
        let clip_of = camera.projection(lueur_core::settings::Projection::Perspective, 100, 100)
            * camera.view();
        let inverse = clip_of.inverse();
        let (s, t, half) = (0.3f32, 0.8f32, 10.0f32);
        let (x, z) = (-half + 2.0 * half * s, half - 2.0 * half * t);
        let lifted = clip_of * Vec4::new(x, 2.5, z, 1.0);
        let (a, b) = stand(&clip_of, &inverse, half, lifted, Lift::Five);
        assert!((a - s).abs() < 1e-4 && (b - t).abs() < 1e-4, "{a} {b}");
        let clipped = clip_of * Vec4::new(x, 0.0, z, 1.0) + Vec4::new(0.0, 2.5, 0.0, 0.0);
        let (a, b) = stand(&clip_of, &inverse, half, clipped, Lift::Clip);
        assert!((a - s).abs() < 1e-4 && (b - t).abs() < 1e-4, "{a} {b}");
        let p: HashSet<(i32, i32)> = points([Vec2::new(0.5, 0.25)].into_iter());
        let q: HashSet<(i32, i32)> = points([Vec2::new(0.50001, 0.25)].into_iter());
        assert!(same_points(&p, &q));
    }
}
