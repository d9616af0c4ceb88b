#pragma once
// The learn loop both trainers share, the in-process one (trainer.h) and the DDS learner
// (nodes/runtime/learner_node.h): the replay buffer, the algorithm, the counters and the sums
// behind each log row, the run folder, and the checkpoint with one key set. Its owner feeds it
// finished training episodes (played in process, or reassembled from the simulator's
// transitions); it takes one gradient step per episode once the buffer holds a batch, as the
// authors' COMIX does, and checkpoints every learner.checkpoint_interval env steps.
#include <filesystem>
#include <functional>
#include <memory>

#include "learner/algorithm.h"
#include "learner/replay_buffer.h"
#include "nodes/run/policy_input.h"
#include "nodes/run/run_config.h"
#include "nodes/run/run_folder.h"
#include "sim/env.h"

namespace torch::serialize {
class InputArchive;
class OutputArchive;
}  // namespace torch::serialize

namespace rdh::nodes {

// What an owner keeps in the checkpoint beside the loop's own state (the in-process trainer: its
// worlds' and exploration's random streams).
struct CheckpointExtras {
  std::function<void(torch::serialize::OutputArchive&)> save;
  std::function<void(torch::serialize::InputArchive&)> load;
};

// The first evaluation at or after `env_steps` on a schedule of every `interval` env steps: where
// the simulator's count resumes evaluating, and so the first log row a resumed DDS run rewrites.
inline int64_t FirstEvaluationFrom(int64_t env_steps, int64_t interval) {
  return (env_steps + interval - 1) / interval * interval;
}

class TrainingLoop {
 public:
  // Builds the buffer and the algorithm for `env`'s task; writes config.yaml, or with `resume`
  // reads checkpoint.pt (the owner's extras too) from `out`. `extras` must stay valid while the
  // loop lives.
  TrainingLoop(const RunConfig& config, const sim::Env& env, const std::filesystem::path& out,
               bool resume, CheckpointExtras extras = {});

  // Starts a session's clock (rates and wall time); wall_time adds up over sessions.
  void BeginSession();
  // A finished training episode and its return: into the buffer, one gradient step when the
  // buffer holds a batch, a checkpoint when one is due. True when it took a gradient step.
  bool AddEpisode(const learner::EpisodeBatch& episode, double train_return);
  // The log row of an evaluation at (env_steps, episodes), appended to log.csv. Env steps only
  // increase down the log: a row at steps already logged (a restarted simulator evaluating again
  // where the lost one had) replaces the rows from there on.
  LogRow AppendRow(int64_t env_steps, int64_t episodes, double test_mean, double test_std);
  // After a resume: drops the log rows from env step `first_stale` on, which a run killed after
  // its last checkpoint wrote and the resumed run writes again (a note on stderr says how many).
  void DropRowsFrom(int64_t first_stale);
  // A checkpoint now, then the final model file.
  void Finish();
  void SaveCheckpoint();

  learner::Algorithm& algorithm() { return *algorithm_; }
  const RunFolder& folder() const { return folder_; }
  const PolicyLayout& layout() const { return layout_; }
  int64_t env_steps() const { return env_steps_; }
  int64_t episodes() const { return episodes_; }
  double WallTime() const;

 private:
  void LoadCheckpoint();

  RunConfig config_;
  PolicyLayout layout_;
  int64_t episode_limit_;
  learner::ReplayBuffer buffer_;
  std::unique_ptr<learner::Algorithm> algorithm_;
  RunFolder folder_;
  CheckpointExtras extras_;

  int64_t env_steps_ = 0, episodes_ = 0, next_checkpoint_ = 0;
  int64_t last_row_steps_ = -1;  // env steps of the last row appended in this process
  double wall_offset_ = 0;       // [s] of the sessions before the current one
  double start_ = -1;            // [s] monotonic start of the current session (-1: none yet)
  RowAccumulator rows_;          // since the previous log row
};

}  // namespace rdh::nodes
