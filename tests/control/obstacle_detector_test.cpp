// The obstacle detector: known-object distances against closed forms; detection on frames the
// simulator renders of the IRB 120 (nothing without an obstacle, noise on or off; a sphere found
// at its analytic distance; a wrong joint estimate shows up as obstacles); the separation and
// the closest point's speed against brute force, omega x r and finite differences.
#include "control/obstacle_detector.hpp"

#include "config/config_error.hpp"
#include "robots/kinematics.hpp"
#include "robots/link_cloud.hpp"
#include "sim/render/frame_memory.hpp"
#include "rendered_obstacles.hpp"
#include "tracker/rendered_frames.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <set>

namespace armsight::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

KnownObject Object(KnownObject::Shape shape, const Eigen::Isometry3d& T) {
  KnownObject o;
  o.name = "o";
  o.shape = shape;
  o.T_base_object = T;
  return o;
}

Eigen::Isometry3d SomePose() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(0.3, -0.2, 0.5));
  T.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  return T;
}

TEST(KnownObject, BoxDistances) {
  const Eigen::Isometry3d T = SomePose();
  KnownObject box = Object(KnownObject::Shape::kBox, T);
  box.size = {0.4, 0.2, 0.1};  // half-edges 0.2, 0.1, 0.05
  EXPECT_NEAR(box.SignedDistance(T * Eigen::Vector3d(0, 0, 0)), -0.05,
              1e-12);  // centre: nearest face z
  EXPECT_NEAR(box.SignedDistance(T * Eigen::Vector3d(0.12, 0, 0)), -0.05, 1e-12);  // z still nearer
  EXPECT_NEAR(box.SignedDistance(T * Eigen::Vector3d(0.18, 0, 0)), -0.02, 1e-12);  // x face nearer
  EXPECT_NEAR(box.SignedDistance(T * Eigen::Vector3d(0.2, 0.03, -0.01)), 0,
              1e-12);                                                           // on the x face
  EXPECT_NEAR(box.SignedDistance(T * Eigen::Vector3d(0.5, 0, 0)), 0.3, 1e-12);  // off a face
  EXPECT_NEAR(box.SignedDistance(T * Eigen::Vector3d(0.5, 0.5, 0.05)), std::hypot(0.3, 0.4),
              1e-12);  // off an edge
  EXPECT_NEAR(box.SignedDistance(T * Eigen::Vector3d(-0.3, 0.2, -0.15)), std::sqrt(3 * 0.01),
              1e-12);  // off a corner
}

TEST(KnownObject, CylinderDistances) {
  const Eigen::Isometry3d T = SomePose();
  KnownObject c = Object(KnownObject::Shape::kCylinder, T);
  c.radius = 0.1;
  c.length = 0.4;  // z in [-0.2, 0.2]
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0, 0, 0)), -0.1, 1e-12);
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0, 0, 0.15)), -0.05, 1e-12);   // cap nearer
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0.06, 0.08, 0.1)), 0, 1e-12);  // on the side
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0.3, 0.4, 0.1)), 0.4, 1e-12);  // off the side
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0.05, 0, -0.5)), 0.3, 1e-12);  // off a cap
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0.4, 0, 0.6)), 0.5,
              1e-12);  // off the rim (0.3, 0.4)
}

TEST(KnownObject, SphereAndCapsuleDistances) {
  const Eigen::Isometry3d T = SomePose();
  KnownObject s = Object(KnownObject::Shape::kSphere, T);
  s.radius = 0.2;
  EXPECT_NEAR(s.SignedDistance(T * Eigen::Vector3d(0, 0, 0)), -0.2, 1e-12);
  EXPECT_NEAR(s.SignedDistance(T * Eigen::Vector3d(0.12, 0.16, 0)), 0, 1e-12);
  EXPECT_NEAR(s.SignedDistance(T * Eigen::Vector3d(0, 0.3, 0.4)), 0.3, 1e-12);
  KnownObject c = Object(KnownObject::Shape::kCapsule, T);
  c.radius = 0.1;
  c.length = 0.4;  // axis segment z in [-0.2, 0.2], caps to +-0.3
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0, 0, 0.1)), -0.1, 1e-12);
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0, 0, 0.3)), 0, 1e-12);         // cap tip
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0.3, 0.4, -0.1)), 0.4, 1e-12);  // off the side
  EXPECT_NEAR(c.SignedDistance(T * Eigen::Vector3d(0.3, 0, 0.6)), 0.5 - 0.1,
              1e-12);  // off a cap: (0.3, 0.4)
}

