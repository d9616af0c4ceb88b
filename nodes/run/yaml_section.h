#pragma once
// Strict, typed reading of one YAML mapping. Every read names the file and the full key in its
// error; keys that nothing asked for are reported with the list of valid ones. A missing key keeps
// the documented default.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "nodes/base/input_error.h"

namespace rdh::nodes {

// Throws ConfigError naming `file`, the key path and both lines when a mapping anywhere in
// `yaml_text` holds the same key twice (yaml-cpp would keep one of the two without a word).
void RejectDuplicateKeys(const std::string& yaml_text, const std::string& file);

class YamlSection {
 public:
  // `node` may be undefined or null (an absent section: every key keeps its default).
  YamlSection(YAML::Node node, std::string file, std::string path);

  bool Has(const std::string& key) const;
  int64_t Int(const std::string& key, int64_t fallback, int64_t min, int64_t max);
  // In [min, max], or [min, max) when `max_exclusive`.
  double Real(const std::string& key, double fallback, double min, double max,
              bool max_exclusive = false);
  bool Bool(const std::string& key, bool fallback);
  std::string String(const std::string& key, const std::string& fallback);
  // One of `choices`; the error lists them.
  std::string Choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<const char*> choices);
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices);
  YamlSection Child(const std::string& key);

  // Throws ConfigError for every key that was not read (or `also_valid`), listing the valid ones.
  void RejectUnknownKeys(const std::vector<std::string>& also_valid = {}) const;

  [[noreturn]] void Fail(const std::string& key, const std::string& rule,
                         const std::string& got) const;
  std::string FullKey(const std::string& key) const;

 private:
  YAML::Node Scalar(const std::string& key, const char* type_rule) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> read_;
};

// Applies "a.b.c=value" overrides (value parsed as YAML) to `root`; throws ConfigError if
// malformed.
void ApplyOverrides(YAML::Node& root, const std::vector<std::string>& overrides);

}  // namespace rdh::nodes
