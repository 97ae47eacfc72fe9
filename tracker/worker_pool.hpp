#pragma once
/// @file A small fixed pool of threads for one tracker's update (ArticulatedConfig::threads):
/// Run(tasks, fn) calls fn(0), ..., fn(tasks - 1), each exactly once, on the pool's threads and
/// the calling one, and returns when all are done. Which thread runs a task is not fixed, so a
/// task must write only its own outputs; callers that want the same bytes for every thread
/// count combine those outputs afterwards in task order (articulated_solver.cpp).
///
/// An update calls Run some fifty times, a few hundred microseconds apart: the threads wait for
/// work and for each other by spinning for a while before they sleep, so that a hand-over
/// costs no system call while the update runs (in a virtual machine a system call can cost
/// more than the wait).

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace armsight::tracker {

class WorkerPool {
 public:
  /// `threads` counts the calling thread: 1 starts none and Run calls fn in order, here.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  /// Runs fn(t) for t in [0, tasks) and returns when all are done; the first failed task's
  /// exception (by index) is rethrown. Not reentrant: one Run at a time, and fn must not Run.
  void Run(int tasks, const std::function<void(int)>& fn);

 private:
  struct Job;
  static void Work(Job& job);  // takes the job's tasks until none is left
  void Worker();

  std::vector<std::thread> workers_;
  std::atomic<std::uint64_t> generation_{0};  // the current job's number
  std::atomic<Job*> job_{nullptr};            // the current job (on Run's stack), or none
  std::atomic<int> busy_{0};                  // workers that may be reading *job_
  std::atomic<int> sleepers_{0};              // workers asleep on wake_
  std::atomic<bool> caller_asleep_{false};    // Run asleep on done_
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  bool stop_ = false;  // guarded by mutex_
};

/// Splits [0, n) into `chunks` contiguous ranges of nearly equal size: chunk c is
/// [ChunkBegin(n, chunks, c), ChunkBegin(n, chunks, c + 1)).
inline size_t ChunkBegin(size_t n, int chunks, int c) {
  return n * static_cast<size_t>(c) / static_cast<size_t>(chunks);
}

/// How many chunks ForChunks splits n items into: 1 without a pool (or with one thread, or
/// n < 2), else a few per thread (tasks of uneven cost balance out), at most n.
int ChunkCount(const WorkerPool* pool, size_t n);

/// fn(begin, end, chunk) for chunk in [0, ChunkCount(pool, n)), over the ranges ChunkBegin
/// gives, on the pool's threads; with one chunk, fn(0, n, 0) here, called directly (the
/// default one-thread update pays no std::function call: its loops inline into the caller).
template <class Fn>
void ForChunks(WorkerPool* pool, size_t n, const Fn& fn) {
  const int chunks = ChunkCount(pool, n);
  if (chunks == 1) {
    fn(size_t{0}, n, 0);
    return;
  }
  pool->Run(chunks, [&](int c) { fn(ChunkBegin(n, chunks, c), ChunkBegin(n, chunks, c + 1), c); });
}

}  // namespace armsight::tracker