TEST(ObstacleDetectorConfig, BadValuesNameTheField) {
  const RobotModel robot = LoadRobot(test::BundledRobot());
  ObstacleConfig c;
  c.voxel_m = 0;
  try {
    ObstacleDetector d(robot, {}, c);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "safety.voxel_m: expected in [0.001, 1], got 0");
  }
  c = ObstacleConfig{};
  c.min_cluster_voxels = 0;
  EXPECT_THROW(ObstacleDetector(robot, {}, c), config::ConfigError);
  c = ObstacleConfig{};
  c.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, -1, 1));
  try {
    ObstacleDetector d(robot, {}, c);
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "safety.workspace_max: expected finite and > safety.workspace_min on every axis, "
                 "got an empty box");
  }
  KnownObject bad = Object(KnownObject::Shape::kSphere, Eigen::Isometry3d::Identity());
  bad.name = "ball";
  bad.radius = -1;
  try {
    ObstacleDetector d(robot, {bad}, ObstacleConfig{});
    FAIL() << "no error";
  } catch (const config::ConfigError& e) {
    EXPECT_STREQ(e.what(), "known_objects[0] (ball).radius: expected > 0, got -1");
  }
}

// ---- Rendered worlds --------------------------------------------------------------------

TEST_F(Rendered, NoObstacleLeavesNothingAtTheTruePose) {
  const std::vector<Eigen::VectorXd> poses = {Q({0, 0, 0, 0, 0, 0}),
                                              Q({0.5, -0.3, 0.4, 0.8, 0.6, -1.0}),
                                              Q({-0.6, 0.4, -0.3, -0.5, -0.9, 1.2})};
  for (size_t i = 0; i < poses.size(); ++i) {
    for (auto* world : {ideal_.get(), noisy_.get()}) {
      const tracker::FrameSet frames = world->Render(poses[i], 0, 7 + i);
      const ObstacleCloud out = detector_->Detect(frames, poses[i]);
      SCOPED_TRACE("pose " + std::to_string(i) + (world == ideal_.get() ? " ideal" : " noisy"));
      EXPECT_GT(out.observed, 10000);  // the robot and the table are seen
      EXPECT_EQ(out.clusters, 0);
      EXPECT_TRUE(out.points.empty());
      const Separation s = detector_->Separate(out, poses[i], Eigen::VectorXd::Zero(6));
      EXPECT_EQ(s.distance_m, kInf);
    }
  }
}

