//! The bench's sections, one module each, and the order they run in.

mod budgets;
mod bump;
mod class;
mod density;
mod filtering;
pub mod floor;
mod live;
mod msaa;
mod scaling;
mod specular;
mod srgb;
mod tessellation;
pub mod window;

use clap::ValueEnum;

pub use class::{CLASS_SIZE, LIMITS as CLASS_LIMITS, PROCESSES, WHOLE};
pub use live::VIEWS as LIVE_VIEWS;
pub use tessellation::GRID_VARIANT;

use crate::context::Bench;

/// A section of the bench, as `--only` names it; they run in this order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Part {
    /// The TP's budget states, headless, in both shader modes.
    Budgets,
    /// The budget states in the viewer's window under Xvfb.
    Window,
    /// The budget states against their floor, without and with 4×
    /// multisampling, headless and in the window.
    Floor,
    /// Gouraud vs Phong across mesh density.
    Density,
    /// Phong vs Blinn specular.
    Specular,
    /// Simplified vs tangent-space bump mapping.
    Bump,
    /// Terrain tessellation levels and distance LOD.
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
    /// A generated class graded at 1 and 2 processes.
    Class,
    /// The viewer's live check: a view's verdicts after a save.
    Live,
}

impl Part {
    /// Every section, in the order they run.
    pub fn all() -> &'static [Part] {
        Self::value_variants()
    }

    /// Measures this section and adds its rows to `b`.
    pub fn run(self, b: &mut Bench) -> anyhow::Result<()> {
        match self {
            Self::Budgets => budgets::budgets(b),
            Self::Window => window::window(b),
            Self::Floor => floor::floor(b),
            Self::Density => density::density(b),
            Self::Specular => specular::specular(b),
            Self::Bump => bump::bump(b),
            Self::Tessellation => tessellation::tessellation(b),
            Self::Filtering => filtering::filtering(b),
            Self::Msaa => msaa::msaa(b),
            Self::Srgb => srgb::srgb(b),
            Self::Entities => scaling::entities(b),
            Self::Resolution => scaling::resolution(b),
            Self::Lights => scaling::lights(b),
            Self::Class => class::class(b),
            Self::Live => live::live(b),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_keep_their_names_and_order() {
        let names: Vec<String> = Part::all()
            .iter()
            .filter_map(|p| Some(p.to_possible_value()?.get_name().to_string()))
            .collect();
        assert_eq!(
            names,
            [
                "budgets",
                "window",
                "floor",
                "density",
                "specular",
                "bump",
                "tessellation",
                "filtering",
                "msaa",
                "srgb",
                "entities",
                "resolution",
                "lights",
                "class",
                "live"
            ]
        );
        assert_eq!(Part::from_str("msaa", false), Ok(Part::Msaa));
    }
}
