// The robot part of the tracker's belief (tools/harness/scenario/robot_belief.hpp) and calibration
// in the loop (belief_calibration.hpp): a joint-zero error is exactly an offset of that joint (two
// routes to one pose), link errors have exactly their size, unmodelled objects reach the
// rendered robot only, bad values are named, the calibrated poses are what the calibration
// finds, and a wrong robot costs joint accuracy but not the TCP's.
#include "harness/pipeline/belief_calibration.hpp"
#include "harness/jobs/run_job.hpp"
#include "harness/scenario/scenario.hpp"
#include "harness/pipeline/sim_frames.hpp"
#include "robots/gravity.hpp"
#include "robots/kinematics.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace armsight::harness {
namespace {

using test::ErrorOf;
using test::TempDir;

std::string Static() { return test::PaperStaticScenario(); }
std::string Moving() { return test::PaperScenario(); }
constexpr double kDeg = M_PI / 180;

TEST(RobotBelief, AJointZeroErrorIsExactlyAnOffsetOfThatJoint) {
  const Scenario s = LoadScenario(Static(), {"belief.robot.joint_zero_error_deg=0.5"});
  const RobotModel& truth = s.robot;
  const RobotModel& believed = s.tracker_robot;
  ASSERT_EQ(believed.dof(), 6);
  Eigen::VectorXd q(6), offset(6);
  q << 0.3, -0.4, 0.2, 1.0, -0.7, 0.5;
  for (int i = 0; i < 6; ++i) {
    const Joint& t = truth.joints[truth.q_joints[i]];
    const Joint& b = believed.joints[believed.q_joints[i]];
    const Eigen::AngleAxisd d(t.T_parent_joint.linear().transpose() * b.T_parent_joint.linear());
    EXPECT_NEAR(d.angle(), 0.5 * kDeg, 1e-12) << t.name;
    EXPECT_NEAR(std::abs(d.axis().dot(t.axis)), 1.0, 1e-9) << t.name;  // about the joint's own axis
    EXPECT_TRUE(b.T_parent_joint.translation().isApprox(t.T_parent_joint.translation(), 0))
        << t.name;
    offset[i] = d.axis().dot(t.axis) * d.angle();
  }
  // Route 1: the believed model at q. Route 2: the true one at q + offsets. Same link poses.
  const LinkPoses a = ForwardKinematics(believed, q), b = ForwardKinematics(truth, q + offset);
  for (size_t l = 0; l < a.size(); ++l)
    EXPECT_TRUE(a[l].isApprox(b[l], 1e-12)) << truth.links[l].name;
}

TEST(RobotBelief, LinkErrorsHaveExactlyTheirSizeAndAreSeeded) {
  const Scenario s = LoadScenario(Static(), {"belief.robot.link_error_mm=2"});
  const Scenario same = LoadScenario(Static(), {"belief.robot.link_error_mm=2"});
  const Scenario other = LoadScenario(Static(), {"belief.robot.link_error_mm=2", "seed=2"});
  for (int i = 0; i < 6; ++i) {
    const auto origin = [&](const RobotModel& r) {
      return r.joints[r.q_joints[i]].T_parent_joint.translation();
    };
    EXPECT_NEAR((origin(s.tracker_robot) - origin(s.robot)).norm(), 0.002, 1e-12);
    EXPECT_TRUE(origin(same.tracker_robot).isApprox(origin(s.tracker_robot), 0));
    EXPECT_GT((origin(other.tracker_robot) - origin(s.tracker_robot)).norm(), 1e-5);
  }
  EXPECT_FALSE(s.belief.IsTruth());
  EXPECT_TRUE(LoadScenario(Static(), {"belief.robot.link_error_mm=0"}).belief.IsTruth());
}

TEST(RobotBelief, UnmodelledObjectsAreOnTheTrueRobotOnly) {
  const Scenario plain = LoadScenario(Static());
  const Scenario s =
      LoadScenario(Static(), {"belief.robot.unmodelled=[{name: hose, link: link_2, shape: box, "
                              "size: [0.02, 0.02, 0.2], xyz: [-0.06, 0.085, 0.13]}]"});
  const int l2 = s.robot.LinkIndex("link_2");
  EXPECT_EQ(s.robot.links[l2].visual.vertices.size(),
            plain.robot.links[l2].visual.vertices.size() + 8);
  EXPECT_EQ(s.robot.links[l2].visual.triangles.size(),
            plain.robot.links[l2].visual.triangles.size() + 12);
  EXPECT_EQ(s.tracker_robot.links[l2].visual.vertices.size(),
            plain.robot.links[l2].visual.vertices.size());
  const Eigen::Vector3d corner = s.robot.links[l2].visual.vertices.back();
  EXPECT_NEAR(std::abs(corner.x() + 0.06), 0.01, 1e-12);  // the box's corner, in the link frame
  EXPECT_NEAR(std::abs(corner.z() - 0.13), 0.10, 1e-12);
}

TEST(RobotBelief, BadValuesAreNamed) {
  TempDir dir;
  test::WriteText(dir / "s.yaml", "extends: " + Static() +
                                      "\nbelief:\n  robot:\n    unmodelled:\n      - {name: x, "
                                      "link: link_9, shape: sphere, radius: 0.01}\n");
  const std::string e = ErrorOf([&] { LoadScenario(dir / "s.yaml"); });
  EXPECT_EQ(e.rfind(dir / "s.yaml" + ":5: belief.robot.unmodelled[0].link: no link 'link_9' in the "
                                     "robot (links: base_link, link_1",
                    0),
            0u)
      << e;
  test::WriteText(
      dir / "r.urdf",
      "<robot name=\"r\"><link name=\"base_link\"/><link name=\"tool0\"/>"
      "<joint name=\"j1\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"tool0\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
      "velocity=\"1\"/></joint></robot>");
  test::WriteText(dir / "m.yaml",
                  "extends: " + Static() + "\nbelief:\n  robot:\n    model: r.urdf\n");
  EXPECT_EQ(
      ErrorOf([&] { LoadScenario(dir / "m.yaml"); }),
      dir / "m.yaml" +
          ":4: belief.robot.model: the tracker's model moves joints [j1], the scenario's robot "
          "[joint_1, joint_2, joint_3, joint_4, joint_5, joint_6]: they must be the same, in the "
          "same order");
  EXPECT_NE(ErrorOf([&] {
              LoadScenario(Static(), {"belief.robot.joint_zero_error_deg=-1"});
            }).find("belief.robot.joint_zero_error_deg: expected in [0, 180], got -1"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              LoadScenario(Static(), {"belief.extrinsics.calibrate=robot",
                                      "belief.cameras.r200_left.xyz_mm=[1, 0, 0]"});
            }).find("belief.cameras.r200_left.xyz_mm: not with belief.extrinsics.calibrate"),
            std::string::npos);
  EXPECT_NE(ErrorOf([&] {
              LoadScenario(Static(), {"belief.extrinsics.calibrate=bundle"});
            }).find("belief.extrinsics.calibrate"),
            std::string::npos);
}

