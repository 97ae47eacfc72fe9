#include "config/yaml_fields.hpp"

namespace armsight::config {

double ReadValue(const YAML::Node& n, const YamlReader& r, const std::string& path,
                 const FieldSpec& spec) {
  switch (spec.kind) {
    case FieldKind::kNumber:
      return r.NumberAt(n, path, spec.range) * spec.scale;
    case FieldKind::kInteger:
      return r.IntegerAt(n, path, spec.range);
    case FieldKind::kBool:
      return r.BoolAt(n, path) ? 1.0 : 0.0;
    case FieldKind::kChoice:
      return r.ChoiceAt(n, path, spec.choices);
    case FieldKind::kText:
    case FieldKind::kTextList:
      break;
  }
  r.Fail(n, path, "is not a number");  // a text field read as a number: a bug in the declaration
}

std::vector<std::string> ReadTexts(const YAML::Node& n, const YamlReader& r,
                                   const std::string& path, const FieldSpec& spec) {
  if (spec.kind == FieldKind::kText) return {r.TextAt(n, path)};
  if (!n.IsSequence() || n.size() < spec.min_count) {
    r.Fail(n, path,
           "expected a list of at least " + std::to_string(spec.min_count) +
               (spec.min_count == 1 ? " name" : " names"));
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i)
    out.push_back(r.TextAt(n[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

}  // namespace armsight::config
