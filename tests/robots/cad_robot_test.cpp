// robots/irb120_cad: ABB's CAD meshes on robots/irb120's kinematics. The same robot to the joint
// and the frame, another surface.
#include "robots/kinematics.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <random>

namespace armsight {
namespace {

TEST(CadRobot, SameJointsLimitsAndFramesAsTheProceduralModel) {
  const RobotModel cad = LoadRobot(test::SourceDir() + "/robots/irb120_cad");
  const RobotModel procedural = LoadRobot(test::BundledRobot());
  EXPECT_EQ(cad.name, procedural.name);
  ASSERT_EQ(cad.dof(), 6);
  ASSERT_EQ(cad.joints.size(), procedural.joints.size());
  for (size_t j = 0; j < cad.joints.size(); ++j) {
    EXPECT_EQ(cad.joints[j].name, procedural.joints[j].name);
    EXPECT_TRUE(cad.joints[j].T_parent_joint.isApprox(procedural.joints[j].T_parent_joint, 1e-15));
    EXPECT_EQ(cad.joints[j].axis, procedural.joints[j].axis);
    EXPECT_EQ(cad.joints[j].lower, procedural.joints[j].lower);
    EXPECT_EQ(cad.joints[j].upper, procedural.joints[j].upper);
  }
  std::mt19937 rng(7);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) {
      const Joint& j = cad.joints[cad.q_joints[i]];
      q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    const LinkPoses a = ForwardKinematics(cad, q), b = ForwardKinematics(procedural, q);
    for (size_t l = 0; l < a.size(); ++l) EXPECT_TRUE(a[l].isApprox(b[l], 1e-12)) << l;
  }
  EXPECT_NEAR(cad.TotalMass(), 25.0, 0.05);
}

TEST(CadRobot, TheCamerasSeeTheCadAndBulletCollidesTheHulls) {
  const RobotModel cad = LoadRobot(test::SourceDir() + "/robots/irb120_cad");
  for (const auto& l : cad.links) {
    if (l.visual.triangles.empty()) continue;
    EXPECT_GT(l.visual.triangles.size(), 800u) << l.name;      // ABB's CAD
    EXPECT_LT(l.collision.triangles.size(), 200u) << l.name;   // the coarse hulls
    EXPECT_GT(l.collision.triangles.size(), 10u) << l.name;
  }
  // Link 2's CAD is the real casting: about 6000 triangles.
  EXPECT_GT(cad.links[cad.FindLink("link_2")].visual.triangles.size(), 5000u);
}

}  // namespace
}  // namespace armsight
