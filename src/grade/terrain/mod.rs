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

mod geometry;

use glam::{Mat4, Vec2};
use lueur_gl::{Faces, TessPrimitives};
use lueur_mesh::TextureData;

use geometry::{
    Geometry, HEIGHT_SCALE, Lift, Placed, VERTEX_PIXELS, VERTEX_SHARE, height_at, lookup,
    misplaced, points, predict, same_points,
};

use super::faults::Kind;
use super::plan::{Requirement, STATES, StateSpec, Subject};
use super::scene::{Camera, background, is_background};
use super::verdict::{Figure, Hypothesis, StateFinding, Verdict, describe, for_mistakes, weigh};
use crate::picture::Picture;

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
                self.f.name(code, sentence);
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
        f.name("no-triangle", "the terrain program emits no triangle");
        return Ok(Judged::done(f.with(
            Verdict::DrewNothing,
            "the terrain program emits no triangle: tessellation levels of 0, negative or not a \
             number discard the patch",
        )));
    }
    match captured.primitives {
        TessPrimitives::Triangles => {}
        TessPrimitives::Lines => {
            f.name(
                "isolines",
                "the evaluation shader makes isolines, not a surface",
            );
            return Ok(Judged::done(f.with(
                Verdict::Fail,
                "the evaluation shader makes isolines: lines, not a surface (the terrain is \
                 layout(quads))",
            )));
        }
        TessPrimitives::Points => {
            f.name(
                "point-mode",
                "the evaluation shader makes points, not a surface",
            );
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
                for (code, said) in g.named() {
                    f.name(code, said);
                }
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
                    f.name(h.code, h.sentence.clone());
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
