//! Hang guards that allow for a busy machine. A test that waits for a result (a screen in
//! tmux, a cancelled build) bounds the wait to catch a hang; on a machine whose run queue is
//! many times its cores every thread runs that much slower, so the bound is stretched by the
//! 1-minute run-queue length per core (`/proc/loadavg`), between 1× and 10×. Timings that
//! are themselves the behaviour under test are not stretched.

use std::time::Duration;

/// How many times slower than an idle machine this one runs: the 1-minute run-queue length
/// per available core, clamped to [1, 10] (1 where `/proc/loadavg` cannot be read).
pub fn slowdown() -> f64 {
    let queue = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .unwrap_or(0.0);
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get()) as f64;
    (queue / cores).clamp(1.0, 10.0)
}

/// `idle`, the bound on an idle machine, stretched by [`slowdown`].
pub fn bound(idle: Duration) -> Duration {
    idle.mul_f64(slowdown())
}
