#pragma once
// The configuration of a run, read strictly from a YAML preset (config/*.yaml) plus --set
// overrides. Sections: `seed`, `sim`.
#include <string>
#include <vector>

#include "nodes/yaml_section.h"
#include "sim/env.h"

namespace rdh::nodes {

struct RunConfig {
  std::string source;  // the file it was read from
  uint64_t seed = 0;   // master seed of the run (the simulator's RNG is seeded from it)
  sim::EnvConfig env;
};

// Throws ConfigError naming the file, key, rule and value for every mistake, before anything runs.
RunConfig LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides = {});
RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& source,
                         const std::vector<std::string>& overrides = {});

// The resolved configuration as YAML (every value, defaults included); parses back to the same.
std::string ToYaml(const RunConfig& config);

}  // namespace rdh::nodes
