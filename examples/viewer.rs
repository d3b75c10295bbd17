//! The lueur viewer: the TP scene (a model lit by three coloured lights)
//! with every command of Appendix A. `--help` lists the options,
//! `--help-keys` the keys, `--scene FILE` shows a scene file instead and
//! `--obj FILE` a model of your own.
//!
//! ```sh
//! cargo run --release --example viewer
//! cargo run --release --example viewer -- --headless --keys "m m p r" --out shot.png --print-state
//! ```

fn main() -> std::process::ExitCode {
    lueur::cli::main(None)
}
