//! 10,000 teapots and cubes in a grid, each with its own transform and
//! material: the per-entity cost of the engine.
//!
//! The scene is `assets/scenes/stress.ron`; every option of the viewer applies
//! (`--headless`, `--keys`, `--split`, `--print-state`…).
//!
//! ```sh
//! cargo run --release --example stress
//! ```

fn main() -> std::process::ExitCode {
    lueur::cli::main(Some("stress.ron"))
}
