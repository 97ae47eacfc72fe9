#include "robots/kinematics.hpp"
#include "bundled_kinematics.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <random>

namespace armsight {
namespace {

class Irb120Kinematics : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { robot_ = &test::BundledKinematics(); }
  static const RobotModel* robot_;
};
const RobotModel* Irb120Kinematics::robot_ = nullptr;

TEST_F(Irb120Kinematics, HomePoseToolFrameIsRosIndustrial) {
  const RobotModel& r = *robot_;
  const LinkPoses T = ForwardKinematics(r, Eigen::VectorXd::Zero(6));
  const Eigen::Isometry3d& tool0 = T[r.LinkIndex("tool0")];
  EXPECT_LT((tool0.translation() - Eigen::Vector3d(0.374, 0, 0.630)).norm(), 1e-12);
  EXPECT_LT((tool0.linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);  // z along +x
  EXPECT_LT((tool0.linear().col(0) + Eigen::Vector3d::UnitZ()).norm(), 1e-12);  // x along -z
  // Manufacturer's geometry: joint 2 at 290 mm, joint 3 at 560, forearm axis 630, wrist at 302.
  EXPECT_NEAR(T[r.LinkIndex("link_2")].translation().z(), 0.290, 1e-12);
  EXPECT_NEAR(T[r.LinkIndex("link_3")].translation().z(), 0.560, 1e-12);
  EXPECT_LT((T[r.LinkIndex("link_5")].translation() - Eigen::Vector3d(0.302, 0, 0.630)).norm(),
            1e-12);
}

TEST_F(Irb120Kinematics, KnownPoses) {
  const RobotModel& r = *robot_;
  const double d = M_PI / 180;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[0] = 90 * d;  // the whole arm turns to +y
  EXPECT_LT((ForwardKinematics(r, q)[r.LinkIndex("tool0")].translation() -
             Eigen::Vector3d(0, 0.374, 0.630))
                .norm(),
            1e-12);
  q.setZero();
  q[1] = 90 * d;  // upper arm forward, horizontal: joint 3 at x = 0.27, z = 0.29
  const auto T = ForwardKinematics(r, q);
  EXPECT_LT((T[r.LinkIndex("link_3")].translation() - Eigen::Vector3d(0.27, 0, 0.29)).norm(),
            1e-12);
  // Forearm then points down: wrist at 0.27 + 0.07, z = 0.29 - 0.302.
  EXPECT_LT(
      (T[r.LinkIndex("link_5")].translation() - Eigen::Vector3d(0.34, 0, 0.29 - 0.302)).norm(),
      1e-12);
}

TEST_F(Irb120Kinematics, JacobiansMatchFiniteDifferences) {
  const RobotModel& r = *robot_;
  std::mt19937 rng(42);
  const double alpha = 1e-7;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(r, rng);
    const LinkPoses T = ForwardKinematics(r, q);
    for (size_t link = 1; link < r.links.size(); ++link) {
      const Eigen::Vector3d p_link(0.03, -0.02, 0.05);  // a point fixed to the link
      const Eigen::Vector3d p = T[link] * p_link;
      const Eigen::Matrix3Xd J = PointJacobian(r, T, static_cast<int>(link), p);
      const auto Jf = FrameJacobian(r, T, static_cast<int>(link));
      for (int k = 0; k < r.dof(); ++k) {
        Eigen::VectorXd qp = q, qm = q;
        qp[k] += alpha;
        qm[k] -= alpha;
        const LinkPoses Tp = ForwardKinematics(r, qp), Tm = ForwardKinematics(r, qm);
        const Eigen::Vector3d dp = (Tp[link] * p_link - Tm[link] * p_link) / (2 * alpha);
        EXPECT_LT((J.col(k) - dp).norm(), 1e-6) << "link " << link << " joint " << k;
        const Eigen::Vector3d dorigin =
            (Tp[link].translation() - Tm[link].translation()) / (2 * alpha);
        EXPECT_LT((Jf.block<3, 1>(0, k) - dorigin).norm(), 1e-6);
        // Angular velocity: (R(q+) R(q-)^T) ≈ exp([w] 2 alpha).
        const Eigen::AngleAxisd aa(Tp[link].linear() * Tm[link].linear().transpose());
        const Eigen::Vector3d w = aa.axis() * aa.angle() / (2 * alpha);
        EXPECT_LT((Jf.block<3, 1>(3, k) - w).norm(), 1e-6);
      }
    }
  }
}

TEST_F(Irb120Kinematics, WrongJointCountIsAClearError) {
  try {
    ForwardKinematics(*robot_, Eigen::VectorXd::Zero(5));
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "expected 6 joint values, got 5");
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = NAN;
  try {
    ForwardKinematics(*robot_, q);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "joint value for joint_3 is not finite");
  }
}

TEST(Kinematics, PrismaticAndMimicJoints) {
  const std::string urdf = R"(<robot name="slider">
    <link name="a"/><link name="b"/><link name="c"/>
    <joint name="slide" type="prismatic"><parent link="a"/><child link="b"/>
      <axis xyz="0 0 2"/><limit lower="0" upper="1" effort="1" velocity="1"/></joint>
    <joint name="follow" type="prismatic"><parent link="b"/><child link="c"/>
      <origin xyz="1 0 0"/><axis xyz="1 0 0"/><limit lower="0" upper="1" effort="1" velocity="1"/>
      <mimic joint="slide" multiplier="2" offset="0.1"/></joint>
  </robot>)";
  const RobotModel r = ParseUrdf(urdf, "slider.urdf");
  ASSERT_EQ(r.dof(), 1);
  Eigen::VectorXd q(1);
  q << 0.25;
  const LinkPoses T = ForwardKinematics(r, q);
  EXPECT_LT((T[r.LinkIndex("c")].translation() - Eigen::Vector3d(1 + 0.6, 0, 0.25)).norm(), 1e-12);
  const Eigen::Matrix3Xd J =
      PointJacobian(r, T, r.LinkIndex("c"), T[r.LinkIndex("c")].translation());
  EXPECT_LT((J.col(0) - Eigen::Vector3d(2, 0, 1)).norm(), 1e-12);
}

}  // namespace
}  // namespace armsight
