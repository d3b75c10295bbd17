//! A stage lit by three spots, drawn twice side by side: OpenGL-style spots
//! on the left (hard edge), Direct3D style on the right (soft edge). `c`/`f`
//! change the cone, `w`/`s` the exponent.
//!
//! The scene is `assets/scenes/spots.ron`; every option of the viewer applies
//! (`--headless`, `--keys`, `--split`, `--print-state`…).
//!
//! ```sh
//! cargo run --release --example spots
//! ```

fn main() -> std::process::ExitCode {
    lueur::cli::main(Some("spots.ron"))
}
