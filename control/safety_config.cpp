#include "control/safety_config.hpp"

#include "config/check.hpp"

namespace armsight::control {

using config::Range;

namespace {

// The fields of each part, declared once: SafetyFields() reads them from the one `safety:` map,
// and each part's ValidateOrThrow() checks its own (a part is validated alone by its user).
const std::vector<config::Field<SeparationConfig>>& SeparationFields() {
  using P = SeparationConfig;
  const Range kDistance = Range::Closed(0, 10), kTime = Range::Closed(0, 10);
  static const std::vector<config::Field<P>> f = {
      config::Number("human_speed_m_s", &P::human_speed_m_s, Range::Closed(0, 10)),
      config::Number("reaction_time_s", &P::reaction_time_s, kTime),
      config::Number("stopping_time_s", &P::stopping_time_s, kTime),
      config::Number("intrusion_distance_m", &P::intrusion_distance_m, kDistance),
      config::Number("uncertainty_m", &P::uncertainty_m, kDistance),
      config::Number("slow_margin_m", &P::slow_margin_m, kDistance),
      config::Number("resume_margin_m", &P::resume_margin_m, kDistance),
      config::Number("resume_clear_s", &P::resume_clear_s, Range::Closed(0, 60)),
      config::Integer("confirm_frames", &P::confirm_frames, Range::Closed(1, 100)),
  };
  return f;
}

const std::vector<config::Field<ObstacleConfig>>& ObstacleFields() {
  using O = ObstacleConfig;
  static const std::vector<config::Field<O>> f = {
      config::Number("robot_margin_m", &O::robot_margin_m, Range::Closed(0, 1)),
      config::Number("environment_margin_m", &O::environment_margin_m, Range::Closed(0, 1)),
      config::Number("see_through_margin_m", &O::see_through_margin_m, Range::Closed(0, 1)),
      config::Number("voxel_m", &O::voxel_m, Range::Closed(0.001, 1)),
      config::Integer("min_cluster_voxels", &O::min_cluster_voxels, Range::Closed(1, 100000)),
      config::Integer("pixel_stride", &O::pixel_stride, Range::Closed(1, 64)),
  };
  return f;
}

}  // namespace

const std::vector<config::Field<SafetyConfig>>& SafetyFields() {
  using S = SafetyConfig;
  static const std::vector<config::Field<S>> f =
      config::Concat<S>(config::Concat<S>({config::Flag("enabled", &S::enabled)},
                                          config::Nested(&S::separation, SeparationFields())),
                        config::Nested(&S::obstacles, ObstacleFields()));
  return f;
}

void ObstacleConfig::ValidateOrThrow() const {
  config::Validate(*this, ObstacleFields(), "safety.");
  const config::Check c("safety.");
  if (workspace.isEmpty() || !workspace.min().allFinite() || !workspace.max().allFinite()) {
    c.Fail("workspace_max", "finite and > safety.workspace_min on every axis", "an empty box");
  }
}

void SeparationConfig::ValidateOrThrow() const {
  config::Validate(*this, SeparationFields(), "safety.");
}

void SafetyConfig::ValidateOrThrow() const {
  // In SafetyFields() order: the separation fields, then the obstacle fields.
  separation.ValidateOrThrow();
  obstacles.ValidateOrThrow();
}

}  // namespace armsight::control
