//! Every mesh lueur generates, in seven materials, some with colour and
//! normal textures, under the course's three lights.
//!
//! The scene is `assets/scenes/gallery.ron`; every option of the viewer applies
//! (`--headless`, `--keys`, `--split`, `--print-state`…).
//!
//! ```sh
//! cargo run --release --example gallery
//! ```

fn main() -> std::process::ExitCode {
    lueur::cli::main(Some("gallery.ron"))
}