// Calibration in the loop: from a guess 30 mm / 3 deg off, the robot-as-target method brings
// every camera within a few millimetres; the table plane alone cannot fix x, y and yaw.
TEST(RobotBelief, CalibrationInTheLoopGivesTheCalibratedPoses) {
  const auto beliefs = [](const std::string& method) {
    return ResolveCameraBeliefs(
        LoadScenario(Static(), {"belief.extrinsics.calibrate=" + method,
                                "belief.extrinsics.error_mm=30", "belief.extrinsics.error_deg=3"}));
  };
  const auto robot = beliefs("robot"), plane = beliefs("plane");
  const auto guess = ResolveBelief(
      LoadScenario(Static(), {"belief.extrinsics.error_mm=30", "belief.extrinsics.error_deg=3"})
          .belief,
      LoadScenario(Static()).cameras, 1);
  ASSERT_EQ(robot.size(), 2u);
  for (size_t i = 0; i < robot.size(); ++i) {
    EXPECT_EQ(robot[i].calibration, "robot as target");
    EXPECT_LT(robot[i].pose_error_m, 0.003) << i;
    EXPECT_LT(robot[i].pose_error_rad, 0.3 * kDeg) << i;
    EXPECT_EQ(plane[i].calibration.rfind("table plane", 0), 0u) << plane[i].calibration;
    EXPECT_GT(plane[i].pose_error_m, robot[i].pose_error_m);
    EXPECT_NEAR(guess[i].pose_error_m, 0.030, 1e-12);
  }
}

