//! Replays the fuzz corpus and the kept crash inputs of one target through
//! its check, for the regression tests under `crates/*/tests/` (plain
//! `cargo test`, no fuzzing tools). Every failing file is named.

use std::path::{Path, PathBuf};

/// Runs `check` on every file of `fuzz/corpus/<target>/` and
/// `fuzz/regressions/<target>/` (the latter may be absent) and panics,
/// naming the files, if any check panicked. Also panics if the corpus is
/// empty, so that the test cannot pass without checking anything.
pub fn replay(fuzz_dir: &Path, target: &str, check: fn(&[u8])) {
    let corpus = files(&fuzz_dir.join("corpus").join(target));
    assert!(
        !corpus.is_empty(),
        "the {target} corpus under {} is empty or missing",
        fuzz_dir.display()
    );
    let regressions = files(&fuzz_dir.join("regressions").join(target));
    let mut failed = Vec::new();
    for path in corpus.iter().chain(&regressions) {
        let bytes =
            std::fs::read(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        if std::panic::catch_unwind(|| check(&bytes)).is_err() {
            failed.push(path.display().to_string());
        }
    }
    assert!(
        failed.is_empty(),
        "{} of {} {target} inputs failed their check:\n{}",
        failed.len(),
        corpus.len() + regressions.len(),
        failed.join("\n")
    );
}

/// The files of `dir`, sorted; none when it does not exist.
fn files(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .map(|entry| entry.unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display())))
        .map(|entry| entry.path())
        .filter(|path| path.is_file())
        .collect();
    files.sort();
    files
}
