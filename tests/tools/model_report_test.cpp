#include "harness/jobs/model_job.hpp"
#include "harness/scenario/robot_args.hpp"
#include "robots/surface_cloud.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

namespace armsight::harness {
namespace {

TEST(ModelReport, WritesCloudsPictureAndReport) {
  test::TempDir dir;
  const RobotModel r = LoadRobotWithTool(BundledRobotPath(), "gripper", true);
  ModelReportOptions o;
  o.cloud.resolution = 0.008;
  o.q = Eigen::VectorXd::Zero(r.dof());
  WriteModelReport(r, o, dir / "out");
  for (const char* f : {"fk.json", "preview.png", "report.md", "robot_cloud.pcd",
                        "link_clouds/link_3.pcd", "link_clouds/gripper_base.pcd"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / ("out/" + std::string(f)))) << f;
  }
  // The posed cloud at home: everything above the floor, the gripper tip near x = 0.474.
  const SurfaceCloud all = ReadPcd(dir / "out/robot_cloud.pcd");
  double max_x = -1;
  for (const auto& p : all.points) {
    EXPECT_GE(p.z(), -1e-6);
    max_x = std::max(max_x, p.x());
  }
  EXPECT_NEAR(max_x, 0.374 + 0.100, 0.005);
  EXPECT_NE(test::ReadText(dir / "out/report.md").find("| link_6 |"), std::string::npos);
}

}  // namespace
}  // namespace armsight::harness
