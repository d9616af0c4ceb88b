#pragma once
// The learn loop both trainers share, the in-process one (trainer.h) and the DDS learner
// (nodes/runtime/learner_node.h): the replay buffer, the algorithm, the counters and the sums
// behind each log row, the run folder, and the checkpoint with one key set. Its owner feeds it
// finished training episodes (played in process, or reassembled from the simulator's
// transitions); it takes one gradient step per episode once the buffer holds a batch, as the
// authors' COMIX does, and checkpoints every learner.checkpoint_interval env steps.
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

#include "learner/algorithm.h"
#include "learner/replay_buffer.h"
#include "nodes/run/episode_journal.h"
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

  ~TrainingLoop();

  // What OpenJournal found in a resumed run's journal.
  struct JournalReplay {
    int64_t episodes = 0, rows = 0;  // replayed
    int64_t skipped = 0;             // already in the checkpoint (killed while emptying it)
    int64_t discarded_bytes = 0;     // a record cut short at the end
    int64_t dropped_rows = 0;        // log rows past what the replayed state has logged
  };
  // The DDS learner's episode journal (episode_journal.h). On a resumed loop it first replays
  // what the journal holds since the checkpoint, so the loop is where it was when the run died;
  // from then on every episode and evaluation is journalled before it counts.
  JournalReplay OpenJournal();

  // Starts a session's clock (rates and wall time); wall_time adds up over sessions.
  void BeginSession();
  // A finished training episode and its return (`source_id`: its id on the simulator, or -1):
  // into the journal and the buffer, one gradient step when the buffer holds a batch, a
  // checkpoint when one is due. True when it took a gradient step.
  bool AddEpisode(const learner::EpisodeBatch& episode, double train_return,
                  int64_t source_id = -1);
  // True when the evaluation (env_steps, mean, std) is the one logged last: a copy the simulator
  // sent again to a restarted learner, not a new one.
  bool IsLastRow(int64_t env_steps, double test_mean, double test_std) const;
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
  // The simulator's id of the last episode added (-1: none yet or not known).
  int64_t last_source_id() const { return last_source_id_; }
  double WallTime() const;

 private:
  void LoadCheckpoint();
  // After a resume's replay: the env step from which log.csv rows are stale (written after the
  // state's last row, and written again as the simulator resends them).
  int64_t FirstStaleRow(bool replayed_rows) const;

  RunConfig config_;
  PolicyLayout layout_;
  int64_t episode_limit_;
  learner::ReplayBuffer buffer_;
  std::unique_ptr<learner::Algorithm> algorithm_;
  RunFolder folder_;
  CheckpointExtras extras_;

  int64_t env_steps_ = 0, episodes_ = 0, next_checkpoint_ = 0;
  int64_t last_source_id_ = -1;
  // The last row logged: env steps (-1: none, or not known after an older checkpoint), values.
  int64_t last_row_steps_ = -1;
  double last_row_mean_ = NAN, last_row_std_ = NAN;
  bool rows_known_ = true;  // false after a checkpoint from before the journal
  bool resumed_ = false;
  bool replaying_ = false;        // OpenJournal replays: nothing journalled, no checkpoint
  bool checkpoint_owed_ = false;  // one fell due while replaying
  std::unique_ptr<EpisodeJournal> journal_;
  double wall_offset_ = 0;  // [s] of the sessions before the current one
  double start_ = -1;       // [s] monotonic start of the current session (-1: none yet)
  RowAccumulator rows_;     // since the previous log row
};

}  // namespace rdh::nodes
