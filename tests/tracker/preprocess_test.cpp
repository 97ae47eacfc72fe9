#include "tracker/back_projection.hpp"
#include "tracker/cloud_filters.hpp"

#include "rendered_frames.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace armsight::tracker {
namespace {

TEST(BackProjection, IdealFramesLieOnTheRobotAndNotOnTheTable) {
  test::RenderedWorld world("paper_2xr200.yaml", "ideal");
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.2, 0.3, -0.2, 0.0, 0.6, 0.0).finished();
  const FrameSet frames = world.Render(q);
  BackProjectionConfig c;
  c.pixel_stride = 1;
  const WorldCloud cloud = BackProject(frames, c);
  ASSERT_GT(cloud.size(), 2000u);
  // Every point is on some link surface (exact depth): within 1 mm of a posed link mesh.
  const LinkPoses T = ForwardKinematics(world.robot(), q);
  int far = 0;
  for (size_t i = 0; i < cloud.size(); i += 17) {
    double best = 1e9;
    for (size_t l = 0; l < world.robot().links.size(); ++l) {
      const Mesh& m = world.robot().links[l].visual;
      if (m.empty()) continue;
      const Eigen::Vector3d p = T[l].inverse() * cloud.points[i].cast<double>();
      best = std::min(best, (ClosestPointOnMesh(m, p) - p).norm());
    }
    far += best > 1e-3;
    EXPECT_GT(cloud.points[i].z(), 0.01f);
  }
  EXPECT_EQ(far, 0);
}

TEST(BackProjection, BadFramesGiveNoPoints) {
  FrameSet set;
  DepthFrame f;
  f.intrinsics.width = 4;
  f.intrinsics.height = 3;
  f.depth.assign(12, std::numeric_limits<float>::quiet_NaN());
  set.frames.push_back(f);
  f.depth.assign(5, 1.0f);  // wrong size: skipped, not trusted
  set.frames.push_back(f);
  DepthFrame empty;
  set.frames.push_back(empty);
  EXPECT_EQ(BackProject(set, {}).size(), 0u);
  EXPECT_EQ(BackProject(FrameSet{}, {}).size(), 0u);
}

// The depth range, the table and the workspace are tested in float (the per-pixel loop's
// price); the decisions must be those of the config's double bounds, also for the depths one and
// two float steps either side of a bound that no float represents.
TEST(BackProjection, TheCropDecidesAsTheDoubleBoundsDo) {
  BackProjectionConfig wide;
  wide.min_depth_m = 0.01;
  wide.max_depth_m = 5;
  wide.table_clearance_m = -1;  // no table
  wide.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 4));
  std::vector<std::pair<BackProjectionConfig, double>> cases;  // a config and its one binding bound
  BackProjectionConfig c = wide;
  c.min_depth_m = 0.3;
  cases.emplace_back(c, c.min_depth_m);
  c = wide;
  c.max_depth_m = 1.7;
  cases.emplace_back(c, c.max_depth_m);
  c = wide;
  c.table_z_m = 0.4;
  c.table_clearance_m = 0.0333;
  cases.emplace_back(c, c.table_z_m + c.table_clearance_m);
  c = wide;
  c.workspace.max().z() = 0.9;
  cases.emplace_back(c, c.workspace.max().z());
  c = wide;
  c.workspace.min().z() = 0.7;
  cases.emplace_back(c, c.workspace.min().z());
  for (const auto& [config, bound] : cases) {
    ASSERT_NE(static_cast<double>(static_cast<float>(bound)), bound);
    FrameSet set;
    std::vector<float> depths;
    float z = std::nextafter(std::nextafter(static_cast<float>(bound), 0.0f), 0.0f);
    for (int k = 0; k < 5; ++k, z = std::nextafter(z, 10.0f)) {
      depths.push_back(z);
      DepthFrame f;  // a one-pixel camera at the world origin looking along +z: p = (0, 0, z)
      f.intrinsics.width = f.intrinsics.height = 1;
      f.intrinsics.fx = f.intrinsics.fy = 1;
      f.intrinsics.cx = f.intrinsics.cy = 0;
      f.depth = {z};
      set.frames.push_back(f);
    }
    std::vector<float> kept, expected;
    for (const Eigen::Vector3f& p : BackProject(set, config).points) kept.push_back(p.z());
    for (const float zf : depths) {
      const double zd = zf;
      const bool in_range = zd > config.min_depth_m && zd < config.max_depth_m;
      const bool on_table =
          config.table_clearance_m >= 0 && zd < config.table_z_m + config.table_clearance_m;
      if (in_range && !on_table && config.workspace.contains(Eigen::Vector3d(0, 0, zd)))
        expected.push_back(zf);
    }
    EXPECT_EQ(kept, expected) << "bound " << bound;
    EXPECT_TRUE(!expected.empty() && expected.size() < depths.size())
        << "bound " << bound << " does not cut the depths";
  }
}

