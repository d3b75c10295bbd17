//! One measured configuration: the flat record every section produces,
//! that the CSV lists one per line and the tables and the plot select from.

use lueur::stats::FrameStats;

use lueur::picture::Comparison;

use crate::measure::Cost;
use crate::profile::Profile;

/// The part of the bench a row belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Section {
    /// The budget states, uniform-branching shaders (the viewer's default).
    Budget,
    /// The budget states with specialised shaders, against the uniform picture.
    ShaderMode,
    /// A budget state by lueur or by its floor, without or with 4×
    /// multisampling.
    Floor,
    /// A textured budget state with one texture cost taken away, to see
    /// where its time goes.
    Cause,
    /// Gouraud vs Phong across mesh density.
    Density,
    /// Phong vs Blinn specular.
    Specular,
    /// The Blinn exponent that best matches a Phong exponent.
    BlinnMatch,
    /// Simplified vs tangent-space bump mapping.
    Bump,
    /// Terrain tessellation level, uniform and distance LOD.
    Tessellation,
    /// Texture filtering.
    Filtering,
    /// Multisampling.
    Msaa,
    /// sRGB-correct lighting against the course's look.
    Srgb,
    /// Frame cost against the number of entities.
    Entities,
    /// Frame cost against the resolution.
    Resolution,
    /// Frame cost against the number of lights.
    Lights,
    /// A class graded, per submission and whole, by processes.
    Class,
}

impl Section {
    /// Name in the CSV.
    pub fn label(self) -> &'static str {
        match self {
            Self::Budget => "budget",
            Self::ShaderMode => "shader-mode",
            Self::Floor => "floor",
            Self::Cause => "cause",
            Self::Density => "density",
            Self::Specular => "specular",
            Self::BlinnMatch => "blinn-match",
            Self::Bump => "bump",
            Self::Tessellation => "tessellation",
            Self::Filtering => "filtering",
            Self::Msaa => "msaa",
            Self::Srgb => "srgb",
            Self::Entities => "entities",
            Self::Resolution => "resolution",
            Self::Lights => "lights",
            Self::Class => "class",
        }
    }
}

/// One configuration's measurements.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Row {
    /// Section.
    pub section: Option<Section>,
    /// What is drawn (model, textures, state name).
    pub scene: String,
    /// The knob's setting.
    pub variant: String,
    /// The swept value (segments, level, samples, entities, …).
    pub param: f64,
    /// Width × height in pixels.
    pub size: (u32, u32),
    /// Keys that reach the state from the viewer's start.
    pub keys: String,
    /// Headless cost.
    pub cost: Option<Cost>,
    /// The viewer in a window under Xvfb, panel hidden (`--no-hud`).
    pub window: Option<FrameStats>,
    /// The same with the panel shown, as the viewer starts.
    pub window_hud: Option<FrameStats>,
    /// The budget, ms.
    pub budget_ms: Option<f64>,
    /// Error against the ground truth.
    pub error: Option<Comparison>,
    /// The ground truth and the unit of the error.
    pub truth: String,
    /// Triangles drawn or generated.
    pub triangles: Option<u64>,
    /// A second measured value (the matched Blinn exponent, the error in
    /// pixels, the 8-bit steps between shader modes).
    pub value: Option<f64>,
    /// What `value` is.
    pub note: String,
    /// Where the CPU time went, from perf.
    pub profile: Option<Profile>,
    /// The peak resident memory of a process, MiB.
    pub peak_mib: Option<f64>,
}

impl Row {
    /// A row of `section`.
    pub fn new(section: Section, scene: impl Into<String>, variant: impl Into<String>) -> Self {
        Self {
            section: Some(section),
            scene: scene.into(),
            variant: variant.into(),
            ..Self::default()
        }
    }

    /// Median frame time, ms (NaN when not timed).
    pub fn ms(&self) -> f64 {
        self.cost.map_or(f64::NAN, |c| c.frame_ms.median_ms)
    }

    /// RMSE (NaN when not measured).
    pub fn rmse(&self) -> f64 {
        self.error.map_or(f64::NAN, |e| e.error.rmse)
    }
}
