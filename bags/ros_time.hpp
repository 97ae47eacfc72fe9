#pragma once
/// @file Seconds <-> ros::Time, shared by the writer and the reader (only they include ROS).

#include <ros/time.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace armsight::bags::detail {

/// The nearest whole nanosecond. Throws for a negative, non-finite or too large time (ROS 1
/// times are unsigned 32-bit seconds).
inline ros::Time ToRosTime(double t) {
  if (!std::isfinite(t) || t < 0 || t >= 4294967295.0) {
    throw std::invalid_argument("time " + std::to_string(t) +
                                " s cannot be a ROS 1 time stamp (0 .. 2^32 s)");
  }
  ros::Time r;
  r.fromNSec(static_cast<std::uint64_t>(std::llround(t * 1e9)));
  return r;
}

inline double ToSeconds(const ros::Time& t) {
  return static_cast<double>(t.sec) + static_cast<double>(t.nsec) * 1e-9;
}

/// A bag's own record time of a message: its stamp, but at least ros::TIME_MIN (1 ns), which is
/// the earliest time rosbag accepts (the simulation clock starts at 0).
inline ros::Time RecordTime(const ros::Time& stamp) {
  return stamp < ros::TIME_MIN ? ros::TIME_MIN : stamp;
}

}  // namespace armsight::bags::detail