TEST(BackProjection, SmoothedDepthAveragesTheFourNeighboursWithinTheBand) {
  // 4 x 3, row-major. Column 3 is another surface (5 cm and more behind); (1, 2) has no depth,
  // (2, 2) is NaN.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> z = {1.000f, 1.010f, 1.000f, 1.050f,  //
                                1.010f, 1.000f, 1.015f, 1.080f,  //
                                0.980f, 0.000f, nan,    1.100f};
  const float band = 0.02f;
  // (1, 1): left, right and above within 2 cm; below has no depth.
  EXPECT_FLOAT_EQ(SmoothedDepth(z, 4, 3, 1, 1, band), (1.000f + 1.010f + 1.015f + 1.010f) / 4);
  // (0, 0), a corner: its two neighbours.
  EXPECT_FLOAT_EQ(SmoothedDepth(z, 4, 3, 0, 0, band), (1.000f + 1.010f + 1.010f) / 3);
  // (2, 1): 1.000 left and above; 1.080 right is another surface, below is NaN.
  EXPECT_FLOAT_EQ(SmoothedDepth(z, 4, 3, 2, 1, band), (1.015f + 1.000f + 1.000f) / 3);
  // (3, 0): both neighbours 3 cm and more away: its own depth.
  EXPECT_FLOAT_EQ(SmoothedDepth(z, 4, 3, 3, 0, band), 1.050f);
  // A pixel without depth stays without: 0 for 0 and for NaN.
  EXPECT_EQ(SmoothedDepth(z, 4, 3, 1, 2, band), 0.0f);
  EXPECT_EQ(SmoothedDepth(z, 4, 3, 2, 2, band), 0.0f);
}

TEST(BackProjection, SmoothingAPlaneKeepsItsDepthAndCutsTheNoiseVarianceFivefold) {
  // A fronto-parallel plane at 1.5 m with i.i.d. Gaussian depth noise of 4 mm (the R200's at
  // that range). The five-pixel mean is unbiased there and has variance σ²/5; on pixels three
  // apart in both directions the windows do not overlap, so the samples are independent.
  const int W = 200, H = 150;
  const double sigma = 0.004;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<float> z(static_cast<size_t>(W) * H);
  for (float& d : z) d = static_cast<float>(1.5 + noise(rng));
  double sum = 0, sum2 = 0;
  int n = 0;
  for (int v = 1; v < H - 1; v += 3)
    for (int u = 1; u < W - 1; u += 3) {
      const double e = SmoothedDepth(z, W, H, u, v, 0.05f) - 1.5;
      sum += e;
      sum2 += e * e;
      ++n;
    }
  ASSERT_GT(n, 3000);
  const double mean = sum / n, var = sum2 / n - mean * mean;
  // The mean within 4 standard errors of 0; the variance within 10 % (4 standard errors, sqrt(2/n)
  // each).
  EXPECT_LT(std::abs(mean), 4 * std::sqrt(sigma * sigma / 5 / n));
  EXPECT_NEAR(var / (sigma * sigma / 5), 1.0, 0.10);
}

TEST(BackProjection, SmoothDepthIsTheBackProjectionOfTheSmoothedImage) {
  // Two routes to one cloud: back-projecting with smooth_depth, and back-projecting the image
  // that SmoothedDepth gives pixel by pixel without it. R200 frames of the paper's rig.
  test::RenderedWorld world("paper_2xr200.yaml", "realsense_r200");
  const Eigen::VectorXd q = (Eigen::VectorXd(6) << 0.2, 0.3, -0.2, 0.4, 0.6, 0.0).finished();
  const FrameSet frames = world.Render(q, 0.0, 3);
  BackProjectionConfig c;
  c.pixel_stride = 1;
  // Every point kept either way (the crop judges the pixel's own depth, not the smoothed one).
  c.table_clearance_m = -1;
  c.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-10), Eigen::Vector3d::Constant(10));
  FrameSet pre = frames;
  for (size_t k = 0; k < frames.frames.size(); ++k) {
    const DepthFrame& f = frames.frames[k];
    for (int v = 0; v < f.intrinsics.height; ++v)
      for (int u = 0; u < f.intrinsics.width; ++u)
        pre.frames[k].depth[static_cast<size_t>(v) * f.intrinsics.width + u] =
            SmoothedDepth(f.depth, f.intrinsics.width, f.intrinsics.height, u, v,
                          static_cast<float>(c.smooth_depth_band_m));
  }
  const WorldCloud raw = BackProject(frames, c), b = BackProject(pre, c);
  c.smooth_depth = true;
  const WorldCloud a = BackProject(frames, c);
  ASSERT_GT(a.size(), 10000u);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), raw.size());
  double worst = 0, moved = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, static_cast<double>((a.points[i] - b.points[i]).norm()));
    moved += (a.points[i] - raw.points[i]).norm() / static_cast<double>(a.size());
  }
  EXPECT_LT(worst, 1e-5);  // float rounding: x·z_s against x·z·(z_s / z)
  EXPECT_GT(moved, 1e-3);  // and the smoothing does something: the R200's noise is millimetres
}

TEST(CloudFilters, NormalsFaceTheCameraAndOutliersGo) {
  // A plane z = 0.3 seen from above plus a few far outliers.
  WorldCloud cloud;
  cloud.camera_centres.push_back({0, 0, 2});
  for (int i = 0; i < 60; ++i) {
    for (int j = 0; j < 60; ++j) {
      cloud.points.emplace_back(0.005f * i, 0.005f * j, 0.3f);
      cloud.camera.push_back(0);
    }
  }
  for (int k = 0; k < 5; ++k) {
    cloud.points.emplace_back(0.1f, 0.1f, 0.5f + 0.05f * k);
    cloud.camera.push_back(0);
  }
  CloudFilterConfig c;
  c.voxel_m = 0.01;
  const FilteredCloud out = FilterCloud(cloud, c);
  ASSERT_GT(out.size(), 500u);
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(out.points[i].z(), 0.3f, 1e-5f);  // outliers removed
    EXPECT_GT(out.normals[i].z(), 0.999f);        // towards the camera above
  }
}

}  // namespace
}  // namespace armsight::tracker
