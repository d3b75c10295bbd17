//! The headless run's time limit (`--time-limit`): a thread that waits
//! for the run to end and, if the limit passes first, says what the run
//! was doing (its [`Activity`]: the program being drawn, the file being
//! read or written) and ends the process with [`TIME_LIMIT_EXIT_CODE`].
//! Nothing else can stop it: the driver cannot be interrupted inside a
//! call, and a student's shader can keep its compiler busy for minutes.

use std::sync::mpsc;
use std::thread::JoinHandle;
use std::time::Duration;

use crate::activity::Activity;

/// The exit status of a run stopped by its time limit, as `timeout(1)`
/// gives: a script can tell it from a mistake (1).
pub const TIME_LIMIT_EXIT_CODE: i32 = 124;

/// The limit of a headless run when `--time-limit` is not given: twice
/// what llvmpipe takes for the largest picture (16384 × 16384, about a
/// minute in a debug build).
pub const DEFAULT_TIME_LIMIT_SECS: f64 = 120.0;

/// The watchdog of one run; dropping it (the run ended) stops it.
pub(crate) struct Watchdog {
    done: Option<mpsc::Sender<()>>,
    thread: Option<JoinHandle<()>>,
}

impl Watchdog {
    /// Watches a run for `limit` (none: nothing to watch); `secs` is the
    /// limit as the user wrote it, for the message.
    pub(crate) fn start(limit: Option<Duration>, secs: f64, activity: Activity) -> Self {
        let Some(limit) = limit else {
            return Self {
                done: None,
                thread: None,
            };
        };
        let (done, wait) = mpsc::channel::<()>();
        let thread = std::thread::spawn(move || {
            // Only the limit passing is a timeout: the run dropping its
            // sender (it ended) disconnects the channel.
            if let Err(mpsc::RecvTimeoutError::Timeout) = wait.recv_timeout(limit) {
                eprintln!(
                    "viewer: error: --time-limit {} s passed while {}; stopped (the driver cannot be interrupted: pass a larger --time-limit, or 0 for none)",
                    crate::script::secs(secs),
                    activity.get()
                );
                std::process::exit(TIME_LIMIT_EXIT_CODE);
            }
        });
        Self {
            done: Some(done),
            thread: Some(thread),
        }
    }
}

impl Drop for Watchdog {
    fn drop(&mut self) {
        drop(self.done.take());
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}
