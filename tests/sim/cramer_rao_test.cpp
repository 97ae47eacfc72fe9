// The joints' Cramér–Rao bound (sim/sensors/cramer_rao.hpp): the analytic depth sensitivities (1)
// agree with depths rendered at perturbed joints (two routes to one Fisher information), the bound
// scales with the sensor's noise as the formula says, the ideal sensor has none, and a joint
// that moves no seen surface is unobservable.
#include "sim/sensors/cramer_rao.hpp"

#include "robots/camera.hpp"
#include "robots/kinematics.hpp"
#include "robots/urdf_loader.hpp"
#include "sim/render/renderer.hpp"
#include "sim/render/scene.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight::sim {
namespace {

struct Rig {
  RobotModel robot = LoadRobot(armsight::test::BundledRobot());
  CameraIntrinsics K;
  Eigen::Isometry3d T_world_camera = LookAt({1.2, -0.8, 0.8}, {0.15, 0, 0.45});
  Rig() {
    K.width = 320;
    K.height = 240;
    K.fx = K.fy = 300;
    K.cx = 159.5;
    K.cy = 119.5;
  }
  DepthView Render(Renderer& r, const Eigen::VectorXd& q) const {
    Scene scene;
    scene.AddRobot(robot);
    scene.SetRobotPoses(robot, ForwardKinematics(robot, q));
    return r.Render(scene, K, T_world_camera);
  }
};

Eigen::VectorXd Pose() {
  Eigen::VectorXd q(6);
  q << 0.3, 0.4, -0.3, 0.5, 0.8, 0.2;
  return q;
}

TEST(CramerRao, TheInformationOfRenderedDepthDerivativesIsTheAnalyticOne) {
  const Rig s;
  Renderer renderer;
  const Eigen::VectorXd q = Pose();
  DepthView base = s.Render(renderer, q);
  const double h = 2e-4;
  std::vector<DepthView> plus, minus;
  for (int j = 0; j < 6; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp(j) += h;
    qm(j) -= h;
    plus.push_back(s.Render(renderer, qp));
    minus.push_back(s.Render(renderer, qm));
  }
  // Interior robot pixels only: the same link in the whole 5x5 around them, in every rendering
  // (a derivative across an edge is not the surface's) ...
  const auto interior = [&](int u, int v) {
    const auto l = base.label[base.Index(u, v)];
    if (l < kFirstLinkLabel || l >= kFirstObstacleLabel) return false;
    for (int dv = -2; dv <= 2; ++dv) {
      for (int du = -2; du <= 2; ++du) {
        const int x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= base.width() || y >= base.height() ||
            base.label[base.Index(x, y)] != l)
          return false;
      }
    }
    for (int j = 0; j < 6; ++j) {
      const size_t i = base.Index(u, v);
      if (plus[j].label[i] != l || minus[j].label[i] != l) return false;
    }
    return true;
  };
  const SensorModel sensor = SensorPreset("realsense_r200");
  Eigen::MatrixXd numeric = Eigen::MatrixXd::Zero(6, 6);
  DepthView masked = base;
  long pixels = 0;
  for (int v = 0; v < base.height(); ++v) {
    for (int u = 0; u < base.width(); ++u) {
      const size_t i = base.Index(u, v);
      // ... and no crease of the link between the three renderings: the depth moves linearly.
      bool smooth = interior(u, v);
      for (int j = 0; j < 6 && smooth; ++j) {
        smooth = std::abs(static_cast<double>(plus[j].depth[i]) + minus[j].depth[i] -
                          2.0 * base.depth[i]) < 2e-6;
      }
      const Eigen::Vector3d d((u - s.K.cx) / s.K.fx, (v - s.K.cy) / s.K.fy, 1.0);
      const double z = base.depth[i];
      const double theta =
          std::acos(std::min(1.0, std::abs(base.normal[i].cast<double>().dot(d)) / d.norm()));
      const double w = PixelReturnProbability(sensor, theta, base.albedo[i]);
      if (!smooth || !(w > 0)) {
        masked.depth[i] = 0;
        continue;
      }
      ++pixels;
      const double sigma = PixelDepthSigma(sensor, s.K.fx, z, z * d.norm(), theta, base.albedo[i]);
      Eigen::RowVectorXd g(6);
      for (int j = 0; j < 6; ++j)
        g(j) = (static_cast<double>(plus[j].depth[i]) - minus[j].depth[i]) / (2 * h);
      numeric += (w / (sigma * sigma)) * g.transpose() * g;
    }
  }
  ASSERT_GT(pixels, 3000);
  const JointBound b =
      JointCramerRao(s.robot, q, Eigen::Isometry3d::Identity(), {{&masked, &sensor}});
  EXPECT_EQ(b.pixels, pixels);
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(b.fisher(j, j), numeric(j, j), 0.03 * numeric(j, j)) << "joint " << j + 1;
    for (int k = 0; k < j; ++k) {
      const double scale = std::sqrt(numeric(j, j) * numeric(k, k));
      if (scale == 0) continue;
      EXPECT_NEAR(b.fisher(j, k) / scale, numeric(j, k) / scale, 0.03)
          << "joints " << j + 1 << ", " << k + 1;
    }
  }
  // Joints 1-5 move seen surfaces: a finite bound, below 3 degrees for this one small frame's
  // interior pixels (the wrist bend, joint 5, is the least seen). Joint 6 turns the bare,
  // round flange about its own axis: no seen depth changes, by both routes.
  for (int j = 0; j < 5; ++j) {
    EXPECT_GT(b.sigma(j), 1e-6) << j;
    EXPECT_LT(b.sigma(j), 0.05) << j;
  }
  EXPECT_LT(numeric(5, 5), 1e-9 * numeric(0, 0));
  EXPECT_TRUE(std::isinf(b.sigma(5))) << b.sigma(5);
}

