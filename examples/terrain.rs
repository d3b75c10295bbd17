//! The heightmap terrain of Part 3a, lit, on an 8×8 grid of patches whose
//! tessellation levels follow the distance to the eye, without cracks. `i k o
//! l u j` change the levels, `g` shows the triangles.
//!
//! The scene is `assets/scenes/terrain.ron`; every option of the viewer applies
//! (`--headless`, `--keys`, `--split`, `--print-state`…).
//!
//! ```sh
//! cargo run --release --example terrain
//! ```

fn main() -> std::process::ExitCode {
    lueur::cli::main(Some("terrain.ron"))
}
