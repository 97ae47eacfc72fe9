// Projective association (tracker/observation.hpp, Observation::ProjectiveMatch) against a
// brute-force oracle on synthetic depth images of a known tilted plane: the oracle searches
// every pixel of every camera for the one whose centre is nearest p's projection, and takes the
// partner from the analytic ray-plane intersection (not from the depth image). Seeded points in
// front of, on and behind the plane, outside the images, behind the cameras, back-facing, and
// on pixels without depth (0 and NaN); one camera distorted.
#include "tracker/observation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include <cmath>
#include <limits>
#include <random>

namespace armsight::tracker {
namespace {

// The world plane n·x = c: tilted, about 1.2 m from both cameras.
const Eigen::Vector3d kPlaneN = Eigen::Vector3d(0.2, -0.1, 1.0).normalized();
constexpr double kPlaneC = 0.05;

/// Where the centre ray of pixel (u, v) meets the plane (world), or NaN when it does not ahead.
Eigen::Vector3d RayPlane(const DepthFrame& f, double u, double v) {
  const Eigen::Vector3d o = f.T_world_camera.translation();
  const Eigen::Vector3d ray =
      f.T_world_camera.linear() * Unproject(f.intrinsics, u, v, 1.0);  // z_camera = 1
  const double t = (kPlaneC - kPlaneN.dot(o)) / kPlaneN.dot(ray);
  return t > 0 ? Eigen::Vector3d(o + t * ray)
               : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
}

/// A small camera looking down at the plane from `eye`; its depth image is the plane, with a
/// block of zeros and a block of NaNs.
DepthFrame PlaneCamera(const std::string& name, const Eigen::Vector3d& eye,
                       const Distortion& dist) {
  DepthFrame f;
  f.camera = name;
  f.intrinsics.width = 80;
  f.intrinsics.height = 60;
  f.intrinsics.fx = f.intrinsics.fy = 70;
  f.intrinsics.cx = 39.5;
  f.intrinsics.cy = 29.5;
  f.intrinsics.distortion = dist;
  f.T_world_camera = LookAt(eye, Eigen::Vector3d(0, 0, 0));
  f.depth.assign(80 * 60, 0.0f);
  for (int v = 0; v < 60; ++v) {
    for (int u = 0; u < 80; ++u) {
      const Eigen::Vector3d x = RayPlane(f, u, v);
      float& d = f.depth[static_cast<size_t>(v) * 80 + u];
      d = static_cast<float>((f.T_world_camera.inverse() * x).z());
      if (u >= 10 && u < 20 && v >= 10 && v < 20) d = 0.0f;
      if (u >= 50 && u < 60 && v >= 30 && v < 40) d = std::numeric_limits<float>::quiet_NaN();
    }
  }
  return f;
}

using Match = Observation::Match;

/// The oracle for one camera: the pixel nearest p's projection by exhaustive search; its
/// partner on the plane; the same rules as documented in observation.hpp.
Match OracleOneCamera(const DepthFrame& f, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                      double margin, double max_distance, Eigen::Vector3d& partner) {
  const Eigen::Vector3d centre = f.T_world_camera.translation();
  if (n.dot(centre - p) <= 0) return Match::kUnknown;  // back-facing
  const Eigen::Vector3d pc = f.T_world_camera.inverse() * p;
  if (pc.z() <= 0) return Match::kUnknown;  // behind the camera
  const Eigen::Vector2d uv = Project(f.intrinsics, pc);
  int best_u = -1, best_v = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int v = 0; v < f.intrinsics.height; ++v) {
    for (int u = 0; u < f.intrinsics.width; ++u) {
      const double d = (uv - Eigen::Vector2d(u, v)).cwiseAbs().maxCoeff();
      if (d < best) best = d, best_u = u, best_v = v;
    }
  }
  if (best > 0.5) return Match::kUnknown;  // outside the image
  const float z = f.depth[static_cast<size_t>(best_v) * f.intrinsics.width + best_u];
  if (!(z > 0) || !std::isfinite(z)) return Match::kUnknown;  // no depth
  const Eigen::Vector3d q = RayPlane(f, best_u, best_v);
  if ((f.T_world_camera.inverse() * q).z() < pc.z() - margin) return Match::kUnknown;  // hidden
  partner = q;
  return (q - p).norm() <= max_distance ? Match::kMatched : Match::kMissed;
}

Match Oracle(const FrameSet& set, const Eigen::Vector3d& p, const Eigen::Vector3d& n, double margin,
             double max_distance, Eigen::Vector3d& partner) {
  Match result = Match::kUnknown;
  for (const DepthFrame& f : set.frames) {
    Eigen::Vector3d q;
    const Match m = OracleOneCamera(f, p, n, margin, max_distance, q);
    if (m == Match::kMatched) {
      partner = q;
      return m;
    }
    if (m == Match::kMissed) result = m;
  }
  return result;
}

TEST(ProjectiveMatch, AgreesWithABruteForceReprojectionOracle) {
  FrameSet set;
  set.frames.push_back(PlaneCamera("a", Eigen::Vector3d(0.3, -0.9, 0.9), Distortion{}));
  Distortion mild;
  mild.k1 = 0.08;
  mild.k2 = -0.02;
  mild.p1 = 0.001;
  set.frames.push_back(PlaneCamera("b", Eigen::Vector3d(-0.8, 0.2, 1.0), mild));
  const Observation obs(set, ArticulatedConfig{});
  const float margin = 0.02f, max_distance = 0.03f;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), off(-0.08, 0.08);
  int counts[3] = {0, 0, 0};
  int hidden = 0, no_depth = 0, outside = 0, behind = 0, back_facing = 0;
  double worst_partner = 0;
  for (int k = 0; k < 4000; ++k) {
    // A point on the plane (within 0.8 m of the origin), moved off it along its normal by up to
    // 8 cm: in front (matched or missed), behind (hidden), with a random normal.
    Eigen::Vector3d x(0.8 * u(rng), 0.8 * u(rng), 0);
    x.z() = (kPlaneC - kPlaneN.x() * x.x() - kPlaneN.y() * x.y()) / kPlaneN.z();
    Eigen::Vector3d p = x + off(rng) * kPlaneN;
    if (k % 10 == 0) p += Eigen::Vector3d(0, 0, 2.5);  // above both cameras: behind them or outside
    if (k % 10 == 1) p = Eigen::Vector3d(3 * u(rng), 3 * u(rng), 0.2);  // mostly outside the images
    const Eigen::Vector3d n = Eigen::Vector3d(u(rng), u(rng), u(rng) + 0.3).normalized();
    Eigen::Vector3f partner(0, 0, 0);
    const Match got =
        obs.ProjectiveMatch(p.cast<float>(), n.cast<float>(), margin, max_distance, partner);
    Eigen::Vector3d expected_partner = Eigen::Vector3d::Zero();
    const Match want = Oracle(set, p, n, margin, max_distance, expected_partner);
    ASSERT_EQ(static_cast<int>(got), static_cast<int>(want))
        << "point " << k << " (" << p.transpose() << ")";
    ++counts[static_cast<int>(got)];
    if (got == Match::kMatched) {
      worst_partner = std::max(worst_partner, (partner.cast<double>() - expected_partner).norm());
    }
    // Tally which rule decided, per camera (the oracle's view), to show each case is exercised.
    for (const DepthFrame& f : set.frames) {
      const Eigen::Vector3d pc = f.T_world_camera.inverse() * p;
      if (n.dot(f.T_world_camera.translation() - p) <= 0) {
        ++back_facing;
        continue;
      }
      if (pc.z() <= 0) {
        ++behind;
        continue;
      }
      const Eigen::Vector2d uv = Project(f.intrinsics, pc);
      const long iu = std::lround(uv.x()), iv = std::lround(uv.y());
      if (iu < 0 || iv < 0 || iu >= f.intrinsics.width || iv >= f.intrinsics.height) {
        ++outside;
        continue;
      }
      const float z = f.depth[static_cast<size_t>(iv) * f.intrinsics.width + iu];
      if (!(z > 0) || !std::isfinite(z)) {
        ++no_depth;
        continue;
      }
      if (z < pc.z() - margin) ++hidden;
    }
  }
  // Every outcome and every rule occurs often enough to matter.
  EXPECT_GT(counts[static_cast<int>(Match::kMatched)], 300);
  EXPECT_GT(counts[static_cast<int>(Match::kMissed)], 500);
  EXPECT_GT(counts[static_cast<int>(Match::kUnknown)], 500);
  EXPECT_GT(hidden, 200);
  EXPECT_GT(no_depth, 50);
  EXPECT_GT(outside, 200);
  EXPECT_GT(behind, 100);
  EXPECT_GT(back_facing, 500);
  // Measured (4000 points): 394 matched, 769 missed, 2837 unknown; per camera 1233 hidden, 156
  // without depth, 1469 outside, 363 behind, 3210 back-facing. The partner is the plane point
  // of p's pixel: measured within 2.5e-7 m (float depth and arithmetic); the neighbouring
  // pixel's is about 19 mm away.
  EXPECT_LT(worst_partner, 2.5e-6);
}