TEST(CramerRao, TheBoundScalesWithTheNoiseAndIsZeroForTheIdealSensor) {
  const Rig s;
  Renderer renderer;
  const DepthView view = s.Render(renderer, Pose());
  SensorModel r200 = SensorPreset("realsense_r200");
  const JointBound one =
      JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &r200}});
  r200.structured_light.noise_scale = 3;  // 0.08 px -> 0.24 px, far above the quantisation's
  const JointBound three =
      JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &r200}});
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(three.sigma(j) / one.sigma(j), 3.0, 1e-9) << j;
  // Two cameras with the same view: twice the information, sqrt(2) less sigma.
  r200.structured_light.noise_scale = 1;
  const JointBound two = JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(),
                                        {{&view, &r200}, {&view, &r200}});
  for (int j = 0; j < 5; ++j) EXPECT_NEAR(one.sigma(j) / two.sigma(j), std::sqrt(2.0), 1e-9) << j;
  const SensorModel ideal = SensorPreset("ideal");
  const JointBound none =
      JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &ideal}});
  EXPECT_TRUE(none.noise_free);
  EXPECT_EQ(none.sigma, Eigen::VectorXd::Zero(6));
}

TEST(CramerRao, TheBoundOverTheReturnedPixelsIsTheExpectedOneWhenEveryPixelReturns) {
  const Rig s;
  Renderer renderer;
  const DepthView view = s.Render(renderer, Pose());
  SensorModel r200 = SensorPreset("realsense_r200");
  r200.structured_light.oblique_dropout = false;  // w = 1 at every pixel
  r200.structured_light.albedo_dropout = false;
  // Every robot pixel returned (its true depth): the same sums, the same bound, exactly.
  const JointBound all =
      JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &r200, &view.depth}});
  ASSERT_EQ(all.sigma_returned.size(), 6);
  EXPECT_EQ(all.pixels_returned, all.pixels);
  EXPECT_EQ(all.sigma_returned, all.sigma);
  // Link 5's pixels (label kFirstLinkLabel + 5) returned none: joints 1-4 lose little, the wrist
  // bend (joint 5) the most; the expected bound does not change.
  std::vector<float> returned = view.depth;
  long dropped = 0;
  for (size_t i = 0; i < returned.size(); ++i) {
    if (view.label[i] == kFirstLinkLabel + 5) {
      returned[i] = 0;
      ++dropped;
    }
  }
  ASSERT_GT(dropped, 50);
  const JointBound cut =
      JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &r200, &returned}});
  EXPECT_EQ(cut.pixels_returned, all.pixels - dropped);
  EXPECT_EQ(cut.sigma, all.sigma);
  for (int j = 0; j < 5; ++j) EXPECT_GE(cut.sigma_returned(j), all.sigma(j)) << j;
  EXPECT_GT(cut.sigma_returned(4) / all.sigma(4), cut.sigma_returned(0) / all.sigma(0));
  // Without `returned`, no such bound; a returned image of another size is refused.
  EXPECT_EQ(JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &r200}})
                .sigma_returned.size(),
            0);
  const std::vector<float> small(10, 1.0f);
  try {
    JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &r200, &small}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "JointCramerRao: a view's returned depth has 10 pixels, its truth 76800");
  }
}

TEST(CramerRao, AJointThatMovesNoSeenSurfaceIsUnobservable) {
  Rig s;
  Renderer renderer;
  // The camera sees the robot, but the view is cut down to the base and the first links: the
  // wrist joints move nothing that is seen.
  DepthView view = s.Render(renderer, Pose());
  long kept = 0;
  for (size_t i = 0; i < view.depth.size(); ++i) {
    const int link = static_cast<int>(view.label[i]) - kFirstLinkLabel;
    if (link < 0 || link > 2) {
      view.depth[i] = 0;
    } else if (view.depth[i] > 0) {
      ++kept;
    }
  }
  ASSERT_GT(kept, 1000);
  const SensorModel r200 = SensorPreset("realsense_r200");
  const JointBound b =
      JointCramerRao(s.robot, Pose(), Eigen::Isometry3d::Identity(), {{&view, &r200}});
  EXPECT_TRUE(std::isfinite(b.sigma(0)));
  for (int j = 2; j < 6; ++j)
    EXPECT_TRUE(std::isinf(b.sigma(j))) << "joint " << j + 1 << ": " << b.sigma(j);
  EXPECT_EQ(armsight::test::ErrorOf([&] {
              JointCramerRao(s.robot, Eigen::VectorXd::Zero(5), Eigen::Isometry3d::Identity(), {});
            }),
            "JointCramerRao: q has 5 values, the robot 6 joints");
}

}  // namespace
}  // namespace armsight::sim
