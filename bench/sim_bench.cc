// Single-environment steps per second, all agents acting: each step computes every agent's flat
// observation, random actions, the physics (with the prey heuristic) and the team reward.
#include <benchmark/benchmark.h>

#include <vector>

#include "sim/env.h"

namespace {

using rdh::sim::Env;
using rdh::sim::EnvConfig;
using rdh::sim::Vec2;

void BM_EnvStep(benchmark::State& state, const char* scenario, int agents) {
  EnvConfig c;
  c.scenario = scenario;
  c.params.num_agents = agents;
  Env env(c);
  rdh::sim::Rng rng(1);
  std::vector<Vec2> actions(env.num_agents());
  std::vector<float> obs(env.flat_obs_dim());
  double sink = 0;
  for (auto _ : state) {
    if (env.done()) env.Reset();
    for (int i = 0; i < env.num_agents(); ++i) {
      env.FlatObservation(i, obs);
      actions[i] = Vec2(rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    }
    sink += env.Step(actions).reward;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_EnvStep, cn3, "navigation", 3);
BENCHMARK_CAPTURE(BM_EnvStep, cn5, "navigation", 5);
BENCHMARK_CAPTURE(BM_EnvStep, cn7, "navigation", 7);
BENCHMARK_CAPTURE(BM_EnvStep, pp3, "predator_prey", 3);
BENCHMARK_CAPTURE(BM_EnvStep, pp6, "predator_prey", 6);
BENCHMARK_CAPTURE(BM_EnvStep, pp9, "predator_prey", 9);

}  // namespace

BENCHMARK_MAIN();