TEST(Observation, ThinBalancedGivesEveryGroupAnEqualShareByWaterFilling) {
  FrameSet set;
  set.frames.push_back(PlaneCamera("a", Eigen::Vector3d(0.3, -0.9, 0.9), Distortion{}));
  Observation obs(set, ArticulatedConfig{});
  const std::vector<Eigen::Vector3f> before = obs.points();
  const size_t n = before.size();
  ASSERT_GT(n, 500u);
  // Groups by index: 10 points, 100 points, the rest; a budget of 160 gives 10 (all), then
  // min(100, 150/2 = 75) = 75, then the 75 left.
  std::vector<int> group(n, 2);
  for (size_t k = 0; k < 110; ++k) group[k] = k < 10 ? 0 : 1;
  obs.ThinBalanced(160, group);
  ASSERT_EQ(obs.size(), 160u);
  ASSERT_EQ(obs.viewpoints().size(), 160u);
  int count[3] = {0, 0, 0};
  size_t last = 0;
  for (size_t i = 0; i < obs.size(); ++i) {
    const auto it =
        std::find(before.begin() + static_cast<long>(last), before.end(), obs.points()[i]);
    ASSERT_NE(it, before.end()) << "point " << i << " is not an original point, or out of order";
    last = static_cast<size_t>(it - before.begin());
    ++count[group[last]];
  }
  EXPECT_EQ(count[0], 10);
  EXPECT_EQ(count[1], 75);
  EXPECT_EQ(count[2], 75);
  // A proportional group keeps its share of the cloud: with group 2 proportional (n - 110 of
  // n points), it keeps (n - 110) x 160 / n and the other two share the rest.
  Observation again(set, ArticulatedConfig{});
  again.ThinBalanced(160, group, 2);
  const size_t share = (n - 110) * 160 / n, rest = 160 - share;
  EXPECT_EQ(again.size(), share + std::min<size_t>(10, rest / 2) +
                              std::min<size_t>(100, rest - std::min<size_t>(10, rest / 2)));
  // A budget at or above the size keeps everything; a wrong group list is refused.
  obs.ThinBalanced(1000, std::vector<int>(obs.size(), 0));
  EXPECT_EQ(obs.size(), 160u);
  try {
    obs.ThinBalanced(10, std::vector<int>(3, 0));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "Observation::ThinBalanced: 3 groups for 160 points");
  }
}

