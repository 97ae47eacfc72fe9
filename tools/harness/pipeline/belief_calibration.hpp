#pragma once
/// @file Calibration in the loop: with `belief.extrinsics.calibrate: plane | robot`, the poses the
/// tracker is told are what `armsight calibrate`'s method finds on the scenario's own rendered
/// frames (its sensor noise, the tracker's robot model and believed intrinsics), starting from
/// the truth off by belief.extrinsics.error_mm / error_deg; so the calibration's real error,
/// not an assumed one, reaches the tracker.

#include "harness/scenario/belief.hpp"
#include "harness/scenario/scenario.hpp"

#include <vector>

namespace armsight::harness {

/// ResolveBelief(scenario.belief, scenario.cameras, scenario.seed), with each camera's pose
/// replaced by the calibrated one when belief.extrinsics.calibrate is set. "robot" is the
/// plane method followed by the robot-as-target method (as `armsight calibrate` runs them);
/// a method that does not converge leaves the previous pose (plane result, or the guess), and
/// CameraBelief::calibration says so.
std::vector<CameraBelief> ResolveCameraBeliefs(const Scenario& scenario);

}  // namespace armsight::harness
