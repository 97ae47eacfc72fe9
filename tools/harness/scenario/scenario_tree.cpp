#include "harness/scenario/scenario_tree.hpp"

#include <filesystem>
#include <stdexcept>

namespace armsight::harness {
namespace fs = std::filesystem;

namespace {

std::string Absolute(const fs::path& dir, const std::string& p) {
  if (p.empty() || p == "gripper" || fs::path(p).is_absolute()) return p;
  return fs::absolute(dir / p).lexically_normal().string();
}

/// Rewrites the path-valued keys of one file's document against its folder (on a copy of those
/// scalars only: other nodes keep their identity, so messages still find their file).
void ResolvePaths(YAML::Node& root, const fs::path& dir) {
  if (!root.IsMap()) return;
  auto fix = [&](YAML::Node map, const char* key) {
    if (map.IsMap() && map[key] && map[key].IsScalar())
      map[key] = Absolute(dir, map[key].as<std::string>());
  };
  if (root["robot"]) fix(root["robot"], "path"), fix(root["robot"], "tool");
  fix(root, "rig");
}

/// A new document: `over`'s keys replace `base`'s, maps merged recursively. Leaves are shared
/// (not copied) with their sources.
YAML::Node Merge(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return over;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base) {
    const std::string k = kv.first.as<std::string>();
    if (!over[k])
      out.force_insert(kv.first,
                       kv.second);  // the nodes themselves: messages keep their file and line
  }
  for (const auto& kv : over) {
    const std::string k = kv.first.as<std::string>();
    if (kv.second.IsNull()) continue;  // `key: ~` removes the inherited value
    out.force_insert(kv.first, base[k] ? Merge(base[k], kv.second) : kv.second);
  }
  return out;
}

YAML::Node LoadMerged(const std::string& path, config::YamlReader& reader,
                      std::vector<std::string>& chain) {
  const std::string canonical = fs::weakly_canonical(path).string();
  for (const std::string& c : chain) {
    if (c == canonical)
      throw std::runtime_error(path + ": extends: cycle (" + chain.front() + " ... " + path + ")");
  }
  chain.push_back(canonical);
  YAML::Node root = config::YamlReader::LoadFile(path);
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a map of scenario keys");
  const fs::path dir = fs::path(path).parent_path();
  ResolvePaths(root, dir);
  YAML::Node base;
  bool has_base = false;
  if (const YAML::Node ext = root["extends"]) {
    if (!ext.IsScalar())
      config::YamlReader(path).Fail(ext, "extends", "expected the path of a scenario file");
    const std::string base_path = Absolute(dir, ext.as<std::string>());
    if (!fs::exists(base_path))
      config::YamlReader(path).Fail(ext, "extends", "file not found: " + base_path);
    base = LoadMerged(base_path, reader, chain);
    has_base = true;
  }
  reader.AddSource(path, root);
  if (!has_base) return root;  // the file's own node: messages about it keep its line
  YAML::Node own(YAML::NodeType::Map);
  for (const auto& kv : root) {
    if (kv.first.as<std::string>() != "extends") own.force_insert(kv.first, kv.second);
  }
  return Merge(base, own);
}

bool IsIndex(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

}  // namespace

void ApplyOverride(YAML::Node& root, const std::string& assignment, config::YamlReader& reader) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::runtime_error("--set " + assignment + ": expected key=value");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("--set " + assignment + ": malformed value: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) value = YAML::Node(text);
  config::YamlReader::CheckDuplicateKeys(value, "--set " + assignment, false, key);
  std::vector<std::string> parts;
  for (size_t a = 0;;) {
    const size_t b = key.find('.', a);
    parts.push_back(key.substr(a, b == std::string::npos ? std::string::npos : b - a));
    if (b == std::string::npos) break;
    a = b + 1;
  }
  // Walk down, copying each map/list on the way (copy-on-write), so that the files' own nodes
  // (and so their line numbers in messages) stay untouched.
  std::vector<YAML::Node> path{root};
  std::string walked;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node here = path.back();
    walked += (walked.empty() ? "" : ".") + parts[i];
    YAML::Node next;
    if (here.IsSequence() && IsIndex(parts[i])) {
      const size_t k = std::stoul(parts[i]);
      if (k >= here.size())
        throw std::runtime_error("--set " + assignment + ": '" + walked +
                                 "' is past the end of the list (" + std::to_string(here.size()) +
                                 " items)");
      next = here[k];
    } else if (here.IsMap() || !here.IsDefined() || here.IsNull()) {
      next = here[parts[i]];
    } else {
      throw std::runtime_error("--set " + assignment + ": '" + walked.substr(0, walked.rfind('.')) +
                               "' is not a map");
    }
    path.push_back(next);
  }
  // Rebuild the chain bottom-up with fresh containers.
  YAML::Node child = value;
  for (size_t i = parts.size(); i-- > 0;) {
    const YAML::Node here = path[i];
    YAML::Node copy;
    if (here.IsSequence() && IsIndex(parts[i])) {
      copy = YAML::Node(YAML::NodeType::Sequence);
      const size_t k = std::stoul(parts[i]);
      if (k >= here.size())
        throw std::runtime_error("--set " + assignment + ": index " + parts[i] +
                                 " is past the end of the list (" + std::to_string(here.size()) +
                                 " items)");
      for (size_t j = 0; j < here.size(); ++j) copy.push_back(j == k ? child : here[j]);
    } else if (here.IsMap() || !here.IsDefined() || here.IsNull()) {
      copy = YAML::Node(YAML::NodeType::Map);
      if (here.IsMap()) {
        for (const auto& kv : here) {
          if (kv.first.as<std::string>() != parts[i]) copy.force_insert(kv.first, kv.second);
        }
      }
      copy[parts[i]] = child;
    } else {
      throw std::runtime_error("--set " + assignment + ": '" + parts[i] +
                               "' cannot be set inside a " +
                               (here.IsSequence() ? "list" : "value"));
    }
    child.reset(copy);  // reset, not =: yaml-cpp's = would rewrite the node child refers to
  }
  root.reset(child);
  reader.AddSource("--set " + assignment, value, false);
}

ScenarioTree LoadScenarioTree(const std::string& path, const std::vector<std::string>& overrides) {
  ScenarioTree t{YAML::Node(), config::YamlReader(path)};
  std::vector<std::string> chain;
  t.root = LoadMerged(path, t.reader, chain);
  for (const std::string& o : overrides) ApplyOverride(t.root, o, t.reader);
  return t;
}

}  // namespace armsight::harness
