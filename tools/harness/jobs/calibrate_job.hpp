#pragma once
/// @file `armsight calibrate`'s file: the extrinsics CalibrateScenario found
/// (harness/pipeline/scenario_calibration.hpp), written as a rig file.

#include "harness/pipeline/scenario_calibration.hpp"

#include <string>
#include <vector>

namespace armsight::harness {

/// The estimated rig in the rig file format (name, preset, xyz, rpy_deg per camera), so that a
/// scenario can use it (`rig: calibrated_rig.yaml`).
void WriteCalibratedRig(const std::string& path, const Scenario& scenario,
                        const std::vector<CameraCalibration>& result);

}  // namespace armsight::harness
