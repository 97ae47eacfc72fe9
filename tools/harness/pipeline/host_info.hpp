#pragma once
/// @file Where a run ran (summary.json's provenance "host", "cpu", "threads"; a sweep's rows'
/// host, cpu, render_threads): the machine's name, its CPU model, and the renderer threads
/// llvmpipe may use.

#include <string>

namespace armsight::harness {

/// gethostname(), or "unknown".
std::string HostName();
/// The first "model name" of /proc/cpuinfo, with its core count ("AMD EPYC 7B13 (2 cores)"),
/// or "unknown".
std::string CpuModel();
/// The LP_NUM_THREADS the renderer runs with: the variable's value, or "auto" when unset.
std::string RenderThreads();
/// The llvmpipe threads one of `jobs` parallel runs should get: the cores / jobs, at least 1.
int RenderThreadsPerRun(int jobs);
/// The cores one run may keep busy: LP_NUM_THREADS when it is set to a number (what a sweep
/// gives each of its parallel runs), else the machine's; in [1, 256]. The capture threads
/// and the articulated tracker's `threads` are capped by it, so that `--jobs` runs do not
/// oversubscribe the machine.
int CoresPerRun();
/// The threads one tracker update of a run may use: `wanted` (the articulated tracker's
/// `threads`), at most CoresPerRun().
int TrackerThreadsPerRun(int wanted);

}  // namespace armsight::harness
