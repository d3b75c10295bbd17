//! The machine the numbers were measured on: CPU, memory, driver, date,
//! and how busy the machine was while the bench ran.

use std::time::Duration;

use lueur_gl::DriverInfo;

use crate::measure::Runs;

/// Where the numbers were measured.
pub struct Machine {
    /// CPU model.
    pub cpu: String,
    /// Logical cores.
    pub cores: usize,
    /// Memory, GiB.
    pub memory_gib: f64,
    /// GL renderer and version strings.
    pub gl: String,
    /// Kernel release.
    pub kernel: String,
    /// UTC date of the run.
    pub date: String,
    /// Frames per configuration.
    pub runs: Runs,
    /// Wall time of the whole bench.
    pub elapsed: Duration,
    /// One-minute load average before the run.
    pub load_before: f64,
    /// Share of the CPU other processes took during the run.
    pub others: f64,
}

/// The one-minute load average (0 where /proc has none).
pub fn load_average() -> f64 {
    std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse().ok())
        .unwrap_or(0.0)
}

/// CPU time used so far, in clock ticks: by the whole machine, and by
/// this process with its waited-for children (the viewer, perf).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct CpuTicks {
    machine_busy: u64,
    own: u64,
}

impl CpuTicks {
    /// Reads /proc (zeros where it is missing).
    pub fn now() -> Self {
        let stat = std::fs::read_to_string("/proc/stat").unwrap_or_default();
        let machine_busy = stat
            .lines()
            .next()
            .map(|l| {
                // user nice system idle iowait irq softirq steal
                let v: Vec<u64> = l
                    .split_whitespace()
                    .skip(1)
                    .filter_map(|x| x.parse().ok())
                    .collect();
                [0, 1, 2, 5, 6, 7].iter().filter_map(|&i| v.get(i)).sum()
            })
            .unwrap_or(0);
        let me = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
        // Fields after the command name's closing parenthesis; utime,
        // stime, cutime, cstime are the 14th to 17th fields overall.
        let own = me
            .rsplit_once(')')
            .map(|(_, rest)| {
                rest.split_whitespace()
                    .skip(11)
                    .take(4)
                    .filter_map(|x| x.parse::<u64>().ok())
                    .sum()
            })
            .unwrap_or(0);
        Self { machine_busy, own }
    }

    /// Share of the machine's CPU that other processes used between
    /// `start` and `self`, over `secs` seconds on `cores` cores.
    pub fn others_since(self, start: Self, secs: f64, cores: usize) -> f64 {
        const TICKS_PER_SEC: f64 = 100.0;
        let busy = self.machine_busy.saturating_sub(start.machine_busy) as f64;
        let own = self.own.saturating_sub(start.own) as f64;
        ((busy - own) / (secs * TICKS_PER_SEC * cores.max(1) as f64)).clamp(0.0, 1.0)
    }
}

impl Machine {
    /// Reads /proc and the driver's strings.
    pub fn probe(
        driver: &DriverInfo,
        runs: Runs,
        elapsed: Duration,
        load_before: f64,
        cpu_at_start: CpuTicks,
    ) -> Self {
        let read = |p: &str| std::fs::read_to_string(p).unwrap_or_default();
        let cpuinfo = read("/proc/cpuinfo");
        let cpu = cpuinfo
            .lines()
            .find(|l| l.starts_with("model name"))
            .and_then(|l| l.split_once(':'))
            .map_or("unknown CPU".to_string(), |(_, v)| v.trim().to_string());
        let memory_gib = read("/proc/meminfo")
            .lines()
            .find(|l| l.starts_with("MemTotal:"))
            .and_then(|l| l.split_whitespace().nth(1)?.parse::<f64>().ok())
            .map_or(0.0, |kib| kib / 1024.0 / 1024.0);
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let others = CpuTicks::now().others_since(cpu_at_start, elapsed.as_secs_f64(), cores);
        Self {
            cpu,
            cores,
            memory_gib,
            gl: format!("{}, OpenGL {}", driver.renderer, driver.version),
            kernel: read("/proc/sys/kernel/osrelease").trim().to_string(),
            date: jiff::Timestamp::now().strftime("%Y-%m-%d").to_string(),
            runs,
            elapsed,
            load_before,
            others,
        }
    }

    pub fn markdown(&self) -> String {
        format!(
            "- CPU: {} ({} logical cores), {:.0} GiB, Linux {}\n\
             - GL: {}\n\
             - Run: {} (UTC), {} frames timed after {} of warm-up per configuration, \
             the whole bench took {:.1} min; load average {:.2} before it, and other \
             processes took {:.0} % of the CPU while it ran{}\n",
            self.cpu,
            self.cores,
            self.memory_gib,
            self.kernel,
            self.gl,
            self.date,
            self.runs.frames,
            self.runs.warmup,
            self.elapsed.as_secs_f64() / 60.0,
            self.load_before,
            100.0 * self.others,
            if self.others > 0.1 {
                " (**the timings are inflated by that contention: rerun on a quiet machine**)"
            } else {
                ""
            }
        )
    }
}
