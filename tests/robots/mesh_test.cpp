#include "robots/mesh.hpp"
#include "robots/primitives.hpp"

#include <gtest/gtest.h>

#include <random>

namespace armsight {
namespace {

TEST(Mesh, FlippedTriangleBreaksConsistency) {
  Mesh m = MakeBox({1, 1, 1});
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  EXPECT_FALSE(IsClosedAndConsistent(m));
  Mesh open = MakeBox({1, 1, 1});
  open.triangles.pop_back();
  EXPECT_FALSE(IsClosedAndConsistent(open));
}

TEST(Mesh, WindingNumberInsideOutsideAndOverlap) {
  const Mesh box = MakeBox({1, 1, 1});
  EXPECT_NEAR(WindingNumber(box, {0.1, 0.2, -0.3}), 1.0, 1e-9);
  EXPECT_NEAR(WindingNumber(box, {1.1, 0.0, 0.0}), 0.0, 1e-9);
  Mesh two = box;
  two.Append(box.Transformed(Eigen::Isometry3d(Eigen::Translation3d(0.5, 0, 0))));
  EXPECT_NEAR(WindingNumber(two, {0.25, 0, 0}), 2.0, 1e-9);  // inside both shells
}

TEST(Mesh, NegativeScaleKeepsNormalsOutward) {
  const Mesh m = MakeBox({1, 2, 3}).Scaled({-1, 1, 1});
  EXPECT_TRUE(IsClosedAndConsistent(m));
  EXPECT_NEAR(SignedVolume(m), 6.0, 1e-12);
}

TEST(Mesh, ClosestPointMatchesBoxDistance) {
  const Mesh box = MakeBox({2, 2, 2});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    // For points outside, the closest point is the clamp onto the box.
    if ((p.array().abs() <= 1).all()) continue;
    const Eigen::Vector3d expected =
        p.cwiseMax(Eigen::Vector3d::Constant(-1)).cwiseMin(Eigen::Vector3d::Constant(1));
    EXPECT_LT((ClosestPointOnMesh(box, p) - expected).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace armsight
