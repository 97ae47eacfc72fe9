#include "config/yaml_reader.hpp"

#include "config/check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace armsight::config {

namespace {

std::string Child(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void CheckDuplicates(const YAML::Node& n, const std::string& path, const std::string& source,
                     bool lines) {
  if (n.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      const int line = kv.first.Mark().line + 1;
      const auto [it, inserted] = first_line.emplace(key, line);
      if (!inserted) {
        throw std::runtime_error(
            source + (lines && line > 0 ? ":" + std::to_string(line) : "") + ": " +
            Child(path, key) + ": duplicate key" +
            (lines ? " (first at line " + std::to_string(it->second) + ")" : ""));
      }
      CheckDuplicates(kv.second, Child(path, key), source, lines);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      CheckDuplicates(n[i], path + "[" + std::to_string(i) + "]", source, lines);
  }
}

bool Holds(const YAML::Node& tree, const YAML::Node& at) {
  if (tree.is(at)) return true;
  if (tree.IsMap()) {
    for (const auto& kv : tree) {
      if (kv.first.is(at) || Holds(kv.second, at)) return true;
    }
  } else if (tree.IsSequence()) {
    for (const auto& v : tree) {
      if (Holds(v, at)) return true;
    }
  }
  return false;
}

bool IsIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

YAML::Node YamlReader::LoadFile(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error("file not found: " + path);
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) +
                             ": malformed YAML: " + e.msg);
  }
  CheckDuplicateKeys(root, path);
  return root;
}

void YamlReader::CheckDuplicateKeys(const YAML::Node& root, const std::string& source, bool lines,
                                    const std::string& path) {
  CheckDuplicates(root, path, source, lines);
}

void YamlReader::AddSource(const std::string& name, const YAML::Node& root, bool lines) {
  sources_.push_back({name, root, lines});
}

const YamlReader::Source* YamlReader::SourceOf(const YAML::Node& at) const {
  if (!at.IsDefined()) return nullptr;
  // Later sources override earlier ones: search them first.
  for (auto it = sources_.rbegin(); it != sources_.rend(); ++it) {
    if (Holds(it->root, at)) return &*it;
  }
  return nullptr;
}

std::string YamlReader::FileOf(const YAML::Node& at) const {
  const Source* s = SourceOf(at);
  return s ? s->name : file_;
}

void YamlReader::Fail(const YAML::Node& at, const std::string& key_path,
                      const std::string& what) const {
  const Source* s = SourceOf(at);
  const bool lines = s ? s->lines : true;
  const int line = lines && at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
  throw std::runtime_error((s ? s->name : file_) + (line > 0 ? ":" + std::to_string(line) : "") +
                           ": " + (key_path.empty() ? "" : key_path + ": ") + what);
}

void YamlReader::Rethrow(const ConfigError& e, const YAML::Node& section,
                         const std::string& key_path, const std::string& strip) const {
  const auto stripped = [&](const std::string& name) {
    return name.rfind(strip, 0) == 0 ? name.substr(strip.size()) : name;
  };
  // Walk the field's path ("obstacles[1].radius") down the section as far as the document has it.
  YAML::Node at = section;
  const std::string field = stripped(e.field());
  for (size_t a = 0; a < field.size();) {
    size_t b = field.find_first_of(".[", a);
    const std::string part = field.substr(a, b == std::string::npos ? std::string::npos : b - a);
    const bool index = a > 0 && field[a - 1] == '[';
    YAML::Node next;
    if (index && IsIndex(part) && at.IsSequence() && std::stoul(part) < at.size()) {
      next = at[std::stoul(part)];
    } else if (!index && at.IsMap() && at[part]) {
      next = at[part];
    } else {
      break;
    }
    at.reset(next);
    if (b != std::string::npos && field[b] == ']') ++b;
    if (b == std::string::npos) break;
    a = b + 1;
  }
  std::string expected = e.expected();
  if (!e.other().empty()) {
    const size_t pos = expected.find(e.other());
    if (pos != std::string::npos)
      expected.replace(pos, e.other().size(), Child(key_path, stripped(e.other())));
  }
  Fail(at, Child(key_path, field),
       "expected " + expected + (e.got().empty() ? "" : ", got " + e.got()));
}

