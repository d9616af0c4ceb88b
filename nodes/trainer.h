#pragma once
// The in-process trainer: the simulator, the agents' policy and the learner in one process (no
// DDS). One gradient step per episode once the buffer holds a batch, greedy evaluations on a
// schedule, checkpoints, and a run folder.
#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>

#include "learner/algorithm.h"
#include "learner/replay_buffer.h"
#include "nodes/policy_input.h"
#include "nodes/run_config.h"
#include "nodes/run_folder.h"
#include "sim/env.h"

namespace rdh::nodes {

class Trainer {
 public:
  // `resume`: continue from `out`/checkpoint.pt (same run folder).
  Trainer(const RunConfig& config, const std::filesystem::path& out, bool resume);

  // Trains until learner.t_max env steps or until `stop` becomes true (checked between
  // episodes); always ends with a checkpoint and the model file. `on_row` sees every log row,
  // `on_episode` the env step count after every training episode.
  void Run(const std::atomic<bool>& stop, const std::function<void(const LogRow&)>& on_row = {},
           const std::function<void(int64_t)>& on_episode = {});

  // One greedy (or exploring) episode on `env`; records it when `record` is given.
  double PlayEpisode(sim::Env& env, bool explore, learner::EpisodeBatch* record);
  // Mean and std of the return over `episodes` greedy episodes on the evaluation world.
  std::pair<double, double> Evaluate(int episodes);

  int64_t env_steps() const { return env_steps_; }
  int64_t episodes() const { return episodes_; }
  learner::Algorithm& learner() { return *algorithm_; }
  const RunFolder& folder() const { return folder_; }
  void SaveCheckpoint();

 private:
  void LoadCheckpoint();
  LogRow MakeRow(double test_mean, double test_std);

  RunConfig config_;
  sim::Env env_, eval_env_;
  PolicyLayout layout_;
  ObsBatchBuilder builder_;
  learner::ReplayBuffer buffer_;
  std::unique_ptr<learner::Algorithm> algorithm_;
  policy::Cem acting_;  // CEM of a utility policy, and every policy's exploration noise
  learner::EpisodeBatch episode_;
  RunFolder folder_;
  std::vector<float> state_;
  std::vector<sim::Vec2> actions_;

  int64_t env_steps_ = 0, episodes_ = 0, next_eval_ = 0, next_checkpoint_ = 0;
  double wall_offset_ = 0;  // wall time of earlier sessions of this run
  RowAccumulator rows_;     // since the previous log row
};

}  // namespace rdh::nodes
