//! The allocator the program and its benchmarks use (the engine crate never sets one).

/// The global allocator of the `cempack` binary and its benchmarks: mimalloc.
///
/// Why not the system allocator: one solve allocates a dozen vectors of 6 × 6 × N numbers
/// (1.15 MB each at N = 4000) and its couplings, about 18 MB. glibc's malloc hands them out
/// as fresh 4 KiB pages, and the first touch of each page faults: about 4500 faults in the
/// solve of a fresh process, each zeroing a page. mimalloc backs its arena with transparent
/// huge pages (one fault per 2 MiB) and reuses freed memory across threads, so the same
/// solve takes a few dozen faults (`docs/benchmarks.md`, the solver rows of
/// `scripts/bench-solver-vs-petsc.py`). The library never installs it; a program opts in:
///
/// ```ignore
/// #[global_allocator]
/// static ALLOC: cempack::alloc::ProgramAllocator = cempack::alloc::ProgramAllocator;
/// ```
pub use mimalloc::MiMalloc as ProgramAllocator;
