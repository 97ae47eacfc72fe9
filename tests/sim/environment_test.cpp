#include "sim/world/environment.hpp"

#include "robots/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace armsight::sim {
namespace {

std::string ErrorOf(const Environment& env) {
  try {
    env.ValidateOrThrow();
  } catch (const std::invalid_argument& e) { return e.what(); }
  return "";
}

MovingOccluder Arm() {
  MovingOccluder o;
  o.name = "human_arm";
  o.shape = Shape::Capsule(0.05, 0.3);
  Keyframe a, b, c;
  a.time = 1.0;
  a.position = {0.4, -0.5, 0.3};
  b.time = 2.0;
  b.position = {0.4, 0.5, 0.3};
  b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()));
  c.time = 4.0;
  c.position = {0.4, 0.5, 0.7};
  c.orientation = b.orientation;
  o.path = {a, b, c};
  return o;
}

TEST(Environment, TableTopIsTheWorldPlaneZ0) {
  TableConfig t;
  t.offset_xy = {0.1, -0.2};
  const Eigen::Isometry3d T = t.T_world_table();
  EXPECT_DOUBLE_EQ(T.translation().z(), -0.375);
  const Mesh box = ShapeMesh(t.shape()).Transformed(T);
  const Eigen::AlignedBox3d bounds = Bounds(box);
  EXPECT_NEAR(bounds.max().z(), 0.0, 1e-12);
  EXPECT_NEAR(bounds.min().z(), -0.75, 1e-12);
  EXPECT_NEAR(bounds.min().x(), 0.1 - 0.6, 1e-12);
  EXPECT_NEAR(bounds.max().y(), -0.2 + 0.4, 1e-12);
}

TEST(Environment, ShapeMeshesAreClosedWithTheirSize) {
  const Shape shapes[] = {Shape::Box({0.2, 0.1, 0.4}), Shape::Cylinder(0.05, 0.3),
                          Shape::Capsule(0.05, 0.3), Shape::Sphere(0.1)};
  const Eigen::Vector3d extents[] = {
      {0.2, 0.1, 0.4}, {0.1, 0.1, 0.3}, {0.1, 0.1, 0.4}, {0.2, 0.2, 0.2}};
  for (int i = 0; i < 4; ++i) {
    SCOPED_TRACE(ToString(shapes[i].type));
    const Mesh m = ShapeMesh(shapes[i]);
    EXPECT_TRUE(IsClosedAndConsistent(m));
    EXPECT_GT(SignedVolume(m), 0);
    EXPECT_LT((Bounds(m).sizes() - extents[i]).norm(), 1e-9);  // polygons touch the true extents
  }
}

TEST(Environment, PathPoseInterpolatesAndHoldsOutsideTheKeyframes) {
  const MovingOccluder o = Arm();
  // Before the first and after the last keyframe: held.
  EXPECT_LT((PathPose(o.path, -5).translation() - o.path[0].position).norm(), 1e-15);
  EXPECT_LT((PathPose(o.path, 1.0).translation() - o.path[0].position).norm(), 1e-15);
  EXPECT_LT((PathPose(o.path, 9).translation() - o.path[2].position).norm(), 1e-15);
  // A quarter into the first segment: position a quarter of the way, rotation a quarter of 90°.
  const Eigen::Isometry3d T = PathPose(o.path, 1.25);
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.4, -0.25, 0.3)).norm(), 1e-12);
  const Eigen::AngleAxisd aa(T.linear());
  EXPECT_NEAR(aa.angle(), M_PI / 8, 1e-12);
  EXPECT_LT((aa.axis() - Eigen::Vector3d::UnitX()).norm(), 1e-9);
  // Second segment: pure translation in z, halfway at t = 3.
  const Eigen::Isometry3d U = PathPose(o.path, 3.0);
  EXPECT_LT((U.translation() - Eigen::Vector3d(0.4, 0.5, 0.5)).norm(), 1e-12);
  EXPECT_LT((U.linear() - o.path[1].orientation.toRotationMatrix()).norm(), 1e-12);
  // Exactly at a keyframe.
  EXPECT_LT((PathPose(o.path, 2.0).translation() - o.path[1].position).norm(), 1e-12);
  // One keyframe: a fixed pose.
  EXPECT_LT((PathPose({o.path[1]}, 0.3).translation() - o.path[1].position).norm(), 1e-15);
  EXPECT_THROW(PathPose({}, 0), std::invalid_argument);
}