TEST_F(Rendered, FindsASphereAtItsDistance) {
  const Eigen::VectorXd q = Q({0.0, 0.2, -0.2, 0, 0.4, 0});
  const LinkPoses T = ForwardKinematics(robot(), q);
  // The sphere (radius 5 cm) with its centre 0.35 m from the robot's surface, so its own surface
  // 0.30 m away: bisection along a ray from a link's origin. The rays run to the robot's -y side,
  // where the front camera sees the side of the sphere that faces the robot (a camera sees only
  // what faces it: with that side hidden the distance comes out up to ~2.5 cm long).
  const struct {
    const char* from;
    Eigen::Vector3d dir;
  } placements[] = {{"link_3", Eigen::Vector3d(0, -1, 0)},
                    {"link_5", Eigen::Vector3d(0.5, -1, 0.3)}};
  for (const auto& placement : placements) {
    SCOPED_TRACE(placement.from);
    const Eigen::Vector3d from = T[robot().LinkIndex(placement.from)].translation(),
                          dir = placement.dir.normalized();
    double lo = 0, hi = 1;
    for (int i = 0; i < 40; ++i)
      ((MeshDistance(q, from + 0.5 * (lo + hi) * dir).first < 0.35) ? lo : hi) = 0.5 * (lo + hi);
    const Eigen::Vector3d centre = from + 0.5 * (lo + hi) * dir;
    const auto [centre_distance, nearest_link] = MeshDistance(q, centre);
    ASSERT_NEAR(centre_distance, 0.35, 1e-6);

    tracker::test::RenderedWorld& world = *noisy_;
    sim::Obstacle ball;
    ball.name = "ball";
    ball.shape = sim::Shape::Sphere(0.05);
    ball.T_world_object = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
    world.environment().obstacles = {ball};
    world.RebuildScene();
    const tracker::FrameSet frames = world.Render(q, 0, 3);
    world.environment().obstacles.clear();
    world.RebuildScene();

    const ObstacleCloud out = detector_->Detect(frames, q);
    EXPECT_EQ(out.clusters, 1);
    ASSERT_GE(out.points.size(), 4u);
    for (const Eigen::Vector3d& p : out.points)
      EXPECT_LT((p - centre).norm(), 0.05 + 0.03);  // only the ball
    const Separation s = detector_->Separate(out, q, Eigen::VectorXd::Zero(6));
    EXPECT_NEAR(s.distance_m, centre_distance - 0.05, 0.02);
    EXPECT_EQ(s.link, nearest_link);
    EXPECT_EQ(s.per_link_m[s.link], s.distance_m);
    for (double d : s.per_link_m) EXPECT_GE(d, s.distance_m);
    EXPECT_LT(MeshDistance(q, s.robot_point).first, 0.005);  // on the robot's surface
    EXPECT_NEAR((s.obstacle_point - centre).norm(), 0.05,
                0.02);  // on the ball's surface (a voxel mean, noisy)
    EXPECT_EQ(s.robot_speed_m_s, 0);
  }
}

TEST_F(Rendered, AWrongJointEstimateShowsTheRobotAsObstacles) {
  const Eigen::VectorXd q = Q({0.2, 0.6, 0.2, 0, 0.5, 0});  // the arm reaching forward
  const tracker::FrameSet frames = ideal_->Render(q, 0, 5);
  Eigen::VectorXd wrong = q;
  wrong[0] += 10 * M_PI / 180;
  const ObstacleCloud out = detector_->Detect(frames, wrong);
  EXPECT_GE(out.clusters, 1);
  EXPECT_GT(out.points.size(), 20u);
  // What is left is the robot where it really is.
  for (const Eigen::Vector3d& p : out.points) EXPECT_LT(MeshDistance(q, p).first, 0.04);
  EXPECT_LT(detector_->Separate(out, q, Eigen::VectorXd::Zero(6)).distance_m, 0.02);
}

