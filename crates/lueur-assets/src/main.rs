//! `lueur-assets`: writes lueur's generated textures, or checks that the
//! committed ones are up to date.
//!
//! ```text
//! cargo run -p lueur-assets --release -- --out assets/textures [--seed N] [--check]
//! ```
//!
//! With `--check` nothing is written: the textures are generated in memory and
//! compared byte for byte with the files in `--out`; the exit status is 1 if
//! any file differs or is missing, and each such file is named on stderr.

#![forbid(unsafe_code)]

use std::fs;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::Parser;

/// Generate lueur's textures, normal maps and heightmap.
#[derive(Parser, Debug)]
#[command(version, about)]
struct Args {
    /// Folder to write the PNG files into (or to check against).
    #[arg(long)]
    out: PathBuf,
    /// Seed of every random choice.
    #[arg(long, default_value_t = lueur_assets::DEFAULT_SEED)]
    seed: u64,
    /// Compare with the files in --out instead of writing them.
    #[arg(long)]
    check: bool,
}

fn main() -> Result<ExitCode> {
    let args = Args::parse();
    let files = lueur_assets::generate_all(args.seed);
    if args.check {
        let mut stale = 0;
        for (name, bytes) in &files {
            let path = args.out.join(name);
            match fs::read(&path) {
                Ok(existing) if existing == *bytes => {}
                Ok(_) => {
                    eprintln!("differs: {}", path.display());
                    stale += 1;
                }
                Err(e) => {
                    eprintln!("missing: {} ({e})", path.display());
                    stale += 1;
                }
            }
        }
        if stale > 0 {
            eprintln!(
                "{stale} of {} files are out of date; regenerate with `cargo run -p lueur-assets --release -- --out {}{}`",
                files.len(),
                args.out.display(),
                if args.seed == lueur_assets::DEFAULT_SEED {
                    String::new()
                } else {
                    format!(" --seed {}", args.seed)
                }
            );
            return Ok(ExitCode::FAILURE);
        }
        println!(
            "{} files in {} are up to date",
            files.len(),
            args.out.display()
        );
    } else {
        fs::create_dir_all(&args.out)
            .with_context(|| format!("creating {}", args.out.display()))?;
        for (name, bytes) in &files {
            let path = args.out.join(name);
            fs::write(&path, bytes).with_context(|| format!("writing {}", path.display()))?;
            println!("{} ({} bytes)", path.display(), bytes.len());
        }
    }
    Ok(ExitCode::SUCCESS)
}
