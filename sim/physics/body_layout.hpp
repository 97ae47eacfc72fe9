#pragma once
/// @file How a RobotModel becomes rigid bodies for a physics engine: links joined by fixed
/// joints (and massless frames such as flange, tool0, a mounted gripper) are merged into the
/// nearest ancestor whose parent joint moves; each merged body gets its total mass, its inertia
/// in a principal frame at its centre of mass, and its collision shells. Pure geometry (no
/// physics engine), so that the Bullet world and its tests share one definition.

#include "robots/mesh.hpp"
#include "robots/robot_model.hpp"

#include <Eigen/Geometry>

#include <vector>

namespace armsight::sim {

/// Smallest mass (kg) and principal moment (kg m²) given to a moving body, so that a massless
/// moving link (allowed in URDF) still has an invertible articulated inertia.
constexpr double kMinBodyMass = 1e-3;
constexpr double kMinBodyInertia = 1e-7;

/// One convex piece of a body's collision geometry.
struct CollisionShell {
  int link = -1;  ///< the URDF link (RobotModel::links index) it came from
  Mesh mesh;      ///< in the body frame (the body's URDF link frame), m
};

/// One rigid body: the root, or a link whose parent joint moves, with everything fixed to it.
struct RigidBody {
  int link = -1;    ///< the URDF link whose frame is the body frame ("U")
  int joint = -1;   ///< the moving joint above it (RobotModel::joints index); -1 for the root
  int parent = -1;  ///< parent body (index into BodyLayout::bodies); -1 for the root
  /// Pose of the joint frame at zero motion in the parent body frame (fixed joints in between
  /// folded in): T_parentU_joint.
  Eigen::Isometry3d T_parent_joint = Eigen::Isometry3d::Identity();
  std::vector<int> links;  ///< URDF links merged into this body (the body link first)
  double mass = 0;         ///< kg, sum over `links` (before the kMinBodyMass floor)
  /// Principal frame: origin at the centre of mass, axes the inertia's eigenvectors
  /// (right-handed), in the body frame. Bullet's link frame is this frame.
  Eigen::Isometry3d T_body_principal = Eigen::Isometry3d::Identity();
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  ///< kg m², about the COM (no floor)
  std::vector<CollisionShell> shells;
};

struct BodyLayout {
  std::vector<RigidBody> bodies;  ///< parents before children; bodies[0] is the root
  std::vector<int> body_of_link;  ///< per URDF link: the body it belongs to
  /// Per URDF link: its pose in its body's frame (identity for a body's own link).
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> T_body_link;
};

/// Merges fixed joints and splits every link's collision mesh into shells (SplitShells; the
/// bundled meshes are unions of convex primitives, so each shell is taken as convex).
BodyLayout MakeBodyLayout(const RobotModel& model);

/// Symmetric 3x3 inertia -> (R, moments) with inertia = R diag(moments) R^T, R a rotation
/// (det +1), moments ascending.
void Diagonalise(const Eigen::Matrix3d& inertia, Eigen::Matrix3d* R, Eigen::Vector3d* moments);

}  // namespace armsight::sim