TEST(Environment, ObjectsAreNumberedObstaclesThenOccluders) {
  Environment env;
  Obstacle box;
  box.name = "box";
  box.shape = Shape::Box({0.1, 0.1, 0.1});
  box.T_world_object.translation() = Eigen::Vector3d(0.3, 0, 0.05);
  env.obstacles.push_back(box);
  env.occluders.push_back(Arm());
  ASSERT_EQ(env.ObjectCount(), 2);
  const auto objects = env.ObjectsAt(1.5);
  EXPECT_EQ(objects[0].name, "box");
  EXPECT_EQ(objects[0].kind, ObjectKind::kObstacle);
  EXPECT_LT((objects[0].T_world_object.translation() - Eigen::Vector3d(0.3, 0, 0.05)).norm(),
            1e-15);
  EXPECT_EQ(objects[1].name, "human_arm");
  EXPECT_EQ(objects[1].kind, ObjectKind::kOccluder);
  EXPECT_EQ(objects[1].shape.type, ShapeType::kCapsule);
  EXPECT_LT((objects[1].T_world_object.translation() - Eigen::Vector3d(0.4, 0, 0.3)).norm(), 1e-12);
  EXPECT_THROW(env.ObjectAt(2, 0), std::out_of_range);
  EXPECT_EQ(ErrorOf(env), "");
}

TEST(Environment, ValidationNamesTheField) {
  Environment env;
  env.table.size.z() = 0;
  EXPECT_EQ(ErrorOf(env), "environment.table.size[2]: expected > 0, got 0");
  env.table.enabled = false;  // a disabled table is not checked
  EXPECT_EQ(ErrorOf(env), "");

  Obstacle o;
  o.name = "post";
  o.shape = Shape::Cylinder(-0.1, 0.5);
  env.obstacles.push_back(o);
  EXPECT_EQ(ErrorOf(env), "environment.obstacles[0].radius: expected > 0, got -0.1");
  env.obstacles[0].shape.radius = 0.1;
  env.obstacles[0].T_world_object.linear() *= 2;
  EXPECT_EQ(ErrorOf(env),
            "environment.obstacles[0].rpy_deg: expected a rigid transform (orthonormal rotation, "
            "det +1), got |R^T R - I| = 5.19615");
  env.obstacles[0].T_world_object.setIdentity();
  env.obstacles.push_back(env.obstacles[0]);
  EXPECT_EQ(ErrorOf(env),
            "environment.obstacles[1].name: expected a unique name (\"table\" is the table's), got "
            "\"post\"");
  env.obstacles[1].name = "table";
  EXPECT_EQ(ErrorOf(env),
            "environment.obstacles[1].name: expected a unique name (\"table\" is the table's), got "
            "\"table\"");
  env.obstacles[1].name = "";
  EXPECT_EQ(ErrorOf(env), "environment.obstacles[1].name: expected a non-empty name, got \"\"");
  env.obstacles.pop_back();

  env.occluders.push_back(Arm());
  env.occluders[0].path[2].time = 2.0;
  EXPECT_EQ(ErrorOf(env),
            "environment.occluders[0].path[2].t: expected > 2 (the previous keyframe), got 2");
  env.occluders[0].path[2].time = 4.0;
  env.occluders[0].path[1].orientation.coeffs() *= 2;
  EXPECT_EQ(ErrorOf(env),
            "environment.occluders[0].path[1].rpy_deg: expected a unit quaternion, got norm 2");
  env.occluders[0].path.clear();
  EXPECT_EQ(ErrorOf(env),
            "environment.occluders[0].path: expected at least one keyframe, got none");
  env.occluders[0] = Arm();
  env.occluders[0].shape = Shape::Capsule(0.05, -1);
  EXPECT_EQ(ErrorOf(env), "environment.occluders[0].length: expected >= 0, got -1");
  env.occluders[0].shape = Shape::Box({0.1, 0.2, 0});
  EXPECT_EQ(ErrorOf(env), "environment.occluders[0].size[2]: expected > 0, got 0");
  env.occluders[0].shape = Shape::Sphere(0.1);
  EXPECT_EQ(ErrorOf(env), "");
}

}  // namespace
}  // namespace armsight::sim
