#include "robots/link_cloud.hpp"
#include "robots/primitives.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight {
namespace {

TEST(LinkCloud, BundledLinksPointsOnSurfaceNoneInside) {
  const RobotModel robot = LoadRobot(test::BundledRobot());
  LinkCloudOptions options;
  options.resolution = 0.006;
  for (const auto& link : robot.links) {
    if (link.visual.empty()) continue;
    const SurfaceCloud cloud = SampleLinkCloud(link.visual, options);
    ASSERT_GT(cloud.size(), 20u) << link.name;
    size_t probed = 0;
    for (size_t i = 0; i < cloud.size(); i += 3) {
      const Eigen::Vector3d& p = cloud.points[i];
      const Eigen::Vector3d& n = cloud.normals[i];
      ASSERT_LT((ClosestPointOnMesh(link.visual, p) - p).norm(), 1e-9)
          << link.name << " point " << i;
      ASSERT_NEAR(n.norm(), 1.0, 1e-9);
      // Outside the solid just beyond the point; inside just behind it. Links are unions of
      // overlapping closed shells, so faces of one shell inside another would fail the first.
      // (Probes that land on another face -- at edges and corners -- say nothing; skip those.)
      const Eigen::Vector3d out = p + 2e-4 * n, in = p - 2e-4 * n;
      if ((ClosestPointOnMesh(link.visual, out) - out).norm() > 1e-4) {
        ASSERT_LT(WindingNumber(link.visual, out), 0.5)
            << link.name << " interior point " << p.transpose();
        ++probed;
      }
      if ((ClosestPointOnMesh(link.visual, in) - in).norm() > 1e-4) {
        ASSERT_GT(WindingNumber(link.visual, in), 0.5)
            << link.name << " inward normal at " << p.transpose();
      }
    }
    EXPECT_GT(probed, cloud.size() / 3 / 2) << link.name;  // most points are away from edges
  }
}

TEST(LinkCloud, OverlappingShellsKeepOnlyTheOuterSurface) {
  Mesh m = MakeBox({0.1, 0.1, 0.1});
  m.Append(
      MakeBox({0.1, 0.1, 0.1}).Transformed(Eigen::Isometry3d(Eigen::Translation3d(0.05, 0, 0))));
  LinkCloudOptions options;
  options.resolution = 0.004;
  const SurfaceCloud cloud = SampleLinkCloud(m, options);
  int interior = 0;
  for (const auto& p : cloud.points) {
    // Faces at x = 0 (right face of the first box... inside the second) and x = 0.05 are interior.
    if (p.x() > 1e-6 && p.x() < 0.1 - 1e-6 && std::abs(p.y()) < 0.05 - 1e-6 &&
        std::abs(p.z()) < 0.05 - 1e-6)
      ++interior;
  }
  EXPECT_EQ(interior, 0);
}

TEST(LinkCloud, DensityFollowsResolutionAndCoversEveryFace) {
  const Mesh box = MakeBox({0.1, 0.1, 0.1});
  LinkCloudOptions coarse, fine;
  coarse.resolution = 0.01;
  fine.resolution = 0.005;
  const SurfaceCloud a = SampleLinkCloud(box, coarse), b = SampleLinkCloud(box, fine);
  const double area = 6 * 0.01;
  // At least one point per resolution² of surface, at most a few (voxels cut by the surface).
  EXPECT_GE(a.size(), area / (0.01 * 0.01));
  EXPECT_LE(a.size(), 3 * area / (0.01 * 0.01));
  EXPECT_NEAR(static_cast<double>(b.size()) / a.size(), 4.0, 1.0);
  int faces[6] = {};
  for (size_t i = 0; i < b.size(); ++i) {
    for (int ax = 0; ax < 3; ++ax) {
      if (b.normals[i][ax] > 0.99) ++faces[2 * ax];
      if (b.normals[i][ax] < -0.99) ++faces[2 * ax + 1];
    }
  }
  for (int f = 0; f < 6; ++f) EXPECT_GE(faces[f], 0.8 * 0.01 / (0.005 * 0.005)) << "face " << f;
}

TEST(LinkCloud, DeterministicAndValidated) {
  const Mesh s = MakeSphere(0.05, 2);
  const SurfaceCloud a = SampleLinkCloud(s), b = SampleLinkCloud(s);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]);
  LinkCloudOptions bad;
  bad.resolution = -1;
  try {
    SampleLinkCloud(s, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "link_cloud.resolution: expected > 0, got -1");
  }
}

}  // namespace
}  // namespace armsight
