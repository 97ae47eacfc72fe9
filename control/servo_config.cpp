#include "control/servo_config.hpp"

#include "config/check.hpp"

#include <cmath>
#include <string>

namespace armsight::control {

using config::Range;

const std::vector<config::Field<ServoConfig>>& ServoFields() {
  using S = ServoConfig;
  static const std::vector<config::Field<S>> f = {
      config::Flag("enabled", &S::enabled),
      config::Number("gain", &S::gain, Range::Closed(0.01, 100)),
      config::Angle("dead_band_deg", &S::dead_band, Range::Closed(0, 10)),
      config::Angle("max_std_deg", &S::max_std, Range::Above(0)),
      config::Integer("unobservable_frames", &S::unobservable_frames, Range::Closed(1, 1000)),
      config::Integer("resume_frames", &S::resume_frames, Range::Closed(1, 1000)),
      config::Flag("latency_compensation", &S::latency_compensation),
  };
  return f;
}

void ServoConfig::ValidateOrThrow(int dof) const {
  config::Validate(*this, ServoFields(), "servo.");
  const config::Check c("servo.");
  const auto per_joint = [&](const std::string& field, const Eigen::VectorXd& v, double scale) {
    if (v.size() == 0) return;
    c.Require(v.size() == 1 || v.size() == dof, field, "1 or " + std::to_string(dof) + " values",
              static_cast<double>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) c.InRange(field, v[i], Range::Above(0), scale);
  };
  per_joint("max_velocity_deg_s", max_velocity, config::kDegree);
  per_joint("max_acceleration_deg_s2", max_acceleration, config::kDegree);
  if (target_kind == TargetKind::kJoints) {
    c.Require(target_q.size() == dof, "target_deg", std::to_string(dof) + " values",
              static_cast<double>(target_q.size()));
    for (Eigen::Index i = 0; i < target_q.size(); ++i)
      c.InRange("target_deg", target_q[i], Range::Finite(), config::kDegree);
  } else {
    c.Require(T_base_tcp_target.matrix().allFinite(), "target_tcp", "a finite pose", NAN);
  }
  for (int j : required_joints)
    c.Require(j >= 0 && j < dof, "required_joints", "joints 1.." + std::to_string(dof), j + 1);
}

}  // namespace armsight::control
