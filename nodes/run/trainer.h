#pragma once
// The in-process trainer: the simulator, the agents' policy and the learner in one process (no
// DDS). It plays exploring episodes into the shared TrainingLoop (training_loop.h) and runs the
// greedy evaluations on their schedule.
#include <atomic>
#include <filesystem>
#include <functional>

#include "learner/replay_buffer.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/run_config.h"
#include "nodes/run/training_loop.h"
#include "policy/cem.h"
#include "sim/env.h"

namespace rdh::nodes {

class Trainer {
 public:
  // `resume`: continue from `out`/checkpoint.pt (same run folder).
  Trainer(const RunConfig& config, const std::filesystem::path& out, bool resume);
  // Its checkpoint extras point back at it: not copied, not moved.
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  // Trains until learner.t_max env steps or until `stop` becomes true (checked between
  // episodes); always ends with a checkpoint and the model file. `on_row` sees every log row,
  // `on_episode` the env step count after every training episode.
  void Run(const std::atomic<bool>& stop, const std::function<void(const LogRow&)>& on_row = {},
           const std::function<void(int64_t)>& on_episode = {});

  int64_t env_steps() const { return loop_.env_steps(); }
  int64_t episodes() const { return loop_.episodes(); }
  learner::Algorithm& learner() { return loop_.algorithm(); }
  const RunFolder& folder() const { return loop_.folder(); }

 private:
  // One exploring (or greedy) episode on the training world, recorded into `record`; its return.
  double PlayEpisode(bool explore, learner::EpisodeBatch& record);
  // A greedy evaluation on the evaluation world, logged.
  void Evaluate(const std::function<void(const LogRow&)>& on_row);
  CheckpointExtras Extras();

  RunConfig config_;
  sim::Env env_, eval_env_;
  policy::Cem acting_;  // CEM of a utility policy, and every policy's exploration noise
  int64_t next_eval_ = 0;
  TrainingLoop loop_;  // after what its checkpoint extras read and write
  ObsBatchBuilder builder_;
  learner::EpisodeBatch episode_;
  std::vector<float> state_;
  std::vector<sim::Vec2> actions_;
};

}  // namespace rdh::nodes
