#include "harness/scenario/tracker_yaml.hpp"

#include "config/yaml_fields.hpp"
#include "tracker/tracker_yaml.hpp"

namespace armsight::harness {

TrackerSection TrackerFromYaml(const YAML::Node& node, const config::YamlReader& r) {
  TrackerSection s;
  s.config = tracker::TrackerConfigFromYaml(node, r, "tracker", {"prior"});
  if (!node) return s;
  if (const YAML::Node p = node["prior"]) {
    using E = EncoderPriorConfig;
    static const std::vector<config::Field<E>> fields = {
        config::Angle("std_deg", &E::std_rad, config::Range::Above(0)),
        config::Angle("bias_deg", &E::bias_rad, config::Range::Finite()),
    };
    s.prior = EncoderPriorConfig{};
    s.prior.enabled = true;
    s.prior.std_rad = 0.5 * config::kDegree;
    s.prior.bias_rad = 0;
    config::ReadFields(p, r, "tracker.prior", fields, s.prior);
  }
  return s;
}

}  // namespace armsight::harness