std::string NearestName(const std::string& name, const std::vector<std::string>& valid) {
  std::string best;
  size_t best_d = std::max<size_t>(2, name.size() / 3) + 1;
  for (const auto& v : valid) {
    // Levenshtein distance.
    std::vector<size_t> row(v.size() + 1);
    for (size_t j = 0; j <= v.size(); ++j) row[j] = j;
    for (size_t i = 1; i <= name.size(); ++i) {
      size_t diag = row[0];
      row[0] = i;
      for (size_t j = 1; j <= v.size(); ++j) {
        const size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (name[i - 1] == v[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    if (row[v.size()] < best_d) {
      best_d = row[v.size()];
      best = v;
    }
  }
  return best;
}

std::string UnknownName(const std::string& what, const std::string& name,
                        const std::vector<std::string>& valid, const std::string& plural) {
  const std::string near = NearestName(name, valid);
  std::string list;
  for (const auto& n : valid) list += (list.empty() ? "" : ", ") + n;
  return "unknown " + what + (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; valid " +
         plural + ": " + list;
}

void YamlReader::CheckKeys(const YAML::Node& map, const std::string& key_path,
                           std::initializer_list<const char*> valid) const {
  CheckKeys(map, key_path, std::vector<std::string>(valid.begin(), valid.end()));
}

void YamlReader::CheckKeys(const YAML::Node& map, const std::string& key_path,
                           const std::vector<std::string>& names) const {
  if (!map.IsMap()) Fail(map, key_path, "expected a map");
  for (const auto& kv : map) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    if (std::find(names.begin(), names.end(), key) != names.end()) continue;
    Fail(kv.first, Child(key_path, key), UnknownName("key", key, names, "keys"));
  }
}

double YamlReader::NumberAt(const YAML::Node& n, const std::string& path,
                            const Range& range) const {
  if (!n.IsScalar()) {
    Fail(n, path,
         std::string("expected a number, got ") + (n.IsSequence() ? "a list"
                                                   : n.IsMap()    ? "a map"
                                                                  : "nothing"));
  }
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) { Fail(n, path, "expected a number, got '" + n.Scalar() + "'"); }
  if (!std::isfinite(v)) Fail(n, path, "expected a finite number, got '" + n.Scalar() + "'");
  if (!range.Contains(v)) Fail(n, path, "expected " + range.Describe() + ", got " + n.Scalar());
  return v;
}

int YamlReader::IntegerAt(const YAML::Node& n, const std::string& path, const Range& range) const {
  const double v = NumberAt(n, path);
  if (v != std::floor(v)) Fail(n, path, "expected an integer, got " + n.Scalar());
  if (!range.ForInt().Contains(v))
    Fail(n, path, "expected " + range.DescribeInt() + ", got " + n.Scalar());
  return static_cast<int>(v);
}

bool YamlReader::BoolAt(const YAML::Node& n, const std::string& path) const {
  bool b = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b)) {
    Fail(n, path,
         "expected true or false, got '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'");
  }
  return b;
}

std::string YamlReader::TextAt(const YAML::Node& n, const std::string& path) const {
  if (!n.IsScalar()) Fail(n, path, "expected a string");
  return n.Scalar();
}

int YamlReader::ChoiceAt(const YAML::Node& n, const std::string& path,
                         const std::vector<std::pair<std::string, int>>& choices) const {
  const std::string s = TextAt(n, path);
  std::vector<std::string> names;
  for (const auto& [name, value] : choices) {
    if (name == s) return value;
    names.push_back(name);
  }
  Fail(n, path, "expected " + OneOf(names) + ", got '" + s + "'");
}

Eigen::VectorXd YamlReader::VectorAt(const YAML::Node& node, const std::string& path, int n,
                                     double scale) const {
  if (!node.IsSequence()) Fail(node, path, "expected a list of " + std::to_string(n) + " numbers");
  if (static_cast<int>(node.size()) != n) {
    Fail(node, path,
         "expected " + std::to_string(n) + " values, got " + std::to_string(node.size()));
  }
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i)
    v[i] = NumberAt(node[i], path + "[" + std::to_string(i) + "]") * scale;
  return v;
}

YAML::Node YamlReader::Required(const YAML::Node& map, const std::string& key,
                                const std::string& key_path) const {
  const YAML::Node n = map[key];
  if (!n) Fail(map, key_path, "missing key '" + key + "'");
  return n;
}

double YamlReader::Number(const YAML::Node& map, const std::string& key,
                          const std::string& key_path) const {
  return NumberAt(Required(map, key, key_path), Child(key_path, key));
}

double YamlReader::Number(const YAML::Node& map, const std::string& key,
                          const std::string& key_path, double fallback) const {
  return map[key] ? Number(map, key, key_path) : fallback;
}

int YamlReader::Integer(const YAML::Node& map, const std::string& key, const std::string& key_path,
                        int fallback) const {
  return map[key] ? IntegerAt(map[key], Child(key_path, key)) : fallback;
}

std::string YamlReader::Text(const YAML::Node& map, const std::string& key,
                             const std::string& key_path) const {
  return TextAt(Required(map, key, key_path), Child(key_path, key));
}

std::string YamlReader::Text(const YAML::Node& map, const std::string& key,
                             const std::string& key_path, const std::string& fallback) const {
  return map[key] ? Text(map, key, key_path) : fallback;
}

bool YamlReader::Bool(const YAML::Node& map, const std::string& key, const std::string& key_path,
                      bool fallback) const {
  return map[key] ? BoolAt(map[key], Child(key_path, key)) : fallback;
}

Eigen::VectorXd YamlReader::Vector(const YAML::Node& map, const std::string& key,
                                   const std::string& key_path, int n) const {
  return VectorAt(Required(map, key, key_path), Child(key_path, key), n);
}

}  // namespace armsight::config
