// Per-agent greedy action latency of RDHNet with CEM (64 samples x 2 iterations), one agent, one
// step, one thread: the fused path the agents act with (policy/fused_rdhnet.h), the LibTorch split
// evaluation (encode once, score candidates on the encoding) and the authors' way (the whole
// network, hypernet weights built per pair, for every candidate).
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include "nodes/run/policy_input.h"
#include "policy/cem.h"
#include "policy/fused_rdhnet.h"
#include "policy/rdhnet.h"

namespace {

using namespace rdh;

struct Setup {
  policy::RdhNet net{nullptr};
  policy::ObsBatch obs;
};

Setup Make(const char* scenario, int agents, int refs) {
  torch::set_num_threads(1);
  sim::EnvConfig c;
  c.scenario = scenario;
  c.params.num_agents = agents;
  sim::Env env(c);
  const nodes::PolicyLayout layout = nodes::MakePolicyLayout(env);
  nodes::ObsBatchBuilder builder(layout, 1);
  builder.Set(0, env, 0);
  policy::RdhNetConfig rc;
  rc.entity_classes = layout.entity_classes;
  rc.references = refs == 0 ? policy::ReferenceMode::kAll : policy::ReferenceMode::kNearest;
  rc.num_references = refs == 0 ? 1 : refs;
  Setup s{policy::RdhNet(rc), builder.Batch(1).Index(torch::zeros({1}, torch::kInt64))};
  s.net->eval();
  return s;
}

void BM_GreedySplit(benchmark::State& state, const char* scenario, int agents, int refs) {
  Setup s = Make(scenario, agents, refs);
  policy::Cem cem(policy::CemConfig{}, 1);
  torch::NoGradGuard no_grad;
  for (auto _ : state) benchmark::DoNotOptimize(cem.Greedy(*s.net, s.obs).actions);
}

void BM_GreedyFused(benchmark::State& state, const char* scenario, int agents, int refs) {
  Setup s = Make(scenario, agents, refs);
  policy::Cem cem(policy::CemConfig{}, 1);
  policy::FusedRdhNet fast(*s.net);
  for (auto _ : state) benchmark::DoNotOptimize(fast.Greedy(s.obs, cem).actions);
}

void BM_GreedyPerCandidate(benchmark::State& state, const char* scenario, int agents, int refs) {
  Setup s = Make(scenario, agents, refs);
  policy::Cem cem(policy::CemConfig{}, 1);
  torch::NoGradGuard no_grad;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        cem.Maximize([&](const torch::Tensor& c) { return s.net->ForwardPerCandidate(s.obs, c); },
                     1)
            .actions);
  }
}

#define RDH_BENCH_TASK(name, scenario, agents)                               \
  BENCHMARK_CAPTURE(BM_GreedyFused, name##_all, scenario, agents, 0)         \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedyFused, name##_ref3, scenario, agents, 3)        \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedyFused, name##_ref1, scenario, agents, 1)        \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedySplit, name##_all, scenario, agents, 0)         \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedyPerCandidate, name##_all, scenario, agents, 0)  \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedySplit, name##_ref3, scenario, agents, 3)        \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedyPerCandidate, name##_ref3, scenario, agents, 3) \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedySplit, name##_ref1, scenario, agents, 1)        \
      ->Unit(benchmark::kMicrosecond);                                       \
  BENCHMARK_CAPTURE(BM_GreedyPerCandidate, name##_ref1, scenario, agents, 1) \
      ->Unit(benchmark::kMicrosecond)

RDH_BENCH_TASK(cn3, "navigation", 3);
RDH_BENCH_TASK(cn5, "navigation", 5);
RDH_BENCH_TASK(cn7, "navigation", 7);
RDH_BENCH_TASK(pp3, "predator_prey", 3);
RDH_BENCH_TASK(pp6, "predator_prey", 6);

// Team size: one agent's greedy action on the fused path with every entity a reference (the
// pairs grow with the square of the entities) and with the 3 nearest (linearly), cooperative
// navigation with N agents and N landmarks (BM_GreedyTeam/N/references, 0: all).
void BM_GreedyTeam(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0)), refs = static_cast<int>(state.range(1));
  Setup s = Make("navigation", agents, refs);
  policy::Cem cem(policy::CemConfig{}, 1);
  policy::FusedRdhNet fast(*s.net);
  for (auto _ : state) benchmark::DoNotOptimize(fast.Greedy(s.obs, cem).actions);
  state.counters["entities"] = 2 * agents;
}
BENCHMARK(BM_GreedyTeam)
    ->ArgNames({"agents", "references"})
    ->ArgsProduct({{3, 5, 7, 10, 15, 20}, {0, 3}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
