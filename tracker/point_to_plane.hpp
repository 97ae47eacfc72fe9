#pragma once
/// @file The articulated tracker's residual: an observed point against the tangent plane of a
/// model point rigidly attached to a link, and its analytic Jacobian in joint space.
///
///   r(q) = n_w(q) · (p - m_w(q)),   m_w = T_world_link(q) m_link,   n_w = R_world_link(q) n_link.
///
/// For a link twist (v at the link origin o, angular velocity ω), dm_w = v + ω × (m_w - o) and
/// dn_w = ω × n_w, so
///   dr = -n·v + ω·(n × (p - m)) - ω·((m - o) × n) = [-n ; n × (p - o)] · [v ; ω]  =: g · ξ,
/// and with the link's geometric Jacobian ξ = J_link(q) dq (FrameJacobian): dr/dq = gᵀ J_link.
/// The same r serves both directions (observation→model and model→observation); only the
/// pairing differs.

#include "robots/kinematics.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace armsight::tracker {

struct PlaneCorrespondence {
  int link = -1;                                      ///< index into RobotModel::links
  Eigen::Vector3d m_link = Eigen::Vector3d::Zero();   ///< model point, link frame, m
  Eigen::Vector3d n_link = Eigen::Vector3d::UnitZ();  ///< its unit outward normal, link frame
  Eigen::Vector3d p_world = Eigen::Vector3d::Zero();  ///< the observed point, world frame, m
};

/// r = n_w · (p - m_w), m.
inline double PointToPlaneResidual(const Eigen::Isometry3d& T_world_link,
                                   const PlaneCorrespondence& c) {
  return (T_world_link.linear() * c.n_link).dot(c.p_world - T_world_link * c.m_link);
}

/// g = [-n_w ; n_w × (p - o)], the residual's gradient with respect to the link twist [v ; ω]
/// (v: velocity of the link origin o, both in the world frame).
template <typename Scalar>
Eigen::Matrix<Scalar, 6, 1> ResidualTwistGradient(const Eigen::Matrix<Scalar, 3, 1>& n_world,
                                                  const Eigen::Matrix<Scalar, 3, 1>& p_world,
                                                  const Eigen::Matrix<Scalar, 3, 1>& link_origin) {
  Eigen::Matrix<Scalar, 6, 1> g;
  g.template head<3>() = -n_world;
  g.template tail<3>() = n_world.cross(p_world - link_origin);
  return g;
}

/// dr/dq (1 x dof) = gᵀ FrameJacobian(link); `T_world_link` from ForwardKinematics at q.
Eigen::RowVectorXd PointToPlaneJacobian(const RobotModel& robot, const LinkPoses& T_world_link,
                                        const PlaneCorrespondence& c);

}  // namespace armsight::tracker
