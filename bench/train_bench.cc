// Training throughput, one thread, one process: one gradient step of the preset's algorithm (32
// episodes x 25 steps; COMIX: CEM targets included; actor-critic: critic and actor step) and one
// acting step (every agent's greedy action, CEM or actor, batched). Steady env steps/s = 25 / (25 *
// acting + gradient step).
#include <benchmark/benchmark.h>
#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <vector>

#include "learner/comix.h"
#include "nodes/run/agent_factory.h"
#include "nodes/run/run_config.h"
#include "nodes/run/training_loop.h"

namespace {

using namespace rdh;

struct Setup {
  nodes::RunConfig config;
  std::unique_ptr<sim::Env> env;
  nodes::PolicyLayout layout;
  learner::EpisodeSpec spec;
};

Setup Make(const std::string& preset, const std::vector<std::string>& overrides = {}) {
  torch::set_num_threads(1);
  Setup s;
  s.config =
      nodes::LoadRunConfig(std::string(RDH_SOURCE_DIR) + "/config/" + preset + ".yaml", overrides);
  s.env = std::make_unique<sim::Env>(s.config.env);
  s.layout = nodes::MakePolicyLayout(*s.env);
  s.spec = {s.env->num_agents(),       s.config.env.episode_limit, s.env->state_dim(),
            s.env->num_entities() - 1, s.env->flat_obs_dim(),      2};
  return s;
}

learner::EpisodeBatch RandomBatch(const learner::EpisodeSpec& spec, int episodes) {
  torch::manual_seed(0);
  learner::EpisodeBatch b = learner::EpisodeBatch::Zeros(spec, episodes);
  for (torch::Tensor* t :
       {&b.state, &b.entity_pos, &b.entity_vel, &b.own_vel, &b.own_pos, &b.flat}) {
    t->normal_();
  }
  b.actions.uniform_(-1, 1);
  b.reward.normal_();
  b.filled.fill_(1);
  return b;
}

void BM_GradientStep(benchmark::State& state, const char* preset) {
  Setup s = Make(preset);
  auto algorithm = nodes::MakeAlgorithm(s.config, s.layout, *s.env);
  const learner::EpisodeBatch batch = RandomBatch(s.spec, s.config.learner.batch_size);
  for (auto _ : state) benchmark::DoNotOptimize(algorithm->Train(batch).loss);
}

// Team size: RDHNet's gradient step (COMIX, 32 episodes) on cooperative navigation with `agents`
// agents, every entity a reference (`references` 0) or the `references` nearest.
Setup MakeTeam(int64_t agents, int64_t references) {
  return Make("cn3", {"sim.num_agents=" + std::to_string(agents),
                      references == 0 ? "policy.references=all" : "policy.references=nearest",
                      "policy.num_references=" + std::to_string(references == 0 ? 3 : references)});
}
void BM_GradientStepTeam(benchmark::State& state) {
  Setup s = MakeTeam(state.range(0), state.range(1));
  auto algorithm = nodes::MakeAlgorithm(s.config, s.layout, *s.env);
  const learner::EpisodeBatch batch = RandomBatch(s.spec, s.config.learner.batch_size);
  for (auto _ : state) benchmark::DoNotOptimize(algorithm->Train(batch).loss);
}
// Every entity a reference past 10 agents is out of reach: cn10 takes ~21 s and 2.9 GB a step.
BENCHMARK(BM_GradientStepTeam)
    ->ArgNames({"agents", "references"})
    ->ArgsProduct({{3, 5, 7, 10}, {0}})
    ->ArgsProduct({{3, 5, 7, 10, 15, 20}, {3}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

// The same step (3 nearest references) in its steady state, after one untimed step: what each of a
// run's thousands of steps costs. bench/allocator_bench.sh runs it in fresh processes with every
// block from the heap (policy/allocator.h) and with RDH_BENCH_MMAP_LARGE=1 (blocks above 32 MiB
// in a mapping each, unmapped on free: glibc's default), side by side.
void BM_GradientStepSteady(benchmark::State& state) {
  Setup s = MakeTeam(state.range(0), 3);
  auto algorithm = nodes::MakeAlgorithm(s.config, s.layout, *s.env);
  const learner::EpisodeBatch batch = RandomBatch(s.spec, s.config.learner.batch_size);
  algorithm->Train(batch);
  for (auto _ : state) benchmark::DoNotOptimize(algorithm->Train(batch).loss);
}
BENCHMARK(BM_GradientStepSteady)
    ->ArgName("agents")
    ->Arg(3)
    ->Arg(7)
    ->Arg(10)
    ->Arg(20)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(4);

// The same step on state.range(0) torch threads (learner.threads), in wall time.
// Args: intra-op threads, the fused learner arithmetic (learner.fused_targets, and RDHNet's
// policy.fold_head).
void BM_GradientStepThreads(benchmark::State& state, const char* preset) {
  Setup s = Make(preset);
  s.config.learner.comix.fused_targets = state.range(1) != 0;
  s.config.policy.fold_head = state.range(1) != 0;
  auto algorithm = nodes::MakeAlgorithm(s.config, s.layout, *s.env);
  const learner::EpisodeBatch batch = RandomBatch(s.spec, s.config.learner.batch_size);
  torch::set_num_threads(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(algorithm->Train(batch).loss);
  torch::set_num_threads(1);
}

// The TD targets alone (the target networks' CEM over the next observations), the part of a COMIX
// step that runs no backward pass; args: fused targets (0/1), threads.
void BM_ComixTargets(benchmark::State& state, const char* preset) {
  Setup s = Make(preset);
  s.config.learner.comix.fused_targets = state.range(0) != 0;
  auto algorithm = nodes::MakeAlgorithm(s.config, s.layout, *s.env);
  auto& comix = dynamic_cast<learner::Comix&>(*algorithm);
  const learner::EpisodeBatch batch = RandomBatch(s.spec, s.config.learner.batch_size);
  torch::set_num_threads(static_cast<int>(state.range(1)));
  for (auto _ : state) benchmark::DoNotOptimize(comix.Targets(batch).data_ptr());
  torch::set_num_threads(1);
}

// One acting step of every agent (Greedy + exploration noise); arg: 1 the fused greedy path
// where the network has one, 0 LibTorch.
void BM_ActingStep(benchmark::State& state, const char* preset) {
  Setup s = Make(preset);
  auto policy = nodes::MakePolicyFactory(s.config, s.layout)();
  policy->set_fused(state.range(0) != 0);
  nodes::ObsBatchBuilder builder(s.layout, s.env->num_agents());
  policy::Cem cem(s.config.policy.cem, 1);
  torch::NoGradGuard no_grad;
  for (auto _ : state) {
    for (int i = 0; i < s.env->num_agents(); ++i) builder.Set(i, *s.env, i);
    benchmark::DoNotOptimize(cem.Explore(policy->Greedy(builder.Batch(s.env->num_agents()), cem)));
  }
}

// The floor of the COMIX target CEM: only its 64x64 hidden layer, as one matrix product over
// every candidate it scores (32 episodes x 25 steps x 3 agents x 64 samples x 2 iterations rows),
// in blocks of 256 observation rows as the learner runs it. Everything else the step does
// (the first and last layers, ReLUs, sampling, top-k, the online network, backward, Adam) comes
// on top of this.
void BM_ComixTargetHiddenLayerFloor(benchmark::State& state) {
  torch::set_num_threads(1);
  const int64_t block = 256 * 64;                        // candidate rows of one block
  const int64_t blocks = (32 * 25 * 3 + 255) / 256 * 2;  // x 2 CEM iterations
  torch::Tensor x = torch::randn({block, 64}), w = torch::randn({64, 64}), b = torch::randn({64});
  torch::Tensor y = torch::empty({block, 64});
  for (auto _ : state) {
    for (int64_t k = 0; k < blocks; ++k) torch::addmm_out(y, b, x, w);
    benchmark::DoNotOptimize(y.data_ptr<float>());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2e-9 * block * 64 * 64 * blocks,
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_ComixTargetHiddenLayerFloor)->Unit(benchmark::kMillisecond);

// What the DDS learner does per episode it accepts (TrainingLoop::AddEpisode: into the replay
// buffer, one gradient step), with (arg 1) and without (0) the episode journal that keeps it
// across a learner crash; no checkpoint falls due. The journal's cost is the difference.
learner::EpisodeBatch One(const learner::EpisodeBatch& batch, int64_t i) {
  learner::EpisodeBatch e = batch;
  for (torch::Tensor* t : e.Fields()) *t = t->narrow(0, i, 1);
  return e;
}

void BM_AcceptEpisode(benchmark::State& state, const char* preset) {
  Setup s = Make(preset);
  s.config.learner.buffer_size = 256;
  s.config.learner.checkpoint_interval = int64_t{1} << 50;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("rdh_bench_accept_" + std::string(preset) + std::to_string(state.range(0)));
  std::filesystem::remove_all(dir);
  {
    nodes::TrainingLoop loop(s.config, *s.env, dir, false);
    if (state.range(0) != 0) loop.OpenJournal();
    loop.SaveCheckpoint();  // the one due at 0, out of the timing
    const learner::EpisodeBatch batch = RandomBatch(s.spec, s.config.learner.batch_size);
    for (int i = 0; i < s.config.learner.batch_size; ++i) loop.AddEpisode(One(batch, i), 0.0, i);
    int64_t id = s.config.learner.batch_size;
    for (auto _ : state) {
      const int64_t k = id++;
      benchmark::DoNotOptimize(loop.AddEpisode(One(batch, k % 32), 0.0, k));
    }
    if (state.range(0) != 0) {
      state.counters["journal_MB"] = std::filesystem::file_size(loop.folder().journal()) / 1e6;
    }
  }
  std::filesystem::remove_all(dir);
}
// The journal's part alone: one episode appended (serialised, CRC, one write(2)).
void BM_JournalAppend(benchmark::State& state, const char* preset) {
  Setup s = Make(preset);
  const auto path = std::filesystem::temp_directory_path() /
                    ("rdh_bench_journal_" + std::string(preset) + ".bin");
  std::filesystem::remove(path);
  const learner::EpisodeBatch batch = RandomBatch(s.spec, 1);
  nodes::EpisodeJournal journal(path, s.spec, 0);
  int64_t i = 0;
  for (auto _ : state) {
    journal.AppendEpisode(i, batch, i, 0.0);
    if (++i % 1000 == 0) journal.Reset(i);
  }
  state.counters["bytes_per_episode"] =
      static_cast<double>(journal.bytes() - 48) / static_cast<double>(i % 1000 ? i % 1000 : 1000);
  std::filesystem::remove(path);
}
BENCHMARK_CAPTURE(BM_JournalAppend, rdhnet_cn3, "cn3")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_JournalAppend, rdhnet_pp6, "pp6")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_AcceptEpisode, rdhnet_cn3, "cn3")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_AcceptEpisode, rdhnet_pp6, "pp6")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_GradientStep, rdhnet_cn3_ref3, "cn3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, rdhnet_pp3_ref1, "pp3")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, comix_cn3, "cn3_comix")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, comix_pp3, "pp3_comix")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, hpn_cn3, "cn3_hpn")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, facmac_cn3, "cn3_facmac")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, maddpg_cn3, "cn3_maddpg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, iddpg_cn3, "cn3_iddpg")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStep, facmac_pp3, "pp3_facmac")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStepThreads, rdhnet_cn3_ref3, "cn3")
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GradientStepThreads, comix_cn3, "cn3_comix")
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ComixTargets, rdhnet_cn3_ref3, "cn3")
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ComixTargets, comix_cn3, "cn3_comix")
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ActingStep, rdhnet_cn3_ref3, "cn3")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ActingStep, rdhnet_pp3_ref1, "pp3")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ActingStep, comix_cn3, "cn3_comix")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ActingStep, comix_pp3, "pp3_comix")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ActingStep, hpn_cn3, "cn3_hpn")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ActingStep, actor_cn3, "cn3_facmac")
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
