#pragma once
// Every key of a run's configuration, declared once (config_keys.cc): its section and name, the
// member of RunConfig it sets, its default (that member's initial value), its range or the names
// of its values, and any rule it must meet beside other keys. ParseRunConfig reads, checks and
// ToYaml writes every key from this one table, in its order; ConfigReference() lists them for
// docs/configuration.md, whose table a test compares with it.
#include <functional>
#include <string>
#include <vector>

#include "nodes/run/run_config.h"
#include "nodes/run/yaml_section.h"

namespace rdh::nodes {

struct ConfigKey {
  std::string section;  // "" (top level), "sim", "sim.physics", "policy.cem", ...
  std::string name;     // "dt"
  std::string rule;     // for the reference: "number in [1e-06, 10]", "one of {box, disk}"
  std::string help;     // one line: what it sets
  // Whether the key exists for a configuration read so far (sim.num_prey: in predator_prey);
  // always when empty.
  std::function<bool(const RunConfig&)> applies;
  std::function<void(YamlSection&, RunConfig&)> read;  // reads and checks it
  std::function<void(YAML::Emitter&, const RunConfig&)> write;
  std::function<std::string(const RunConfig&)> text;  // its value as ToYaml writes it
  std::string FullName() const { return section.empty() ? name : section + "." + name; }
};

// In reading (and writing) order: a key's `applies` and rules see only the keys before it.
const std::vector<ConfigKey>& ConfigKeys();

// The Markdown table of every key: `| key | default | values | what it sets |`, one row each, the
// defaults of a configuration of scenario `scenario` (keys of other scenarios marked so).
std::string ConfigReference();

}  // namespace rdh::nodes
