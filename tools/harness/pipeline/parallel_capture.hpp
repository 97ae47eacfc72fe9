#pragma once
/// @file The cameras of one frame set captured side by side: each thread owns a renderer (an
/// OSMesa context is current on one thread at a time) and its own copy of the scene, which the
/// jobs pose. A camera's frame depends only on its own seed and time, so the bytes are the ones
/// one thread would give.

#include "sim/render/renderer.hpp"
#include "sim/render/scene.hpp"

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace armsight::harness {

class ParallelCapture {
 public:
  using Job = std::function<void(sim::Renderer& renderer, sim::Scene& scene)>;

  /// `threads` (at least 1) includes the calling one; each starts with a copy of `scene`.
  ParallelCapture(const sim::Scene& scene, int threads);
  ~ParallelCapture();
  ParallelCapture(const ParallelCapture&) = delete;
  ParallelCapture& operator=(const ParallelCapture&) = delete;

  int threads() const { return static_cast<int>(slots_.size()); }

  /// Runs every job once, job i on thread i mod threads() (the caller's own thread is thread 0),
  /// and returns when all are done. The first failed job's exception (by index) is rethrown.
  void Run(const std::vector<Job>& jobs);

 private:
  struct Slot {
    std::unique_ptr<sim::Renderer> renderer;  // made on the slot's own thread
    sim::Scene scene;
  };
  void RunSlot(size_t slot);
  void Worker(size_t slot);

  std::vector<Slot> slots_;
  std::vector<std::thread> workers_;  // slots 1..
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::uint64_t generation_ = 0;
  size_t pending_ = 0;
  bool stop_ = false;
  const std::vector<Job>* jobs_ = nullptr;
  std::vector<std::exception_ptr> errors_;
};

/// The capture threads one run uses: LP_NUM_THREADS when set (the bound a sweep gives each of
/// its parallel runs, armsight sweep), else the machine's cores; at least 1, at most `cameras`.
int CaptureThreads(int cameras);

}  // namespace armsight::harness
