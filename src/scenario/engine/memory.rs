//! The allocator setting the program opts into for the engine's repeated solves.

/// Let the allocator keep freed memory for reuse (glibc): every solve allocates and frees
/// a dozen vectors of 6 × 6 × N numbers (1.15 MB at N = 4000). With glibc's default
/// dynamic thresholds the freed top of the heap is given back to the kernel after each
/// update and the next one page-faults it in again, zeroed: ≈ 3 ms of a 14 ms update
/// (perf of `cargo bench --bench solver -- --update-loop-c0`: page faults and memset 25 %
/// of the samples). Fixed thresholds (no trimming below 256 MiB; mmap only above 32 MiB, glibc's largest)
/// keep those pages in the process; the peak heap is unchanged. Process-wide, so the
/// program opts in (the binary's `main`, the benchmarks), never a library call; does
/// nothing on other platforms.
pub fn keep_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    {
        static ONCE: std::sync::Once = std::sync::Once::new();
        // SAFETY: mallopt only changes two allocator thresholds; it is called once, before
        // this engine allocates anything, and a rejected value leaves glibc's default.
        ONCE.call_once(|| unsafe {
            libc::mallopt(libc::M_TRIM_THRESHOLD, 256 << 20);
            libc::mallopt(libc::M_MMAP_THRESHOLD, 32 << 20);
        });
    }
}
