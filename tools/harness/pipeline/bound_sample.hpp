#pragma once
/// @file The joints' Cramér–Rao bound of one sampled frame set of a run
/// (sim/sensors/cramer_rao.hpp; SimFrameSource::bounds, harness/outputs/cramer_rao_outputs.hpp).

#include <Eigen/Core>

namespace armsight::harness {

struct BoundSample {
  long frame = -1;        ///< the frame set's index, as FrameRecord::index
  long pixels = 0;        ///< the robot pixels it took, all cameras (sim::JointBound::pixels)
  Eigen::VectorXd sigma;  ///< per joint, rad or m; +inf: unobservable
  /// The same over the robot pixels that returned a depth (sim::JointBound::sigma_returned;
  /// size 0 where not computed) and their number.
  Eigen::VectorXd sigma_returned;
  long pixels_returned = 0;
};

}  // namespace armsight::harness
