//! One child process under a wall-clock limit and a memory limit, kept
//! by a watchdog in the parent: it polls the child, reads its resident
//! memory from `/proc/PID/status` (Linux) and kills it past either limit.
//! A limit on the address space (`RLIMIT_AS`) would need `unsafe` here
//! and would refuse llvmpipe's large virtual reservations, which never
//! become memory; what the watchdog holds the child to is the memory it
//! actually uses. Elsewhere than Linux only the time is limited.

use std::io;
use std::process::{Child, Command, ExitStatus};
use std::time::{Duration, Instant};

/// How often the watchdog looks at the child: often enough that memory
/// growing at a few hundred MB/s overshoots the limit by little, rarely
/// enough to cost nothing.
const POLL: Duration = Duration::from_millis(20);

/// The limits of one child.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunLimits {
    /// Wall-clock time.
    pub time: Duration,
    /// Resident memory, bytes.
    pub memory_bytes: u64,
}

/// How a child ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ended {
    /// It exited, or a signal ended it (not the watchdog's).
    Exited(ExitStatus),
    /// The watchdog killed it at the time limit.
    TimedOut,
    /// The watchdog killed it when its resident memory passed the limit.
    OverMemory {
        /// Its resident memory when killed, bytes.
        resident_bytes: u64,
    },
}

/// A child's run.
#[derive(Clone, Copy, Debug)]
pub struct Run {
    /// How it ended.
    pub ended: Ended,
    /// Its wall-clock time.
    pub wall: Duration,
    /// Its peak resident memory as the watchdog last saw it (`VmHWM`),
    /// bytes; `None` where the system does not say.
    pub peak_bytes: Option<u64>,
}

/// What `/proc/PID/status` says of a process's memory, bytes: resident
/// now (`VmRSS`) and at its peak (`VmHWM`).
#[cfg(target_os = "linux")]
fn memory(pid: u32) -> Option<(u64, u64)> {
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let field = |name: &str| {
        status
            .lines()
            .find_map(|l| l.strip_prefix(name))
            .and_then(|rest| {
                rest.trim()
                    .trim_end_matches("kB")
                    .trim()
                    .parse::<u64>()
                    .ok()
            })
            .map(|kib| kib * 1024)
    };
    Some((field("VmRSS:")?, field("VmHWM:")?))
}

#[cfg(not(target_os = "linux"))]
fn memory(_pid: u32) -> Option<(u64, u64)> {
    None
}

/// Kills `child` and reaps it.
fn stop(child: &mut Child) -> io::Result<()> {
    match child.kill() {
        Ok(()) => child.wait().map(|_| ()),
        // It ended between the last look and the kill.
        Err(e) if e.kind() == io::ErrorKind::InvalidInput => child.wait().map(|_| ()),
        Err(e) => Err(e),
    }
}

/// Runs `command` under `limits`; an error only when it cannot be
/// started or waited for.
pub fn run_limited(mut command: Command, limits: &RunLimits) -> io::Result<Run> {
    let started = Instant::now();
    let mut child = command.spawn()?;
    let pid = child.id();
    let mut peak = None;
    loop {
        if let Some(status) = child.try_wait()? {
            return Ok(Run {
                ended: Ended::Exited(status),
                wall: started.elapsed(),
                peak_bytes: peak,
            });
        }
        if let Some((resident, high)) = memory(pid) {
            peak = Some(high.max(peak.unwrap_or(0)));
            if resident > limits.memory_bytes {
                stop(&mut child)?;
                return Ok(Run {
                    ended: Ended::OverMemory {
                        resident_bytes: resident,
                    },
                    wall: started.elapsed(),
                    peak_bytes: peak,
                });
            }
        }
        if started.elapsed() >= limits.time {
            stop(&mut child)?;
            return Ok(Run {
                ended: Ended::TimedOut,
                wall: started.elapsed(),
                peak_bytes: peak,
            });
        }
        std::thread::sleep(POLL);
    }
}

/// How an exit status reads: `exit code 3`, `killed by signal 11 (SIGSEGV)`.
pub fn describe(status: ExitStatus) -> String {
    if let Some(code) = status.code() {
        return format!("exit code {code}");
    }
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt as _;
        if let Some(signal) = status.signal() {
            let name = match signal {
                4 => " (SIGILL)",
                6 => " (SIGABRT)",
                7 => " (SIGBUS)",
                8 => " (SIGFPE)",
                9 => " (SIGKILL)",
                11 => " (SIGSEGV)",
                15 => " (SIGTERM)",
                _ => "",
            };
            return format!("killed by signal {signal}{name}");
        }
    }
    status.to_string()
}

#[cfg(all(test, target_os = "linux"))]
mod tests {
    use super::*;

    fn sh(script: &str) -> Command {
        let mut c = Command::new("sh");
        c.args(["-c", script]);
        c
    }

    const ROOMY: RunLimits = RunLimits {
        time: Duration::from_secs(20),
        memory_bytes: 1 << 30,
    };

    #[test]
    fn an_exit_and_a_crash_are_told_apart() {
        let run = run_limited(sh("exit 3"), &ROOMY).unwrap();
        let Ended::Exited(status) = run.ended else {
            panic!("{:?}", run.ended)
        };
        assert_eq!(describe(status), "exit code 3");
        let run = run_limited(sh("kill -SEGV $$"), &ROOMY).unwrap();
        let Ended::Exited(status) = run.ended else {
            panic!("{:?}", run.ended)
        };
        assert_eq!(describe(status), "killed by signal 11 (SIGSEGV)");
    }

    #[test]
    fn a_child_past_its_time_is_killed_at_the_limit() {
        let limits = RunLimits {
            time: Duration::from_millis(300),
            ..ROOMY
        };
        let run = run_limited(sh("sleep 30"), &limits).unwrap();
        assert_eq!(run.ended, Ended::TimedOut);
        assert!(run.wall >= limits.time, "{:?}", run.wall);
        assert!(run.wall < Duration::from_secs(10), "{:?}", run.wall);
    }

    #[test]
    fn a_child_past_its_memory_is_killed_and_its_peak_is_seen() {
        // A shell growing a string past 64 MiB, doubling it each step.
        let limits = RunLimits {
            memory_bytes: 64 << 20,
            ..ROOMY
        };
        let script = "s=x; while true; do s=\"$s$s\"; done";
        let run = run_limited(sh(script), &limits).unwrap();
        let Ended::OverMemory { resident_bytes } = run.ended else {
            panic!("{:?}", run.ended)
        };
        assert!(resident_bytes > limits.memory_bytes);
        assert!(run.peak_bytes.is_some_and(|p| p >= resident_bytes));
        let quiet = run_limited(sh("exit 0"), &ROOMY).unwrap();
        assert!(matches!(quiet.ended, Ended::Exited(s) if s.success()));
    }
}
