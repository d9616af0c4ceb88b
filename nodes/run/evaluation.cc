#include "nodes/run/evaluation.h"

#include <torch/torch.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "nodes/base/stats.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/checkpoint.h"
#include "nodes/run/seeds.h"
#include "nodes/run/yaml_section.h"
#include "policy/weights.h"

namespace rdh::nodes {

double PlayEpisode(sim::Env& env, const ActFn& act, const StepFn& on_step) {
  std::vector<sim::Vec2> actions(env.num_agents());
  env.Reset();
  double ret = 0;
  if (on_step) on_step(env, {}, ret);
  while (!env.done()) {
    act(env, actions);
    ret += env.Step(actions).reward;
    if (on_step) on_step(env, actions, ret);
  }
  return ret;
}

ActFn GreedyActor(policy::AgentPolicy& policy, policy::Cem& cem, ObsBatchBuilder& builder) {
  return [&policy, &cem, &builder](const sim::Env& env, std::span<sim::Vec2> actions) {
    torch::NoGradGuard no_grad;
    const int n = env.num_agents();
    for (int i = 0; i < n; ++i) builder.Set(i, env, i);
    const torch::Tensor a = policy.Greedy(builder.Batch(n), cem).contiguous();
    const float* p = a.data_ptr<float>();
    for (int i = 0; i < n; ++i) actions[i] = sim::Vec2(p[2 * i], p[2 * i + 1]);
  };
}

double GreedyEpisode(sim::Env& env, policy::AgentPolicy& policy, policy::Cem& cem,
                     ObsBatchBuilder& builder, const StepFn& on_step) {
  return PlayEpisode(env, GreedyActor(policy, cem, builder), on_step);
}

std::vector<RotationCondition> RotationConditions() {
  using F = sim::ObservationFrame;
  return {{"world", false, F::kWorld},
          {"rotated", true, F::kWorld},
          {"body", false, F::kBody},
          {"rotated_body", true, F::kBody}};
}

namespace {

// `episodes` greedy episodes under one condition, the policy's random draws restarted.
ConditionResult EvaluateCondition(const RunConfig& config, policy::AgentPolicy& policy,
                                  int episodes, const RotationCondition& c) {
  sim::EnvConfig e = EvaluationEnvConfig(config);
  e.rotate_world = c.rotate_world;
  e.frame = c.frame;
  sim::Env env(e);
  ObsBatchBuilder builder(MakePolicyLayout(env), env.num_agents());
  policy::Cem cem(config.policy.cem, seeds::Acting(config.seed));
  seeds::SeedReferences(policy, seeds::References(config.seed));
  ConditionResult r;
  r.condition = c;
  for (int k = 0; k < episodes; ++k) r.returns.push_back(GreedyEpisode(env, policy, cem, builder));
  const MeanStd stats = MeanAndStd(r.returns);
  r.mean = stats.mean;
  r.std = stats.std;
  return r;
}

}  // namespace

std::vector<ConditionResult> EvaluateRotations(const RunConfig& config, policy::AgentPolicy& policy,
                                               int episodes) {
  std::vector<ConditionResult> out;
  for (const RotationCondition& c : RotationConditions()) {
    out.push_back(EvaluateCondition(config, policy, episodes, c));
  }
  return out;
}

ConditionResult EvaluateGreedy(const RunConfig& config, policy::AgentPolicy& policy, int episodes,
                               const std::string& name) {
  RotationCondition c = RotationConditions().front();
  c.name = name;
  return EvaluateCondition(config, policy, episodes, c);
}

RunConfig TransferConfig(const RunConfig& run, const std::string& task_preset,
                         const std::vector<std::string>& overrides) {
  YAML::Node root = YAML::Load(ToYaml(run));
  if (!task_preset.empty()) {
    root["sim"] = YAML::Load(ToYaml(LoadRunConfig(task_preset)))["sim"];
  }
  ApplyOverrides(root, overrides);
  YAML::Emitter out;
  out << root;
  const std::string source = task_preset.empty() ? run.source : run.source + " with " + task_preset;
  return ParseRunConfig(out.c_str(), source);
}

std::shared_ptr<policy::AgentPolicy> LoadTransferPolicy(const RunConfig& run,
                                                        const RunConfig& target,
                                                        const std::filesystem::path& model,
                                                        bool untrained) {
  // RDHNet's utility and actor and HPN's utility hold weights per entity class; an MLP (utility
  // or actor) reads the flat observation.
  if (run.policy.network == NetworkKind::kMlp) {
    throw ConfigError(
        "a " +
        std::string(run.learner.actor_critic_algorithm() ? "deterministic MLP actor"
                                                         : "mlp utility") +
        " cannot act in another task: it reads the flat observation, whose size the team size "
        "sets; RDHNet and HPN weights are per entity class and transfer (policy.network rdhnet or "
        "hpn)");
  }
  const PolicyLayout from = MakePolicyLayout(sim::Env(run.env));
  const PolicyLayout to = MakePolicyLayout(sim::Env(target.env));
  auto kinds = [](const PolicyLayout& l) {
    std::string s;
    for (const sim::EntityKind k : l.class_kinds)
      s += (s.empty() ? "" : ", ") + std::string(sim::EntityKindName(k));
    return "{" + s + "}";
  };
  if (from.class_kinds != to.class_kinds) {
    throw ConfigError("the target task's entity classes " + kinds(to) + " are not the run's " +
                      kinds(from) + ": a class without a trained hypernetwork cannot act");
  }
  torch::manual_seed(seeds::InitialWeights(target.seed));  // as a run of the target task
  auto net = MakePolicyFactory(target, to)();
  if (!untrained) {
    const std::vector<uint8_t> blob = ReadModelFile(model);
    // The architecture text names the entity list; the tensors depend on the classes only.
    auto without_entities = [](std::string a) {
      const size_t at = a.find("classes=[");
      if (at != std::string::npos) a.erase(at, a.find(']', at) + 1 - at);
      return a;
    };
    try {
      const std::string arch = policy::BlobArchitecture(blob);
      if (without_entities(arch) != without_entities(net->Architecture())) {
        throw policy::WeightsError("weights blob is for another network: blob '" + arch +
                                   "', target '" + net->Architecture() + "'");
      }
      policy::LoadWeights(net->module(), arch, blob);  // still checks every name and shape
    } catch (const policy::WeightsError& e) {
      throw RunFolderError(model.string() + ": " + e.what());
    }
  }
  net->module().eval();
  return net;
}

std::string RotationTable(const std::vector<ConditionResult>& results) {
  std::ostringstream s;
  s << "condition\tepisodes\tmean\tstd\tchange\n";
  for (const ConditionResult& r : results) {
    double change = 0;
    const auto& base = results.front().returns;
    for (size_t k = 0; k < r.returns.size() && k < base.size(); ++k)
      change += r.returns[k] - base[k];
    if (!r.returns.empty()) change /= static_cast<double>(r.returns.size());
    char line[256];
    std::snprintf(line, sizeof line, "%s\t%zu\t%.4f\t%.4f\t%.4f\n", r.condition.name.c_str(),
                  r.returns.size(), r.mean, r.std, change);
    s << line;
  }
  return s.str();
}

}  // namespace rdh::nodes
