// Simulated cameras in threads of their own (as the simulated OpenNI2 device serves them, one
// stream thread per camera): each gives exactly the frames it gives alone.
#include "harness/sim_frame_source.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <thread>

namespace armsight::harness {
namespace {

std::vector<tracker::DepthFrame> FramesOf(const Scenario& s, int camera) {
  SimFrameSource sim(s, {camera});
  std::vector<tracker::DepthFrame> frames;
  while (auto set = sim.Next()) frames.push_back(std::move(set->frames.front()));
  return frames;
}

long PixelsThatDiffer(const std::vector<tracker::DepthFrame>& a, const std::vector<tracker::DepthFrame>& b) {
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

}  // namespace
}  // namespace armsight::harness
