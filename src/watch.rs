//! Watches the shader folder and says when to reload: after a change,
//! once the folder has been quiet for a moment, so an editor's
//! save-in-steps (truncate, write, rename) triggers one reload.

use std::path::Path;
use std::sync::mpsc::{Receiver, channel};
use std::time::{Duration, Instant};

use notify::{EventKind, RecursiveMode, Watcher};

/// Quiet time after the last change before reloading.
const DEBOUNCE: Duration = Duration::from_millis(150);

/// A watcher of one folder.
pub struct ShaderWatcher {
    _watcher: notify::RecommendedWatcher,
    changes: Receiver<()>,
    last_change: Option<Instant>,
}

impl ShaderWatcher {
    /// Starts watching `dir`.
    pub fn new(dir: &Path) -> Result<Self, String> {
        let (tx, changes) = channel();
        let mut watcher =
            notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
                if let Ok(e) = event {
                    if matches!(
                        e.kind,
                        EventKind::Create(_) | EventKind::Modify(_) | EventKind::Remove(_)
                    ) {
                        let _ = tx.send(());
                    }
                }
            })
            .map_err(|e| format!("cannot watch {}: {e}", dir.display()))?;
        watcher
            .watch(dir, RecursiveMode::NonRecursive)
            .map_err(|e| format!("cannot watch {}: {e}", dir.display()))?;
        Ok(Self {
            _watcher: watcher,
            changes,
            last_change: None,
        })
    }

    /// True once after a burst of changes has settled.
    pub fn poll(&mut self) -> bool {
        let now = Instant::now();
        while self.changes.try_recv().is_ok() {
            self.last_change = Some(now);
        }
        match self.last_change {
            Some(t) if now.duration_since(t) >= DEBOUNCE => {
                self.last_change = None;
                true
            }
            _ => false,
        }
    }
}
