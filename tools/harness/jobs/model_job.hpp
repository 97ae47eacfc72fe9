#pragma once
/// @file `armsight model`: a robot's kinematics, link clouds and a picture, written to a folder.

#include "robots/link_cloud.hpp"
#include "robots/robot_model.hpp"

#include <Eigen/Core>
#include <string>

namespace armsight::harness {

struct ModelReportOptions {
  LinkCloudOptions cloud;  ///< link-cloud sampling
  Eigen::VectorXd q;       ///< pose for fk.json, the posed cloud and the picture (rad)
};

/// Writes into `out_dir` (created if needed):
///   fk.json              the `armsight fk` JSON at q
///   link_clouds/L.pcd    each link's cloud model with normals, in its link frame
///   robot_cloud.pcd      all link clouds posed at q, base frame
///   preview.png          four views of the posed clouds, one colour per link
///   report.md            per link: triangles, closed/outward, volume, mass, cloud points
/// Returns the path of report.md. Throws on I/O failure.
std::string WriteModelReport(const RobotModel& model, const ModelReportOptions& options,
                             const std::string& out_dir);

}  // namespace armsight::harness
