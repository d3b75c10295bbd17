//! What the bench measures: the TP's budget states and the sweeps of
//! each section, short or full.

use lueur::assets::MeshDetail;
use lueur_core::settings::TextureFilter;
use lueur_core::settings::{ModelKind, NormalTexture};

use crate::Cli;
use crate::measure::Runs;
use crate::sections::{CLASS_SIZE, LIVE_VIEWS, PROCESSES, Part};

/// Width and height of every budget and knob frame (the TP's window).
pub const SIZE: (u32, u32) = (900, 600);

/// Sub-samples per pixel side of the ground truth.
pub const SUPERSAMPLING: u32 = 4;

/// Segments of the "very dense" meshes of the ground truth.
pub const DENSE: MeshDetail = MeshDetail {
    segments: 1024,
    teapot: 128,
};

/// A TP state with a budget, reached by keys from the viewer's start.
/// The budgets are set against the course's own program (a C++ solution
/// of the TP on the course's skeleton, measured beside lueur in 900×600
/// windows under Xvfb on llvmpipe, medians of the better of two rounds):
/// without multisampling, at most the larger of half its frame with
/// multisampling refused and 1.1 × lueur's floor for the state, measured
/// here in the same place (headless or window); with 4× multisampling,
/// at most half its frame as it ships (4×).
pub struct BudgetState {
    pub name: &'static str,
    pub keys: String,
    /// The course program's frame as it ships (4× multisampling), ms.
    pub course_msaa_ms: f64,
    /// Without multisampling, ms: half the course program's frame, before
    /// the floor raises it ([`BudgetState::budget_with_floor`]).
    pub budget_ms: f64,
    /// With 4× multisampling, ms.
    pub msaa_budget_ms: f64,
}

impl BudgetState {
    /// Whether the floor is the same triangles from the CPU grid rather
    /// than the same meshes with a texel-only shader.
    pub fn is_terrain(&self) -> bool {
        self.name.starts_with("terrain")
    }

    /// The budget without multisampling, given the floor measured in the
    /// same place (headless or window).
    pub fn budget_with_floor(&self, floor_ms: Option<f64>) -> f64 {
        match floor_ms {
            Some(f) => self.budget_ms.max(FLOOR_MARGIN * f),
            None => self.budget_ms,
        }
    }
}

/// How far above its floor a state may be and still meet its budget.
pub const FLOOR_MARGIN: f64 = 1.1;

pub fn budget_states() -> Vec<BudgetState> {
    let level = |n: u32| {
        let ups = vec!["u"; (n - 8) as usize].join(" ");
        format!("9 {ups}").trim().to_string()
    };
    // The course program's frames (ms) with multisampling refused and as
    // it ships (4×), measured in the same run as the table.
    let s = |name, keys: &str, course_ms: f64, course_msaa_ms: f64| BudgetState {
        name,
        keys: keys.to_string(),
        course_msaa_ms,
        budget_ms: course_ms / 2.0,
        msaa_budget_ms: course_msaa_ms / 2.0,
    };
    vec![
        s("Gouraud cube", "p", 2.03, 8.98),
        s("Phong cube", "", 9.64, 17.16),
        s("Phong cube + Earth", "t", 8.96, 17.98),
        s("Phong checker + bubbles", "t t e e", 11.57, 16.18),
        s("Phong checker + bubbles + spots", "t t e e y", 9.03, 20.17),
        s("sphere + spots", "m m y", 7.89, 24.37),
        s("torus Phong + spots", "m y", 13.96, 37.63),
        s("torus Gouraud + spots", "m p y", 4.16, 15.04),
        s("terrain level 8", &level(8), 2.17, 9.64),
        s("terrain level 16", &level(16), 1.97, 11.14),
        s("terrain level 32", &level(32), 3.17, 14.55),
    ]
}

/// Keys that select a model from the cube.
pub fn model_keys(model: ModelKind) -> String {
    vec!["m"; model.index()].join(" ")
}

/// What each section sweeps.
pub struct Plan {
    pub runs: Runs,
    pub densities: Vec<u32>,
    pub exponents: Vec<f32>,
    pub search_steps: usize,
    pub bump_models: Vec<ModelKind>,
    pub maps: Vec<NormalTexture>,
    pub levels: Vec<u32>,
    pub lod_levels: Vec<u32>,
    pub terrain_grid: usize,
    pub filter_scenes: Vec<(&'static str, &'static str, f32)>,
    pub msaa_scenes: Vec<(&'static str, &'static str)>,
    pub samples: Vec<u32>,
    pub entities: Vec<usize>,
    pub resolutions: Vec<(u32, u32)>,
    pub lights: Vec<usize>,
    pub window: bool,
    pub profile: bool,
    /// Rounds of the floor section: each state and variant keeps its
    /// best median, headless and in the window alike (the course
    /// program's figures were taken the same way).
    pub floor_rounds: usize,
    pub only: Vec<Part>,
    /// The bench runs on Mesa's software rasteriser by request, and so
    /// do the class's graders.
    pub software: bool,
    pub quick: bool,
}

impl Plan {
    /// Whether `part` runs: asked for (or nothing asked for), the window
    /// only when it is not skipped, and the class (minutes) and the live
    /// check in a quick run only when asked for.
    pub fn runs(&self, part: Part) -> bool {
        let asked = self.only.contains(&part);
        let long = matches!(part, Part::Class | Part::Live);
        (part != Part::Window || self.window)
            && (!long || !self.quick || asked)
            && (self.only.is_empty() || asked)
    }

