#include "harness/pipeline/parallel_capture.hpp"

#include "harness/pipeline/host_info.hpp"

#include <algorithm>
#include <string>

namespace armsight::harness {

ParallelCapture::ParallelCapture(const sim::Scene& scene, int threads)
    : slots_(static_cast<size_t>(std::max(1, threads))) {
  for (Slot& s : slots_) s.scene = scene;
  for (size_t k = 1; k < slots_.size(); ++k) workers_.emplace_back([this, k] { Worker(k); });
}

ParallelCapture::~ParallelCapture() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void ParallelCapture::RunSlot(size_t slot) {
  Slot& s = slots_[slot];
  for (size_t i = slot; i < jobs_->size(); i += slots_.size()) {
    try {
      if (!s.renderer) s.renderer = std::make_unique<sim::Renderer>();
      (*jobs_)[i](*s.renderer, s.scene);
    } catch (...) {
      errors_[i] = std::current_exception();  // each index is written by one thread only
    }
  }
}

void ParallelCapture::Worker(size_t slot) {
  std::uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) break;
      seen = generation_;
    }
    RunSlot(slot);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
  slots_[slot].renderer.reset();  // its context goes on the thread it was current on
}

void ParallelCapture::Run(const std::vector<Job>& jobs) {
  jobs_ = &jobs;
  errors_.assign(jobs.size(), nullptr);
  if (!workers_.empty() && jobs.size() > 1) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_ = workers_.size();
      ++generation_;
    }
    wake_.notify_all();
    RunSlot(0);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
  } else {
    RunSlot(0);  // one thread, or one job: here
  }
  jobs_ = nullptr;
  for (const std::exception_ptr& e : errors_) {
    if (e) std::rethrow_exception(e);
  }
}

int CaptureThreads(int cameras) { return std::clamp(CoresPerRun(), 1, std::max(1, cameras)); }

}  // namespace armsight::harness
