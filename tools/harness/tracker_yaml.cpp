#include "harness/tracker_yaml.hpp"

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

namespace armsight::harness {

namespace {

constexpr double kDeg = M_PI / 180.0;

/// One settable field: its YAML name and how to read it into the config.
template <typename Config>
struct Field {
  const char* name;
  std::function<void(Config&, const YAML::Node&, const sim::YamlReader&, const std::string&)> read;
};

template <typename Config>
Field<Config> Num(const char* name, double Config::*member, double scale = 1.0) {
  return {name, [=](Config& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
            c.*member = r.Number(m, name, path) * scale;
          }};
}
template <typename Config>
Field<Config> Int(const char* name, int Config::*member) {
  return {name, [=](Config& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
            c.*member = r.Integer(m, name, path, c.*member);
          }};
}
template <typename Config>
Field<Config> Flag(const char* name, bool Config::*member) {
  return {name, [=](Config& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
            c.*member = r.Bool(m, name, path, c.*member);
          }};
}
/// Fields of the nested back-projection config.
template <typename Config>
std::vector<Field<Config>> BackProjectionFields(tracker::BackProjectionConfig Config::*bp) {
  using B = tracker::BackProjectionConfig;
  auto num = [bp](const char* name, double B::*member) -> Field<Config> {
    return {name, [=](Config& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
              (c.*bp).*member = r.Number(m, name, path);
            }};
  };
  return {
      {"pixel_stride", [bp](Config& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
         (c.*bp).pixel_stride = r.Integer(m, "pixel_stride", path, (c.*bp).pixel_stride);
       }},
      num("table_clearance_m", &B::table_clearance_m), num("table_z_m", &B::table_z_m),
      num("min_depth_m", &B::min_depth_m), num("max_depth_m", &B::max_depth_m),
  };
}

template <typename Config>
void Apply(const YAML::Node& node, const sim::YamlReader& r, const std::string& path, const std::vector<Field<Config>>& fields,
           Config& c) {
  if (!node.IsMap()) r.Fail(node, path, "expected a map of settings");
  std::vector<std::string> names;
  for (const auto& f : fields) names.push_back(f.name);
  r.CheckKeys(node, path, names);  // unknown keys, with the nearest valid name
  for (const auto& f : fields) {
    if (node[f.name]) f.read(c, node, r, path);
  }
}

std::vector<Field<tracker::ArticulatedConfig>> ArticulatedFields() {
  using A = tracker::ArticulatedConfig;
  std::vector<Field<A>> f = {
      Int("max_observed_points", &A::max_observed_points), Int("min_observed_points", &A::min_observed_points),
      Num("model_resolution_m", &A::model_resolution_m), Int("model_view_subdivisions", &A::model_view_subdivisions),
      Num("model_to_observation_spacing_m", &A::model_to_observation_spacing_m),
      {"search", [](A& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
         const std::string s = r.Text(m, "search", path);
         if (s == "distance_field") c.search = tracker::CorrespondenceSearch::kDistanceField;
         else if (s == "kd_tree") c.search = tracker::CorrespondenceSearch::kKdTree;
         else r.Fail(m["search"], path + ".search", "expected distance_field or kd_tree, got '" + s + "'");
       }},
      Num("field_voxel_m", &A::field_voxel_m), Num("max_correspondence_m", &A::max_correspondence_m),
      {"loss", [](A& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
         const std::string s = r.Text(m, "loss", path);
         if (s == "huber") c.loss = tracker::RobustLoss::kHuber;
         else if (s == "tukey") c.loss = tracker::RobustLoss::kTukey;
         else r.Fail(m["loss"], path + ".loss", "expected huber or tukey, got '" + s + "'");
       }},
      Num("loss_scale_m", &A::loss_scale_m), Num("occlusion_margin_m", &A::occlusion_margin_m),
      Num("observation_to_model_weight", &A::observation_to_model_weight),
      Num("model_to_observation_weight", &A::model_to_observation_weight), Int("max_iterations", &A::max_iterations),
      Num("initial_damping", &A::initial_damping), Num("damping_factor", &A::damping_factor),
      Num("max_step_deg", &A::max_step_rad, kDeg), Int("max_step_retries", &A::max_step_retries),
      Num("step_tolerance_deg", &A::step_tolerance_rad, kDeg), Num("cost_tolerance", &A::cost_tolerance),
      Num("residual_sigma_m", &A::residual_sigma_m), Num("prediction_weight", &A::prediction_weight),
      Num("process_acceleration_std_deg_s2", &A::process_acceleration_std, kDeg),
      Num("initial_velocity_std_deg_s", &A::initial_velocity_std, kDeg), Num("reset_std_deg", &A::reset_std_rad, kDeg),
      Num("manoeuvre_gate_sigma", &A::manoeuvre_gate_sigma), Num("confirm_step_deg", &A::confirm_step_rad, kDeg),
      Num("confirm_min_std_deg", &A::confirm_min_std_rad, kDeg),
      Num("measurement_std_scale", &A::measurement_std_scale), Num("max_extrapolation_s", &A::max_extrapolation_s),
      Num("prior_weight_scale", &A::prior_weight_scale), Num("min_inlier_fraction", &A::min_inlier_fraction),
      Num("min_model_match_fraction", &A::min_model_match_fraction),
      Num("min_occluded_inlier_fraction", &A::min_occluded_inlier_fraction),
      Num("min_occluded_model_match_fraction", &A::min_occluded_model_match_fraction),
      Num("max_residual_m", &A::max_residual_m), Flag("try_wrist_flips", &A::try_wrist_flips),
      Num("unobservable_std_deg", &A::unobservable_std_rad, kDeg),
      Int("recovery_iterations", &A::recovery_iterations),
  };
  for (auto& b : BackProjectionFields<A>(&A::back_projection)) f.push_back(b);
  return f;
}

std::vector<Field<tracker::PaperIcpConfig>> PaperFields() {
  using P = tracker::PaperIcpConfig;
  using F = tracker::CloudFilterConfig;
  auto filt_num = [](const char* name, double F::*member) -> Field<P> {
    return {name, [=](P& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
              c.filter.*member = r.Number(m, name, path);
            }};
  };
  auto filt_flag = [](const char* name, bool F::*member) -> Field<P> {
    return {name, [=](P& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
              c.filter.*member = r.Bool(m, name, path, c.filter.*member);
            }};
  };
  std::vector<Field<P>> f = {
      Num("max_correspondence_distance_m", &P::max_correspondence_distance_m), Int("max_iterations", &P::max_iterations),
      Num("transformation_epsilon", &P::transformation_epsilon), Num("euclidean_fitness_epsilon", &P::euclidean_fitness_epsilon),
      Int("sweeps_per_update", &P::sweeps_per_update), Flag("clamp_to_limits", &P::clamp_to_limits),
      Num("model_resolution_m", &P::model_resolution_m), Int("model_view_subdivisions", &P::model_view_subdivisions),
      Num("crop_margin_m", &P::crop_margin_m), Int("min_points", &P::min_points),
      Int("min_correspondences", &P::min_correspondences), Num("lost_min_inlier_fraction", &P::lost_min_inlier_fraction),
      {"links", [](P& c, const YAML::Node& m, const sim::YamlReader& r, const std::string& path) {
         const YAML::Node l = m["links"];
         if (!l.IsSequence() || l.size() == 0) r.Fail(l, path + ".links", "expected a non-empty list of link names");
         c.links.clear();
         for (const auto& v : l) c.links.push_back(v.as<std::string>());
       }},
      filt_num("voxel_m", &F::voxel_m), filt_flag("outlier_removal", &F::outlier_removal),
      filt_num("outlier_std", &F::outlier_std), filt_flag("mls", &F::mls), filt_num("mls_radius_m", &F::mls_radius_m),
  };
  for (auto& b : BackProjectionFields<P>(&P::back_projection)) f.push_back(b);
  return f;
}

}  // namespace

TrackerSection TrackerFromYaml(const YAML::Node& node, const sim::YamlReader& r) {
  TrackerSection s;
  if (!node) return s;
  r.CheckKeys(node, "tracker", {"method", "articulated", "paper", "prior"});
  s.config.method = r.Text(node, "method", "tracker", s.config.method);
  if (node["articulated"]) Apply(node["articulated"], r, "tracker.articulated", ArticulatedFields(), s.config.articulated);
  if (node["paper"]) Apply(node["paper"], r, "tracker.paper", PaperFields(), s.config.paper);
  if (const YAML::Node p = node["prior"]) {
    r.CheckKeys(p, "tracker.prior", {"std_deg", "bias_deg"});
    s.prior.enabled = true;
    s.prior.std_rad = r.Number(p, "std_deg", "tracker.prior", 0.5) * kDeg;
    s.prior.bias_rad = r.Number(p, "bias_deg", "tracker.prior", 0.0) * kDeg;
    if (!(s.prior.std_rad > 0)) r.Fail(p["std_deg"], "tracker.prior.std_deg", "expected > 0");
  }
  try {
    s.config.ValidateOrThrow();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    // "articulated.max_iterations: expected >= 1, got 0" -> point at that key when it is there.
    const size_t colon = what.find(':');
    YAML::Node at = node;
    if (what.rfind("tracker.method", 0) == 0) {
      at = node["method"];
      r.Fail(at, "tracker.method", what.substr(colon + 2));
    }
    const std::string field = what.substr(0, colon);
    const size_t dot = field.find('.');
    if (dot != std::string::npos && node[field.substr(0, dot)] && node[field.substr(0, dot)][field.substr(dot + 1)]) {
      at = node[field.substr(0, dot)][field.substr(dot + 1)];
    }
    r.Fail(at, "tracker." + field, what.substr(colon + 2));
  }
  return s;
}

}  // namespace armsight::harness
