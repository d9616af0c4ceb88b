#include "nodes/run/run_config.h"

#include <fstream>
#include <map>
#include <sstream>

#include "nodes/run/config_keys.h"
#include "nodes/run/seeds.h"

namespace rdh::nodes {
namespace {

// What the keys decide together, once all are read: the mixer and the actor-critic's kind from
// the algorithm, the optimiser keys the actor-critic shares with COMIX, CEM for the targets.
void Derive(RunConfig& c) {
  learner::ComixConfig& x = c.learner.comix;
  x.mixer = c.learner.algorithm == Algorithm::kCovdn ? learner::MixerKind::kVdn
                                                     : learner::MixerKind::kQmix;
  x.cem = c.policy.cem;
  x.nearest_frame = c.policy.nearest_frame;
  learner::ActorCriticConfig& ac = c.learner.actor_critic;
  ac.kind = c.learner.algorithm == Algorithm::kMaddpg  ? learner::ActorCriticKind::kMaddpg
            : c.learner.algorithm == Algorithm::kIddpg ? learner::ActorCriticKind::kIddpg
                                                       : learner::ActorCriticKind::kFacmac;
  ac.actor_lr = x.lr;
  ac.adam_eps = x.adam_eps;
  ac.gamma = x.gamma;
  ac.grad_clip = x.grad_clip;
  ac.target_update = x.target_update;
  ac.tau = x.tau;
  ac.target_update_interval = x.target_update_interval;
  ac.mixer_embed = x.mixer_embed;
  c.env.seed = c.seed;
}

// The top-level section of a key's section ("sim" of "sim.physics").
std::string TopOf(const std::string& section) { return section.substr(0, section.find('.')); }

}  // namespace

const std::vector<std::pair<Algorithm, std::string>>& AlgorithmNames() {
  static const std::vector<std::pair<Algorithm, std::string>> names = {
      {Algorithm::kComix, "comix"},
      {Algorithm::kCovdn, "covdn"},
      {Algorithm::kFacmac, "facmac"},
      {Algorithm::kMaddpg, "maddpg"},
      {Algorithm::kIddpg, "iddpg"}};
  return names;
}

std::string AlgorithmName(Algorithm a) {
  for (const auto& [value, name] : AlgorithmNames()) {
    if (value == a) return name;
  }
  return "unknown";
}

bool IsActorCritic(Algorithm a) {
  return a == Algorithm::kFacmac || a == Algorithm::kMaddpg || a == Algorithm::kIddpg;
}

std::string_view NetworkKindName(NetworkKind k) {
  switch (k) {
    case NetworkKind::kRdhNet:
      return "rdhnet";
    case NetworkKind::kMlp:
      return "mlp";
    case NetworkKind::kHpn:
      return "hpn";
  }
  return "unknown";
}

RunConfig ParseRunConfig(const std::string& yaml_text, const std::string& source,
                         const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) +
                      "): " + e.msg);
  }
  RejectDuplicateKeys(yaml_text, source);
  if (root.IsNull()) {
    // An empty preset would train on every default without a word: say so instead.
    throw ConfigError(source +
                      ": the configuration is empty; give a preset (config/*.yaml), or "
                      "write {} to train on every default");
  }
  ApplyOverrides(root, overrides);
  RunConfig c;
  c.source = source;
  // The sections as the keys reach them; a top-level section's unknown keys are refused as soon
  // as its keys are read (the deepest sections first), the top level's at the end.
  std::map<std::string, YamlSection> sections;
  std::vector<std::string> open;  // sections of the current top-level one, in creation order
  sections.emplace("", YamlSection(root, source, ""));
  const auto section = [&](const std::string& path) -> YamlSection& {
    auto it = sections.find(path);
    if (it != sections.end()) return it->second;
    const auto dot = path.rfind('.');
    YamlSection& parent =
        dot == std::string::npos ? sections.at("") : sections.at(path.substr(0, dot));
    open.push_back(path);
    return sections.emplace(path, parent.Child(path.substr(dot == std::string::npos ? 0 : dot + 1)))
        .first->second;
  };
  const auto close_open = [&] {
    for (auto it = open.rbegin(); it != open.rend(); ++it) sections.at(*it).RejectUnknownKeys();
    open.clear();
  };
  std::string top;
  for (const ConfigKey& k : ConfigKeys()) {
    if (TopOf(k.section) != top) {
      close_open();
      top = TopOf(k.section);
    }
    if (k.applies && !k.applies(c)) continue;
    k.read(section(k.section), c);
  }
  close_open();
  Derive(c);
  if (c.learner.actor_critic_algorithm() && c.policy.network == NetworkKind::kHpn) {
    throw ConfigError(source + ": policy.network must be mlp or rdhnet for learner.algorithm " +
                      AlgorithmName(c.learner.algorithm) +
                      " (its actor: an MLP, or RDHNet's equivariant one; docs/configuration.md), "
                      "got " +
                      std::string(NetworkKindName(c.policy.network)));
  }
  if (c.learner.critic != NetworkKind::kMlp && c.learner.algorithm != Algorithm::kFacmac &&
      c.learner.algorithm != Algorithm::kIddpg) {
    throw ConfigError(source + ": learner.critic " +
                      std::string(NetworkKindName(c.learner.critic)) +
                      " needs a per-agent critic, learner.algorithm facmac or iddpg (MADDPG's "
                      "critic is one MLP on the state and every action; COMIX's utility is "
                      "policy.network), got " +
                      AlgorithmName(c.learner.algorithm));
  }
  sections.at("").RejectUnknownKeys();
  try {
    c.env.Validate();
    sim::MakeScenario(c.env.scenario, c.env.params);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(source + ": " + e.what());
  }
  return c;
}

RunConfig LoadRunConfig(const std::string& path, const std::vector<std::string>& overrides) {
  RequireReadableFile(path, "configuration file");
  std::ifstream in(path);
  if (!in) throw ConfigError("configuration file " + path + ": cannot be opened");
  std::stringstream text;
  text << in.rdbuf();
  return ParseRunConfig(text.str(), path, overrides);
}

sim::EnvConfig EvaluationEnvConfig(const RunConfig& c) {
  sim::EnvConfig e = c.env;
  e.seed = seeds::EvaluationEnv(c.seed);
  return e;
}

std::string ToYaml(const RunConfig& c) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  std::vector<std::string> open;  // the sections whose maps are open, outermost first
  for (const ConfigKey& k : ConfigKeys()) {
    if (k.applies && !k.applies(c)) continue;
    std::vector<std::string> path;  // "sim.physics" -> {sim, physics}
    for (std::stringstream parts(k.section); path.size() < 8;) {
      std::string part;
      if (!std::getline(parts, part, '.')) break;
      path.push_back(part);
    }
    size_t common = 0;
    while (common < open.size() && common < path.size() && open[common] == path[common]) ++common;
    for (size_t i = open.size(); i > common; --i) out << YAML::EndMap;
    open.resize(common);
    for (size_t i = common; i < path.size(); ++i) {
      out << YAML::Key << path[i] << YAML::Value << YAML::BeginMap;
      open.push_back(path[i]);
    }
    k.write(out, c);
  }
  for (size_t i = 0; i < open.size(); ++i) out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace rdh::nodes
