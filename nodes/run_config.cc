#include "nodes/run_config.h"

#include <fstream>
#include <limits>
#include <sstream>

namespace rdh::nodes {
namespace {

constexpr int64_t kMaxAgents = 64;

sim::EnvConfig ReadSim(YamlSection s, uint64_t seed) {
  sim::EnvConfig c;
  std::vector<std::string> scenario_names;
  for (const auto& info : sim::RegisteredScenarios()) scenario_names.push_back(info.name);
  c.scenario = s.String("scenario", c.scenario);
  const sim::ScenarioInfo* info = nullptr;
  for (const auto& i : sim::RegisteredScenarios()) {
    if (i.name == c.scenario) info = &i;
  }
  if (!info) {
    std::string list;
    for (const auto& n : scenario_names) list += (list.empty() ? "" : ", ") + n;
    s.Fail("scenario", "must be one of {" + list + "}", "'" + c.scenario + "'");
  }
  auto has_param = [info](const char* p) {
    for (const auto& q : info->params) {
      if (q == p) return true;
    }
    return false;
  };
  if (has_param("num_agents")) {
    c.params.num_agents = static_cast<int>(s.Int("num_agents", c.params.num_agents, 1, kMaxAgents));
  }
  if (has_param("num_prey")) {
    c.params.num_prey = static_cast<int>(s.Int("num_prey", c.params.num_prey, -1, kMaxAgents));
    if (c.params.num_prey == 0) s.Fail("num_prey", "must be >= 1 (or -1: the paper's table)", "0");
  }
  if (has_param("num_obstacles")) {
    c.params.num_obstacles =
        static_cast<int>(s.Int("num_obstacles", c.params.num_obstacles, -1, kMaxAgents));
  }
  if (has_param("reward")) {
    const std::string r = s.Choice("reward", "authors", {"authors", "pairs"});
    c.params.reward = r == "authors" ? sim::NavigationReward::kAuthors : sim::NavigationReward::kPairs;
  }
  c.episode_limit = static_cast<int>(s.Int("episode_limit", c.episode_limit, 1, 100000));
  const std::string frame = s.Choice("frame", "world", {"world", "body"});
  c.frame = frame == "world" ? sim::ObservationFrame::kWorld : sim::ObservationFrame::kBody;
  YamlSection p = s.Child("physics");
  c.physics.dt = p.Real("dt", c.physics.dt, 1e-6, 10.0);
  c.physics.damping = p.Real("damping", c.physics.damping, 0.0, 1.0, true);
  c.physics.contact_force = p.Real("contact_force", c.physics.contact_force, 0.0, 1e6);
  c.physics.contact_margin = p.Real("contact_margin", c.physics.contact_margin, 1e-9, 1.0);
  p.RejectUnknownKeys();
  s.RejectUnknownKeys();
  c.seed = seed;
  return c;
}

}  // namespace

RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& source,
                         const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) +
                      "): " + e.msg);
  }
  ApplyOverrides(root, overrides);
  YamlSection top(root, source, "");
  RunConfig c;
  c.source = source;
  c.seed = static_cast<uint64_t>(top.Int("seed", 0, 0, std::numeric_limits<int64_t>::max()));
  c.env = ReadSim(top.Child("sim"), c.seed);
  top.RejectUnknownKeys();
  try {
    c.env.Validate();
    sim::MakeScenario(c.env.scenario, c.env.params);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(source + ": " + e.what());
  }
  return c;
}

RunConfig LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the configuration file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseRunConfig(text.str(), path, overrides);
}

std::string ToYaml(const RunConfig& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "seed" << YAML::Value << c.seed;
  out << YAML::Key << "sim" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "scenario" << YAML::Value << c.env.scenario;
  const auto& info = sim::FindScenario(c.env.scenario);
  for (const auto& p : info.params) {
    if (p == "num_agents") out << YAML::Key << p << YAML::Value << c.env.params.num_agents;
    if (p == "num_prey") out << YAML::Key << p << YAML::Value << c.env.params.num_prey;
    if (p == "num_obstacles") out << YAML::Key << p << YAML::Value << c.env.params.num_obstacles;
    if (p == "reward") {
      out << YAML::Key << p << YAML::Value
          << std::string(sim::NavigationRewardName(c.env.params.reward));
    }
  }
  out << YAML::Key << "episode_limit" << YAML::Value << c.env.episode_limit;
  out << YAML::Key << "frame" << YAML::Value << std::string(sim::ObservationFrameName(c.env.frame));
  out << YAML::Key << "physics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "dt" << YAML::Value << c.env.physics.dt;
  out << YAML::Key << "damping" << YAML::Value << c.env.physics.damping;
  out << YAML::Key << "contact_force" << YAML::Value << c.env.physics.contact_force;
  out << YAML::Key << "contact_margin" << YAML::Value << c.env.physics.contact_margin;
  out << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace rdh::nodes