TEST(ProjectiveMatch, WithSmoothDepthThePartnerTakesTheSmoothedDepth) {
  // One pixel of a plane 5 mm too deep: the raw partner is 5 mm (of depth) further along the
  // ray, the smoothed one (itself and four exact neighbours) a fifth of that.
  FrameSet set;
  set.frames.push_back(PlaneCamera("a", Eigen::Vector3d(0.3, -0.9, 0.9), Distortion{}));
  DepthFrame& f = set.frames[0];
  const size_t i = static_cast<size_t>(30) * f.intrinsics.width + 40;
  const float z0 = f.depth[i];
  f.depth[i] = z0 + 0.005f;
  const Eigen::Vector3d x = RayPlane(f, 40, 30);
  const Eigen::Vector3f n = (f.T_world_camera.translation() - x).normalized().cast<float>();
  const double to_z =
      (x - f.T_world_camera.translation()).norm() / z0;  // m along the ray per m of depth
  Eigen::Vector3f partner;
  const Observation raw(set, ArticulatedConfig{});
  ASSERT_EQ(raw.ProjectiveMatch(x.cast<float>(), n, 0.02f, 0.03f, partner), Match::kMatched);
  EXPECT_NEAR((partner.cast<double>() - x).norm(), 0.005 * to_z, 2e-6);
  ArticulatedConfig config;
  config.back_projection.smooth_depth = true;
  const Observation smoothed(set, config);
  ASSERT_EQ(smoothed.ProjectiveMatch(x.cast<float>(), n, 0.02f, 0.03f, partner), Match::kMatched);
  // To 0.1 mm: on this tilted plane the depth is not linear across pixels of 1.7 cm.
  EXPECT_NEAR((partner.cast<double>() - x).norm(), 0.001 * to_z, 1e-4);
}

TEST(ProjectiveMatch, CamerasOfTheWrongSizeAreIgnored) {
  FrameSet set;
  set.frames.push_back(PlaneCamera("a", Eigen::Vector3d(0.3, -0.9, 0.9), Distortion{}));
  const Observation good(set, ArticulatedConfig{});
  const Eigen::Vector3d x = RayPlane(set.frames[0], 40, 30);
  Eigen::Vector3f partner;
  const Eigen::Vector3f n =
      (set.frames[0].T_world_camera.translation() - x).normalized().cast<float>();
  ASSERT_EQ(good.ProjectiveMatch(x.cast<float>(), n, 0.02f, 0.03f, partner), Match::kMatched);
  EXPECT_LT((partner.cast<double>() - x).norm(), 2.5e-6);
  set.frames[0].depth.resize(100);
  const Observation bad(set, ArticulatedConfig{});
  EXPECT_EQ(bad.ProjectiveMatch(x.cast<float>(), n, 0.02f, 0.03f, partner), Match::kUnknown);
}

}  // namespace
}  // namespace armsight::tracker
