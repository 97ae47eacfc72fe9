#include "harness/scenario/joint_args.hpp"
#include "robots/urdf_loader.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight::harness {
namespace {

TEST(JointArgs, DegreesInRadiansOut) {
  UrdfLoadOptions o;
  o.load_geometry = false;
  const RobotModel r = LoadRobot(test::BundledRobot(), o);
  const Eigen::VectorXd q = ParseJointValues(" 90, -45 ,0,0,0,180", r);
  EXPECT_NEAR(q[0], M_PI / 2, 1e-15);
  EXPECT_NEAR(q[1], -M_PI / 4, 1e-15);
  EXPECT_NEAR(q[5], M_PI, 1e-15);
  try {
    ParseJointValues("1,2,3,4,5,", r);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--q: value 6 ('') is not a number");
  }
  try {
    ParseJointValues("1,2,3,4,5,nan", r);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--q: value 6 ('nan') is not a number");
  }
}

}  // namespace
}  // namespace armsight::harness
