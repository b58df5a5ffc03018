//! The C allocator's settings for batches of short runs (glibc only).
//!
//! A sweep run allocates the same few hundred KiB again and again: the probes of every
//! communication point (a tuning run: 44 values x 2001 rows, 0.7 MB), the FMU instances'
//! buffers, the hook's series. With glibc's defaults a freed block above the dynamic mmap
//! threshold goes back to the kernel, and so does the free top of a thread's heap (trim), so
//! the next run page-faults the same memory in again: 0.7 s of system time per 2376 tuning
//! runs (BENCHMARKS.md, 2026-12-15). A fixed mmap threshold of 32 MiB (glibc's largest) and a
//! trim threshold of 256 MiB keep that memory in the process for the next run; blocks above
//! 32 MiB are still mapped and unmapped.

/// glibc's largest mmap threshold on 64-bit targets (`DEFAULT_MMAP_THRESHOLD_MAX`).
const MMAP_THRESHOLD: i32 = 32 << 20;
/// The free top of a heap kept before it is given back.
const TRIM_THRESHOLD: i32 = 256 << 20;

/// Sets the thresholds; call it before any thread starts. Elsewhere than glibc, nothing.
pub fn configure_for_batches() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: mallopt takes two integers and only changes the allocator's parameters; it is
    // called from `main` before any other thread exists. A refused value (return 0) leaves
    // glibc's default, which is correct, only slower.
    unsafe {
        libc::mallopt(libc::M_MMAP_THRESHOLD, MMAP_THRESHOLD);
        libc::mallopt(libc::M_TRIM_THRESHOLD, TRIM_THRESHOLD);
    }
}
