// PCL's OpenNI2 grabber on the simulated device: depth images as the simulator renders them.
#include "frame_check.hpp"
#include "sim_env.hpp"

#include "harness/pipeline/sim_frame_source.hpp"

#include <pcl/io/openni2_grabber.h>
#include <pcl/io/image_depth.h>
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace armsight {
namespace {

TEST(PclOpenNI2Grabber, ReceivesTheSimulatedDepth) {
  test::UseSimDevice();
  const harness::Scenario s = test::LoadSimScenario();
  harness::SimFrameSource sim(s, {0});
  std::vector<tracker::DepthFrame> want;
  while (auto set = sim.Next()) want.push_back(set->frames.front());

  std::mutex mu;
  std::condition_variable cv;
  std::vector<std::pair<unsigned, std::vector<std::uint16_t>>> got;  // frame id, mm
  int width = 0, height = 0;
  {
    pcl::io::OpenNI2Grabber grabber(test::SimUri("r200_front"));
    std::function<void(const pcl::io::DepthImage::Ptr&)> on_depth =
        [&](const pcl::io::DepthImage::Ptr& d) {
          std::vector<std::uint16_t> mm(d->getWidth() * d->getHeight());
          d->fillDepthImageRaw(d->getWidth(), d->getHeight(), mm.data());
          std::lock_guard<std::mutex> lock(mu);
          width = static_cast<int>(d->getWidth());
          height = static_cast<int>(d->getHeight());
          got.emplace_back(d->getFrameID(), std::move(mm));
          cv.notify_all();
        };
    grabber.registerCallback(on_depth);
    grabber.start();
    std::unique_lock<std::mutex> lock(mu);
    cv.wait_for(lock, std::chrono::duration<double>(test::Allowance(20)),
                [&] { return got.size() >= 3; });
    lock.unlock();
    grabber.stop();
  }
  ASSERT_GE(got.size(), 3u);
  EXPECT_EQ(width, s.cameras[0].intrinsics.width);
  EXPECT_EQ(height, s.cameras[0].intrinsics.height);
  for (const auto& [id, mm] : got) {
    ASSERT_LT(id, want.size());
    long differ = 0;
    for (size_t i = 0; i < mm.size(); ++i)
      differ += mm[i] != openni2_driver::DepthToMm(want[id].depth[i]);
    EXPECT_EQ(differ, 0) << "frame " << id;
  }
}

}  // namespace
}  // namespace armsight
