#pragma once
/// @file The obstacle detector's rendered test world: the IRB 120 and the bundled rig (two
/// R200s), with its structured-light model and ideal, and a detector whose one known object is
/// the table (tests/control/obstacle_detector_test.cpp, obstacle_rules_test.cpp).

#include "control/obstacle_detector.hpp"
#include "robots/kinematics.hpp"
#include "robots/link_cloud.hpp"
#include "tracker/rendered_frames.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <utility>

namespace armsight::control {

/// The bundled rig (two R200s) and robot; the table is the one known object.
class Rendered : public ::testing::Test {
 public:
  /// The world's table as a known object.
  static KnownObject Table(tracker::test::RenderedWorld& world) {
    KnownObject t;
    t.name = "table";
    t.shape = KnownObject::Shape::kBox;
    t.T_base_object = world.environment().table.T_world_table();
    t.size = world.environment().table.size;
    return t;
  }

 protected:
  static void SetUpTestSuite() {
    noisy_ = std::make_unique<tracker::test::RenderedWorld>();  // the rig's structured-light model
    ideal_ = std::make_unique<tracker::test::RenderedWorld>("paper_2xr200.yaml", "ideal");
    detector_ = std::make_unique<ObstacleDetector>(
        noisy_->robot(), std::vector<KnownObject>{Table(*noisy_)}, ObstacleConfig{});
  }
  static void TearDownTestSuite() {
    detector_.reset();
    noisy_.reset();
    ideal_.reset();
  }
  static const RobotModel& robot() { return noisy_->robot(); }
  static Eigen::VectorXd Q(std::initializer_list<double> v) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(v.size()));
    int i = 0;
    for (double x : v) q[i++] = x;
    return q;
  }
  /// m: distance from `p` to the posed robot's mesh surface (brute force over triangles), and
  /// the link it is nearest.
  static std::pair<double, int> MeshDistance(const Eigen::VectorXd& q, const Eigen::Vector3d& p) {
    const LinkPoses T = ForwardKinematics(robot(), q);
    std::pair<double, int> best{std::numeric_limits<double>::infinity(), -1};
    for (size_t l = 0; l < robot().links.size(); ++l) {
      if (robot().links[l].visual.empty()) continue;
      const Eigen::Vector3d p_link = T[l].inverse() * p;
      const double d = (ClosestPointOnMesh(robot().links[l].visual, p_link) - p_link).norm();
      if (d < best.first) best = {d, static_cast<int>(l)};
    }
    return best;
  }

  static inline std::unique_ptr<tracker::test::RenderedWorld> noisy_, ideal_;
  static inline std::unique_ptr<ObstacleDetector> detector_;
};

}  // namespace armsight::control
