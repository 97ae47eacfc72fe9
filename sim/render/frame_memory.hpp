#pragma once
/// @file The allocator setting a program that simulates frames should make once, at start.
///
/// Every simulated frame allocates and frees views of a few MB each (depth, normals, labels per
/// exposure sub-view and projector view). glibc serves blocks above its mmap threshold (128 kB
/// at first) with fresh mmap()s and gives freed heap tops back to the kernel, so each frame
/// page-faulted its views in again: measured, more than half of a simulated R200 frame's CPU
/// time (docs/performance.md). KeepFrameMemory() raises the mmap threshold to 32 MiB (glibc's
/// maximum on 64-bit) and the trim threshold to 256 MiB, so freed views are reused. armsight's
/// main() and the benchmarks call it; a library never changes the process's allocator itself.

namespace armsight::sim {

/// Sets glibc's M_MMAP_THRESHOLD and M_TRIM_THRESHOLD (see the file comment). Returns false
/// when the allocator refused (another libc, or a sanitizer's allocator: harmless).
bool KeepFrameMemory();

}  // namespace armsight::sim