    pub fn new(cli: &Cli) -> Self {
        let quick = cli.quick;
        let pick = |full: Vec<u32>, short: Vec<u32>| if quick { short } else { full };
        Self {
            runs: Runs {
                warmup: if quick { 2 } else { 10 },
                frames: if quick { 10 } else { cli.frames.max(1) },
            },
            densities: pick(vec![8, 16, 32, 64, 128, 256], vec![8, 64]),
            exponents: if quick {
                vec![90.0]
            } else {
                vec![10.0, 30.0, 90.0, 300.0, 1000.0]
            },
            search_steps: if quick { 6 } else { 14 },
            bump_models: if quick {
                vec![ModelKind::Sphere]
            } else {
                vec![ModelKind::Cube, ModelKind::Sphere]
            },
            maps: if quick {
                vec![NormalTexture::Bubbles]
            } else {
                NormalTexture::ALL[1..].to_vec()
            },
            levels: pick(vec![1, 2, 4, 8, 16, 32, 64], vec![1, 8, 64]),
            lod_levels: pick(vec![4, 8, 16, 32], vec![16]),
            terrain_grid: if quick { 256 } else { 1024 },
            filter_scenes: if quick {
                vec![("cube + checkerboard", "t t x", 5.0)]
            } else {
                vec![
                    ("cube + checkerboard", "t t x", 5.0),
                    ("sphere + Earth", "m m t x", 5.0),
                    ("far sphere + Earth (scale 1.25)", "m m t x", 1.25),
                    ("far cube + metal (scale 1.25)", "t t t t x", 1.25),
                ]
            },
            msaa_scenes: if quick {
                vec![("Phong cube", "x")]
            } else {
                vec![
                    ("Phong cube", "x"),
                    ("Phong teapot", "m m m x"),
                    ("torus Gouraud + spots", "m p y x"),
                ]
            },
            samples: vec![0, 2, 4, 8],
            entities: if quick {
                vec![1, 100, 10_000]
            } else {
                vec![1, 10, 100, 1_000, 10_000]
            },
            resolutions: if quick {
                vec![(256, 256), (900, 600)]
            } else {
                vec![
                    (256, 256),
                    (512, 512),
                    (900, 600),
                    (1280, 720),
                    (1920, 1080),
                ]
            },
            lights: if quick {
                vec![1, 8]
            } else {
                vec![1, 2, 3, 4, 6, 8]
            },
            window: !cli.no_window && !quick,
            profile: !cli.no_profile && !quick,
            floor_rounds: if quick { 1 } else { 2 },
            only: cli.only.clone(),
            software: cli.software,
            quick,
        }
    }

    /// Progress steps, in the order the sections take them.
    pub fn total(&self) -> u64 {
        let states = budget_states().len();
        let textured = budget_states()
            .iter()
            .filter(|s| s.keys.split_whitespace().any(|k| k == "t"))
            .count();
        let density = 3 * (1 + 2 * self.densities.len());
        let specular = self.exponents.len() * 5;
        let bump = self.bump_models.len() * self.maps.len() * 3;
        let tess = self.levels.len() + self.lod_levels.len();
        let filter = self.filter_scenes.len() * (1 + TextureFilter::ALL.len());
        let msaa = self.msaa_scenes.len() * (1 + self.samples.len());
        Part::all()
            .iter()
            .filter(|&&part| self.runs(part))
            .map(|&part| match part {
                Part::Budgets => 2 * states + 1 + 2 * textured,
                Part::Window => states,
                // Each round, every state, then once more with the window's surface.
                Part::Floor => states * self.floor_rounds * if self.window { 2 } else { 1 },
                Part::Density => density,
                Part::Specular => specular,
                Part::Bump => bump,
                Part::Tessellation => tess,
                Part::Filtering => filter,
                Part::Msaa => msaa,
                Part::Srgb => 2 * states,
                Part::Entities => self.entities.len(),
                Part::Resolution => 2 * self.resolutions.len(),
                Part::Lights => self.lights.len(),
                Part::Class => CLASS_SIZE * PROCESSES.len(),
                Part::Live => LIVE_VIEWS,
            } as u64)
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn budget_keys_reach_the_levels() {
        let states = budget_states();
        let t32 = states
            .iter()
            .find(|s| s.name == "terrain level 32")
            .unwrap();
        assert_eq!(
            t32.keys.split_whitespace().filter(|k| *k == "u").count(),
            24
        );
        assert_eq!(model_keys(ModelKind::Teapot), "m m m");
        let t8 = &states[8];
        assert_eq!(t8.budget_with_floor(Some(1.0)), 1.1);
        assert_eq!(t8.budget_with_floor(Some(0.1)), 1.085);
        // Every state's budget is half the course program's frame, or
        // 1.1 × its floor where that is more.
        let cube = &states[0];
        assert_eq!(cube.budget_with_floor(None), 1.015);
        assert_eq!(cube.budget_with_floor(Some(0.5)), 1.015);
        assert!((cube.budget_with_floor(Some(9.0)) - 9.9).abs() < 1e-12);
        assert_eq!(cube.msaa_budget_ms, 4.49);
    }
}
