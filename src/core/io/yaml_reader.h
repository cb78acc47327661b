// Strict, path-aware reading of YAML configuration: every error names the file, the key path,
// the value and what is accepted; unknown keys are errors, not silently ignored.
// A private header of core/io (next to its sources, not installed): it is the only one that
// includes yaml-cpp, which the core therefore links PRIVATE.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "vbi_monitor/core/io/config_error.h"

namespace vbi {

/// A view of one YAML map, tracking which keys were read.
class YamlMap {
 public:
  /// node must be a map (else ConfigError). file and path are used in messages.
  YamlMap(const YAML::Node& node, std::string file, std::string path);

  bool has(const std::string& key) const;
  double number(const std::string& key, const Range& range, const std::string& unit = "") const;
  double number(const std::string& key, double fallback, const Range& range,
                const std::string& unit = "") const;
  int integer(const std::string& key, int fallback, int min, int max) const;
  int integer(const std::string& key, int min, int max) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;
  /// One of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices) const;
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     const std::string& fallback) const;
  /// A number or, if the value is one of `words`, that word (e.g. "rigid", "auto").
  /// Returns the word or an empty string with `out` set.
  std::string numberOrWord(const std::string& key, const std::vector<std::string>& words,
                           const Range& range, double& out, const std::string& unit = "") const;
  std::vector<double> numbers(const std::string& key, const Range& each) const;
  YamlMap map(const std::string& key) const;
  /// Elements of a sequence of maps.
  std::vector<YamlMap> maps(const std::string& key, bool allow_empty = false) const;
  /// Throws if the map holds a key not in `known`.
  void requireOnly(const std::vector<std::string>& known) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string keyPath(const std::string& key) const;
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node get(const std::string& key) const;  // throws if missing
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// Loads a YAML file; syntax errors and a missing file become ConfigError naming the file.
YAML::Node loadYamlFile(const std::string& path);
/// Parses YAML text; a syntax error becomes ConfigError naming `source` and the line.
YAML::Node parseYamlText(const std::string& text, const std::string& source);
/// Configuration files larger than this are refused (bytes): no scenario comes near it.
constexpr long kMaxConfigFileBytes = 16L << 20;
/// Reads a whole regular text file of at most kMaxConfigFileBytes (ConfigError "PATH: cannot
/// open <what>", "not a regular file" or the size otherwise).
std::string readTextFile(const std::string& path, const std::string& what);

}  // namespace vbi
