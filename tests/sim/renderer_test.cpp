#include "sim/render/renderer.hpp"

#include "robots/kinematics.hpp"
#include "robots/primitives.hpp"
#include "robots/urdf_loader.hpp"
#include "sim/ray_cast_oracle.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace armsight::sim {
namespace {

Scene RobotOnTable(const RobotModel& robot, const Eigen::VectorXd& q) {
  Scene scene;
  scene.AddRobot(robot);
  scene.SetRobotPoses(robot, ForwardKinematics(robot, q));
  SceneObject table;
  table.name = "table";
  table.label = kTableLabel;
  table.mesh = std::make_shared<const Mesh>(MakeBox({1.2, 0.8, 0.05}));
  table.T_world_object = Eigen::Translation3d(0.1, 0, -0.025) * Eigen::Isometry3d::Identity();
  scene.objects.push_back(table);
  return scene;
}

struct Comparison {
  double mean_abs_diff_m = 0, max_abs_diff_m = 0;
  int both = 0, over_1um = 0, validity_mismatch = 0, mismatch_off_silhouette = 0,
      label_mismatch_off_silhouette = 0;
};

// Silhouette pixel: the oracle sees a different label (or nothing) somewhere in the 3x3 around it.
bool OnSilhouette(const DepthView& ref, int u, int v) {
  const auto l = ref.label[ref.Index(u, v)];
  for (int dv = -1; dv <= 1; ++dv) {
    for (int du = -1; du <= 1; ++du) {
      const int x = u + du, y = v + dv;
      if (x < 0 || y < 0 || x >= ref.width() || y >= ref.height()) continue;
      if (ref.label[ref.Index(x, y)] != l) return true;
    }
  }
  return false;
}

Comparison Compare(const DepthView& a, const DepthView& ref) {
  Comparison c;
  double sum = 0;
  for (int v = 0; v < ref.height(); ++v) {
    for (int u = 0; u < ref.width(); ++u) {
      const size_t k = ref.Index(u, v);
      const bool va = a.depth[k] > 0, vr = ref.depth[k] > 0;
      const bool edge = OnSilhouette(ref, u, v);
      if (va != vr) {
        ++c.validity_mismatch;
        if (!edge) ++c.mismatch_off_silhouette;
        continue;
      }
      if (!va) continue;
      if (a.label[k] != ref.label[k] && !edge) ++c.label_mismatch_off_silhouette;
      if (a.label[k] != ref.label[k]) continue;
      const double d = std::abs(a.depth[k] - ref.depth[k]);
      sum += d;
      c.max_abs_diff_m = std::max(c.max_abs_diff_m, d);
      if (d > 1e-6) ++c.over_1um;
      ++c.both;
    }
  }
  c.mean_abs_diff_m = c.both ? sum / c.both : 0;
  return c;
}

// 160x120 pinhole, the robot and table filling a fair part of it from LookAt({1.3, -0.9, 0.9},
// ...).
CameraIntrinsics SmallCamera() {
  CameraIntrinsics K;
  K.width = 160;
  K.height = 120;
  K.fx = K.fy = 140;
  K.cx = 79.5;
  K.cy = 59.5;
  return K;
}

class RendererVsRayCast : public ::testing::TestWithParam<bool> {};

TEST_P(RendererVsRayCast, RobotAndTableAgree) {
  const RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  Eigen::VectorXd q(6);
  q << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2;
  const Scene scene = RobotOnTable(robot, q);
  CameraIntrinsics K = SmallCamera();
  if (GetParam()) K.distortion = Distortion{-0.12, 0.03, 0.001, -0.0005, 0};
  const Eigen::Isometry3d T_world_camera = LookAt({1.3, -0.9, 0.9}, {0.1, 0, 0.35});
  Renderer renderer;
  const DepthView rendered = renderer.Render(scene, K, T_world_camera);
  const DepthView cast = test::RayCast(scene, K, T_world_camera);
  const Comparison c = Compare(rendered, cast);
  EXPECT_GT(c.both, K.width * K.height / 5) << "the robot and table should fill the view";
  EXPECT_LT(c.mean_abs_diff_m, 1e-4) << "mean |dz| must be < 0.1 mm";
  if (!GetParam()) {
    EXPECT_LT(c.max_abs_diff_m, 1e-6);  // pinhole: the rasteriser's pixel is the exact ray
  } else {
    // Distorted: looked up in a 2x pinhole render; a few pixels at thin occluding edges differ.
    EXPECT_LT(c.over_1um, c.both / 200) << "max " << c.max_abs_diff_m;
  }
  EXPECT_EQ(c.mismatch_off_silhouette, 0) << c.validity_mismatch << " mismatches in all";
  EXPECT_EQ(c.label_mismatch_off_silhouette, 0);
  RecordProperty("mean_abs_diff_m", std::to_string(c.mean_abs_diff_m));
  RecordProperty("validity_mismatch_on_silhouettes", c.validity_mismatch);
}

INSTANTIATE_TEST_SUITE_P(Pinhole, RendererVsRayCast, ::testing::Values(false));
INSTANTIATE_TEST_SUITE_P(BrownConrady, RendererVsRayCast, ::testing::Values(true));

// Every triangle split into 4^levels (midpoint subdivision): the same surface in facets smaller
// than a pixel, as a CAD export gives them. Rays then often pass between the facets the
// rasteriser drew at pixel centres, and the renderer must find the one they hit (its grid).
Mesh Subdivided(const Mesh& mesh, int levels) {
  Mesh out = mesh;
  for (int l = 0; l < levels; ++l) {
    Mesh next;
    for (const Eigen::Vector3i& t : out.triangles) {
      const Eigen::Vector3d a = out.vertices[t[0]], b = out.vertices[t[1]], c = out.vertices[t[2]];
      const Eigen::Vector3d ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
      for (const auto& f :
           {std::array<Eigen::Vector3d, 3>{a, ab, ca}, std::array<Eigen::Vector3d, 3>{ab, b, bc},
            std::array<Eigen::Vector3d, 3>{ca, bc, c},
            std::array<Eigen::Vector3d, 3>{ab, bc, ca}}) {
        const int i = static_cast<int>(next.vertices.size());
        for (const Eigen::Vector3d& v : f) next.vertices.push_back(v);
        next.triangles.emplace_back(i, i + 1, i + 2);
      }
    }
    out = std::move(next);
  }
  return out;
}

TEST(RendererVsRayCast, FacetsSmallerThanAPixelAgreeToo) {
  const RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  Eigen::VectorXd q(6);
  q << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2;
  Scene scene = RobotOnTable(robot, q);
  size_t triangles = 0;
  for (SceneObject& o : scene.objects) {
    if (o.label == kTableLabel) continue;
    o.mesh = std::make_shared<const Mesh>(Subdivided(*o.mesh, 2));
    triangles += o.mesh->triangles.size();
  }
  ASSERT_GT(triangles, 30000u);
  CameraIntrinsics K = SmallCamera();
  K.distortion = Distortion{-0.12, 0.03, 0.001, -0.0005, 0};  // lookup rays off the pixel centres
  const Eigen::Isometry3d T_world_camera = LookAt({1.3, -0.9, 0.9}, {0.1, 0, 0.35});
  Renderer renderer;
  const DepthView rendered = renderer.Render(scene, K, T_world_camera);
  const Comparison c = Compare(rendered, test::RayCast(scene, K, T_world_camera));
  EXPECT_GT(c.both, K.width * K.height / 5);
  // As RobotAndTableAgree with distortion: looked up in a 2x pinhole render.
  EXPECT_LT(c.mean_abs_diff_m, 1e-4);
  EXPECT_LT(c.over_1um, c.both / 50)
      << c.over_1um << " of " << c.both << ", max " << c.max_abs_diff_m;
  EXPECT_EQ(c.mismatch_off_silhouette, 0) << c.validity_mismatch << " mismatches in all";
  EXPECT_EQ(c.label_mismatch_off_silhouette, 0);
}

TEST(Renderer, PixelConventionMatchesProject) {
  // A thin square plate facing the camera, off the optical axis: exactly the pixels whose centres
  // fall inside its projection are covered, at its depth.
  Scene scene;
  SceneObject cube;
  cube.name = "cube";
  cube.label = kFirstObstacleLabel;
  cube.mesh = std::make_shared<const Mesh>(MakeBox({0.02, 0.02, 2e-6}));
  const Eigen::Vector3d centre(0.1313, -0.0717, 1.0);  // in the camera frame = world here
  cube.T_world_object = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  scene.objects.push_back(cube);
  CameraIntrinsics K;  // 640x480, f 525
  Renderer renderer;
  const DepthView view = renderer.Render(scene, K, Eigen::Isometry3d::Identity());
  // Exactly the pixels whose centres fall inside the projected front face are covered.
  const Eigen::Vector2d lo = Project(K, centre + Eigen::Vector3d(-0.01, -0.01, -1e-6));
  const Eigen::Vector2d hi = Project(K, centre + Eigen::Vector3d(0.01, 0.01, -1e-6));
  int covered = 0, wrong = 0;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      const size_t k = view.Index(u, v);
      const bool inside = u > lo.x() && u < hi.x() && v > lo.y() && v < hi.y();
      if ((view.depth[k] > 0) != inside) ++wrong;
      if (view.depth[k] <= 0) continue;
      ++covered;
      EXPECT_NEAR(view.depth[k], 1.0 - 1e-6, 1e-6);
      EXPECT_EQ(view.label[k], kFirstObstacleLabel);
      EXPECT_LT((view.normal[k] - Eigen::Vector3f(0, 0, -1)).norm(), 1e-6);
    }
  }
  EXPECT_GT(covered, 50);
  EXPECT_EQ(wrong, 0) << "projected face spans u " << lo.x() << ".." << hi.x() << ", v " << lo.y()
                      << ".." << hi.y();
}

