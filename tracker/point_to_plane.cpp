#include "tracker/point_to_plane.hpp"

namespace armsight::tracker {

Eigen::RowVectorXd PointToPlaneJacobian(const RobotModel& robot, const LinkPoses& T_world_link,
                                        const PlaneCorrespondence& c) {
  const Eigen::Isometry3d& T = T_world_link[c.link];
  const Eigen::Vector3d n = T.linear() * c.n_link;
  const Eigen::Matrix<double, 6, 1> g =
      ResidualTwistGradient<double>(n, c.p_world, T.translation());
  return g.transpose() * FrameJacobian(robot, T_world_link, c.link);
}

}  // namespace armsight::tracker
