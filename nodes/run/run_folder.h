#pragma once
// A run folder: the resolved config, the CSV log, checkpoints and the final model. The in-process
// trainer and the DDS learner write the same layout.
//   config.yaml     every value the run used
//   log.csv         one row per evaluation
//   checkpoint.pt   the latest checkpoint (written to a temporary file, then renamed)
//   journal.bin     the DDS learner's episodes and evaluations since it (episode_journal.h)
//   model.rdhw      the final agent network as a weights blob
//   run.lock        held (flock) by the process training the run, for as long as it runs: a
//                   second trainer of the same folder (another reproduce.sh, a --resume beside
//                   the running run) is refused instead of training it twice
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "nodes/base/files.h"

namespace rdh::nodes {

struct LogRow {
  int64_t env_steps = 0;
  int64_t episodes = 0;
  double test_return_mean = 0;
  double test_return_std = 0;
  double train_return = 0;  // mean over the training episodes since the previous row
  double loss = 0;          // means over the gradient steps since the previous row
  double mean_q = 0;
  double grad_norm = 0;
  double updates_per_s = 0;
  double env_steps_per_s = 0;
  double wall_time = 0;  // [s] since the run started (cumulative over resumes)
};

// The sums behind one log row, since the previous row (public for checkpoints).
struct RowAccumulator {
  double return_sum = 0, loss_sum = 0, q_sum = 0, grad_sum = 0;
  int64_t episodes = 0, updates = 0, env_steps = 0;
  double start = 0;  // [s] monotonic time of the previous row

  void AddEpisode(double train_return, int64_t steps) {
    return_sum += train_return;
    ++episodes;
    env_steps += steps;
  }
  void AddUpdate(double loss, double mean_q, double grad_norm) {
    loss_sum += loss;
    q_sum += mean_q;
    grad_sum += grad_norm;
    ++updates;
  }
  // The row (means over what was added, rates over the time since `start`), then starts over.
  LogRow Take(int64_t total_env_steps, int64_t total_episodes, double test_mean, double test_std,
              double now, double wall_time);
};

class RunFolder {
 public:
  // Creates the folder and takes its lock; `resume` keeps (and appends to) an existing log.
  // RunFolderError when another process holds the lock, or when a log exists without `resume`.
  RunFolder(std::filesystem::path dir, bool resume);

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path checkpoint() const { return dir_ / "checkpoint.pt"; }
  std::filesystem::path model() const { return dir_ / "model.rdhw"; }
  std::filesystem::path journal() const { return dir_ / "journal.bin"; }
  std::filesystem::path config() const { return dir_ / "config.yaml"; }
  std::filesystem::path log() const { return dir_ / "log.csv"; }
  std::filesystem::path lock() const { return dir_ / "run.lock"; }

  void WriteConfig(const std::string& yaml) const;
  void Append(const LogRow& row);
  // Drops the log rows from env step `first_stale` on: a run killed after its last checkpoint
  // logged rows that the resumed run writes again. Returns how many were dropped.
  int DropRowsFrom(int64_t first_stale);
  static std::string CsvHeader();

 private:
  std::filesystem::path dir_;
  std::optional<FileLock> lock_;
  std::ofstream log_;
};

}  // namespace rdh::nodes