TEST_F(Rendered, BadDepthContributesNothing) {
  tracker::FrameSet frames = ideal_->Render(Q({0, 0, 0, 0, 0, 0}), 0, 1);
  ASSERT_EQ(frames.frames.size(), 2u);
  tracker::DepthFrame& a = frames.frames[0];
  for (size_t i = 0; i < a.depth.size(); ++i) {
    a.depth[i] = i % 4 == 0   ? std::nanf("")
                 : i % 4 == 1 ? 0.0f
                 : i % 4 == 2 ? -1.0f
                              : std::numeric_limits<float>::infinity();
  }
  frames.frames[1].depth.resize(17);  // wrong size
  tracker::DepthFrame empty;
  empty.intrinsics.width = 0;
  frames.frames.push_back(empty);
  const ObstacleCloud out = detector_->Detect(frames, Q({0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(out.observed, 0);
  EXPECT_EQ(out.clusters, 0);
  EXPECT_TRUE(out.points.empty());
  EXPECT_NO_THROW(detector_->Detect(tracker::FrameSet{}, Q({0, 0, 0, 0, 0, 0})));
}

// ---- Clusters and separation without rendering -------------------------------------------

/// A frame of one camera looking down at the points it is given (each its own pixel).
tracker::FrameSet LookingDown(const std::vector<Eigen::Vector3d>& points_world, double height) {
  tracker::DepthFrame f;
  f.intrinsics.width = 640;
  f.intrinsics.height = 480;
  f.T_world_camera =
      LookAt(Eigen::Vector3d(0, 0, height), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitY());
  f.depth.assign(640 * 480, 0.0f);
  const Eigen::Isometry3d T_camera_world = f.T_world_camera.inverse();
  for (const Eigen::Vector3d& p : points_world) {
    const Eigen::Vector3d c = T_camera_world * p;
    const int u = static_cast<int>(std::lround(f.intrinsics.fx * c.x() / c.z() + f.intrinsics.cx));
    const int v = static_cast<int>(std::lround(f.intrinsics.fy * c.y() / c.z() + f.intrinsics.cy));
    if (u >= 0 && v >= 0 && u < 640 && v < 480)
      f.depth[static_cast<size_t>(v) * 640 + u] = static_cast<float>(c.z());
  }
  tracker::FrameSet s;
  s.frames.push_back(f);
  return s;
}

TEST(ObstacleDetector, DropsSmallClustersAndKeepsBigOnes) {
  const RobotModel robot = LoadRobot(test::BundledRobot());
  ObstacleConfig c;
  c.pixel_stride = 1;
  c.min_cluster_voxels = 4;
  const ObstacleDetector detector(robot, {}, c);
  // A 3 x 3 voxel patch far from the robot (3 points a voxel, 9 voxels), and two lone voxels.
  // The points sit at least 8 mm inside their voxels: the pixel grid (3.8 mm at 2 m) moves them
  // by less.
  std::vector<Eigen::Vector3d> pts;
  const std::vector<Eigen::Vector2d> offsets = {{0.008, 0.008}, {0.022, 0.012}, {0.012, 0.022}};
  for (int x = 0; x < 3; ++x) {
    for (int y = 0; y < 3; ++y) {
      for (const Eigen::Vector2d& o : offsets)
        pts.emplace_back(0.9 + 0.03 * x + o.x(), 0.6 + 0.03 * y + o.y(), 0.6);
    }
  }
  pts.emplace_back(-0.9 + 0.015, 0.6 + 0.015, 0.6);
  pts.emplace_back(-0.6 + 0.015, -0.6 + 0.015, 0.6);
  const tracker::FrameSet frames = LookingDown(pts, 2.6);
  const ObstacleCloud out = detector.Detect(frames, Eigen::VectorXd::Zero(6));
  EXPECT_EQ(out.observed, static_cast<long>(pts.size()));
  EXPECT_EQ(out.unexplained, static_cast<long>(pts.size()));
  EXPECT_EQ(out.clusters, 1);
  ASSERT_EQ(out.points.size(), 9u);
  for (const Eigen::Vector3d& p : out.points) {
    EXPECT_GT(p.x(), 0.9);
    EXPECT_LT(p.x(), 0.99);
    EXPECT_NEAR(p.z(), 0.6, 1e-5);
  }
  // Deterministic.
  const ObstacleCloud again = detector.Detect(frames, Eigen::VectorXd::Zero(6));
  ASSERT_EQ(again.points.size(), out.points.size());
  for (size_t i = 0; i < out.points.size(); ++i) EXPECT_EQ(again.points[i], out.points[i]);
  // A known object over the patch explains it.
  KnownObject box;
  box.name = "box";
  box.T_base_object = Eigen::Translation3d(0.945, 0.645, 0.55) * Eigen::Isometry3d::Identity();
  box.size = {0.2, 0.2, 0.1};  // top at z = 0.6: the patch is on its surface
  const ObstacleDetector with_box(robot, {box}, c);
  EXPECT_EQ(with_box.Detect(frames, Eigen::VectorXd::Zero(6)).clusters, 0);
}

TEST(ObstacleDetector, SeparationMatchesBruteForceOverTheLinkSamples) {
  const RobotModel robot = LoadRobot(test::BundledRobot());
  const ObstacleDetector detector(robot, {}, ObstacleConfig{});
  LinkCloudOptions options;
  options.resolution = 0.015;
  options.view_subdivisions = 1;
  std::vector<SurfaceCloud> samples;
  for (const Link& l : robot.links)
    samples.push_back(l.visual.empty() ? SurfaceCloud{} : SampleLinkCloud(l.visual, options));

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 0.8), h(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = RandomConfiguration(robot, rng);
    ObstacleCloud cloud;
    for (int i = 0; i < 50; ++i) cloud.points.emplace_back(u(rng), u(rng), h(rng));
    const Separation s = detector.Separate(cloud, q, Eigen::VectorXd::Zero(6));
    const LinkPoses T = ForwardKinematics(robot, q);
    double best = kInf;
    for (size_t l = 0; l < robot.links.size(); ++l) {
      double link_best = kInf;
      for (const Eigen::Vector3d& o : cloud.points) {
        for (const Eigen::Vector3d& p : samples[l].points)
          link_best = std::min(link_best, (T[l] * p - o).norm());
      }
      if (std::isinf(link_best)) {
        EXPECT_EQ(s.per_link_m[l], kInf) << "link " << l;  // no geometry
      } else {
        EXPECT_NEAR(s.per_link_m[l], link_best, 1e-9) << "link " << l;
      }
      best = std::min(best, link_best);
    }
    EXPECT_NEAR(s.distance_m, best, 1e-9);
    EXPECT_NEAR((s.robot_point - s.obstacle_point).norm(), s.distance_m, 1e-9);
  }
  // No obstacle: nothing near.
  const Separation none =
      detector.Separate(ObstacleCloud{}, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(6));
  EXPECT_EQ(none.distance_m, kInf);
  EXPECT_EQ(none.link, -1);
  ASSERT_EQ(none.per_link_m.size(), robot.links.size());
  for (double d : none.per_link_m) EXPECT_EQ(d, kInf);
  EXPECT_THROW(
      detector.Separate(ObstacleCloud{}, Eigen::VectorXd::Zero(6), Eigen::VectorXd::Zero(5)),
      std::invalid_argument);
}

TEST(ObstacleDetector, ClosestPointSpeedIsOmegaCrossR) {
  const RobotModel robot = LoadRobot(test::BundledRobot());
  const ObstacleDetector detector(robot, {}, ObstacleConfig{});
  Eigen::VectorXd q(6);
  q << 0.1, 0.3, -0.2, 0, 0.5, 0;
  const LinkPoses T = ForwardKinematics(robot, q);
  // An obstacle beside the forearm, off in +y of the base: joint 1 turning at +omega swings the
  // arm towards it (the robot points move along z x r).
  const Eigen::Vector3d target =
      T[robot.LinkIndex("link_4")].translation() + Eigen::Vector3d(0, 0.25, 0);
  ObstacleCloud cloud;
  cloud.points.push_back(target);
  const double omega = 0.8;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(6);
  qd[0] = omega;
  const Separation s = detector.Separate(cloud, q, qd);
  ASSERT_GE(s.link, 0);
  // Joint 1 turns about the base z axis through the base origin: v = omega z x r.
  const Eigen::Vector3d v = omega * Eigen::Vector3d::UnitZ().cross(s.robot_point);
  const Eigen::Vector3d towards = (s.obstacle_point - s.robot_point).normalized();
  ASSERT_GT(v.dot(towards), 0.05);
  EXPECT_NEAR(s.robot_speed_m_s, v.dot(towards), 1e-9);
  // Finite differences of the robot point, rigidly on its link.
  const double h = 1e-7;
  Eigen::VectorXd q2 = q;
  q2[0] += h;
  const Eigen::Vector3d p_link = T[s.link].inverse() * s.robot_point;
  const Eigen::Vector3d v_fd =
      (ForwardKinematics(robot, q2)[s.link] * p_link - s.robot_point) / h * omega;
  EXPECT_NEAR(s.robot_speed_m_s, v_fd.dot(towards), 1e-5);
  // Turning the other way moves it away: 0.
  EXPECT_EQ(detector.Separate(cloud, q, -qd).robot_speed_m_s, 0);
}

}  // namespace
}  // namespace armsight::control
