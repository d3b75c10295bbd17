//! The bench's budget states draw the pictures they drew before the
//! engine was restructured: each state, rendered by the viewer's headless
//! front door at 900 × 600 without the panel (as the bench's window runs
//! show it), against `tests/references/budget/NAME.png`, rendered by the
//! viewer as it was then and kept byte for byte. Two were redrawn since,
//! for one deliberate change: the specular term now fades in over the last
//! 0.02 of N·L instead of switching on at N·L = 0, which moved 20 and 11
//! grazing pixels of the bump-mapped checker cube; the other lit states
//! moved at most one step on a handful of pixels (lengths are now taken
//! of the vector scaled by its largest component), within the slack. The
//! two cube states were redrawn once more when the back faces of closed
//! meshes seen from outside began to be culled: three silhouette pixels,
//! where a lit back face had won the rasteriser's tie with its front
//! neighbour and shown as a bright speck, now show what lies behind.

use std::process::{Command, Stdio};

use lueur::picture::{Limits, Picture, STEP};

use crate::support::assert_matches_reference;
use crate::viewer_cli::{temp_png, viewer_binary};

/// The budget states of `examples/bench/plan.rs` (`budget_states`): the
/// reference's file name and the keys that reach the state.
const STATES: &[(&str, &str)] = &[
    ("gouraud-cube", "p"),
    ("phong-cube", ""),
    ("phong-cube-earth", "t"),
    ("phong-checker-bubbles", "t t e e"),
    ("phong-checker-bubbles-spots", "t t e e y"),
    ("sphere-spots", "m m y"),
    ("torus-phong-spots", "m y"),
    ("torus-gouraud-spots", "m p y"),
    ("terrain-level-8", "9"),
    ("terrain-level-16", "9 u u u u u u u u"),
    (
        "terrain-level-32",
        "9 u u u u u u u u u u u u u u u u u u u u u u u u",
    ),
];

/// llvmpipe draws these states byte for byte as it did. The slack is one
/// 8-bit step on at most 0.1 % of the pixels, for another Mesa or LLVM
/// version rounding an edge or a highlight the other way; anything a
/// change of the engine moves (a texel, an edge, a light) is more.
fn limits() -> Limits {
    Limits {
        tolerance: 0.5 * STEP,
        max_beyond_fraction: 0.001,
        // Whole steps: under 1.5 is at most one.
        max_error: 1.5 * f64::from(STEP),
        ..Limits::default()
    }
}

#[test]
fn every_budget_state_draws_the_picture_it_drew_before() {
    let (w, h) = (900, 600);
    // The viewers run side by side; each makes its own context.
    let runs: Vec<_> = STATES
        .iter()
        .map(|&(name, keys)| {
            let out = temp_png(&format!("budget-{name}"));
            let child = Command::new(viewer_binary())
                .args(["--headless", "--software", "--no-hud", "--size", "900x600"])
                .args(["--keys", keys, "--out"])
                .arg(&out)
                .stdout(Stdio::null())
                .stderr(Stdio::piped())
                .spawn()
                .expect("the viewer starts");
            (name, keys, out, child)
        })
        .collect();
    for (name, keys, out, child) in runs {
        let result = child.wait_with_output().expect("the viewer runs");
        assert!(
            result.status.success(),
            "`{keys}`: {}",
            String::from_utf8_lossy(&result.stderr)
        );
        let picture = Picture::load(&out).expect("the viewer wrote its PNG");
        let _ = std::fs::remove_file(&out);
        assert_eq!((picture.width(), picture.height()), (w, h), "`{keys}`");
        assert_matches_reference(&format!("budget/{name}"), &picture, &limits());
    }
}
