#include "harness/jobs/calibrate_job.hpp"

#include "calibration/calibration_pose.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace armsight::harness {

void WriteCalibratedRig(const std::string& path, const Scenario& s,
                        const std::vector<CameraCalibration>& result) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path);
  f << std::setprecision(10)
    << "# Extrinsics estimated by `armsight calibrate` (robot as target), from " << s.file
    << ".\n# Use it as a scenario's `rig:`.\ncameras:\n";
  for (size_t i = 0; i < result.size(); ++i) {
    const sim::CameraConfig& c = s.cameras[i];
    const Eigen::Isometry3d& T = result[i].T_world_camera_robot;
    const Eigen::Vector3d rpy = calibration::CameraRollPitchYaw(T) * 180.0 / M_PI;
    f << "  - name: " << c.name << "\n    preset: " << c.preset << "\n    rate_hz: " << c.rate_hz
      << "\n    xyz: [" << T.translation().x() << ", " << T.translation().y() << ", "
      << T.translation().z() << "]\n    rpy_deg: [" << rpy.x() << ", " << rpy.y() << ", " << rpy.z()
      << "]\n";
  }
  if (!f) throw std::runtime_error("error writing " + path);
}

}  // namespace armsight::harness
