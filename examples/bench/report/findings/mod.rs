//! The paragraph under the tables: what the measurements show, where a
//! trade is worth it and where not, written from the rows themselves so
//! that a rerun on another machine says what that machine measured.
//!
//! Each section's sentences are written in the module of its theme; this
//! file orders them into the paragraph.

mod budgets;
mod pictures;
mod shading;
mod terrain;

use crate::row::{Row, Section};
use budgets::{budgets, shaders};
use pictures::{filtering, msaa, srgb};
use shading::{bump, density, specular};
use terrain::tessellation;

fn of(rows: &[Row], section: Section) -> impl Iterator<Item = &Row> + '_ {
    rows.iter().filter(move |r| r.section == Some(section))
}

fn pct(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}

/// The paragraph.
pub fn paragraph(
    rows: &[Row],
    floor: Option<f64>,
    per_entity: Option<f64>,
    specialised_default: bool,
) -> String {
    let mut s = String::new();
    density(rows, &mut s);
    specular(rows, &mut s);
    bump(rows, &mut s);
    tessellation(rows, &mut s);
    filtering(rows, &mut s);
    msaa(rows, &mut s);
    srgb(rows, &mut s);
    shaders(rows, &mut s);
    budgets(rows, floor, per_entity, specialised_default, &mut s);
    s
}
