#include "tracker/tracker_yaml.hpp"

#include "config/yaml_fields.hpp"
#include "tracker/tracker_fields.hpp"

namespace armsight::tracker {

TrackerConfig TrackerConfigFromYaml(const YAML::Node& node, const config::YamlReader& r,
                                    const std::string& key_path,
                                    const std::vector<std::string>& extra_keys) {
  TrackerConfig c;
  if (!node) return c;
  std::vector<std::string> keys = {"method", "articulated", "paper"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  r.CheckKeys(node, key_path, keys);
  c.method = r.Text(node, "method", key_path, c.method);
  if (const YAML::Node a = node["articulated"])
    config::ReadFields(a, r, key_path + ".articulated", ArticulatedFields(), c.articulated);
  if (const YAML::Node p = node["paper"])
    config::ReadFields(p, r, key_path + ".paper", PaperIcpFields(), c.paper);
  config::ValidateAt(r, node, key_path, [&] {
    c.ValidateOrThrow();
    // A section given for the other method is checked too: its mistake should not wait for a
    // run that selects it.
    if (node["articulated"]) c.articulated.ValidateOrThrow();
    if (node["paper"]) c.paper.ValidateOrThrow();
  });
  return c;
}

}  // namespace armsight::tracker