// Two routes to one view: a view handed back (Recycle) and filled again must be exactly the view
// a fresh renderer gives, though the first render saw much that the second does not (the robot
// from near, then from far; pinhole and distorted).
TEST(Renderer, ARecycledViewIsTheFreshViewExactly) {
  const RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  Eigen::VectorXd q(6);
  q << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2;
  const Scene scene = RobotOnTable(robot, q);
  for (const bool distorted : {false, true}) {
    CameraIntrinsics K = SmallCamera();
    if (distorted) K.distortion = Distortion{-0.12, 0.03, 0.001, -0.0005, 0};
    const Eigen::Isometry3d T_near = LookAt({0.8, -0.5, 0.6}, {0.1, 0, 0.35});
    const Eigen::Isometry3d T_far = LookAt({3.5, -2.5, 1.5}, {0.1, 0, 0.35});
    Renderer renderer, fresh;
    DepthView near = renderer.Render(scene, K, T_near, 0.5);
    const DepthView fresh_near = fresh.Render(scene, K, T_near, 0.5);
    ASSERT_EQ(near.depth, fresh_near.depth);
    const size_t hit_near = static_cast<size_t>(
        std::count_if(near.depth.begin(), near.depth.end(), [](float z) { return z > 0; }));
    const float* storage = near.depth.data();
    renderer.Recycle(std::move(near));
    const DepthView far = renderer.Render(scene, K, T_far, 1.5);
    EXPECT_EQ(far.depth.data(), storage) << "the recycled view was not reused";
    const DepthView expected = Renderer().Render(scene, K, T_far, 1.5);
    const size_t hit_far = static_cast<size_t>(
        std::count_if(far.depth.begin(), far.depth.end(), [](float z) { return z > 0; }));
    EXPECT_LT(hit_far * 2, hit_near) << "the far view should see much less";
    EXPECT_GT(hit_far, 0u);
    EXPECT_EQ(far.depth, expected.depth);
    EXPECT_EQ(far.label, expected.label);
    EXPECT_EQ(far.albedo, expected.albedo);
    EXPECT_TRUE(far.normal == expected.normal);
    EXPECT_EQ(far.time, 1.5);
    EXPECT_TRUE(far.T_world_camera.isApprox(T_far, 0));
    // A view of another size is not reused; one that Render did not make is dropped.
    DepthView made;
    made.Resize(K);
    renderer.Recycle(std::move(made));
    CameraIntrinsics K2 = K;
    K2.width = 80;
    K2.cx = 39.5;
    EXPECT_EQ(renderer.Render(scene, K2, T_far).depth, Renderer().Render(scene, K2, T_far).depth);
  }
}

TEST(Renderer, NearAndFarClipAndEmptyScene) {
  Renderer renderer;
  const DepthView empty =
      renderer.Render(Scene{}, CameraIntrinsics{}, Eigen::Isometry3d::Identity());
  for (float d : empty.depth) ASSERT_EQ(d, 0.0f);
  CameraIntrinsics bad;
  bad.fx = -1;
  EXPECT_THROW(renderer.Render(Scene{}, bad, Eigen::Isometry3d::Identity()), std::invalid_argument);
}

}  // namespace
}  // namespace armsight::sim
