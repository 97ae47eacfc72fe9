#pragma once
/// @file Candidate obstacles: the points of a frame set that the tracked robot does not explain.
/// Observed cloud (every camera, back-projected with what the tracker is told) minus the robot
/// model posed at the estimate (within robot_margin_m of a link's surface) minus the known static
/// environment (within environment_margin_m of, or inside, a known object), cropped to the
/// monitored workspace; what is left is voxelised and voxel clusters smaller than
/// min_cluster_voxels (sensor noise, flying pixels) are dropped. Then the minimum distance of
/// every link of the posed robot to those points, and how fast the closest robot point moves
/// towards them.

#include "control/safety_config.hpp"
#include "robots/kinematics.hpp"
#include "robots/robot_model.hpp"
#include "robots/surface_cloud.hpp"
#include "tracker/depth_frame.hpp"

#include <Eigen/Geometry>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace armsight::control {

/// A static object the cell knows (table, fixture), base frame. Box: `size` (full edges) about
/// its centre; cylinder and capsule: `radius` and `length` (the capsule's straight part) along
/// the object's z axis; sphere: `radius`.
struct KnownObject {
  enum class Shape { kBox, kCylinder, kSphere, kCapsule };
  std::string name;
  Shape shape = Shape::kBox;
  Eigen::Isometry3d T_base_object = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  double radius = 0, length = 0;
  /// m: signed distance of `p_base` to the surface (negative inside).
  double SignedDistance(const Eigen::Vector3d& p_base) const;
};

struct ObstacleCloud {
  std::vector<Eigen::Vector3d> points;  ///< base frame, one per kept voxel (the mean of its points)
  int clusters = 0;                     ///< voxel clusters kept
  long unexplained = 0;                 ///< points left before the cluster filter
  long observed = 0;                    ///< points inside the workspace
};

struct Separation {
  /// m: the smallest distance between an obstacle point and the robot's surface; +inf: none.
  double distance_m = std::numeric_limits<double>::infinity();
  int link = -1;  ///< RobotModel::links index of the closest link
  Eigen::Vector3d robot_point = Eigen::Vector3d::Zero();     ///< base frame
  Eigen::Vector3d obstacle_point = Eigen::Vector3d::Zero();  ///< base frame
  /// m/s: speed of the closest robot point towards the obstacle point (J(q) qd along the line
  /// between them; >= 0, 0 when moving away).
  double robot_speed_m_s = 0;
  std::vector<double>
      per_link_m;  ///< per RobotModel::links entry (+inf: no geometry or no obstacle)
};

class ObstacleDetector {
 public:
  /// Samples every link's surface of `model` (its visual meshes; the model must outlive the
  /// detector) at about 1.5 cm. Throws config::ConfigError for a bad config or a bad known
  /// object ("known_objects[0] (ball).radius: expected > 0, got -1").
  ObstacleDetector(const RobotModel& model, std::vector<KnownObject> known, ObstacleConfig config);
  ~ObstacleDetector();

  /// The unexplained points of `frames` with the robot at `q` (rad). Frames of the wrong size or
  /// with no valid pixel contribute nothing; never throws for bad depth (std::invalid_argument
  /// only for a bad q). Deterministic: points in voxel order (x, then y, then z index).
  ObstacleCloud Detect(const tracker::FrameSet& frames, const Eigen::VectorXd& q) const;
  /// Distances from `obstacles` to every link at `q`, and the closest point's speed at `qd`.
  /// The distance is to the nearest link surface sample: longer than the distance to the mesh
  /// by about h^2 / (4 d) for samples h apart (about 1 mm at 5 cm), by up to ~h/2 at contact.
  /// Only the cameras' side of an obstacle is in the cloud, so a hidden near side makes it longer
  /// too (the uncertainty Z of the monitor is to cover both). Throws std::invalid_argument for a
  /// bad q or qd, or a non-finite obstacle point.
  Separation Separate(const ObstacleCloud& obstacles, const Eigen::VectorXd& q,
                      const Eigen::VectorXd& qd) const;

  const std::vector<KnownObject>& known() const { return known_; }
  /// Every link's sampled surface, link frame (per RobotModel::links entry; empty: no geometry).
  const std::vector<SurfaceCloud>& link_surfaces() const { return link_surfaces_; }

 private:
  struct ShadowMap;  ///< one camera's coarse z-buffer of the posed robot
  bool SeenThrough(const tracker::FrameSet& frames, size_t from,
                   const Eigen::Vector3d& p_base) const;
  std::vector<ShadowMap> Shadows(const tracker::FrameSet& frames,
                                 const LinkPoses& T_base_link) const;

  const RobotModel& model_;
  std::vector<KnownObject> known_;
  ObstacleConfig config_;
  std::vector<SurfaceCloud> link_surfaces_;             ///< per RobotModel::links entry, link frame
  struct LinkIndex;                                     ///< a link's k-d tree and bounding sphere
  std::vector<std::unique_ptr<LinkIndex>> link_index_;  ///< links with samples, in link order
};

}  // namespace armsight::control
