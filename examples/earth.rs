//! The Earth by day and by night: the day map where the sun shines, the city
//! lights where it does not, blended over the terminator (the course's
//! supplementary exercise 7); the texture slides eastwards, so the sun rises
//! in the east.
//!
//! The scene is `assets/scenes/earth.ron`; every option of the viewer applies
//! (`--headless`, `--keys`, `--split`, `--print-state`…).
//!
//! ```sh
//! cargo run --release --example earth
//! ```

fn main() -> std::process::ExitCode {
    lueur::cli::main(Some("earth.ron"))
}
