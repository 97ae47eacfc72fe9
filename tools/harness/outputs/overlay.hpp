#pragma once
/// @file The paper's Fig. 1 for a person: a camera's captured depth (grey, near = light) with the
/// robot's link model clouds, posed at the tracker's estimate, drawn over it in one colour per
/// link, only the points facing that camera and not hidden behind the captured surface.

#include "robots/robot_model.hpp"
#include "robots/surface_cloud.hpp"
#include "tracker/depth_frame.hpp"

#include <string>
#include <vector>

namespace armsight::harness {

/// Per link (index into RobotModel::links): its model cloud in the link frame (empty: none).
std::vector<SurfaceCloud> OverlayModels(const RobotModel& robot, double resolution_m = 0.006);

/// Writes the overlay PNG for `frame` with the robot at `q`. Throws std::runtime_error naming
/// the file when it cannot be written.
void WriteOverlay(const std::string& png_path, const tracker::DepthFrame& frame,
                  const RobotModel& robot, const std::vector<SurfaceCloud>& models,
                  const Eigen::VectorXd& q, const std::string& title);

}  // namespace armsight::harness
