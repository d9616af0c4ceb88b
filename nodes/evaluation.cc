#include "nodes/evaluation.h"

#include <torch/torch.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "nodes/agent_factory.h"
#include "nodes/checkpoint.h"
#include "policy/weights.h"
#include "nodes/yaml_section.h"

namespace rdh::nodes {

double GreedyEpisode(sim::Env& env, policy::AgentPolicy& policy, policy::Cem& cem,
                     ObsBatchBuilder& builder) {
  torch::NoGradGuard no_grad;
  const int n = env.num_agents();
  std::vector<sim::Vec2> actions(n);
  env.Reset();
  double ret = 0;
  while (!env.done()) {
    for (int i = 0; i < n; ++i) builder.Set(i, env, i);
    const torch::Tensor a = policy.Greedy(builder.Batch(n), cem).contiguous();
    const float* p = a.data_ptr<float>();
    for (int i = 0; i < n; ++i) actions[i] = sim::Vec2(p[2 * i], p[2 * i + 1]);
    ret += env.Step(actions).reward;
  }
  return ret;
}

std::vector<RotationCondition> RotationConditions() {
  using F = sim::ObservationFrame;
  return {{"world", false, F::kWorld},
          {"rotated", true, F::kWorld},
          {"body", false, F::kBody},
          {"rotated_body", true, F::kBody}};
}

std::vector<ConditionResult> EvaluateRotations(const RunConfig& config, policy::AgentPolicy& policy,
                                               int episodes) {
  std::vector<ConditionResult> out;
  for (const RotationCondition& c : RotationConditions()) {
    sim::EnvConfig e = EvaluationEnvConfig(config);
    e.rotate_world = c.rotate_world;
    e.frame = c.frame;
    sim::Env env(e);
    ObsBatchBuilder builder(MakePolicyLayout(env), env.num_agents());
    policy::Cem cem(config.policy.cem, config.seed + 3);
    if (policy::UtilityNet* u = policy.utility()) {
      if (auto* g = u->random_generator()) g->set_current_seed(config.seed * 7919);
    }
    ConditionResult r;
    r.condition = c;
    double sum = 0, sq = 0;
    for (int k = 0; k < episodes; ++k) {
      const double ret = GreedyEpisode(env, policy, cem, builder);
      r.returns.push_back(ret);
      sum += ret;
      sq += ret * ret;
    }
    r.mean = episodes > 0 ? sum / episodes : NAN;
    r.std = episodes > 0 ? std::sqrt(std::max(0.0, sq / episodes - r.mean * r.mean)) : NAN;
    out.push_back(std::move(r));
  }
  return out;
}

std::shared_ptr<policy::AgentPolicy> LoadRunPolicy(const RunConfig& config,
                                                   const std::filesystem::path& model) {
  const sim::Env env(config.env);
  auto net = MakePolicyFactory(config, MakePolicyLayout(env))();
  LoadModel(model, *net);
  net->module().eval();
  return net;
}

std::string RotationTable(const std::vector<ConditionResult>& results) {
  std::ostringstream s;
  s << "condition\tepisodes\tmean\tstd\tchange\n";
  for (const ConditionResult& r : results) {
    double change = 0;
    const auto& base = results.front().returns;
    for (size_t k = 0; k < r.returns.size() && k < base.size(); ++k) change += r.returns[k] - base[k];
    if (!r.returns.empty()) change /= static_cast<double>(r.returns.size());
    char line[256];
    std::snprintf(line, sizeof line, "%s\t%zu\t%.4f\t%.4f\t%.4f\n", r.condition.name.c_str(),
                  r.returns.size(), r.mean, r.std, change);
    s << line;
  }
  return s.str();
}

}  // namespace rdh::nodes
