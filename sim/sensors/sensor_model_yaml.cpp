#include "sim/sensors/sensor_model_yaml.hpp"

#include "config/yaml_fields.hpp"
#include "sim/sensors/sensor_fields.hpp"

#include <cmath>
#include <stdexcept>

namespace armsight::sim {

SensorModel SensorModelFromYaml(const YAML::Node& node, const config::YamlReader& r,
                                const std::string& key_path, const SensorModel& fallback) {
  if (!node.IsMap()) r.Fail(node, key_path, "expected a map with 'preset' and parameter blocks");
  r.CheckKeys(node, key_path,
              {"preset", "structured_light", "tof", "noise_model", "noise_scale", "physics",
               "physical"});
  SensorModel m = fallback;
  if (node["preset"]) {
    try {
      m = SensorPreset(r.Text(node, "preset", key_path));
    } catch (const std::invalid_argument& e) {
      r.Fail(node["preset"], key_path + ".preset", e.what());
    }
  }
  if (const YAML::Node sl = node["structured_light"]) {
    if (m.type != SensorType::kStructuredLight)
      r.Fail(sl, key_path + ".structured_light",
             "the sensor '" + m.preset + "' is not structured light");
    config::ReadFields(sl, r, key_path + ".structured_light", StructuredLightFields(),
                       m.structured_light);
  }
  if (const YAML::Node nm = node["noise_model"]) {
    m.structured_light.noise_model = static_cast<StructuredLightNoise>(
        r.ChoiceAt(nm, key_path + ".noise_model",
                   {{"disparity", static_cast<int>(StructuredLightNoise::kDisparity)},
                    {"nguyen", static_cast<int>(StructuredLightNoise::kNguyen)}}));
  }
  if (const YAML::Node tof = node["tof"]) {
    if (m.type != SensorType::kTof)
      r.Fail(tof, key_path + ".tof", "the sensor '" + m.preset + "' is not time of flight");
    config::ReadFields(tof, r, key_path + ".tof", TofFields(), m.tof);
  }
  if (node["noise_scale"]) {
    // Either kind's noise: whatever this camera's sensor is (a scenario's `sensor:` applies to
    // all).
    const double scale = r.Number(node, "noise_scale", key_path);
    if (!(scale >= 0) || !std::isfinite(scale)) {
      r.Fail(node["noise_scale"], key_path + ".noise_scale",
             "expected >= 0, got " + r.Text(node, "noise_scale", key_path));
    }
    m.structured_light.noise_scale = scale;
    m.tof.noise_scale = scale;
  }
  if (node["physics"]) m.physical.enabled = r.BoolAt(node["physics"], key_path + ".physics");
  if (const YAML::Node ph = node["physical"]) {
    const std::string path = key_path + ".physical";
    if (m.type == SensorType::kIdeal)
      r.Fail(ph, path, "the sensor '" + m.preset + "' has no physical path (it is ideal)");
    config::ReadFields(ph, r, path, PhysicalFields(), m.physical,
                       {"emitter_position_m", "tof_frequencies_mhz"});
    if (ph["emitter_position_m"])
      m.physical.emitter_position_m = r.Vector3(ph, "emitter_position_m", path);
    if (ph["tof_frequencies_mhz"])
      m.physical.tof_frequencies_hz =
          r.VectorAt(ph["tof_frequencies_mhz"], path + ".tof_frequencies_mhz", 3, 1e6);
  }
  // `physics: true` on an ideal sensor changes nothing (it reports the exact depth either way),
  // so a scenario-wide `--set sensor.physics=true` runs on rigs that mix in ideal cameras.
  config::ValidateAt(r, node, key_path, [&] { m.ValidateOrThrow(); });
  return m;
}

std::vector<std::string> PhysicalParameterNames() {
  std::vector<std::string> keys = config::Keys(PhysicalFields());
  keys.push_back("emitter_position_m");
  keys.push_back("tof_frequencies_mhz");
  return keys;
}

std::vector<std::string> SensorParameterNames(SensorType type) {
  if (type == SensorType::kStructuredLight) return config::Keys(StructuredLightFields());
  if (type == SensorType::kTof) return config::Keys(TofFields());
  return {};
}

}  // namespace armsight::sim
