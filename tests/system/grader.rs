//! The grader (`lueur::grade`) on course-format shader folders.

use std::sync::Arc;

use lueur::grade::faults::Kind;
use lueur::grade::plan::Requirement;
use lueur::grade::{GradeOptions, discernment, switches};

use crate::support::*;

const SIZE: u32 = 128;

#[test]
fn every_mistake_of_the_reference_shows_in_a_state_of_its_requirement() {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let table = discernment(Arc::clone(&ctx.gl), &options).expect("the states draw");
    let mut unseen = Vec::new();
    for d in &table {
        println!(
            "{:?} {} {:?}: {:?} beyond {:.1} % mean {:.2}",
            d.knob,
            d.value,
            d.kind,
            d.state,
            100.0 * d.beyond,
            d.mean_steps
        );
        if matches!(d.kind, Kind::Mistake | Kind::Missing) && !d.told() {
            unseen.push(format!("{:?} {}", d.knob, d.value));
        }
    }
    assert!(unseen.is_empty(), "no state shows {unseen:?}");
}

#[test]
fn every_state_shows_its_requirement_s_switch() {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let all = switches(Arc::clone(&ctx.gl), &options).expect("the states draw");
    for s in &all {
        println!(
            "{} {}: {:.1} %",
            s.state,
            s.requirement.label(),
            100.0 * s.changed
        );
    }
    for s in &all {
        // A spot or a bump the student's switch must visibly change in
        // each state, or a right shader would read as "not implemented";
        // the highlight's model is judged over all the program's states,
        // and the cube's small highlights move a few per cent.
        let least = if s.requirement == Requirement::E3 {
            0.03
        } else {
            0.05
        };
        assert!(
            s.changed > least,
            "{}: {} barely changes the picture ({:.1} % of the pixels)",
            s.state,
            s.requirement.label(),
            100.0 * s.changed
        );
    }
}