// Compliant joints: the links sag past the motors by the gravity torque / stiffness; WithoutSag
// (what encoders read) inverts WithSag; the truth the robot is rendered and scored at is sagged.
TEST(RobotBelief, CompliantJointsSagUnderGravity) {
  const Scenario s = LoadScenario(Moving(), {"belief.robot.joint_stiffness_nm_per_rad=3000"});
  Eigen::VectorXd q_motor(6);
  q_motor << 0.2, 0.5, -0.3, 0.4, 0.7, 0;
  const Eigen::VectorXd q_link = WithSag(s, q_motor);
  EXPECT_TRUE(
      (q_link - q_motor).isApprox(GravitySag(s.robot, q_motor, s.physics.gravity, 3000), 1e-9));
  EXPECT_GT(q_link[1] - q_motor[1], 0.001);  // the shoulder, leaning forward, sags forward
  EXPECT_LT((WithoutSag(s, q_link) - q_motor).cwiseAbs().maxCoeff(), 1e-9);
  sim::JointState unused;
  EXPECT_TRUE(TruthAt(s, unused, 0.5).isApprox(WithSag(s, s.trajectory->Position(0.5)), 1e-15));
  const Scenario rigid = LoadScenario(Moving());
  EXPECT_TRUE(WithSag(rigid, q_motor).isApprox(q_motor, 0));
  EXPECT_FALSE(s.belief.IsTruth());
}

// A payload's mass joins its link: the gravity torques grow by exactly J(p)^T m g at the
// payload's point (virtual work, computed here from the Jacobian: a second route), and the
// tracker's model has neither its mass nor its shape.
TEST(RobotBelief, APayloadsMassJoinsItsLink) {
  const std::string payload =
      "belief.robot.unmodelled=[{name: payload, link: link_6, shape: box, size: [0.06, 0.06, "
      "0.04], xyz: [0.03, 0, 0.02], mass_kg: 1.5}]";
  const Scenario with = LoadScenario(Moving(), {payload});
  const Scenario without = LoadScenario(Moving());
  Eigen::VectorXd q(6);
  q << 0.2, 0.5, -0.3, 0.4, 0.7, 0.1;
  const int link = with.robot.LinkIndex("link_6");
  const Eigen::Vector3d p =
      ForwardKinematics(with.robot, q)[static_cast<size_t>(link)] * Eigen::Vector3d(0.03, 0, 0.02);
  const Eigen::Matrix3Xd J = PointJacobian(with.robot, ForwardKinematics(with.robot, q), link, p);
  const Eigen::VectorXd extra = J.transpose() * (1.5 * with.physics.gravity);
  const Eigen::VectorXd tau_with = GravityTorques(with.robot, q, with.physics.gravity);
  const Eigen::VectorXd tau_without = GravityTorques(without.robot, q, without.physics.gravity);
  EXPECT_LT((tau_with - tau_without - extra).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(std::abs(extra[1]), 1.0);  // the shoulder carries it: N m
  EXPECT_NEAR(with.robot.TotalMass(), without.robot.TotalMass() + 1.5, 1e-12);
  EXPECT_NEAR(with.tracker_robot.TotalMass(), without.robot.TotalMass(), 1e-12);
  EXPECT_EQ(ErrorOf([&] {
              LoadScenario(Moving(), {"belief.robot.unmodelled=[{name: p, link: link_6, shape: "
                                      "sphere, radius: 0.02, mass_kg: -1}]"});
            }),
            "--set belief.robot.unmodelled=[{name: p, link: link_6, shape: sphere, radius: 0.02, "
            "mass_kg: -1}]: "
            "belief.robot.unmodelled[0].mass_kg: expected in [0, 1000], got -1");
}

// The tracker fits its own model to what it sees: with every joint zero 1 deg off, its joint
// readings are off by about that, while where it puts the tool stays about right.
TEST(RobotBelief, AWrongRobotCostsJointAccuracyNotTheTool) {
  TempDir dir;
  RunOptions o;
  o.overlays = 0;
  const RunSummary truth = RunScenario(LoadScenario(Moving(), {"duration_s=1"}), dir / "truth", o);
  const RunSummary zero =
      RunScenario(LoadScenario(Moving(), {"duration_s=1", "belief.robot.joint_zero_error_deg=1"}),
                  dir / "zero", o);
  EXPECT_GT(zero.joint_rms_deg_mean, truth.joint_rms_deg_mean + 0.5)
      << truth.joint_rms_deg_mean << " vs " << zero.joint_rms_deg_mean;
  EXPECT_LT(zero.tcp_rms_mm, truth.tcp_rms_mm + 2.0)
      << truth.tcp_rms_mm << " vs " << zero.tcp_rms_mm;
  const nlohmann::json j = nlohmann::json::parse(test::ReadText(dir / "zero/summary.json"));
  EXPECT_DOUBLE_EQ(j["belief"]["robot"]["joint_zero_error_deg"].get<double>(), 1.0);
}

}  // namespace
}  // namespace armsight::harness
