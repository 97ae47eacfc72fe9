#include "robots/dh.hpp"
#include "robots/dh_check.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <random>

namespace armsight {
namespace {

RobotModel Kinematic(const std::string& path) {
  UrdfLoadOptions o;
  o.load_geometry = false;
  return LoadRobot(path, o);
}

// Eq. (5) of the paper written out, against the product of elementary transforms.
TEST(Dh, TransformMatchesEquation5) {
  const double th = 0.3, d = 0.2, a = 0.1, al = -0.7;
  Eigen::Matrix4d eq5;
  eq5 << std::cos(th), -std::sin(th) * std::cos(al), std::sin(th) * std::sin(al), a * std::cos(th),
      std::sin(th), std::cos(th) * std::cos(al), -std::cos(th) * std::sin(al), a * std::sin(th), 0,
      std::sin(al), std::cos(al), d, 0, 0, 0, 1;
  EXPECT_LT((DhTransform(DhConvention::kStandard, th, d, a, al).matrix() - eq5).norm(), 1e-15);
}

TEST(Dh, BundledTableAgreesWithUrdfOver1000Configurations) {
  const RobotModel robot = Kinematic(test::BundledRobot());
  const DhTable table = LoadDhTable(test::BundledRobot() + "/dh.yaml");
  const DhCheckResult r = CheckDhAgainstModel(table, robot, 1000, 2024);
  EXPECT_LT(r.tool_position_error, 1e-9);
  EXPECT_LT(r.tool_rotation_error, 1e-9);
  EXPECT_TRUE(r.Agrees(1e-9, 1e-9))
      << r.max_position_error << " m, " << r.max_rotation_error << " rad";
  // And directly: tool0 from both routes.
  std::mt19937 rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::VectorXd q = RandomConfiguration(robot, rng);
    const Eigen::Isometry3d a = ForwardKinematics(robot, q)[robot.LinkIndex("tool0")];
    const Eigen::Isometry3d b = DhForwardKinematics(table, q).back();
    ASSERT_LT((a.matrix() - b.matrix()).norm(), 1e-9) << q.transpose();
  }
}

TEST(Dh, BundledTableAgreesWithThirdPartyUrdf) {
  const RobotModel robot = Kinematic(test::ThirdPartyUrdf());
  const DhCheckResult r =
      CheckDhAgainstModel(LoadDhTable(test::BundledRobot() + "/dh.yaml"), robot, 1000);
  EXPECT_TRUE(r.Agrees(1e-9, 1e-9)) << r.max_position_error;
}

// The paper's Table III, as printed, does not describe the IRB 120. It places every frame right at
// the home pose, but with alpha_1 = 0 joint 2 turns about a vertical axis (parallel to joint 1),
// and each later joint about the previous joint's axis: wrong as soon as any joint moves.
TEST(Dh, PaperTableIIIDoesNotReproduceTheRobot) {
  const RobotModel robot = Kinematic(test::BundledRobot());
  const DhTable paper = LoadDhTable(test::BundledRobot() + "/dh_paper_table_iii.yaml");
  const LinkPoses T = DhForwardKinematics(paper, Eigen::VectorXd::Zero(6));
  // Joint 2 turns about z of frame 1: vertical, parallel to joint 1, in the paper's table.
  EXPECT_LT((T[1].linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  // Wrist centre (frame 5 origin) at home: right, at (302, 0, 630) mm...
  const Eigen::Vector3d wrist = T[5].translation() * 1e3;
  EXPECT_LT((wrist - Eigen::Vector3d(302, 0, 630)).norm(), 1e-9) << wrist.transpose();
  // ...but with joint 2 at 30 deg the robot's wrist moves forward and down, the table's sideways.
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[1] = M_PI / 6;
  const Eigen::Vector3d robot_wrist =
      ForwardKinematics(robot, q)[robot.LinkIndex("link_5")].translation() * 1e3;
  const Eigen::Vector3d paper_wrist = DhForwardKinematics(paper, q)[5].translation() * 1e3;
  EXPECT_GT((robot_wrist - paper_wrist).norm(), 100.0)
      << robot_wrist.transpose() << " vs " << paper_wrist.transpose();
  EXPECT_NEAR(paper_wrist.z(), 630, 1e-9);  // a vertical joint-2 axis cannot lower the wrist
  const DhCheckResult r = CheckDhAgainstModel(paper, robot, 200);
  EXPECT_GT(r.max_rotation_error, 1.0);  // axes off by more than a radian
  EXPECT_GT(r.max_position_error, 0.1);  // frames off by more than 10 cm
  // Nor in the modified (Craig) convention.
  DhTable craig = paper;
  craig.convention = DhConvention::kModified;
  EXPECT_FALSE(CheckDhAgainstModel(craig, robot, 200).Agrees(1e-3, 1e-3));
}

TEST(Dh, BadFilesNameFileLineAndKey) {
  test::TempDir dir;
  test::WriteText(dir / "a.yaml",
                  "convention: standard\nrows:\n  - {joint: j1, d: 0.1, a: x, alpha: 0}\n");
  try {
    LoadDhTable(dir / "a.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "a.yaml") + ":3: rows[0].a: expected a number, got 'x'");
  }
  test::WriteText(dir / "b.yaml", "convention: sideways\nrows: []\n");
  try {
    LoadDhTable(dir / "b.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "b.yaml") + ":1: convention: expected standard or modified, got 'sideways'");
  }
  test::WriteText(dir / "c.yaml", "rows:\n  - {joint: j1, d: 0.1, a: 0, alpha: 0, theta: 3}\n");
  try {
    LoadDhTable(dir / "c.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(
        std::string(e.what()),
        (dir / "c.yaml") +
            ":2: rows[0].theta: unknown key; valid keys: joint, link, theta_offset, d, a, alpha");
  }
  try {
    LoadDhTable(dir / "missing.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "file not found: " + (dir / "missing.yaml"));
  }
}

}  // namespace
}  // namespace armsight
