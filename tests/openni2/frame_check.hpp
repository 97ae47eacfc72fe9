#pragma once
// Comparing OpenNI2 frames with the simulator's.
#include "harness/pipeline/sim_frame_source.hpp"
#include "openni2_driver/depth_mm.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace armsight::test {

/// |d - d_sim| <= 0.5 mm on every valid pixel, the same validity (0 / NaN = invalid).
inline void ExpectSameDepthWithinQuantisation(const tracker::DepthFrame& got,
                                              const tracker::DepthFrame& sim) {
  ASSERT_EQ(got.depth.size(), sim.depth.size());
  long mismatched = 0, valid = 0;
  double worst = 0;
  for (size_t i = 0; i < sim.depth.size(); ++i) {
    const bool sim_valid = openni2_driver::DepthToMm(sim.depth[i]) != 0;
    const bool got_valid = got.depth[i] > 0;
    if (sim_valid != got_valid) {
      ++mismatched;
      continue;
    }
    if (!sim_valid) continue;
    ++valid;
    worst = std::max(worst, std::abs(static_cast<double>(got.depth[i]) - sim.depth[i]));
  }
  EXPECT_EQ(mismatched, 0) << got.camera;
  EXPECT_GT(valid, static_cast<long>(sim.depth.size() / 20))
      << got.camera << ": too few valid pixels to compare";
  EXPECT_LE(worst, 0.5e-3 + 1e-7) << got.camera;
}

/// Bit-identical in OpenNI2's 16-bit millimetres.
inline void ExpectSameMillimetres(const tracker::DepthFrame& got, const tracker::DepthFrame& sim) {
  ASSERT_EQ(got.depth.size(), sim.depth.size());
  long differ = 0;
  for (size_t i = 0; i < sim.depth.size(); ++i) {
    const long mm = std::lround(got.depth[i] * 1000.0);
    if (mm != openni2_driver::DepthToMm(sim.depth[i])) ++differ;
  }
  EXPECT_EQ(differ, 0) << got.camera;
}

}  // namespace armsight::test
