#pragma once
/// @file Reading config YAML with messages that name the file, line and key:
/// "FILE:LINE: cameras[1].look_at: expected 3 values, got 2". The only code that reads YAML
/// (docs/configuration.md). Loading rejects a duplicate key in any map; numbers must be finite,
/// integers whole and in range; a ConfigError from a ValidateOrThrow() is mapped back to the
/// user's key, file and line (Rethrow). A document merged from several files (`extends`) and
/// `--set` values names the source of each node.

#include "config/config_error.hpp"
#include "config/range.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace armsight::config {

class YamlReader {
 public:
  explicit YamlReader(std::string file) : file_(std::move(file)) {}
  /// Loads a file; throws std::runtime_error for a missing file, malformed YAML (with line) or a
  /// duplicate key ("FILE:LINE: KEY_PATH: duplicate key (first at line N)").
  static YAML::Node LoadFile(const std::string& path);
  /// Throws std::runtime_error for a key given twice in one map anywhere below `root`; `source`
  /// names the document (a file, or "--set k=v" with `lines` false); `path`: the key path of root.
  static void CheckDuplicateKeys(const YAML::Node& root, const std::string& source,
                                 bool lines = true, const std::string& path = "");

  [[noreturn]] void Fail(const YAML::Node& at, const std::string& key_path,
                         const std::string& what) const;
  /// Rethrows a ConfigError from validating what was read from `section` (at `key_path`): its
  /// field is a key path below the section (after `strip`, a prefix the validation adds, e.g.
  /// "environment."); the message points at that key's line when the document has it, else at
  /// the nearest enclosing node it has.
  [[noreturn]] void Rethrow(const ConfigError& e, const YAML::Node& section,
                            const std::string& key_path, const std::string& strip = "") const;

  /// Throws for any key of `map` not in `valid`: "KEY_PATH.KEY: unknown key (did you mean
  /// 'x'?); valid keys: a, b, c".
  void CheckKeys(const YAML::Node& map, const std::string& key_path,
                 std::initializer_list<const char*> valid) const;
  void CheckKeys(const YAML::Node& map, const std::string& key_path,
                 const std::vector<std::string>& valid) const;

  // A node's value; `path` is its key path.
  double NumberAt(const YAML::Node& n, const std::string& path,
                  const Range& range = Range::Finite()) const;
  /// A whole number in `range` ("expected an integer, got 2.5"; "expected an integer in [0, 9], got
  /// 1e308").
  int IntegerAt(const YAML::Node& n, const std::string& path,
                const Range& range = Range::Finite()) const;
  bool BoolAt(const YAML::Node& n, const std::string& path) const;
  std::string TextAt(const YAML::Node& n, const std::string& path) const;
  /// The value of the name `n` holds ("expected huber or tukey, got 'x'").
  int ChoiceAt(const YAML::Node& n, const std::string& path,
               const std::vector<std::pair<std::string, int>>& choices) const;
  /// A list of exactly `size` finite numbers, each x scale.
  Eigen::VectorXd VectorAt(const YAML::Node& n, const std::string& path, int size,
                           double scale = 1) const;

  // The value of `map[key]`; `key_path` is the map's path. Without a fallback the key is required.
  double Number(const YAML::Node& map, const std::string& key, const std::string& key_path) const;
  double Number(const YAML::Node& map, const std::string& key, const std::string& key_path,
                double fallback) const;
  int Integer(const YAML::Node& map, const std::string& key, const std::string& key_path,
              int fallback) const;
  std::string Text(const YAML::Node& map, const std::string& key,
                   const std::string& key_path) const;
  std::string Text(const YAML::Node& map, const std::string& key, const std::string& key_path,
                   const std::string& fallback) const;
  bool Bool(const YAML::Node& map, const std::string& key, const std::string& key_path,
            bool fallback) const;
  /// A list of exactly `n` numbers.
  Eigen::VectorXd Vector(const YAML::Node& map, const std::string& key, const std::string& key_path,
                         int n) const;
  Eigen::Vector3d Vector3(const YAML::Node& map, const std::string& key,
                          const std::string& key_path) const {
    return Vector(map, key, key_path, 3);
  }
  /// `map[key]`, failing with "missing key 'KEY'" when absent.
  YAML::Node Required(const YAML::Node& map, const std::string& key,
                      const std::string& key_path) const;
  const std::string& file() const { return file_; }

  /// A document merged from several sources (a scenario and the one it `extends`, `--set`
  /// values): messages name the source that holds the offending node, found by node identity.
  /// `lines`: whether the source's line numbers mean anything (not for a command-line value).
  void AddSource(const std::string& name, const YAML::Node& root, bool lines = true);
  /// The source holding `at` (this reader's file when none does).
  std::string FileOf(const YAML::Node& at) const;

 private:
  struct Source {
    std::string name;
    YAML::Node root;
    bool lines;
  };
  const Source* SourceOf(const YAML::Node& at) const;
  std::string file_;
  std::vector<Source> sources_;
};

/// The valid name nearest to `name` by edit distance ("" when none is close).
std::string NearestName(const std::string& name, const std::vector<std::string>& valid);
/// The one "unknown" message: "unknown WHAT (did you mean 'x'?); valid PLURAL: a, b, c", the
/// suggestion the valid name nearest to `name`. WHAT: "key" (its path names it) or "axis 'foo'".
std::string UnknownName(const std::string& what, const std::string& name,
                        const std::vector<std::string>& valid, const std::string& plural);

}  // namespace armsight::config
