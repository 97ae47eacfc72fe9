// Simulated cameras in threads of their own (as the simulated OpenNI2 device serves them, one
// stream thread per camera; as `run` captures a frame set's cameras,
// harness/pipeline/parallel_capture.hpp): each gives exactly the frames it gives alone.
#include "harness/pipeline/parallel_capture.hpp"
#include "harness/pipeline/sim_frame_source.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>

namespace armsight::harness {
namespace {

std::vector<tracker::DepthFrame> FramesOf(const Scenario& s, int camera) {
  SimFrameSource sim(s, {camera});
  std::vector<tracker::DepthFrame> frames;
  while (auto set = sim.Next()) frames.push_back(std::move(set->frames.front()));
  return frames;
}

long PixelsThatDiffer(const std::vector<tracker::DepthFrame>& a,
                      const std::vector<tracker::DepthFrame>& b) {
  if (a.size() != b.size()) return -1;
  long differ = 0;
  for (size_t k = 0; k < a.size(); ++k) {
    if (a[k].depth.size() != b[k].depth.size()) return -1;
    for (size_t i = 0; i < a[k].depth.size(); ++i) {
      const float x = a[k].depth[i], y = b[k].depth[i];
      if (!(x == y || (std::isnan(x) && std::isnan(y)))) ++differ;
    }
  }
  return differ;
}

TEST(SimThreads, CamerasRenderedInParallelThreadsGiveTheFramesTheyGiveAlone) {
  const Scenario s = LoadScenario(test::PaperScenario(), {"duration_s=0.1"});
  ASSERT_EQ(s.cameras.size(), 2u);
  const std::vector<tracker::DepthFrame> alone0 = FramesOf(s, 0), alone1 = FramesOf(s, 1);
  ASSERT_EQ(alone0.size(), 7u);
  for (int round = 0; round < 3; ++round) {
    std::vector<tracker::DepthFrame> par0, par1;
    std::thread t0([&] { par0 = FramesOf(s, 0); });
    std::thread t1([&] { par1 = FramesOf(s, 1); });
    t0.join();
    t1.join();
    EXPECT_EQ(PixelsThatDiffer(par0, alone0), 0) << "camera 0, round " << round;
    EXPECT_EQ(PixelsThatDiffer(par1, alone1), 0) << "camera 1, round " << round;
  }
}

TEST(SimThreads, AFrameSetsCamerasCapturedOnTwoThreadsAreTheOneThreadFrames) {
  const Scenario s = LoadScenario(test::PaperScenario(), {"duration_s=0.1"});
  auto sets = [&](int threads) {
    SimFrameSource sim(s);
    sim.SetCaptureThreads(threads);
    std::vector<tracker::DepthFrame> frames[2];
    while (auto set = sim.Next()) {
      EXPECT_EQ(set->frames.size(), 2u);
      for (size_t c = 0; c < set->frames.size() && c < 2; ++c)
        frames[c].push_back(std::move(set->frames[c]));
    }
    return std::make_pair(frames[0], frames[1]);
  };
  const auto one = sets(1), two = sets(2);
  ASSERT_EQ(one.first.size(), 7u);
  EXPECT_EQ(PixelsThatDiffer(one.first, two.first), 0);
  EXPECT_EQ(PixelsThatDiffer(one.second, two.second), 0);
  // And the same as each camera served alone.
  EXPECT_EQ(PixelsThatDiffer(one.second, FramesOf(s, 1)), 0);
}

TEST(ParallelCapture, RunsEveryJobOnceOnItsThreadAndRethrowsTheFirstFailure) {
  ParallelCapture capture(sim::Scene{}, 2);
  ASSERT_EQ(capture.threads(), 2);
  for (int round = 0; round < 3; ++round) {
    std::atomic<int> ran[5] = {0, 0, 0, 0, 0};
    std::thread::id on[5];
    std::vector<ParallelCapture::Job> jobs;
    for (int i = 0; i < 5; ++i) {
      jobs.push_back([&, i](sim::Renderer&, sim::Scene&) {
        ++ran[i];
        on[i] = std::this_thread::get_id();
        if (i == 1 || i == 4) throw std::runtime_error("job " + std::to_string(i));
      });
    }
    try {
      capture.Run(jobs);
      ADD_FAILURE() << "no exception";
    } catch (const std::runtime_error& e) { EXPECT_STREQ(e.what(), "job 1"); }
    for (int i = 0; i < 5; ++i) EXPECT_EQ(ran[i].load(), 1) << "job " << i;
    EXPECT_EQ(on[0], std::this_thread::get_id());  // thread 0 is the caller
    EXPECT_EQ(on[2], on[0]);
    EXPECT_EQ(on[4], on[0]);
    EXPECT_NE(on[1], on[0]);
    EXPECT_EQ(on[3], on[1]);
  }
}

}  // namespace
}  // namespace armsight::harness
