#include "tracker/worker_pool.hpp"

#include <algorithm>
#include <chrono>

namespace armsight::tracker {

namespace {

constexpr auto kSpin = std::chrono::microseconds(2000);  // how long a thread spins before it sleeps

inline void Pause() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

/// Spins until done() or kSpin has passed; returns done().
template <typename Done>
bool SpinUntil(Done done) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int k = 1; !done(); ++k) {
    Pause();
    if (k % 64 == 0 && std::chrono::steady_clock::now() >= until) return done();
  }
  return true;
}

}  // namespace

struct WorkerPool::Job {
  std::uint64_t generation = 0;
  const std::function<void(int)>* fn = nullptr;
  int tasks = 0;
  std::atomic<int> next{0};      // the next task to take
  std::atomic<int> finished{0};  // tasks done
  std::vector<std::exception_ptr> errors;
};

WorkerPool::WorkerPool(int threads) {
  for (int k = 1; k < threads; ++k) workers_.emplace_back([this] { Worker(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

void WorkerPool::Work(Job& job) {
  for (int t = job.next.fetch_add(1); t < job.tasks; t = job.next.fetch_add(1)) {
    try {
      (*job.fn)(t);
    } catch (...) {
      job.errors[static_cast<size_t>(t)] = std::current_exception();  // each index is one task's
    }
    job.finished.fetch_add(1);
  }
}

void WorkerPool::Worker() {
  std::uint64_t seen = 0;
  for (;;) {
    if (!SpinUntil([&] { return generation_.load() != seen; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      sleepers_.fetch_add(1);
      wake_.wait(lock, [&] { return stop_ || generation_.load() != seen; });
      sleepers_.fetch_sub(1);
      if (stop_) return;
    }
    // Announce the read before making it: Run does not leave (its job dies with it) while
    // busy_ counts a worker that may still hold the job.
    const std::uint64_t announced = generation_.load();
    busy_.fetch_add(1);
    Job* job = job_.load();  // that job, a later one, or none (it is over)
    if (job && job->generation != seen) {
      seen = job->generation;
      Work(*job);
      if (job->finished.load() == job->tasks && caller_asleep_.load()) {
        std::lock_guard<std::mutex> lock(mutex_);
        done_.notify_all();
      }
    } else {
      seen = announced;  // that job is over; wait for the next
    }
    busy_.fetch_sub(1);
  }
}

void WorkerPool::Run(int tasks, const std::function<void(int)>& fn) {
  if (tasks <= 0) return;
  Job job;
  job.fn = &fn;
  job.tasks = tasks;
  job.errors.assign(static_cast<size_t>(tasks), nullptr);
  if (workers_.empty() || tasks == 1) {
    for (int t = 0; t < tasks; ++t) {
      try {
        fn(t);
      } catch (...) { job.errors[static_cast<size_t>(t)] = std::current_exception(); }
    }
  } else {
    job.generation = generation_.load() + 1;
    job_.store(&job);
    generation_.store(job.generation);
    if (sleepers_.load() > 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      wake_.notify_all();
    }
    Work(job);
    if (!SpinUntil([&] { return job.finished.load() == tasks; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      caller_asleep_.store(true);
      done_.wait(lock, [&] { return job.finished.load() == tasks; });
      caller_asleep_.store(false);
    }
    // No worker may take this job from now on; wait for those that may still hold it.
    job_.store(nullptr);
    while (busy_.load() != 0) Pause();
  }
  for (const std::exception_ptr& e : job.errors) {
    if (e) std::rethrow_exception(e);
  }
}

int ChunkCount(const WorkerPool* pool, size_t n) {
  if (!pool || pool->threads() == 1 || n < 2) return 1;
  return static_cast<int>(std::min<size_t>(n, static_cast<size_t>(4 * pool->threads())));
}

}  // namespace armsight::tracker
